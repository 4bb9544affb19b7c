/* json_simulate.c - the results of `simulate` as JSON (result_json.h; keys:
 * README, "Commands" and "Road"). */
#include "bridgedyn/result_json.h"

#include <stdio.h>
#include <string.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/deck_json.h"

const char *const bd_json_daf_definition =
    "daf_* = max over time of the total response at the section of the largest static "
    "response / that static maximum (DAmF); fdaf_* = max over time and sections of the total "
    "response / max static response anywhere (FDAmF). Static maxima are exact (influence lines, "
    "static axle loads, all vehicle positions). Time window: from the front axle's entry until "
    "the last axle leaves, plus the free-vibration time. Deflection positive downward, moment "
    "positive sagging.";

void bd_json_daf(bd_jdoc *d, bd_jnode *o, const bd_daf *x) {
  bd_jdoc_add_number(d, o, "static_max_deflection", x->static_max_deflection);
  bd_jdoc_add_number(d, o, "x_static_deflection", x->x_static_deflection);
  bd_jdoc_add_number(d, o, "dynamic_max_deflection", x->dynamic_max_deflection);
  bd_jdoc_add_number(d, o, "t_dynamic_deflection", x->t_dynamic_deflection);
  bd_jdoc_add_number(d, o, "daf_deflection", x->daf_deflection);
  bd_jdoc_add_number(d, o, "fdaf_deflection", x->fdaf_deflection);
  bd_jdoc_add_number(d, o, "x_fdaf_deflection", x->x_fdaf_deflection);
  bd_jdoc_add_number(d, o, "static_max_moment", x->static_max_moment);
  bd_jdoc_add_number(d, o, "x_static_moment", x->x_static_moment);
  bd_jdoc_add_number(d, o, "dynamic_max_moment", x->dynamic_max_moment);
  bd_jdoc_add_number(d, o, "t_dynamic_moment", x->t_dynamic_moment);
  bd_jdoc_add_number(d, o, "daf_moment", x->daf_moment);
  bd_jdoc_add_number(d, o, "fdaf_moment", x->fdaf_moment);
  bd_jdoc_add_number(d, o, "x_fdaf_moment", x->x_fdaf_moment);
  if (x->static_min_moment < 0.0) {
    bd_jdoc_add_number(d, o, "static_min_moment", x->static_min_moment);
    bd_jdoc_add_number(d, o, "x_static_min_moment", x->x_static_min_moment);
    bd_jdoc_add_number(d, o, "dynamic_min_moment", x->dynamic_min_moment);
    bd_jdoc_add_number(d, o, "daf_hogging", x->daf_hogging);
  }
  bd_jdoc_add_number(d, o, "static_max_reaction", x->static_max_reaction);
  bd_jdoc_add_int(d, o, "support_static_reaction", (long)x->support_static_reaction);
  bd_jdoc_add_number(d, o, "dynamic_max_reaction", x->dynamic_max_reaction);
  bd_jdoc_add_number(d, o, "daf_reaction", x->daf_reaction);
  bd_json_spans(d, o, x->span, x->n_spans, 1, NULL, NULL);
  bd_json_supports(d, o, x->support, x->n_supports, 1, NULL, NULL);
}

/* How the modes kept were chosen (sim.h, bd_sim_modes_choose): by the
 * excitation-band rule or by analysis.modes, with the band either way. */
static void json_modes_rule(bd_jdoc *d, bd_jnode *a, const bd_model *md) {
  bd_sim_modes_choice c = bd_sim_modes_band(md, NULL);
  bd_jnode *o = bd_jdoc_add_object(d, a, "modes_rule");
  bd_jdoc_add_bool(d, o, "from_rule", c.from_rule);
  bd_jdoc_add_number(d, o, "f_vehicle", c.f_vehicle);
  bd_jdoc_add_number(d, o, "f_road", c.f_road);
  bd_jdoc_add_number(d, o, "f_crossing", c.f_crossing);
  bd_jdoc_add_number(d, o, "f_band", c.f_band);
  bd_jdoc_add_number(d, o, "margin", c.margin);
  bd_jdoc_add_number(d, o, "f_limit", c.f_limit);
  char rule[200];
  snprintf(rule, sizeof rule,
           "every mode up to margin x f_band, f_band = max(highest vehicle frequency, v_max "
           "road.n_max, v_max / (2 shortest span)); at least %d per span",
           BD_SIM_MODES_PER_SPAN);
  bd_jdoc_add_string(d, o, "rule", rule);
}

