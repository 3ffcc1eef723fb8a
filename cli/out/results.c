/* Statistics of a Monte Carlo run: see results.h. */
#include "results.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The command layer's "a signal asked to stop" (results_set_stop_check); none: never. */
static int (*stop_requested)(void);

void results_set_stop_check(int (*requested)(void)) { stop_requested = requested; }

const double results_ellipse_p[RES_NELLIPSES] = {0.50, 0.90, 0.95, 0.99};

double results_axis_bearing_deg(double angle_rad)
{
    double b = fmod(90.0 - angle_rad * (180.0 / 3.14159265358979323846), 180.0);
    if (b < 0) b += 180.0;
    return b >= 180.0 ? b - 180.0 : b;
}

int results_alloc(mc_results *r, size_t n)
{
    memset(r, 0, sizeof *r);
    r->n = n;
    size_t k = n ? n : 1;
    r->x = malloc(k * sizeof *r->x);
    r->y = malloc(k * sizeof *r->y);
    r->t = malloc(k * sizeof *r->t);
    r->speed = malloc(k * sizeof *r->speed);
    r->alpha = malloc(k * sizeof *r->alpha);
    r->status = malloc(k * sizeof *r->status);
    double **extra[14] = {&r->step, &r->t_drogue, &r->t_deploy, &r->t_ls,  &r->t_full,     &r->riser,
                          &r->g_load, &r->t_g_load, &r->q_max,  &r->riser_err, &r->land_z, &r->land_slope,
                          &r->lat, &r->lon};
    int extra_ok = 1;
    for (int e = 0; e < 14; e++) extra_ok &= (*extra[e] = malloc(k * sizeof(double))) != NULL;
    r->okx = malloc(k * sizeof *r->okx);
    r->oky = malloc(k * sizeof *r->oky);
    r->nstatus = (size_t)chute_sample_status_count();
    r->by_status = calloc(r->nstatus ? r->nstatus : 1, sizeof *r->by_status);
    if (!r->x || !r->y || !r->t || !r->speed || !r->alpha || !r->status || !r->okx || !r->oky || !r->by_status ||
        !extra_ok) {
        fprintf(stderr, "chute: out of memory for %zu samples\n", n);
        results_free(r);
        return -1;
    }
    for (size_t i = 0; i < n; i++) {
        /* Filling gigabytes takes seconds: a signal in that phase stops here, before any file exists. */
        if ((i & 0xFFFFF) == 0 && stop_requested && stop_requested()) {
            results_free(r);
            return -1;
        }
        r->x[i] = r->y[i] = r->t[i] = r->speed[i] = r->alpha[i] = NAN;
        for (int e = 0; e < 14; e++) (*extra[e])[i] = NAN;
        r->status[i] = CHUTE_SAMPLE_NOT_RUN;
    }
    return 0;
}

void results_free(mc_results *r)
{
    free(r->x);
    free(r->y);
    free(r->t);
    free(r->speed);
    free(r->alpha);
    free(r->status);
    free(r->step);
    free(r->t_drogue);
    free(r->t_deploy);
    free(r->t_ls);
    free(r->t_full);
    free(r->riser);
    free(r->g_load);
    free(r->t_g_load);
    free(r->q_max);
    free(r->riser_err);
    free(r->land_z);
    free(r->land_slope);
    free(r->lat);
    free(r->lon);
    free(r->okx);
    free(r->oky);
    free(r->by_status);
    free(r->conv_n);
    free(r->conv_mean_x);
    free(r->conv_mean_y);
    free(r->conv_std_x);
    free(r->conv_std_y);
    memset(r, 0, sizeof *r);
}

size_t results_convergence_counts(size_t n, size_t m, size_t *counts)
{
    if (n < 2 || m == 0) return 0;
    size_t k = 0;
    for (size_t j = 0; j < m; j++) {
        /* 2 .. n, evenly spaced in log N; rounding may repeat a count: keep it once. */
        double f = m > 1 ? (double)j / (double)(m - 1) : 1.0;
        size_t c = (size_t)llround(exp(log(2.0) + f * (log((double)n) - log(2.0))));
        if (c < 2) c = 2;
        if (c > n) c = n;
        if (k == 0 || c > counts[k - 1]) counts[k++] = c;
    }
    if (counts[k - 1] != n) counts[k++] = n;
    return k;
}

