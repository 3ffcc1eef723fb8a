/* Command-line options: see args.h. */
#include "args.h"
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "config_value.h"
#include "limits.h"
#include "progress.h"
#include "schema.h"

static int bad(const char *cmd, const char *opt, const char *what, const char *got)
{
    fprintf(stderr, "chute %s: %s: expected %s, got '%s' (see chute %s --help)\n", cmd, opt, what, got, cmd);
    return EXIT_USAGE;
}

/*
 * An option that sets a config key (--samples sets samples): the same conversion and the
 * same range as the key, which are the library's for its settings.
 */
static int key_option(const char *cmd, const char *opt, const char *key, const char *val, const char *extra,
                      uint64_t *out)
{
    const cfg_key *k = schema_find(key);
    char what[128] = "a whole number";
    if (k && cv_option_whole(k, val, out, what, sizeof what) == 0) return 0;
    if (extra) strncat(what, extra, sizeof what - strlen(what) - 1);
    return bad(cmd, opt, what, val);
}

void args_key_default(const char *key, char *buf, size_t size)
{
    const cfg_key *k = schema_find(key);
    double v = 0;
    buf[0] = '\0';
    if (!k || chute_param_get_info(schema_param(k), &v, NULL, NULL, NULL) != CHUTE_OK) return;
    snprintf(buf, size, "%.15g", v);
}

void args_key_bounds(const char *key, char *buf, size_t size)
{
    const cfg_key *k = schema_find(key);
    buf[0] = '\0';
    if (k) schema_bounds_text(k, buf, size);
}

/* A decimal number as the config takes them (no hex, finite, no underflow to 0). */
static int to_double(const char *s, double *out) { return cv_decimal(s, out) == 0 ? 0 : -1; }

/*
 * The options, parsed by getopt_long: long names may be abbreviated to any unambiguous
 * prefix, `--` ends the options (what follows is positional), short options cluster (-qn 50).
 * Each command's table holds only the options it allows, so that an abbreviation is matched
 * against those alone and an option of another command is an unknown option.
 */
enum { ID_BASE = 256, ID_HELP = 255, ID_VERSION = 254 }; /* getopt vals: ID_BASE + index in opt_defs */

static const struct opt_def {
    const char *name;
    unsigned flag;
    int takes_value;
    char short_name; /* 0: long only */
} opt_defs[] = {
    {"out", OPT_OUT, 1, 'o'},          {"samples", OPT_SAMPLES, 1, 'n'}, {"seed", OPT_SEED, 1, 0},
    {"threads", OPT_THREADS, 1, 'j'},  {"quiet", OPT_QUIET, 0, 'q'},     {"sample", OPT_SAMPLE, 1, 0},
    {"step", OPT_STEP, 1, 0},          {"from", OPT_RANGE, 1, 0},        {"to", OPT_RANGE, 1, 0},
    {"memory-limit", OPT_MEMORY, 1, 0}, {"method", OPT_METHOD, 1, 0},    {"until", OPT_UNTIL, 1, 0},
    {"set", OPT_SET, 1, 0},            {"sweep", OPT_SWEEP, 1, 0},       {"shard", OPT_SHARD, 1, 0},
    {"checkpoint", OPT_CHECKPOINT, 1, 0}, {"resume", OPT_CHECKPOINT, 0, 0},
    {"stream", OPT_STREAM, 0, 0}, {"stream-block", OPT_STREAM, 1, 0}, {"subsample", OPT_STREAM, 1, 0},
    /* --progress goes with --quiet: every command that draws a progress bar takes both. */
    {"progress", OPT_QUIET, 1, 0}, {"progress-interval", OPT_QUIET, 1, 0},
    {"config", OPT_CONFIG_FILE, 1, 0},
};
#define NDEFS (sizeof opt_defs / sizeof opt_defs[0])

void args_print_version(FILE *f) { fprintf(f, "chute %s (libchute %s)\n", CHUTE_VERSION_STRING, chute_version()); }

