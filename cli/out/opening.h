/* The opening shock of a Monte Carlo run: distributions of the samples' peaks (opening.c). */
#ifndef CLI_OPENING_H
#define CLI_OPENING_H
#include <stdio.h>
#include "json.h"
#include "results.h"

enum { OPENING_RISER = 0, OPENING_G_LOAD, OPENING_Q, OPENING_N };

/* 0, or -1 when no landed sample has the value. From the arrays of a run in memory, or what
 * a streamed run computed (r->have_opening). */
int opening_dist_of(const mc_results *r, int q, res_opening *d);
/* summary.json's "opening_shock" and the text summary's lines (runs with the extra columns). */
void opening_json(json_w *w, const mc_results *r);
void opening_text(FILE *f, const mc_results *r);

/* A streamed run: each landed sample's three peaks to a scratch file as the blocks come (in
 * index order), then the same figures as in memory, to the bit: the sums in index order, the
 * order statistics by radix selection (the peaks are >= 0: their bits order as they do). */
typedef struct opening_stream {
    FILE *f;
    size_t records;
} opening_stream;
int opening_stream_add(opening_stream *s, const mc_results *blk, size_t i);
int opening_stream_finish(opening_stream *s, mc_results *all);
#endif
