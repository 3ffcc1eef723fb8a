/*
 * The canopy by its drag area (canopy_cfg.h), as rocketry and airdrop users know it: C_D S0
 * (canopy.drag_area_m2) and, optionally, C_D (canopy.c_d: a pure-drag canopy,
 * C_T = C_D cos alpha, C_N = C_D sin alpha, the shape of case P's T2). The 6-DOF model needs
 * more than a drag area; what the file does not give is derived:
 *   - with canopy.diameter_m: the coefficient table (its shape kept) is scaled so that
 *     C_T(0) S0 = C_D S0, S0 = pi D0^2 / 4;
 *   - without it: S0 = C_D S0 / C_T(0), D0 = sqrt(4 S0 / pi), and the canopy's mass, inertia,
 *     centre of pressure and line attach point are case P's canopy scaled geometrically
 *     with k = D0 / D0_P: mass k^2 (a fabric area), inertia k^4 (mass times length squared),
 *     lengths k, each unless the file gives it. The added mass is already in units of
 *     D0 (Eq. 4), so it follows.
 * The derived values are the config's from then on: summary.json's resolved config shows them.
 */
#include "canopy_cfg.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "config.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define PURE_DRAG_ROWS 73 /* 0 .. 180 deg every 2.5 deg: linear interpolation of cos, sin to 2.4e-4 */

static int given(const cli_config *cfg, const char *key) { return config_find_mark(cfg, key) != NULL; }

/* The pure-drag table C_T = c_d cos alpha, C_N = c_d sin alpha (drag along the relative wind). */
static int pure_drag_table(cli_config *cfg, double c_d)
{
    cfg_table *t = &cfg->canopy.coef;
    cfg_table_free(t);
    if (cfg_table_alloc(t, PURE_DRAG_ROWS, 2) != 0) {
        config_error(cfg, "canopy.c_d", "out of memory");
        return -1;
    }
    for (size_t i = 0; i < PURE_DRAG_ROWS; i++) {
        double a = 2.5 * (double)i;
        t->x[i] = a;
        /* exact at 0, 90 and 180 deg */
        t->col[0][i] = i == 36 ? 0.0 : i == 72 ? -c_d : c_d * cos(a * DEG);
        t->col[1][i] = i == 0 || i == 72 ? 0.0 : i == 36 ? c_d : c_d * sin(a * DEG);
    }
    t->n = PURE_DRAG_ROWS;
    cfg->canopy.coef_source = CFG_COEF_PURE_DRAG;
    cfg->canopy.variant = 0;
    return 0;
}

static int main_resolve(cli_config *cfg)
{
    const int area = given(cfg, "canopy.drag_area_m2"), cd = given(cfg, "canopy.c_d");
    const int diameter = given(cfg, "canopy.diameter_m");
    cfg->canopy.coef_scale = 1.0;
    cfg->canopy.diameter_derived = 0;
    if (cd && pure_drag_table(cfg, cfg->canopy.c_d) != 0) return -1;
    if (!area) return 0;
    if (cd && diameter) {
        config_error(cfg, "canopy.c_d",
                     "with canopy.drag_area_m2 and canopy.diameter_m, C_D is drag_area / S0 already: give two of the "
                     "three");
        return -1;
    }
    const cfg_table *t = &cfg->canopy.coef;
    const double ct0 = t->n > 0 && t->x[0] == 0.0 ? t->col[0][0] : NAN;
    if (!(ct0 > 0.0)) {
        config_error(cfg, "canopy.drag_area_m2",
                     "needs a coefficient table whose C_T at alpha 0 is positive (the drag coefficient the area is "
                     "of); got %g",
                     ct0);
        return -1;
    }
    const double cds = cfg->canopy.drag_area_m2;
    if (diameter) {
        const double s0 = PI * cfg->canopy.diameter_m * cfg->canopy.diameter_m / 4.0;
        cfg->canopy.coef_scale = cds / (ct0 * s0);
        return 0;
    }
    /* D0 from the area; the rest of the canopy scaled from case P's. */
    const double d0 = sqrt(4.0 * (cds / ct0) / PI), k = d0 / cfg->canopy.ref_diameter_m;
    cfg->canopy.diameter_m = d0;
    cfg->canopy.diameter_derived = 1;
    if (!given(cfg, "canopy.mass_kg")) cfg->canopy.mass_kg = cfg->canopy.ref_mass_kg * k * k;
    if (!given(cfg, "canopy.inertia_kg_m2"))
        for (int i = 0; i < 9; i++) cfg->canopy.inertia[i] = cfg->canopy.ref_inertia[i] * k * k * k * k;
    if (!given(cfg, "canopy.cp_offset_m")) cfg->canopy.cp_offset_m = cfg->canopy.ref_cp_offset_m * k;
    if (!given(cfg, "canopy.riser_attach_m"))
        for (int i = 0; i < 3; i++) cfg->canopy.riser_attach_m[i] = cfg->canopy.ref_riser_attach_m[i] * k;
    return 0;
}

/* The drogue by C_D and diameter instead of its drag area. */
static int drogue_resolve(cli_config *cfg);

int canopy_resolve(cli_config *cfg) { return main_resolve(cfg) != 0 || drogue_resolve(cfg) != 0 ? -1 : 0; }

static int drogue_resolve(cli_config *cfg)
{
    const int cd = given(cfg, "deployment.drogue.c_d"), d = given(cfg, "deployment.drogue.diameter_m");
    if (cd != d) {
        config_error(cfg, cd ? "deployment.drogue.c_d" : "deployment.drogue.diameter_m",
                     "give deployment.drogue.c_d and deployment.drogue.diameter_m together (or cd_area_m2)");
        return -1;
    }
    if (cd) {
        const double dd = cfg->deploy.drogue_diameter_m;
        cfg->deploy.drogue_cd_area_m2 = cfg->deploy.drogue_c_d * PI * dd * dd / 4.0;
    }
    return 0;
}

int canopy_coefficients(const cli_config *cfg, double **ct, double **cn)
{
    const cfg_table *t = &cfg->canopy.coef;
    *ct = *cn = NULL;
    if (cfg->canopy.coef_scale == 1.0) {
        *ct = t->col[0];
        *cn = t->col[1];
        return 0;
    }
    double *a = malloc(2 * (t->n ? t->n : 1) * sizeof *a);
    if (!a) return -1;
    for (size_t i = 0; i < t->n; i++) {
        a[i] = t->col[0][i] * cfg->canopy.coef_scale;
        a[t->n + i] = t->col[1][i] * cfg->canopy.coef_scale;
    }
    *ct = a;
    *cn = a + t->n;
    return 1;
}
