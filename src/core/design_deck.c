/* design_deck.c - the design job on a deck with width (design.h, "a deck
 * with width"): the deck's modes with their kinds and their shapes across
 * the width (step 1), and the deck sweep of simulate.h as the design's
 * simulation, reduced to the DAmF at the governing point (x, y).
 *
 * Why a file of its own: the beam's steps (design_frequency.c,
 * design_steps.c) stay as they were (every beam result unchanged); a deck
 * replaces the list of frequencies and f1 after the beam's step 1, and the
 * sweep with its own.
 * Ref: [GuptaTraillNash1980] models A, B and C (the bending beam, the beam
 * with torsion, the orthotropic plate); DAmF / FDAmF as [GonzalezSchmidt2017]
 * with (x, y) points (deck_resp.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/quantity.h"
#include "bridgedyn/simulate.h"
#include "design_internal.h"

int bd_design_deck_interaction(const bd_model *md) {
  return !bd_model_is_moving_force(md) && md->vehicles[0].direction == +1;
}

/* The shapes across the width of the first modes at their x_max. */
static bd_status deck_shapes(const bd_deck_modes *m, bd_design_deck *dk, bd_error *err) {
  size_t nm = bd_deck_modes_count(m);
  double *phi = malloc(nm * sizeof *phi);
  if (!phi) return bd_error_set(err, BD_ERR_NOMEM, "bd_design_run", "out of memory");
  dk->n_shapes = nm < BD_DESIGN_DECK_SHAPES ? nm : BD_DESIGN_DECK_SHAPES;
  for (size_t j = 0; j < BD_DESIGN_DECK_NY; j++)
    dk->y[j] = 0.5 * dk->width - dk->width * (double)j / (double)(BD_DESIGN_DECK_NY - 1);
  for (size_t i = 0; i < dk->n_shapes; i++) {
    double big = 0.0;
    for (size_t j = 0; j < BD_DESIGN_DECK_NY; j++) {
      bd_deck_modes_eval(m, (bd_load_point){dk->shape[i].x_max, dk->y[j]}, phi, NULL);
      dk->across[i][j] = phi[i];
      if (fabs(phi[i]) > fabs(big)) big = phi[i];
    }
    /* +1 at the largest |phi| (the sign of a mode is arbitrary) */
    for (size_t j = 0; j < BD_DESIGN_DECK_NY; j++) dk->across[i][j] = big != 0.0 ? dk->across[i][j] / big : 0.0;
  }
  free(phi);
  return BD_OK;
}

/* The deck's modes into step 1's list (called after the beam's step 1). */
static bd_status deck_list(const bd_deck_modes *m, bd_design_result *r, bd_error *err) {
  bd_design_frequency *f = &r->frequency;
  bd_design_deck *dk = &r->deck;
  dk->n_modes_total = bd_deck_modes_count(m);
  dk->f1_beam = f->f1;
  f->modes_method = (int)bd_deck_modes_method_used(m);
  f->n_modes = dk->n_modes_total < BD_DESIGN_MAX_MODES ? dk->n_modes_total : BD_DESIGN_MAX_MODES;
  for (size_t i = 0; i < f->n_modes; i++) {
    f->frequency[i] = bd_deck_modes_frequency(m, i);
    dk->kind[i] = bd_deck_modes_kind(m, i);
    bd_deck_modes_order(m, i, &dk->order_m[i], &dk->order_n[i]);
    dk->damping[i] = bd_deck_modes_damping(m, i);
    dk->shape[i] = bd_deck_modes_shape(m, i);
  }
  dk->i_bending = bd_deck_modes_first_bending(m);
  if (dk->i_bending >= f->n_modes)
    return bd_error_set(err, BD_ERR_INPUT, "$.bridge",
                        "the first bending mode of the deck is mode %zu; the design lists the "
                        "first %d modes (torsion far softer than bending?)",
                        dk->i_bending + 1, BD_DESIGN_MAX_MODES);
  f->f1 = f->frequency[dk->i_bending];
  return deck_shapes(m, dk, err);
}

