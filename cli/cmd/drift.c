/* The perfect-drift estimate: see drift.h. */
#include "drift.h"
#include <math.h>
#include <stdlib.h>

/* Time to fall through [lo, hi] at the steady descent rate of the mid-altitude's density. */
static double fall_time(const chute_atmosphere *atm, double lo, double hi, double weight2, double area)
{
    double rho;
    if (hi <= lo) return 0.0;
    if (chute_atmosphere_at(atm, 0.5 * (lo + hi), &rho, NULL, NULL, NULL) != CHUTE_OK || !(rho > 0)) return NAN;
    return (hi - lo) / sqrt(weight2 / (rho * area));
}

/* C_D A of the payload: its pure drag, or C_T(0) of its table (first row, alpha 0) on the table's area. */
static int payload_drag_area(const chute_payload *p, double *cda)
{
    size_t n = 0;
    double area = 0, c_d = 0;
    int rc = chute_payload_get_coefficients(p, 0, NULL, NULL, NULL, &n, &area);
    if (rc != CHUTE_OK) return rc;
    if (n == 0) {
        rc = chute_payload_get_drag(p, &c_d, &area);
        *cda = c_d * area;
        return rc;
    }
    double *c_t = malloc(n * sizeof *c_t);
    if (!c_t) return CHUTE_E_NOMEM;
    rc = chute_payload_get_coefficients(p, n, NULL, c_t, NULL, &n, &area);
    if (rc == CHUTE_OK) *cda = c_t[0] * area;
    free(c_t);
    return rc;
}

int drift_std_x(const chute_sim *sim, const chute_wind *gusts, double psi, double *out)
{
    const chute_canopy *canopy = NULL;
    const chute_payload *payload = NULL;
    const chute_atmosphere *atm = NULL;
    int rc;
    if ((rc = chute_sim_get_canopy(sim, &canopy)) != CHUTE_OK) return rc;
    if (!canopy) return CHUTE_E_STATE;
    if ((rc = chute_sim_get_payload(sim, &payload)) != CHUTE_OK) return rc;
    if ((rc = chute_sim_get_atmosphere(sim, &atm)) != CHUTE_OK) return rc;
    double c_t0, c_n0, diameter, cda, m_canopy, m_payload, g, ground, pos[3];
    int mode;
    double psi_set, dl, ztop, zbottom;
    if ((rc = chute_canopy_coefficients_at(canopy, 0.0, &c_t0, &c_n0)) != CHUTE_OK ||
        (rc = chute_canopy_get_diameter(canopy, &diameter)) != CHUTE_OK ||
        (rc = chute_canopy_get_mass(canopy, &m_canopy)) != CHUTE_OK ||
        (rc = chute_payload_get_mass(payload, &m_payload)) != CHUTE_OK ||
        (rc = payload_drag_area(payload, &cda)) != CHUTE_OK || (rc = chute_sim_get_gravity(sim, &g)) != CHUTE_OK ||
        (rc = chute_sim_get_ground_altitude(sim, &ground)) != CHUTE_OK ||
        (rc = chute_sim_get_payload_state(sim, pos, NULL, NULL, NULL)) != CHUTE_OK ||
        (rc = chute_wind_get_gust(gusts, &mode, &psi_set, &dl, &ztop, &zbottom)) != CHUTE_OK)
        return rc;
    double s0 = 3.14159265358979323846 * diameter * diameter / 4;
    double area = c_t0 * s0 + cda;
    double weight2 = 2 * (m_canopy + m_payload) * g;
    double top = pos[2], sum = 0;
    /*
     * A body carried exactly by the wind spends t_j in zone j, so its drift is sum_j u_j t_j
     * with independent u_j of variance psi^2/12. Only the zone parts between the ground and
     * the release altitude are crossed (for case P, 20 of the 22 zones); above z_top zone 0's
     * wind holds, so that time adds to t_0.
     */
    size_t nz = (size_t)ceil((ztop - ground) / dl);
    for (size_t j = 0; j < nz; j++) {
        double hi = ztop - (double)j * dl, lo = hi - dl > ground ? hi - dl : ground;
        double t = fall_time(atm, lo, hi < top ? hi : top, weight2, area);
        if (j == 0 && top > ztop) t += fall_time(atm, ztop, top, weight2, area);
        sum += t * t;
    }
    *out = psi / sqrt(12.0) * sqrt(sum);
    return CHUTE_OK;
}
