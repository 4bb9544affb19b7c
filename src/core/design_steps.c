/* design_steps.c - the later steps of the design job: the simulated DAF
 * statistics with the user's vehicles, speeds and road (sim.c), the
 * convergence record, step 4 (members, [HRB1959]), the comparison with the
 * codes (codes.c) and the resonance check (resonance.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/history.h"
#include "design_internal.h"

static void road_assumption(bd_design_result *r) {
  bd_dsg_assume(r, "road: not given; the simulated DAF is for a smooth deck");
}

/* The simulated DAF statistics: bd_sim_run with the user's vehicles, speeds, road. */
bd_status bd_dsg_step_simulation(const bd_model *md, const bd_design_options *o, const bd_modes *m,
                                 bd_design_result *r, bd_error *err) {
  if (md->bridge.type != BD_DECK_BEAM) {
    bd_status dst = bd_dsg_deck_simulation(md, o->deck_modes, r, err);
    if (dst == BD_OK && !md->road.given) road_assumption(r);
    return dst;
  }
  bd_sim_speed *res = calloc(md->speeds.n, sizeof *res);
  if (!res) return bd_error_set(err, BD_ERR_NOMEM, "bd_design_run", "out of memory");
  bd_sim_options so = bd_sim_options_default();
  so.threads = o->threads;
  so.response = bd_sim_response_params(md);
  so.progress = bd_dsg_sim_progress;
  so.progress_ctx = (void *)o;
  bd_sim_summary sum;
  bd_status st = bd_sim_run(md, m, &so, res, &sum, err);
  if (st == BD_OK) bd_plausibility_sweep(res, md->speeds.n, &sum, &r->warnings);
  if (st == BD_OK) {
    bd_design_simulation *s = &r->simulation;
    s->n_speeds = md->speeds.n;
    s->n_profiles = res[0].n_profiles;
    s->k = md->analysis.characteristic_k;
    s->daf_mean = res[sum.i_moment].daf_moment.mean;
    s->speed_mean = res[sum.i_moment].speed;
    s->daf_char = res[sum.i_characteristic].daf_moment.characteristic;
    s->sd_char = res[sum.i_characteristic].daf_moment.sd;
    s->speed_char = res[sum.i_characteristic].speed;
    s->critical_speed = res[sum.i_critical].speed;
    s->daf_deflection = res[sum.i_critical].daf_deflection.mean;
    bd_design_members *mb = &r->members;
    for (size_t k = 0; k < md->speeds.n; k++) {
      s->contact_losses += res[k].contact_losses;
      if (res[k].first.daf_reaction > mb->daf_reaction) {
        mb->daf_reaction = res[k].first.daf_reaction;
        mb->speed_reaction = res[k].speed;
      }
    }
    mb->daf_moment = s->daf_mean;
    s->confidence = md->analysis.confidence;
    for (size_t k = 0; k < md->speeds.n; k++) {
      bd_design_speed_stats *p = &s->per_speed[k];
      p->speed = res[k].speed;
      p->daf_deflection = res[k].daf_deflection;
      p->daf_moment = res[k].daf_moment;
      p->fdaf_deflection = res[k].fdaf_deflection;
      p->fdaf_moment = res[k].fdaf_moment;
    }
    s->convergence = bd_design_convergence_of(&sum, &res[sum.i_critical]);
    if (!md->road.given) road_assumption(r);
    st = bd_history_record(md, m, s->critical_speed, r->frequency.x_midspan, &s->history, err);
  }
  free(res);
  return st;
}

