/* Progress bar: see progress.h. */
#include "progress.h"
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void progress_init(progress *p, int quiet, const char *label)
{
    memset(p, 0, sizeof *p);
    p->enabled = !quiet && isatty(STDERR_FILENO);
    p->t0 = now_s();
    snprintf(p->label, sizeof p->label, "%s", label ? label : "");
}

static void format_seconds(char *buf, size_t size, double s)
{
    if (s < 0 || s != s) snprintf(buf, size, "?");
    else if (s < 60) snprintf(buf, size, "%.0f s", s);
    else if (s < 3600) snprintf(buf, size, "%d min %02d s", (int)(s / 60), (int)s % 60);
    else snprintf(buf, size, "%d h %02d min", (int)(s / 3600), ((int)s % 3600) / 60);
}

int progress_update(void *user, size_t done, size_t total)
{
    progress *p = user;
    if (!p->enabled || total == 0) return 0;
    double el = now_s() - p->t0;
    if (el < 1.0 && !p->drawn) return 0;
    enum { W = 30 };
    char bar[W + 1];
    size_t fill = done * W / total;
    for (size_t i = 0; i < W; i++) bar[i] = i < fill ? '#' : '-';
    bar[W] = '\0';
    double rate = el > 0 ? (double)done / el : 0;
    char left[32];
    format_seconds(left, sizeof left, rate > 0 ? (double)(total - done) / rate : -1);
    fprintf(stderr, "\r%s[%s] %zu/%zu %3.0f%%  %.1f samples/s  %s left  ", p->label, bar, done, total,
            100.0 * (double)done / (double)total, rate, left);
    fflush(stderr);
    p->drawn = 1;
    return 0;
}

void progress_finish(progress *p)
{
    if (p->drawn) {
        fputs("\r\033[K", stderr); /* clear the line */
        fflush(stderr);
    }
    p->drawn = 0;
}

int progress_offset_update(void *user, size_t done, size_t total)
{
    (void)total;
    const progress_offset *po = user;
    return progress_update(po->prog, po->before + done, po->total);
}
