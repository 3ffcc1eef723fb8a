/*
 * Geographic rasters on a terrain (chute_terrain_add_raster): any DEM already read into
 * memory (the GDAL component reads GeoTIFFs into it), on the .hgt tiles' frame and void rule.
 * Rasters on one lattice (the same steps, origins whole steps apart) are one surface: a seam
 * cell between two of them (tiles that do not repeat their neighbour's edge samples, as
 * Copernicus GLO-30's) takes its corners from both.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "terrain.h"

/* Latitude, longitude of sample (r, c) of a raster. */
static void rsample_place(const rtile *rt, double r, double c, double *lat, double *lon)
{
    *lat = rt->lat_n - r * rt->dlat;
    *lon = rt->lon_w + c * rt->dlon;
}

/* Whether two rasters share one lattice (same steps, origins a whole number of steps apart). */
static int same_lattice(const rtile *a, const rtile *b)
{
    if (fabs(a->dlat - b->dlat) > 1e-9 * a->dlat || fabs(a->dlon - b->dlon) > 1e-9 * a->dlon) return 0;
    double r = (a->lat_n - b->lat_n) / a->dlat, c = (b->lon_w - a->lon_w) / a->dlon;
    return fabs(r - floor(r + 0.5)) < 1e-6 && fabs(c - floor(c + 0.5)) < 1e-6;
}

/* The sample of any raster on rt's lattice at (lat, lon) (a lattice point): 1 and *z, or 0. */
static int lattice_sample(const chute_terrain *t, const rtile *rt, double lat, double lon, double *z)
{
    for (size_t i = 0; i < t->nrtiles; i++) {
        const rtile *o = &t->rtiles[i];
        if (o != rt && !same_lattice(o, rt)) continue;
        double r = (o->lat_n - lat) / o->dlat, c = (lon - o->lon_w) / o->dlon;
        double rr = floor(r + 0.5), cc = floor(c + 0.5);
        if (fabs(r - rr) > 1e-6 || fabs(c - cc) > 1e-6) continue;
        if (rr < 0 || cc < 0 || rr > (double)(o->nr - 1) || cc > (double)(o->nc - 1)) continue;
        *z = o->z[(size_t)rr * o->nc + (size_t)cc];
        return 1;
    }
    return 0;
}

/*
 * Fills a raster's voids (NaN) by the .hgt rule (fill_voids) without the rounding: each takes
 * the inverse-distance mean of the nearest valid sample to the west, east, north and south.
 * 0 if a void has none (*vr, *vc), -1 out of memory.
 */
static int fill_voids_d(double *z, long nr, long nc, long *vr, long *vc)
{
    size_t ns = (size_t)nr * (size_t)nc;
    long *w = malloc(ns * 4 * sizeof *w);
    double *out = malloc(ns * sizeof *out);
    if (!w || !out) {
        free(w);
        free(out);
        return -1;
    }
    long *e = w + ns, *no = e + ns, *so = no + ns;
    for (long r = 0; r < nr; r++) {
        long last = -1;
        for (long c = 0; c < nc; c++) {
            if (!isnan(z[r * nc + c])) last = c;
            w[r * nc + c] = last;
        }
        last = -1;
        for (long c = nc - 1; c >= 0; c--) {
            if (!isnan(z[r * nc + c])) last = c;
            e[r * nc + c] = last;
        }
    }
    for (long c = 0; c < nc; c++) {
        long last = -1;
        for (long r = 0; r < nr; r++) {
            if (!isnan(z[r * nc + c])) last = r;
            no[r * nc + c] = last;
        }
        last = -1;
        for (long r = nr - 1; r >= 0; r--) {
            if (!isnan(z[r * nc + c])) last = r;
            so[r * nc + c] = last;
        }
    }
    int ok = 1;
    for (long r = 0; r < nr && ok; r++)
        for (long c = 0; c < nc; c++) {
            long k = r * nc + c;
            out[k] = z[k];
            if (!isnan(z[k])) continue;
            double sw = 0.0, sz = 0.0;
            long nb[4][2] = {{r, w[k]}, {r, e[k]}, {no[k], c}, {so[k], c}};
            for (int i = 0; i < 4; i++) {
                if (nb[i][0] < 0 || nb[i][1] < 0) continue;
                double d = (double)labs(nb[i][0] - r) + (double)labs(nb[i][1] - c);
                sw += 1.0 / d;
                sz += z[nb[i][0] * nc + nb[i][1]] / d;
            }
            if (!(sw > 0.0)) {
                *vr = r, *vc = c, ok = 0;
                break;
            }
            out[k] = sz / sw;
        }
    free(w);
    if (ok) memcpy(z, out, ns * sizeof *z);
    free(out);
    return ok;
}

/* The slope bound across a new raster's edges: its border samples against the neighbours
 * of other rasters on its lattice just outside it (the seam cells). */
