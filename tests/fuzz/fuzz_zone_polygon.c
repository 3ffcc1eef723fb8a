/*
 * Drop-zone polygons on any bytes, two ways:
 *   - the tool's zone rules (lib/config/plan_cfg.c through config_load): the bytes become the
 *     vertices of a zone in metres or in degrees around a release at 45 N 7 E (16-bit
 *     integers scaled by a factor the second byte picks, from 1e-6 to 1e7, some special
 *     values), with or without a closing vertex; a zone that loads must have >= 3 vertices
 *     and a positive area, and every landing count of it must be at most the points counted;
 *   - the library's polygon helpers (chute_stats_polygon_area, _count_in_polygon,
 *     _fraction_in_polygon) on the raw doubles of the bytes (any bit pattern, NaN, inf,
 *     1e308 included): OK only with a count <= n and a fraction in [0, 1] that agree.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <chute/stats.h>
#include "config.h"
#include "fuzz_util.h"

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    fuzz_quiet_stderr();
    return 0;
}

#define MAXV 64

static void tool_zone(const uint8_t *data, size_t size)
{
    static const double scale[8] = {1e-6, 1e-3, 0.01, 1.0, 10.0, 1000.0, 1e5, 1e7};
    const int deg = data[0] & 1, close = data[0] & 2;
    const double s = scale[data[1] & 7];
    static char text[MAXV * 64 + 512];
    size_t at = (size_t)snprintf(text, sizeof text,
                                 "release: {altitude_m: 1000, latitude_deg: 45, longitude_deg: 7}\n"
                                 "zones:\n  - name: fz\n    %s: [", deg ? "points_deg" : "points_m");
    size_t nv = (size - 2) / 4;
    if (nv > MAXV) nv = MAXV;
    for (size_t i = 0; i <= nv && at < sizeof text - 128; i++) {
        size_t k = i < nv ? i : 0;
        if (i == nv && !(close && nv > 0)) break;
        int16_t a, b;
        memcpy(&a, data + 2 + 4 * k, 2);
        memcpy(&b, data + 4 + 4 * k, 2);
        double x = a * s, y = b * s;
        if (deg) x = 45.0 + a * s * 1e-4, y = 7.0 + b * s * 1e-4;
        if (a == INT16_MIN) x = deg ? 89.5 : 1.5e308;
        at += (size_t)snprintf(text + at, sizeof text - at, "%s[%.17g, %.17g]", i ? ", " : "", x, y);
    }
    at += (size_t)snprintf(text + at, sizeof text - at, "]\n");
    const char *path = fuzz_write_file("zone.yaml", (const uint8_t *)text, at);
    if (!path) return;
    cli_config cfg;
    if (config_default(&cfg) != 0) return;
    if (config_load(&cfg, path) == 0) {
        if (cfg.plan.nzones != 1) abort();
        const cfg_zone *z = &cfg.plan.zones[0];
        if (z->n < 3 || !(z->area_m2 > 0.0) || !isfinite(z->area_m2)) abort();
        /* Landings on a grid over the zone's bounding box. */
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
        for (size_t j = 0; j < z->n; j++) {
            x0 = fmin(x0, z->x[j]), x1 = fmax(x1, z->x[j]);
            y0 = fmin(y0, z->y[j]), y1 = fmax(y1, z->y[j]);
        }
        double px[25], py[25];
        for (int j = 0; j < 25; j++) px[j] = x0 + (x1 - x0) * (j % 5) / 4.0, py[j] = y0 + (y1 - y0) * (j / 5) / 4.0;
        size_t k = 0;
        if (chute_stats_count_in_polygon(25, px, py, z->n, z->x, z->y, 0, 0, &k) == CHUTE_OK && k > 25) abort();
    }
    config_free(&cfg);
}

static void library(const uint8_t *data, size_t size)
{
    size_t nd = size / sizeof(double);
    if (nd < 8) return;
    double v[2 * MAXV + 16];
    if (nd > sizeof v / sizeof v[0]) nd = sizeof v / sizeof v[0];
    memcpy(v, data, nd * sizeof(double));
    size_t np = 4, nv = (nd - 2 * np) / 2;
    const double *px = v, *py = v + np, *vx = v + 2 * np, *vy = v + 2 * np + nv;
    double area = NAN, c[2] = {NAN, NAN};
    if (chute_stats_polygon_area(nv, vx, vy, &area, c) == CHUTE_OK && (!isfinite(area) || !isfinite(c[0])))
        abort();
    size_t k = 99;
    double f = -1.0;
    int rk = chute_stats_count_in_polygon(np, px, py, nv, vx, vy, 0.0, 0.0, &k);
    double lo, hi;
    int rf = chute_stats_fraction_in_polygon(np, px, py, nv, vx, vy, &f, &lo, &hi);
    if (rk == CHUTE_OK && k > np) abort();
    if (rf == CHUTE_OK && !(f >= 0.0 && f <= 1.0)) abort();
    if (rk == CHUTE_OK && rf == CHUTE_OK && f != (double)k / (double)np) abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 3) return 0;
    if (data[0] & 0x80) library(data + 1, size - 1);
    else tool_zone(data, size);
    return 0;
}
