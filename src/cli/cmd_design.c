/* cmd_design.c - `bridgedyn design FILE [--json OUT]`, `bridgedyn codes FILE`
 * and `bridgedyn resonance FILE`: the design job of design.h.
 *
 * The three commands share everything up to the result (model, rules, the
 * library axle, bd_design_run) and differ in what they print: design a
 * summary of the five steps, codes the comparison table, resonance the
 * resonance table.  --json writes the whole result (keys: README, "design
 * result") whichever command ran; design -o SHEET.pdf [--template NAME]
 * renders the calculation sheet of the same result (report.h).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/design.h"
#include "bridgedyn/report.h"
#include "bridgedyn/rules.h"
#include "bridgedyn/vehicle_io.h"
#include "cli.h"

typedef struct {
  bd_model *md;
  bd_rules *rules;
  const char *rules_dir;
  const bd_provision **prov;
  bd_design_options opt;
  bd_design_result *res;
} design_job;

static void job_free(design_job *j) {
  free(j->md);
  bd_rules_free(j->rules);
  free(j->prov);
  bd_design_result_free(j->res);
}

/* The single axle of E3/E4 from the vehicle library. */
static bd_status load_axle(design_job *j, bd_error *err) {
  const char *id = j->md->design.axle_vehicle[0] ? j->md->design.axle_vehicle : BD_DESIGN_AXLE_ID;
  char path[2048];
  snprintf(path, sizeof path, "%s/vehicles/%s.json", j->rules_dir, id);
  bd_status st = bd_vehicle_io_load(path, &j->opt.axle, j->opt.axle_name,
                                    sizeof j->opt.axle_name, err);
  if (st != BD_OK) return st;
  if (j->opt.axle.n_bodies != 1)
    return bd_error_set(err, BD_ERR_INPUT, "$.design.axle_vehicle",
                        "the design axle must be one body on one axle, \"%s\" has %zu bodies", id,
                        j->opt.axle.n_bodies);
  j->opt.has_axle = 1;
  return BD_OK;
}

static bd_status run_design(const cli_options *o, design_job *j, bd_error *err) {
  memset(j, 0, sizeof *j);
  j->md = cli_load_model(o->input, o->rules_dir, err);
  if (!j->md) return err->code;
  j->rules_dir = o->rules_dir ? o->rules_dir : bd_rules_default_dir();
  bd_status st = bd_rules_load(j->rules_dir, &j->rules, err);
  if (st != BD_OK) return st;
  size_t n = bd_rules_count(j->rules);
  j->prov = calloc(n ? n : 1, sizeof *j->prov);
  j->res = bd_design_result_alloc();
  if (!j->prov || !j->res) return bd_error_set(err, BD_ERR_NOMEM, "design", "out of memory");
  for (size_t i = 0; i < n; i++) j->prov[i] = bd_rules_get(j->rules, i);
  j->opt = bd_design_options_default();
  j->opt.prov = j->prov;
  j->opt.n_prov = n;
  j->opt.threads = o->threads;
  st = load_axle(j, err);
  if (st == BD_OK) st = bd_design_run(j->md, &j->opt, j->res, err);
  return st;
}

/* ---- printing ---- */

