/*
 * The weather keys into library handles (weather_build.h): the profile read by the
 * library's readers (or the GRIB component), the mean wind and the atmosphere of the day
 * from it, wind uncertainty, the gust-zone rail and the ensemble. (The extra columns of
 * `chute wind` and `chute atmosphere` in the input's units print: weather_columns.c.)
 */
#include "weather_build.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "weather_grib.h"

static int given(const cli_config *cfg, const char *key) { return config_find_mark(cfg, key) != NULL; }

/* The key the profile was given under, for messages ("profile.wyoming"). */
static const char *source_key(int kind, char *buf, size_t size)
{
    const char *name = weather_source_name(kind);
    snprintf(buf, size, "profile%s%s", name ? "." : "", name ? name : "");
    return buf;
}

/* Reads one source into a new profile; key names it in messages. */
static int load_source(const cli_config *cfg, const cfg_source *src, const char *key, chute_profile **out)
{
    const cfg_weather *wc = &cfg->weather;
    chute_profile *p = NULL;
    char err[512] = "";
    *out = NULL;
    if (chute_profile_create(&p, err, sizeof err) != CHUTE_OK) {
        config_msg(cfg, "chute: cannot create a profile: %s\n", err);
        return -1;
    }
    int rc = CHUTE_OK;
    for (int q = 0; q < CFG_NQUANTITIES && rc == CHUTE_OK; q++)
        if (wc->units[q][0]) rc = chute_profile_set_unit(p, weather_quantities[q], wc->units[q]);
    double ground = isfinite(wc->ground_altitude_m) ? wc->ground_altitude_m : cfg->release.ground_altitude_m;
    if (rc == CHUTE_OK) rc = chute_profile_set_ground_altitude(p, ground);
    if (rc == CHUTE_OK) rc = chute_profile_set_plausibility(p, wc->plausibility);
    const char *msg = NULL;
    if (rc == CHUTE_OK) {
        switch (src->kind) {
        case CFG_SRC_CSV: rc = chute_profile_read_csv(p, src->path); break;
        case CFG_SRC_WYOMING: rc = chute_profile_read_wyoming(p, src->path); break;
        case CFG_SRC_IGRA2:
            rc = chute_profile_read_igra2(p, src->path, (int)src->date[0], (int)src->date[1], (int)src->date[2],
                                          (int)src->date[3]);
            break;
        case CFG_SRC_GRIB: {
            double lat = isfinite(wc->latitude_deg) ? wc->latitude_deg : cfg->release.latitude_deg;
            double lon = isfinite(wc->longitude_deg) ? wc->longitude_deg : cfg->release.longitude_deg;
            if (!isfinite(wc->latitude_deg) && !cfg->release.has_geo) {
                config_error(cfg, key, "a GRIB2 profile needs a point: profile.latitude_deg and profile.longitude_deg, "
                                       "or release.latitude_deg and release.longitude_deg");
                chute_profile_destroy(p);
                return -1;
            }
            rc = cli_grib_profile(p, src->path, wc->grib_next, wc->time_fraction, lat, lon, err, sizeof err);
            msg = err;
            break;
        }
        case CFG_SRC_ROWS: {
            const cfg_table *t = &wc->rows;
            rc = wc->row_columns == CFG_ROWS_U_V ? chute_profile_set_wind_components(p, t->n, t->x, t->col[0], t->col[1])
                                                  : chute_profile_set_wind_polar(p, t->n, t->x, t->col[0], t->col[1]);
            break;
        }
        default: break;
        }
    }
    if (rc != CHUTE_OK) {
        config_error(cfg, key, "%s%s%s", msg && msg[0] ? msg : chute_profile_last_error(p),
                     rc == CHUTE_E_UNSUPPORTED ? " " : "", rc == CHUTE_E_UNSUPPORTED ? "[CHUTE_E_UNSUPPORTED]" : "");
        chute_profile_destroy(p);
        return -1;
    }
    *out = p;
    return 0;
}

