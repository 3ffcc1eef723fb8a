/*
 * `chute sensitivity`: which uncertain input of a config drives the landing scatter
 * (docs/cli.md; estimators in docs/model.md, "Sensitivity", and include/chute/sensitivity.h).
 *
 * Sobol (default): the pick-freeze scheme on the library's per-group seeds. Matrix A is the
 * config's run (seed s), B the run with seed s_B = s + 0x9E3779B97F4A7C15 (mod 2^64), and for
 * each group g (every input with a spread, and the random wind as one group "gusts") AB_g is
 * the run with seed s and group g's seed s_B: sample i of AB_g has the value of g of sample i
 * of B and all else of A. (k + 2) N descents. Rows where any matrix's sample failed are left
 * out of every estimate (the estimator needs the same rows throughout).
 * SRC (--method src): the config's N samples only; the landings regressed on the drawn
 * inputs (chute_mc_sample_inputs). The gusts are no column (no single value per sample), so
 * their share is inside 1 - R^2.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "args.h"
#include "build.h"
#include "commands.h"
#include "interrupt.h"
#include "limits.h"
#include "mcexec.h"
#include "outfile.h"
#include "progress.h"
#include "sensitivity.h"

#define SEED_B_OFFSET UINT64_C(0x9E3779B97F4A7C15)
#define GROUP_NONE (-2)
#define GROUP_WIND (-1)

static void usage(FILE *f)
{
    char samples[32], seed[32];
    args_key_default("samples", samples, sizeof samples);
    args_key_default("seed", seed, sizeof seed);
    fprintf(f,
            "usage: chute sensitivity [CONFIG] [--method sobol|src] [--out DIR] [--samples N] [--seed S]\n"
            "                         [--threads T] [--quiet] [--memory-limit SIZE]\n"
            "\n"
            "Which uncertain input drives the landing scatter: the share of the variance of landing x,\n"
            "landing y, the radial miss from the target and, when the config has zones, of landing in one\n"
            "(0/1: the share of P(in zone)'s variance) due to each input of the config's uncertain\n"
            "table with a spread, and to the random wind (gusts, perturbation, ensemble member) as one\n"
            "group \"gusts\".\n"
            "\n"
            "  --method sobol  first-order (Saltelli 2010) and total (Jansen) Sobol indices with\n"
            "                  delta-method standard errors, by pick-freeze on the library's per-input\n"
            "                  seeds. COST: (k + 2) N descents for k uncertain groups (default)\n"
            "  --method src    screening: standardised regression coefficients and R^2 of a linear\n"
            "                  fit on the drawn inputs; N descents. The gusts cannot be regressed on:\n"
            "                  their share is in 1 - R^2 (with the nonlinear and interaction parts)\n"
            "  --samples N     rows N of each matrix (default the config's samples, else %s)\n"
            "  --seed S        seed of matrix A (B takes S + 0x9E3779B97F4A7C15); default %s\n"
            "  --out DIR, --threads T, --quiet, --memory-limit SIZE  as for chute mc\n"
            "\n"
            "Prints the table and writes sensitivity.json, sensitivity.svg (bar chart) and report.html.\n"
            "Exit status: 0 success, 1 run failed or interrupted, 2 bad usage or config.\n",
            samples, seed);
}

static const char *const sens_set[] = {"sensitivity.json", "sensitivity.svg", "report.html", NULL};

/* Does the input vary, and does it have a nonzero spread? */
static int input_given(const chute_mc *mc, int k, int *zero_spread)
{
    int dist = CHUTE_DIST_NONE;
    double a = 0, b = 0;
    if (chute_mc_get_input(mc, k, &dist, &a, &b) != CHUTE_OK || dist == CHUTE_DIST_NONE) return 0;
    *zero_spread = dist == CHUTE_DIST_NORMAL ? !(b > 0) : !(b > a);
    return 1;
}

/* A random wind: gusts, a perturbation or an ensemble member differ between samples. */
static int wind_is_random(const cli_model *m)
{
    int mode = CHUTE_GUST_NONE;
    double psi = 0, sd = 0;
    size_t members = 0;
    if (m->wind && chute_wind_get_gust(m->wind, &mode, &psi, NULL, NULL, NULL) == CHUTE_OK && mode != CHUTE_GUST_NONE &&
        psi > 0)
        return 1;
    if (m->wind && chute_wind_get_perturbation(m->wind, &sd, NULL, NULL, NULL, NULL) == CHUTE_OK && sd > 0) return 1;
    int turb = CHUTE_TURBULENCE_NONE;
    if (m->wind && chute_wind_get_turbulence(m->wind, &turb, NULL, NULL, NULL) == CHUTE_OK && turb != CHUTE_TURBULENCE_NONE)
        return 1;
    return chute_mc_get_ensemble_size(m->mc, &members) == CHUTE_OK && members > 1;
}