bd_status bd_dsg_deck_frequency(const bd_model *md, const bd_design_options *o,
                                bd_design_result *r, bd_error *err) {
  const bd_bridge *b = &md->bridge;
  bd_design_deck *dk = &r->deck;
  dk->type = b->type;
  dk->width = b->width;
  dk->vehicle_y = bd_model_vehicle_y(md, 0);
  dk->track = bd_model_vehicle_track(md, 0);
  dk->n_lanes = md->lanes.n_lanes < BD_MAX_LANES ? md->lanes.n_lanes : BD_MAX_LANES;
  for (size_t i = 0; i < dk->n_lanes; i++) dk->lane_y[i] = bd_model_lane_y(md, i);
  if (!o->deck_modes) /* bd_design_run solves them once for step 1 and the sweep */
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_design_run", "the deck's modes are not solved");
  bd_status st = deck_list(o->deck_modes, r, err);
  if (st != BD_OK) return st;
  bd_dsg_assume(r,
                "deck %s: f1 = %.4g Hz, the first bending mode (mode %zu of the deck) for the 1959 "
                "method, the frequency checks and the codes; the single-axle runs, the "
                "Humar-Kashif envelope, the loaded frequency and the static envelope on the "
                "deck's bending beam (section EI and mass, first mode %.4g Hz)",
                bd_deck_type_name(b->type), r->frequency.f1, dk->i_bending + 1, dk->f1_beam);
  return BD_OK;
}

/* The speeds of the largest mean and characteristic moment DAmF (the first
 * of equal ones). */
static void governing(bd_design_deck *dk) {
  dk->i_governing = dk->i_characteristic = 0;
  for (size_t k = 1; k < dk->n_speeds; k++) {
    const bd_stats *a = &dk->per_speed[k].daf_moment;
    if (a->mean > dk->per_speed[dk->i_governing].daf_moment.mean) dk->i_governing = k;
    if (a->characteristic > dk->per_speed[dk->i_characteristic].daf_moment.characteristic)
      dk->i_characteristic = k;
  }
}

/* The deck sweep's checks (simulate.h) as the beam's record and findings. */
static void checks(const bd_sim_summary *sum, double speed, double dt, bd_design_result *r) {
  bd_sim_speed crit;
  memset(&crit, 0, sizeof crit);
  crit.speed = speed;
  crit.dt = dt;
  r->simulation.convergence = bd_design_convergence_of(sum, &crit);
  bd_plausibility_convergence(sum, &r->warnings);
}

static bd_status sweep_forces(const bd_model *md, const bd_deck_modes *m, bd_design_result *r,
                              bd_error *err) {
  bd_design_deck *dk = &r->deck;
  bd_simulate_deck_result *s = NULL;
  bd_status st = bd_simulate_deck_with(md, m, &s, err);
  if (st == BD_OK && s->n_speeds) {
    const bd_deck_mf_result *c = &s->result[s->summary.i_critical];
    checks(&s->summary, c->speed, c->dt, r);
  }
  if (st == BD_OK) {
    dk->n_points = s->n_points;
    dk->n_profiles = 1;
    dk->n_speeds = s->n_speeds;
    for (size_t k = 0; st == BD_OK && k < s->n_speeds; k++) {
      const bd_deck_mf_result *x = &s->result[k];
      bd_design_deck_speed *p = &dk->per_speed[k];
      p->speed = x->speed;
      /* one run per speed: the statistics of one value (sd 0, the
       * characteristic value is the run's) */
      st = bd_sim_stats(md, &x->daf, 1, &p->daf_deflection, err);
      if (st == BD_OK) st = bd_sim_stats(md, &x->moment.daf, 1, &p->daf_moment, err);
      p->fdaf_deflection = x->fdaf;
      p->point_deflection = s->point[x->point_static];
      p->static_deflection = x->static_max;
      p->fdaf_moment = x->moment.fdaf;
      p->point_moment = s->point[x->moment.point_static];
      p->static_moment = x->moment.static_max;
    }
    r->members.daf_reaction = bd_deck_mf_reaction_daf(&s->result[s->i_reaction]);
    r->members.speed_reaction = s->result[s->i_reaction].speed;
  }
  bd_simulate_deck_free(s);
  return st;
}

