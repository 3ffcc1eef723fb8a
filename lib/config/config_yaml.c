/*
 * Reading a YAML config over the defaults, driven by the schema (schema.c): libyaml's
 * document API keeps every node's line and column for messages; each mapping is checked
 * against the schema rows under its path (unknown keys are errors that list the known ones
 * and suggest the nearest), each value is converted by its row (config_value.c, or the
 * row's own conversion in config_rules.c), and a table's rules between keys run once the
 * whole table has been read, so key order does not matter. Before the document is built, a
 * first pass over the parser's events enforces the size limits (docs/reliability.md, "CLI:
 * limits") and notes the explicitly tagged nodes, which no value may be (config_value.c).
 */
#include "config.h"
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "config_value.h"

/* ---------------------------------------------------------------- unknown keys */

/* Edit distance of two short words (capped at 32 characters), for "did you mean". */
static size_t distance(const char *a, const char *b)
{
    size_t na = strlen(a), nb = strlen(b);
    if (na > 32 || nb > 32) return 99;
    size_t d[33][33];
    for (size_t i = 0; i <= na; i++) d[i][0] = i;
    for (size_t j = 0; j <= nb; j++) d[0][j] = j;
    for (size_t i = 1; i <= na; i++)
        for (size_t j = 1; j <= nb; j++) {
            size_t sub = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            size_t del = d[i - 1][j] + 1, ins = d[i][j - 1] + 1;
            d[i][j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
        }
    return d[na][nb];
}

typedef struct known_keys {
    const char *name;      /* the unknown key */
    char list[1024];       /* "a, b, c" */
    const char *nearest;
    size_t best;
} known_keys;

static void add_known(void *user, const cfg_key *k, const char *name)
{
    (void)k;
    known_keys *kk = user;
    size_t used = strlen(kk->list);
    snprintf(kk->list + used, sizeof kk->list - used, "%s%s", used ? ", " : "", name);
    size_t d = distance(kk->name, name);
    if (d < kk->best) {
        kk->best = d;
        kk->nearest = name;
    }
}

static int unknown_key(cfg_walk *w, const node_t *at, const char *spath, const char *name, const char *key)
{
    known_keys kk;
    memset(&kk, 0, sizeof kk);
    kk.name = name;
    kk.best = (size_t)-1;
    schema_each_child(spath, add_known, &kk);
    /* A slip of a third of the word (at least one letter) is worth suggesting. */
    size_t len = strlen(name), allowed = len / 3 > 1 ? len / 3 : 1;
    if (kk.nearest && kk.best <= allowed)
        return cv_error(w, at, key, "unknown key (did you mean %s? known keys here: %s)", kk.nearest, kk.list);
    return cv_error(w, at, key, "unknown key (known keys here: %s)", kk.list);
}

/* ---------------------------------------------------------------- groups */

typedef struct group_list {
    const char *group, *prefix;
    size_t count, total;
    char text[512];
} group_list;

static void count_group(void *user, const cfg_key *k, const char *name)
{
    (void)name;
    group_list *g = user;
    if (k->group && strcmp(k->group, g->group) == 0) g->total++;
}

static void list_group(void *user, const cfg_key *k, const char *name)
{
    group_list *g = user;
    if (!k->group || strcmp(k->group, g->group) != 0) return;
    const char *sep = g->count == 0 ? "" : g->total == 2 ? " and " : ", ";
    char full[CV_KEY_MAX];
    cv_join_key(full, g->prefix, name);
    size_t used = strlen(g->text);
    snprintf(g->text + used, sizeof g->text - used, "%s%s", sep, full);
    g->count++;
}

/* "give only one of canopy.variant, canopy.coefficients, canopy.coefficients_csv (variant is already given)". */
static int group_conflict(cfg_walk *w, const node_t *at, const char *spath, const char *prefix, const cfg_key *k,
                          const char *first, const char *key)
{
    group_list g;
    memset(&g, 0, sizeof g);
    g.group = k->group;
    g.prefix = prefix;
    schema_each_child(spath, count_group, &g);
    schema_each_child(spath, list_group, &g);
    return cv_error(w, at, key, "give only one of %s (%s is already given)", g.text, first);
}

/* ---------------------------------------------------------------- walking */

static int walk_value(cfg_walk *w, const cfg_key *k, const node_t *v, const char *key);

int config_walk_mapping(cfg_walk *w, const char *spath, const node_t *n, const char *key, cfg_check_fn check)
{
    const char *where = key[0] ? key : "(top level)";
    if (cv_untagged(w, n, where) != 0) return -1;
    if (n->type != YAML_MAPPING_NODE) return cv_error(w, n, where, "expected a mapping of keys, got %s", cv_kind(n));
    for (yaml_node_pair_t *p = n->data.mapping.pairs.start; p < n->data.mapping.pairs.top; p++) {
        const node_t *kn = cv_child(w, p->key), *v = cv_child(w, p->value);
        if (kn->type != YAML_SCALAR_NODE)
            return cv_error(w, kn, where, "keys must be plain words, got %s", cv_kind(kn));
        const char *name = cv_scalar(kn);
        char full[CV_KEY_MAX];
        cv_join_key(full, key, name);
        if (cv_untagged(w, kn, full) != 0) return -1;
        const cfg_key *k = schema_child(spath, name);
        if (!k) return unknown_key(w, kn, spath, name, full);
        for (yaml_node_pair_t *q = n->data.mapping.pairs.start; q < p; q++) {
            const node_t *qk = cv_child(w, q->key);
            const char *qname = cv_scalar(qk);
            if (strcmp(qname, name) == 0)
                return cv_error(w, kn, full, "key given twice (first on line %d)", (int)qk->start_mark.line + 1);
            const cfg_key *qrow = schema_child(spath, qname);
            if (k->group && qrow && qrow->group && strcmp(k->group, qrow->group) == 0) {
                if (cv_note(w, full, v) != 0) return -1;
                return group_conflict(w, v, spath, key, k, qname, full);
            }
        }
        if (cv_note(w, full, v) != 0) return -1;
        if (walk_value(w, k, v, full) != 0) return -1;
    }
    return check ? check(w, key) : 0;
}

static int walk_value(cfg_walk *w, const cfg_key *k, const node_t *v, const char *key)
{
    if (k->type == CFG_TABLE && !k->apply) return config_walk_mapping(w, k->path, v, key, k->check);
    void *target = schema_target(k, w->cfg, w->item);
    return k->apply ? k->apply(w, k, v, key, target) : cv_convert(w, k, v, key, target);
}

/* ---------------------------------------------------------------- the file */

static char *dup_string(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

/* Remembers the file and its directory (relative paths in the config start there). */
static int set_file(cli_config *cfg, const char *path)
{
    free(cfg->path);
    free(cfg->dir);
    cfg->path = dup_string(path);
    const char *slash = strrchr(path, '/');
    if (slash) {
        size_t n = (size_t)(slash - path);
        cfg->dir = malloc(n + 2);
        if (cfg->dir) {
            memcpy(cfg->dir, path, n ? n : 1); /* "/x.yaml" -> "/" */
            cfg->dir[n ? n : 1] = '\0';
        }
    } else {
        cfg->dir = dup_string(".");
    }
    if (!cfg->path || !cfg->dir) {
        config_msg(cfg, "chute: out of memory\n");
        return -1;
    }
    return 0;
}

/*
 * Limits on the file (docs/reliability.md): libyaml's parser takes time quadratic in the
 * nesting depth (100 000 levels: a minute), and its document holds ~100 bytes a node, so
 * depth, size and node count are capped before the document is built.
 */
#define CFG_MAX_BYTES (16u << 20)   /* 16 MiB: far more than any config (tables belong in CSV files) */
#define CFG_MAX_DEPTH 64            /* the schema needs 5 */
#define CFG_MAX_NODES 1000000       /* ~100 MB of document */

/* 1-based line and column (in characters) of byte offset off of text. */
static void locate(const unsigned char *text, size_t len, size_t off, size_t *line, size_t *col)
{
    *line = 1;
    *col = 1;
    for (size_t i = 0; i < off && i < len; i++) {
        if (text[i] == '\n') {
            ++*line;
            *col = 1;
        } else if ((text[i] & 0xC0) != 0x80) { /* not a UTF-8 continuation byte: a new character */
            ++*col;
        }
    }
}

static void syntax_error(const cli_config *cfg, const char *path, const yaml_parser_t *parser,
                         const unsigned char *text, size_t len)
{
    const char *problem = parser->problem ? parser->problem : "malformed YAML";
    if (parser->error == YAML_MEMORY_ERROR) {
        config_msg(cfg, "%s: out of memory reading the config\n", path);
    } else if (parser->error == YAML_READER_ERROR) {
        /* The reader knows only the byte: say where it is, and what it is. */
        size_t line, col;
        locate(text, len, parser->problem_offset, &line, &col);
        config_msg(cfg, "%s:%zu:%zu: YAML reader error: %s", path, line, col, problem);
        if (parser->problem_value >= 0) config_msg(cfg, " (byte 0x%02x)", (unsigned)parser->problem_value & 0xffu);
        config_msg(cfg, "; a config is UTF-8 text without control characters\n");
    } else {
        config_msg(cfg, "%s:%zu:%zu: YAML syntax error: %s", path, parser->problem_mark.line + 1,
                   parser->problem_mark.column + 1, problem);
        if (parser->context)
            config_msg(cfg, " (%s, from line %zu column %zu)", parser->context, parser->context_mark.line + 1,
                       parser->context_mark.column + 1);
        config_msg(cfg, "\n");
    }
}

/* The whole file, at most CFG_MAX_BYTES. NULL after printing why. */
static unsigned char *read_config(const cli_config *cfg, const char *path, size_t *len)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        config_msg(cfg, "chute: cannot open config '%s': %s\n", path, strerror(errno));
        return NULL;
    }
    struct stat st;
    if (fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
        config_msg(cfg, "chute: config '%s' is a directory, not a YAML file\n", path);
        close(fd);
        return NULL;
    }
    /* Read whatever it is (a pipe too, <(...)), but never more than the limit. */
    size_t cap = 4096, n = 0;
    unsigned char *buf = malloc(cap);
    while (buf) {
        if (n == cap) {
            size_t ncap = cap * 2 > (size_t)CFG_MAX_BYTES + 1 ? (size_t)CFG_MAX_BYTES + 1 : cap * 2;
            if (ncap == cap) {
                config_msg(cfg, "chute: config '%s' is larger than %u MiB: not a config file\n", path,
                        CFG_MAX_BYTES >> 20);
                free(buf);
                close(fd);
                return NULL;
            }
            unsigned char *nb = realloc(buf, ncap);
            if (!nb) break;
            buf = nb;
            cap = ncap;
        }
        ssize_t r = read(fd, buf + n, cap - n);
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) {
            config_msg(cfg, "chute: cannot read config '%s': %s\n", path, strerror(errno));
            free(buf);
            close(fd);
            return NULL;
        }
        if (r == 0) {
            close(fd);
            *len = n;
            return buf;
        }
        n += (size_t)r;
    }
    config_msg(cfg, "chute: out of memory reading config '%s'\n", path);
    free(buf);
    close(fd);
    return NULL;
}

