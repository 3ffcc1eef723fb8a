/*
 * `chute report DIR`: the report page of an existing output directory, remade from its files
 * (the page itself is out/html_report.c, html_page.c and html_data.c).
 */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "args.h"
#include "commands.h"
#include "html_report.h"
#include "interrupt.h"

static void usage(FILE *f)
{
    fputs("usage: chute report DIR [--quiet]\n"
          "\n"
          "Writes DIR/report.html from the files of an output directory of chute mc, carp, study,\n"
          "sensitivity or merge (summary.json, landings.csv, carp.json, ...): one self-contained page\n"
          "that opens offline in a browser, with the drop zones, landings, ellipses, CEP circle,\n"
          "target and CARP on a map when the release is geographic (docs/cli.md, \"The report page\").\n"
          "Every run of those commands writes it too; this remakes it (e.g. after a newer chute).\n"
          "\n"
          "  --quiet       print nothing on success\n"
          "\n"
          "Exit status: 0 success, 1 the file could not be written, 2 bad usage or no run's files in DIR.\n",
          f);
}

int cmd_report(int argc, char **argv)
{
    interrupt_install();
    /* The common options (--help, --version, --quiet, --) on the tool's own parser. */
    const char **files = calloc((size_t)(argc > 0 ? argc : 1), sizeof *files);
    if (!files) {
        fprintf(stderr, "chute report: out of memory\n");
        return EXIT_RUN_FAILED;
    }
    size_t nfiles = 0;
    cli_opts o;
    int prc = args_parse_files("report", argc, argv, OPT_FILES, usage, &o, files, &nfiles);
    const char *dir = nfiles ? files[0] : NULL;
    const int quiet = o.quiet;
    if (prc >= 0 || nfiles > 1) {
        if (prc < 0) fprintf(stderr, "chute report: one DIR only ('%s' and '%s')\n", files[0], files[1]);
        free(files);
        return prc >= 0 ? prc : EXIT_USAGE;
    }
    free(files);
    if (!dir) {
        fprintf(stderr, "chute report: which output directory? (chute report DIR)\n");
        usage(stderr);
        return EXIT_USAGE;
    }
    /* Checked before out_dir_open, which would make a missing directory. */
    struct stat st;
    int st_rc = stat(dir, &st);
    if (st_rc != 0 || !S_ISDIR(st.st_mode)) {
        fprintf(stderr, "chute report: '%s' is not a directory: %s\n", dir, strerror(st_rc != 0 ? errno : ENOTDIR));
        return EXIT_USAGE;
    }
    static const char *const set[] = {HTML_REPORT_NAME, NULL};
    out_dir d;
    memset(&d, 0, sizeof d);
    if (out_dir_open(&d, dir, set) != 0) return EXIT_RUN_FAILED;
    html_src s = {NULL, d.dfd};
    int rc = EXIT_RUN_FAILED;
    if (!html_src_command(&s)) {
        fprintf(stderr, "chute report: '%s' holds none of summary.json, carp.json, study.json, sensitivity.json: "
                        "not an output directory of chute mc, carp, study or sensitivity\n", dir);
        /* The set is only report.html: a report of something else is not removed. */
        d.set = NULL;
        rc = EXIT_USAGE;
    } else {
        out_file of;
        FILE *f = out_begin(&d, &of, HTML_REPORT_NAME);
        if (f) {
            html_write_page(f, &s);
            if (out_end(&d, &of) == 0 && out_commit(&d) == 0) rc = EXIT_OK;
        }
        if (rc == EXIT_OK && !quiet) printf("chute report: wrote %s/%s (%s run)\n", dir, HTML_REPORT_NAME,
                                            html_src_command(&s));
    }
    out_dir_close(&d);
    return rc;
}
