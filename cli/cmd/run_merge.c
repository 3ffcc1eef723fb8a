/*
 * `chute merge SHARD...`: the outputs of a whole Monte Carlo run from the shard
 * files of `chute mc --shard K/N` (shard.h). The shards must be of one run (the same
 * fingerprint, seed and sample count: fingerprint.h) and together hold every sample exactly
 * once; the config is read again (from the path the shards name, or --config), the --set
 * options the shards record are applied to it again in their order, and it must still give
 * the shards' fingerprint. The result arrays are then those of the single run, and the
 * same writer as `chute mc` (mc_write_all) makes the same files.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "terrain_cfg.h"
#include "args.h"
#include "build.h"
#include "stability.h"
#include "commands.h"
#include "fingerprint.h"
#include "interrupt.h"
#include "run_scale.h"
#include "shard.h"
#include "stream.h"

_Static_assert(SHARD_MAX_SETS == ARGS_MAX_SETS, "a shard records every --set a command takes");

static void usage(FILE *f)
{
    fputs("usage: chute merge SHARD... [--out DIR] [--config CONFIG] [--quiet]\n"
          "                   [--stream [--stream-block B] [--subsample K]]\n"
          "\n"
          "Writes the outputs of a whole Monte Carlo run (landings.csv, summary.json, plots, geo files:\n"
          "the same bytes as `chute mc` run at once) from the shard files `chute mc --shard K/N` wrote.\n"
          "\n"
          "  SHARD         shard files (shard-K-of-N.samples), in any order; together every sample once\n"
          "  --out DIR     output directory (default outputs.dir of the config, or chute-out)\n"
          "  --config CONFIG  the config the shards were run with, when its path as the shards name it\n"
          "                (relative to where they ran) does not lead to it from here\n"
          "  --quiet       accepted for symmetry with chute mc (merging draws no progress bar)\n"
          "  --stream      memory flat in N: read the shards in blocks of B samples (--stream-block)\n"
          "                and write the files of `chute mc --stream` (the same bytes; plots and geo files\n"
          "                of the first K samples, --subsample). Needs shards whose records are in index\n"
          "                order, as chute mc --shard writes them\n"
          "\n"
          "The --set options the shards were run with (recorded in them) are applied again.\n"
          "Refuses shards of different runs (config, --set, seed, sample count, library: the fingerprint),\n"
          "overlapping shards and missing samples, naming the files. Exit status: 0 success,\n"
          "1 the merged run has no statistics or a file could not be written, 2 bad usage or shards.\n",
          f);
}

typedef struct shard_in {
    const char *name;
    FILE *f;
    shard_header h;
} shard_in;

static int by_first(const void *a, const void *b)
{
    const shard_in *x = *(shard_in *const *)a, *y = *(shard_in *const *)b;
    return x->h.first < y->h.first ? -1 : x->h.first > y->h.first;
}

/* Overlaps and gaps of the shards' ranges, named. 0 or -1 (printed). */
static int check_ranges(shard_in *s, size_t n, size_t samples)
{
    shard_in **v = malloc(n * sizeof *v);
    if (!v) return -1;
    for (size_t i = 0; i < n; i++) v[i] = &s[i];
    qsort(v, n, sizeof *v, by_first);
    int bad = 0;
    size_t next = 0; /* first sample not covered by the ranges so far */
    const shard_in *last = NULL;
    for (size_t i = 0; i < n; i++) {
        const shard_header *h = &v[i]->h;
        if (h->count == 0) continue;
        if (h->first > next) {
            fprintf(stderr, "chute merge: samples %zu .. %zu are missing (in none of the shards given)\n", next,
                    h->first - 1);
            bad = 1;
        } else if (h->first < next && last) {
            size_t end = h->first + h->count < next ? h->first + h->count : next;
            fprintf(stderr, "chute merge: %s and %s overlap: both hold samples %zu .. %zu\n", last->name, v[i]->name,
                    h->first, end - 1);
            bad = 1;
        }
        if (h->first + h->count > next) next = h->first + h->count, last = v[i];
    }
    if (next < samples) {
        fprintf(stderr, "chute merge: samples %zu .. %zu are missing (in none of the shards given)\n", next,
                samples - 1);
        bad = 1;
    }
    free(v);
    return bad ? -1 : 0;
}

/*
 * --stream: the shards in index order, each read in blocks into the streamed writer (stream.h),
 * so that memory does not grow with N; the files are those of `chute mc --stream`.
 */
