/* trajectory.kml and trajectory.geojson: see geotrack.h. */
#include "geotrack.h"
#include "geofile.h"
#include "json.h"
#include "svg.h"

/* Index of the k-th of m points thinned from n (m <= n): even spacing, first and last kept. */
static size_t pick(size_t k, size_t m, size_t n)
{
    if (m <= 1) return 0;
    return (size_t)((double)k * (double)(n - 1) / (double)(m - 1) + 0.5);
}

/* Point i: the library's latitude/longitude when given, else the tangent plane's. */
static void point_latlon(const geotrack *g, size_t i, double *lat, double *lon)
{
    if (g->lat && g->lon) *lat = g->lat[i], *lon = g->lon[i];
    else geo_to_latlon(g->geo, g->x[i], g->y[i], lat, lon);
}

static size_t count(const geotrack *g) { return g->n < GEOTRACK_MAX_POINTS ? g->n : GEOTRACK_MAX_POINTS; }

void geotrack_kml(FILE *f, const geotrack *g)
{
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n<name>", f);
    xml_write_escaped(f, g->title);
    fputs("</name>\n<Style id=\"track\"><LineStyle><color>ffb4771f</color><width>3</width></LineStyle></Style>\n"
          "<Style id=\"mark\"><IconStyle><color>ff2827d6</color><scale>1.0</scale></IconStyle></Style>\n", f);
    size_t m = count(g);
    fputs("<Placemark><name>payload track</name>", f);
    if (g->description) {
        fputs("<description>", f);
        xml_write_escaped(f, g->description);
        fputs("</description>", f);
    }
    fputs("<styleUrl>#track</styleUrl><LineString><altitudeMode>absolute</altitudeMode><coordinates>\n", f);
    for (size_t k = 0; k < m; k++) {
        size_t i = pick(k, m, g->n);
        double lat, lon;
        point_latlon(g, i, &lat, &lon);
        fprintf(f, "%.7f,%.7f,%.2f\n", lon, lat, g->z[i]);
    }
    fputs("</coordinates></LineString></Placemark>\n", f);
    const size_t ends[2] = {0, g->n - 1};
    const char *names[2] = {"release", "landing"};
    for (int e = 0; e < 2; e++) {
        double lat, lon;
        size_t i = ends[e];
        point_latlon(g, i, &lat, &lon);
        char desc[256];
        snprintf(desc, sizeof desc, "t = %.2f s, x %.1f m, y %.1f m, altitude %.1f m", g->t[i], g->x[i], g->y[i], g->z[i]);
        fputs("<Placemark><name>", f);
        fputs(names[e], f);
        fputs("</name><description>", f);
        xml_write_escaped(f, desc);
        if (e == 1 && g->description) {
            fputs("; ", f);
            xml_write_escaped(f, g->description);
        }
        fprintf(f, "</description><styleUrl>#mark</styleUrl><Point><altitudeMode>absolute</altitudeMode>"
                   "<coordinates>%.7f,%.7f,%.2f</coordinates></Point></Placemark>\n",
                lon, lat, g->z[i]);
    }
    fputs("</Document>\n</kml>\n", f);
}

static void lonlatalt(json_w *w, const geotrack *g, size_t i)
{
    double lat, lon;
    point_latlon(g, i, &lat, &lon);
    json_array_compact(w, NULL);
    json_number_fixed(w, NULL, lon, GEO_DECIMALS);
    json_number_fixed(w, NULL, lat, GEO_DECIMALS);
    json_number_fixed(w, NULL, g->z[i], 2);
    json_end(w);
}

void geotrack_geojson(FILE *f, const geotrack *g)
{
    json_w w;
    json_init(&w, f);
    json_object(&w, NULL);
    json_string(&w, "type", "FeatureCollection");
    json_array(&w, "features");
    json_object(&w, NULL);
    json_string(&w, "type", "Feature");
    json_object(&w, "geometry");
    json_string(&w, "type", "LineString");
    json_array(&w, "coordinates");
    size_t m = count(g);
    for (size_t k = 0; k < m; k++) lonlatalt(&w, g, pick(k, m, g->n));
    json_end(&w);
    json_end(&w);
    json_object(&w, "properties");
    json_string(&w, "kind", "payload_track");
    json_string(&w, "name", g->title);
    json_string(&w, "altitude", "metres, as release.altitude_m (the third coordinate)");
    if (g->description) json_string(&w, "description", g->description);
    json_uint(&w, "points", m);
    json_uint(&w, "recorded_rows", g->n);
    json_end(&w);
    json_end(&w);
    const size_t ends[2] = {0, g->n - 1};
    const char *kinds[2] = {"release", "landing"};
    for (int e = 0; e < 2; e++) {
        json_object(&w, NULL);
        json_string(&w, "type", "Feature");
        json_object(&w, "geometry");
        json_string(&w, "type", "Point");
        json_array_compact(&w, "coordinates");
        double lat, lon;
        point_latlon(g, ends[e], &lat, &lon);
        json_number_fixed(&w, NULL, lon, GEO_DECIMALS);
        json_number_fixed(&w, NULL, lat, GEO_DECIMALS);
        json_number_fixed(&w, NULL, g->z[ends[e]], 2);
        json_end(&w);
        json_end(&w);
        json_object(&w, "properties");
        json_string(&w, "kind", kinds[e]);
        json_number(&w, "t_s", g->t[ends[e]]);
        json_number(&w, "x_m", g->x[ends[e]]);
        json_number(&w, "y_m", g->y[ends[e]]);
        json_end(&w);
        json_end(&w);
    }
    json_end(&w);
    json_end(&w);
    json_finish(&w);
}
