/* GeoJSON and KML outputs: see geofile.h. */
#include "geofile.h"
#include <math.h>
#include "json.h"
#include "plan_rules.h"
#include "svg.h"
#include "zone.h"

#define PI 3.14159265358979323846
#define RING 72   /* polygon vertices (the ring repeats the first one at the end) */

/* One outline: an ellipse (a, b, angle) about (cx, cy), as RING + 1 lat/lon vertices, counter-clockwise. */
static void ring(const geo_origin *g, double cx, double cy, double a, double b, double ang, double lat[RING + 1],
                 double lon[RING + 1])
{
    double ca = cos(ang), sa = sin(ang);
    for (int i = 0; i <= RING; i++) {
        double t = 2 * PI * (i % RING) / RING, u = a * cos(t), v = b * sin(t);
        geo_to_latlon(g, cx + u * ca - v * sa, cy + u * sa + v * ca, &lat[i], &lon[i]);
    }
}

typedef struct outline {
    char name[64];
    double a, b, angle;
} outline;

/* The outlines drawn: CEP about the mean, then the ellipses. */
static int outlines(const mc_results *r, outline out[1 + RES_NELLIPSES])
{
    if (!r->have_stats) return 0;
    snprintf(out[0].name, sizeof out[0].name, "CEP about the mean (%.1f m)", r->sum.cep_mean);
    out[0].a = out[0].b = r->sum.cep_mean;
    out[0].angle = 0;
    for (int k = 0; k < RES_NELLIPSES; k++) {
        snprintf(out[k + 1].name, sizeof out[k + 1].name, "%.0f %% ellipse, axis bearing %.1f deg", 100 * r->ell[k].p,
                 results_axis_bearing_deg(r->ell[k].angle_rad));
        out[k + 1].a = r->ell[k].semi_major_m;
        out[k + 1].b = r->ell[k].semi_minor_m;
        out[k + 1].angle = r->ell[k].angle_rad;
    }
    return 1 + RES_NELLIPSES;
}

void geofile_gj_lonlat(json_w *w, double lon, double lat)
{
    json_array_compact(w, NULL);
    json_number_fixed(w, NULL, lon, GEO_DECIMALS);
    json_number_fixed(w, NULL, lat, GEO_DECIMALS);
    json_end(w);
}

static void gj_coordinates(json_w *w, double lon, double lat)
{
    json_array_compact(w, "coordinates");
    json_number_fixed(w, NULL, lon, GEO_DECIMALS);
    json_number_fixed(w, NULL, lat, GEO_DECIMALS);
    json_end(w);
}

void geofile_gj_begin_point(json_w *w, const geo_origin *g, double x, double y)
{
    double lat, lon;
    geo_to_latlon(g, x, y, &lat, &lon);
    json_object(w, NULL);
    json_string(w, "type", "Feature");
    json_object(w, "geometry");
    json_string(w, "type", "Point");
    gj_coordinates(w, lon, lat);
    json_end(w);
}

void geofile_gj_zones(json_w *w, const cli_config *cfg, const geo_origin *g, const mc_results *r)
{
    for (size_t i = 0; i < cfg->plan.nzones; i++) {
        const cfg_zone *z = &cfg->plan.zones[i];
        json_object(w, NULL);
        json_string(w, "type", "Feature");
        json_object(w, "geometry");
        json_string(w, "type", "Polygon");
        json_array(w, "coordinates");
        json_array(w, NULL);
        /* RFC 7946 section 3.1.6: exterior rings counter-clockwise, closed. */
        for (size_t k = 0; k <= z->n; k++) {
            size_t j = k % z->n;
            if (!z->ccw) j = (z->n - j) % z->n;
            double lat, lon;
            geo_to_latlon(g, z->x[j], z->y[j], &lat, &lon);
            geofile_gj_lonlat(w, lon, lat);
        }
        json_end(w);
        json_end(w);
        json_end(w);
        json_object(w, "properties");
        char name[96];
        json_string(w, "kind", "zone");
        json_string(w, "name", plan_zone_name(cfg, i, name, sizeof name));
        json_number(w, "area_m2", z->area_m2);
        zone_p q;
        if (r && r->have_stats && zone_of_results(cfg, r, i, &q) == 0) {
            json_number(w, "p_in_zone", q.p);
            json_number(w, "p_lo", q.lo);
            json_number(w, "p_hi", q.hi);
        }
        json_end(w);
        json_end(w);
    }
}

