/*
 * Terrain (chute/terrain.h): SRTM/NASADEM .hgt tiles placed on the simulation's local
 * east/north frame, a regular x/y grid, or a user function; bilinear heights and their
 * gradient (docs/model.md, "Terrain").
 *
 * A .hgt tile is n x n big-endian int16 samples (n = 1201: 3 arc-seconds, n = 3601: 1
 * arc-second), rows from north to south, columns from west to east; sample (r, c) of the
 * tile with south-west corner (lat_s, lon_w) is at latitude lat_s + 1 - r / (n - 1),
 * longitude lon_w + c / (n - 1). Its edges are the neighbours' edges, so a point is
 * interpolated inside the one tile whose closed square holds it; on a seam either tile gives
 * the same height (the shared rows), so the surface is continuous across tiles.
 */
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "terrain.h"
#include "geodesy.h"

int chute_terrain_create(chute_terrain **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_terrain_create: out must not be NULL");
    chute_terrain *t = calloc(1, sizeof *t);
    if (!t) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory creating a terrain");
    atomic_init(&t->refs, 1);
    t->zmax = -HUGE_VAL;
    t->cell_min = HUGE_VAL;
    *out = t;
    return CHUTE_OK;
}

static void free_data(chute_terrain *t)
{
    for (size_t i = 0; i < t->ntiles; i++) free(t->tiles[i].z);
    free(t->tiles);
    for (size_t i = 0; i < t->nrtiles; i++) free(t->rtiles[i].z);
    free(t->rtiles);
    t->rtiles = NULL;
    t->nrtiles = 0;
    free(t->gz);
    t->tiles = NULL;
    t->ntiles = 0;
    t->gz = NULL;
    t->fn = NULL;
    t->user = NULL;
    t->kind = KIND_EMPTY;
    t->zmax = -HUGE_VAL;
    t->slope_max = 0.0;
    t->cell_min = HUGE_VAL;
}

/*
 * A bound of the bilinear surface's gradient: each component is a mean of two edge
 * differences of its cell, so |dh/dx| <= max |dz| along rows / cell_x and likewise in y.
 */
void chute_i_terrain_update_slope(chute_terrain *t, const int16_t *z16, const double *zd, size_t nu, size_t nv, double cx,
                         double cy)
{
    double mx = 0.0, my = 0.0;
    for (size_t j = 0; j < nv; j++)
        for (size_t i = 0; i < nu; i++) {
            double z = z16 ? z16[j * nu + i] : zd[j * nu + i];
            if (i + 1 < nu) {
                double d = fabs((z16 ? z16[j * nu + i + 1] : zd[j * nu + i + 1]) - z);
                if (d > mx) mx = d;
            }
            if (j + 1 < nv) {
                double d = fabs((z16 ? z16[(j + 1) * nu + i] : zd[(j + 1) * nu + i]) - z);
                if (d > my) my = d;
            }
        }
    double s = hypot(mx / cx, my / cy);
    if (s > t->slope_max) t->slope_max = s;
    if (cx < t->cell_min) t->cell_min = cx;
    if (cy < t->cell_min) t->cell_min = cy;
}

void chute_i_terrain_release(const chute_terrain *ct)
{
    chute_terrain *t = (chute_terrain *)ct;
    if (!t || atomic_fetch_sub(&t->refs, 1) != 1) return;
    free_data(t);
    free(t);
}

void chute_terrain_destroy(chute_terrain *t) { chute_i_terrain_release(t); }

const chute_terrain *chute_i_terrain_retain(const chute_terrain *ct)
{
    chute_terrain *t = (chute_terrain *)ct;
    if (t) atomic_fetch_add(&t->refs, 1);
    return t;
}

const char *chute_terrain_last_error(const chute_terrain *t) { return t ? t->err.msg : "terrain is NULL"; }

/* A setter's preconditions: a handle no simulation shares. */
int chute_i_terrain_check_writable(chute_terrain *t)
{
    if (!t) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&t->err);
    if (atomic_load(&t->refs) > 1)
        return chute_i_fail(&t->err, CHUTE_E_STATE,
                            "the terrain is in use by a simulation (chute_sim_set_terrain): it cannot change");
    return CHUTE_OK;
}