/* One matrix: seed for everything, group g from seed_b. Landings into x, y; ok per row. */
static int run_matrix(chute_mc *mc, mc_results *r, int quiet, const char *label, uint64_t seed, int g,
                      uint64_t seed_b, double *x, double *y, unsigned char *ok)
{
    int rc = chute_mc_set_seed(mc, seed);
    if (rc == CHUTE_OK && g == GROUP_WIND) rc = chute_mc_set_wind_seed(mc, seed_b);
    if (rc == CHUTE_OK && g >= 0) rc = chute_mc_set_input_seed(mc, g, seed_b);
    if (rc != CHUTE_OK) {
        fprintf(stderr, "chute sensitivity: %s\n", chute_mc_last_error(mc));
        return rc;
    }
    rc = mcexec_run(mc, r, quiet, label);
    chute_mc_clear_wind_seed(mc);
    chute_mc_clear_input_seed(mc, -1);
    if (rc != CHUTE_OK) return rc;
    for (size_t i = 0; i < r->n; i++) {
        x[i] = r->x[i], y[i] = r->y[i];
        ok[i] = ok[i] && r->status[i] == CHUTE_SAMPLE_OK;
    }
    return CHUTE_OK;
}

/* 1 if (x, y) is inside any of the study's zones (the even-odd rule of summary.json's counts). */
static double in_zone(const sens_study *s, double x, double y)
{
    for (size_t z = 0; z < s->nzones; z++) {
        size_t k = 0;
        if (chute_stats_count_in_polygon(1, &x, &y, s->zones[z].n, s->zones[z].x, s->zones[z].y, 0.0, 0.0, &k) ==
                CHUTE_OK &&
            k)
            return 1.0;
    }
    return 0.0;
}

/* Output o (0 x, 1 y, 2 miss, 3 in a zone) of the used rows of matrix (x, y). */
static void output_of(const sens_study *s, size_t n, const double *x, const double *y, const unsigned char *ok,
                      int o, double *out)
{
    size_t j = 0;
    for (size_t i = 0; i < n; i++) {
        if (!ok[i]) continue;
        out[j++] = o == 0   ? x[i]
                   : o == 1 ? y[i]
                   : o == 2 ? hypot(x[i] - s->target[0], y[i] - s->target[1])
                            : in_zone(s, x[i], y[i]);
    }
}

static void mean_var(size_t n, const double *a, const double *b, double *mean, double *var)
{
    double m = 0, v = 0;
    for (size_t j = 0; j < n; j++) m += a[j] + (b ? b[j] : 0);
    const double cnt = (double)n * (b ? 2 : 1);
    m /= cnt;
    for (size_t j = 0; j < n; j++) v += (a[j] - m) * (a[j] - m) + (b ? (b[j] - m) * (b[j] - m) : 0);
    *mean = m;
    *var = v / (cnt - 1);
}

/* The matrices of the groups to run: a list of group indices (GROUP_WIND or an input). */
typedef struct plan {
    int n;
    int group[SENS_MAX_GROUPS];  /* per entry of s->g: GROUP_WIND, the input, or GROUP_NONE (not run) */
} plan;