static int merge_streamed(shard_in *s, size_t n, const cli_opts *o, const cli_config *cfg, cli_model *m)
{
    shard_in **v = malloc(n * sizeof *v);
    if (!v) return EXIT_RUN_FAILED;
    for (size_t i = 0; i < n; i++) v[i] = &s[i];
    qsort(v, n, sizeof *v, by_first);
    stream_writer *w = NULL;
    int exit_code = EXIT_RUN_FAILED, cancelled = 0;
    if (interrupt_before_run("merge") || stream_writer_open(&w, o, cfg, args_out_dir(o, cfg)) != 0) goto done;
    const size_t block = stream_writer_block_size(w);
    for (size_t k = 0; k < n && !cancelled; k++) {
        const shard_header *h = &v[k]->h;
        size_t lineno = h->lines;
        for (size_t done_n = 0; done_n < h->count; done_n += block) {
            if (interrupt_requested()) {
                cancelled = 1;
                break;
            }
            size_t cnt = h->count - done_n < block ? h->count - done_n : block;
            if (shard_read_next(v[k]->f, v[k]->name, stream_writer_block(w), h->first + done_n, cnt, &lineno, NULL) != 0) {
                exit_code = EXIT_USAGE;
                goto done;
            }
            if (stream_writer_take(w, h->first + done_n, cnt) != 0) goto done;
        }
        if (!cancelled && fgetc(v[k]->f) != EOF) {
            fprintf(stderr, "chute merge: %s:%zu: more records than its range %zu .. %zu holds\n", v[k]->name,
                    lineno + 1, h->first, h->first + h->count - 1);
            exit_code = EXIT_USAGE;
            goto done;
        }
    }
    if (cancelled) {
        fprintf(stderr, "chute merge: interrupted (%s): nothing written\n", interrupt_name());
        goto done;
    }
    int threads = 0;
    chute_mc_get_effective_threads(m->mc, &threads);
    run_info info = {"mc", threads, CHUTE_OK, o->sets, o->nsets, NULL, NULL, m->sim, stability_json_last}; /* the shards' --set options into summary.json */
    exit_code = stream_writer_finish(w, m->mc, &info, 0, 0.0, 0);
done:
    stream_writer_close(w);
    free(v);
    return exit_code;
}