static void print_design(const bd_design_result *r) {
  const bd_design_frequency *f = &r->frequency;
  printf("Step 1 - frequency: f1 = %.4f Hz (%s), loaded with the design vehicle %.4f Hz\n", f->f1,
         f->modes_method == BD_MODES_CLOSED_FORM ? "closed form" : "finite elements", f->f_loaded);
  printf("  simple-span formula pi/(2 L^2) sqrt(EI/m), L = %.4g m: %.4f Hz\n", f->ref_L,
         f->f1_formula);
  if (f->check.has_band && f->check.band_in_range)
    printf("  EN 1991-2 band %.3f .. %.3f Hz: %s\n", f->check.band_lower, f->check.band_upper,
           f->outside_band ? "OUTSIDE the band" : "inside");
  if (f->check.has_deflection)
    printf("  n0 = 17.75/sqrt(delta0) = %.4f Hz (delta0 = %.2f mm)\n", f->check.n0_deflection,
           1000.0 * f->check.delta0);
  const bd_design_method *dm = &r->method;
  static const char *const lab[BD_M1959_N_EFFECTS] = {"E1", "E2", "E3", "E4"};
  printf("Steps 2-3 - 1959 method, span %.4g m: r = %.4f, p_full = %.3g, absorption %.3g\n",
         f->ref_L, dm->method.r, dm->method.p_full, dm->method.absorption);
  printf("  %-4s %10s %10s %10s\n", "", "computed", "closed", "used [%]");
  for (size_t e = 0; e < BD_M1959_N_EFFECTS; e++)
    printf("  %-4s %10.3f %10.3f %10.3f%s\n", lab[e], dm->computed.pct[e], dm->closed_max.pct[e],
           dm->used.pct[e], dm->overridden[e] ? "  (input)" : "");
  printf("  %-24s %12s %9s %10s\n", "candidate", "probability", "accepted", "incr. [%]");
  for (size_t k = 0; k < dm->method.n_candidates; k++) {
    const bd_method1959_candidate *c = &dm->method.candidate[k];
    printf("  %-24s %12.4g %9s %10.3f\n", c->name, c->probability, c->accepted ? "yes" : "no",
           c->increment_pct);
  }
  printf("  allowance %.3f%% (factor %.4f)%s\n", dm->method.allowance_pct, dm->allowance_factor,
         dm->method.governing != BD_METHOD1959_NONE ? "" : " (no combination accepted)");
  printf("Step 4 - %s\n", r->members.note);
  printf("Humar-Kashif envelope %.4f at phi = %.2f (alpha %.4f, kappa %.4f); simulated DAF "
         "mean %.4f, characteristic %.4f\n",
         r->envelope.envelope, r->envelope.phi_at, r->envelope.alpha, r->envelope.kappa,
         r->simulation.daf_mean, r->simulation.daf_char);
  printf("Step 5 - resonance: %zu flagged rows (bridgedyn resonance FILE for the table)\n",
         r->resonance.n_flags);
  printf("Assumptions:\n");
  for (size_t k = 0; k < r->n_assumptions; k++) printf("  - %s\n", r->assumption[k]);
}

static void print_codes(const bd_design_result *r) {
  const bd_codes_table *t = &r->codes;
  printf("Dynamic allowance compared with the codes (simulated DAF %s = %.4f, mean %.4f)\n",
         r->codes_input.daf_label, r->codes_input.daf_char, r->codes_input.daf_mean);
  printf("  %-24s %-32s %10s %8s %-14s %8s\n", "rule", "case", "value", "factor", "cover",
         "margin");
  for (size_t i = 0; i < t->n_rows; i++) {
    const bd_codes_row *w = &t->row[i];
    char val[32] = "-", fac[16] = "-", mar[16] = "-";
    if (w->has_value) snprintf(val, sizeof val, "%.4g %s", w->value, strcmp(w->value_unit, "1") ? w->value_unit : "");
    if (w->has_factor) snprintf(fac, sizeof fac, "%.4f", w->factor);
    if (w->has_margin) snprintf(mar, sizeof mar, "%+.4f", w->margin);
    printf("  %-24.24s %-32.32s %10s %8s %-14s %8s%s\n", w->rule_id, w->case_label, val, fac,
           bd_codes_cover_name(w->cover), mar,
           strcmp(w->status, "to-verify") == 0 ? "  (to verify)" : "");
  }
  printf("Provisions marked to verify: %s.\n", BD_CODES_TO_VERIFY_TEXT);
}