static void gj_point(json_w *w, const geo_origin *g, double x, double y, const char *kind)
{
    geofile_gj_begin_point(w, g, x, y);
    json_object(w, "properties");
    json_string(w, "kind", kind);
    json_number(w, "x_m", x);
    json_number(w, "y_m", y);
    json_end(w);
    json_end(w);
}

/* The horizontal velocity as a heading (deg true, the direction of motion) and a ground speed; 0 when still. */
static int release_motion(const double v[3], double *heading_deg, double *speed_m_s)
{
    *speed_m_s = hypot(v[0], v[1]);
    if (!(*speed_m_s > 0)) return 0;
    *heading_deg = fmod(atan2(v[0], v[1]) * (180.0 / PI) + 360.0, 360.0);
    return 1;
}

void geofile_gj_release(json_w *w, const geo_origin *g, const double pos[3], const double vel[3], const char *kind)
{
    geofile_gj_begin_point(w, g, pos[0], pos[1]);
    json_object(w, "properties");
    json_string(w, "kind", kind);
    json_number(w, "x_m", pos[0]);
    json_number(w, "y_m", pos[1]);
    /* Above mean sea level, as release.altitude_m: a property, not a third coordinate, which
     * RFC 7946 reads as a height above the ellipsoid. */
    json_number(w, "altitude_m_msl", pos[2]);
    double hdg, spd;
    if (vel && release_motion(vel, &hdg, &spd)) {
        json_number(w, "heading_deg_true", hdg);
        json_number(w, "ground_speed_m_s", spd);
    }
    json_end(w);
    json_end(w);
}

void geofile_kml_release(FILE *f, const geo_origin *g, const double pos[3], const double vel[3], const char *name,
                         const char *description)
{
    double lat, lon, hdg = 0, spd = 0;
    int moving = vel && release_motion(vel, &hdg, &spd);
    geo_to_latlon(g, pos[0], pos[1], &lat, &lon);
    fputs("<Placemark><name>", f);
    xml_write_escaped(f, name);
    fputs("</name><description>", f);
    char d[320];
    if (moving)
        snprintf(d, sizeof d, "%s%saltitude %.1f m MSL, heading %.1f deg true, ground speed %.1f m/s",
                 description ? description : "", description ? "; " : "", pos[2], hdg, spd);
    else
        snprintf(d, sizeof d, "%s%saltitude %.1f m MSL", description ? description : "", description ? "; " : "", pos[2]);
    xml_write_escaped(f, d);
    fputs("</description><styleUrl>#mark</styleUrl><ExtendedData>", f);
    fprintf(f, "<Data name=\"altitude_m_msl\"><value>%.3f</value></Data>", pos[2]);
    if (moving)
        fprintf(f, "<Data name=\"heading_deg_true\"><value>%.3f</value></Data>"
                   "<Data name=\"ground_speed_m_s\"><value>%.3f</value></Data>", hdg, spd);
    /* absolute: the altitude is above sea level; extruded: a line down to the ground shows where. */
    fprintf(f, "</ExtendedData><Point><extrude>1</extrude><altitudeMode>absolute</altitudeMode>"
               "<coordinates>%.7f,%.7f,%.3f</coordinates></Point></Placemark>\n", lon, lat, pos[2]);
}