/* The allowed options whose name starts with the len bytes of name: count, and the exact match if any. */
static size_t prefix_matches(const struct option *lo, const char *name, size_t len, char *list, size_t size)
{
    size_t n = 0;
    if (list && size) list[0] = '\0';
    for (const struct option *x = lo; x->name; x++) {
        if (strncmp(x->name, name, len) != 0) continue;
        if (strlen(x->name) == len) return 1;
        if (list && size) {
            size_t used = strlen(list);
            snprintf(list + used, size - used, "%s--%s", n ? ", " : "", x->name);
        }
        n++;
    }
    return n;
}

/* The message for what getopt_long refused (it prints nothing itself: opterr = 0). */
static int refused(const char *cmd, const struct option *lo, int c, int opt, const char *arg)
{
    if (c == ':') { /* a missing value */
        if (opt >= ID_BASE) fprintf(stderr, "chute %s: --%s needs a value\n", cmd, opt_defs[opt - ID_BASE].name);
        else {
            const char *lname = "";
            for (size_t k = 0; k < NDEFS; k++)
                if (opt_defs[k].short_name == opt) lname = opt_defs[k].name;
            fprintf(stderr, "chute %s: -%c (--%s) needs a value\n", cmd, opt, lname);
        }
        return EXIT_USAGE;
    }
    if (opt >= ID_BASE) { /* --flag=value */
        fprintf(stderr, "chute %s: --%s takes no value\n", cmd, opt_defs[opt - ID_BASE].name);
        return EXIT_USAGE;
    }
    if (opt == ID_HELP || opt == ID_VERSION) {
        fprintf(stderr, "chute %s: --%s takes no value\n", cmd, opt == ID_HELP ? "help" : "version");
        return EXIT_USAGE;
    }
    if (opt > 0) {
        fprintf(stderr, "chute %s: unknown option '-%c' (see chute %s --help)\n", cmd, opt, cmd);
        return EXIT_USAGE;
    }
    /* A long option that is unknown, or a prefix of several. */
    const char *name = arg && arg[0] == '-' && arg[1] == '-' ? arg + 2 : arg ? arg : "";
    const char *eq = strchr(name, '=');
    size_t len = eq ? (size_t)(eq - name) : strlen(name);
    char list[512];
    if (prefix_matches(lo, name, len, list, sizeof list) > 1)
        fprintf(stderr, "chute %s: ambiguous option '--%.*s': %s (see chute %s --help)\n", cmd, (int)len, name, list,
                cmd);
    else
        fprintf(stderr, "chute %s: unknown option '--%.*s' (see chute %s --help)\n", cmd, (int)len, name, cmd);
    return EXIT_USAGE;
}

static int positional(const char *cmd, unsigned allowed, const char *a, cli_opts *o, const char **files, size_t *nfiles)
{
    if (files && (allowed & OPT_FILES)) {
        files[(*nfiles)++] = a;
        return -1;
    }
    if (!(allowed & OPT_CONFIG)) {
        fprintf(stderr, "chute %s: unexpected argument '%s' (see chute %s --help)\n", cmd, a, cmd);
        return EXIT_USAGE;
    }
    if (o->config) {
        fprintf(stderr, "chute %s: only one config file, got '%s' and '%s'\n", cmd, o->config, a);
        return EXIT_USAGE;
    }
    o->config = a;
    return -1;
}

static int one_option(const char *cmd, const struct opt_def *d, const char *val, cli_opts *o);

/* After a command's own --help text: what every command takes, and its short options. */
static void usage_footer(FILE *f, unsigned allowed)
{
    fputs("\nOptions of every command: -h, --help (this text), -V, --version (program and library versions).\n"
          "Long options may be shortened to any unambiguous prefix (--sam 50); -- ends the options.\n",
          f);
    int any = 0;
    for (size_t k = 0; k < NDEFS; k++) {
        if (!opt_defs[k].short_name || !(allowed & opt_defs[k].flag)) continue;
        fprintf(f, "%s-%c = --%s", any++ ? ", " : "Short options: ", opt_defs[k].short_name, opt_defs[k].name);
    }
    if (any) fputs("\n", f);
    if (allowed & OPT_QUIET)
        fprintf(f, "Progress on stderr: --progress MODE, one of auto (the default: bar on a terminal, lines\n"
                   "otherwise), bar (one line redrawn in place), lines (a plain line every --progress-interval S\n"
                   "seconds, default %g, and at the end), none (as --quiet).\n",
                PROGRESS_INTERVAL_DEFAULT_S);
}