static void print_resonance(const bd_design_result *r) {
  const bd_resonance_result *s = &r->resonance;
  printf("Resonance check (margin %.0f%%, speeds %.2f .. %.2f m/s)\n", 100.0 * s->margin,
         r->resonance_input.v_min, r->resonance_input.v_max);
  printf("  frequency bands\n  %4s %9s %-14s %15s %-7s %8s\n", "mode", "f [Hz]", "band",
         "range [Hz]", "flag", "margin%");
  for (size_t i = 0; i < s->n_bands; i++) {
    const bd_resonance_band_row *b = &s->band[i];
    printf("  %4zu %9.3f %-14.14s %7.2f-%-7.2f %-7s %8.1f\n", b->mode + 1, b->f, b->band, b->f_lo,
           b->f_hi, bd_resonance_flag_name(b->flag), b->margin_percent);
  }
  printf("  speed-dependent excitation f = v / s\n  %-18s %8s %4s %9s %10s %-7s %8s\n", "source",
         "s [m]", "mode", "f [Hz]", "v_res m/s", "flag", "margin%");
  for (size_t i = 0; i < s->n_speed; i++) {
    const bd_resonance_speed_row *w = &s->speed[i];
    printf("  %-18.18s %8.3f %4zu %9.3f %10.2f %-7s %8.1f\n", w->source, w->spacing, w->mode + 1,
           w->f, w->v_res, bd_resonance_flag_name(w->flag), w->margin_percent);
  }
  printf("  moving-force peak speed v = 2 alpha L f1\n");
  for (size_t i = 0; i < s->n_alpha; i++) {
    const bd_resonance_alpha_row *a = &s->alpha[i];
    printf("  span %zu L = %.3f m: v = %.2f m/s %-7s alpha %.4f .. %.4f\n", a->span + 1, a->L,
           a->v_alpha, bd_resonance_flag_name(a->flag), a->alpha_min, a->alpha_max);
  }
  for (size_t i = 0; i < s->n_critical; i++)
    printf("  critical speed of the sweep %.2f m/s (alpha %.4f): %s\n", s->critical[i].v,
           s->critical[i].alpha, bd_resonance_flag_name(s->critical[i].flag));
  for (size_t i = 0; i < s->n_divine; i++)
    if (s->divine[i].has_band)
      printf("  span %zu: %s [%s]\n", s->divine[i].span + 1, s->divine[i].text, s->divine[i].rule_id);
  if (s->footbridge.applicable)
    printf("  footbridge comfort: %s\n", s->footbridge.text);
  printf("  %zu rows inside or near a band\n", s->n_flags);
}

/* ---- JSON (keys documented in README, "design result") ---- */

#define NUM(o, k, v) bd_jdoc_add_number(d, o, k, v)
#define INT(o, k, v) bd_jdoc_add_int(d, o, k, (long)(v))
#define STR(o, k, v) bd_jdoc_add_string(d, o, k, v)
#define BOOL(o, k, v) bd_jdoc_add_bool(d, o, k, v)

static const char *const section_kind_names[] = {"direct", "slab", "composite", "properties"};

static void json_section(bd_jdoc *d, bd_jnode *o, const bd_section *s) {
  STR(o, "type", section_kind_names[s->kind]);
  bd_jnode *in = bd_jdoc_add_object(d, o, "inputs");
  switch (s->kind) {
  case BD_SECTION_SLAB:
    NUM(in, "width", s->width), NUM(in, "depth", s->depth), NUM(in, "E", s->E);
    NUM(in, "density", s->density);
    break;
  case BD_SECTION_PROPERTIES:
    NUM(in, "E", s->E), NUM(in, "I", s->I), NUM(in, "area", s->area), NUM(in, "density", s->density);
    break;
  case BD_SECTION_COMPOSITE:
    NUM(in, "deck_width", s->width), NUM(in, "slab_thickness", s->depth);
    NUM(in, "E_concrete", s->E), NUM(in, "concrete_density", s->density);
    NUM(in, "E_steel", s->E_steel), NUM(in, "steel_density", s->steel_density);
    INT(in, "n_girders", s->n_girders), NUM(in, "girder_area", s->girder_area);
    NUM(in, "girder_I", s->girder_I), NUM(in, "girder_depth", s->girder_depth);
    NUM(in, "haunch", s->haunch);
    break;
  case BD_SECTION_DIRECT:
    break;
  }
  NUM(in, "superimposed_dead_load", s->superimposed_dead_load);
  if (s->E_rule[0]) {
    NUM(in, "concrete_strength", s->concrete_strength);
    bd_jdoc_add_string(d, in, "E_rule", s->E_rule);
  }
  bd_jnode *dv = bd_jdoc_add_object(d, o, "derived");
  NUM(dv, "EI", s->EI);
  NUM(dv, "mass_per_length", s->mass_per_length);
  if (s->kind != BD_SECTION_DIRECT) NUM(dv, "I", s->I), NUM(dv, "area", s->area);
  if (s->kind == BD_SECTION_COMPOSITE) {
    NUM(dv, "modular_ratio", s->modular_ratio);
    NUM(dv, "neutral_axis", s->neutral_axis);
  }
}