static void update_seam_slope(chute_terrain *t, const rtile *rt)
{
    double mx = 0.0, my = 0.0, lat, lon, zo;
    for (size_t r = 0; r < rt->nr; r++)
        for (int side = 0; side < 2; side++) {
            size_t c = side ? rt->nc - 1 : 0;
            rsample_place(rt, (double)r, side ? (double)rt->nc : -1.0, &lat, &lon);
            if (lattice_sample(t, rt, lat, lon, &zo) && fabs(zo - rt->z[r * rt->nc + c]) > mx)
                mx = fabs(zo - rt->z[r * rt->nc + c]);
        }
    for (size_t c = 0; c < rt->nc; c++)
        for (int side = 0; side < 2; side++) {
            size_t r = side ? rt->nr - 1 : 0;
            rsample_place(rt, side ? (double)rt->nr : -1.0, (double)c, &lat, &lon);
            if (lattice_sample(t, rt, lat, lon, &zo) && fabs(zo - rt->z[r * rt->nc + c]) > my)
                my = fabs(zo - rt->z[r * rt->nc + c]);
        }
    double s = hypot(mx / (t->m_per_rad_e * CH_TERRAIN_DEG * rt->dlon), my / (t->m_per_rad_n * CH_TERRAIN_DEG * rt->dlat));
    if (s > t->slope_max) t->slope_max = s;
}

int chute_terrain_add_raster(chute_terrain *t, const char *name, size_t nrow, size_t ncol, double lat_north_deg,
                             double lon_west_deg, double dlat_deg, double dlon_deg, const double *z_m)
{
    CH_TRY(chute_i_terrain_check_writable(t));
    const char *nm = name ? name : "raster";
    if (t->kind != KIND_EMPTY && t->kind != KIND_HGT)
        return chute_i_fail(&t->err, CHUTE_E_STATE, "terrain: %s: the terrain already holds a grid or a function", nm);
    if (!t->have_origin)
        return chute_i_fail(&t->err, CHUTE_E_STATE,
                            "terrain: %s: set the geographic origin (chute_terrain_set_origin) before adding rasters", nm);
    if (nrow < 2 || ncol < 2)
        return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG,
                            "terrain: %s: %zu rows x %zu columns: a raster needs at least 2 of each", nm, nrow, ncol);
    if (nrow > SIZE_MAX / ncol / sizeof(double))
        return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG, "terrain: %s: %zu x %zu samples do not fit in memory", nm,
                            nrow, ncol);
    if (!(dlat_deg > 0.0 && dlat_deg <= 1.0) || !(dlon_deg > 0.0 && dlon_deg <= 1.0))
        return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG,
                            "terrain: %s: sample spacing %g deg (latitude) x %g deg (longitude) must be in (0, 1] deg",
                            nm, dlat_deg, dlon_deg);
    double lat_s = lat_north_deg - (double)(nrow - 1) * dlat_deg;
    double lon_e = lon_west_deg + (double)(ncol - 1) * dlon_deg;
    if (!(lat_north_deg < 90.0 && lat_s > -90.0) || !(lon_west_deg >= -180.0 && lon_e <= 180.0))
        return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG,
                            "terrain: %s covers latitude [%g, %g], longitude [%g, %g] deg: it must lie within "
                            "latitude (-90, 90) and longitude [-180, 180] (no raster across the antimeridian)",
                            nm, lat_s, lat_north_deg, lon_west_deg, lon_e);
    if (!z_m) return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG, "terrain: %s: the heights must not be NULL", nm);
    rtile rt = {lat_north_deg, lon_west_deg, dlat_deg, dlon_deg, nrow, ncol, NULL, ""};
    size_t len = strlen(nm);
    if (len < sizeof rt.name) snprintf(rt.name, sizeof rt.name, "%s", nm);
    else snprintf(rt.name, sizeof rt.name, "...%s", nm + len - (sizeof rt.name - 4)); /* the file name is at the end */
    for (size_t i = 0; i < t->nrtiles; i++) {
        const rtile *o = &t->rtiles[i];
        double ols = o->lat_n - (double)(o->nr - 1) * o->dlat, ole = o->lon_w + (double)(o->nc - 1) * o->dlon;
        if (lat_s < o->lat_n && lat_north_deg > ols && lon_west_deg < ole && lon_e > o->lon_w)
            return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG,
                                "terrain: %s overlaps %s (latitude [%g, %g], longitude [%g, %g] deg): rasters may "
                                "touch, not overlap",
                                nm, o->name, ols, o->lat_n, o->lon_w, ole);
    }
    size_t ns = nrow * ncol, nvoid = 0, first = 0;
    for (size_t k = 0; k < ns; k++) {
        if (isnan(z_m[k])) {
            if (nvoid++ == 0) first = k;
        } else if (!isfinite(z_m[k]) || fabs(z_m[k]) > 1e5) {
            double la, lo;
            rsample_place(&rt, (double)(k / ncol), (double)(k % ncol), &la, &lo);
            return chute_i_fail(&t->err, CHUTE_E_INVALID_ARG,
                                "terrain: %s: height %g m at row %zu, column %zu (latitude %.6f, longitude %.6f) is "
                                "not a height (|h| <= 100 km)",
                                nm, z_m[k], k / ncol, k % ncol, la, lo);
        }
    }
    if (nvoid && t->void_rule == CHUTE_TERRAIN_VOID_REFUSE) {
        double la, lo;
        rsample_place(&rt, (double)(first / ncol), (double)(first % ncol), &la, &lo);
        return chute_i_fail(&t->err, CHUTE_E_PARSE,
                            "terrain: %s has %zu void samples (no data), the first at row %zu, column %zu (latitude "
                            "%.6f, longitude %.6f): voids are refused (void rule refuse); fill them (void rule fill) "
                            "or use a void-filled DEM",
                            nm, nvoid, first / ncol, first % ncol, la, lo);
    }
    rt.z = malloc(ns * sizeof *rt.z);
    rtile *grown = realloc(t->rtiles, (t->nrtiles + 1) * sizeof *grown);
    if (grown) t->rtiles = grown;
    if (!rt.z || !grown) {
        free(rt.z);
        return chute_i_fail(&t->err, CHUTE_E_NOMEM, "terrain: out of memory copying %s (%zu x %zu)", nm, nrow, ncol);
    }
    memcpy(rt.z, z_m, ns * sizeof *rt.z);
    if (nvoid) {
        long vr = 0, vc = 0;
        int ok = fill_voids_d(rt.z, (long)nrow, (long)ncol, &vr, &vc);
        if (ok <= 0) {
            free(rt.z);
            if (ok < 0) return chute_i_fail(&t->err, CHUTE_E_NOMEM, "terrain: out of memory filling %s", nm);
            double la, lo;
            rsample_place(&rt, (double)vr, (double)vc, &la, &lo);
            return chute_i_fail(&t->err, CHUTE_E_PARSE,
                                "terrain: %s: the void at row %ld, column %ld (latitude %.6f, longitude %.6f) has no "
                                "valid sample in its row or column to fill it from",
                                nm, vr, vc, la, lo);
        }
    }
    for (size_t k = 0; k < ns; k++)
        if (rt.z[k] > t->zmax) t->zmax = rt.z[k];
    chute_i_terrain_update_slope(t, NULL, rt.z, ncol, nrow, t->m_per_rad_e * CH_TERRAIN_DEG * dlon_deg, t->m_per_rad_n * CH_TERRAIN_DEG * dlat_deg);
    t->rtiles[t->nrtiles++] = rt;
    t->kind = KIND_HGT;
    update_seam_slope(t, &t->rtiles[t->nrtiles - 1]);
    return CHUTE_OK;
}

