/*
 * libchute_config (chute/config.h): the tool's own config reader (cli/config*.c, schema.c,
 * the builders build.c, weather_build.c, deploy_build.c) behind a handle. Nothing here reads
 * or checks a key itself: loading is config_default + config_load, an override is
 * config_set, the handles are build_model's with the Monte Carlo run, exactly what
 * `chute mc FILE --set ...` runs, so the landings are the same to the bit.
 *
 * The handles are built by the calls that change the config (load, and every set), never by
 * a getter: chute_config_get_* only read the handle, so they write nothing and two of them
 * may run at once. A config that cannot be built keeps why (build_err) for the getters to
 * return and chute_config_last_error to say.
 *
 * The reader's messages go to this handle's sink (cli_config.sink) instead of stderr: all of
 * a call's messages are kept, newline-separated, up to MSG_MAX bytes, and become errbuf or
 * chute_config_last_error when the call fails. Notes on success are dropped.
 */
#include "chute/config.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "build.h"
#include "config.h"

#define MSG_MAX 8192

struct chute_config {
    cli_config cfg;
    char *path;               /* the file loaded, NULL for the default */
    size_t nsets, capsets;    /* overrides applied so far, replayed to undo a failed one */
    char **set_key, **set_value;
    cli_model model;
    int built;                /* model holds the handles of cfg as it is */
    int build_rc;             /* else why not: the status the getters return */
    char build_err[MSG_MAX];  /* and the reader's messages about it */
    char msg[MSG_MAX];        /* the messages of the current call */
    size_t msg_len;
    int msg_cut;
    char err[MSG_MAX];        /* the last failed call's messages */
};

static const char cut_mark[] = "\n(more messages cut)";

static void sink(void *user, const char *text)
{
    chute_config *h = user;
    if (h->msg_cut) return;
    size_t n = strlen(text), room = sizeof h->msg - sizeof cut_mark - h->msg_len;
    if (n > room) {
        n = room;
        h->msg_cut = 1;
    }
    memcpy(h->msg + h->msg_len, text, n);
    h->msg_len += n;
    if (h->msg_cut) {
        memcpy(h->msg + h->msg_len, cut_mark, sizeof cut_mark);
        h->msg_len += sizeof cut_mark - 1;
    }
    h->msg[h->msg_len] = '\0';
}

static void msg_clear(chute_config *h)
{
    h->msg[0] = '\0';
    h->msg_len = 0;
    h->msg_cut = 0;
}

/* The call's messages, without the last newline, into buf ("" stays "" only if nothing was said). */
static void msg_copy(const chute_config *h, char *buf, size_t size, const char *fallback)
{
    if (!buf || size == 0) return;
    const char *m = h->msg_len ? h->msg : fallback;
    size_t n = strlen(m);
    if (n > 0 && m[n - 1] == '\n') n--;
    if (n >= size) n = size - 1;
    memcpy(buf, m, n);
    buf[n] = '\0';
}

static void fail(chute_config *h, const char *fallback) { msg_copy(h, h->err, sizeof h->err, fallback); }

