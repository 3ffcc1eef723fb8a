/* Progress on stderr: see progress.h. */
#include "progress.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <time.h>
#include <unistd.h>

static int g_mode = PROGRESS_AUTO;
static double g_interval = PROGRESS_INTERVAL_DEFAULT_S;

void progress_set_mode(int mode) { g_mode = mode; }
void progress_set_interval(double seconds) { g_interval = seconds; }

int progress_mode_parse(const char *s)
{
    static const char *const names[] = {"auto", "none", "bar", "lines"};
    for (int i = 0; i < 4; i++)
        if (strcmp(s, names[i]) == 0) return i;
    return -1;
}

int progress_columns(void)
{
#ifdef TIOCGWINSZ
    struct winsize ws;
    if (ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
#endif
    const char *c = getenv("COLUMNS");
    char *end;
    long n = c && *c ? strtol(c, &end, 10) : 0;
    if (c && *c && *end == '\0' && n > 0 && n <= 10000) return (int)n;
    return 80;
}

void progress_init(progress *p, int quiet, const char *label)
{
    memset(p, 0, sizeof *p);
    int mode = quiet ? PROGRESS_NONE : g_mode;
    if (mode == PROGRESS_AUTO) mode = isatty(STDERR_FILENO) ? PROGRESS_BAR : PROGRESS_LINES;
    p->enabled = mode;
    p->t0 = now_s();
    p->next_line = g_interval;
    snprintf(p->label, sizeof p->label, "%s", label ? label : "");
}

static void format_seconds(char *buf, size_t size, double s)
{
    if (s < 0 || s != s) snprintf(buf, size, "?");
    else if (s < 60) snprintf(buf, size, "%.0f s", s);
    else if (s < 3600) snprintf(buf, size, "%d min %02d s", (int)(s / 60), (int)s % 60);
    else snprintf(buf, size, "%d h %02d min", (int)(s / 3600), ((int)s % 3600) / 60);
}

/* "done/total pct  rate  left" (wide) or a shorter form; the time left is "?" until a rate is known. */
static void stats_text(char *buf, size_t size, int wide, size_t done, size_t total, double el)
{
    double rate = el > 0 ? (double)done / el : 0;
    char left[32];
    format_seconds(left, sizeof left, rate > 0 ? (double)(total - done) / rate : -1);
    double pct = 100.0 * (double)done / (double)total;
    if (wide) snprintf(buf, size, "%zu/%zu %3.0f%%  %.1f samples/s  %s left", done, total, pct, rate, left);
    else snprintf(buf, size, "%3.0f%% %s left", pct, left);
}

void progress_format_bar(char *buf, size_t size, int columns, const char *label, size_t done, size_t total,
                         double el)
{
    char stats[128];
    int room = columns - 1; /* the last column would make some terminals wrap */
    if (room < 1 || size == 0) {
        if (size) buf[0] = '\0';
        return;
    }
    stats_text(stats, sizeof stats, 1, done, total, el);
    int fixed = (int)(strlen(label) + strlen(stats)) + 3; /* "[" "] " */
    if (room - fixed < 10) {                              /* no room for a bar of 10: the short form */
        stats_text(stats, sizeof stats, 0, done, total, el);
        fixed = (int)(strlen(label) + strlen(stats)) + 3;
    }
    int w = room - fixed;
    if (w > 30) w = 30;
    if (w >= 10) {
        char bar[31];
        size_t fill = total ? done * (size_t)w / total : 0;
        for (int i = 0; i < w; i++) bar[i] = (size_t)i < fill ? '#' : '-';
        bar[w] = '\0';
        snprintf(buf, size, "%s[%s] %s", label, bar, stats);
    } else {
        snprintf(buf, size, "%s%s", label, stats);
    }
    if (strlen(buf) > (size_t)room) buf[room] = '\0'; /* a terminal too narrow even for that */
}

/* A log line: "progress: mc 500/1000  50%  812.3 samples/s  1 s left" (the label names the run). */
static void print_line(const progress *p, size_t done, size_t total, double el, const char *end)
{
    char stats[128];
    stats_text(stats, sizeof stats, 1, done, total, el);
    fprintf(stderr, "progress: %s%s%s\n", p->label, stats, end);
    fflush(stderr);
}

int progress_update(void *user, size_t done, size_t total)
{
    progress *p = user;
    if (p->enabled == PROGRESS_NONE || total == 0) return 0;
    double el = now_s() - p->t0;
    p->last_done = done, p->last_total = total;
    if (p->enabled == PROGRESS_LINES) {
        if (el < p->next_line || done >= total) return 0; /* the end: progress_finish says it */
        while (p->next_line <= el) p->next_line += g_interval;
        print_line(p, done, total, el, "");
        p->drawn = 1;
        return 0;
    }
    if (el < 1.0 && !p->drawn) return 0;
    char line[512];
    progress_format_bar(line, sizeof line, progress_columns(), p->label, done, total, el);
    fprintf(stderr, "\r%s\033[K", line); /* erase what a longer line left to the right */
    fflush(stderr);
    p->drawn = 1;
    return 0;
}

void progress_finish(progress *p)
{
    if (p->drawn && p->enabled == PROGRESS_BAR) {
        fputs("\r\033[K", stderr); /* clear the line */
        fflush(stderr);
    } else if (p->drawn && p->enabled == PROGRESS_LINES) {
        print_line(p, p->last_done, p->last_total, now_s() - p->t0, p->last_done >= p->last_total ? " (done)" : "");
    }
    p->drawn = 0;
}

int progress_offset_update(void *user, size_t done, size_t total)
{
    (void)total;
    const progress_offset *po = user;
    return progress_update(po->prog, po->before + done, po->total);
}