/* The "analysis" object's keys of both sweeps: the model, the modes and their
 * rule, f1 and the damping. */
static bd_jnode *json_analysis(bd_jdoc *d, const bd_model *md, const bd_modes *m,
                               const char *model) {
  bd_jnode *a = bd_jdoc_add_object(d, NULL, "analysis");
  bd_jdoc_add_string(d, a, "model", model);
  bd_jdoc_add_string(d, a, "modes_method", bd_json_modes_method_name(bd_modes_method_used(m)));
  bd_jdoc_add_int(d, a, "modes", (long)bd_modes_count(m));
  json_modes_rule(d, a, md);
  bd_jdoc_add_number(d, a, "f1", bd_modes_frequency(m, 0));
  bd_jdoc_add_number(d, a, "damping_ratio", md->bridge.damping_ratio);
  return a;
}

/* The span of results[].alpha: the longest (bd_bridge_longest_span), as the
 * design's reference span and the resonance alpha rows use. */
static double json_alpha_span(const bd_model *md) {
  return md->bridge.span[bd_bridge_longest_span(&md->bridge)];
}

void bd_json_mf_sweep(bd_jdoc *d, const bd_model *md, const bd_modes *m, const bd_mf_result *res,
                      size_t i_defl, size_t i_moment) {
  bd_jnode *a = json_analysis(d, md, m, "moving constant forces (no interaction)");
  bd_jdoc_add_number(d, a, "free_vibration_time", md->analysis.free_vibration_time);
  bd_jdoc_add_string(d, a, "direction", bd_json_direction_name(md->vehicles[0].direction));
  bd_jdoc_add_string(d, a, "daf_definition", bd_json_daf_definition);
  bd_jnode *arr = bd_jdoc_add_array(d, NULL, "results");
  for (size_t k = 0; k < md->speeds.n; k++) {
    bd_jnode *o = bd_jdoc_add_object(d, arr, NULL);
    bd_jdoc_add_number(d, o, "speed", res[k].speed);
    bd_jdoc_add_number(d, o, "alpha",
                       bd_span_alpha(res[k].speed, json_alpha_span(md), bd_modes_frequency(m, 0)));
    bd_jdoc_add_number(d, o, "dt", res[k].dt);
    bd_jdoc_add_int(d, o, "steps", (long)res[k].steps);
    bd_json_daf(d, o, &res[k].daf);
  }
  bd_jnode *x = bd_jdoc_add_object(d, NULL, "max");
  bd_jdoc_add_number(d, x, "daf_deflection", res[i_defl].daf.daf_deflection);
  bd_jdoc_add_number(d, x, "speed_deflection", res[i_defl].speed);
  bd_jdoc_add_number(d, x, "daf_moment", res[i_moment].daf.daf_moment);
  bd_jdoc_add_number(d, x, "speed_moment", res[i_moment].speed);
  bd_jdoc_add_number(d, NULL, "critical_speed", res[i_defl].speed);
  bd_jdoc_add_string(d, NULL, "critical_speed_definition",
                     "speed of the largest deflection DAF over the speeds analysed");
}

