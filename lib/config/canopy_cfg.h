/*
 * The canopy by its drag area C_D S0 (canopy.drag_area_m2, canopy.c_d) and the drogue by C_D
 * and diameter: the sizes the 6-DOF model needs derived from them. canopy_cfg.c.
 */
#ifndef CLI_CANOPY_CFG_H
#define CLI_CANOPY_CFG_H

typedef struct cli_config cli_config;
/*
 * Derives the canopy's table, scale and (without canopy.diameter_m) diameter, mass, inertia
 * and geometry, and the drogue's drag area. Idempotent (it reads the keys as given and case
 * P's canopy), run with the whole file's rules. 0, or -1 after printing the error.
 */
int canopy_resolve(cli_config *cfg);
/*
 * The C_T and C_N columns the library gets: the table's, or (returns 1) malloc'ed scaled
 * copies in one block starting at *ct, for the caller to free(*ct). -1: out of memory.
 */
int canopy_coefficients(const cli_config *cfg, double **ct, double **cn);
#endif
