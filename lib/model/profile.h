/* The chute_profile handle (internal), shared by profile.c, sounding.c and its users. */
#ifndef CHUTE_PROFILE_H
#define CHUTE_PROFILE_H
#include "internal.h"
#include "table.h"
#include "units.h"

/* Columns of the thermodynamic table (x = altitude MSL, m). */
enum { PROF_T = 0, PROF_P = 1, PROF_E = 2, PROF_NTHERMO = 3 };

struct chute_profile {
    chute_i_error err;
    int units[CHUTE_I_Q_COUNT];   /* declared unit per quantity, CHUTE_I_U_UNSET if none */
    double ground_m;              /* ground altitude MSL */
    int ground_from_data;
    int plausibility;             /* CHUTE_PLAUSIBILITY_EARTH (0, the default) or _OFF (plausible.c) */
    chute_i_table wind;           /* x = altitude MSL; columns east, north (m/s) */
    chute_i_table thermo;         /* x = altitude MSL; columns T (K), p (Pa), e (Pa) */
    chute_i_table vert;           /* x = altitude MSL; column w, the vertical wind (m/s, up); n 0: none */
};

/* U.S. 1976 at geometric altitude z clamped into [-5000, 86000] m (atmosphere.c). */
void chute_i_us76(double z, double *rho, double *p, double *t);

/*
 * Level input in SI already (readers): replaces the wind / thermo tables after checking
 * that altitudes strictly increase and values are finite. `what` names the source in
 * messages. CHUTE_OK or a status with the message in p->err.
 */
int chute_i_profile_set_wind_si(struct chute_profile *p, size_t n, const double *z, const double *east,
                                const double *north, const char *what);
int chute_i_profile_set_vertical_si(struct chute_profile *p, size_t n, const double *z, const double *w,
                                    const char *what);
int chute_i_profile_set_thermo_si(struct chute_profile *p, size_t n, const double *z, const double *t,
                                  const double *pr, const double *e, const char *what);
#endif