static void json_speed(bd_jdoc *d, bd_jnode *o, const bd_model *md, const bd_modes *m,
                       const bd_sim_speed *s) {
  bd_jdoc_add_number(d, o, "speed", s->speed);
  bd_jdoc_add_number(d, o, "alpha", bd_span_alpha(s->speed, json_alpha_span(md), bd_modes_frequency(m, 0)));
  bd_jdoc_add_number(d, o, "dt", s->dt);
  bd_jdoc_add_int(d, o, "steps", (long)s->steps);
  bd_jdoc_add_int(d, o, "profiles", (long)s->n_profiles);
  bd_jdoc_add_number(d, o, "daf_deflection", s->daf_deflection.mean);
  bd_jdoc_add_number(d, o, "daf_moment", s->daf_moment.mean);
  bd_jdoc_add_number(d, o, "fdaf_deflection", s->fdaf_deflection.mean);
  bd_jdoc_add_number(d, o, "fdaf_moment", s->fdaf_moment.mean);
  bd_jdoc_add_number(d, o, "static_max_deflection", s->first.static_max_deflection);
  bd_jdoc_add_number(d, o, "dynamic_max_deflection", s->first.dynamic_max_deflection);
  bd_jnode *st = bd_jdoc_add_object(d, o, "statistics");
  bd_json_stats(d, st, "daf_deflection", &s->daf_deflection);
  bd_json_stats(d, st, "daf_moment", &s->daf_moment);
  bd_json_stats(d, st, "fdaf_deflection", &s->fdaf_deflection);
  bd_json_stats(d, st, "fdaf_moment", &s->fdaf_moment);
  bd_json_daf(d, bd_jdoc_add_object(d, o, "profile0"), &s->first);
  bd_jdoc_add_number(d, o, "max_axle_force_ratio", s->max_force_ratio);
  bd_jnode *af = bd_jdoc_add_array(d, o, "axle_forces");
  for (size_t c = 0; c < s->n_contacts; c++) {
    bd_jnode *e = bd_jdoc_add_object(d, af, NULL);
    bd_jdoc_add_int(d, e, "contact", (long)c);
    bd_jdoc_add_number(d, e, "static", s->static_force[c]);
    bd_jdoc_add_number(d, e, "max", s->max_force[c]);
    bd_jdoc_add_number(d, e, "ratio", s->static_force[c] > 0 ? s->max_force[c] / s->static_force[c] : 0.0);
  }
  bd_jdoc_add_int(d, o, "max_axle_force_contact", (long)s->max_force_axle);
  bd_jnode *cl = bd_jdoc_add_object(d, o, "contact_loss");
  bd_jdoc_add_int(d, cl, "count", (long)s->contact_losses);
  if (s->has_loss) {
    bd_jnode *f = bd_jdoc_add_object(d, cl, "first");
    bd_jdoc_add_int(d, f, "profile", (long)s->profile_first_loss);
    bd_jdoc_add_number(d, f, "t", s->first_loss.t);
    bd_jdoc_add_number(d, f, "x", s->first_loss.x);
    bd_jdoc_add_int(d, f, "vehicle", (long)s->first_loss.vehicle);
    bd_jdoc_add_int(d, f, "axle", (long)s->first_loss.axle);
  }
  if (s->stopped) bd_jdoc_add_number(d, o, "stopped_min_speed", s->min_speed);
}