int cmd_merge(int argc, char **argv)
{
    interrupt_install();
    size_t n = 0;
    cli_opts stream; /* --out, --config, --quiet, --stream, --stream-block, --subsample */
    shard_in *s = calloc((size_t)argc, sizeof *s);
    const char **names = calloc((size_t)argc, sizeof *names);
    if (!s || !names) {
        free(s);
        free(names);
        return EXIT_RUN_FAILED;
    }
    int exit_code = args_parse_files("merge", argc, argv, OPT_FILES | OPT_OUT | OPT_CONFIG_FILE | OPT_QUIET | OPT_STREAM,
                                     usage, &stream, names, &n);
    for (size_t i = 0; i < n; i++) s[i].name = names[i];
    free(names);
    if (exit_code >= 0) {
        free(s);
        return exit_code;
    }
    exit_code = EXIT_USAGE;
    const char *out = stream.out, *config = stream.config_option;
    if (n == 0) {
        fprintf(stderr, "chute merge: no shard files given (see chute merge --help)\n");
        goto done;
    }
    for (size_t i = 0; i < n; i++) {
        if (!(s[i].f = fopen(s[i].name, "r"))) {
            fprintf(stderr, "chute merge: cannot open %s: ", s[i].name);
            perror(NULL);
            goto done;
        }
        if (shard_read_header(s[i].f, s[i].name, &s[i].h) != 0) {
            fclose(s[i].f);
            s[i].f = NULL;
            goto done;
        }
        if (i > 0 && shard_same_run(s[0].name, &s[0].h, s[i].name, &s[i].h) != 0) goto done;
        if (i > 0 && ((s[0].h.config == NULL) != (s[i].h.config == NULL) ||
                      (s[0].h.config && strcmp(s[0].h.config, s[i].h.config) != 0))) {
            fprintf(stderr, "chute merge: %s was run with the config %s, %s with %s\n", s[0].name,
                    s[0].h.config ? s[0].h.config : "(built-in default)", s[i].name,
                    s[i].h.config ? s[i].h.config : "(built-in default)");
            goto done;
        }
    }
    if (check_ranges(s, n, s[0].h.samples) != 0) goto done;

    /* The config, read again with the shards' --set options: it must be the shards' (the same
     * fingerprint). Format-1 shards do not record them: none is applied. */
    cli_opts o;
    memset(&o, 0, sizeof o);
    const shard_header *with_sets = NULL;
    for (size_t i = 0; i < n && !with_sets; i++)
        if (shard_has_sets(&s[i].h)) with_sets = &s[i].h;
    for (size_t i = 0; with_sets && i < with_sets->nsets && i < ARGS_MAX_SETS; i++) o.sets[o.nsets++] = with_sets->sets[i];
    o.config = config ? config : s[0].h.config;
    o.samples = s[0].h.samples, o.has_samples = 1;
    o.seed = s[0].h.seed, o.has_seed = 1;
    o.out = out;
    cli_config cfg;
    if (args_load_config(&o, &cfg) != 0) {
        config_free(&cfg);
        goto done;
    }
    cli_model m;
    mc_results r;
    out_dir d;
    memset(&r, 0, sizeof r);
    memset(&d, 0, sizeof d);
    unsigned char *have = NULL;
    char fp[FINGERPRINT_HEX];
    if (build_model(&cfg, 1, &m) != 0) goto done_cfg;
    /* summary.json's "stability", as the one-shot run writes it (the shards' config is this one). */
    cli_stability stab;
    stability_check(&cfg, &m, &stab);
    if (fingerprint_compute(&cfg, m.mc, fp) != 0) goto done_model;
    if (strcmp(fp, s[0].h.fingerprint) != 0) {
        fprintf(stderr, "chute merge: the config %s with ", config_name(&cfg));
        if (with_sets) shard_print_sets(stderr, with_sets);
        else fputs("no --set", stderr);
        fprintf(stderr, " gives the fingerprint %s here, the shards were run with %s: it, a file it names or chute "
                        "changed since (or give the shards' config with --config)%s\n",
                fp, s[0].h.fingerprint,
                with_sets ? "" : "; these shard files are of format 1 (chute-samples 1), which does not record the "
                                 "--set options: shards run with --set must be run again with this chute");
        goto done_model;
    }
    if (stream.stream) {
        o.stream = 1, o.stream_block = stream.stream_block;
        o.subsample = stream.subsample, o.has_subsample = stream.has_subsample;
        exit_code = merge_streamed(s, n, &o, &cfg, &m);
        goto done_model;
    }
    exit_code = EXIT_RUN_FAILED;
    if (results_alloc(&r, cfg.samples) != 0 || !(have = calloc(cfg.samples ? cfg.samples : 1, 1))) goto done_model;
    r.extra_columns = s[0].h.extra_columns;
    r.terrain_columns = terrain_cfg_active(&cfg);
    exit_code = EXIT_USAGE;
    for (size_t i = 0; i < n; i++) {
        shard_read rd;
        if (shard_read_records(s[i].f, s[i].name, &s[i].h, &r, 0, have, &rd) != 0) goto done_model;
        if (rd.torn) fprintf(stderr, "chute merge: %s: the last record is damaged (cut short)\n", s[i].name);
        if (rd.duplicates) {
            fprintf(stderr, "chute merge: %s holds sample %zu twice\n", s[i].name, rd.dup_first);
            goto done_model;
        }
        size_t lacking = 0, first_lacking = 0;
        for (size_t k = s[i].h.first; k < s[i].h.first + s[i].h.count; k++)
            if (!have[k] && lacking++ == 0) first_lacking = k;
        if (lacking) {
            fprintf(stderr, "chute merge: %s lacks %zu of the samples of its range %zu .. %zu (the first: %zu)\n",
                    s[i].name, lacking, s[i].h.first, s[i].h.first + s[i].h.count - 1, first_lacking);
            goto done_model;
        }
    }
    exit_code = EXIT_RUN_FAILED;
    results_count_status(&r);
    r.wall_s = 0; /* the shards' run times are theirs: a merge runs no sample */
    if (interrupt_before_run("merge") || mc_open_outputs(&d, args_out_dir(&o, &cfg)) != 0) goto done_model;
    int threads = 0;
    chute_mc_get_effective_threads(m.mc, &threads);
    /* The shards' --set options go into summary.json, as a one-shot run's do. */
    run_info info = {"mc", threads, CHUTE_OK, o.sets, o.nsets, NULL, NULL, m.sim, stability_json_last};
    exit_code = mc_write_all(&d, &r, &cfg, m.mc, &info);
done_model:
    out_dir_close(&d);
    results_free(&r);
    free(have);
    model_free(&m);
done_cfg:
    config_free(&cfg);
done:
    for (size_t i = 0; i < n; i++) {
        if (s[i].f) fclose(s[i].f);
        shard_header_free(&s[i].h);
    }
    free(s);
    return exit_code;
}
