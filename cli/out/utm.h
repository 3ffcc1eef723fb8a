/*
 * UTM and MGRS grid coordinates for the printed summaries: the transverse Mercator projection
 * by Krueger's series in the third flattening n to order n^4 (Karney 2011, J. Geodesy 85:475,
 * Eqs. 7, 11, 35; good to well under a millimetre within a zone), WGS84 by default, with the
 * standard zones (and the Norway and Svalbard exceptions) and the MGRS 100 km square letters
 * (NGA.STND.0037, lettering scheme AA for WGS84).
 */
#ifndef CLI_UTM_H
#define CLI_UTM_H
#include <stddef.h>

typedef struct utm_coord {
    int zone;          /* 1..60 */
    char band;         /* MGRS latitude band C..X, or '?' beyond 80 S .. 84 N */
    int north;         /* northern hemisphere (false northing 0), else 10 000 km */
    double easting_m, northing_m;
} utm_coord;

/* Transverse Mercator of (lat, lon) about central meridian lon0 on the ellipsoid (a, f), scale k0,
 * without false easting/northing: x east, y north of the equator. */
void utm_transverse_mercator(double a, double f, double k0, double lon0_deg, double lat_deg, double lon_deg,
                             double *x, double *y);
/* UTM (WGS84) of (lat, lon): 0, or -1 outside 80 S .. 84 N (UPS territory, not done here). */
int utm_from_latlon(double lat_deg, double lon_deg, utm_coord *out);
/* "32T 437612.3 E 5261043.2 N" */
void utm_text(const utm_coord *u, char *buf, size_t size);
/* MGRS to 1 m: "32T MT 37612 61043". 0, or -1 (outside). */
int utm_mgrs(const utm_coord *u, char *buf, size_t size);

#endif
