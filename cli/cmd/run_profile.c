/* `chute atmosphere` and `chute wind`: the profiles a config describes, as CSV on stdout. */
#include <math.h>
#include <stdio.h>
#include "args.h"
#include "build.h"
#include "commands.h"
#include "limits.h"
#include "report.h"
#include "weather_build.h"
#include "weather_grib.h"

static void usage_atmosphere(FILE *f)
{
    fputs("usage: chute atmosphere [CONFIG] [--step M] [--from M] [--to M] [--set KEY=VALUE]... [--quiet]\n"
          "\n"
          "Prints the config's atmosphere as CSV: altitude_m, density_kg_m3, pressure_Pa, temperature_K,\n"
          "speed_of_sound_m_s, from --from (default the ground altitude) to --to (default the higher of\n"
          "the release altitude and the top of the gust zones) every --step metres (default 50).\n"
          "Default atmosphere: U.S. Standard Atmosphere 1976.\n",
          f);
}

static void usage_wind(FILE *f)
{
    fputs("usage: chute wind [CONFIG] [--sample i] [--step M] [--from M] [--to M] [--set KEY=VALUE]... [--quiet]\n"
          "\n"
          "Prints the wind profile as CSV: altitude_m, zone, east_m_s, north_m_s, up_m_s, every --step\n"
          "metres (default 10) from --from (default the ground) to --to (default the higher of the release\n"
          "altitude and the top of the gust zones). Without --sample: the mean wind alone. With\n"
          "--sample i: the total wind (mean x scale + gusts + turbulence) that Monte Carlo sample i of the\n"
          "config meets.\n"
          "zone is the gust zone index (0 at the top), empty without gusts.\n",
          f);
}

/* Altitudes from..to every step: the defaults span the whole descent. */
static void range(const cli_opts *o, const cli_config *cfg, double default_step, double *from, double *to,
                  double *step)
{
    double top = cfg->release.position_m[2] > cfg->wind.z_top_m ? cfg->release.position_m[2] : cfg->wind.z_top_m;
    *from = o->has_from ? o->from : cfg->release.ground_altitude_m;
    *to = o->has_to ? o->to : top;
    *step = o->has_step ? o->step : default_step;
}

static int setup(const char *cmd, int argc, char **argv, unsigned allowed, usage_fn usage, cli_opts *o,
                 cli_config *cfg, cli_model *m)
{
    int rc = args_parse(cmd, argc, argv, allowed, usage, o);
    if (rc >= 0) return rc;
    if (args_load_config(o, cfg) != 0 || build_model(cfg, o->has_sample, m) != 0) {
        config_free(cfg);
        return EXIT_USAGE;
    }
    if (o->has_from && o->has_to && !(o->to >= o->from)) {
        fprintf(stderr, "chute %s: --to (%g) must not be below --from (%g)\n", cmd, o->to, o->from);
        model_free(m);
        config_free(cfg);
        return EXIT_USAGE;
    }
    return -1;
}

/*
 * Why an altitude query failed: the query writes no message into the handle (it is const,
 * callable from several threads), so the reason is said here.
 */
static const char *altitude_error(const chute_atmosphere *atm, int rc)
{
    int model = -1;
    chute_atmosphere_get_model(atm, &model);
    if (rc == CHUTE_E_INVALID_ARG && model == CHUTE_ATMOSPHERE_US1976)
        return "outside the altitudes the U.S. Standard Atmosphere 1976 covers (include/chute/atmosphere.h)";
    return chute_status_message(rc);
}

/*
 * Rows from..to every step; 0 after printing why when there would be more than
 * LIMIT_PROFILE_ROWS (a step of 1e-300 m used to print 10^7 rows and stop without a word).
 */
static size_t count_rows(const char *cmd, double from, double to, double step)
{
    if (to < from) return 1;
    double n = floor((to - from) / step + 1e-9) + 1;
    if (!(n <= LIMIT_PROFILE_ROWS)) {
        fprintf(stderr, "chute %s: --step %g: %g to %g m needs %.3g rows, more than the limit of %.0f: use a larger "
                        "--step (at least %g m) or a shorter range\n", cmd, step, from, to, n, LIMIT_PROFILE_ROWS,
                (to - from) / (LIMIT_PROFILE_ROWS - 1));
        return 0;
    }
    return (size_t)n;
}

int cmd_atmosphere(int argc, char **argv)
{
    cli_opts o;
    cli_config cfg;
    cli_model m;
    int rc = setup("atmosphere", argc, argv, OPT_CONFIG | OPT_STEP | OPT_RANGE, usage_atmosphere, &o, &cfg, &m);
    if (rc >= 0) return rc;
    double from, to, step;
    range(&o, &cfg, 50.0, &from, &to, &step);
    const chute_atmosphere *atm = NULL;
    chute_sim_get_atmosphere(m.sim, &atm);
    int exit_code = EXIT_OK;
    /* An altitude the model does not cover is a bad argument: say so before printing a row. */
    const double ends[2] = {from, to};
    for (int k = 0; k < 2; k++) {
        int arc = chute_atmosphere_at(atm, ends[k], NULL, NULL, NULL, NULL);
        if (arc != CHUTE_OK) {
            fprintf(stderr, "chute atmosphere: %s %g: %s\n", k ? "--to" : "--from", ends[k], altitude_error(atm, arc));
            model_free(&m);
            config_free(&cfg);
            return EXIT_USAGE;
        }
    }
    size_t n = count_rows("atmosphere", from, to, step);
    if (n == 0) {
        model_free(&m);
        config_free(&cfg);
        return EXIT_USAGE;
    }
    printf("altitude_m,density_kg_m3,pressure_Pa,temperature_K,speed_of_sound_m_s");
    weather_atm_header(&cfg); /* the same in the profile's units, with a profile */
    printf("\n");
    for (size_t k = 0; k < n; k++) {
        double z = from + (double)k * step, rho, p, t, a;
        int arc = chute_atmosphere_at(atm, z, &rho, &p, &t, &a);
        if (arc != CHUTE_OK) {
            fprintf(stderr, "chute atmosphere: at %g m: %s\n", z, altitude_error(atm, arc));
            exit_code = EXIT_RUN_FAILED;
            break;
        }
        printf("%.17g,%.17g,%.17g,%.17g,%.17g", z, rho, p, t, a);
        weather_atm_row(&cfg, t, p);
        printf("\n");
    }
    if (fflush(stdout) != 0) exit_code = EXIT_RUN_FAILED;
    model_free(&m);
    config_free(&cfg);
    return exit_code;
}

