/* A growing list of sounding levels, shared by the profile readers (internal). */
#ifndef CHUTE_LEVELS_H
#define CHUTE_LEVELS_H
#include <stddef.h>
#include "profile.h"
#include "tablelimits.h"

/* One level as read: every value SI, NaN when missing. */
typedef struct chute_i_level {
    double z;            /* geometric altitude MSL, m */
    double east, north;  /* m/s */
    double t, p, e;      /* K, Pa, Pa (e NaN: no humidity given) */
    double w;            /* vertical wind, m/s up (NaN: none given) */
    int line;            /* where it was read */
} chute_i_level;

typedef struct chute_i_levels {
    size_t n, cap;
    chute_i_level *v;
} chute_i_levels;

/* Appends a level (NULL on out of memory). */
chute_i_level *chute_i_levels_push(chute_i_levels *l);
void chute_i_levels_free(chute_i_levels *l);
/* Sorts by altitude (stable: equal altitudes keep their order of reading). */
void chute_i_levels_sort(chute_i_levels *l);
/*
 * Installs the levels into the profile: wind levels are those with east and north, thermo
 * levels those with a temperature and a pressure (missing humidity is dry air). Of levels
 * at the same altitude only the first read is used. Fails (CHUTE_E_PARSE, "path: ...") when
 * neither kind has a level, or an altitude decreases (when not sorted).
 */
int chute_i_levels_install(chute_profile *p, const chute_i_levels *l, const char *path);

#include <stdio.h>
/* Next line of f into buf without its end ("\n" or "\r\n"): 1, 0 at the end of the file, or
 * -1 for a line longer than size - 2 (the rest of it is skipped), or for a NUL byte in it. */
int chute_i_read_line(FILE *f, char *buf, size_t size);
/* The field s[0..len): 0 when blank (missing), 1 with *v a finite number, -1 otherwise
 * (garbage, or a number that is not finite). */
int chute_i_parse_field(const char *s, size_t len, double *v);
#endif