int weather_load(const cli_config *cfg, chute_profile **out, void **grib_field)
{
    *out = NULL;
    *grib_field = NULL;
    if (cfg->weather.profile.kind == CFG_SRC_NONE) {
        if (cfg->atmosphere.model == CHUTE_ATMOSPHERE_PROFILE) {
            config_error(cfg, "atmosphere.model", "model: profile needs a profile: table (a sounding or forecast)");
            return -1;
        }
        return 0;
    }
    char key[32];
    if (load_source(cfg, &cfg->weather.profile, source_key(cfg->weather.profile.kind, key, sizeof key), out) != 0) return -1;
    if (!cfg->weather.grib_3d) return 0;
    /* The 3-D field: the release point (x, y) is at the release's latitude and longitude. */
    const cfg_weather *wc = &cfg->weather;
    char err[512] = "";
    if (!cfg->release.has_geo) {
        config_error(cfg, "profile.grib_3d", "a 3-D field needs release.latitude_deg and release.longitude_deg");
    } else if (cli_grib_field_create(wc->profile.path, wc->grib_next, wc->time_fraction, cfg->release.latitude_deg,
                                     cfg->release.longitude_deg, cfg->release.position_m[0],
                                     cfg->release.position_m[1], grib_field, err, sizeof err) != CHUTE_OK) {
        config_error(cfg, wc->grib_next && strstr(err, wc->grib_next) ? "profile.grib_next" : "profile.grib", "%s",
                     err);
    } else {
        return 0;
    }
    chute_profile_destroy(*out);
    *out = NULL;
    return -1;
}

/* Altitudes of the first and last wind (thermo) levels; 0 levels: returns 0. */
static size_t wind_span(const chute_profile *p, double *lo, double *hi)
{
    size_t n = 0;
    chute_profile_get_wind(p, 0, NULL, NULL, NULL, &n);
    if (!n) return 0;
    double *z = malloc(n * sizeof *z);
    if (!z || chute_profile_get_wind(p, n, z, NULL, NULL, &n) != CHUTE_OK) {
        free(z);
        return 0;
    }
    *lo = z[0], *hi = z[n - 1];
    free(z);
    return n;
}

static size_t thermo_span(const chute_profile *p, double *lo, double *hi, double *t_top)
{
    size_t n = 0;
    chute_profile_get_thermo(p, 0, NULL, NULL, NULL, NULL, NULL, &n);
    if (!n) return 0;
    double *z = malloc(2 * n * sizeof *z);
    if (!z || chute_profile_get_thermo(p, n, z, z + n, NULL, NULL, NULL, &n) != CHUTE_OK) {
        free(z);
        return 0;
    }
    *lo = z[0], *hi = z[n - 1], *t_top = z[2 * n - 1];
    free(z);
    return n;
}

int weather_atmosphere(const cli_config *cfg, chute_atmosphere *a, const chute_profile *p)
{
    const cfg_weather *wc = &cfg->weather;
    if (given(cfg, "atmosphere.temperature_offset_K")) {
        if (cfg->atmosphere.model != CHUTE_ATMOSPHERE_US1976) {
            config_error(cfg, "atmosphere.temperature_offset_K", "only allowed with model: us1976");
            return -1;
        }
        if (chute_atmosphere_set_us1976_offset(a, wc->temperature_offset_K) != CHUTE_OK) {
            config_error(cfg, "atmosphere.temperature_offset_K", "%s", chute_atmosphere_last_error(a));
            return -1;
        }
    }
    if (cfg->atmosphere.model != CHUTE_ATMOSPHERE_PROFILE) return 0;
    if (chute_atmosphere_set_profile(a, p) != CHUTE_OK) {
        char key[32];
        config_error(cfg, "atmosphere.model", "model: profile: %s (%s)", chute_atmosphere_last_error(a),
                     source_key(wc->profile.kind, key, sizeof key));
        return -1;
    }
    double lo = 0.0, hi = 0.0, ttop;
    if (!thermo_span(p, &lo, &hi, &ttop)) return 0;
    double top = cfg->release.position_m[2];
    if (top > hi + 1.0)
        config_msg(cfg,
                "chute: note: the profile's temperatures end at %.6g m, below the release at %.6g m: above them the "
                "atmosphere is U.S. 1976 shifted to meet the highest level (docs/model.md)\n",
                hi, top);
    if (cfg->release.ground_altitude_m < lo - 1.0)
        config_msg(cfg, "chute: note: the profile's temperatures start at %.6g m, above the ground at %.6g m: the "
                        "lowest level's values hold below it\n",
                lo, cfg->release.ground_altitude_m);
    return 0;
}