bd_design_convergence bd_design_convergence_of(const bd_sim_summary *summary,
                                               const bd_sim_speed *critical) {
  bd_design_convergence c;
  memset(&c, 0, sizeof c);
  c.checked = summary->convergence_checked;
  c.speed = critical->speed;
  c.dt = critical->dt;
  c.dt_half = summary->convergence_dt;
  c.daf_moment_half_dt = summary->convergence_daf;
  c.change_moment = summary->convergence_change;
  c.change_deflection = summary->convergence_change_deflection;
  c.change_reaction = summary->convergence_change_reaction;
  c.modes_checked = summary->modes_checked;
  c.n_modes = summary->modes_n;
  c.n_modes_check = summary->modes_n_check;
  c.daf_moment_modes = summary->modes_daf;
  c.change_moment_modes = summary->modes_change;
  c.change_deflection_modes = summary->modes_change_deflection;
  c.change_reaction_modes = summary->modes_change_reaction;
  return c;
}

/* Step 4 ([HRB1959] design procedure, step 4). */
void bd_dsg_step_members(const bd_model *md, bd_design_result *r) {
  bd_design_members *mb = &r->members;
  char what[96], reaction[96];
  if (r->method.method.applicable)
    snprintf(what, sizeof what, "The allowance %.3g%% (factor %.4f)",
             r->method.method.allowance_pct, r->method.allowance_factor);
  else
    snprintf(what, sizeof what, "An allowance (the 1959 method gives none for this bridge)");
  snprintf(reaction, sizeof reaction, "the simulated support reaction (end shear) DAF is %.4f",
           mb->daf_reaction);
  snprintf(mb->note, sizeof mb->note,
           "%s applies to the midspan and quarter-point "
           "moments of simple spans of rolled shapes and plate girders, where the dynamic stress "
           "increase follows the increase of centreline deflection. It is NOT good for end shear "
           "on long spans nor for truss web members ([HRB1959] step 4): check those separately; "
           "%s.%s",
           what, reaction,
           md->bridge.n_spans > 1 ? " Continuous spans: the 1959 relation was derived for simple "
                                    "spans; apply it to the positive span moments with judgement."
                                  : "");
}

/* The comparison with the codes: three method rows passed in. */
bd_status bd_dsg_step_codes(const bd_model *md, const bd_design_options *o, bd_design_result *r,
                            bd_error *err) {
  bd_codes_input *in = &r->codes_input;
  bd_codes_input_default(in);
  const bd_bridge *b = &md->bridge;
  in->n_spans = b->n_spans < BD_CODES_MAX_SPANS ? b->n_spans : BD_CODES_MAX_SPANS;
  for (size_t i = 0; i < in->n_spans; i++) in->span[i] = b->span[i];
  in->ref_span = r->frequency.ref_span;
  in->f1 = r->frequency.f1;
  const bd_design_spec *d = &md->design;
  if (d->material[0]) {
    snprintf(in->material, sizeof in->material, "%s", d->material);
  } else if (md->section[0].kind == BD_SECTION_COMPOSITE) {
    snprintf(in->material, sizeof in->material, "composite");
    bd_dsg_assume(r, "material: not given; composite (from the section type)");
  } else {
    bd_dsg_assume(r, "material: not given; material-dependent rows (JRA) not applicable");
  }
  in->n_axles = (int)md->vehicle.n_axles;
  in->has_joint_distance = d->has_joint_distance;
  in->joint_distance = d->joint_distance;
  if (!d->has_joint_distance)
    bd_dsg_assume(r,
                  "distance from an expansion joint: not given; EN 1991-2 dphi_fat not evaluated");
  in->daf_effect = BD_CODES_EFFECT_MOMENT_POS;
  const bd_design_simulation *s = &r->simulation;
  /* compared with the simulated DAF only when the sweep ran */
  int sim = (r->parts & BD_DESIGN_PART_SIMULATION) != 0;
  in->has_daf = sim;
  in->daf_char = s->daf_char;
  in->has_daf_mean = sim;
  in->daf_mean = s->daf_mean;
  snprintf(in->daf_label, sizeof in->daf_label, "mean + %.3g sigma", s->k);
  bd_codes_extra *x = in->extra;
  snprintf(x[0].name, sizeof x[0].name, "1959 method");
  x[0].value = r->method.allowance_factor;
  snprintf(x[0].source, sizeof x[0].source, "[HRB1959] combination of effects, p_full(L) = %.3g",
           r->method.method.p_full);
  if (!r->method.method.applicable)
    snprintf(x[0].not_applicable, sizeof x[0].not_applicable, "%s",
             r->method.method.not_applicable);
  x[0].compare = 1;
  snprintf(x[1].name, sizeof x[1].name, "Humar-Kashif envelope");
  x[1].value = r->envelope.envelope;
  snprintf(x[1].source, sizeof x[1].source,
           "[HumarKashif1993], alpha %.3g, kappa %.3g, max at phi %.2f",
           r->envelope.alpha, r->envelope.kappa, r->envelope.phi_at);
  x[1].compare = 1;
  snprintf(x[2].name, sizeof x[2].name, "simulation (mean + %.3g sigma)", s->k);
  x[2].value = s->daf_char;
  snprintf(x[2].source, sizeof x[2].source, "simulation: %zu speeds x %zu road profiles",
           s->n_speeds, s->n_profiles);
  x[2].compare = 0;
  in->n_extra = sim ? 3 : 2;
  return bd_codes_compare(in, o->prov, o->n_prov, &r->codes, err);
}

