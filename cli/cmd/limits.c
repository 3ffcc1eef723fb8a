/* Size limits: see limits.h. */
#include "limits.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

uint64_t limit_default_memory(const char **what)
{
    if (what) *what = "half the physical memory";
    /* The memory a run may take without pushing the machine into swap or the OOM killer. */
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages > 0 && page > 0) return (uint64_t)((double)pages * (double)page / 2.0);
#endif
    if (what) *what = "the physical memory is unknown";
    return (uint64_t)4 << 30;
}

int limit_parse_size(const char *s, uint64_t *bytes)
{
    if (!(*s >= '0' && *s <= '9')) return -1;
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (errno || end == s || !isfinite(v) || v <= 0) return -1;
    for (const char *p = s; p < end; p++) /* decimal only: no hex, no exponent */
        if (!((*p >= '0' && *p <= '9') || *p == '.')) return -1;
    double mult = 1;
    switch (*end) {
    case 'K': case 'k': mult = 1024.0; end++; break;
    case 'M': case 'm': mult = 1024.0 * 1024; end++; break;
    case 'G': case 'g': mult = 1024.0 * 1024 * 1024; end++; break;
    case 'T': case 't': mult = 1024.0 * 1024 * 1024 * 1024; end++; break;
    default: break;
    }
    if (mult > 1 && *end == 'i') end++;
    if (*end == 'B') end++;
    if (*end != '\0') return -1;
    double b = floor(v * mult);
    if (!(b >= 1) || b >= 18446744073709551615.0) return -1;
    *bytes = (uint64_t)b;
    return 0;
}

void limit_size_text(double b, char *buf, size_t size)
{
    static const char *const units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    int u = 0;
    while (b >= 1024.0 && u < 6) {
        b /= 1024.0;
        u++;
    }
    if (u == 0) snprintf(buf, size, "%.0f bytes", b);
    else snprintf(buf, size, "%.1f %s", b, units[u]);
}

int limit_check_memory(const cli_config *cfg, double bytes_per_sample, uint64_t limit)
{
    const char *what = NULL;
    if (limit == 0) limit = limit_default_memory(&what);
    double need = (double)cfg->samples * bytes_per_sample;
    if (need <= (double)limit) return 0;
    char need_s[32], limit_s[32];
    limit_size_text(need, need_s, sizeof need_s);
    limit_size_text((double)limit, limit_s, sizeof limit_s);
    config_error(cfg, "samples",
                 "%zu samples need about %s for their results (%.0f bytes each), more than the memory limit %s%s%s%s: "
                 "run fewer samples, or raise the limit with --memory-limit SIZE",
                 cfg->samples, need_s, bytes_per_sample, limit_s, what ? " (the default: " : "", what ? what : "", what ? ")" : "");
    return -1;
}