static void json_frequency(bd_jdoc *d, const bd_model *md, const bd_design_result *r) {
  const bd_design_frequency *f = &r->frequency;
  bd_jnode *o = bd_jdoc_add_object(d, NULL, "frequency");
  bd_jnode *sa = bd_jdoc_add_array(d, o, "sections");
  for (size_t i = 0; i < md->n_sections; i++) json_section(d, bd_jdoc_add_object(d, sa, NULL), &md->section[i]);
  bd_jdoc_add_numbers(d, o, "spans", md->bridge.span, md->bridge.n_spans);
  NUM(o, "damping_ratio", md->bridge.damping_ratio);
  STR(o, "modes_method", f->modes_method == BD_MODES_CLOSED_FORM ? "closed_form" : "fe");
  bd_jdoc_add_numbers(d, o, "frequencies", f->frequency, f->n_modes);
  NUM(o, "f1", f->f1);
  bd_jnode *rs = bd_jdoc_add_object(d, o, "reference_span");
  INT(rs, "index", f->ref_span);
  NUM(rs, "length", f->ref_L);
  NUM(rs, "mass", f->ref_mass);
  NUM(rs, "EI", f->ref_EI);
  NUM(rs, "mass_per_length", f->ref_m);
  NUM(o, "f1_formula", f->f1_formula);
  const bd_freqcheck *c = &f->check;
  bd_jnode *cc = bd_jdoc_add_object(d, o, "cross_checks");
  NUM(cc, "span_used", c->L);
  bd_jnode *b = bd_jdoc_add_object(d, cc, "band");
  STR(b, "rule", "en1991-2.freq-limits");
  BOOL(b, "applicable", c->has_band && c->band_in_range);
  if (c->has_band && c->band_in_range) {
    NUM(b, "lower", c->band_lower), NUM(b, "upper", c->band_upper);
    BOOL(b, "within_band", c->within_band);
  }
  BOOL(cc, "outside_band", f->outside_band);
  if (c->has_deflection) {
    bd_jnode *x = bd_jdoc_add_object(d, cc, "deflection");
    STR(x, "rule", "en1991-2.n0-deflection");
    NUM(x, "delta0", c->delta0), NUM(x, "x", c->x_delta0), NUM(x, "n0", c->n0_deflection);
  }
  if (c->has_f2) {
    bd_jnode *x = bd_jdoc_add_object(d, cc, "f2");
    STR(x, "rule", "en1991-1-4.f2");
    NUM(x, "K", c->K), STR(x, "support", c->f2_support), NUM(x, "n1", c->n1_f2);
  }
  bd_jnode *lf = bd_jdoc_add_object(d, o, "loaded_frequency");
  STR(lf, "method", "Rayleigh: f_loaded = f1 / sqrt(1 + sum_j M_j phi_1(x_j)^2), mass-normalised "
                    "phi_1, M_j = static axle load / g, design vehicle at the front-axle position "
                    "of the largest static midspan moment of the reference span");
  NUM(lf, "x_midspan", f->x_midspan);
  NUM(lf, "front_axle_position", f->front_position);
  bd_jnode *ax = bd_jdoc_add_array(d, lf, "axles");
  for (size_t k = 0; k < f->n_axles_on; k++) {
    bd_jnode *a = bd_jdoc_add_object(d, ax, NULL);
    NUM(a, "x", f->axle_x[k]), NUM(a, "mass", f->axle_mass[k]), NUM(a, "phi1", f->axle_phi1[k]);
  }
  NUM(lf, "sum_M_phi2", f->added);
  NUM(lf, "f_loaded", f->f_loaded);
}

/* E1..E(n) [%]; n = 3 for the closed forms (E4 has none). */
static void json_effects(bd_jdoc *d, bd_jnode *o, const char *key, const bd_method1959_effects *e,
                         size_t n) {
  bd_jnode *x = bd_jdoc_add_object(d, o, key);
  static const char *const lab[BD_M1959_N_EFFECTS] = {"E1", "E2", "E3", "E4"};
  for (size_t k = 0; k < n && k < BD_M1959_N_EFFECTS; k++) NUM(x, lab[k], e->pct[k]);
}