static void free_tags(cv_tagset *t)
{
    for (size_t i = 0; i < t->n; i++) free(t->v[i].tag);
    free(t->v);
    memset(t, 0, sizeof *t);
}

static int add_tag(cv_tagset *t, const yaml_mark_t *at, int type, const yaml_char_t *tag)
{
    if (t->n == t->cap) {
        size_t ncap = t->cap ? 2 * t->cap : 16;
        cv_tag_entry *nv = realloc(t->v, ncap * sizeof *nv);
        if (!nv) return -1;
        t->v = nv;
        t->cap = ncap;
    }
    char *copy = dup_string((const char *)tag);
    if (!copy) return -1;
    t->v[t->n++] = (cv_tag_entry){at->index, type, copy};
    return 0;
}

/*
 * First pass over the parser's events: refuses nesting deeper than CFG_MAX_DEPTH and more
 * than CFG_MAX_NODES nodes as soon as it meets them (before the slow document is built), and
 * notes the nodes with an explicit tag. 0 or -1 (printed).
 */
static int prescan(const cli_config *cfg, const char *path, const unsigned char *text, size_t len, cv_tagset *tags)
{
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser)) {
        config_msg(cfg, "chute: out of memory\n");
        return -1;
    }
    yaml_parser_set_input_string(&parser, text, len);
    int rc = -1;
    size_t depth = 0, nodes = 0;
    for (;;) {
        yaml_event_t e;
        if (!yaml_parser_parse(&parser, &e)) {
            syntax_error(cfg, path, &parser, text, len);
            break;
        }
        const yaml_char_t *tag = NULL;
        int type = 0;
        if (e.type == YAML_SCALAR_EVENT) tag = e.data.scalar.tag, type = YAML_SCALAR_NODE;
        else if (e.type == YAML_SEQUENCE_START_EVENT) tag = e.data.sequence_start.tag, type = YAML_SEQUENCE_NODE;
        else if (e.type == YAML_MAPPING_START_EVENT) tag = e.data.mapping_start.tag, type = YAML_MAPPING_NODE;
        int ok = 1, done = e.type == YAML_STREAM_END_EVENT;
        if (type) nodes++;
        if (type == YAML_SEQUENCE_NODE || type == YAML_MAPPING_NODE) depth++;
        if (e.type == YAML_SEQUENCE_END_EVENT || e.type == YAML_MAPPING_END_EVENT) depth--;
        if (depth > CFG_MAX_DEPTH) {
            config_msg(cfg, "%s:%zu:%zu: (top level): lists and mappings nested deeper than %d levels: not a config\n",
                    path, e.start_mark.line + 1, e.start_mark.column + 1, CFG_MAX_DEPTH);
            ok = 0;
        } else if (nodes > CFG_MAX_NODES) {
            config_msg(cfg, "%s:%zu:%zu: (top level): more than %d values: put large tables in CSV files\n", path,
                    e.start_mark.line + 1, e.start_mark.column + 1, CFG_MAX_NODES);
            ok = 0;
        } else if (tag && add_tag(tags, &e.start_mark, type, tag) != 0) {
            /* Every explicit tag, "!" too (`! 5` is the string "5" in YAML). */
            config_msg(cfg, "chute: out of memory\n");
            ok = 0;
        }
        yaml_event_delete(&e);
        if (!ok) break;
        if (done) {
            rc = 0;
            break;
        }
    }
    yaml_parser_delete(&parser);
    return rc;
}

