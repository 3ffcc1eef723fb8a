/* Terrain internals shared with the simulation (terrain.c). Not installed. */
#ifndef CHUTE_LIB_TERRAIN_H
#define CHUTE_LIB_TERRAIN_H
#include "internal.h"
#include "chute/terrain.h"
#include <stdatomic.h>
#include <stdint.h>

#define CH_TERRAIN_DEG (3.14159265358979323846 / 180.0)
#define WGS84_A 6378137.0
#define WGS84_F (1.0 / 298.257223563)
#define HGT_VOID (-32768)

enum { KIND_EMPTY = 0, KIND_HGT, KIND_GRID, KIND_FN };

typedef struct tile {
    int lat, lon;     /* south-west corner, degrees */
    int n;            /* samples per side */
    int16_t *z;       /* n * n, rows north to south */
    char name[16];    /* N52E005.hgt */
} tile;

/* A geographic raster (chute_terrain_add_raster): sample (r, c) at latitude lat_n - r dlat,
 * longitude lon_w + c dlon. */
typedef struct rtile {
    double lat_n, lon_w, dlat, dlon;
    size_t nr, nc;
    double *z;       /* nr * nc, rows north to south */
    char name[256];  /* the caller's name for it (a file), for messages: its end if longer */
} rtile;

struct chute_terrain {
    chute_i_error err;
    atomic_int refs;  /* the caller's reference and one per simulation using it */
    int kind;
    int void_rule;
    int have_origin;
    double lat0, lon0, x0, y0, m_per_rad_n, m_per_rad_e, h0; /* h0: the origin's height, for the radii at a track's latitude */
    tile *tiles;
    size_t ntiles;
    rtile *rtiles;
    size_t nrtiles;
    size_t nx, ny;
    double gx0, gy0, gdx, gdy, *gz;
    chute_terrain_fn fn;
    void *user;
    double zmax;
    double slope_max; /* bound of |grad h| over the data (0 for a function: not known) */
    double cell_min;  /* smallest cell side, m (1 for a function) */
};

/* Shared by terrain.c and terrain_raster.c. */
int chute_i_terrain_check_writable(chute_terrain *t);
void chute_i_terrain_update_slope(chute_terrain *t, const int16_t *z16, const double *zd, size_t nu, size_t nv,
                                  double cx, double cy);
double chute_i_terrain_bilinear(double u, double v, long nu, long nv, const void *data, int is16, double *du,
                                double *dv);
/* h and its gradient on the rasters at (lat, lon): 1, or 0 when none covers it. */
int chute_i_terrain_raster_eval(const chute_terrain *t, double lat, double lon, double *h, double *gx, double *gy);

/* A new reference for a simulation (it freezes the terrain) and its release. */
const chute_terrain *chute_i_terrain_retain(const chute_terrain *t);
void chute_i_terrain_release(const chute_terrain *t);
/* h(x, y) and its gradient; a failure's message goes to err (the caller's handle: a terrain
 * shared by threads is never written). *outside (if not NULL) is set when (x, y) is outside
 * the data: the status is then CHUTE_E_INVALID_ARG and *z the highest sample. */
int chute_i_terrain_eval(const chute_terrain *t, chute_i_error *err, double x, double y, double *z, double grad[2],
                         int *outside);
/* The same at the body's latitude/longitude glat, glon (deg; NaN: from x, y by the terrain's
 * origin): what .hgt tiles are sampled at when the simulation has a geographic track. */
int chute_i_terrain_eval_geo(const chute_terrain *t, chute_i_error *err, double x, double y, double glat,
                             double glon, double *z, double grad[2], int *outside);
double chute_i_terrain_zmax(const chute_terrain *t);
/* Whether the simulation's last run stopped below the terrain's top outside its data (the
 * Monte Carlo sample's status off_terrain). sim_events.c. */
int chute_i_sim_off_terrain(const chute_sim *s);
/* A bound of |grad h| over the data (0 for a function) and the smallest cell side, m (1 for
 * a function): what the 3-DOF step needs to not step over a crossing. */
double chute_i_terrain_slope_max(const chute_terrain *t);
double chute_i_terrain_cell(const chute_terrain *t);
#endif