int args_parse_files(const char *cmd, int argc, char **argv, unsigned allowed, usage_fn usage, cli_opts *o,
                     const char **files, size_t *nfiles)
{
    memset(o, 0, sizeof *o);
    if (nfiles) *nfiles = 0;
    /* --set goes with a config: every command that reads one takes overrides of it. --quiet
     * is common to every command (one that draws no progress has nothing to leave out), so
     * that a script can pass the same options to each; the progress modes only to those that
     * draw one. */
    unsigned allowed_here = allowed | ((allowed & OPT_CONFIG) ? OPT_SET : 0) | OPT_QUIET;
    struct option lo[NDEFS + 3];
    char shorts[2 * NDEFS + 8] = "-:hV"; /* '-': positional arguments in order; ':': a missing value is ':' */
    size_t n = 0, ns = strlen(shorts);
    for (size_t k = 0; k < NDEFS; k++) {
        if (!(allowed_here & opt_defs[k].flag)) continue;
        if (opt_defs[k].flag == OPT_QUIET && !(allowed & OPT_QUIET) && strcmp(opt_defs[k].name, "quiet") != 0) continue;
        lo[n++] = (struct option){opt_defs[k].name, opt_defs[k].takes_value ? required_argument : no_argument, NULL,
                                  ID_BASE + (int)k};
        if (opt_defs[k].short_name) {
            shorts[ns++] = opt_defs[k].short_name;
            if (opt_defs[k].takes_value) shorts[ns++] = ':';
        }
    }
    lo[n++] = (struct option){"help", no_argument, NULL, ID_HELP};
    lo[n++] = (struct option){"version", no_argument, NULL, ID_VERSION};
    lo[n] = (struct option){NULL, 0, NULL, 0};
    shorts[ns] = '\0';

    progress_set_mode(PROGRESS_AUTO);
    progress_set_interval(PROGRESS_INTERVAL_DEFAULT_S);
    opterr = 0;
    optind = 0; /* a full restart of getopt's state: the parser runs more than once a process */
    int c, rc;
    while ((c = getopt_long(argc, argv, shorts, lo, NULL)) != -1) {
        if (c == 1) {
            if ((rc = positional(cmd, allowed, optarg, o, files, nfiles)) >= 0) return rc;
            continue;
        }
        if (c == '?' || c == ':') return refused(cmd, lo, c, optopt, optind > 0 && optind <= argc ? argv[optind - 1] : NULL);
        if (c == 'h' || c == ID_HELP) {
            usage(stdout);
            usage_footer(stdout, allowed_here);
            return EXIT_OK;
        }
        if (c == 'V' || c == ID_VERSION) {
            args_print_version(stdout);
            return EXIT_OK;
        }
        const struct opt_def *d = NULL;
        if (c >= ID_BASE) d = &opt_defs[c - ID_BASE];
        else
            for (size_t k = 0; k < NDEFS && !d; k++)
                if (opt_defs[k].short_name == c && (allowed_here & opt_defs[k].flag)) d = &opt_defs[k];
        if (!d) return refused(cmd, lo, '?', c, NULL);
        if ((rc = one_option(cmd, d, d->takes_value ? optarg : NULL, o)) >= 0) return rc;
    }
    for (int i = optind; i < argc; i++) /* after -- */
        if ((rc = positional(cmd, allowed, argv[i], o, files, nfiles)) >= 0) return rc;
    return -1;
}

int args_parse(const char *cmd, int argc, char **argv, unsigned allowed, usage_fn usage, cli_opts *o)
{
    return args_parse_files(cmd, argc, argv, allowed, usage, o, NULL, NULL);
}

/* A whole number 0 .. hi of a whole option value ("12"; no sign, no spaces). 0 or -1. */
static int whole(const char *val, unsigned long long lo, unsigned long long hi, unsigned long long *out)
{
    char *end;
    errno = 0;
    if (!(val[0] >= '0' && val[0] <= '9')) return -1;
    unsigned long long v = strtoull(val, &end, 10);
    if (*end != '\0' || errno == ERANGE || v < lo || v > hi) return -1;
    *out = v;
    return 0;
}

