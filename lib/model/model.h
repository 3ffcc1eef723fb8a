/*
 * Internal definitions of the component handles, shared by their own modules and by the
 * simulation, which reads them directly in its hot loop.
 */
#ifndef CHUTE_MODEL_H
#define CHUTE_MODEL_H
#include "internal.h"
#include "table.h"

struct chute_canopy {
    chute_i_error err;
    double mass;
    double J[9], Jinv[9];
    double D0, S0;           /* constructed diameter and reference area pi D0^2 / 4 */
    double l_p;              /* centre of pressure along +z_b */
    double attach[3];        /* riser attach point, body axes */
    double am_lateral, am_axial; /* added-mass factors on pi D0^3 rho / 12 (Eq. 3) */
    chute_i_table coef;           /* x = alpha_deg; columns c_t, c_n */
    double ct_scale, cn_scale;
};

struct chute_payload {
    chute_i_error err;
    double mass;
    double J[9], Jinv[9];
    double c_d, area;        /* pure drag when coef.n == 0 */
    chute_i_table coef;           /* optional C_T/C_N table on `area` */
    size_t nattach, cap_attach;
    double *attach;          /* 3 per point, body axes */
};

/* One tension-only line. */
typedef struct chute_i_line {
    size_t attach;           /* payload attach index (bridles only) */
    double L0, k, c;         /* unstretched length, linear stiffness, damping */
    chute_i_table law;            /* optional extension -> tension table (replaces k) */
} chute_i_line;

struct chute_network {
    chute_i_error err;
    size_t nbridles, cap;
    chute_i_line *bridles;
    chute_i_line riser;
    int has_anchor;
    double anchor[3];
    double confluence_mass;
};

struct chute_wind {
    chute_i_error err;
    int mean_mode;                /* chute_mean_wind_kind */
    double mean[3];
    chute_i_table mean_table;     /* x = altitude; columns east, north, up */
    chute_wind_field_fn field;    /* CHUTE_MEAN_WIND_FIELD */
    void *field_user;
    chute_wind_field_reason_fn field_reason; /* says why the field failed (NULL: nothing to say) */
    chute_wind_field_geo_fn field_geo; /* the field at a latitude/longitude (NULL: none) */
    double mean_scale;
    int gust_mode;
    double psi, d_l, z_top, z_bottom, azimuth_deg;
    size_t nzones;
    double *zones;           /* 2 per zone: east, north */
    /* Wind uncertainty beyond the scale (perturb.c): the mean's horizontal part turned by
     * dir_offset_deg (clockwise seen from above) and multiplied by speed_factor... */
    double dir_offset_deg, speed_factor;
    /* ...and a vertical wind added to the mean's (m/s, up; chute_wind_set_mean_vertical_offset)... */
    double up_offset;
    /* ...and an altitude-correlated random perturbation: AR(1) nodes every pert_dz from
     * pert_z0, 2 values (east, north) per node, drawn by chute_wind_draw. */
    double pert_sd, pert_len, pert_dz, pert_z0, pert_z1;
    size_t pert_n;           /* nodes; 0 = no perturbation */
    double *pert;
    /* Continuous turbulence (turbulence.c): 3 values (east, north, up) per node every turb_dz
     * from turb_z0, drawn by chute_wind_draw; turb_model 0 = none. */
    int turb_model, turb_constant;
    double turb_w20, turb_poe, turb_sigma[2], turb_len[2], turb_factor;
    double turb_z0, turb_z1, turb_dz;
    size_t turb_n;
    double *turb;
};

/* Elastic tension of a line at extension e > 0 and its slope dT/de. */
static inline double chute_i_line_elastic(const chute_i_line *l, double e, double *slope)
{
    if (l->law.n) return chute_i_table_eval_extrap(&l->law, 0, e, slope);
    *slope = l->k;
    return l->k * e;
}
/* Strain energy stored at extension e (integral of the elastic tension). */
double chute_i_line_energy(const chute_i_line *l, double e);

/* Canopy coefficients (scaled) at alpha in degrees. */
void chute_i_canopy_coefficients(const struct chute_canopy *c, double alpha_deg, double *ct, double *cn);
/* True when the wind has gust zones (piecewise-constant, discontinuous in altitude). */
int chute_i_wind_has_zones(const struct chute_wind *w);
/* Gust zone of altitude z: zone j covers z_top - (j+1) d_l <= z < z_top - j d_l, clamped. */
size_t chute_i_wind_zone_of(const struct chute_wind *w, double z);
/*
 * Interior boundaries of zone j, the altitudes where the wind jumps: *below* (-HUGE_VAL for
 * the last zone, which holds down to any depth) and *above* (+HUGE_VAL for zone 0).
 */
void chute_i_wind_zone_bounds(const struct chute_wind *w, size_t zone, double *below, double *above);
/*
 * Wind at inertial position pos (pos[2] = altitude) and time t with the gust of a given zone
 * (the zone a body is locked in). CHUTE_OK, or CHUTE_E_CALLBACK when a user field failed
 * (out is then zero).
 */
int chute_i_wind_eval_zone(const struct chute_wind *w, const double pos[3], double t, size_t zone, double out[3]);
/* Wind at pos and t (mean x scale + gust of the zone of pos[2]), no validation (hot path). */
int chute_i_wind_eval(const struct chute_wind *w, const double pos[3], double t, double out[3]);
/*
 * The same two with the latitude/longitude of pos (ll: degrees; NULL or NaN: none): the mean
 * field's geographic variant is called when there is one and ll is given, else as above.
 * zone: the locked gust zone, or (size_t)-1 for the zone of pos's altitude.
 */
int chute_i_wind_eval_ll(const struct chute_wind *w, const double pos[3], double t, size_t zone, const double *ll,
                         double out[3]);
/* Whether the mean wind is a field with a geographic variant. */
int chute_i_wind_has_geo(const struct chute_wind *w);
/* ": <why the mean field failed at pos>" from its reason function, or "" (none, or not a field). */
void chute_i_wind_failure_reason(const struct chute_wind *w, const double pos[3], double t, char *buf, size_t size);
/* perturb.c: turns and stretches the mean (east, north) by the direction offset and speed factor. */
void chute_i_wind_turn(const struct chute_wind *w, double v[3]);
/* perturb.c: adds the drawn perturbation at altitude z to v (east, north). */
void chute_i_wind_add_perturbation(const struct chute_wind *w, double z, double v[3]);
/* turbulence.c: adds the drawn turbulence at altitude z to v (east, north, up). */
void chute_i_wind_add_turbulence(const struct chute_wind *w, double z, double v[3]);
/* turbulence.c: draws the turbulence nodes from (seed, stream), counters of its own. */
void chute_i_wind_draw_turbulence(struct chute_wind *w, uint64_t seed, uint64_t stream);
/* turbulence.c: the model's terms, n pairs (scale in units of L, variance fraction). */
const double *chute_i_turbulence_terms(int model, size_t *n);
/* turbulence.c: sets the defaults of a new wind. */
void chute_i_wind_turbulence_defaults(struct chute_wind *w);
/* perturb.c: draws the perturbation nodes from (seed, stream), counters of its own. */
void chute_i_wind_draw_perturbation(struct chute_wind *w, uint64_t seed, uint64_t stream);
#endif