static void json_speed_effects(bd_jdoc *d, bd_jnode *arr, const bd_design_effect_speed *e) {
  bd_jnode *o = bd_jdoc_add_object(d, arr, NULL);
  NUM(o, "speed", e->speed), NUM(o, "n", e->n);
  NUM(o, "daf_rolling", e->daf_rolling), NUM(o, "rolling_pct", e->rolling_pct);
  NUM(o, "E1", e->e1_pct), NUM(o, "E2", e->e2_pct);
  NUM(o, "daf_still", e->daf_still), NUM(o, "daf_bounce_pos", e->daf_bounce_pos);
  NUM(o, "daf_bounce_neg", e->daf_bounce_neg), NUM(o, "E3", e->e3_pct);
  bd_jdoc_add_numbers(d, o, "daf_plank", e->daf_plank, BD_DESIGN_PLANK_POSITIONS);
  INT(o, "plank_contact_losses", e->plank_losses);
  NUM(o, "E4", e->e4_pct);
  BOOL(o, "closed_form_defined", e->e1_closed_ok);
  json_effects(d, o, "closed_form", &e->closed, 3);
}

static void json_params(bd_jdoc *d, bd_jnode *o, const bd_method1959_params *p) {
  bd_jnode *x = bd_jdoc_add_object(d, o, "params");
  const double v[BD_DESIGN_N_PROBABILITIES] = {
      p->p_free_in_phase,          p->p_oscillating,
      p->p_oscillating_in_phase,   p->p_obstruction_both_lanes,
      p->p_obstruction_middle_fifth, p->acceptance_threshold,
      p->pulsating_fraction,       p->p_combination_in_phase};
  for (size_t k = 0; k < BD_DESIGN_N_PROBABILITIES; k++) NUM(x, bd_design_probability_name(k), v[k]);
  INT(x, "max_axles", p->max_axles);
  INT(x, "n_lanes", p->n_lanes);
  NUM(x, "axle_load", p->axle_load);
  NUM(x, "heavy_fraction", p->heavy_fraction);
  NUM(x, "truck_spacing", p->truck_spacing);
}

static void json_candidates(bd_jdoc *d, bd_jnode *o, const bd_method1959_result *m) {
  bd_jnode *arr = bd_jdoc_add_array(d, o, "candidates");
  for (size_t k = 0; k < m->n_candidates; k++) {
    const bd_method1959_candidate *c = &m->candidate[k];
    bd_jnode *x = bd_jdoc_add_object(d, arr, NULL);
    STR(x, "name", c->name), STR(x, "description", c->description), STR(x, "formula", c->formula);
    double ax[BD_M1959_N_EFFECTS];
    for (size_t e = 0; e < BD_M1959_N_EFFECTS; e++) ax[e] = (double)c->axles[e];
    bd_jdoc_add_numbers(d, x, "axles", ax, BD_M1959_N_EFFECTS);
    NUM(x, "probability", c->probability), BOOL(x, "accepted", c->accepted);
    NUM(x, "increment_pct", c->increment_pct);
  }
}

static void json_method(bd_jdoc *d, const bd_design_result *r) {
  const bd_design_method *dm = &r->method;
  const bd_method1959_result *m = &dm->method;
  bd_jnode *o = bd_jdoc_add_object(d, NULL, "method1959");
  NUM(o, "span", m->span);
  double v[BD_DESIGN_MAX_SPEEDS];
  for (size_t k = 0; k < dm->n_speeds; k++) v[k] = dm->at[k].speed;
  bd_jdoc_add_numbers(d, o, "design_speeds", v, dm->n_speeds);
  NUM(o, "axle_load", dm->axle_load), NUM(o, "pulsating_fraction", dm->pulsating_fraction);
  NUM(o, "vehicle_frequency", dm->vehicle_frequency), NUM(o, "axle_mass", dm->axle_mass);
  NUM(o, "wheel_radius", dm->wheel_radius);
  bd_jdoc_add_numbers(d, o, "plank_positions", dm->plank_position, BD_DESIGN_PLANK_POSITIONS);
  bd_jnode *ps = bd_jdoc_add_array(d, o, "per_speed");
  for (size_t k = 0; k < dm->n_speeds; k++) json_speed_effects(d, ps, &dm->at[k]);
  json_effects(d, o, "computed", &dm->computed, BD_M1959_N_EFFECTS);
  json_effects(d, o, "closed_form", &dm->closed_max, 3);
  json_effects(d, o, "used", &dm->used, BD_M1959_N_EFFECTS);
  bd_jnode *ov = bd_jdoc_add_object(d, o, "overridden");
  static const char *const lab[BD_M1959_N_EFFECTS] = {"E1", "E2", "E3", "E4"};
  for (size_t e = 0; e < BD_M1959_N_EFFECTS; e++) BOOL(ov, lab[e], dm->overridden[e]);
  json_params(d, o, &dm->params);
  NUM(o, "r", m->r), BOOL(o, "r_computed", m->r_computed);
  if (m->r_computed || m->p_full_computed) {
    bd_jnode *x = bd_jdoc_add_object(d, o, "ratio");
    NUM(x, "axle_moment", m->ratio.axle_moment), NUM(x, "truck_moment", m->ratio.truck_moment);
    NUM(x, "lane_moment", m->ratio.lane_moment), NUM(x, "design_moment", m->ratio.design_moment);
    BOOL(x, "lane_governs", m->ratio.lane_governs), NUM(x, "r", m->ratio.r);
  }
  NUM(o, "p_full", m->p_full), BOOL(o, "p_full_computed", m->p_full_computed);
  if (m->p_full_computed) {
    bd_jnode *x = bd_jdoc_add_object(d, o, "traffic");
    INT(x, "trucks_per_lane", m->traffic.trucks_per_lane), INT(x, "n_trucks", m->traffic.n_trucks);
    INT(x, "k_heavy", m->traffic.k_heavy), BOOL(x, "reachable", m->traffic.reachable);
    NUM(x, "p_exactly", m->traffic.p_exactly), NUM(x, "p_at_least", m->traffic.p_at_least);
  }
  NUM(o, "absorption", m->absorption), BOOL(o, "absorption_computed", m->absorption_computed);
  NUM(o, "threshold", m->threshold), INT(o, "n_axles", m->n_axles);
  json_candidates(d, o, m);
  NUM(o, "allowance_pct", m->allowance_pct), NUM(o, "allowance_factor", dm->allowance_factor);
  STR(o, "governing", m->governing != BD_METHOD1959_NONE ? m->candidate[m->governing].name : "");
  BOOL(o, "axle_limit_reached", m->axle_limit_reached);
}