int chute_terrain_set_origin(chute_terrain *t, double lat0_deg, double lon0_deg, double x0_m, double y0_m,
                             double height_m)
{
    CH_TRY(chute_i_terrain_check_writable(t));
    if (!(fabs(lat0_deg) < 90.0))
        return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG, "terrain origin latitude_deg = %g must be in (-90, 90)",
                            lat0_deg);
    if (!(fabs(lon0_deg) <= 180.0))
        return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG, "terrain origin longitude_deg = %g must be in [-180, 180]",
                            lon0_deg);
    CH_TRY(chute_i_check_finite(&t->err, "terrain origin x_m", x0_m));
    CH_TRY(chute_i_check_finite(&t->err, "terrain origin y_m", y0_m));
    CH_TRY(chute_i_check_finite(&t->err, "terrain origin height_m", height_m));
    if (t->ntiles + t->nrtiles)
        return chute_i_fail(&t->err, CHUTE_E_STATE, "terrain origin: set it before the first tile (%zu added)",
                            t->ntiles + t->nrtiles);
    /* The CLI's tangent plane (lib/config/geo.c): the library's one WGS84 arithmetic (geodesy.h). */
    double m, n;
    chute_i_wgs84_radii_sin(sin(lat0_deg * CH_TERRAIN_DEG), &m, &n);
    t->lat0 = lat0_deg;
    t->lon0 = lon0_deg;
    t->x0 = x0_m;
    t->y0 = y0_m;
    t->m_per_rad_n = m + height_m;
    t->m_per_rad_e = (n + height_m) * cos(lat0_deg * CH_TERRAIN_DEG);
    t->h0 = height_m;
    t->have_origin = 1;
    return CHUTE_OK;
}

int chute_terrain_set_void_rule(chute_terrain *t, int rule)
{
    CH_TRY(chute_i_terrain_check_writable(t));
    if (rule != CHUTE_TERRAIN_VOID_REFUSE && rule != CHUTE_TERRAIN_VOID_FILL)
        return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG,
                            "terrain void rule = %d must be CHUTE_TERRAIN_VOID_REFUSE (0) or CHUTE_TERRAIN_VOID_FILL (1)",
                            rule);
    t->void_rule = rule;
    return CHUTE_OK;
}

/* [NS]dd[EW]ddd.hgt (any case) from the path's last component. */
static int parse_name(const char *path, int *lat, int *lon, char name[16])
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
#ifdef _WIN32
    const char *b2 = strrchr(b, '\\');
    if (b2) b = b2 + 1;
#endif
    if (strlen(b) != 11) return 0;
    char c0 = (char)(b[0] & ~0x20), c3 = (char)(b[3] & ~0x20);
    if ((c0 != 'N' && c0 != 'S') || (c3 != 'E' && c3 != 'W')) return 0;
    for (int i = 1; i < 7; i++)
        if (i != 3 && (b[i] < '0' || b[i] > '9')) return 0;
    if (b[7] != '.' || (b[8] & ~0x20) != 'H' || (b[9] & ~0x20) != 'G' || (b[10] & ~0x20) != 'T') return 0;
    int la = (b[1] - '0') * 10 + (b[2] - '0');
    int lo = (b[4] - '0') * 100 + (b[5] - '0') * 10 + (b[6] - '0');
    if (la > 89 || lo > 180 || (c3 == 'E' && lo > 179)) return 0;
    *lat = c0 == 'N' ? la : -la;
    *lon = c3 == 'E' ? lo : -lo;
    memcpy(name, b, 11);
    name[11] = '\0';
    return 1;
}

/* Latitude, longitude of sample (r, c) of a tile. */
static void sample_place(const tile *tl, long r, long c, double *lat, double *lon)
{
    *lat = tl->lat + 1.0 - (double)r / (tl->n - 1);
    *lon = tl->lon + (double)c / (tl->n - 1);
}

/*
 * Fills the voids: each takes the inverse-distance mean of the nearest valid sample in its
 * row to the west and to the east and in its column to the north and to the south (those
 * that exist), rounded to the metre. Computed from the unfilled tile (no fill feeds another),
 * with four sweeps of nearest-valid indices: O(n^2). 0 if a void has no valid sample in any
 * of the four directions (*vr, *vc: the first such).
 */