void bd_json_sim_sweep(bd_jdoc *d, const bd_model *md, const bd_modes *m, const bd_sim_speed *res,
                       const bd_sim_summary *sum, const bd_warnings *ws) {
  bd_jnode *a = json_analysis(d, md, m, "vehicle-bridge interaction (Newmark average acceleration)");
  bd_jdoc_add_int(d, a, "vehicles", (long)md->n_vehicles);
  bd_jdoc_add_int(d, a, "road_profiles", (long)res[0].n_profiles);
  bd_jdoc_add_int(d, a, "road_seed", (long)md->road.params.seed);
  bd_jdoc_add_number(d, a, "characteristic_k", md->analysis.characteristic_k);
  bd_jdoc_add_string(d, a, "daf_definition", bd_json_daf_definition);
  bd_jdoc_add_string(d, a, "statistics_definition",
                     "per speed over the road profiles: mean, sample sd (n-1), min, max, "
                     "Student-t confidence interval of the mean, characteristic = mean + k sd; "
                     "results[].daf_* are the means");
  bd_jnode *arr = bd_jdoc_add_array(d, NULL, "results");
  for (size_t k = 0; k < md->speeds.n; k++)
    json_speed(d, bd_jdoc_add_object(d, arr, NULL), md, m, &res[k]);
  bd_jnode *x = bd_jdoc_add_object(d, NULL, "max");
  bd_jdoc_add_number(d, x, "daf_deflection", res[sum->i_critical].daf_deflection.mean);
  bd_jdoc_add_number(d, x, "speed_deflection", res[sum->i_critical].speed);
  bd_jdoc_add_number(d, x, "daf_moment", res[sum->i_moment].daf_moment.mean);
  bd_jdoc_add_number(d, x, "speed_moment", res[sum->i_moment].speed);
  bd_jdoc_add_number(d, x, "characteristic_daf_moment",
                     res[sum->i_characteristic].daf_moment.characteristic);
  bd_jdoc_add_number(d, x, "speed_characteristic", res[sum->i_characteristic].speed);
  bd_jdoc_add_number(d, NULL, "critical_speed", res[sum->i_critical].speed);
  bd_jdoc_add_string(d, NULL, "critical_speed_definition",
                     "speed of the largest mean deflection DAF over the speeds analysed");
  if (sum->convergence_checked) {
    bd_design_convergence c = bd_design_convergence_of(sum, &res[sum->i_critical]);
    bd_json_convergence(d, NULL, &c);
  }
  bd_json_warnings(d, NULL, ws, md->project.us_units);
}

bd_jnode *bd_json_deck_sweep_head(bd_jdoc *j, const bd_model *md, const char *solver,
                                  const char *daf_definition, size_t n_points,
                                  const bd_deck_modes *m) {
  bd_json_program(j, md, "simulate");
  bd_json_deck(j, NULL, &md->bridge);
  bd_jnode *an = bd_jdoc_add_object(j, NULL, "analysis");
  bd_jdoc_add_string(j, an, "solver", solver);
  bd_jdoc_add_string(j, an, "daf_definition", daf_definition);
  bd_jdoc_add_number(j, an, "vehicle_y", bd_model_vehicle_y(md, 0));
  bd_jdoc_add_number(j, an, "track_width", bd_model_vehicle_track(md, 0));
  bd_json_vehicle_roll(j, an, md);
  bd_jdoc_add_int(j, an, "response_points", (long)n_points);
  bd_jdoc_add_string(j, an, "governing_point_rule", bd_deck_governing_rule());
  bd_jdoc_add_string(j, an, "reaction_definition", bd_deck_reaction_rule());
  bd_json_deck_modes(j, NULL, m);
  return an;
}

/* The DAFs of one effect of profile 0 under names ending in `what`; the
 * points as point_daf`pt` and point_fdaf`pt` (the deflection's as the
 * moving forces'). */
static void json_deck_effect(bd_jdoc *j, bd_jnode *ro, const bd_load_point *pts,
                             const bd_deck_daf *e, const char *what, const char *pt) {
  char key[64];
  snprintf(key, sizeof key, "fdaf_%s", what);
  bd_jdoc_add_number(j, ro, key, e->fdaf);
  snprintf(key, sizeof key, "static_max_%s", what);
  bd_jdoc_add_number(j, ro, key, e->static_max);
  snprintf(key, sizeof key, "dynamic_max_%s", what);
  bd_jdoc_add_number(j, ro, key, e->dynamic_max);
  snprintf(key, sizeof key, "point_daf%s", pt);
  bd_json_deck_point(j, ro, key, &pts[e->point_static]);
  snprintf(key, sizeof key, "point_fdaf%s", pt);
  bd_json_deck_point(j, ro, key, &pts[e->point_dynamic]);
}

/* The support reactions of one crossing: the governing support's under the
 * beam's names (the largest static reaction), every support in
 * `reactions`. */
