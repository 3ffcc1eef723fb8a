/* report.html of a run, from its pending files (html_report.h). The `chute report` command,
 * which remakes it from a directory, is cmd/run_report.c. */
#include "html_report.h"

int html_report_pending(out_dir *d)
{
    html_src s = {d, -1};
    if (!html_src_command(&s)) return 0; /* nothing of a report's in the set (a run that wrote no summary) */
    out_file of;
    FILE *f = out_begin(d, &of, HTML_REPORT_NAME);
    if (!f) return -1;
    html_write_page(f, &s);
    return out_end(d, &of);
}
