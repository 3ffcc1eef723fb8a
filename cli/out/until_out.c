/*
 * `chute mc --until`, its outputs: summary.json's "until" entry and the line printed after
 * the run (the run itself is cli/cmd/until.c).
 */
#include "until_out.h"
#include <stdio.h>

const char *until_stat_name(const until_target *t) { return chute_until_statistic_name(t->stat); }
int until_is_zone(const until_target *t) { return t->stat == CHUTE_UNTIL_P_ZONE || t->stat == CHUTE_UNTIL_P_ANY; }
static const char *unit_of(const until_target *t) { return until_is_zone(t) ? "" : "m"; }
void until_describe(const until_target *t, char *buf, size_t size) { chute_until_describe(t->u, buf, size); }

void until_json(json_w *w, const until_target *t, const until_outcome *o)
{
    char d[160];
    until_describe(t, d, sizeof d);
    json_object(w, "until");
    json_string(w, "expression", d);
    json_string(w, "statistic", until_stat_name(t));
    if (until_is_zone(t)) {
        if (t->zone >= 0) json_int(w, "zone", t->zone);
        else json_null(w, "zone");
        json_string(w, "zone_name", t->zone_label);
    }
    double target;
    int inclusive;
    chute_until_get_criterion(t->u, NULL, &target, &inclusive);
    json_number(w, "target", target);
    json_bool(w, "inclusive", inclusive);
    json_bool(w, "met", o->met);
    json_uint(w, "samples", o->n);
    json_uint(w, "cap", o->cap);
    json_number(w, "value", o->value);
    json_number(w, "se", o->se);
    if (o->prev_n > 0) json_uint(w, "previous_samples", o->prev_n), json_number(w, "previous_se", o->prev_se);
    else json_null(w, "previous_samples"), json_null(w, "previous_se");
    json_uint(w, "blocks", o->blocks);
    json_end(w);
}

void until_report(FILE *f, const until_target *t, const until_outcome *o)
{
    char d[160], u[8] = "";
    until_describe(t, d, sizeof d);
    if (unit_of(t)[0]) snprintf(u, sizeof u, " %s", unit_of(t));
    if (o->met) fprintf(f, "until         %s met at N = %zu: %s = %.6g, se %.4g%s", d, o->n, until_stat_name(t), o->value, o->se, u);
    else fprintf(f, "until         %s NOT met: stopped at N = %zu (the cap, --samples, or an interrupt): se %.4g%s", d,
                 o->n, o->se, u);
    if (o->prev_n > 0) fprintf(f, " (at N = %zu: se %.4g%s)", o->prev_n, o->prev_se, u);
    fprintf(f, ", %zu block%s\n", o->blocks, o->blocks == 1 ? "" : "s");
}
