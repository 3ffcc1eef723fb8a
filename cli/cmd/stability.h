/*
 * The linear-stability check of a 6-DOF configuration (chute sim, chute mc): the nominal
 * descent (mean wind only) is run until it settles, the equations are linearised there
 * (chute_sim_linear_modes), and each mode's growth is taken as the run integrates it: RK4 at
 * step h turns an eigenvalue lambda into R(lambda h) per step (R the RK4 stability
 * polynomial), a growth rate of ln|R(lambda h)| / h. A warning when, for an oscillation
 * faster than STABILITY_MIN_OMEGA (the canopy against its riser; the slower pendulum and
 * glide modes are resolved by any step, the run shows them as they are), that rate at the
 * run's step is above CHUTE_MODES_GROWTH_WARNING_PER_S and grows it by e or more in the
 * descent left (docs/cli.md, "Linear stability").
 */
#ifndef CLI_STABILITY_H
#define CLI_STABILITY_H
#include "build.h"
#include "json.h"

#define STABILITY_MIN_OMEGA 10.0 /* rad/s */

typedef struct cli_stability {
    int done;                  /* the check ran (a 6-DOF model) */
    int failed;                /* it could not settle or linearise: why */
    char why[384];
    double t_s, altitude_m;    /* the settled state it linearised at */
    double remaining_s;        /* the descent left from there: height above ground / descent rate */
    double growth_per_s, omega_rad_s; /* the equations' fastest-growing mode */
    size_t n;                  /* the eigenvalues */
    double re[32], im[32];
    double step_s;             /* the run's first step (auto: the auto step) */
    int retries;               /* step_retries: the halvings a diverging run may take */
    int lstable;               /* integrator rosenbrock: L-stable, a mode grows at the equations' rate */
} cli_stability;

/* Runs the check for cfg's nominal model (nothing for 3-DOF). Never fails the command. */
void stability_check(const cli_config *cfg, const cli_model *m, cli_stability *st);
/* The fastest growth at step h as RK4 integrates the modes (1/s) and that mode's frequency. */
double stability_growth_at(const cli_stability *st, double h, double *omega_rad_s);
/* The warning for a run at step h (or the note that the check could not run) on stderr,
 * prefixed "chute CMD: "; 1 if it warned. */
int stability_report(const char *cmd, const cli_stability *st, double h);
/* summary.json's "stability" object (nothing when the check did not run). */
void stability_json(json_w *w, const cli_stability *st);
/* The last check of this process (chute mc writes it into every summary.json), or NULL. */
const cli_stability *stability_last(void);
/* stability_json of stability_last(): the hook run_info (report.h) hands to the outputs. */
void stability_json_last(json_w *w);
#endif
