/*
 * Sample files and fingerprints (issue 14), the parts the end-to-end tests cannot reach
 * exhaustively: every double (subnormals, -0, DBL_MAX, random bit patterns) comes back from
 * a shard file with the same bits (NaN as a NaN); a record cut at any byte is a torn last
 * record, never a wrong value; a changed record before the end is an error; the shard
 * ranges cover the samples exactly once; the --set options come back as given (any byte
 * but NUL, in order), a format-1 file (without them) is still read, and two headers whose
 * options differ are not of one run; and the fingerprint changes with what changes results
 * (seed, samples, a config value) but not with the thread count.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "build.h"
#include "fingerprint.h"
#include "shard.h"
#include "test_util.h"

static double *col(mc_results *r, int c)
{
    double *const cols[11] = {r->x, r->y, r->t, r->speed, r->alpha, r->step, r->t_drogue, r->t_deploy,
                              r->t_ls, r->t_full, r->riser};
    return cols[c];
}

/* --set options with what the escaping must carry: spaces, commas, brackets, quotes, a
 * backslash, "\\x" as text, a newline, a tab, DEL and UTF-8. */
static const char *const awkward_sets[] = {
    "wind.gust.psi_m_s=4",
    "zones=[{name: \"DZ \\\"a\\\\b\\\", 1\", points_m: [[-5, -5], [5, -5], [5, 5]]}]",
    "wind.mean=[3,\n 1, 0]\t# \\x41 \x7f \xc3\xa9",
    "release.position_m=[0, 0, 1500]",
};

static shard_header header(size_t first, size_t count)
{
    shard_header h;
    memset(&h, 0, sizeof h);
    memcpy(h.fingerprint, "0123456789abcdef0123456789abcdef", FINGERPRINT_HEX);
    snprintf(h.library, sizeof h.library, "%s", chute_version());
    h.config = "dir with space/run.yaml";
    h.samples = 1000, h.seed = 18446744073709551615ull, h.first = first, h.count = count, h.columns = 11;
    h.extra_columns = 1;
    h.nsets = sizeof awkward_sets / sizeof awkward_sets[0];
    h.sets = awkward_sets;
    return h;
}

/* n samples of awkward values into r (which holds samples 0 .. n-1). */
static void fill(mc_results *r, size_t n)
{
    static const double special[] = {0.0, -0.0, DBL_MIN, -DBL_MIN, DBL_MAX, -DBL_MAX, 4.9406564584124654e-324,
                                     1.0 / 3.0, -2.5e-310, 1e300, NAN, INFINITY, -INFINITY};
    rng g = {42};
    for (size_t i = 0; i < n; i++) {
        r->status[i] = (int32_t)(i % (size_t)chute_sample_status_count());
        if (r->status[i] == CHUTE_SAMPLE_NOT_RUN) r->status[i] = CHUTE_SAMPLE_OK;
        for (int c = 0; c < 11; c++) {
            double v;
            if ((i * 11 + (size_t)c) < sizeof special / sizeof special[0]) v = special[i * 11 + (size_t)c];
            else {
                uint64_t b = rng_next(&g);
                memcpy(&v, &b, sizeof v); /* any bit pattern: NaNs, infinities, subnormals included */
            }
            col(r, c)[i] = v;
        }
    }
}

static void same_bits(const mc_results *a, mc_results *b, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(a->status[i], b->status[i]);
        for (int c = 0; c < 11; c++) {
            double x = col((mc_results *)a, c)[i], y = col(b, c)[i];
            if (isnan(x)) assert_true(isnan(y));
            else assert_memory_equal(&x, &y, sizeof x);
        }
    }
}

/* Writes header + records of r into a memory file; *len gets its size. */
static char *write_file(const shard_header *h, const mc_results *r, size_t *len)
{
    char *buf = NULL;
    FILE *f = open_memstream(&buf, len);
    assert_non_null(f);
    assert_int_equal(shard_write_header(f, h), 0);
    assert_int_equal(shard_write_records(f, r, h->first, 0, r->n), 0);
    assert_int_equal(fclose(f), 0);
    return buf;
}

static int read_back(const char *text, size_t len, mc_results *r, shard_read *rd, shard_header *h)
{
    FILE *f = fmemopen((void *)text, len, "r");
    assert_non_null(f);
    unsigned char *have = calloc(r->n, 1);
    int rc = shard_read_header(f, "mem", h);
    if (rc == 0) rc = shard_read_records(f, "mem", h, r, h->first, have, rd);
    fclose(f);
    free(have);
    return rc;
}