static void json_members_envelope_sim(bd_jdoc *d, const bd_design_result *r) {
  bd_jnode *o = bd_jdoc_add_object(d, NULL, "members");
  STR(o, "note", r->members.note);
  NUM(o, "daf_reaction", r->members.daf_reaction), NUM(o, "speed_reaction", r->members.speed_reaction);
  NUM(o, "daf_moment", r->members.daf_moment);
  const bd_design_envelope *e = &r->envelope;
  o = bd_jdoc_add_object(d, NULL, "humar_kashif");
  NUM(o, "speed", e->speed), NUM(o, "alpha", e->alpha), NUM(o, "kappa", e->kappa);
  NUM(o, "s_over_l", e->s_over_l), NUM(o, "vehicle_mass", e->vehicle_mass);
  bd_jdoc_add_numbers(d, o, "phi", e->phi, BD_DESIGN_HK_POINTS);
  bd_jdoc_add_numbers(d, o, "daf", e->daf, BD_DESIGN_HK_POINTS);
  NUM(o, "envelope", e->envelope), NUM(o, "phi_at", e->phi_at);
  const bd_design_simulation *s = &r->simulation;
  o = bd_jdoc_add_object(d, NULL, "simulation");
  INT(o, "speeds", s->n_speeds), INT(o, "profiles", s->n_profiles), NUM(o, "k", s->k);
  NUM(o, "daf_mean", s->daf_mean), NUM(o, "speed_mean", s->speed_mean);
  NUM(o, "daf_characteristic", s->daf_char), NUM(o, "sd_characteristic", s->sd_char);
  NUM(o, "speed_characteristic", s->speed_char);
  NUM(o, "critical_speed", s->critical_speed), NUM(o, "daf_deflection", s->daf_deflection);
  INT(o, "contact_losses", s->contact_losses);
}