static int sobol(chute_mc *mc, sens_study *s, const plan *p, int quiet)
{
    const size_t n = s->samples;
    int nrun = 0;
    for (int g = 0; g < p->n; g++) nrun += p->group[g] != GROUP_NONE;
    const int nmat = 2 + nrun;
    double *x = malloc((size_t)nmat * n * sizeof *x), *y = malloc((size_t)nmat * n * sizeof *y);
    double *fa = malloc(n * sizeof *fa), *fb = malloc(n * sizeof *fb), *fab = malloc(n * sizeof *fab);
    unsigned char *ok = malloc(n);
    mc_results r;
    memset(&r, 0, sizeof r);
    int rc = CHUTE_E_NOMEM;
    if (!x || !y || !fa || !fb || !fab || !ok || results_alloc(&r, n) != 0) {
        fprintf(stderr, "chute sensitivity: out of memory for %zu samples\n", n);
        goto done;
    }
    memset(ok, 1, n);
    char label[48];
    snprintf(label, sizeof label, "A 1/%d ", nmat);
    if ((rc = run_matrix(mc, &r, quiet, label, s->seed_a, GROUP_NONE, 0, x, y, ok)) != CHUTE_OK) goto done;
    snprintf(label, sizeof label, "B 2/%d ", nmat);
    if ((rc = run_matrix(mc, &r, quiet, label, s->seed_b, GROUP_NONE, 0, x + n, y + n, ok)) != CHUTE_OK) goto done;
    int m = 2;
    for (int g = 0; g < p->n; g++) {
        if (p->group[g] == GROUP_NONE) continue;
        snprintf(label, sizeof label, "AB[%.20s] %d/%d ", s->g[g].name, m + 1, nmat);
        rc = run_matrix(mc, &r, quiet, label, s->seed_a, p->group[g], s->seed_b, x + (size_t)m * n, y + (size_t)m * n, ok);
        if (rc != CHUTE_OK) goto done;
        m++;
    }
    s->descents = (size_t)nmat * n;
    size_t rows = 0;
    for (size_t i = 0; i < n; i++) rows += ok[i];
    s->rows = rows;
    for (int o = 0; o < s->nout; o++) {
        if (rows < 2) break;
        output_of(s, n, x, y, ok, o, fa);
        output_of(s, n, x + n, y + n, ok, o, fb);
        mean_var(rows, fa, fb, &s->mean[o], &s->variance[o]);
        s->ok[o] = 1;
        m = 2;
        for (int g = 0; g < p->n; g++) {
            sens_group *G = &s->g[g];
            if (p->group[g] == GROUP_NONE) continue; /* zero spread: 0 exactly (its AB is A) */
            output_of(s, n, x + (size_t)m * n, y + (size_t)m * n, ok, o, fab);
            m++;
            if (chute_sensitivity_sobol(rows, fa, fb, fab, &G->first[o], &G->first_se[o], &G->total[o],
                                        &G->total_se[o]) != CHUTE_OK)
                s->ok[o] = 0; /* constant output (e.g. miss with every sample on one point) */
        }
    }
    rc = CHUTE_OK;
done:
    results_free(&r);
    free(x), free(y), free(fa), free(fb), free(fab), free(ok);
    return rc;
}

static int src(chute_mc *mc, sens_study *s, const plan *p, int quiet)
{
    const size_t n = s->samples, nin = (size_t)chute_mc_input_count();
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y), *out = malloc(n * sizeof *out);
    double *X = malloc(n * nin * sizeof *X), *coef = malloc(nin * sizeof *coef);
    unsigned char *ok = malloc(n);
    mc_results r;
    memset(&r, 0, sizeof r);
    int rc = CHUTE_E_NOMEM;
    if (!x || !y || !out || !X || !coef || !ok || results_alloc(&r, n) != 0) {
        fprintf(stderr, "chute sensitivity: out of memory for %zu samples\n", n);
        goto done;
    }
    memset(ok, 1, n);
    if ((rc = run_matrix(mc, &r, quiet, "", s->seed_a, GROUP_NONE, 0, x, y, ok)) != CHUTE_OK) goto done;
    s->descents = n;
    size_t rows = 0;
    /* The regressors: the inputs with a spread (in plan order), for the used rows. */
    int cols[SENS_MAX_GROUPS], ncols = 0;
    for (int g = 0; g < p->n; g++)
        if (p->group[g] >= 0) cols[ncols++] = g;
    for (size_t i = 0; i < n; i++) {
        if (!ok[i]) continue;
        double v[64];
        chute_mc_sample_inputs(mc, i, v, sizeof v / sizeof v[0], NULL);
        for (int c = 0; c < ncols; c++) X[rows * (size_t)ncols + (size_t)c] = v[p->group[cols[c]]];
        rows++;
    }
    s->rows = rows;
    for (int o = 0; o < s->nout && ncols > 0; o++) {
        output_of(s, n, x, y, ok, o, out);
        if (rows < 2) break;
        mean_var(rows, out, NULL, &s->mean[o], &s->variance[o]);
        if (chute_sensitivity_src(rows, (size_t)ncols, X, (size_t)ncols, out, coef, &s->r2[o]) != CHUTE_OK) continue;
        s->ok[o] = 1;
        for (int c = 0; c < ncols; c++) s->g[cols[c]].first[o] = coef[c];
    }
    for (int c = 0; c < ncols; c++) s->g[cols[c]].regressed = 1;
    rc = CHUTE_OK;
done:
    results_free(&r);
    free(x), free(y), free(out), free(X), free(coef), free(ok);
    return rc;
}

