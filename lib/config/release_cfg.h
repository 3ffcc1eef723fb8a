/*
 * The release as planners give it: altitude in feet or height above the ground, heading
 * (true or magnetic) with a ground speed or an airspeed in m/s or knots; the CARP track's
 * speed in knots. release_cfg.c.
 */
#ifndef CLI_RELEASE_CFG_H
#define CLI_RELEASE_CFG_H
#include <chute/chute.h>

typedef struct cli_config cli_config;
/*
 * Into release.position_m, release.velocity_m_s (air-relative for an airspeed) and
 * carp.ground_speed_m_s. Runs with the whole file's rules, before the target and the zones
 * are placed. pairs: also refuse a heading without a speed and the like (0 while overrides
 * are still coming, config_overrides_done). Idempotent: it reads only the keys as given.
 * 0, or -1 after printing the error.
 */
int release_resolve(cli_config *cfg, int pairs);
/* carp.heading_deg as a true track (the config's, in release.heading_reference). */
double release_true_heading(const cli_config *cfg, double heading_deg);
/*
 * The release velocity over the ground: the config's, plus the sim's mean wind at the
 * release point when it was given as an airspeed. 0, or -1 after printing the error.
 */
int release_velocity(const cli_config *cfg, const chute_sim *sim, double v_m_s[3]);
#endif