static void json_codes(bd_jdoc *d, const bd_design_result *r) {
  bd_jnode *o = bd_jdoc_add_object(d, NULL, "codes");
  const bd_codes_input *in = &r->codes_input;
  NUM(o, "f1", in->f1), INT(o, "ref_span", in->ref_span), STR(o, "material", in->material);
  NUM(o, "daf_characteristic", in->daf_char), NUM(o, "daf_mean", in->daf_mean);
  STR(o, "daf_label", in->daf_label);
  bd_jnode *arr = bd_jdoc_add_array(d, o, "rows");
  for (size_t i = 0; i < r->codes.n_rows; i++) {
    const bd_codes_row *w = &r->codes.row[i];
    bd_jnode *x = bd_jdoc_add_object(d, arr, NULL);
    STR(x, "rule", w->rule_id), STR(x, "code", w->code), STR(x, "edition", w->edition);
    STR(x, "clause", w->clause), STR(x, "status", w->status), STR(x, "status_text", w->status_text);
    STR(x, "case", w->case_label), STR(x, "quantity", w->quantity);
    BOOL(x, "applicable", w->applicable);
    if (w->has_value) NUM(x, "value", w->value), STR(x, "value_unit", w->value_unit);
    if (w->has_factor) NUM(x, "factor", w->factor);
    STR(x, "applies_to", w->applies_to), STR(x, "scope", bd_codes_scope_name(w->scope));
    BOOL(x, "like_for_like", w->like_for_like), STR(x, "cover", bd_codes_cover_name(w->cover));
    if (w->has_margin) NUM(x, "daf_compared", w->daf_compared), NUM(x, "margin", w->margin);
    STR(x, "note", w->note);
  }
}

static void json_resonance(bd_jdoc *d, const bd_design_result *r) {
  const bd_resonance_result *s = &r->resonance;
  bd_jnode *o = bd_jdoc_add_object(d, NULL, "resonance");
  NUM(o, "margin", s->margin);
  NUM(o, "v_min", r->resonance_input.v_min), NUM(o, "v_max", r->resonance_input.v_max);
  bd_jnode *a = bd_jdoc_add_array(d, o, "bands");
  for (size_t i = 0; i < s->n_bands; i++) {
    const bd_resonance_band_row *b = &s->band[i];
    bd_jnode *x = bd_jdoc_add_object(d, a, NULL);
    INT(x, "mode", b->mode + 1), NUM(x, "f", b->f), STR(x, "band", b->band);
    NUM(x, "f_lo", b->f_lo), NUM(x, "f_hi", b->f_hi);
    STR(x, "flag", bd_resonance_flag_name(b->flag)), NUM(x, "margin_percent", b->margin_percent);
  }
  a = bd_jdoc_add_array(d, o, "speeds");
  for (size_t i = 0; i < s->n_speed; i++) {
    const bd_resonance_speed_row *w = &s->speed[i];
    bd_jnode *x = bd_jdoc_add_object(d, a, NULL);
    STR(x, "source", w->source), BOOL(x, "is_axle", w->is_axle), NUM(x, "spacing", w->spacing);
    INT(x, "mode", w->mode + 1), NUM(x, "f", w->f), NUM(x, "f_exc_min", w->f_exc_min);
    NUM(x, "f_exc_max", w->f_exc_max), NUM(x, "v_res", w->v_res), BOOL(x, "in_range", w->in_range);
    STR(x, "flag", bd_resonance_flag_name(w->flag)), NUM(x, "margin_percent", w->margin_percent);
  }
  a = bd_jdoc_add_array(d, o, "alpha");
  for (size_t i = 0; i < s->n_alpha; i++) {
    const bd_resonance_alpha_row *w = &s->alpha[i];
    bd_jnode *x = bd_jdoc_add_object(d, a, NULL);
    INT(x, "span", w->span + 1), NUM(x, "L", w->L), NUM(x, "f1", w->f1), NUM(x, "v_alpha", w->v_alpha);
    BOOL(x, "in_range", w->in_range), STR(x, "flag", bd_resonance_flag_name(w->flag));
    NUM(x, "margin_percent", w->margin_percent);
    NUM(x, "alpha_min", w->alpha_min), NUM(x, "alpha_max", w->alpha_max);
  }
  a = bd_jdoc_add_array(d, o, "critical");
  for (size_t i = 0; i < s->n_critical; i++) {
    const bd_resonance_critical_row *w = &s->critical[i];
    bd_jnode *x = bd_jdoc_add_object(d, a, NULL);
    NUM(x, "v", w->v), BOOL(x, "in_range", w->in_range);
    STR(x, "flag", bd_resonance_flag_name(w->flag)), NUM(x, "alpha", w->alpha);
  }
  a = bd_jdoc_add_array(d, o, "divine");
  for (size_t i = 0; i < s->n_divine; i++) {
    const bd_resonance_divine_row *w = &s->divine[i];
    bd_jnode *x = bd_jdoc_add_object(d, a, NULL);
    INT(x, "span", w->span + 1), NUM(x, "L", w->L), BOOL(x, "has_band", w->has_band);
    STR(x, "rule", w->rule_id), STR(x, "status", w->status), STR(x, "text", w->text);
    if (w->has_f_range) NUM(x, "f_lo", w->f_lo), NUM(x, "f_hi", w->f_hi), BOOL(x, "f1_within", w->f1_within);
  }
  const bd_resonance_footbridge *fb = &s->footbridge;
  bd_jnode *x = bd_jdoc_add_object(d, o, "footbridge");
  BOOL(x, "applicable", fb->applicable), BOOL(x, "required", fb->required);
  if (fb->applicable) {
    NUM(x, "check_below_hz", fb->check_below_hz), NUM(x, "a_limit", fb->a_limit);
    if (fb->has_accel) NUM(x, "accel", fb->accel), BOOL(x, "passed", fb->passed);
  }
  STR(x, "status", fb->status), STR(x, "text", fb->text);
  INT(o, "n_flags", s->n_flags);
  STR(o, "pulsating_note", s->pulsating_note);
}