/* wind.turbulence on the sampler: the field from the ground to above the release and the gust top. */
static int weather_turbulence(const cli_config *cfg, chute_wind *w)
{
    const cfg_weather *wc = &cfg->weather;
    /* severity: W20 (kt) and exceedance of MIL-F-8785C's light, moderate, severe */
    static const double sev_w20_kt[4] = {15.0, 15.0, 30.0, 45.0}, sev_poe[4] = {1e-2, 1e-2, 1e-3, 1e-5};
    int s = wc->turb_severity >= 0 && wc->turb_severity < 4 ? wc->turb_severity : 0;
    double w20 = 0.0, poe = 0.0;
    chute_wind_get_turbulence_standard(w, &w20, &poe); /* the library's defaults */
    if (s) w20 = sev_w20_kt[s] * (1852.0 / 3600.0), poe = sev_poe[s];
    if (!isnan(wc->turb_w20_m_s)) w20 = wc->turb_w20_m_s;
    if (!isnan(wc->turb_exceedance)) poe = wc->turb_exceedance;
    double top = cfg->release.position_m[2] > cfg->wind.z_top_m ? cfg->release.position_m[2] : cfg->wind.z_top_m;
    const char *key = "wind.turbulence";
    int rc = chute_wind_set_turbulence(w, wc->turb_model, cfg->release.ground_altitude_m, top + wc->turb_spacing_m,
                                       wc->turb_spacing_m);
    if (rc == CHUTE_OK) key = "wind.turbulence.w20_m_s", rc = chute_wind_set_turbulence_standard(w, w20, poe);
    if (rc == CHUTE_OK && !(isnan(wc->turb_sigma_h) && isnan(wc->turb_sigma_v) && isnan(wc->turb_len_h) &&
                            isnan(wc->turb_len_v))) {
        double sh, sv, lh, lv;
        chute_wind_get_turbulence_scales(w, NULL, &sh, &sv, &lh, &lv);
        key = "wind.turbulence.sigma_horizontal_m_s";
        rc = chute_wind_set_turbulence_scales(w, isnan(wc->turb_sigma_h) ? sh : wc->turb_sigma_h,
                                              isnan(wc->turb_sigma_v) ? sv : wc->turb_sigma_v,
                                              isnan(wc->turb_len_h) ? lh : wc->turb_len_h,
                                              isnan(wc->turb_len_v) ? lv : wc->turb_len_v);
    }
    if (rc == CHUTE_OK) key = "wind.turbulence.factor", rc = chute_wind_set_turbulence_factor(w, wc->turb_factor);
    if (rc != CHUTE_OK) {
        config_error(cfg, key, "%s", chute_wind_last_error(w));
        return -1;
    }
    return 0;
}

int weather_wind(const cli_config *cfg, chute_wind *w, const chute_profile *p, void *grib_field, int sampler)
{
    const cfg_weather *wc = &cfg->weather;
    if (grib_field && !wc->no_wind) {
        if (given(cfg, "wind.mean")) {
            config_error(cfg, "wind.mean", "give the mean wind as wind.mean or as a profile, not both");
            return -1;
        }
        if (chute_wind_set_mean_field(w, cli_grib_field_fn, grib_field) != CHUTE_OK ||
            chute_wind_set_mean_field_reason(w, cli_grib_field_reason) != CHUTE_OK ||
            /* the release is geographic (a 3-D field needs it): sampled at the body's own lat/lon */
            (cfg->release.has_geo && chute_wind_set_mean_field_geo(w, cli_grib_field_geo_fn) != CHUTE_OK)) {
            config_error(cfg, "profile.grib_3d", "%s", chute_wind_last_error(w));
            return -1;
        }
    } else if (p && !wc->no_wind) {
        if (given(cfg, "wind.mean")) {
            config_error(cfg, "wind.mean", "give the mean wind as wind.mean or as a profile, not both "
                                           "(profile.wind: false keeps only the profile's atmosphere)");
            return -1;
        }
        if (chute_wind_set_mean_profile(w, p) != CHUTE_OK) {
            char key[32];
            config_error(cfg, source_key(wc->profile.kind, key, sizeof key), "%s (profile.wind: false uses only its atmosphere)",
                         chute_wind_last_error(w));
            return -1;
        }
        double lo = 0.0, hi = 0.0;
        if (sampler && wind_span(p, &lo, &hi)) {
            double top = cfg->release.position_m[2];
            if (top > hi + 1.0)
                config_msg(cfg,
                        "chute: note: the profile's wind ends at %.6g m, below the release at %.6g m: its highest "
                        "level's wind holds above %.6g m\n",
                        hi, top, hi);
            if (cfg->release.ground_altitude_m < lo - 1.0)
                config_msg(cfg,
                        "chute: note: the profile's wind starts at %.6g m, above the ground at %.6g m: its lowest "
                        "level's wind holds below %.6g m\n",
                        lo, cfg->release.ground_altitude_m, lo);
        }
    }
    if (chute_wind_set_mean_direction_offset(w, wc->direction_offset_deg) != CHUTE_OK) {
        config_error(cfg, "wind.direction_offset_deg", "%s", chute_wind_last_error(w));
        return -1;
    }
    if (chute_wind_set_mean_speed_factor(w, wc->speed_factor) != CHUTE_OK) {
        config_error(cfg, "wind.speed_factor", "%s", chute_wind_last_error(w));
        return -1;
    }
    if (sampler && wc->pert_sd_m_s > 0.0) {
        double top = cfg->release.position_m[2] > cfg->wind.z_top_m ? cfg->release.position_m[2] : cfg->wind.z_top_m;
        if (chute_wind_set_perturbation(w, wc->pert_sd_m_s, wc->pert_correlation_m, wc->pert_spacing_m,
                                        cfg->release.ground_altitude_m, top + wc->pert_spacing_m) != CHUTE_OK) {
            config_error(cfg, "wind.perturbation", "%s", chute_wind_last_error(w));
            return -1;
        }
    }
    if (sampler && wc->turb_model != CHUTE_TURBULENCE_NONE && weather_turbulence(cfg, w) != 0) return -1;
    return 0;
}

