/*
 * The monotonic clock in seconds, for the wall times and progress intervals of libchute's
 * Monte Carlo driver and of the chute tool. Header only (static inline): each binary that
 * includes it has its own copy, as with the rest of lib/shared. Needs POSIX clock_gettime
 * (_POSIX_C_SOURCE 200809L, defined by the includer).
 */
#ifndef CHUTE_SHARED_NOW_H
#define CHUTE_SHARED_NOW_H
#include <time.h>

static inline double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#endif