void geofile_geojson(FILE *f, const mc_results *r, const cli_config *cfg, const geo_origin *g)
{
    json_w w;
    json_init(&w, f);
    json_object(&w, NULL);
    json_string(&w, "type", "FeatureCollection");
    json_array(&w, "features");
    for (size_t i = 0; i < r->n; i++) {
        if (r->status[i] == CHUTE_SAMPLE_NOT_RUN || !isfinite(r->x[i]) || !isfinite(r->y[i])) continue;
        double lat, lon;
        results_latlon(r, g, i, &lat, &lon); /* the library's track */
        json_object(&w, NULL);
        json_string(&w, "type", "Feature");
        json_object(&w, "geometry");
        json_string(&w, "type", "Point");
        gj_coordinates(&w, lon, lat);
        json_end(&w);
        json_object(&w, "properties");
        json_string(&w, "kind", "landing");
        json_uint(&w, "index", i);
        json_number(&w, "x_m", r->x[i]);
        json_number(&w, "y_m", r->y[i]);
        json_number(&w, "t_land_s", r->t[i]);
        json_number(&w, "impact_speed_m_s", r->speed[i]);
        json_string(&w, "status", chute_sample_status_name(r->status[i]));
        json_end(&w);
        json_end(&w);
    }
    geofile_gj_release(&w, g, cfg->release.position_m, cfg->release.velocity_m_s, "release");
    gj_point(&w, g, cfg->target.x_m, cfg->target.y_m, "target");
    if (r->have_stats) gj_point(&w, g, r->sum.mean[0], r->sum.mean[1], "mean");
    outline ol[1 + RES_NELLIPSES];
    int no = outlines(r, ol);
    for (int k = 0; k < no; k++) {
        double lat[RING + 1], lon[RING + 1];
        ring(g, r->sum.mean[0], r->sum.mean[1], ol[k].a, ol[k].b, ol[k].angle, lat, lon);
        json_object(&w, NULL);
        json_string(&w, "type", "Feature");
        json_object(&w, "geometry");
        json_string(&w, "type", "Polygon");
        json_array(&w, "coordinates");
        json_array(&w, NULL);
        for (int i = 0; i <= RING; i++) geofile_gj_lonlat(&w, lon[i], lat[i]);
        json_end(&w);
        json_end(&w);
        json_end(&w);
        json_object(&w, "properties");
        json_string(&w, "kind", k == 0 ? "cep" : "ellipse");
        json_string(&w, "name", ol[k].name);
        if (k > 0) json_number(&w, "probability", r->ell[k - 1].p);
        json_number(&w, "semi_major_m", ol[k].a);
        json_number(&w, "semi_minor_m", ol[k].b);
        if (k > 0) json_number(&w, "bearing_deg", results_axis_bearing_deg(ol[k].angle));
        json_end(&w);
        json_end(&w);
    }
    geofile_gj_zones(&w, cfg, g, r);
    json_end(&w);
    json_end(&w);
    json_finish(&w);
}

void geofile_kml_point(FILE *f, const geo_origin *g, double x, double y, const char *name, const char *style,
                       const char *description)
{
    double lat, lon;
    geo_to_latlon(g, x, y, &lat, &lon);
    fputs("<Placemark><name>", f);
    xml_write_escaped(f, name);
    fputs("</name>", f);
    if (description) {
        fputs("<description>", f);
        xml_write_escaped(f, description);
        fputs("</description>", f);
    }
    fprintf(f, "<styleUrl>#%s</styleUrl><Point><coordinates>%.7f,%.7f,0</coordinates></Point></Placemark>\n", style,
            lon, lat);
}

static void kml_point(FILE *f, const geo_origin *g, double x, double y, const char *name, const char *style)
{
    geofile_kml_point(f, g, x, y, name, style, NULL);
}

void geofile_kml_styles(FILE *f)
{
    /* KML colours are aabbggrr: the outlines' fill 25 % opaque (40 hex), the zones' 30 % (4c). */
    fputs("<Style id=\"landing\"><IconStyle><color>ffb4771f</color><scale>0.4</scale></IconStyle>"
          "<LabelStyle><scale>0</scale></LabelStyle></Style>\n"
          "<Style id=\"mark\"><IconStyle><color>ff2827d6</color><scale>1.0</scale></IconStyle></Style>\n"
          "<Style id=\"outline\"><LineStyle><color>ff0e7fff</color><width>2</width></LineStyle>"
          "<PolyStyle><color>400e7fff</color><fill>1</fill><outline>1</outline></PolyStyle></Style>\n"
          "<Style id=\"zone\"><LineStyle><color>ff2ca02c</color><width>2.5</width></LineStyle>"
          "<PolyStyle><color>4c2ca02c</color><fill>1</fill><outline>1</outline></PolyStyle></Style>\n"
          "<Style id=\"track\"><LineStyle><color>ff7f7f7f</color><width>2</width></LineStyle></Style>\n"
          "<Style id=\"window\"><LineStyle><color>ff2827d6</color><width>6</width></LineStyle></Style>\n", f);
}