/* The largest |x|, |y| of the landed samples other than skip. */
static double second_largest(const mc_results *r, size_t skip)
{
    double big = 0.0;
    for (size_t i = 0; i < r->n; i++)
        if (i != skip && r->status[i] == CHUTE_SAMPLE_OK && isfinite(r->x[i]) && isfinite(r->y[i]))
            big = fmax(big, fmax(fabs(r->x[i]), fabs(r->y[i])));
    return big;
}

static int lib_error(const char *what, int rc)
{
    fprintf(stderr, "chute: %s failed: %s (%s)\n", what, chute_status_message(rc), chute_status_name(rc));
    return -1;
}

int results_bind(mc_results *r, chute_mc *mc)
{
    /* The library writes each sample's results straight into these arrays. */
    struct { int column; double *buffer; } cols[] = {
        {CHUTE_MC_LAND_X, r->x}, {CHUTE_MC_LAND_Y, r->y}, {CHUTE_MC_LAND_TIME, r->t},
        {CHUTE_MC_IMPACT_SPEED, r->speed}, {CHUTE_MC_MAX_ALPHA, r->alpha},
        {CHUTE_MC_STEP, r->step}, {CHUTE_MC_T_DROGUE, r->t_drogue}, {CHUTE_MC_T_DEPLOY, r->t_deploy},
        {CHUTE_MC_T_LINE_STRETCH, r->t_ls}, {CHUTE_MC_T_FULL_OPEN, r->t_full}, {CHUTE_MC_MAX_RISER_TENSION, r->riser},
        {CHUTE_MC_MAX_G_LOAD, r->g_load}, {CHUTE_MC_T_MAX_G_LOAD, r->t_g_load},
        {CHUTE_MC_MAX_DYNAMIC_PRESSURE, r->q_max}, {CHUTE_MC_MAX_RISER_TENSION_ERROR, r->riser_err},
        {CHUTE_MC_LAND_Z, r->land_z}, {CHUTE_MC_LAND_SLOPE, r->land_slope},
        {CHUTE_MC_LAND_LAT, r->lat}, {CHUTE_MC_LAND_LON, r->lon},
    };
    for (size_t i = 0; i < sizeof cols / sizeof cols[0]; i++) {
        int rc = chute_mc_bind_column(mc, cols[i].column, cols[i].buffer, r->n, 1);
        if (rc != CHUTE_OK) return lib_error("chute_mc_bind_column", rc);
    }
    int rc = chute_mc_bind_status(mc, r->status, r->n, 1);
    return rc == CHUTE_OK ? 0 : lib_error("chute_mc_bind_status", rc);
}

int results_bind_range(mc_results *r, chute_mc *mc, size_t from, size_t count)
{
    double *const cols[] = {r->x, r->y, r->t, r->speed, r->alpha, r->step, r->t_drogue, r->t_deploy, r->t_ls,
                            r->t_full, r->riser, r->g_load, r->t_g_load, r->q_max, r->riser_err, r->land_z,
                            r->land_slope, r->lat, r->lon};
    static const int ids[] = {CHUTE_MC_LAND_X, CHUTE_MC_LAND_Y, CHUTE_MC_LAND_TIME, CHUTE_MC_IMPACT_SPEED,
                              CHUTE_MC_MAX_ALPHA, CHUTE_MC_STEP, CHUTE_MC_T_DROGUE, CHUTE_MC_T_DEPLOY,
                              CHUTE_MC_T_LINE_STRETCH, CHUTE_MC_T_FULL_OPEN, CHUTE_MC_MAX_RISER_TENSION,
                              CHUTE_MC_MAX_G_LOAD, CHUTE_MC_T_MAX_G_LOAD, CHUTE_MC_MAX_DYNAMIC_PRESSURE,
                              CHUTE_MC_MAX_RISER_TENSION_ERROR, CHUTE_MC_LAND_Z, CHUTE_MC_LAND_SLOPE,
                              CHUTE_MC_LAND_LAT, CHUTE_MC_LAND_LON};
    for (size_t i = 0; i < sizeof ids / sizeof ids[0]; i++) {
        int rc = chute_mc_bind_column(mc, ids[i], cols[i] + from, count, 1);
        if (rc != CHUTE_OK) return lib_error("chute_mc_bind_column", rc);
    }
    int rc = chute_mc_bind_status(mc, r->status + from, count, 1);
    return rc == CHUTE_OK ? 0 : lib_error("chute_mc_bind_status", rc);
}