static void exact_round_trip(void **state)
{
    (void)state;
    enum { N = 400 };
    mc_results a, b;
    assert_int_equal(results_alloc(&a, N), 0);
    assert_int_equal(results_alloc(&b, N), 0);
    fill(&a, N);
    shard_header h = header(300, N), got;
    size_t len = 0;
    char *text = write_file(&h, &a, &len);
    shard_read rd;
    assert_int_equal(read_back(text, len, &b, &rd, &got), 0);
    assert_int_equal(rd.records, N);
    assert_false(rd.torn);
    assert_string_equal(got.fingerprint, h.fingerprint);
    assert_string_equal(got.config, h.config);
    assert_true(got.seed == h.seed && got.first == 300 && got.count == N && got.samples == 1000);
    assert_int_equal(got.extra_columns, 1);
    assert_int_equal(got.version, 2);
    assert_int_equal(got.nsets, h.nsets);
    for (size_t i = 0; i < h.nsets; i++) assert_string_equal(got.sets[i], h.sets[i]);
    assert_int_equal(got.lines, 11 + h.nsets); /* magic .. columns, the sets, end */
    same_bits(&a, &b, N);
    shard_header_free(&got);
    free(text);
    results_free(&a);
    results_free(&b);
}

/* The file cut at every byte of its last record: a torn record, the others intact. */
static void torn_at_any_byte(void **state)
{
    (void)state;
    enum { N = 5 };
    mc_results a, b;
    assert_int_equal(results_alloc(&a, N), 0);
    fill(&a, N);
    shard_header h = header(0, N), got;
    size_t len = 0;
    char *text = write_file(&h, &a, &len);
    size_t last = len - 1;
    while (last > 0 && text[last - 1] != '\n') last--; /* start of the last record */
    for (size_t cut = last + 1; cut < len; cut++) {
        assert_int_equal(results_alloc(&b, N), 0);
        shard_read rd;
        assert_int_equal(read_back(text, cut, &b, &rd, &got), 0);
        assert_true(rd.torn);
        assert_int_equal(rd.records, N - 1);
        assert_int_equal((size_t)rd.good_end, last);
        same_bits(&a, &b, N - 1);
        assert_int_equal(b.status[N - 1], CHUTE_SAMPLE_NOT_RUN); /* not filled: it runs again */
        shard_header_free(&got);
        results_free(&b);
    }
    /* A changed character anywhere in a record before the last: an error. */
    size_t second = 0;
    for (size_t i = 0, lines = 0; i < len; i++)
        if (text[i] == '\n' && ++lines == 12 + h.nsets) { second = i + 1; break; }
    assert_true(second > 0);
    for (size_t i = second; text[i] != '\n'; i++) {
        char save = text[i];
        text[i] = save == '1' ? '2' : '1';
        assert_int_equal(results_alloc(&b, N), 0);
        shard_read rd;
        assert_int_equal(read_back(text, len, &b, &rd, &got), -1);
        shard_header_free(&got);
        results_free(&b);
        text[i] = save;
    }
    /* A changed header line that still reads (samples 1000 -> 2000): the check line refuses it. */
    char *p = strstr(text, "samples 1000");
    assert_non_null(p);
    p[8] = '2';
    assert_int_equal(results_alloc(&b, N), 0);
    shard_read rd;
    assert_int_equal(read_back(text, len, &b, &rd, &got), -1);
    results_free(&b);
    free(text);
    results_free(&a);
}

static void ranges_cover_once(void **state)
{
    (void)state;
    static const size_t ns[] = {1, 2, 7, 241, 1000, 1000003};
    for (size_t a = 0; a < sizeof ns / sizeof ns[0]; a++) {
        for (size_t k = 1; k <= 17 && k <= ns[a]; k++) {
            size_t next = 0, lo = SIZE_MAX, hi = 0;
            for (size_t i = 1; i <= k; i++) {
                size_t first, count;
                shard_range(ns[a], i, k, &first, &count);
                assert_true(first == next); /* contiguous, in order, no overlap */
                next = first + count;
                if (count < lo) lo = count;
                if (count > hi) hi = count;
            }
            assert_true(next == ns[a]);
            assert_true(hi - lo <= 1 && lo >= 1);
        }
    }
}