static char *dup_string(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

static void drop_model(chute_config *h)
{
    if (h->built) model_free(&h->model);
    h->built = 0;
}

/*
 * The handles of the config as it is now (after a load or a set; the getters only read them).
 * The rules between keys that separate sets may each complete (a heading, then a speed) run
 * first, as after the last --set of the tool. A failure is kept for the getters, not returned:
 * a set may be half of a pair whose other half comes next.
 */
static void build(chute_config *h)
{
    drop_model(h);
    msg_clear(h);
    if (config_overrides_done(&h->cfg) != 0 || build_model(&h->cfg, 1, &h->model) != 0) {
        msg_copy(h, h->build_err, sizeof h->build_err, "cannot build the configuration");
        h->build_rc = CHUTE_E_INVALID_ARG;
    } else {
        h->build_err[0] = '\0';
        h->build_rc = CHUTE_OK;
        h->built = 1;
    }
    msg_clear(h);
}

/* Default, the file, the overrides 0 .. nsets-1: the config as the calls so far made it. */
static int reload(chute_config *h, size_t nsets)
{
    config_free(&h->cfg);
    if (config_default_to(&h->cfg, sink, h) != 0) return CHUTE_E_NOMEM;
    if (h->path && config_load(&h->cfg, h->path) != 0) return access(h->path, R_OK) != 0 ? CHUTE_E_IO : CHUTE_E_PARSE;
    for (size_t i = 0; i < nsets; i++) {
        char label[1024];
        snprintf(label, sizeof label, "--set %s=%s", h->set_key[i], h->set_value[i]);
        if (config_set(&h->cfg, h->set_key[i], h->set_value[i], label) != 0) return CHUTE_E_INVALID_ARG;
    }
    return CHUTE_OK;
}

int chute_config_load(const char *path, chute_config **out, char *errbuf, size_t errbuf_size)
{
    if (errbuf && errbuf_size) errbuf[0] = '\0';
    if (!out) {
        if (errbuf && errbuf_size) snprintf(errbuf, errbuf_size, "chute_config_load: out is NULL");
        return CHUTE_E_INVALID_ARG;
    }
    *out = NULL;
    chute_config *h = calloc(1, sizeof *h);
    if (!h || (path && !(h->path = dup_string(path)))) {
        free(h);
        if (errbuf && errbuf_size) snprintf(errbuf, errbuf_size, "chute_config_load: out of memory");
        return CHUTE_E_NOMEM;
    }
    int rc = reload(h, 0);
    if (rc != CHUTE_OK) {
        msg_copy(h, errbuf, errbuf_size, chute_status_message(rc));
        chute_config_destroy(h);
        return rc;
    }
    build(h);
    *out = h;
    return CHUTE_OK;
}

void chute_config_destroy(chute_config *h)
{
    if (!h) return;
    drop_model(h);
    config_free(&h->cfg);
    for (size_t i = 0; i < h->nsets; i++) {
        free(h->set_key[i]);
        free(h->set_value[i]);
    }
    free(h->set_key);
    free(h->set_value);
    free(h->path);
    free(h);
}

/* The last failed load or set's messages; else, when the config cannot be built, why (what
 * the getters fail with). */
const char *chute_config_last_error(const chute_config *h)
{
    if (!h) return "";
    return h->err[0] ? h->err : h->build_err;
}

static int remember_set(chute_config *h, const char *key, const char *value)
{
    if (h->nsets == h->capsets) {
        size_t ncap = h->capsets ? 2 * h->capsets : 8;
        char **k = realloc(h->set_key, ncap * sizeof *k);
        if (!k) return -1;
        h->set_key = k;
        char **v = realloc(h->set_value, ncap * sizeof *v);
        if (!v) return -1;
        h->set_value = v;
        h->capsets = ncap;
    }
    char *k = dup_string(key), *v = dup_string(value);
    if (!k || !v) {
        free(k);
        free(v);
        return -1;
    }
    h->set_key[h->nsets] = k;
    h->set_value[h->nsets] = v;
    h->nsets++;
    return 0;
}

int chute_config_set(chute_config *h, const char *key, const char *value)
{
    if (!h) return CHUTE_E_INVALID_ARG;
    msg_clear(h);
    h->err[0] = '\0';
    if (!key || !value) {
        fail(h, key ? "chute_config_set: value is NULL" : "chute_config_set: key is NULL");
        return CHUTE_E_INVALID_ARG;
    }
    drop_model(h);
    char label[1024];
    snprintf(label, sizeof label, "--set %s=%s", key, value);
    if (config_set(&h->cfg, key, value, label) != 0) {
        fail(h, "chute_config_set: refused");
        /* A refused value may be half applied: back to the config of the calls before it. */
        char keep[MSG_MAX];
        memcpy(keep, h->err, sizeof keep);
        msg_clear(h);
        int rc = reload(h, h->nsets);
        memcpy(h->err, keep, sizeof keep);
        msg_clear(h);
        if (rc == CHUTE_OK) build(h); /* the handles of the config as it was */
        return rc == CHUTE_OK ? CHUTE_E_INVALID_ARG : rc;
    }
    if (remember_set(h, key, value) != 0) {
        fail(h, "chute_config_set: out of memory");
        return CHUTE_E_NOMEM;
    }
    build(h);
    return CHUTE_OK;
}

/* The getters lend what the last load or set built; they change nothing in h. */
static int lend(const chute_config *h, void *handle, void **out)
{
    *out = h->built ? handle : NULL;
    return h->built ? CHUTE_OK : h->build_rc;
}

int chute_config_get_sim(chute_config *h, chute_sim **sim)
{
    if (!h || !sim) return CHUTE_E_INVALID_ARG;
    void *p;
    int rc = lend(h, h->model.sim, &p);
    *sim = p;
    return rc;
}

int chute_config_get_wind(chute_config *h, chute_wind **wind)
{
    if (!h || !wind) return CHUTE_E_INVALID_ARG;
    void *p;
    int rc = lend(h, h->model.wind, &p);
    *wind = p;
    return rc;
}

int chute_config_get_mc(chute_config *h, chute_mc **mc)
{
    if (!h || !mc) return CHUTE_E_INVALID_ARG;
    void *p;
    int rc = lend(h, h->model.mc, &p);
    *mc = p;
    return rc;
}

int chute_config_get_output_dir(const chute_config *h, const char **dir)
{
    if (!h || !dir) return CHUTE_E_INVALID_ARG;
    *dir = h->cfg.outputs.dir ? h->cfg.outputs.dir : "chute-out";
    return CHUTE_OK;
}