int config_parse_text(const cli_config *cfg, const char *path, const unsigned char *text, size_t len,
                      yaml_document_t *doc, cv_tagset *tags)
{
    memset(tags, 0, sizeof *tags);
    yaml_parser_t parser;
    int rc = -1, have_doc = 0, have_parser = 0;
    if (prescan(cfg, path, text, len, tags) != 0) goto done;
    if (!yaml_parser_initialize(&parser)) {
        config_msg(cfg, "chute: out of memory\n");
        goto done;
    }
    have_parser = 1;
    yaml_parser_set_input_string(&parser, text, len);
    if (!yaml_parser_load(&parser, doc)) {
        syntax_error(cfg, path, &parser, text, len);
        goto done;
    }
    have_doc = 1;
    yaml_node_t *root = yaml_document_get_root_node(doc);
    if (!root) {
        config_msg(cfg, "%s:1:1: (top level): the config file is empty (write at least one key, e.g. samples: 100)\n",
                path);
        goto done;
    }
    /* A second document would be silently ignored: refuse it instead. */
    yaml_document_t extra;
    if (!yaml_parser_load(&parser, &extra)) {
        syntax_error(cfg, path, &parser, text, len);
        goto done;
    }
    yaml_node_t *xr = yaml_document_get_root_node(&extra);
    int second = xr != NULL;
    if (second)
        config_msg(cfg, "%s:%zu:%zu: (top level): only one YAML document is allowed in a config\n", path,
                xr->start_mark.line + 1, xr->start_mark.column + 1);
    yaml_document_delete(&extra);
    if (!second) rc = 0;
done:
    if (rc != 0 && have_doc) yaml_document_delete(doc);
    if (have_parser) yaml_parser_delete(&parser);
    if (rc != 0) free_tags(tags);
    return rc;
}

void config_free_tags(cv_tagset *t) { free_tags(t); }

int config_walk_value(cfg_walk *w, const cfg_key *k, const node_t *v, const char *key)
{
    return walk_value(w, k, v, key);
}

int config_unknown_key(cfg_walk *w, const node_t *at, const char *spath, const char *name, const char *key)
{
    return unknown_key(w, at, spath, name, key);
}

int config_load(cli_config *cfg, const char *path)
{
    if (set_file(cfg, path) != 0) return -1;
    size_t len = 0;
    unsigned char *text = read_config(cfg, path, &len);
    if (!text) return -1;
    cv_tagset tags;
    yaml_document_t doc;
    int rc = -1;
    if (config_parse_text(cfg, path, text, len, &doc, &tags) == 0) {
        cfg_walk w = {cfg, &doc, path, NULL, &tags, 0};
        const cfg_key *top = schema_find("");
        rc = config_walk_mapping(&w, "", yaml_document_get_root_node(&doc), "", top ? top->check : NULL);
        yaml_document_delete(&doc);
        free_tags(&tags);
    }
    free(text);
    return rc;
}
