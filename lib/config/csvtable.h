/*
 * Numeric CSV tables (atmosphere and mean-wind profiles given as files): a header line
 * naming the columns, then rows of numbers; '#' lines and blank lines are skipped.
 */
#ifndef CLI_CSVTABLE_H
#define CLI_CSVTABLE_H
#include <stddef.h>
#include "config.h"

/*
 * Reads path into t. The header must start with the nreq names of `names`, in order, and
 * may go on with up to nopt more of them (names[nreq .. nreq+nopt-1], in order). Column 0
 * goes to t->x, the others to t->col[0..]; absent optional columns stay NULL.
 * Returns 0, or -1 with a message naming the file and line in err.
 */
int csvtable_read(const char *path, const char *const *names, size_t nreq, size_t nopt, cfg_table *t,
                  char *err, size_t errsize);

#endif
