/*
 * The release as planners give it (release_cfg.h): an altitude in feet or a height above
 * the ground, a heading (true, or magnetic with the site's declination) with a ground speed
 * or a true airspeed in m/s or knots, and the CARP track's speed in knots. Everything is
 * resolved here into the keys the model reads (release.position_m, release.velocity_m_s,
 * carp.heading_deg, carp.ground_speed_m_s), so that the rest of the tool sees one form. The
 * airspeed alone needs the wind, which is known once the model is built: release_velocity.
 */
#include "release_cfg.h"
#include <math.h>
#include <stdio.h>
#include "config.h"

#define FT_M 0.3048          /* international foot, exact */
#define KT_M_S (1852.0 / 3600.0) /* international knot, exact */
#define DEG (3.14159265358979323846 / 180.0)

static int given(const cli_config *cfg, const char *key) { return config_find_mark(cfg, key) != NULL; }

/* The first of keys the config gave, or NULL. */
static const char *first_given(const cli_config *cfg, const char *const *keys, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (given(cfg, keys[i])) return keys[i];
    return NULL;
}

static const char *const speed_keys[4] = {"release.ground_speed_m_s", "release.ground_speed_kt",
                                          "release.airspeed_m_s", "release.airspeed_kt"};

/*
 * sin and cos of an angle in degrees, exact at the quadrants (a heading of 090 is due east,
 * with no 6e-17 north in it): reduced to within 45 deg of a multiple of 90 first.
 */
static void sincos_deg(double deg, double *s, double *c)
{
    double r = fmod(deg, 360.0);
    double q = nearbyint(r / 90.0), x = (r - 90.0 * q) * DEG, sx = sin(x), cx = cos(x);
    switch (((int)q % 4 + 4) % 4) {
    case 0: *s = sx, *c = cx; break;
    case 1: *s = cx, *c = -sx; break;
    case 2: *s = -sx, *c = -cx; break;
    default: *s = -cx, *c = sx; break;
    }
}

double release_true_heading(const cli_config *cfg, double heading_deg)
{
    return cfg->release.heading_magnetic ? heading_deg + cfg->release.declination_deg : heading_deg;
}

static int resolve_position(cli_config *cfg)
{
    if (given(cfg, "release.altitude_ft")) cfg->release.position_m[2] = cfg->release.altitude_ft * FT_M;
    if (given(cfg, "release.height_agl_m"))
        cfg->release.position_m[2] = cfg->release.ground_altitude_m + cfg->release.height_agl_m;
    if (given(cfg, "release.height_agl_ft"))
        cfg->release.position_m[2] = cfg->release.ground_altitude_m + cfg->release.height_agl_ft * FT_M;
    return 0;
}

static int resolve_heading_reference(cli_config *cfg, int pairs)
{
    if (!pairs) return 0;
    int decl = given(cfg, "release.magnetic_declination_deg");
    if (cfg->release.heading_magnetic && !decl) {
        config_error(cfg, "release.heading_reference",
                     "magnetic headings need release.magnetic_declination_deg (east positive) to become true ones");
        return -1;
    }
    if (!cfg->release.heading_magnetic && decl) {
        config_error(cfg, "release.magnetic_declination_deg",
                     "only with release.heading_reference: magnetic (the headings are true otherwise)");
        return -1;
    }
    return 0;
}

static int resolve_velocity(cli_config *cfg, int pairs)
{
    const char *speed = first_given(cfg, speed_keys, 4);
    const int heading = given(cfg, "release.heading_deg");
    if (!pairs && !(speed && heading)) return 0; /* the other half may come in the next override */
    if (speed && !heading) {
        config_error(cfg, speed, "needs release.heading_deg, the direction of the speed");
        return -1;
    }
    if (heading && !speed) {
        config_error(cfg, "release.heading_deg",
                     "needs a speed: release.ground_speed_m_s, .ground_speed_kt, .airspeed_m_s or .airspeed_kt");
        return -1;
    }
    if (!speed) {
        if (given(cfg, "release.vertical_speed_m_s")) {
            config_error(cfg, "release.vertical_speed_m_s",
                         "only with release.heading_deg and a speed (release.velocity_m_s gives all three components)");
            return -1;
        }
        return 0;
    }
    const double v = speed == speed_keys[0]   ? cfg->release.ground_speed_m_s
                   : speed == speed_keys[1] ? cfg->release.ground_speed_kt * KT_M_S
                   : speed == speed_keys[2] ? cfg->release.airspeed_m_s
                                            : cfg->release.airspeed_kt * KT_M_S;
    double se, ce;
    sincos_deg(release_true_heading(cfg, cfg->release.heading_deg), &se, &ce);
    cfg->release.velocity_m_s[0] = v * se;
    cfg->release.velocity_m_s[1] = v * ce;
    cfg->release.velocity_m_s[2] = cfg->release.vertical_speed_m_s;
    cfg->release.airspeed = speed == speed_keys[2] || speed == speed_keys[3];
    return 0;
}

static int resolve_carp(cli_config *cfg)
{
    if (given(cfg, "carp.ground_speed_kt")) cfg->plan.carp.ground_speed_m_s = cfg->plan.carp.ground_speed_kt * KT_M_S;
    return 0;
}

int release_resolve(cli_config *cfg, int pairs)
{
    if (resolve_heading_reference(cfg, pairs) != 0 || resolve_position(cfg) != 0 ||
        resolve_velocity(cfg, pairs) != 0 || resolve_carp(cfg) != 0)
        return -1;
    return 0;
}

int release_velocity(const cli_config *cfg, const chute_sim *sim, double v_m_s[3])
{
    for (int i = 0; i < 3; i++) v_m_s[i] = cfg->release.velocity_m_s[i];
    if (!cfg->release.airspeed) return 0;
    /* The aircraft flies through the air: over the ground it moves with the mean wind too. */
    const chute_wind *w = NULL;
    double wind[3] = {0.0, 0.0, 0.0};
    if (chute_sim_get_wind(sim, &w) != CHUTE_OK) return -1;
    if (w && chute_wind_at(w, cfg->release.position_m, 0.0, wind) != CHUTE_OK) {
        config_error(cfg, first_given(cfg, speed_keys + 2, 2), "the wind at the release point: %s",
                     chute_wind_last_error(w));
        return -1;
    }
    for (int i = 0; i < 3; i++) v_m_s[i] += wind[i];
    return 0;
}
