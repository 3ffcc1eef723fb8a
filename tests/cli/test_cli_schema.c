/*
 * The config schema (lib/config/schema.c): the rows that name a library setting take its default
 * and bounds from the library, the tree of keys is whole (every key's parent is a table or
 * a list), every row can be converted, the uncertain inputs are the library's, however
 * many it has, and the resolved-config JSON is the rows' values.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "config_value.h"
#include "configjson.h"
#include "schema.h"
#include "test_util.h"

/* Every setting row: the library knows the setting, and the row's bounds are its bounds. */
static void settings_are_the_librarys(void **state)
{
    (void)state;
    size_t n;
    const cfg_key *rows = schema_rows(&n);
    int settings = 0;
    for (size_t i = 0; i < n; i++) {
        const cfg_key *k = &rows[i];
        if (!k->setting) continue;
        settings++;
        int p = schema_param(k);
        assert_true(p >= 0);
        double def, lo, hi;
        int flags;
        assert_ok(chute_param_get_info(p, &def, &lo, &hi, &flags));
        cfg_bounds b = schema_bounds(k);
        assert_true(b.lo == lo && b.hi == hi);
        assert_int_equal(b.flags & CFG_GT ? 1 : 0, flags & CHUTE_PARAM_MIN_EXCLUSIVE ? 1 : 0);
        assert_int_equal(b.flags & CFG_LT ? 1 : 0, flags & CHUTE_PARAM_MAX_EXCLUSIVE ? 1 : 0);
        /* Whole numbers where the library takes whole numbers only. */
        int integer = k->type == CFG_INT || k->type == CFG_SIZE || k->type == CFG_U64;
        assert_int_equal(integer, (flags & CHUTE_PARAM_INTEGER) != 0);
    }
    /* step, time limit, max steps, gravity, solver (2), max stretch, samples, seed, threads */
    assert_true(settings >= 10);
}

/* config_default holds the library's default of every setting. */
static void defaults_are_the_librarys(void **state)
{
    (void)state;
    cli_config cfg;
    assert_int_equal(config_default(&cfg), 0);
    size_t n;
    const cfg_key *rows = schema_rows(&n);
    for (size_t i = 0; i < n; i++) {
        const cfg_key *k = &rows[i];
        if (!k->setting) continue;
        double def;
        assert_ok(chute_param_get_info(schema_param(k), &def, NULL, NULL, NULL));
        const void *t = schema_target(k, &cfg, NULL);
        assert_non_null(t);
        double v = k->type == CFG_NUMBER ? *(const double *)t
                 : k->type == CFG_INT    ? *(const int *)t
                 : k->type == CFG_SIZE   ? (double)*(const size_t *)t
                                         : (double)*(const uint64_t *)t;
        assert_true(v == def);
    }
    /* The example: the library's Newton limit, not a copy. */
    double max_iter;
    int p;
    assert_ok(chute_param_find("sim.solver_max_iterations", &p));
    assert_ok(chute_param_get_info(p, NULL, NULL, &max_iter, NULL));
    uint64_t lo, hi;
    cv_whole_range(schema_find("network.solver.max_iterations"), &lo, &hi);
    assert_true((double)hi == max_iter);
    config_free(&cfg);
}

/* Every key hangs under a table (or a list, for "path[i].key"), and has a way to be read. */
static void tree_is_whole(void **state)
{
    (void)state;
    size_t n;
    const cfg_key *rows = schema_rows(&n);
    assert_string_equal(rows[0].path, "");
    for (size_t i = 1; i < n; i++) {
        const cfg_key *k = &rows[i];
        assert_non_null(k->doc);
        assert_true(k->doc[0] != '\0');
        char parent[256];
        const char *dot = strrchr(k->path, '.');
        snprintf(parent, sizeof parent, "%.*s", dot ? (int)(dot - k->path) : 0, k->path);
        size_t len = strlen(parent);
        if (len > 3 && strcmp(parent + len - 3, "[i]") == 0) {
            char list_path[256];
            snprintf(list_path, sizeof list_path, "%.*s", (int)(len - 3), parent);
            const cfg_key *list = schema_find(list_path);
            assert_non_null(list);
            assert_int_equal(list->type, CFG_LIST);
        } else {
            const cfg_key *table = schema_find(parent);
            if (!table) print_error("no parent table for %s\n", k->path);
            assert_non_null(table);
            assert_int_equal(table->type, CFG_TABLE);
        }
        /* Tables are walked; these types need a conversion of their own; the rest a target. */
        if (k->type == CFG_TABLE) assert_false(k->has_offset);
        else if (k->type == CFG_LIST || k->type == CFG_PATH || k->type == CFG_DIST || k->type == CFG_WIND_MEAN)
            assert_non_null(k->apply);
        else assert_true(k->has_offset);
        if (k->type == CFG_ENUM) assert_non_null(k->choices);
        if (k->type == CFG_ROWS) assert_true(k->len >= 1 && k->len_max >= k->len && k->shape);
        /* A key is found under its parent by its own name. */
        if (!strchr(k->path, '*')) assert_ptr_equal(schema_child(parent, dot ? dot + 1 : k->path), k);
    }
}

