/* The nominal descent for report.html: see nominal.h. */
#include "nominal.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "deploy_rules.h"
#include "outfile.h"
#include "report.h"

static int keep_row(void *user, const double *row, size_t ncolumns)
{
    nominal_track *tr = user;
    (void)ncolumns;
    if (tr->out_of_memory) return 0;
    if (tr->n == tr->cap) {
        size_t cap = tr->cap ? 2 * tr->cap : 1024;
        double *t = realloc(tr->t, cap * sizeof *t);
        if (t) tr->t = t;
        double *x = t ? realloc(tr->x, cap * sizeof *x) : NULL;
        if (x) tr->x = x;
        double *y = x ? realloc(tr->y, cap * sizeof *y) : NULL;
        if (y) tr->y = y;
        double *z = y ? realloc(tr->z, cap * sizeof *z) : NULL;
        if (z) tr->z = z;
        double *la = z ? realloc(tr->lat, cap * sizeof *la) : NULL;
        if (la) tr->lat = la;
        double *lo = la ? realloc(tr->lon, cap * sizeof *lo) : NULL;
        if (lo) tr->lon = lo;
        if (!lo) {
            tr->out_of_memory = 1;
            return 0;
        }
        tr->cap = cap;
    }
    tr->t[tr->n] = row[CHUTE_REC_TIME];
    tr->x[tr->n] = row[CHUTE_REC_PAYLOAD_X];
    tr->y[tr->n] = row[CHUTE_REC_PAYLOAD_Y];
    tr->z[tr->n] = row[CHUTE_REC_PAYLOAD_Z];
    tr->lat[tr->n] = tr->lon[tr->n] = NAN;
    chute_sim_get_geo_position(tr->sim, &tr->lat[tr->n], &tr->lon[tr->n]);
    tr->n++;
    return 0;
}

int nominal_fly(const chute_sim *base, const cli_config *cfg, nominal_track *tr)
{
    memset(tr, 0, sizeof *tr);
    chute_sim *sim = NULL;
    char err[256] = "";
    if (chute_sim_clone(base, &sim, err, sizeof err) != CHUTE_OK) return -1;
    tr->sim = sim;
    int rc = chute_sim_set_recorder(sim, cfg->outputs.record_interval_s, keep_row, tr);
    double dt_used = NAN;
    if (rc == CHUTE_OK) rc = deploy_run(cfg, sim, &dt_used);
    tr->status = rc;
    tr->sim = NULL;
    chute_sim_destroy(sim);
    return rc == CHUTE_OK && !tr->out_of_memory && tr->n > 0 ? 0 : -1;
}

void nominal_csv(FILE *f, const nominal_track *tr, const geo_origin *geo)
{
    fputs(geo ? "t_s,x_m,y_m,altitude_m,lat_deg,lon_deg\n" : "t_s,x_m,y_m,altitude_m\n", f);
    size_t stride = tr->n > NOMINAL_MAX_POINTS ? (tr->n + NOMINAL_MAX_POINTS - 2) / (NOMINAL_MAX_POINTS - 1) : 1;
    for (size_t i = 0; i < tr->n; i++) {
        if (i % stride != 0 && i != tr->n - 1) continue; /* the landing row always */
        const double v[4] = {tr->t[i], tr->x[i], tr->y[i], tr->z[i]};
        for (int k = 0; k < 4; k++) {
            if (k) fputc(',', f);
            report_csv_number(f, v[k]);
        }
        if (geo) {
            double lat = tr->lat[i], lon = tr->lon[i]; /* the library's track */
            if (!isfinite(lat) || !isfinite(lon)) geo_to_latlon(geo, tr->x[i], tr->y[i], &lat, &lon);
            fprintf(f, ",%.9f,%.9f", lat, lon);
        }
        fputc('\n', f);
    }
}

typedef struct nominal_file { const nominal_track *tr; const geo_origin *geo; } nominal_file;
static void w_nominal(FILE *f, const void *a)
{
    const nominal_file *nf = a;
    nominal_csv(f, nf->tr, nf->geo);
}

int nominal_write(out_dir *d, const chute_sim *base, const cli_config *cfg, const geo_origin *geo)
{
    if (!base) return 0;
    nominal_track tr;
    int rc = 0;
    if (nominal_fly(base, cfg, &tr) == 0) {
        nominal_file nf = {&tr, geo};
        rc = out_write_file(d, "nominal.csv", w_nominal, &nf);
    }
    nominal_free(&tr);
    return rc;
}

void nominal_free(nominal_track *tr)
{
    free(tr->t);
    free(tr->x);
    free(tr->y);
    free(tr->z);
    free(tr->lat);
    free(tr->lon);
    memset(tr, 0, sizeof *tr);
}