static int fill_voids(tile *tl, long *vr, long *vc)
{
    long n = tl->n;
    int16_t *z = tl->z;
    long *w = malloc((size_t)n * (size_t)n * 4 * sizeof *w);
    if (!w) return -1;
    long *e = w + n * n, *no = e + n * n, *so = no + n * n;
    for (long r = 0; r < n; r++) {
        long last = -1;
        for (long c = 0; c < n; c++) {
            if (z[r * n + c] != HGT_VOID) last = c;
            w[r * n + c] = last;
        }
        last = -1;
        for (long c = n - 1; c >= 0; c--) {
            if (z[r * n + c] != HGT_VOID) last = c;
            e[r * n + c] = last;
        }
    }
    for (long c = 0; c < n; c++) {
        long last = -1;
        for (long r = 0; r < n; r++) {
            if (z[r * n + c] != HGT_VOID) last = r;
            no[r * n + c] = last;
        }
        last = -1;
        for (long r = n - 1; r >= 0; r--) {
            if (z[r * n + c] != HGT_VOID) last = r;
            so[r * n + c] = last;
        }
    }
    int16_t *out = malloc((size_t)n * (size_t)n * sizeof *out);
    if (!out) {
        free(w);
        return -1;
    }
    int ok = 1;
    for (long r = 0; r < n && ok; r++)
        for (long c = 0; c < n; c++) {
            long k = r * n + c;
            out[k] = z[k];
            if (z[k] != HGT_VOID) continue;
            double sw = 0.0, sz = 0.0;
            long nb[4][2] = {{r, w[k]}, {r, e[k]}, {no[k], c}, {so[k], c}};
            for (int i = 0; i < 4; i++) {
                if (nb[i][0] < 0 || nb[i][1] < 0) continue;
                double d = (double)labs(nb[i][0] - r) + (double)labs(nb[i][1] - c);
                sw += 1.0 / d;
                sz += z[nb[i][0] * n + nb[i][1]] / d;
            }
            if (!(sw > 0.0)) {
                *vr = r;
                *vc = c;
                ok = 0;
                break;
            }
            out[k] = (int16_t)floor(sz / sw + 0.5);
        }
    free(w);
    if (ok) memcpy(z, out, (size_t)n * (size_t)n * sizeof *z);
    free(out);
    return ok;
}

int chute_terrain_add_hgt(chute_terrain *t, const char *path)
{
    CH_TRY(chute_i_terrain_check_writable(t));
    if (!path) return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG, "terrain hgt path must not be NULL");
    if (t->kind != KIND_EMPTY && t->kind != KIND_HGT)
        return chute_i_fail(&t->err, CHUTE_E_STATE, "terrain: %s: the terrain already holds a grid or a function", path);
    if (!t->have_origin)
        return chute_i_fail(&t->err, CHUTE_E_STATE,
                            "terrain: %s: set the geographic origin (chute_terrain_set_origin) before adding tiles", path);
    tile tl = {0};
    if (!parse_name(path, &tl.lat, &tl.lon, tl.name))
        return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG,
                            "terrain: %s: not a tile name: want [NS]dd[EW]ddd.hgt after the south-west corner, "
                            "e.g. N46E007.hgt",
                            path);
    for (size_t i = 0; i < t->ntiles; i++)
        if (t->tiles[i].lat == tl.lat && t->tiles[i].lon == tl.lon)
            return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG, "terrain: %s: tile %s was already added", path,
                                t->tiles[i].name);
    /* a regular file only: a FIFO would block, a device never end */
    FILE *f = NULL;
    CH_TRY(chute_i_open_regular(&t->err, path, "the terrain tile", &f));
    long size = -1;
    if (fseek(f, 0, SEEK_END) == 0) size = ftell(f);
    if (size == 1201L * 1201L * 2L) tl.n = 1201;
    else if (size == 3601L * 3601L * 2L) tl.n = 3601;
    else {
        fclose(f);
        return chute_i_fail(&t->err, CHUTE_E_PARSE,
                            "terrain: %s has %ld bytes: a .hgt tile has 2884802 (1201 x 1201, SRTM3) or 25934402 "
                            "(3601 x 3601, SRTM1/NASADEM)",
                            path, size);
    }
    size_t ns = (size_t)tl.n * (size_t)tl.n;
    unsigned char *raw = malloc(ns * 2);
    tl.z = malloc(ns * sizeof *tl.z);
    tile *grown = realloc(t->tiles, (t->ntiles + 1) * sizeof *grown);
    if (grown) t->tiles = grown;
    if (!raw || !tl.z || !grown) {
        fclose(f);
        free(raw);
        free(tl.z);
        return chute_i_fail(&t->err, CHUTE_E_NOMEM, "terrain: out of memory reading %s", path);
    }
    int rd = fseek(f, 0, SEEK_SET) == 0 && fread(raw, 2, ns, f) == ns;
    fclose(f);
    if (!rd) {
        free(raw);
        free(tl.z);
        return chute_i_fail(&t->err, CHUTE_E_IO, "terrain: cannot read %s", path);
    }
    size_t nvoid = 0, first = 0;
    for (size_t k = 0; k < ns; k++) {
        uint16_t u = (uint16_t)((raw[2 * k] << 8) | raw[2 * k + 1]);
        tl.z[k] = (int16_t)(u >= 0x8000u ? (int)u - 0x10000 : (int)u);
        if (tl.z[k] == HGT_VOID && nvoid++ == 0) first = k;
    }
    free(raw);
    if (nvoid) {
        double la, lo;
        long r = (long)(first / (size_t)tl.n), c = (long)(first % (size_t)tl.n);
        sample_place(&tl, r, c, &la, &lo);
        if (t->void_rule == CHUTE_TERRAIN_VOID_REFUSE) {
            free(tl.z);
            return chute_i_fail(&t->err, CHUTE_E_PARSE,
                                "terrain: %s (tile %s) has %zu void samples (-32768), the first at row %ld, column %ld "
                                "(latitude %.6f, longitude %.6f): voids are refused (void rule refuse); fill them "
                                "(void rule fill) or use a void-filled DEM",
                                path, tl.name, nvoid, r, c, la, lo);
        }
        int ok = fill_voids(&tl, &r, &c);
        if (ok <= 0) {
            free(tl.z);
            if (ok < 0) return chute_i_fail(&t->err, CHUTE_E_NOMEM, "terrain: out of memory filling %s", path);
            sample_place(&tl, r, c, &la, &lo);
            return chute_i_fail(&t->err, CHUTE_E_PARSE,
                                "terrain: %s (tile %s): the void at row %ld, column %ld (latitude %.6f, longitude %.6f) "
                                "has no valid sample in its row or column to fill it from",
                                path, tl.name, r, c, la, lo);
        }
    }
    for (size_t k = 0; k < ns; k++)
        if (tl.z[k] > t->zmax) t->zmax = tl.z[k];
    double cx = t->m_per_rad_e * CH_TERRAIN_DEG / (tl.n - 1), cy = t->m_per_rad_n * CH_TERRAIN_DEG / (tl.n - 1);
    chute_i_terrain_update_slope(t, tl.z, NULL, (size_t)tl.n, (size_t)tl.n, cx, cy);
    t->tiles[t->ntiles++] = tl;
    t->kind = KIND_HGT;
    return CHUTE_OK;
}

