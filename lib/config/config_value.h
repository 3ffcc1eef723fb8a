/*
 * Values of the YAML config: reading one node as a number, a whole number, a list, a table
 * of rows... with the checks and the messages of every type ("file:line:col: key: ..."),
 * and the same conversions for command-line option text. config_value.c.
 */
#ifndef CLI_CONFIG_VALUE_H
#define CLI_CONFIG_VALUE_H
#include <stddef.h>
#include <stdint.h>
#include "schema.h"

typedef yaml_node_t node_t;

/* "file:line:col: key: message" at node n. Returns -1. */
int cv_error(cfg_walk *w, const node_t *n, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* Out of memory while reading the file. Returns -1. */
int cv_no_memory(cfg_walk *w);
/* Remembers where key was read (config_add_mark). 0 or -1. */
int cv_note(cfg_walk *w, const char *key, const node_t *n);

node_t *cv_child(cfg_walk *w, yaml_node_item_t item);
const char *cv_scalar(const node_t *n);
/* "a scalar", "a list", "a mapping". */
const char *cv_kind(const node_t *n);
size_t cv_seq_len(const node_t *n);
/* Item i of a sequence node. */
node_t *cv_item(cfg_walk *w, const node_t *n, size_t i);
/* Case-insensitive equality. */
int cv_ieq(const char *a, const char *b);
/* key[i] into out (KEY_MAX bytes). */
void cv_index_key(char *out, const char *key, size_t i);
/* prefix.name into out (KEY_MAX bytes); name alone for an empty prefix. */
void cv_join_key(char *out, const char *prefix, const char *name);
#define CV_KEY_MAX 256

/* A path as written in the config, resolved from the config's directory. NULL: no memory. */
char *cv_resolve_path(cfg_walk *w, const char *path);

/* An explicit tag of node n as the parser resolved it ("tag:yaml.org,2002:str", "!foo"), or NULL. */
const char *cv_tag(const cfg_walk *w, const node_t *n);
/* 0, or -1 after "key: the YAML tag !!str is not allowed" when n has an explicit tag. */
int cv_untagged(cfg_walk *w, const node_t *n, const char *key);

/* Decimal number text (YAML 1.2 core float syntax, finite, normal or 0): 0 or a CV_NUM_ code. */
enum { CV_NUM_SYNTAX = -1, CV_NUM_OVERFLOW = -2, CV_NUM_UNDERFLOW = -3 };
int cv_decimal(const char *text, double *out);

int cv_number(cfg_walk *w, const node_t *n, const char *key, const cfg_bounds *b, double *out);
int cv_whole(cfg_walk *w, const node_t *n, const char *key, uint64_t lo, uint64_t hi, uint64_t *out);
int cv_bool(cfg_walk *w, const node_t *n, const char *key, int *out);
/* A string (plain or quoted), not empty. *out points into the document. */
int cv_string(cfg_walk *w, const node_t *n, const char *key, const char **out);
int cv_enum(cfg_walk *w, const node_t *n, const char *key, const cfg_choice *choices, int *out);
/* A sequence (error "expected what, got ..." otherwise). */
int cv_expect_list(cfg_walk *w, const node_t *n, const char *key, const char *what);
int cv_vec(cfg_walk *w, const node_t *n, const char *key, size_t len, double *out);
int cv_inertia(cfg_walk *w, const node_t *n, const char *key, double out[9]);
/* Rows of min_cols .. max_cols numbers, all of one length; *ncols (may be NULL) gets it. */
int cv_rows(cfg_walk *w, const node_t *n, const char *key, size_t min_cols, size_t max_cols, const char *shape,
            cfg_table *t, size_t *ncols);
int cv_points(cfg_walk *w, const node_t *n, const char *key, cfg_points *out);
int cv_numbers(cfg_walk *w, const node_t *n, const char *key, const cfg_bounds *b, cfg_numbers *out);

/*
 * Reads mapping n (display path key, "" = top level) against the schema rows under spath,
 * then runs check (may be NULL). config_yaml.c; used by conversions of lists of tables.
 */
int config_walk_mapping(cfg_walk *w, const char *spath, const node_t *n, const char *key, cfg_check_fn check);
/* One value of row k (display path key), as the walk converts it: config_yaml.c; for overrides. */
int config_walk_value(cfg_walk *w, const cfg_key *k, const node_t *v, const char *key);
/* "unknown key (did you mean ...? known keys here: ...)" for name under spath. Returns -1. */
int config_unknown_key(cfg_walk *w, const node_t *at, const char *spath, const char *name, const char *key);
/*
 * Parses text (named path in messages) into *doc, with the file's limits and checks (one
 * document, not empty) and its explicitly tagged nodes in *tags. 0 (the caller deletes doc
 * and config_free_tags(tags)) or -1, told to cfg's sink.
 */
int config_parse_text(const cli_config *cfg, const char *path, const unsigned char *text, size_t len,
                      yaml_document_t *doc, cv_tagset *tags);
void config_free_tags(cv_tagset *t);

/* The generic conversion of row k by its type into target. */
int cv_convert(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target);

/* Whole-number range of an integer row, from its (or the library's) bounds. */
void cv_whole_range(const cfg_key *k, uint64_t *lo, uint64_t *hi);
/*
 * Command-line text as a value of integer row k. 0, or -1 with the expected form in what
 * ("a whole number 1 .. 1099511627776").
 */
int cv_option_whole(const cfg_key *k, const char *text, uint64_t *out, char *what, size_t what_size);

#endif
