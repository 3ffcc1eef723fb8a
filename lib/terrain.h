/* Terrain internals shared with the simulation (terrain.c). Not installed. */
#ifndef CHUTE_LIB_TERRAIN_H
#define CHUTE_LIB_TERRAIN_H
#include "internal.h"
#include "chute/terrain.h"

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
/* A bound of |grad h| over the data (0 for a function) and the smallest cell side, m (1 for
 * a function): what the 3-DOF step needs to not step over a crossing. */
double chute_i_terrain_slope_max(const chute_terrain *t);
double chute_i_terrain_cell(const chute_terrain *t);
#endif
