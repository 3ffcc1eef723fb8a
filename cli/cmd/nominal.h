/*
 * nominal.csv of `chute mc`: the nominal descent (the mean wind, no gusts, every input at its
 * base value: what `chute sim CONFIG` flies), the mean-wind trajectory a planner draws from
 * the release to the landing area. report.html draws it on the map.
 */
#ifndef CLI_NOMINAL_H
#define CLI_NOMINAL_H
#include <stdio.h>
#include <chute/chute.h>
#include "config.h"
#include "geo.h"

/* Points kept at most (evenly thinned above: a line on a map, not the record). */
#define NOMINAL_MAX_POINTS 2000

typedef struct nominal_track {
    size_t n, cap;
    double *t, *x, *y, *z;
    double *lat, *lon;   /* the library's track (NaN: no geographic origin) */
    const chute_sim *sim; /* the descent being recorded */
    int status;          /* the descent's chute status (CHUTE_OK: it landed) */
    int out_of_memory;
} nominal_track;

/* Flies base (cloned: base is not changed) as chute sim does; 0, or -1 (it did not land, or
 * out of memory: silent, the run has no nominal.csv then). */
int nominal_fly(const chute_sim *base, const cli_config *cfg, nominal_track *tr);
/* t_s, x_m, y_m, altitude_m (payload), and lat_deg, lon_deg when geo != NULL. */
void nominal_csv(FILE *f, const nominal_track *tr, const geo_origin *geo);
void nominal_free(nominal_track *tr);
/* nominal.csv into d's set when base (may be NULL: none) lands; 0, or -1 (the file could not be written). */
#include "outfile.h"
int nominal_write(out_dir *d, const chute_sim *base, const cli_config *cfg, const geo_origin *geo);

#endif