static void fingerprint_tracks_results(void **state)
{
    (void)state;
    char base[FINGERPRINT_HEX], other[FINGERPRINT_HEX];
    cli_config cfg;
    cli_model m;
    assert_int_equal(config_default(&cfg), 0);
    cfg.samples = 10;
    assert_int_equal(build_model(&cfg, 1, &m), 0);
    assert_int_equal(fingerprint_compute(&cfg, m.mc, base), 0);
    assert_int_equal(strlen(base), 32);
    cfg.threads = 7; /* how a run is executed changes nothing */
    assert_int_equal(fingerprint_compute(&cfg, m.mc, other), 0);
    assert_string_equal(base, other);
    model_free(&m);
    struct { const char *what; size_t samples; uint64_t seed; double psi; } v[] = {
        {"samples", 11, 1, NAN}, {"seed", 10, 2, NAN}, {"psi", 10, 1, 8.5}};
    double psi0 = cfg.wind.psi_m_s;
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        cfg.samples = v[i].samples, cfg.seed = v[i].seed, cfg.wind.psi_m_s = isnan(v[i].psi) ? psi0 : v[i].psi;
        assert_int_equal(build_model(&cfg, 1, &m), 0);
        assert_int_equal(fingerprint_compute(&cfg, m.mc, other), 0);
        if (strcmp(base, other) == 0) fail_msg("the fingerprint does not change with %s", v[i].what);
        model_free(&m);
    }
    config_free(&cfg);
}

/* Every byte but NUL, alone and in runs, comes back from the escaped text; the text is one
 * line of printable ASCII (and the bytes >= 0x80 as they are). Malformed escapes are refused. */
static void escape_round_trip(void **state)
{
    (void)state;
    char in[512];
    size_t n = 0;
    for (int c = 1; c < 256; c++) in[n++] = (char)c;
    for (int c = 1; c < 256; c += 37) in[n++] = '\\', in[n++] = (char)c, in[n++] = 'x';
    in[n] = '\0';
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    assert_non_null(f);
    shard_escape(f, in);
    assert_int_equal(fclose(f), 0);
    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)buf[i];
        assert_true(c >= 0x20 && c != 0x7f); /* no newline, no control byte */
    }
    assert_int_equal(shard_unescape(buf), 0);
    assert_string_equal(buf, in);
    free(buf);
    static const char *const bad[] = {"a\\", "a\\n", "\\x4", "\\xg0", "\\x00", "\\X41", "\\q"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char t[16];
        snprintf(t, sizeof t, "%s", bad[i]);
        if (shard_unescape(t) == 0) fail_msg("'%s' unescaped", bad[i]);
    }
}

/* A config path with a newline, a backslash and a control byte survives the header (escaped as
 * a set line: one line, then the same bytes). */
static void config_path_round_trip(void **state)
{
    (void)state;
    enum { N = 3 };
    mc_results a, b;
    assert_int_equal(results_alloc(&a, N), 0);
    assert_int_equal(results_alloc(&b, N), 0);
    fill(&a, N);
    shard_header h = header(0, N), got;
    h.samples = N;
    h.config = "runs/odd\nname\\with\x01" "bytes.yaml";
    size_t len = 0;
    char *text = write_file(&h, &a, &len);
    assert_non_null(strstr(text, "config runs/odd\\x0aname\\\\with\\x01bytes.yaml\n"));
    shard_read rd;
    assert_int_equal(read_back(text, len, &b, &rd, &got), 0);
    assert_string_equal(got.config, h.config);
    assert_int_equal(rd.records, N);
    same_bits(&a, &b, N);
    shard_header_free(&got);
    free(text);
    results_free(&a);
    results_free(&b);
}