/* Vehicle axle spacings of the design vehicle (distinct, > 0). */
static size_t axle_spacings(const bd_force_vehicle *v, double *s, size_t max) {
  size_t n = 0;
  for (size_t j = 1; j < v->n_axles && n < max; j++) {
    double d = v->offset[j] - v->offset[j - 1];
    int seen = 0;
    for (size_t k = 0; k < n; k++) seen |= fabs(s[k] - d) <= 1e-6 * d;
    if (d > 0.0 && !seen) s[n++] = d;
  }
  return n;
}

bd_status bd_dsg_step_resonance(const bd_model *md, const bd_design_options *o, bd_design_result *r,
                                bd_error *err) {
  bd_resonance_input *in = &r->resonance_input;
  bd_resonance_input_default(in);
  const bd_design_frequency *f = &r->frequency;
  in->n_freq = f->n_modes < BD_RES_MAX_FREQ ? f->n_modes : BD_RES_MAX_FREQ;
  for (size_t i = 0; i < in->n_freq; i++) in->freq[i] = f->frequency[i];
  const bd_bridge *b = &md->bridge;
  in->n_spans = b->n_spans < BD_RES_MAX_SPANS ? b->n_spans : BD_RES_MAX_SPANS;
  for (size_t i = 0; i < in->n_spans; i++) in->span[i] = b->span[i];
  in->v_min = fmin(md->speeds.v[0], r->design_speed_min);
  in->v_max = fmax(md->speeds.v[md->speeds.n - 1], r->design_speed_max);
  const bd_design_spec *d = &md->design;
  in->n_features = d->n_features < BD_RES_MAX_FEATURES ? d->n_features : BD_RES_MAX_FEATURES;
  for (size_t k = 0; k < in->n_features; k++) {
    snprintf(in->feature[k].name, sizeof in->feature[k].name, "%s", d->feature[k].name);
    in->feature[k].spacing = d->feature[k].spacing;
  }
  if (!d->n_features)
    bd_dsg_assume(r, "deck features: none given (no floor-beam / joint spacing check)");
  in->n_axle_spacings = axle_spacings(&md->vehicle, in->axle_spacing, BD_RES_MAX_AXLES);
  in->pedestrians = d->pedestrians;
  in->has_accel = d->has_peak_acceleration;
  in->accel_peak = d->peak_acceleration;
  if (!d->pedestrians) bd_dsg_assume(r, "pedestrians: not carried (no footbridge comfort check)");
  /* the sweep's critical speed, when the sweep ran */
  in->n_critical = (r->parts & BD_DESIGN_PART_SIMULATION) ? 1 : 0;
  in->critical_speed[0] = r->simulation.critical_speed;
  return bd_resonance_check(in, o->prov, o->n_prov, &r->resonance, err);
}