int chute_terrain_tile_count(const chute_terrain *t, size_t *n)
{
    if (!t || !n) return CHUTE_E_INVALID_ARG;
    *n = t->ntiles + t->nrtiles;
    return CHUTE_OK;
}

int chute_terrain_set_grid(chute_terrain *t, size_t nx, size_t ny, double x0_m, double y0_m, double dx_m,
                           double dy_m, const double *z_m)
{
    CH_TRY(chute_i_terrain_check_writable(t));
    if (nx < 2 || ny < 2)
        return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG, "terrain grid: nx = %zu, ny = %zu: each must be at least 2",
                            nx, ny);
    if (nx > SIZE_MAX / ny / sizeof(double))
        return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG, "terrain grid of %zu x %zu does not fit in memory", nx, ny);
    CH_TRY(chute_i_check_finite(&t->err, "terrain grid x0_m", x0_m));
    CH_TRY(chute_i_check_finite(&t->err, "terrain grid y0_m", y0_m));
    CH_TRY(chute_i_check_positive(&t->err, "terrain grid dx_m", dx_m));
    CH_TRY(chute_i_check_positive(&t->err, "terrain grid dy_m", dy_m));
    if (!z_m) return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG, "terrain grid z_m must not be NULL");
    CH_TRY(chute_i_check_array_finite(&t->err, "terrain grid z_m", nx * ny, z_m));
    double *z = malloc(nx * ny * sizeof *z);
    if (!z) return chute_i_fail(&t->err, CHUTE_E_NOMEM, "terrain: out of memory copying a %zu x %zu grid", nx, ny);
    memcpy(z, z_m, nx * ny * sizeof *z);
    free_data(t);
    t->kind = KIND_GRID;
    t->nx = nx;
    t->ny = ny;
    t->gx0 = x0_m;
    t->gy0 = y0_m;
    t->gdx = dx_m;
    t->gdy = dy_m;
    t->gz = z;
    for (size_t k = 0; k < nx * ny; k++)
        if (z[k] > t->zmax) t->zmax = z[k];
    chute_i_terrain_update_slope(t, NULL, z, nx, ny, dx_m, dy_m);
    return CHUTE_OK;
}