static void json_deck_reactions(bd_jdoc *j, bd_jnode *ro, const bd_deck_reaction *r, size_t n,
                                size_t g) {
  if (!n) return;
  bd_jdoc_add_number(j, ro, "daf_reaction", r[g].daf);
  bd_jdoc_add_int(j, ro, "support_static_reaction", (long)r[g].support);
  bd_jdoc_add_number(j, ro, "static_max_reaction", r[g].static_max);
  bd_jdoc_add_number(j, ro, "dynamic_max_reaction", r[g].dynamic_max);
  bd_jnode *arr = bd_jdoc_add_array(j, ro, "reactions");
  for (size_t k = 0; k < n; k++) {
    bd_jnode *o = bd_jdoc_add_object(j, arr, NULL);
    bd_jdoc_add_int(j, o, "support", (long)r[k].support);
    bd_jdoc_add_number(j, o, "x", r[k].x);
    bd_jdoc_add_number(j, o, "static_max", r[k].static_max);
    bd_jdoc_add_number(j, o, "static_min", r[k].static_min);
    bd_jdoc_add_number(j, o, "dynamic_max", r[k].dynamic_max);
    bd_jdoc_add_number(j, o, "dynamic_min", r[k].dynamic_min);
    bd_jdoc_add_number(j, o, "daf", r[k].daf);
  }
}

/* The checks of a deck sweep (simulate.h) as the beam's `convergence`, and
 * the findings. */
static void json_deck_tail(bd_jdoc *j, const bd_model *md, const bd_sim_summary *sum,
                           double speed, double dt, const bd_warnings *ws) {
  if (sum->convergence_checked) {
    bd_sim_speed crit;
    memset(&crit, 0, sizeof crit);
    crit.speed = speed;
    crit.dt = dt;
    bd_design_convergence c = bd_design_convergence_of(sum, &crit);
    bd_json_convergence(j, NULL, &c);
  }
  bd_json_warnings(j, NULL, ws, md->project.us_units);
}

void bd_json_deck_sweep(bd_jdoc *j, const bd_model *md, const bd_simulate_deck_result *r,
                        const bd_warnings *ws) {
  bd_json_deck_sweep_head(j, md, "moving wheel forces, exact modal step (deck_mf)",
                          "DAmF: max over time of the effect at the point (x, y) of its "
                          "largest static value / that static maximum; FDAmF: max over "
                          "time and points / the static maximum anywhere; moment: "
                          "beam_torsion the section's bending moment, plate the moment per "
                          "unit width Mx",
                          r->n_points, r->modes);
  bd_jnode *arr = bd_jdoc_add_array(j, NULL, "results");
  for (size_t k = 0; k < r->n_speeds; k++) {
    const bd_deck_mf_result *x = &r->result[k];
    bd_jnode *ro = bd_jdoc_add_object(j, arr, NULL);
    bd_jdoc_add_number(j, ro, "speed", x->speed);
    bd_jdoc_add_number(j, ro, "dt", x->dt);
    bd_jdoc_add_number(j, ro, "daf_deflection", x->daf);
    bd_jdoc_add_number(j, ro, "fdaf_deflection", x->fdaf);
    bd_jdoc_add_number(j, ro, "static_max_deflection", x->static_max);
    bd_jdoc_add_number(j, ro, "dynamic_max_deflection", x->dynamic_max);
    bd_json_deck_point(j, ro, "point_daf", &r->point[x->point_static]);
    bd_json_deck_point(j, ro, "point_fdaf", &r->point[x->point_dynamic]);
    bd_jdoc_add_number(j, ro, "daf_moment", x->moment.daf);
    json_deck_effect(j, ro, r->point, &x->moment, "moment", "_moment");
    json_deck_reactions(j, ro, x->reaction, x->n_reactions, x->reaction_governing);
  }
  bd_jnode *mx = bd_jdoc_add_object(j, NULL, "max");
  bd_jdoc_add_number(j, mx, "daf_deflection", r->result[r->i_max].daf);
  bd_jdoc_add_number(j, mx, "speed", r->result[r->i_max].speed);
  bd_jdoc_add_number(j, mx, "daf_moment", r->result[r->i_moment].moment.daf);
  bd_jdoc_add_number(j, mx, "speed_moment", r->result[r->i_moment].speed);
  const bd_deck_mf_result *xr = &r->result[r->i_reaction];
  if (xr->n_reactions) {
    bd_jdoc_add_number(j, mx, "daf_reaction", xr->reaction[xr->reaction_governing].daf);
    bd_jdoc_add_number(j, mx, "speed_reaction", xr->speed);
  }
  const bd_deck_mf_result *c = &r->result[r->summary.i_critical];
  json_deck_tail(j, md, &r->summary, c->speed, c->dt, ws);
}

