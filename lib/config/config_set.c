/*
 * One override of a config key after the file ("--set wind.gust.psi_m_s=4", and
 * chute_config_set of libchute_config): the value is YAML flow text, parsed with the file's
 * limits, converted by the key's own schema row, and then the rules of every table above
 * the key run again, exactly as when the file is read; so an override is checked as if it
 * were in the file. It has no line and column: its messages, and later ones about the key
 * (a library setter refusing it), name the override instead ("--set k=v: k: ..."). One field
 * of an uncertain input ("uncertain.payload_mass_kg.sd") is merged into the input's mapping.
 */
#include "config.h"
#include "release_cfg.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "config_value.h"
#include "numlocale.h" /* numbers in the C locale whatever the caller's */

/* A dotted key of plain words ("wind.gust.psi_m_s"): list items are set as a whole list. */
static int plain_key(const char *key)
{
    if (!key[0] || key[0] == '.') return 0;
    for (const char *p = key; *p; p++) {
        int word = (*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') || *p == '_';
        if (!word && !(*p == '.' && p[1] && p[1] != '.')) return 0;
    }
    return 1;
}

/*
 * One field of an uncertain input ("uncertain.payload_mass_kg.sd"): the input is one value of
 * the schema (rule_input reads its mapping whole), so the field is merged into the input's
 * present mapping and that is set, checked as a whole. 1 when key is not such a field.
 */
static int input_field(cli_config *cfg, const char *key, const char *value, const char *label, int *rc)
{
    static const char *const fields[] = {"distribution", "mean", "sd", "low", "high"};
    const char *dot = strrchr(key, '.');
    if (!dot || strncmp(key, "uncertain.", 10) != 0 || dot == key + 9) return 1;
    int f = 0;
    while (f < 5 && strcmp(dot + 1, fields[f]) != 0) f++;
    char parent[CV_KEY_MAX];
    snprintf(parent, sizeof parent, "%.*s", (int)(dot - key), key);
    const char *name = parent + 10;
    int input = -1;
    if (strchr(name, '.') || chute_mc_input_find(name, &input) != CHUTE_OK || input < 0 ||
        (size_t)input >= cfg->ninputs)
        return 1; /* not a field of an input: the walk says what is wrong */
    const cfg_input *in = &cfg->inputs[input];
    char text[1024];
    int normal = in->distribution == CHUTE_DIST_NORMAL, uniform = in->distribution == CHUTE_DIST_UNIFORM;
    if (f == 5) {
        chute_i_snprintf(text, sizeof text, "{%s: %s}", dot + 1, value); /* rule_input lists the fields */
    } else if (f == 0) {
        /* A new distribution keeps the parameters only when they are its kind. */
        int same = (normal && strcmp(value, "normal") == 0) || (uniform && strcmp(value, "uniform") == 0);
        /* The numbers are YAML text parsed again: '.' whatever the caller's locale (numlocale.h). */
        if (same && normal)
            chute_i_snprintf(text, sizeof text, "{distribution: %s, mean: %.17g, sd: %.17g}", value, in->a, in->b);
        else if (same)
            chute_i_snprintf(text, sizeof text, "{distribution: %s, low: %.17g, high: %.17g}", value, in->a, in->b);
        else chute_i_snprintf(text, sizeof text, "{distribution: %s}", value);
    } else if ((f <= 2 && normal) || (f >= 3 && uniform)) {
        double a = in->a, b = in->b;
        const char *na = normal ? "mean" : "low", *nb = normal ? "sd" : "high";
        if (f == 1 || f == 3)
            chute_i_snprintf(text, sizeof text, "{distribution: %s, %s: %s, %s: %.17g}", normal ? "normal" : "uniform",
                             na, value, nb, b);
        else
            chute_i_snprintf(text, sizeof text, "{distribution: %s, %s: %.17g, %s: %s}", normal ? "normal" : "uniform",
                             na, a, nb, value);
    } else {
        /* The input is not of this field's kind yet: the field alone (rule_input says what is missing). */
        chute_i_snprintf(text, sizeof text, "{%s: %s}", fields[f], value);
    }
    *rc = config_set(cfg, parent, text, label);
    return 0;
}

/*
 * The exclusive groups of the schema (give only one of fill_time_s and fill_distance) on the
 * merged config: a key this override gave (marks from `first` on) whose group has another
 * member in the same table given before it, by the file or an earlier override, is refused
 * as the file with both would be. Otherwise the builder, which picks a group's member by its
 * mark, would keep the file's and drop the override without a word. Items of a list are
 * not checked here: a list is set whole, its old items' marks are stale and the walk checks
 * the new ones. release.altitude_m is the z of release.position_m (the same storage, the
 * later one wins, docs/cli.md), so that group alone is left out.
 */
static int group_rules(cfg_walk *w, size_t first)
{
    cli_config *cfg = w->cfg;
    for (size_t i = first; i < cfg->nmarks; i++) {
        const char *key = cfg->marks[i].key;
        const cfg_key *k = strchr(key, '[') ? NULL : schema_find(key);
        if (!k || !k->group || strcmp(k->group, "position") == 0) continue;
        const char *dot = strrchr(key, '.');
        size_t plen = dot ? (size_t)(dot - key) + 1 : 0;
        for (size_t j = 0; j < first; j++) {
            const struct cfg_mark *m = &cfg->marks[j];
            if (strncmp(m->key, key, plen) != 0 || strchr(m->key + plen, '.') || strcmp(m->key, key) == 0) continue;
            const cfg_key *q = schema_find(m->key);
            if (!q || !q->group || strcmp(q->group, k->group) != 0) continue;
            /* The latest mark of that key says where it was given. */
            const struct cfg_mark *at = config_find_mark(cfg, m->key);
            char where[CV_KEY_MAX + 64];
            if (at->option) snprintf(where, sizeof where, "by %s", at->option);
            else snprintf(where, sizeof where, "at %s:%d:%d", config_name(cfg), at->line, at->column);
            config_msg(cfg, "%s: %s: give only one of %s and %s (%s is already given %s; an override adds a key, it "
                            "does not remove one: %s)\n",
                       w->file, key, m->key, key, m->key, where,
                       at->option ? "give only one of the two options" : "drop it from the file");
            return -1;
        }
    }
    return 0;
}

int config_set(cli_config *cfg, const char *key, const char *value, const char *label)
{
    if (!plain_key(key)) {
        config_msg(cfg, "%s: %s: not a config key (a dotted path of the keys in docs/cli.md, e.g. wind.gust.psi_m_s)\n",
                   label, key);
        return -1;
    }
    if (!value[0]) {
        config_msg(cfg, "%s: %s: needs a value (key=value, the value as YAML flow text: 4, [0, 0, 1500], 3d)\n",
                   label, key);
        return -1;
    }
    if (strlen(key) >= CV_KEY_MAX) {
        config_msg(cfg, "%s: %s: key too long\n", label, key);
        return -1;
    }
    int field_rc = 0;
    size_t first = cfg->nmarks; /* the marks this override adds start here */
    if (!strpbrk(value, "{}[],") && input_field(cfg, key, value, label, &field_rc) == 0) return field_rc;
    yaml_document_t doc;
    cv_tagset tags;
    if (config_parse_text(cfg, label, (const unsigned char *)value, strlen(value), &doc, &tags) != 0) return -1;
    const node_t *v = yaml_document_get_root_node(&doc);
    cfg_walk w = {cfg, &doc, label, NULL, &tags, 1};

    /* Down the tables: each part but the last must be a table the schema walks key by key. */
    const cfg_key *chain[CV_KEY_MAX / 2];
    char shown[CV_KEY_MAX] = "", spath[CV_KEY_MAX] = "";
    size_t depth = 0;
    int rc = -1;
    const char *part = key;
    for (;;) {
        const char *dot = strchr(part, '.');
        size_t n = dot ? (size_t)(dot - part) : strlen(part);
        char name[CV_KEY_MAX];
        memcpy(name, part, n);
        name[n] = '\0';
        char full[CV_KEY_MAX];
        cv_join_key(full, shown, name);
        const cfg_key *k = schema_child(spath, name);
        if (!k) {
            config_unknown_key(&w, v, spath, name, full);
            goto done;
        }
        if (!dot) {
            rc = cv_note(&w, full, v) == 0 && config_walk_value(&w, k, v, full) == 0 ? 0 : -1;
            break;
        }
        if (k->type != CFG_TABLE || k->apply) {
            cv_error(&w, v, full, "is one value, not a table of keys: give it whole (%s=...)", full);
            goto done;
        }
        chain[depth++] = k;
        snprintf(shown, sizeof shown, "%s", full);
        snprintf(spath, sizeof spath, "%s", k->path);
        part = dot + 1;
    }
    if (rc == 0 && group_rules(&w, first) != 0) rc = -1;
    /* The rules between keys of every table above it, innermost first, then the file's. */
    while (rc == 0 && depth > 0) {
        const cfg_key *t = chain[--depth];
        if (t->check && t->check(&w, t->path) != 0) rc = -1;
    }
    const cfg_key *top = schema_find("");
    if (rc == 0 && top && top->check && top->check(&w, "") != 0) rc = -1;
done:
    yaml_document_delete(&doc);
    config_free_tags(&tags);
    return rc;
}

int config_overrides_done(cli_config *cfg) { return release_resolve(cfg, 1); }