int chute_terrain_set_function(chute_terrain *t, chute_terrain_fn fn, void *user)
{
    CH_TRY(chute_i_terrain_check_writable(t));
    if (!fn) return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG, "terrain function must not be NULL");
    free_data(t);
    t->kind = KIND_FN;
    t->fn = fn;
    t->user = user;
    t->zmax = HUGE_VAL;
    t->cell_min = 1.0;
    return CHUTE_OK;
}

int chute_terrain_get_max_height(const chute_terrain *t, double *z_m)
{
    if (!t || !z_m) return CHUTE_E_INVALID_ARG;
    *z_m = t->zmax;
    return CHUTE_OK;
}

double chute_i_terrain_zmax(const chute_terrain *t) { return t->zmax; }

double chute_i_terrain_slope_max(const chute_terrain *t) { return t->slope_max; }

double chute_i_terrain_cell(const chute_terrain *t) { return t->cell_min; }

/*
 * Bilinear in the cell holding fractional index (u, v) of an nu x nv array (u along a row):
 * the value and its derivatives along u and v. The cell is clamped to the array, so the
 * far edges (u = nu - 1) belong to the last cell.
 */
double chute_i_terrain_bilinear(double u, double v, long nu, long nv, const void *data, int is16, double *du, double *dv)
{
    long i = (long)floor(u), j = (long)floor(v);
    if (i > nu - 2) i = nu - 2;
    if (j > nv - 2) j = nv - 2;
    if (i < 0) i = 0;
    if (j < 0) j = 0;
    double a = u - i, b = v - j;
    double z00, z10, z01, z11;
    if (is16) {
        const int16_t *z = data;
        z00 = z[j * nu + i], z10 = z[j * nu + i + 1], z01 = z[(j + 1) * nu + i], z11 = z[(j + 1) * nu + i + 1];
    } else {
        const double *z = data;
        z00 = z[j * nu + i], z10 = z[j * nu + i + 1], z01 = z[(j + 1) * nu + i], z11 = z[(j + 1) * nu + i + 1];
    }
    *du = (1.0 - b) * (z10 - z00) + b * (z11 - z01);
    *dv = (1.0 - a) * (z01 - z00) + a * (z11 - z10);
    return (1.0 - b) * ((1.0 - a) * z00 + a * z10) + b * ((1.0 - a) * z01 + a * z11);
}

static const tile *find_tile(const chute_terrain *t, double lat, double lon)
{
    /* The tile of floor(lat), floor(lon), else one whose closed square holds the point (a seam). */
    int la = (int)floor(lat), lo = (int)floor(lon);
    const tile *edge = NULL;
    for (size_t i = 0; i < t->ntiles; i++) {
        const tile *tl = &t->tiles[i];
        if (tl->lat == la && tl->lon == lo) return tl;
        if (!edge && lat >= tl->lat && lat <= tl->lat + 1 && lon >= tl->lon && lon <= tl->lon + 1) edge = tl;
    }
    return edge;
}

int chute_i_terrain_eval(const chute_terrain *t, chute_i_error *err, double x, double y, double *z, double grad[2],
                         int *outside)
{
    return chute_i_terrain_eval_geo(t, err, x, y, NAN, NAN, z, grad, outside);
}