int weather_gust_cover(const cli_config *cfg, const chute_sim *sim, chute_wind *sampler)
{
    int mode = CHUTE_GUST_NONE;
    double psi, d_l, z_top, z_bottom;
    chute_wind_get_gust(sampler, &mode, &psi, &d_l, &z_top, &z_bottom);
    if (mode == CHUTE_GUST_NONE) return 0;
    /* The highest body at release: the canopy, when there is one. */
    double top = cfg->release.position_m[2], pos[3], q[4], v[3], om[3];
    if (chute_sim_get_canopy_state(sim, pos, q, v, om) == CHUTE_OK && pos[2] > top) top = pos[2];
    if (!(top > z_top)) return 0;
    double k = ceil((top - z_top) / d_l);
    if (!cfg->weather.extend_gusts) {
        /* Blame the key the file gave: a release raised above case P's zones is the release's. */
        const char *key = "wind.gust.z_top_m";
        const char *rk = given(cfg, "release.altitude_m") ? "release.altitude_m"
                       : given(cfg, "release.position_m") ? "release.position_m" : NULL;
        if (!given(cfg, "wind.gust.z_top_m") && !given(cfg, "wind.gust") && rk) key = rk;
        /* A release so high that no gust zone can reach it (the library's altitude range):
         * raising z_top_m cannot help, the release altitude is wrong. (The run fails here, so
         * the sampler's zones may change.) */
        if (rk && chute_wind_set_gust(sampler, mode, psi, d_l, top, z_bottom) != CHUTE_OK) {
            config_error(cfg, rk, "the release (highest body at %.6g m) is above any gust zone the model takes: %s",
                         top, chute_wind_last_error(sampler));
            return -1;
        }
        config_error(cfg, key,
                     "the release (highest body at %.6g m) is above the top of the gust zones (%.6g m), where zone 0's "
                     "gust would hold at any height: set wind.gust.z_top_m >= %.6g (%.6g keeps the zones where they "
                     "are), or wind.gust.extend_to_release: true",
                     top, z_top, top, z_top + k * d_l);
        return -1;
    }
    if (chute_wind_set_gust(sampler, mode, psi, d_l, z_top + k * d_l, z_bottom) != CHUTE_OK) {
        config_error(cfg, "wind.gust.extend_to_release", "%s", chute_wind_last_error(sampler));
        return -1;
    }
    config_msg(cfg, "chute: note: wind.gust.extend_to_release: z_top_m raised from %.6g to %.6g m (%g more zones of %g m)\n",
            z_top, z_top + k * d_l, k, d_l);
    return 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/*
 * The nominal wind of an ensemble: the members' weighted mean wind vector at every altitude.
 * Each member is linear in east and north between its levels and holds beyond its ends (the
 * library's profile wind), so the mean is linear between the union of the members' levels
 * and holds beyond it: the table at those altitudes is the mean exactly, not a resampling.
 */
int weather_ensemble_mean(const cli_config *cfg, chute_wind *w, int say)
{
    const cfg_weather *wc = &cfg->weather;
    if (wc->nmembers == 0) return 0;
    double total = 0.0;
    for (size_t i = 0; i < wc->nmembers; i++) total += wc->members[i].weight;
    if (!(total > 0.0)) {
        config_error(cfg, "ensemble", "the weights must not all be 0 (the ensemble has no mean wind)");
        return -1;
    }
    size_t nm = wc->nmembers, nz = 0, cap = 0;
    chute_wind **mw = calloc(nm, sizeof *mw);
    double *z = NULL, *e = NULL, *n = NULL;
    int rc = mw ? 0 : -1;
    for (size_t i = 0; rc == 0 && i < nm; i++) {
        char key[64], err[256] = "";
        snprintf(key, sizeof key, "ensemble[%zu]", i);
        chute_profile *p = NULL;
        rc = load_source(cfg, &wc->members[i], key, &p);
        size_t k = 0;
        if (rc == 0) chute_profile_get_wind(p, 0, NULL, NULL, NULL, &k);
        if (rc == 0 && k == 0) {
            config_error(cfg, key, "the member has no wind levels");
            rc = -1;
        }
        if (rc == 0 && nz + k > cap) {
            cap = 2 * (nz + k);
            double *nzs = realloc(z, cap * sizeof *z);
            if (nzs) z = nzs;
            else rc = -1;
        }
        if (rc == 0 && chute_profile_get_wind(p, k, z + nz, NULL, NULL, &k) == CHUTE_OK) nz += k;
        if (rc == 0 && (chute_wind_create(&mw[i], err, sizeof err) != CHUTE_OK ||
                        chute_wind_set_mean_profile(mw[i], p) != CHUTE_OK)) {
            config_error(cfg, key, "%s", mw[i] ? chute_wind_last_error(mw[i]) : err);
            rc = -1;
        }
        chute_profile_destroy(p);
    }
    size_t m = 0;
    if (rc == 0) {
        qsort(z, nz, sizeof *z, cmp_double);
        for (size_t i = 0; i < nz; i++)
            if (m == 0 || z[i] > z[m - 1]) z[m++] = z[i];
        e = calloc(m, sizeof *e);
        n = calloc(m, sizeof *n);
        if (!e || !n) rc = -1;
    }
    for (size_t j = 0; rc == 0 && j < m; j++)
        for (size_t i = 0; i < nm; i++) {
            const double pos[3] = {0.0, 0.0, z[j]};
            double v[3];
            chute_wind_at(mw[i], pos, 0.0, v);
            e[j] += wc->members[i].weight / total * v[0];
            n[j] += wc->members[i].weight / total * v[1];
        }
    if (rc == 0 && chute_wind_set_mean_table(w, m, z, e, n, NULL) != CHUTE_OK) {
        config_error(cfg, "ensemble", "the members' mean wind: %s", chute_wind_last_error(w));
        rc = -1;
    } else if (rc == 0 && say) {
        config_msg(cfg, "chute: note: the nominal wind of an ensemble is its members' weighted mean wind "
                        "(give --sample i for a sample's member)\n");
    }
    if (rc != 0 && (!mw || !z || !e || !n)) config_msg(cfg, "chute: out of memory\n");
    for (size_t i = 0; mw && i < nm; i++) chute_wind_destroy(mw[i]);
    free(mw);
    free(z);
    free(e);
    free(n);
    return rc;
}

int weather_mc(const cli_config *cfg, chute_mc *mc)
{
    const cfg_weather *wc = &cfg->weather;
    if (wc->nmembers == 0) return 0;
    if (given(cfg, "wind.mean") || (wc->profile.kind != CFG_SRC_NONE && !wc->no_wind))
        config_msg(cfg, "chute: note: with an ensemble, each sample's mean wind is its member's, the nominal's the "
                        "members' mean (wind.mean or the profile's wind is not used)\n");
    chute_profile **m = calloc(wc->nmembers, sizeof *m);
    double *wts = malloc(wc->nmembers * sizeof *wts);
    int rc = m && wts ? 0 : -1;
    if (rc) config_msg(cfg, "chute: out of memory\n");
    for (size_t i = 0; rc == 0 && i < wc->nmembers; i++) {
        char key[64];
        snprintf(key, sizeof key, "ensemble[%zu]", i);
        rc = load_source(cfg, &wc->members[i], key, &m[i]);
        wts[i] = wc->members[i].weight;
    }
    if (rc == 0 && chute_mc_set_wind_ensemble(mc, wc->nmembers, (const chute_profile *const *)m, wts) != CHUTE_OK) {
        config_error(cfg, "ensemble", "%s", chute_mc_last_error(mc));
        rc = -1;
    }
    for (size_t i = 0; m && i < wc->nmembers; i++) chute_profile_destroy(m[i]);
    free(m);
    free(wts);
    return rc;
}
