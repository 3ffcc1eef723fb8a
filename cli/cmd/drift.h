/*
 * The "perfect drift" estimate of `chute study`: the spread of the landing x of a body that
 * is carried exactly by the 2-D gust, falling at its steady descent rate. Everything it needs
 * is read from the library handles (the canopy's own C_T(0) and area, the payload's drag,
 * the masses, gravity, the atmosphere, the release altitude, the gust zones), so it describes
 * the system actually simulated.
 */
#ifndef CLI_DRIFT_H
#define CLI_DRIFT_H
#include <chute/chute.h>

/*
 * std(x) = psi / sqrt(12) * sqrt(sum over the zone parts crossed of t_j^2), t_j the time to
 * fall through part j at v(z) = sqrt(2 m g / (rho(z) (C_T(0) S0 + C_D A))), rho at the part's
 * middle. sim: the system with its release state set (the payload's altitude is the
 * release); gusts: the gust zones (z_top, d_l). *out gets the estimate for psi = 1 m/s
 * times psi. CHUTE_OK, or the failing getter's status (CHUTE_E_STATE without a canopy).
 */
int drift_std_x(const chute_sim *sim, const chute_wind *gusts, double psi_m_s, double *out);

#endif