int cmd_sensitivity(int argc, char **argv)
{
    interrupt_install();
    cli_opts o;
    int rc = args_parse("sensitivity", argc, argv,
                        OPT_CONFIG | OPT_OUT | OPT_SAMPLES | OPT_SEED | OPT_THREADS | OPT_QUIET | OPT_MEMORY | OPT_METHOD,
                        usage, &o);
    if (rc >= 0) return rc;
    int method = SENS_SOBOL;
    if (o.method && strcmp(o.method, "src") == 0) method = SENS_SRC;
    else if (o.method && strcmp(o.method, "sobol") != 0) {
        fprintf(stderr, "chute sensitivity: --method: expected sobol or src, got '%s' (see chute sensitivity --help)\n",
                o.method);
        return EXIT_USAGE;
    }
    cli_config cfg;
    if (args_load_config(&o, &cfg) != 0) {
        config_free(&cfg);
        return EXIT_USAGE;
    }
    cli_model m;
    out_dir d;
    memset(&d, 0, sizeof d);
    int exit_code = EXIT_USAGE;
    if (build_model(&cfg, 1, &m) != 0) goto done_cfg;

    static sens_study s; /* large; one per process */
    memset(&s, 0, sizeof s);
    s.method = method;
    s.samples = cfg.samples;
    s.seed_a = cfg.seed;
    s.seed_b = cfg.seed + SEED_B_OFFSET;
    s.target[0] = cfg.target.x_m, s.target[1] = cfg.target.y_m;
    s.nzones = cfg.plan.nzones;
    s.zones = cfg.plan.zones;
    s.nout = s.nzones ? SENS_NOUT : SENS_IN_ZONE;
    plan p = {0, {0}};
    if (wind_is_random(&m)) {
        s.g[p.n].name = "gusts";
        p.group[p.n++] = GROUP_WIND;
    }
    for (int k = 0; k < chute_mc_input_count() && p.n < SENS_MAX_GROUPS; k++) {
        int zero = 0;
        if (!input_given(m.mc, k, &zero)) continue;
        s.g[p.n].name = chute_mc_input_name(k);
        s.g[p.n].zero_spread = zero;
        p.group[p.n++] = zero ? GROUP_NONE : k;
    }
    s.ngroups = p.n;
    int nrun = 0;
    for (int g = 0; g < p.n; g++) nrun += p.group[g] != GROUP_NONE;
    if (nrun == 0) {
        fprintf(stderr, "chute sensitivity: nothing is uncertain in %s: no gusts, no wind perturbation or ensemble, "
                        "and no input of `uncertain` with a spread\n", cfg.path ? cfg.path : "the default config");
        goto done_model;
    }
    /* Arrays: x and y of every matrix, plus one set of result columns. */
    const double per_sample = (method == SENS_SOBOL ? (nrun + 2) * 17.0 : 17.0 + 8.0 * chute_mc_input_count()) +
                              (double)RESULTS_BYTES_PER_SAMPLE;
    if (limit_check_memory(&cfg, per_sample, o.memory_limit) != 0) goto done_model;
    exit_code = EXIT_RUN_FAILED;
    if (interrupt_before_run("sensitivity") || out_dir_open(&d, args_out_dir(&o, &cfg), sens_set) != 0) goto done_model;
    if (!o.quiet && method == SENS_SOBOL)
        fprintf(stderr, "chute sensitivity: %d groups, %zu rows: (k + 2) N = %zu descents\n", nrun, s.samples,
                (size_t)(nrun + 2) * s.samples);
    char desc[128];
    config_describe(&cfg, desc, sizeof desc);
    s.desc = desc;
    double t0 = now_s();
    rc = method == SENS_SOBOL ? sobol(m.mc, &s, &p, o.quiet) : src(m.mc, &s, &p, o.quiet);
    s.wall_s = now_s() - t0;
    if (rc == CHUTE_E_CANCELLED) {
        fprintf(stderr, "chute sensitivity: interrupted (%s): nothing written\n", interrupt_name());
        goto done_model;
    }
    if (rc != CHUTE_OK) goto done_model;
    if (s.rows < 3) {
        fprintf(stderr, "chute sensitivity: only %zu of %zu rows landed in every matrix: no indices\n", s.rows,
                s.samples);
        goto done_model;
    }
    out_file of;
    FILE *f = out_begin(&d, &of, "sensitivity.json");
    if (f) {
        sens_write_json(f, &s);
        out_end(&d, &of);
    }
    if (f && cfg.outputs.plots && (f = out_begin(&d, &of, "sensitivity.svg")) != NULL) {
        sens_write_svg(f, &s);
        out_end(&d, &of);
    }
    int write_rc = out_commit(&d);
    sens_print_table(stdout, &s);
    if (write_rc == 0) {
        printf("wrote");
        for (size_t i = 0; i < d.nfiles; i++) printf(" %s/%s", d.path, d.files[i]);
        printf("\n");
        exit_code = EXIT_OK;
    }
done_model:
    out_dir_close(&d);
    model_free(&m);
done_cfg:
    config_free(&cfg);
    return exit_code;
}
