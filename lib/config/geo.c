/* Flat-earth (local tangent plane) conversion: see geo.h. */
#include "geo.h"
#include <math.h>
#include <chute/chute.h>

#define DEG (3.14159265358979323846 / 180.0)

void geo_origin_init(geo_origin *g, double lat_deg, double lon_deg, double x0_m, double y0_m, double h_m)
{
    double m = NAN, n = NAN; /* meridian and prime-vertical radii of curvature (the library's WGS84) */
    chute_wgs84_radii(lat_deg, &m, &n);
    g->lat0_deg = lat_deg;
    g->lon0_deg = lon_deg;
    g->x0_m = x0_m;
    g->y0_m = y0_m;
    g->north_m_per_rad = m + h_m;
    g->east_m_per_rad = (n + h_m) * cos(lat_deg * DEG);
}

/*
 * Into [-180, 180]. Far values are first reduced by fmod (exact), so that a longitude of
 * 1e300 degrees does not loop forever; near ones take the loops as before, to the bit.
 */
static double wrap180(double lon)
{
    if (!(fabs(lon) <= 540.0)) lon = fmod(lon, 360.0);
    while (lon > 180.0) lon -= 360.0;
    while (lon < -180.0) lon += 360.0;
    return lon;
}

void geo_to_latlon(const geo_origin *g, double x_m, double y_m, double *lat_deg, double *lon_deg)
{
    *lat_deg = g->lat0_deg + (y_m - g->y0_m) / g->north_m_per_rad / DEG;
    *lon_deg = wrap180(g->lon0_deg + (x_m - g->x0_m) / g->east_m_per_rad / DEG);
}

double geo_distance_m(double lat1, double lon1, double lat2, double lon2)
{
    const double r = 6371008.8; /* IUGG mean radius */
    double a = sin((lat2 - lat1) * DEG / 2.0), b = sin(wrap180(lon2 - lon1) * DEG / 2.0);
    double h = a * a + cos(lat1 * DEG) * cos(lat2 * DEG) * b * b;
    return 2.0 * r * asin(sqrt(h < 1.0 ? h : 1.0));
}

void geo_from_latlon(const geo_origin *g, double lat_deg, double lon_deg, double *x_m, double *y_m)
{
    *y_m = g->y0_m + (lat_deg - g->lat0_deg) * DEG * g->north_m_per_rad;
    *x_m = g->x0_m + wrap180(lon_deg - g->lon0_deg) * DEG * g->east_m_per_rad;
}