static bd_status sweep_vbi(const bd_model *md, const bd_deck_modes *m, bd_design_result *r,
                           bd_error *err) {
  bd_design_deck *dk = &r->deck;
  bd_simulate_deck_vbi_result *s = NULL;
  bd_status st = bd_simulate_deck_vbi_with(md, m, &s, err);
  if (st == BD_OK && s->n_speeds) {
    const bd_simulate_deck_vbi_speed *c = &s->result[s->summary.i_critical];
    checks(&s->summary, c->speed, c->first.vbi.dt, r);
  }
  if (st == BD_OK) {
    dk->n_points = s->n_points;
    dk->n_profiles = s->n_roads;
    dk->n_speeds = s->n_speeds;
    for (size_t k = 0; k < s->n_speeds; k++) {
      const bd_simulate_deck_vbi_speed *x = &s->result[k];
      bd_design_deck_speed *p = &dk->per_speed[k];
      p->speed = x->speed;
      p->daf_deflection = x->daf_deflection;
      p->daf_moment = x->daf_moment;
      p->fdaf_deflection = x->first.deflection.fdaf;
      p->fdaf_moment = x->first.moment.fdaf;
      p->point_deflection = s->point[x->first.deflection.point_static];
      p->point_moment = s->point[x->first.moment.point_static];
      p->static_deflection = x->first.deflection.static_max;
      p->static_moment = x->first.moment.static_max;
      p->contact_losses = x->contact_losses;
    }
    const bd_simulate_deck_vbi_speed *g = &s->result[s->i_reaction];
    r->members.daf_reaction = g->n_reactions ? g->reaction[g->reaction_governing].daf : 0.0;
    r->members.speed_reaction = g->speed;
  }
  bd_simulate_deck_vbi_free(s);
  return st;
}

bd_status bd_dsg_deck_simulation(const bd_model *md, const bd_deck_modes *m, bd_design_result *r,
                                 bd_error *err) {
  bd_design_deck *dk = &r->deck;
  dk->interaction = bd_design_deck_interaction(md);
  bd_status st = dk->interaction ? sweep_vbi(md, m, r, err) : sweep_forces(md, m, r, err);
  if (st != BD_OK) return st;
  governing(dk);
  /* the design's summary of the sweep: the moment DAmF at the governing
   * point (both sweeps give the moment), with interaction and with constant
   * forces alike; the characteristic value by the beam's rule */
  bd_design_simulation *s = &r->simulation;
  const bd_design_deck_speed *g = &dk->per_speed[dk->i_governing];
  const bd_design_deck_speed *c = &dk->per_speed[dk->i_characteristic];
  s->n_speeds = dk->n_speeds;
  s->n_profiles = dk->n_profiles;
  s->k = md->analysis.characteristic_k;
  s->daf_mean = g->daf_moment.mean;
  s->speed_mean = g->speed;
  s->daf_char = c->daf_moment.characteristic;
  s->sd_char = c->daf_moment.sd;
  s->speed_char = c->speed;
  size_t ic = 0;
  for (size_t k = 0; k < dk->n_speeds; k++) {
    if (dk->per_speed[k].daf_deflection.mean > dk->per_speed[ic].daf_deflection.mean) ic = k;
    s->contact_losses += dk->per_speed[k].contact_losses;
  }
  s->critical_speed = dk->per_speed[ic].speed;
  s->daf_deflection = dk->per_speed[ic].daf_deflection.mean;
  s->confidence = md->analysis.confidence;
  r->members.daf_moment = s->daf_mean;
  char qy[BD_QUANTITY_MARK_SIZE], qt[BD_QUANTITY_MARK_SIZE];
  bd_dsg_assume(r,
                "simulation on the deck: %s of vehicle 0 at y = %s (track %s), %zu response "
                "points; DAmF of the %s at the governing point (x, y) of its largest static value",
                dk->interaction ? "vehicle-bridge interaction" : "constant wheel forces",
                bd_quantity_mark(qy, sizeof qy, BD_Q_LENGTH, dk->vehicle_y, 4, NULL, 0.0),
                bd_quantity_mark(qt, sizeof qt, BD_Q_LENGTH, dk->track, 4, NULL, 0.0), dk->n_points,
                dk->type == BD_DECK_PLATE ? "moment per unit width Mx" : "section moment");
  return BD_OK;
}