/*
 * The height on the rasters: bilinear inside one raster's samples, else in a seam cell whose
 * four corners are samples of rasters on one lattice (tiles such as Copernicus GLO-30's, which
 * do not repeat their neighbours' edge). 0 when no raster covers the point.
 */
int chute_i_terrain_raster_eval(const chute_terrain *t, double lat, double lon, double *h, double *gx, double *gy)
{
    for (int pass = 0; pass < 2; pass++)
        for (size_t i = 0; i < t->nrtiles; i++) {
            const rtile *rt = &t->rtiles[i];
            double u = (lon - rt->lon_w) / rt->dlon, v = (rt->lat_n - lat) / rt->dlat, du, dv;
            if (pass == 0) {
                if (!(u >= 0.0 && u <= (double)(rt->nc - 1) && v >= 0.0 && v <= (double)(rt->nr - 1))) continue;
                *h = chute_i_terrain_bilinear(u, v, (long)rt->nc, (long)rt->nr, rt->z, 0, &du, &dv);
            } else {
                if (!(u >= -1.0 && u <= (double)rt->nc && v >= -1.0 && v <= (double)rt->nr)) continue;
                double i0 = floor(u), j0 = floor(v), z[4], la, lo;
                int have = 1;
                for (int k = 0; k < 4 && have; k++) {
                    rsample_place(rt, j0 + (k >> 1), i0 + (k & 1), &la, &lo);
                    have = lattice_sample(t, rt, la, lo, &z[k]);
                }
                if (!have) continue;
                double a = u - i0, b = v - j0;
                du = (1.0 - b) * (z[1] - z[0]) + b * (z[3] - z[2]);
                dv = (1.0 - a) * (z[2] - z[0]) + a * (z[3] - z[1]);
                *h = (1.0 - b) * ((1.0 - a) * z[0] + a * z[1]) + b * ((1.0 - a) * z[2] + a * z[3]);
            }
            *gx = du / rt->dlon / CH_TERRAIN_DEG / t->m_per_rad_e;
            *gy = -dv / rt->dlat / CH_TERRAIN_DEG / t->m_per_rad_n;
            return 1;
        }
    return 0;
}