static void json_rules(bd_jdoc *d, const design_job *j) {
  bd_jnode *o = bd_jdoc_add_object(d, NULL, "rules");
  STR(o, "dir", j->rules_dir);
  bd_jnode *a = bd_jdoc_add_array(d, o, "files");
  for (size_t i = 0; i < bd_rules_file_count(j->rules); i++) {
    bd_jnode *x = bd_jdoc_add_object(d, a, NULL);
    STR(x, "name", bd_rules_file_name(j->rules, i));
    STR(x, "sha256", bd_rules_file_sha256(j->rules, i));
    STR(x, "edition", bd_rules_file_edition(j->rules, i));
  }
  STR(o, "axle_vehicle", j->opt.has_axle ? j->opt.axle_name : "");
}

static int write_json(const char *command, const char *path, const design_job *j) {
  bd_jdoc *d = bd_jdoc_alloc();
  if (!d) {
    bd_error err;
    bd_error_init(&err);
    bd_error_set(&err, BD_ERR_NOMEM, command, "out of memory");
    return cli_fail(&err);
  }
  cli_add_program(d, command, j->md);
  json_rules(d, j);
  INT(NULL, "seed", j->res->seed);
  STR(NULL, "display_units", j->md->project.us_units ? "US" : "SI");
  bd_jnode *as = bd_jdoc_add_array(d, NULL, "assumptions");
  for (size_t k = 0; k < j->res->n_assumptions; k++) bd_jdoc_push_string(d, as, j->res->assumption[k]);
  json_frequency(d, j->md, j->res);
  json_method(d, j->res);
  json_members_envelope_sim(d, j->res);
  json_codes(d, j->res);
  json_resonance(d, j->res);
  int rc = cli_write_json(d, path);
  bd_jdoc_free(d);
  return rc;
}

/* The calculation sheet of the result (report.h). */
static int write_pdf(const cli_options *o, const design_job *j) {
  bd_error err;
  bd_error_init(&err);
  bd_report_params p = bd_report_params_default();
  if (o->template_name) p.template_name = o->template_name;
  p.rules_dir = j->rules_dir;
  p.threads = o->threads;
  if (bd_report_render(j->md, j->res, &p, o->pdf_out, &err) != BD_OK) return cli_fail(&err);
  return 0;
}

/* ---- the commands ---- */

static int design_command(int argc, char **argv, const char *command,
                          void (*print)(const bd_design_result *)) {
  cli_options o;
  const char *allowed = strcmp(command, "design") == 0 ? "json,o,template,rules,quiet,threads"
                                                        : "json,rules,quiet,threads";
  int rc = cli_parse(argc, argv, command, allowed, &o);
  if (rc) return rc;
  bd_error err;
  bd_error_init(&err);
  design_job j;
  if (run_design(&o, &j, &err) != BD_OK) {
    job_free(&j);
    return cli_fail(&err);
  }
  if (!o.quiet) print(j.res);
  if (o.json_out) rc = write_json(command, o.json_out, &j);
  if (rc == 0 && o.pdf_out) rc = write_pdf(&o, &j);
  job_free(&j);
  return rc;
}

int cmd_design(int argc, char **argv) { return design_command(argc, argv, "design", print_design); }
int cmd_codes(int argc, char **argv) { return design_command(argc, argv, "codes", print_codes); }
int cmd_resonance(int argc, char **argv) {
  return design_command(argc, argv, "resonance", print_resonance);
}
