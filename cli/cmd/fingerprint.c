/* Fingerprint of a resolved run: see fingerprint.h. */
#include "fingerprint.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "configjson.h"
#include "json.h"

typedef struct fp_hash { uint64_t a, b; } fp_hash;

static void fp_bytes(fp_hash *h, const void *p, size_t n)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; i++) {
        h->a = (h->a ^ c[i]) * 0x100000001b3ULL;
        h->b = (h->b ^ c[i]) * 0x100000001b3ULL;
    }
}

/* A field: its length first, so that ("ab", "c") and ("a", "bc") hash differently. */
static void fp_field(fp_hash *h, const void *p, size_t n)
{
    uint64_t len = n;
    fp_bytes(h, &len, sizeof len);
    fp_bytes(h, p, n);
}

static uint64_t mix64(uint64_t x)
{
    /* splitmix64's finaliser: spreads the last bytes over all the bits. */
    x ^= x >> 30, x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27, x *= 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

uint32_t fingerprint_fnv32(const void *p, size_t n)
{
    const unsigned char *c = p;
    uint32_t h = 2166136261u;
    for (size_t i = 0; i < n; i++) h = (h ^ c[i]) * 16777619u;
    return h;
}

/* The config dump of summary.json with threads 0 (how many threads ran changes no result). */
static int fp_config(fp_hash *h, const cli_config *cfg)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) return -1;
    cli_config c = *cfg; /* shallow: only read */
    c.threads = 0;
    json_w w;
    json_init(&w, f);
    config_write_json(&w, NULL, &c);
    json_finish(&w);
    int bad = ferror(f);
    if (fclose(f) != 0) bad = 1;
    if (!bad) fp_field(h, buf, len);
    free(buf);
    return bad ? -1 : 0;
}

static int fp_file(fp_hash *h, const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "chute: cannot read the config file %s again for its fingerprint\n", path);
        return -1;
    }
    unsigned char buf[65536];
    size_t n, total = 0;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) fp_bytes(h, buf, n), total += n;
    int bad = ferror(f);
    fclose(f);
    fp_bytes(h, &total, sizeof total);
    return bad ? -1 : 0;
}

int fingerprint_compute(const cli_config *cfg, const chute_mc *mc, char hex[FINGERPRINT_HEX])
{
    fp_hash h = {0xcbf29ce484222325ULL, 0x84222325cbf29ce4ULL};
    const char *tag = "chute-fingerprint-1";
    fp_field(&h, tag, strlen(tag));
    const char *v = chute_version();
    fp_field(&h, v, strlen(v));
    if (fp_config(&h, cfg) != 0) {
        fprintf(stderr, "chute: out of memory computing the run's fingerprint\n");
        return -1;
    }
    if (cfg->path && strcmp(cfg->path, "-") != 0 && fp_file(&h, cfg->path) != 0) return -1;
    /* The library's view: sample 0 alone, every column, bit for bit. */
    enum { MAXCOL = 64 };
    double row[MAXCOL];
    int32_t status = -1;
    size_t ncol = (size_t)chute_mc_column_count();
    if (ncol > MAXCOL) ncol = MAXCOL;
    memset(row, 0, sizeof row);
    chute_mc_run_sample(mc, 0, row, ncol, &status, NULL, 0); /* a failing sample is a result too */
    fp_field(&h, row, ncol * sizeof row[0]);
    fp_field(&h, &status, sizeof status);
    snprintf(hex, FINGERPRINT_HEX, "%016llx%016llx", (unsigned long long)mix64(h.a),
             (unsigned long long)mix64(h.b ^ 0x9e3779b97f4a7c15ULL));
    return 0;
}
