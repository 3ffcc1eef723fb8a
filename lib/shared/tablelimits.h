/*
 * Row limits of the text tables every reader shares (internal; also included by the CLI's
 * lib/config/csvtable.c, so that a profile, a sounding and a CLI table stop at the same row with the
 * same message: "FILE:LINE: more than 1000000 rows").
 */
#ifndef CHUTE_TABLELIMITS_H
#define CHUTE_TABLELIMITS_H

/* A level every metre up to 1000 km: far more than any table. A profile level takes about
 * 300 bytes while read (the level list, then the profile's tables), so 1e6 rows are ~300 MB
 * at most; unbounded, a 2e6-line file took 612 MB. */
#define CHUTE_I_TABLE_MAX_ROWS 1000000

#endif
