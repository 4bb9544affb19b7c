/* simulate_deck_vbi.c - the `simulate` sweep on a deck with width with
 * vehicle-bridge interaction (simulate.h, bd_simulate_deck_vbi): one sprung
 * vehicle at its transverse position over the model's road profiles and
 * braking (vbi_deck.h); DAmF and FDAmF of the deflection and of the moment
 * (beam_torsion: the section's bending moment; plate: Mx per unit width) at
 * the response points of bd_simulate_deck_points, their statistics over
 * the profiles per speed (mean, sd, characteristic mean + k sd).  Moved here from the CLI so that the job API (job.h)
 * and the Python package get the same results as the command. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/deck_mf.h"
#include "bridgedyn/deck_static.h"
#include "bridgedyn/simulate.h"
#include "bridgedyn/vbi_deck.h"

/* What one sweep holds besides its results. */
typedef struct {
  bd_deck_static *s;
  bd_deck_resp *r;
  bd_road **roads; /* NULL entries: smooth */
  size_t n_roads;
  double *daf;     /* [2 n_roads]: each profile's DAmF of the deflection, then of the moment */
  bd_vbi_params vp;
  bd_deck_vehicle dv;    /* vehicle 0's static layout (the checks build a response again) */
  bd_deck_mf_params tp;  /* the tables of the moving forces */
} deck_run;

static bd_status set_up(const bd_model *md, bd_simulate_deck_vbi_result *o, deck_run *R,
                        bd_error *err) {
  bd_vbi_vehicle veh[BD_MAX_VEHICLES];
  bd_sim_vehicles(md, md->speeds.v[0], veh);
  bd_deck_vehicle *dv = &R->dv;
  double lines[2];
  bd_modes_params mp = bd_sim_modes_params(md);
  bd_deck_static_params sp = bd_deck_static_params_default();
  sp.elements_per_span = md->analysis.elements_per_span;
  sp.moments = 1;
  R->tp = bd_deck_mf_params_default();
  R->vp = bd_sim_vbi_params(md);
  o->n_points = bd_simulate_deck_points(md, &o->point);
  bd_status st = o->n_points ? BD_OK
                             : bd_error_set(err, BD_ERR_NOMEM, "bd_simulate_deck_vbi", "points");
  if (st == BD_OK) st = bd_vbi_deck_vehicle(&veh[0], dv, err);
  size_t nl = bd_deck_vehicle_lines(dv, lines);
  o->y = dv->y;
  o->track = dv->track;
  if (st == BD_OK && !o->modes) st = bd_deck_modes_solve(&md->bridge, &mp, &o->modes_own, err);
  if (!o->modes) o->modes = o->modes_own;
  if (st == BD_OK)
    st = bd_deck_static_alloc(&md->bridge, o->point, o->n_points, lines, nl, &sp, &R->s, err);
  if (st == BD_OK)
    st = bd_deck_resp_alloc(o->modes, R->s, o->point, o->n_points, dv, R->tp.table_points,
                            R->tp.static_step, 1, &R->r, err);
  R->roads = st == BD_OK ? calloc(bd_model_road_profiles(md), sizeof *R->roads) : NULL;
  if (st == BD_OK && !R->roads)
    st = bd_error_set(err, BD_ERR_NOMEM, "bd_simulate_deck_vbi", "roads");
  if (st == BD_OK) st = bd_sim_roads(md, R->roads, &R->n_roads, err);
  o->n_roads = R->n_roads;
  R->daf = st == BD_OK ? malloc(2 * R->n_roads * sizeof *R->daf) : NULL;
  if (st == BD_OK && !R->daf) st = bd_error_set(err, BD_ERR_NOMEM, "bd_simulate_deck_vbi", "DAFs");
  return st;
}

static void tear_down(deck_run *R) {
  if (R->roads) bd_sim_roads_free(R->roads, R->n_roads);
  free(R->roads);
  free(R->daf);
  bd_deck_resp_free(R->r);
  bd_deck_static_free(R->s);
}

/* One speed over every road profile: profile 0 in full, the statistics of
 * the DAmF over the profiles (the beam's rule, bd_sim_stats). */
static bd_status run_speed(const bd_model *md, deck_run *R, const bd_deck_modes *d, double v,
                           bd_simulate_deck_vbi_speed *out, bd_error *err) {
  bd_vbi_vehicle veh[BD_MAX_VEHICLES];
  bd_sim_vehicles(md, v, veh);
  out->speed = v;
  out->contact_losses = 0;
  size_t n = R->n_roads;
  for (size_t k = 0; k < n; k++) {
    bd_vbi_deck_result res;
    bd_status st = bd_vbi_deck_run(d, R->r, R->roads[k], &veh[0], &R->vp, &res, err);
    if (st != BD_OK) return st;
    if (k == 0) {
      out->first = res;
      out->n_reactions = bd_deck_resp_reaction_extremes(R->r, out->reaction);
      out->reaction_governing = bd_deck_reaction_governing(out->reaction, out->n_reactions);
    }
    R->daf[k] = res.deflection.daf;
    R->daf[n + k] = res.moment.daf;
    out->contact_losses += res.vbi.n_contact_loss;
  }
  bd_status st = bd_sim_stats(md, R->daf, n, &out->daf_deflection, err);
  return st == BD_OK ? bd_sim_stats(md, R->daf + n, n, &out->daf_moment, err) : st;
}