void bd_json_deck_vbi_sweep(bd_jdoc *j, const bd_model *md, const bd_simulate_deck_vbi_result *r,
                            const bd_warnings *ws) {
  bd_jnode *an = bd_json_deck_sweep_head(
      j, md, "vehicle-bridge interaction on the deck (vbi_deck)",
      "DAmF: max over time of the effect at the point (x, y) of its largest static value / "
      "that static maximum; FDAmF: max over time and points / the static maximum anywhere; "
      "moment: beam_torsion the section's bending moment, plate the moment per unit width Mx; "
      "daf_* are means over the road profiles, statistics per speed as the beam's "
      "(characteristic = mean + k sd), the rest is profile 0",
      r->n_points, r->modes);
  bd_jdoc_add_int(j, an, "road_profiles", (long)r->n_roads);
  bd_jdoc_add_number(j, an, "characteristic_k", md->analysis.characteristic_k);
  bd_jnode *arr = bd_jdoc_add_array(j, NULL, "results");
  for (size_t k = 0; k < r->n_speeds; k++) {
    const bd_simulate_deck_vbi_speed *s = &r->result[k];
    bd_jnode *ro = bd_jdoc_add_object(j, arr, NULL);
    bd_jdoc_add_number(j, ro, "speed", s->speed);
    bd_jdoc_add_number(j, ro, "dt", s->first.vbi.dt);
    bd_jdoc_add_number(j, ro, "daf_deflection", s->daf_deflection.mean);
    bd_jdoc_add_number(j, ro, "daf_moment", s->daf_moment.mean);
    bd_jdoc_add_number(j, ro, "max_daf_deflection", s->daf_deflection.max);
    bd_jdoc_add_number(j, ro, "max_daf_moment", s->daf_moment.max);
    bd_jnode *st = bd_jdoc_add_object(j, ro, "statistics");
    bd_json_stats(j, st, "daf_deflection", &s->daf_deflection);
    bd_json_stats(j, st, "daf_moment", &s->daf_moment);
    json_deck_effect(j, ro, r->point, &s->first.deflection, "deflection", "");
    json_deck_effect(j, ro, r->point, &s->first.moment, "moment", "_moment");
    bd_jdoc_add_int(j, ro, "contact_losses", (long)s->contact_losses);
    bd_jdoc_add_bool(j, ro, "stopped", s->first.vbi.stopped);
    json_deck_reactions(j, ro, s->reaction, s->n_reactions, s->reaction_governing);
  }
  bd_jnode *mx = bd_jdoc_add_object(j, NULL, "max");
  bd_jdoc_add_number(j, mx, "daf_moment", r->result[r->i_max].daf_moment.mean);
  bd_jdoc_add_number(j, mx, "speed", r->result[r->i_max].speed);
  bd_jdoc_add_number(j, mx, "characteristic_daf_moment",
                     r->result[r->i_characteristic].daf_moment.characteristic);
  bd_jdoc_add_number(j, mx, "speed_characteristic", r->result[r->i_characteristic].speed);
  const bd_simulate_deck_vbi_speed *xr = &r->result[r->i_reaction];
  if (xr->n_reactions) {
    bd_jdoc_add_number(j, mx, "daf_reaction", xr->reaction[xr->reaction_governing].daf);
    bd_jdoc_add_number(j, mx, "speed_reaction", xr->speed);
  }
  const bd_simulate_deck_vbi_speed *c = &r->result[r->summary.i_critical];
  json_deck_tail(j, md, &r->summary, c->speed, c->first.vbi.dt, ws);
}
