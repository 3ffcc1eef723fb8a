/*
 * libchute_config - the chute tool's YAML configuration as a library (optional component,
 * needs libyaml; pkg-config chute-config; docs/api.md, "Configuration files"). Installed as
 * <chute/config.h>; <chute_config.h>, the spelling of 1.0-1.2, still works (a one-line include
 * of this header, deprecated).
 *
 * One implementation of the config format serves the `chute` program, the Python package
 * and any embedder: a file loaded here builds exactly the simulation and Monte Carlo run
 * that `chute mc FILE` runs, so landings agree to the bit. Errors never print: they go to
 * errbuf (constructors) or chute_config_last_error (setters), naming the key and, for
 * files, file:line:column ("case.yaml:12:5: wind.gust.psi_m_s: must be >= 0, got -1"); all the
 * messages of a failed call are kept (newline-separated, up to 8 KiB), nothing is printed.
 *
 * Conventions are libchute's (chute/common.h): status codes, constructors with errbuf,
 * one thread per handle.
 */
#ifndef CHUTE_CONFIG_H
#define CHUTE_CONFIG_H

#include <chute/chute.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct chute_config chute_config;

/**
 * Loads a config file over the built-in default (reference case P); path NULL gives the
 * default itself. Relative paths inside the file (CSV tables, soundings, GRIB files) are
 * resolved against the file's directory. CHUTE_E_IO: the file cannot be read; CHUTE_E_PARSE:
 * anything wrong in it (errbuf says what and where).
 */
CHUTE_API int chute_config_load(const char *path, chute_config **out, char *errbuf, size_t errbuf_size);
CHUTE_API void chute_config_destroy(chute_config *cfg);
/**
 * The message of the last failed load or set on cfg; else, when the config cannot be built,
 * why (what chute_config_get_* fail with); "" when neither. Valid until the next set.
 */
CHUTE_API const char *chute_config_last_error(const chute_config *cfg);

/**
 * Overrides one key after loading, as `chute ... --set key=value` does: key is a dotted path
 * ("wind.gust.psi_m_s", "release.position_m", "uncertain.payload_mass_kg.sd"; a list such as
 * network.bridles is set whole), value is YAML flow text ("4",
 * "[1, 2, 0]", "3d", "{distribution: normal, mean: 1000, sd: 20}"). The value is checked
 * exactly as if it were in the file, the rules between keys included; the message names the
 * override ("--set wind.gust.psi_m_s=-1: wind.gust.psi_m_s: must be >= 0, got -1"), and a
 * refused value leaves the config as it was (CHUTE_E_INVALID_ARG). A relative path in value
 * starts in the current directory (those in the file, in its directory). Invalidates handles got
 * from chute_config_get_* before the call.
 */
CHUTE_API int chute_config_set(chute_config *cfg, const char *key, const char *value);

/**
 * Lend the handles of the config: the base simulation (mean wind, release state set), the
 * wind sampler (mean wind + gusts) and the Monte Carlo run (samples, seed, threads, uncertain
 * inputs, weather hooks set). chute_config_load and each chute_config_set build them; these
 * getters only read cfg (they change nothing in it, so several may run at once). The handles
 * belong to cfg: valid until chute_config_set or chute_config_destroy; the caller may change
 * their settings (threads, progress, bound columns) but must not destroy them. A config the
 * library refuses when they are built fails here (CHUTE_E_INVALID_ARG, the handle NULL), and
 * chute_config_last_error says why from the load or set that built it on (unless a later set
 * failed: then that set's message).
 */
CHUTE_API int chute_config_get_sim(chute_config *cfg, chute_sim **sim);
CHUTE_API int chute_config_get_wind(chute_config *cfg, chute_wind **wind);
CHUTE_API int chute_config_get_mc(chute_config *cfg, chute_mc **mc);

/** The resolved output directory (outputs.dir, default "chute-out"); borrowed, valid as above. */
CHUTE_API int chute_config_get_output_dir(const chute_config *cfg, const char **dir);

#ifdef __cplusplus
}
#endif
#endif
