/*
 * Sample files: the finished samples of a run on disk, as `chute mc --shard K/N`
 * writes them for `chute merge` and as `--checkpoint` appends them for `--resume`. One text
 * format for both (docs/cli.md, "Sample files"):
 *
 *   chute-samples 2
 *   fingerprint <32 hex digits>         fingerprint.h
 *   library <version>
 *   config <path as given, escaped as a set line, or "-" for the built-in default>
 *   sets <n>                            the run's --set options, then n lines:
 *   set <key=value, escaped>            one a --set, in the order given (shard_escape)
 *   samples <N of the whole run>
 *   seed <S>
 *   range <first> <count>               the samples this file is for
 *   extra_columns <0|1>                 landings.csv's step and stage columns
 *   columns <number of value columns>   chute_mc_column_count() of the writer
 *   end <fnv32 of the lines above>
 *   <index> <status> <v0> ... <v(c-1)> <fnv32 of the line up to here>   one line a sample
 *
 * Values are C99 hex floats (%a: exact round trip through strtod; NaN as "nan"), statuses
 * the library's numbers. Records are in any order (a checkpoint appends blocks as they
 * finish); each carries its own check, so a torn last record (a crash, a power cut) is
 * detected and dropped. A damaged record before the last is an error.
 *
 * Format 1 (chute 1.2.0) is format 2 without the sets lines: it is still read, as a run
 * whose --set options are not known (a merge applies none; the fingerprint decides).
 */
#ifndef CLI_SHARD_H
#define CLI_SHARD_H
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "fingerprint.h"
#include "results.h"

#define SHARD_VERSION 2  /* the format written; 1 is still read */
#define SHARD_MAX_SETS 64 /* ARGS_MAX_SETS: the most --set options a command takes */

typedef struct shard_header {
    int version;           /* of the file read (1 or 2); 0 (written): SHARD_VERSION */
    char fingerprint[FINGERPRINT_HEX];
    char library[64];
    char *config;          /* path as given, NULL for the built-in default (owned) */
    size_t samples, first, count, columns;
    uint64_t seed;
    int extra_columns;
    /* The run's --set "key=value" options, in order; owned when read (shard_read_header),
     * borrowed from the command line when written. A format-1 file has none (unknown). */
    size_t nsets;
    const char *const *sets;
    size_t lines;          /* lines of the header read, "end" included (for record line numbers) */
} shard_header;

/* Whether h records its run's --set options (format 2, or a header being written). */
int shard_has_sets(const shard_header *h);
/* The --set options of h as a shell would take them ("--set 'k=v' --set ..." or "no --set"). */
void shard_print_sets(FILE *f, const shard_header *h);

/* The range of shard k (1-based) of n over samples: equal contiguous ranges, the first ones one longer. */
void shard_range(size_t samples, size_t k, size_t n, size_t *first, size_t *count);

/*
 * A --set option as one header line's text: a backslash is "\\", a control byte (below
 * 0x20, and 0x7f) "\xhh" (lower-case hex); everything else, spaces, quotes, brackets and
 * UTF-8 included, as it is. shard_unescape undoes it in place: 0, or -1 for a malformed
 * escape or a NUL. Only the canonical form reads back through the header's check line.
 */
void shard_escape(FILE *f, const char *s);
int shard_unescape(char *s);

/* Writes the header. 0 or -1 (write error). */
int shard_write_header(FILE *f, const shard_header *h);
/* Appends the records of samples base+i for i in [from, from+count) of r (r holds samples base ..). */
int shard_write_records(FILE *f, const mc_results *r, size_t base, size_t from, size_t count);

/* What reading a file found. */
typedef struct shard_read {
    size_t records;        /* valid records read */
    long long good_end;    /* file offset after the last valid record */
    int torn;              /* the last line was incomplete or failed its check (dropped) */
    size_t duplicates;     /* records of a sample already filled (another file or the same) */
    size_t dup_first;      /* the first such sample */
} shard_read;

/*
 * Reads the header of an open file. 0, or -1 after printing what is wrong (name = the
 * file's name for messages).
 */
int shard_read_header(FILE *f, const char *name, shard_header *h);
/*
 * Reads the records after the header into r (which holds samples base .. base+r->n-1);
 * have[i] marks r's elements filled (also by earlier files). Records outside the header's
 * range or r are errors. 0, or -1 after printing the error.
 */
int shard_read_records(FILE *f, const char *name, const shard_header *h, mc_results *r, size_t base,
                       unsigned char *have, shard_read *out);
/* Where a tolerant streamed read stopped (a checkpoint's records, chute mc --stream --resume). */
typedef struct shard_tail {
    size_t got;            /* records read */
    int end;               /* the file ended (before n records, or at a torn last line) */
    int torn;              /* its last line was incomplete or failed its check (not read) */
    long long good_end;    /* file offset after the last record read */
} shard_tail;
/*
 * Streamed reading: the next n records of a file whose records are in index order, samples
 * next .. next + n - 1, into r's entries 0 .. n-1. *lineno counts the file's lines read
 * (h->lines before the first record). Strict (tail NULL, chute merge --stream): exactly n
 * records. Tolerant (a checkpoint): up to n, stopping at the end of the file or at a torn
 * last line, as *tail says. 0, or -1 after printing the error: a damaged or missing record,
 * or one out of index order.
 */
int shard_read_next(FILE *f, const char *name, mc_results *r, size_t next, size_t n, size_t *lineno, shard_tail *tail);
void shard_header_free(shard_header *h);
/* 0 when two headers are of the same run (seed, samples, library, --set options when both
 * record them, fingerprint), else -1 after printing the first difference, naming both files. */
int shard_same_run(const char *a_name, const shard_header *a, const char *b_name, const shard_header *b);

#endif
