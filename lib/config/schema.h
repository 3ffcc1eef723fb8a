/*
 * The config schema: one row per key of the YAML config, in schema.c. A row gives the key's
 * dotted path, its type, its bounds (asked from the library, chute_param_get_info, when the
 * library owns the setting), where its value goes (an offset into cli_config, or a
 * conversion function with side effects), the rules it takes part in, and a one-line
 * description, its default, and how the resolved config shows it. Everything else is generic
 * and driven by the rows: walking the YAML (config_yaml.c) and --set (config_set.c),
 * converting values (config_value.c), the defaults (schema_set_defaults: the tool's own and
 * the library's settings), `chute config-keys`, the resolved-config JSON (configjson.c) and the
 * check of docs/cli.md against the keys, their defaults and bounds (tests/cli/test_dockeys.sh).
 *
 * A new key is one row plus its use (schema.c's first comment says what to edit). A new
 * uncertain input of the library is a new key with no row at all ("uncertain.*" stands for
 * every name chute_mc_input_name() gives).
 */
#ifndef CLI_SCHEMA_H
#define CLI_SCHEMA_H
#include <stddef.h>
#include <stdint.h>
#include <yaml.h>
#include "config.h"

typedef enum cfg_type {
    CFG_TABLE,    /* a mapping of further keys (rows below it) */
    CFG_LIST,     /* a list of mappings; their keys are the rows "path[i].key" */
    CFG_NUMBER,   /* double */
    CFG_INT,      /* int, whole number */
    CFG_SIZE,     /* size_t, whole number */
    CFG_U64,      /* uint64_t, whole number */
    CFG_BOOL,     /* int 0/1: true or false */
    CFG_STRING,   /* char *, owned */
    CFG_PATH,     /* a file, relative to the config's directory (always a conversion function) */
    CFG_ENUM,     /* int, one of .choices */
    CFG_VEC,      /* double[.len] */
    CFG_INERTIA,  /* double[9]: 3 numbers (diagonal) or 9 (row-major) */
    CFG_ROWS,     /* cfg_table: rows of .len .. .len_max numbers */
    CFG_POINTS,   /* cfg_points: a list of [x, y, z] */
    CFG_NUMBERS,  /* cfg_numbers: a list of at most CFG_MAX_NUMBERS numbers */
    CFG_DIST,     /* cfg_input: {distribution, mean, sd} or {distribution, low, high} */
    CFG_WIND_MEAN /* [east, north, up], rows [altitude_m, east, north(, up)], or {csv: path} */
} cfg_type;

/* Bounds of a number (flags may be combined: one lower and one upper). */
enum {
    CFG_GT = 1,   /* > lo */
    CFG_GE = 2,   /* >= lo */
    CFG_LT = 4,   /* < hi */
    CFG_LE = 8    /* <= hi */
};
typedef struct cfg_bounds {
    unsigned flags;
    double lo, hi;
} cfg_bounds;

/* Where a value goes: into the config, or into the list item being read (a cfg_line). */
typedef enum cfg_base { CFG_IN_CONFIG = 0, CFG_IN_ITEM = 1 } cfg_base;

/*
 * How the resolved config (configjson.c: summary.json's "config", the run's fingerprint) shows
 * a key. The rows are walked in order; most keys need nothing (CFG_DUMP_VALUE).
 */
typedef enum cfg_dump {
    CFG_DUMP_VALUE = 0,      /* its value by its type, under its name (a table: its keys; a list: its items) */
    CFG_DUMP_NONE,           /* left out: an input resolved into other keys (release.altitude_ft) */
    CFG_DUMP_IF_SET,         /* only while it holds a value: a number not NaN, rows or a list not empty,
                                an enum, whole number or bool not 0, a string not NULL */
    CFG_DUMP_IF_GIVEN,       /* only when the file or an override gave the key itself */
    /* Only in some configurations (configjson.c, shown()): */
    CFG_DUMP_IF_PAYLOAD_DRAG,  /* payload.drag: no coefficient table */
    CFG_DUMP_IF_PAYLOAD_TABLE, /* payload.coefficients: a coefficient table */
    CFG_DUMP_IF_CONSTANT,    /* atmosphere.model constant */
    CFG_DUMP_IF_TABLE,       /* atmosphere.model table */
    CFG_DUMP_IF_US1976,      /* atmosphere.model us1976 */
    CFG_DUMP_IF_TURBULENCE,  /* wind.turbulence.model not none */
    CFG_DUMP_IF_PROFILE,     /* a profile source given */
    CFG_DUMP_IF_ROWS,        /* the profile as inline rows */
    CFG_DUMP_IF_GRIB,        /* the profile from a GRIB2 file */
    CFG_DUMP_IF_RELEASE_GEO, /* a geographic release */
    CFG_DUMP_IF_TARGET_GEO,  /* a target given as latitude, longitude */
    CFG_DUMP_IF_STAGE,       /* a deployment stage with its trigger given (the drogue: given) */
    CFG_DUMP_IF_REEFING,     /* reefing fractions given */
    /* Written their own way (configjson.c, special()): */
    CFG_DUMP_VARIANT,        /* canopy.variant: null for a table of the file's */
    CFG_DUMP_DRAG_AREA,      /* canopy.drag_area_m2 when given, with what it derived */
    CFG_DUMP_SOURCE,         /* a profile source (cfg_source): its file under its kind's key */
    CFG_DUMP_SOURCE_DATE,    /* an IGRA 2 source's date (null: the first sounding) */
    CFG_DUMP_UNIT,           /* profile.units.*: as declared, when declared */
    CFG_DUMP_PROFILE_WIND,   /* profile.wind as read */
    CFG_DUMP_HEADING,        /* release.heading_deg when given, its reference and declination */
    CFG_DUMP_TARGET_ZONE,    /* target.zone, as zone_centroid, when the target is a zone's */
    CFG_DUMP_ZONE_NAME,      /* zones[i].name, or its default */
    CFG_DUMP_ZONE_POINTS,    /* how a zone was given, and its vertices in metres */
    CFG_DUMP_FILL,           /* deployment.inflation.fill_time_s (null: the canopy opens at once) */
    CFG_DUMP_STEP            /* step_s: auto or the step */
} cfg_dump;