int chute_i_terrain_eval_geo(const chute_terrain *t, chute_i_error *err, double x, double y, double glat,
                             double glon, double *z, double grad[2], int *outside)
{
    double gx = 0.0, gy = 0.0, h = 0.0;
    if (outside) *outside = 0;
    if (!(isfinite(x) && isfinite(y)))
        return chute_i_fail(err, CHUTE_E_INVALID_ARG, "terrain: position x = %g, y = %g m is not finite", x, y);
    if (t->kind == KIND_FN) {
        double g2[2] = {0.0, 0.0};
        if (t->fn(t->user, x, y, &h, g2) != 0)
            return chute_i_fail(err, CHUTE_E_CALLBACK, "the terrain function failed at x = %.9g, y = %.9g m", x, y);
        if (!(isfinite(h) && isfinite(g2[0]) && isfinite(g2[1])))
            return chute_i_fail(err, CHUTE_E_CALLBACK,
                                "the terrain function gave a non-finite height %g or slope (%g, %g) at x = %.9g, y = %.9g m",
                                h, g2[0], g2[1], x, y);
        gx = g2[0], gy = g2[1];
    } else if (t->kind == KIND_GRID) {
        double u = (x - t->gx0) / t->gdx, v = (y - t->gy0) / t->gdy, du, dv;
        if (!(u >= 0.0 && u <= (double)(t->nx - 1) && v >= 0.0 && v <= (double)(t->ny - 1))) {
            if (outside) *outside = 1;
            *z = t->zmax;
            return chute_i_fail(err, CHUTE_E_INVALID_ARG,
                                "terrain: x = %.9g, y = %.9g m is outside the grid [%g, %g] x [%g, %g] m", x, y, t->gx0,
                                t->gx0 + (t->nx - 1) * t->gdx, t->gy0, t->gy0 + (t->ny - 1) * t->gdy);
        }
        h = chute_i_terrain_bilinear(u, v, (long)t->nx, (long)t->ny, t->gz, 0, &du, &dv);
        gx = du / t->gdx, gy = dv / t->gdy;
    } else if (t->kind == KIND_HGT) {
        int given = isfinite(glat) && isfinite(glon);
        double lat = given ? glat : t->lat0 + (y - t->y0) / t->m_per_rad_n / CH_TERRAIN_DEG;
        double lon = given ? glon : t->lon0 + (x - t->x0) / t->m_per_rad_e / CH_TERRAIN_DEG;
        double rn = t->m_per_rad_n, re = t->m_per_rad_e;
        if (given) {
            /* the body's own latitude/longitude (its geographic track): the radii there */
            double m, n;
            chute_i_wgs84_radii_sin(sin(lat * CH_TERRAIN_DEG), &m, &n);
            rn = m + t->h0;
            re = (n + t->h0) * cos(lat * CH_TERRAIN_DEG);
        }
        if (lon > 180.0) lon -= 360.0;
        if (lon < -180.0) lon += 360.0;
        const tile *tl = find_tile(t, lat, lon);
        if (!tl && t->nrtiles && chute_i_terrain_raster_eval(t, lat, lon, &h, &gx, &gy)) {
            *z = h;
            if (grad) grad[0] = gx, grad[1] = gy;
            return CHUTE_OK;
        }
        if (!tl && t->nrtiles) {
            if (outside) *outside = 1;
            *z = t->zmax;
            return chute_i_fail(err, CHUTE_E_INVALID_ARG,
                                "terrain: x = %.9g, y = %.9g m (latitude %.6f, longitude %.6f) is outside the %zu "
                                "tiles and rasters loaded (the first: %s)",
                                x, y, lat, lon, t->ntiles + t->nrtiles,
                                t->ntiles ? t->tiles[0].name : t->rtiles[0].name);
        }
        if (!tl) {
            if (outside) *outside = 1;
            *z = t->zmax;
            return chute_i_fail(err, CHUTE_E_INVALID_ARG,
                                "terrain: x = %.9g, y = %.9g m (latitude %.6f, longitude %.6f) is outside the %zu "
                                "tile%s loaded (no %c%02d%c%03d.hgt)",
                                x, y, lat, lon, t->ntiles, t->ntiles == 1 ? "" : "s", lat < 0 ? 'S' : 'N',
                                abs((int)floor(lat)), lon < 0 ? 'W' : 'E', abs((int)floor(lon)));
        }
        double k = tl->n - 1, du, dv;
        double u = (lon - tl->lon) * k, v = (tl->lat + 1.0 - lat) * k;
        h = chute_i_terrain_bilinear(u, v, tl->n, tl->n, tl->z, 1, &du, &dv);
        /* d/dx = d/dlon / (east radius), d/dy = d/dlat / (north radius); v grows southward. */
        gx = du * k / CH_TERRAIN_DEG / re;
        gy = -dv * k / CH_TERRAIN_DEG / rn;
    } else {
        return chute_i_fail(err, CHUTE_E_STATE, "terrain: no tiles, grid or function set");
    }
    *z = h;
    if (grad) grad[0] = gx, grad[1] = gy;
    return CHUTE_OK;
}

int chute_terrain_height(chute_terrain *t, double x_m, double y_m, double *z_m, double grad[2])
{
    if (!t) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&t->err);
    double z, g[2];
    int rc = chute_i_terrain_eval(t, &t->err, x_m, y_m, &z, g, NULL);
    if (rc) return rc;
    if (z_m) *z_m = z;
    if (grad) grad[0] = g[0], grad[1] = g[1];
    return CHUTE_OK;
}