/* A format-2 header whose config path holds a malformed escape (its check line right): refused. */
static void config_path_bad_escape(void **state)
{
    (void)state;
    static const char *const bad[] = {"a\\q.yaml", "a\\x0.yaml", "a\\x00.yaml", "trailing\\"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char head[512];
        int n = snprintf(head, sizeof head,
                         "chute-samples 2\nfingerprint 0123456789abcdef0123456789abcdef\nlibrary %s\nconfig %s\nsets 0\n"
                         "samples 3\nseed 1\nrange 0 3\nextra_columns 0\ncolumns 11\n",
                         chute_version(), bad[i]);
        assert_true(n > 0 && (size_t)n < sizeof head);
        char text[600];
        int m = snprintf(text, sizeof text, "%send %08x\n", head, (unsigned)fingerprint_fnv32(head, (size_t)n));
        FILE *f = fmemopen(text, (size_t)m, "r");
        assert_non_null(f);
        shard_header h;
        if (shard_read_header(f, "mem", &h) == 0) fail_msg("config '%s' with a malformed escape was read", bad[i]);
        fclose(f);
    }
}

/* The header of chute-samples 1 (chute 1.2.0: no sets lines), made here with its check line. */
static char *format1_file(const shard_header *h, const mc_results *r, size_t *len)
{
    char head[1024];
    int n = snprintf(head, sizeof head,
                     "chute-samples 1\nfingerprint %s\nlibrary %s\nconfig %s\nsamples %zu\nseed %llu\nrange %zu %zu\n"
                     "extra_columns %d\ncolumns 11\n",
                     h->fingerprint, h->library, h->config, h->samples, (unsigned long long)h->seed, h->first,
                     h->count, h->extra_columns);
    assert_true(n > 0 && (size_t)n < sizeof head);
    char *buf = NULL;
    FILE *f = open_memstream(&buf, len);
    assert_non_null(f);
    fprintf(f, "%send %08x\n", head, (unsigned)fingerprint_fnv32(head, (size_t)n));
    assert_int_equal(shard_write_records(f, r, h->first, 0, r->n), 0);
    assert_int_equal(fclose(f), 0);
    return buf;
}

static void old_format_and_sets(void **state)
{
    (void)state;
    enum { N = 7 };
    mc_results a, b;
    assert_int_equal(results_alloc(&a, N), 0);
    assert_int_equal(results_alloc(&b, N), 0);
    fill(&a, N);
    shard_header h = header(10, N), got;
    size_t len = 0;
    char *text = format1_file(&h, &a, &len);
    shard_read rd;
    assert_int_equal(read_back(text, len, &b, &rd, &got), 0);
    assert_int_equal(got.version, 1);
    assert_int_equal(got.nsets, 0);
    assert_false(shard_has_sets(&got));
    assert_int_equal(got.lines, 10);
    assert_int_equal(rd.records, N);
    same_bits(&a, &b, N);

    /* A format-1 header against one with options: the fingerprint decides (equal here). */
    assert_int_equal(shard_same_run("old", &got, "new", &h), 0);
    /* Two that record them: the lists must be equal, element by element and in order. */
    shard_header other = h;
    const char *swapped[] = {awkward_sets[1], awkward_sets[0], awkward_sets[2], awkward_sets[3]};
    other.sets = swapped;
    assert_int_equal(shard_same_run("a", &h, "b", &other), -1);
    other.nsets = 0;
    assert_int_equal(shard_same_run("a", &h, "b", &other), -1);
    other = h;
    assert_int_equal(shard_same_run("a", &h, "b", &other), 0);
    shard_header_free(&got);
    free(text);

    /* A sets line that is not canonical (an escape of a printable byte) fails the check line;
     * a missing "=" and a sets count the lines after it do not hold are refused. */
    shard_header one = header(10, N);
    const char *plain[] = {"seed=3"};
    one.nsets = 1, one.sets = plain;
    text = write_file(&one, &a, &len);
    char *p = strstr(text, "set seed=3");
    assert_non_null(p);
    memcpy(p, "set seed 3", 10);
    assert_int_equal(read_back(text, len, &b, &rd, &got), -1);
    free(text);
    text = write_file(&one, &a, &len);
    p = strstr(text, "sets 1");
    assert_non_null(p);
    memcpy(p, "sets 9", 6);
    assert_int_equal(read_back(text, len, &b, &rd, &got), -1);
    free(text);
    results_free(&a);
    results_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(exact_round_trip),
        cmocka_unit_test(torn_at_any_byte),
        cmocka_unit_test(ranges_cover_once),
        cmocka_unit_test(fingerprint_tracks_results),
        cmocka_unit_test(escape_round_trip),
        cmocka_unit_test(config_path_round_trip),
        cmocka_unit_test(config_path_bad_escape),
        cmocka_unit_test(old_format_and_sets),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