void results_count_status(mc_results *r)
{
    for (size_t s = 0; s < r->nstatus; s++) r->by_status[s] = 0;
    for (size_t i = 0; i < r->n; i++)
        if (r->status[i] >= 0 && (size_t)r->status[i] < r->nstatus) r->by_status[r->status[i]]++;
    r->ok = r->by_status[CHUTE_SAMPLE_OK];
    r->finished = r->n - r->by_status[CHUTE_SAMPLE_NOT_RUN];
    r->failed = r->finished - r->ok;
}

int results_is_failure(int s) { return s != CHUTE_SAMPLE_OK && s != CHUTE_SAMPLE_NOT_RUN; }

int results_count(mc_results *r, const chute_mc *mc)
{
    int rc = chute_mc_get_counts(mc, &r->finished, &r->ok, &r->failed);
    if (rc != CHUTE_OK) return lib_error("chute_mc_get_counts", rc);
    for (size_t s = 0; s < r->nstatus; s++) {
        rc = chute_mc_get_status_count(mc, (int)s, &r->by_status[s]);
        if (rc != CHUTE_OK) return lib_error("chute_mc_get_status_count", rc);
    }
    return 0;
}

/* The convergence arrays for m counts (freed first: results_compute may run twice on one r). */
int results_alloc_convergence(mc_results *r, size_t m)
{
    free(r->conv_n), free(r->conv_mean_x), free(r->conv_mean_y), free(r->conv_std_x), free(r->conv_std_y);
    r->conv_n = malloc(m * sizeof *r->conv_n);
    r->conv_mean_x = malloc(m * sizeof(double));
    r->conv_mean_y = malloc(m * sizeof(double));
    r->conv_std_x = malloc(m * sizeof(double));
    r->conv_std_y = malloc(m * sizeof(double));
    if (!r->conv_n || !r->conv_mean_x || !r->conv_mean_y || !r->conv_std_x || !r->conv_std_y) {
        fprintf(stderr, "chute: out of memory\n");
        return -1;
    }
    return 0;
}

/* Every number the reports print must be a number: inf or NaN is said here, never printed as a result. */
int results_check_finite(const mc_results *r)
{
    const chute_stats_summary *s = &r->sum;
    struct { const char *name; double v; } q[] = {
        {"mean x", s->mean[0]}, {"mean y", s->mean[1]}, {"std x", s->std[0]}, {"std y", s->std[1]},
        {"cov xx", s->cov[0]}, {"cov xy", s->cov[1]}, {"cov yy", s->cov[2]}, {"CEP about the mean", s->cep_mean},
        {"CEP about the target", s->cep_target}, {"its standard error", s->se_cep_target},
        {"95% ellipse", r->ell[2].semi_major_m},
    };
    for (size_t i = 0; i < sizeof q / sizeof q[0]; i++) {
        if (isfinite(q[i].v)) continue;
        fprintf(stderr, "chute: the %s of the landings is %g, not a finite number (target at x %g, y %g m): "
                        "no statistics are reported\n", q[i].name, q[i].v, s->target[0], s->target[1]);
        return -1;
    }
    return 0;
}

/*
 * A statistic the library refused on finite landings: they overflow a double (a sample file
 * edited or damaged, a landing at 1e307 m). Names the sample of the largest coordinate.
 */
static int stats_overflow(const mc_results *r, const char *what, int rc)
{
    size_t at = 0;
    double big = -1.0;
    for (size_t i = 0; i < r->n; i++)
        if (r->status[i] == CHUTE_SAMPLE_OK && isfinite(r->x[i]) && isfinite(r->y[i]) &&
            fmax(fabs(r->x[i]), fabs(r->y[i])) > big)
            big = fmax(fabs(r->x[i]), fabs(r->y[i])), at = i;
    fprintf(stderr,
            "chute: %s failed (%s): the landings' statistics overflow a double; the farthest landing is sample %zu at "
            "x = %.6g m, y = %.6g m (a damaged or edited sample file? every other landing is within %.6g m)\n",
            what, chute_status_name(rc), at, r->x[at], r->y[at], big >= 0 ? second_largest(r, at) : 0.0);
    return -1;
}