int cmd_wind(int argc, char **argv)
{
    cli_opts o;
    cli_config cfg;
    cli_model m;
    int rc = setup("wind", argc, argv, OPT_CONFIG | OPT_SAMPLE | OPT_STEP | OPT_RANGE, usage_wind, &o, &cfg, &m);
    if (rc >= 0) return rc;
    double from, to, step;
    range(&o, &cfg, 10.0, &from, &to, &step);
    int exit_code = EXIT_USAGE;
    chute_sim *sim = NULL;
    chute_wind *src = NULL;     /* the profile's wind alone */
    chute_profile *prof = NULL;
    void *field = NULL;
    size_t n = count_rows("wind", from, to, step);
    if (n == 0) goto done;
    exit_code = EXIT_OK;
    const chute_wind *wind = NULL;
    chute_sim_get_wind(m.sim, &wind);
    if (o.has_sample) {
        char err[512] = "";
        if (chute_mc_sample_sim(m.mc, o.sample, &sim, err, sizeof err) != CHUTE_OK) {
            /* The config is good: a sample whose drawn inputs cannot run is a run failure, as in `chute sim`. */
            fprintf(stderr, "chute wind: --sample %zu cannot run (in `chute mc` it is a failed sample): %s\n", o.sample,
                    err);
            exit_code = EXIT_RUN_FAILED;
            goto done;
        }
        chute_sim_get_wind(sim, &wind);
    }
    int mode = CHUTE_GUST_NONE;
    double psi = 0, dl = 1, ztop = 0, zbot = 0;
    size_t nz = 0;
    if (wind) {
        chute_wind_get_gust(wind, &mode, &psi, &dl, &ztop, &zbot);
        chute_wind_get_zone_count(wind, &nz);
    }
    /* The "as read" columns come from the profile alone (the source's wind, as a check
     * against it), the wind the descent meets (turned, stretched, scaled, a sample's gusts)
     * goes to its own columns. */
    int applied = weather_wind_has_applied(&cfg, o.has_sample);
    if (weather_has_columns(&cfg)) {
        char err[256] = "";
        if (weather_load(&cfg, &prof, &field) != 0) {
            exit_code = EXIT_USAGE;
            goto done;
        }
        size_t nlev = 0;
        chute_profile_get_wind(prof, 0, NULL, NULL, NULL, &nlev);
        if (nlev > 0 && (chute_wind_create(&src, err, sizeof err) != CHUTE_OK ||
                         chute_wind_set_mean_profile(src, prof) != CHUTE_OK)) {
            fprintf(stderr, "chute wind: the profile's wind: %s\n", src ? chute_wind_last_error(src) : err);
            exit_code = EXIT_RUN_FAILED;
            goto done;
        }
    }
    printf("altitude_m,zone,east_m_s,north_m_s,up_m_s");
    weather_wind_header(&cfg, applied); /* height, direction, speed in the profile's units, with a profile */
    printf("\n");
    for (size_t k = 0; k < n; k++) {
        double z = from + (double)k * step, v[3] = {0, 0, 0};
        /* Above the release point, at release time: the built-in winds depend on altitude only. */
        const double pos[3] = {cfg.release.position_m[0], cfg.release.position_m[1], z};
        int wrc = wind ? chute_wind_at(wind, pos, 0.0, v) : CHUTE_OK;
        if (wrc != CHUTE_OK) {
            fprintf(stderr, "chute wind: at %g m: %s\n", z, chute_status_message(wrc));
            exit_code = EXIT_RUN_FAILED;
            break;
        }
        printf("%.17g,", z);
        if (mode != CHUTE_GUST_NONE && nz > 0) {
            /* Zone j covers z_top - (j+1) d_l <= z < z_top - j d_l; the ends hold beyond. */
            double j = floor((ztop - z) / dl);
            if (j < 0) j = 0;
            if (j > (double)(nz - 1)) j = (double)(nz - 1);
            printf("%zu", (size_t)j);
        }
        printf(",%.17g,%.17g,%.17g", v[0], v[1], v[2]);
        double vs[3] = {0, 0, 0};
        if (src && chute_wind_at(src, pos, 0.0, vs) != CHUTE_OK) vs[0] = vs[1] = NAN;
        weather_wind_row(&cfg, z, src ? vs : NULL, applied ? v : NULL);
        printf("\n");
    }
    if (fflush(stdout) != 0) exit_code = EXIT_RUN_FAILED;
done:
    chute_wind_destroy(src);
    chute_profile_destroy(prof);
    cli_grib_field_destroy(field);
    chute_sim_destroy(sim);
    model_free(&m);
    config_free(&cfg);
    return exit_code;
}