/* One option and its value (NULL for a flag): -1 to go on, or EXIT_USAGE after the message. */
static int one_option(const char *cmd, const struct opt_def *d, const char *val, cli_opts *o)
{
    char opt[40];
    snprintf(opt, sizeof opt, "--%s", d->name);
    const char *name = d->name;
    uint64_t u = 0;
    if (strcmp(name, "out") == 0) {
        if (!val[0]) return bad(cmd, opt, "a directory", val);
        o->out = val;
    } else if (strcmp(name, "config") == 0) {
        if (!val[0]) return bad(cmd, opt, "a file name", val);
        o->config_option = val;
    } else if (strcmp(name, "samples") == 0) {
        if (key_option(cmd, opt, "samples", val, NULL, &u) != 0) return EXIT_USAGE;
        o->samples = (size_t)u;
        o->has_samples = 1;
    } else if (strcmp(name, "seed") == 0) {
        if (key_option(cmd, opt, "seed", val, NULL, &u) != 0) return EXIT_USAGE;
        o->seed = u;
        o->has_seed = 1;
    } else if (strcmp(name, "threads") == 0) {
        if (key_option(cmd, opt, "threads", val, " (0 = all processors)", &u) != 0) return EXIT_USAGE;
        o->threads = (int)u;
        o->has_threads = 1;
    } else if (strcmp(name, "quiet") == 0) {
        o->quiet = 1;
        progress_set_mode(PROGRESS_NONE);
    } else if (strcmp(name, "progress") == 0) {
        int mode = progress_mode_parse(val);
        if (mode < 0) return bad(cmd, opt, "none, bar, lines or auto", val);
        o->progress = mode;
        progress_set_mode(mode);
        o->quiet = mode == PROGRESS_NONE;
    } else if (strcmp(name, "progress-interval") == 0) {
        double s = 0;
        if (to_double(val, &s) != 0 || !(s >= 0.1 && s <= 86400))
            return bad(cmd, opt, "seconds between progress lines, 0.1 .. 86400", val);
        progress_set_interval(s);
    } else if (strcmp(name, "sample") == 0) {
        /* Any sample a run can have: 0 .. the largest sample count - 1. */
        const cfg_key *k = schema_find("samples");
        uint64_t lo = 0, hi = 0;
        if (k) cv_whole_range(k, &lo, &hi);
        char what[96];
        snprintf(what, sizeof what, "a sample index 0 .. %llu", (unsigned long long)(hi ? hi - 1 : 0));
        unsigned long long v = 0;
        if (hi == 0 || whole(val, 0, hi - 1, &v) != 0) return bad(cmd, opt, what, val);
        o->sample = (size_t)v;
        o->has_sample = 1;
    } else if (strcmp(name, "step") == 0) {
        if (to_double(val, &o->step) != 0 || !(o->step > 0)) return bad(cmd, opt, "a step in metres > 0", val);
        o->has_step = 1;
    } else if (strcmp(name, "memory-limit") == 0) {
        if (limit_parse_size(val, &o->memory_limit) != 0)
            return bad(cmd, opt, "a size in bytes, or with K, M, G, T (powers of 1024)", val);
    } else if (strcmp(name, "method") == 0) {
        o->method = val;
    } else if (strcmp(name, "until") == 0) {
        o->until = val;
    } else if (strcmp(name, "set") == 0 || strcmp(name, "sweep") == 0) {
        int set = name[1] == 'e';
        const char *eqv = strchr(val, '=');
        if (!eqv || eqv == val) return bad(cmd, opt, set ? "key=value" : "key=v1,v2,... or key=lo:hi:n", val);
        if (set && o->nsets == ARGS_MAX_SETS) return bad(cmd, opt, "at most " "64" " of them", val);
        if (!set && o->nsweeps == ARGS_MAX_SWEEPS) return bad(cmd, opt, "one or two of them (a grid)", val);
        if (set) o->sets[o->nsets++] = val;
        else o->sweeps[o->nsweeps++] = val;
    } else if (strcmp(name, "shard") == 0) {
        /* K/N, 1 <= K <= N: shard K of N equal contiguous ranges (shard.h). */
        char *end1 = NULL, *end2 = NULL;
        errno = 0;
        unsigned long long k = val[0] >= '0' && val[0] <= '9' ? strtoull(val, &end1, 10) : 0;
        unsigned long long n = end1 && *end1 == '/' && end1[1] >= '0' && end1[1] <= '9' ? strtoull(end1 + 1, &end2, 10) : 0;
        if (!end2 || *end2 != '\0' || errno == ERANGE || k < 1 || n < 1 || k > n)
            return bad(cmd, opt, "K/N with 1 <= K <= N, e.g. 2/8", val);
        o->shard_k = (size_t)k, o->shard_n = (size_t)n, o->has_shard = 1;
    } else if (strcmp(name, "checkpoint") == 0) {
        if (!val[0]) return bad(cmd, opt, "a file name", val);
        o->checkpoint = val;
    } else if (strcmp(name, "resume") == 0) {
        o->resume = 1;
    } else if (strcmp(name, "stream") == 0) {
        o->stream = 1;
    } else if (strcmp(name, "stream-block") == 0 || strcmp(name, "subsample") == 0) {
        /* Whole numbers: a block of 1 .. 2^24 samples, a subsample of 0 .. 10^8. */
        int block = name[1] == 't';
        unsigned long long v = 0;
        if (whole(val, block ? 1 : 0, block ? 16777216ULL : 100000000ULL, &v) != 0)
            return bad(cmd, opt, block ? "a block size 1 .. 16777216 samples" : "a sample count 0 .. 100000000", val);
        if (block) o->stream_block = (size_t)v;
        else o->subsample = (size_t)v, o->has_subsample = 1;
        o->stream = 1; /* either implies --stream */
    } else if (strcmp(name, "from") == 0) {
        if (to_double(val, &o->from) != 0) return bad(cmd, opt, "an altitude in metres", val);
        o->has_from = 1;
    } else {
        if (to_double(val, &o->to) != 0) return bad(cmd, opt, "an altitude in metres", val);
        o->has_to = 1;
    }
    return -1;
}

