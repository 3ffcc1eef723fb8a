/*
 * Geographic coordinates of landing points: a local flat-earth (east-north tangent plane)
 * approximation around the release point, with the WGS84 ellipsoid's radii of curvature at
 * the release latitude. Good to well under a metre over the few kilometres of a dispersion
 * study; not meant for long ranges or near the poles.
 */
#ifndef CLI_GEO_H
#define CLI_GEO_H

typedef struct geo_origin {
    double lat0_deg, lon0_deg; /* geographic position of the release point */
    double x0_m, y0_m;         /* its simulation x (east), y (north) */
    double north_m_per_rad;    /* meridian radius of curvature M + h */
    double east_m_per_rad;     /* (prime-vertical radius N + h) cos(lat0) */
} geo_origin;

/* Origin at (lat, lon) deg, which is the simulation point (x0, y0), ground height h_m. */
void geo_origin_init(geo_origin *g, double lat_deg, double lon_deg, double x0_m, double y0_m, double h_m);
/* Simulation (x east, y north) to latitude/longitude, degrees (longitude wrapped to [-180, 180]). */
void geo_to_latlon(const geo_origin *g, double x_m, double y_m, double *lat_deg, double *lon_deg);
/* Latitude/longitude to simulation x, y (the inverse of geo_to_latlon). */
void geo_from_latlon(const geo_origin *g, double lat_deg, double lon_deg, double *x_m, double *y_m);

/* Great-circle distance (m) on the sphere of the Earth's mean radius (6371 km; within 0.5 % of
 * the ellipsoid's): for the range checks, where the flat-earth conversion is not good. */
double geo_distance_m(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg);

#endif
