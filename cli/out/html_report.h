/*
 * report.html: one self-contained page a planner opens first (docs/cli.md, "The report
 * page"). It is made from the files of an output set, never from the run's memory, so that a
 * run (its files still temporaries, about to be committed with the page: out_commit) and
 * `chute report DIR` (an existing directory) give the same page from the same files.
 *
 * The page is three parts, one source file each:
 *   html_data.c    the run's files embedded as one JSON document (landings subsampled,
 *                  the GeoJSON without its landing points, which landings.csv carries)
 *   html_page.c    the page around it: style, the inline Leaflet (when the build found it),
 *                  the page's script (cli/out/report/report.js, embedded at build time)
 *   html_report.c  the run's page into its pending files (`chute report DIR` is cmd/run_report.c)
 */
#ifndef CLI_HTML_REPORT_H
#define CLI_HTML_REPORT_H
#include <stdio.h>
#include "outfile.h"

#define HTML_REPORT_NAME "report.html"
/* Landing points embedded at most (evenly strided above it; the page says so). */
#define HTML_MAX_POINTS 20000
/* Any other file embedded only up to this size (the page names what it left out). */
#define HTML_MAX_FILE_BYTES (8u << 20)

/* Where the files come from: the pending temporaries of a run (d), or a directory (dfd). */
typedef struct html_src {
    const out_dir *d;   /* non-NULL: the run's pending files */
    int dfd;            /* otherwise: a directory descriptor */
} html_src;

/* Opens the set's file `name` for reading (no symbolic link followed); NULL if absent. */
FILE *html_src_open(const html_src *s, const char *name);
/* The command whose files s holds ("mc", "carp", "study", "sensitivity"), or NULL: none. */
const char *html_src_command(const html_src *s);

/* The data block: <script type="application/json" id="chute-data">{...}</script>. */
void html_write_data(FILE *f, const html_src *s);
/* The whole page. */
void html_write_page(FILE *f, const html_src *s);
/* Writes s with every "</" as "<\/" and "<!" as "<\!" (inline script and style: nothing can
 * close the element or change how the browser reads it). */
void html_write_inline(FILE *f, const char *s, size_t n);

/* The run's report.html into d's pending set (from its pending files); out_commit calls it when
 * the command's set names report.html. 0, or -1 (printed; the run's set is then not committed). */
int html_report_pending(out_dir *d);

#endif