int args_apply_set(cli_config *cfg, const char *key_value)
{
    const char *eq = strchr(key_value, '=');
    char key[256], label[1024];
    size_t n = eq ? (size_t)(eq - key_value) : strlen(key_value);
    snprintf(key, sizeof key, "%.*s", (int)(n < sizeof key ? n : sizeof key - 1), key_value);
    snprintf(label, sizeof label, "--set %s", key_value);
    return config_set(cfg, key, eq ? eq + 1 : "", label);
}

int args_load_config(const cli_opts *o, cli_config *cfg)
{
    if (config_default(cfg) != 0) return -1;
    if (o->config && config_load(cfg, o->config) != 0) return -1;
    /* --set after the file, in order, each checked as the file's keys are (config_set.c). */
    for (size_t i = 0; i < o->nsets; i++)
        if (args_apply_set(cfg, o->sets[i]) != 0) return -1;
    /* Keys that need each other (a heading and a speed) may come in separate --set: checked
     * once all are in (a sweep's own keys come later: point_config checks after them). */
    if (o->nsweeps == 0 && config_overrides_done(cfg) != 0) return -1;
    /* An option wins over the file's key, and so does the blame for its value. */
    if (o->has_samples) cfg->samples = o->samples;
    if (o->has_seed) cfg->seed = o->seed;
    if (o->has_threads) cfg->threads = o->threads;
    if ((o->has_samples && config_add_option_mark(cfg, "samples", "--samples") != 0) ||
        (o->has_seed && config_add_option_mark(cfg, "seed", "--seed") != 0) ||
        (o->has_threads && config_add_option_mark(cfg, "threads", "--threads") != 0)) {
        fprintf(stderr, "chute: out of memory\n");
        return -1;
    }
    return 0;
}

const char *args_out_dir(const cli_opts *o, const cli_config *cfg)
{
    return o->out ? o->out : cfg->outputs.dir ? cfg->outputs.dir : "chute-out";
}