/* The speeds of the largest mean moment, characteristic moment and mean
 * deflection DAmF (the first of equal ones). */
static void extremes(bd_simulate_deck_vbi_result *o) {
  for (size_t k = 0; k < o->n_speeds; k++) {
    const bd_simulate_deck_vbi_speed *x = &o->result[k];
    if (x->daf_moment.mean > o->result[o->i_max].daf_moment.mean) o->i_max = k;
    if (x->daf_moment.characteristic > o->result[o->i_characteristic].daf_moment.characteristic)
      o->i_characteristic = k;
    if (x->daf_deflection.mean > o->result[o->summary.i_critical].daf_deflection.mean)
      o->summary.i_critical = k;
    const bd_simulate_deck_vbi_speed *g = &o->result[o->i_reaction];
    if (x->n_reactions && x->reaction[x->reaction_governing].daf >
                              g->reaction[g->reaction_governing].daf)
      o->i_reaction = k;
  }
}

/* The checks at the critical speed on profile 0 (simulate.h): dt/2 on the
 * sweep's set-up; twice the modes on a response built again on the same
 * static surfaces (exact, independent of the modes). */
static bd_status checks(const bd_model *md, deck_run *R, bd_simulate_deck_vbi_result *o,
                        bd_error *err) {
  const bd_simulate_deck_vbi_speed *c = &o->result[o->summary.i_critical];
  bd_vbi_vehicle veh[BD_MAX_VEHICLES];
  bd_sim_vehicles(md, c->speed, veh);
  bd_vbi_params vp = R->vp;
  vp.dt = 0.5 * c->first.vbi.dt;
  bd_vbi_deck_result res;
  bd_status st = bd_vbi_deck_run(o->modes, R->r, R->roads[0], &veh[0], &vp, &res, err);
  if (st != BD_OK) return st;
  bd_simulate_deck_record_dt(&o->summary, vp.dt, c->first.moment.daf, c->first.deflection.daf,
                             res.moment.daf, res.deflection.daf);
  size_t n = bd_deck_modes_count(o->modes), n2 = bd_simulate_deck_check_modes(n);
  if (n2 <= n) return BD_OK;
  bd_modes_params mp = bd_sim_modes_params(md);
  mp.n_modes = n2;
  bd_deck_modes *d2 = NULL;
  bd_deck_resp *r2 = NULL;
  st = bd_deck_modes_solve(&md->bridge, &mp, &d2, err);
  if (st == BD_OK)
    st = bd_deck_resp_alloc(d2, R->s, o->point, o->n_points, &R->dv, R->tp.table_points,
                            R->tp.static_step, 1, &r2, err);
  if (st == BD_OK) st = bd_vbi_deck_run(d2, r2, R->roads[0], &veh[0], &R->vp, &res, err);
  if (st == BD_OK)
    bd_simulate_deck_record_modes(&o->summary, n, bd_deck_modes_count(d2), c->first.moment.daf,
                                  c->first.deflection.daf, res.moment.daf, res.deflection.daf);
  bd_deck_resp_free(r2);
  bd_deck_modes_free(d2);
  return st;
}

/* What the interaction on a deck runs: one vehicle (an input error with its
 * path otherwise). */
static bd_status one_vehicle(const bd_model *md, bd_error *err) {
  if (md->n_vehicles == 1) return BD_OK;
  return bd_error_set(err, BD_ERR_INPUT, "$.vehicles",
                      "a deck with width runs one vehicle with interaction so far, got %zu",
                      md->n_vehicles);
}

bd_status bd_simulate_deck_vbi(const bd_model *md, bd_simulate_deck_vbi_result **out,
                               bd_error *err) {
  return bd_simulate_deck_vbi_with(md, NULL, out, err);
}