/* "uncertain.*" is every uncertain input of the library linked, and nothing else. */
static void inputs_are_the_librarys(void **state)
{
    (void)state;
    const cfg_key *star = schema_find("uncertain.*");
    assert_non_null(star);
    int count = chute_mc_input_count();
    assert_true(count >= 12);
    for (int i = 0; i < count; i++) {
        assert_string_equal(schema_wildcard_name(star, (size_t)i), chute_mc_input_name(i));
        assert_ptr_equal(schema_child("uncertain", chute_mc_input_name(i)), star);
    }
    assert_null(schema_wildcard_name(star, (size_t)count));
    assert_null(schema_child("uncertain", "payload_colour"));
}

/* Command-line values of a setting key take the library's range. */
static void options_take_the_librarys_range(void **state)
{
    (void)state;
    const cfg_key *k = schema_find("threads");
    double hi;
    int p;
    assert_ok(chute_param_find("mc.threads", &p));
    assert_ok(chute_param_get_info(p, NULL, NULL, &hi, NULL));
    char text[64], what[128];
    uint64_t v = 0;
    snprintf(text, sizeof text, "%.0f", hi);
    assert_int_equal(cv_option_whole(k, text, &v, what, sizeof what), 0);
    assert_true((double)v == hi);
    snprintf(text, sizeof text, "%.0f", hi + 1);
    assert_int_equal(cv_option_whole(k, text, &v, what, sizeof what), -1);
    char expect[64];
    snprintf(expect, sizeof expect, "a whole number 0 .. %.0f", hi);
    assert_string_equal(what, expect);
    assert_int_equal(cv_option_whole(k, "ten", &v, what, sizeof what), -1);
}

/* Bounds as `chute config-keys` prints them. */
static void bounds_text(void **state)
{
    (void)state;
    char buf[128];
    schema_bounds_text(schema_find("payload.mass_kg"), buf, sizeof buf);
    assert_string_equal(buf, "> 0");
    schema_bounds_text(schema_find("release.latitude_deg"), buf, sizeof buf);
    assert_string_equal(buf, "(-89, 89)");
    schema_bounds_text(schema_find("wind.gust.mode"), buf, sizeof buf);
    assert_string_equal(buf, "2d, 3d, none");
    schema_bounds_text(schema_find("seed"), buf, sizeof buf);
    assert_string_equal(buf, "0 .. 18446744073709551615");
    schema_bounds_text(schema_find("outputs.radii_m"), buf, sizeof buf);
    assert_string_equal(buf, "each > 0, at most 16");
}

/* Row k and every table above it are in the dump whatever the config (CFG_DUMP_VALUE). */
static int always_dumped(const cfg_key *k)
{
    char path[256];
    snprintf(path, sizeof path, "%s", k->path);
    for (;;) {
        const cfg_key *r = schema_find(path);
        if (!r || r->dump != CFG_DUMP_VALUE) return 0;
        char *dot = strrchr(path, '.');
        if (!dot) return 1;
        *dot = '\0';
    }
}

/* A number of the config itself, converted by its type: the rows dump_walks_the_rows sets. */
static int tested(const cfg_key *k)
{
    if (k->type != CFG_NUMBER || k->base != CFG_IN_CONFIG || !k->has_offset || k->apply) return 0;
    return always_dumped(k) || k->dump == CFG_DUMP_NONE;
}

/*
 * The resolved config JSON walks the rows: every number a row always shows is read where the
 * row says its value lives (a value of its own for each, found under the key's name), and a
 * DUMP(NONE) row's is not written.
 */
static void dump_walks_the_rows(void **state)
{
    (void)state;
    cli_config cfg;
    assert_int_equal(config_default(&cfg), 0);
    size_t n;
    const cfg_key *rows = schema_rows(&n);
    int shown = 0, hidden = 0;
    for (size_t i = 0; i < n; i++)
        if (tested(&rows[i])) *(double *)schema_target(&rows[i], &cfg, NULL) = 1000.25 + (double)i;
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    assert_non_null(f);
    json_w w;
    json_init(&w, f);
    config_write_json(&w, NULL, &cfg);
    json_finish(&w);
    assert_int_equal(fclose(f), 0);
    for (size_t i = 0; i < n; i++) {
        const cfg_key *k = &rows[i];
        if (!tested(k)) continue;
        int always = always_dumped(k);
        char member[128];
        const char *dot = strrchr(k->path, '.');
        snprintf(member, sizeof member, "\"%s\": %.17g", dot ? dot + 1 : k->path, 1000.25 + (double)i);
        if (always && !strstr(text, member)) fail_msg("%s: no %s in the dump", k->path, member);
        if (!always && strstr(text, member)) fail_msg("%s is DUMP(NONE), but the dump has %s", k->path, member);
        always ? shown++ : hidden++;
    }
    assert_true(shown >= 25); /* canopy, payload, network, wind, release, target, run settings, outputs */
    assert_true(hidden >= 8); /* release.altitude_ft, height_agl_*, the speeds, max_range_m, ... */
    free(text);
    config_free(&cfg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(settings_are_the_librarys), cmocka_unit_test(defaults_are_the_librarys),
        cmocka_unit_test(tree_is_whole),             cmocka_unit_test(inputs_are_the_librarys),
        cmocka_unit_test(options_take_the_librarys_range), cmocka_unit_test(bounds_text),
        cmocka_unit_test(dump_walks_the_rows),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