void results_latlon(const mc_results *r, const geo_origin *g, size_t i, double *lat, double *lon)
{
    *lat = *lon = NAN;
    if (r->lat && r->lon && isfinite(r->lat[i]) && isfinite(r->lon[i])) {
        *lat = r->lat[i];
        *lon = r->lon[i];
    } else if (g && isfinite(r->x[i]) && isfinite(r->y[i])) {
        geo_to_latlon(g, r->x[i], r->y[i], lat, lon);
    }
}

const geo_origin *results_projection(const mc_results *r, const cli_config *cfg, geo_origin *own)
{
    if (r->proj) return r->proj;
    if (!cfg->release.has_geo) return NULL;
    geo_origin_init(own, cfg->release.latitude_deg, cfg->release.longitude_deg, cfg->release.position_m[0],
                    cfg->release.position_m[1], cfg->release.ground_altitude_m);
    return own;
}

void results_plane_xy(const mc_results *r, const geo_origin *g, size_t i, double *x, double *y)
{
    *x = r->x[i];
    *y = r->y[i];
    if (g && r->lat && r->lon && isfinite(r->lat[i]) && isfinite(r->lon[i])) geo_from_latlon(g, r->lat[i], r->lon[i], x, y);
}

int results_compute(mc_results *r, const cli_config *cfg)
{
    /* A geographic run's landings as the release's tangent plane maps their latitude and
     * longitude: the one projection of the zones given in degrees and of the target, so that
     * P(in zone), the CEP and the ellipses are those of the exact landings. */
    geo_origin own;
    const geo_origin *g = results_projection(r, cfg, &own);
    r->nok = 0;
    for (size_t i = 0; i < r->n; i++) {
        if (r->status[i] == CHUTE_SAMPLE_OK && isfinite(r->x[i]) && isfinite(r->y[i])) {
            results_plane_xy(r, g, i, &r->okx[r->nok], &r->oky[r->nok]);
            r->nok++;
        }
    }
    r->have_stats = r->nok >= 2;
    if (!r->have_stats) return 0;

    const double target[2] = {cfg->target.x_m, cfg->target.y_m};
    r->sum = (chute_stats_summary)CHUTE_STATS_SUMMARY_INIT;
    int rc = chute_stats_summarize(r->nok, r->okx, r->oky, target, &r->sum);
    if (rc != CHUTE_OK) return stats_overflow(r, "chute_stats_summarize", rc);
    for (int k = 0; k < RES_NELLIPSES; k++) {
        res_ellipse *e = &r->ell[k];
        e->p = results_ellipse_p[k];
        rc = chute_stats_ellipse(r->sum.cov, e->p, &e->semi_major_m, &e->semi_minor_m, &e->angle_rad);
        if (rc != CHUTE_OK) return stats_overflow(r, "chute_stats_ellipse", rc);
    }
    r->nwithin = cfg->outputs.radii_m.n;
    for (size_t k = 0; k < r->nwithin; k++) {
        res_within *w = &r->within[k];
        w->radius_m = cfg->outputs.radii_m.v[k];
        rc = chute_stats_fraction_in_circle(r->nok, r->okx, r->oky, target[0], target[1], w->radius_m, &w->fraction,
                                            &w->lo, &w->hi);
        if (rc != CHUTE_OK) return lib_error("chute_stats_fraction_in_circle", rc);
    }

    size_t m = cfg->outputs.convergence_points + 1;
    if (results_alloc_convergence(r, m) != 0) return -1;
    r->nconv = results_convergence_counts(r->nok, cfg->outputs.convergence_points, r->conv_n);
    rc = chute_stats_convergence(r->nok, r->okx, r->oky, r->nconv, r->conv_n, r->conv_mean_x, r->conv_mean_y,
                                 r->conv_std_x, r->conv_std_y);
    if (rc != CHUTE_OK) return lib_error("chute_stats_convergence", rc);
    return results_check_finite(r);
}