void geofile_kml_zones(FILE *f, const cli_config *cfg, const geo_origin *g, const mc_results *r)
{
    for (size_t i = 0; i < cfg->plan.nzones; i++) {
        const cfg_zone *z = &cfg->plan.zones[i];
        char name[96], desc[256];
        plan_zone_name(cfg, i, name, sizeof name);
        zone_p q;
        if (r && r->have_stats && zone_of_results(cfg, r, i, &q) == 0)
            snprintf(desc, sizeof desc, "drop zone, %.0f m^2; P(in zone) %.1f %% (%zu of %zu landings; 95 %% Wilson "
                     "interval %.1f - %.1f %%)", z->area_m2, 100 * q.p, q.inside, q.n, 100 * q.lo, 100 * q.hi);
        else
            snprintf(desc, sizeof desc, "drop zone, %.0f m^2", z->area_m2);
        fputs("<Placemark><name>", f);
        xml_write_escaped(f, name);
        fputs("</name><description>", f);
        xml_write_escaped(f, desc);
        fputs("</description><styleUrl>#zone</styleUrl><Polygon><tessellate>1</tessellate><outerBoundaryIs><LinearRing>"
              "<coordinates>\n", f);
        /* KML wants counter-clockwise outer rings too (OGC 07-147r2, 10.8.3.5). */
        for (size_t k = 0; k <= z->n; k++) {
            size_t j = k % z->n;
            if (!z->ccw) j = (z->n - j) % z->n;
            double lat, lon;
            geo_to_latlon(g, z->x[j], z->y[j], &lat, &lon);
            fprintf(f, "%.7f,%.7f,0\n", lon, lat);
        }
        fputs("</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>\n", f);
    }
}

void geofile_kml(FILE *f, const mc_results *r, const cli_config *cfg, const geo_origin *g)
{
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n<name>chute landings</name>\n", f);
    geofile_kml_styles(f);
    fputs("<Folder><name>landing points</name>\n", f);
    for (size_t i = 0; i < r->n; i++) {
        if (r->status[i] == CHUTE_SAMPLE_NOT_RUN || !isfinite(r->x[i]) || !isfinite(r->y[i])) continue;
        char name[64];
        snprintf(name, sizeof name, "sample %zu (%s)", i, chute_sample_status_name(r->status[i]));
        double lat, lon, px, py; /* the library's track, through the tangent plane (exact both ways) */
        results_latlon(r, g, i, &lat, &lon);
        geo_from_latlon(g, lat, lon, &px, &py);
        kml_point(f, g, px, py, name, "landing");
    }
    fputs("</Folder>\n", f);
    geofile_kml_release(f, g, cfg->release.position_m, cfg->release.velocity_m_s, "release", NULL);
    kml_point(f, g, cfg->target.x_m, cfg->target.y_m, "target", "mark");
    if (r->have_stats) {
        /* The statistics in the mean's description: what a map user clicks on. */
        const chute_stats_summary *s = &r->sum;
        char desc[512];
        snprintf(desc, sizeof desc, "%zu landings: mean x %.1f m, y %.1f m (standard error %.1f, %.1f); std x %.1f m, "
                 "y %.1f m; CEP %.1f m about the mean, %.1f m about the target; 95 %% ellipse %.1f x %.1f m, "
                 "major axis bearing %.1f deg",
                 s->n, s->mean[0], s->mean[1], s->se_mean[0], s->se_mean[1], s->std[0], s->std[1], s->cep_mean,
                 s->cep_target, r->ell[2].semi_major_m, r->ell[2].semi_minor_m,
                 results_axis_bearing_deg(r->ell[2].angle_rad));
        geofile_kml_point(f, g, s->mean[0], s->mean[1], "mean landing point", "mark", desc);
    }
    outline ol[1 + RES_NELLIPSES];
    int no = outlines(r, ol);
    for (int k = 0; k < no; k++) {
        double lat[RING + 1], lon[RING + 1];
        ring(g, r->sum.mean[0], r->sum.mean[1], ol[k].a, ol[k].b, ol[k].angle, lat, lon);
        fputs("<Placemark><name>", f);
        xml_write_escaped(f, ol[k].name);
        fputs("</name><styleUrl>#outline</styleUrl><Polygon><outerBoundaryIs><LinearRing><coordinates>\n", f);
        for (int i = 0; i <= RING; i++) fprintf(f, "%.7f,%.7f,0\n", lon[i], lat[i]);
        fputs("</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>\n", f);
    }
    geofile_kml_zones(f, cfg, g, r);
    fputs("</Document>\n</kml>\n", f);
}