bd_status bd_simulate_deck_vbi_with(const bd_model *md, const bd_deck_modes *modes,
                                    bd_simulate_deck_vbi_result **out, bd_error *err) {
  *out = calloc(1, sizeof **out);
  if (!*out) return bd_error_set(err, BD_ERR_NOMEM, "bd_simulate_deck_vbi", "out of memory");
  bd_simulate_deck_vbi_result *o = *out;
  o->modes = modes;
  size_t n = md->speeds.n;
  bd_status st = one_vehicle(md, err);
  if (st == BD_OK && !(o->result = calloc(n ? n : 1, sizeof *o->result)))
    st = bd_error_set(err, BD_ERR_NOMEM, "bd_simulate_deck_vbi", "speeds");
  deck_run R = {0};
  if (st == BD_OK) st = set_up(md, o, &R, err);
  for (size_t k = 0; st == BD_OK && k < n; k++)
    st = run_speed(md, &R, o->modes, md->speeds.v[k], &o->result[k], err);
  if (st == BD_OK) {
    o->n_speeds = n;
    extremes(o);
  }
  if (st == BD_OK && n && md->analysis.convergence_check) st = checks(md, &R, o, err);
  tear_down(&R);
  if (st != BD_OK) {
    bd_error_set_file(err, md->source_file); /* the input's errors name it */
    return st;
  }
  return BD_OK;
}

/* The sink of a history: every recorded step into the sweep's responses
 * (the axles' forces, or with the roll model each wheel's on its line, as
 * bd_vbi_deck_run records them), then the row. */
typedef struct {
  bd_deck_resp *r;
  int wheels; /* the roll model: contacts j (left) and n + j (right) of axle j */
  bd_deck_vbi_history_fn hist;
  void *ctx;
  bd_deck_history_row row;
  double phi[BD_MAX_MODES], f[BD_MAX_MODES];
} history_sink;

static void history_step(void *ctx, const bd_vbi_state *s) {
  history_sink *k = ctx;
  if (!s->recording || !s->n_contacts) return;
  size_t n = k->wheels ? s->n_contacts / 2 : s->n_contacts;
  void (*forces)(const bd_deck_resp *, size_t, const double *, const double *, double *,
                 double *) = k->wheels ? bd_deck_resp_modal_forces_lines : bd_deck_resp_modal_forces;
  void (*rec)(bd_deck_resp *, const double *, const double *, size_t, const double *,
              const double *) = k->wheels ? bd_deck_resp_record_lines : bd_deck_resp_record;
  forces(k->r, n, s->x_contact, s->force, k->phi, k->f);
  rec(k->r, s->q, k->f, n, s->x_contact, s->force);
  k->row.t = s->t;
  k->row.x_front = s->x_contact[0];
  k->row.deflection = bd_deck_resp_current(k->r, BD_DECK_DEFLECTION);
  k->row.moment = bd_deck_resp_current(k->r, BD_DECK_MOMENT);
  k->hist(k->ctx, s, &k->row);
}

/* The row's constant members: the governing points and the reactions. */
static void history_row_start(bd_deck_resp *r, bd_deck_history_row *row) {
  double sm;
  row->point_deflection = *bd_deck_resp_point(r, bd_deck_resp_governing(r, BD_DECK_DEFLECTION, &sm));
  row->point_moment = *bd_deck_resp_point(r, bd_deck_resp_governing(r, BD_DECK_MOMENT, &sm));
  row->supports = bd_deck_resp_reactions(r);
  row->n_reactions = bd_deck_reactions_count(row->supports);
  row->reaction = bd_deck_resp_current_reactions(r);
}

bd_status bd_simulate_deck_vbi_history(const bd_model *md, const bd_deck_modes *modes, double v,
                                       bd_deck_vbi_history_fn hist, void *ctx, bd_error *err) {
  if (!md || !hist)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_simulate_deck_vbi_history", "NULL argument");
  bd_simulate_deck_vbi_result o;
  memset(&o, 0, sizeof o);
  o.modes = modes;
  deck_run R = {0};
  bd_status st = one_vehicle(md, err);
  if (st == BD_OK) st = set_up(md, &o, &R, err);
  bd_vbi_vehicle veh[BD_MAX_VEHICLES];
  bd_sim_vehicles(md, v, veh);
  history_sink k;
  memset(&k, 0, sizeof k);
  if (st == BD_OK) {
    k.r = R.r;
    k.wheels = bd_vbi_deck_rolls(&veh[0]);
    k.hist = hist;
    k.ctx = ctx;
    history_row_start(R.r, &k.row);
    bd_deck_resp_reset(R.r);
    bd_vbi_result res;
    st = bd_vbi_deck_crossing(o.modes, R.roads[0], &veh[0], 1, &R.vp, history_step, &k, &res,
                              err);
  }
  tear_down(&R);
  bd_deck_modes_free(o.modes_own);
  free(o.point);
  if (st != BD_OK) bd_error_set_file(err, md->source_file);
  return st;
}

void bd_simulate_deck_vbi_free(bd_simulate_deck_vbi_result *r) {
  if (!r) return;
  bd_deck_modes_free(r->modes_own);
  free(r->point);
  free(r->result);
  free(r);
}
