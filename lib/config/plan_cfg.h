/*
 * The mission-planning keys of the config: drop zones (`zones:`, polygons in
 * local x/y metres or latitude/longitude) and the release-point solver (`carp:`). The rows
 * are in schema.c; their conversions and rules in plan_cfg.c. Included by config.h (after
 * cfg_table), which embeds cfg_plan in cli_config: include config.h, not this file; the
 * functions are in plan_rules.h.
 */
#ifndef CLI_PLAN_CFG_H
#define CLI_PLAN_CFG_H

typedef struct cfg_zone {
    char *name;             /* owned; NULL: "zone i" */
    cfg_table points_m;     /* rows [x_m, y_m] (x = column 0, col[0] = y) */
    cfg_table points_deg;   /* rows [latitude_deg, longitude_deg] */
    /* Resolved by plan_resolve (in simulation x/y, metres): */
    size_t n;
    double *x, *y;
    double area_m2;         /* |signed area| */
    int ccw;                /* the vertices as given run counter-clockwise */
    double centroid[2];
} cfg_zone;

enum { CARP_AIM_MEAN = 0, CARP_AIM_MAX_P = 1 };
enum { CARP_POINT_TARGET = 0, CARP_POINT_ZONE = 1 };

typedef struct cfg_plan {
    size_t nzones;
    cfg_zone *zones;
    struct {
        double heading_deg;       /* track, clockwise from north */
        double ground_speed_m_s;
        double ground_speed_kt;   /* NaN: not given */
        double threshold;         /* P(in zone) of the release window */
        int aim;                  /* CARP_AIM_* */
        int aim_point;            /* CARP_POINT_* */
        size_t zone;              /* the zone of the window (index) */
        double half_length_m, step_m; /* along-track grid: -half .. +half about the CARP */
        int max_iterations;
        double tolerance_m;
    } carp;
} cfg_plan;

void plan_cfg_default(cfg_plan *p);
void plan_cfg_free(cfg_plan *p);
#endif
