/*
 * `chute config-keys`: the config schema as a table, one key per line:
 *   key<TAB>type<TAB>default<TAB>bounds<TAB>description
 * Defaults are the values the tool starts from (reference case P and the library's own
 * defaults of its settings), bounds the library's where it owns the setting. A test checks
 * docs/cli.md against this list in both directions.
 */
#include <stdio.h>
#include <string.h>
#include "args.h"
#include "commands.h"
#include "schema.h"

static void usage(FILE *f)
{
    fputs("usage: chute config-keys [--quiet]\n"
          "\n"
          "Prints every key of the YAML config, one per line, tab-separated:\n"
          "  key, type, default, bounds, description\n"
          "(list items are written path[i].key; the uncertain inputs are the library's).\n",
          f);
}

typedef struct printer {
    const cli_config *defaults;
    const char *prefix;
} printer;

static void print_key(const cfg_key *k, const char *path, const cli_config *defaults)
{
    char type[64], def[512], bounds[128];
    const char *t = schema_type_name(k, type, sizeof type);
    schema_value_text(k, defaults, def, sizeof def);
    schema_bounds_text(k, bounds, sizeof bounds);
    printf("%s\t%s\t%s\t%s\t%s\n", path, t, def, bounds, k->doc ? k->doc : "");
}

static void print_child(void *user, const cfg_key *k, const char *name)
{
    const printer *p = user;
    char path[512];
    snprintf(path, sizeof path, "%s%s%s", p->prefix, p->prefix[0] ? "." : "", name);
    print_key(k, path, p->defaults);
}

int cmd_config_keys(int argc, char **argv)
{
    cli_opts o;
    int rc = args_parse("config-keys", argc, argv, 0, usage, &o);
    if (rc >= 0) return rc;
    cli_config cfg;
    if (config_default(&cfg) != 0) return EXIT_RUN_FAILED;
    size_t n;
    const cfg_key *rows = schema_rows(&n);
    for (size_t i = 0; i < n; i++) {
        const cfg_key *k = &rows[i];
        if (!k->path[0]) continue; /* the root: the file itself */
        const char *star = strrchr(k->path, '*');
        if (!star) {
            print_key(k, k->path, &cfg);
            continue;
        }
        /* "uncertain.*": one line per name the library has. */
        char prefix[256];
        snprintf(prefix, sizeof prefix, "%.*s", (int)(star - k->path - 1), k->path);
        printer p = {&cfg, prefix};
        for (size_t j = 0; schema_wildcard_name(k, j); j++) print_child(&p, k, schema_wildcard_name(k, j));
    }
    config_free(&cfg);
    return fflush(stdout) == 0 ? EXIT_OK : EXIT_RUN_FAILED;
}