typedef struct cfg_choice {
    const char *name;   /* matched without regard to case */
    int value;
} cfg_choice;

/*
 * The nodes of a file that carry an explicit YAML tag (`!!str 5`, `!foo 5`), by start
 * position and node type: libyaml's document gives an untagged scalar the tag !!str too, so
 * only the parser's events (config_yaml.c's first pass) can tell them apart.
 */
typedef struct cv_tag_entry {
    size_t index;        /* yaml_mark_t.index of the node's start */
    int type;            /* yaml_node_type_t */
    char *tag;           /* as resolved: "tag:yaml.org,2002:str", "!foo" */
} cv_tag_entry;
typedef struct cv_tagset {
    size_t n, cap;
    cv_tag_entry *v;     /* in file order */
} cv_tagset;

/* State of one file being read (config_yaml.c). */
typedef struct cfg_walk {
    cli_config *cfg;
    yaml_document_t *doc;
    const char *file;
    void *item;          /* the list item being read, for CFG_IN_ITEM rows */
    const cv_tagset *tags; /* explicitly tagged nodes (NULL: none) */
    int no_lines;        /* an override (config_set.c): file is its label, positions mean nothing */
} cfg_walk;

typedef struct cfg_key cfg_key;
/*
 * Converts node n (the value of key, its display path such as "network.bridles[2].law") into
 * the row's target (NULL for rows without an offset). 0, or -1 after printing the error.
 */
typedef int (*cfg_apply_fn)(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
/* A rule between keys, run once a table (or the whole file, path "") has been read. */
typedef int (*cfg_check_fn)(cfg_walk *w, const char *key);

struct cfg_key {
    const char *path;          /* "canopy.mass_kg", "network.bridles[i].attach", "uncertain.*" */
    cfg_type type;
    const char *setting;       /* library setting ("sim.step_s") giving default and bounds, or NULL */
    cfg_bounds bounds;         /* bounds when there is no setting */
    int has_offset;            /* the value goes to offset: */
    cfg_base base;
    size_t offset;             /* of the value in cli_config (or in the cfg_line item); CFG_LIST: of
                                  the items' pointer; CFG_DIST: of the inputs' pointer */
    size_t count_offset, item_size; /* CFG_LIST: of the number of items in cli_config; an item's size */
    size_t len, len_max;       /* CFG_VEC: length; CFG_ROWS: numbers per row, min and max */
    const char *shape;         /* CFG_ROWS: "[alpha_deg, c_t, c_n]" for messages */
    const cfg_choice *choices; /* CFG_ENUM, ended by {NULL, 0} */
    cfg_apply_fn apply;        /* conversion with side effects; NULL = generic by type */
    cfg_check_fn check;        /* CFG_TABLE: rule run after the table */
    const char *group;         /* at most one key of a group per table */
    const char *def;           /* default as text, when it is not a plain value of the config */
    const char *doc;           /* one line */
    cfg_dump dump;             /* in the resolved config: CFG_DUMP_VALUE (0) unless said */
    int has_init;              /* the tool's own default (keys the library has none for): */
    double init;               /* a number, whole number, bool or enum value (NaN: not given) */
    const double *init_v;      /* CFG_NUMBERS: init_n numbers */
    size_t init_n;
};

/* Every row, the root ("", the whole file) first; *n gets the count. */
const cfg_key *schema_rows(size_t *n);
/* The row of a full schema path ("network.bridles[i].length_m"), or NULL. */
const cfg_key *schema_find(const char *path);
/*
 * The row of key `name` directly under table row parent_path ("" = top level): the exact
 * row, or a "parent.*" row whose names include it. NULL if unknown.
 */
const cfg_key *schema_child(const char *parent_path, const char *name);
/*
 * Names of the keys directly under parent_path, in schema order, "*" rows expanded:
 * calls fn for each. Used for "known keys here" and for `chute config-keys`.
 */
void schema_each_child(const char *parent_path, void (*fn)(void *user, const cfg_key *k, const char *name),
                       void *user);
/* The names a "*" row stands for: the i-th, NULL past the end. */
const char *schema_wildcard_name(const cfg_key *k, size_t i);

/* The row's bounds: the library's for a setting, else its own. */
cfg_bounds schema_bounds(const cfg_key *k);
/* "> 0", "(0, 10]", "1 .. 1024", "T1, T2, T3", "" without bounds. */
void schema_bounds_text(const cfg_key *k, char *buf, size_t size);
/* "number", "integer", "list of 3 numbers", ... */
const char *schema_type_name(const cfg_key *k, char *buf, size_t size);
/* The value at the row's target in cfg, as text (the default, printed from config_default). */
void schema_value_text(const cfg_key *k, const cli_config *cfg, char *buf, size_t size);
/* The library's id of the row's setting; -1 without one (or one this library lacks). */
int schema_param(const cfg_key *k);
/*
 * Writes the default of every row that has one into cfg: the tool's own (INIT in schema.c),
 * and the library's for a setting row. 0, or -1 (a setting this library lacks).
 */
int schema_set_defaults(cli_config *cfg);

/* Target of row k in cfg (or in item for CFG_IN_ITEM rows); NULL for rows without one. */
void *schema_target(const cfg_key *k, cli_config *cfg, void *item);

#endif
