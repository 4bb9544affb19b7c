/* simulate.c - the moving-force sweeps of `simulate` (simulate.h): constant
 * forces on the beam, constant wheel forces on a deck with width.
 *
 * Why one response grid for the whole beam sweep: the static extremes of the
 * vehicle (the DAF's denominators) do not depend on the speed, so they are
 * computed once (bd_response_prepare_static) and every thread clones the
 * prepared grid instead of recomputing them per speed.
 */
#include "bridgedyn/simulate.h"

#include <stdlib.h>
#include <string.h>

#ifdef BD_HAVE_OPENMP
#include <omp.h>
#endif

#include "bridgedyn/deck.h"
#include "bridgedyn/deck_static.h"
#include "bridgedyn/response.h"

/* ---- constant moving forces on the beam ---- */

typedef struct {
  const bd_model *md;
  const bd_modes *m;
  bd_mf_params mf;
  const bd_sim_options *o;
} forces_ctx;

/* The response grid with the vehicle's static extremes, built once for the
 * whole sweep (the threads clone it). */
static bd_status shared_response(const forces_ctx *c, bd_response **r, bd_error *err) {
  const bd_force_vehicle *veh = &c->md->vehicle;
  bd_status st = bd_response_alloc(c->m, &c->o->response, c->md->analysis.output_section,
                                   c->md->analysis.n_output_sections, r, err);
  if (st == BD_OK)
    st = bd_response_prepare_static(*r, veh->load, veh->offset, veh->n_axles, c->mf.direction,
                                    err);
  return st;
}

bd_status bd_simulate_forces_crossing(const bd_model *md, const bd_modes *m, bd_response *r,
                                      double v, bd_history_fn hist, void *ctx,
                                      bd_mf_result *out, bd_error *err) {
  if (!md || !m || !r || !out)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_simulate_forces_crossing", "NULL argument");
  bd_mf_params mf = bd_sim_mf_params(md);
  const bd_force_vehicle *veh = &md->vehicle;
  return bd_moving_force_run(m, r, veh->load, veh->offset, veh->n_axles, v, &mf, hist, ctx, out,
                             err);
}

/* All speeds in parallel into out[], statuses into st[], errors into errs[]. */
static void run_speeds(const forces_ctx *c, const bd_response *shared, bd_mf_result *out,
                       bd_status *st, bd_error *errs) {
  size_t n = c->md->speeds.n, done = 0;
#ifdef BD_HAVE_OPENMP
  if (c->o->threads > 0) omp_set_num_threads(c->o->threads);
#pragma omp parallel
#endif
  {
    bd_response *r = NULL;
    bd_error aerr;
    bd_error_init(&aerr);
    bd_status ast = bd_response_clone(shared, &r, &aerr);
#ifdef BD_HAVE_OPENMP
#pragma omp for schedule(dynamic)
#endif
    for (long k = 0; k < (long)n; k++) {
      bd_error_init(&errs[k]);
      if (ast != BD_OK) {
        errs[k] = aerr;
        st[k] = ast;
        continue;
      }
      st[k] = bd_simulate_forces_crossing(c->md, c->m, r, c->md->speeds.v[k], NULL, NULL, &out[k],
                                          &errs[k]);
#ifdef BD_HAVE_OPENMP
#pragma omp critical(bd_simulate_progress)
#endif
      if (c->o->progress) c->o->progress(c->o->progress_ctx, ++done, n);
    }
    bd_response_free(r);
  }
}

bd_status bd_simulate_forces(const bd_model *md, const bd_modes *m, const bd_sim_options *o,
                             bd_mf_result *out, bd_error *err) {
  if (!md || !m || !out)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_simulate_forces", "NULL argument");
  bd_sim_options def = bd_sim_options_default();
  if (!o) {
    def.response = bd_sim_response_params(md);
    o = &def;
  }
  forces_ctx c = {md, m, bd_sim_mf_params(md), o};
  size_t n = md->speeds.n;
  bd_response *shared = NULL;
  bd_status sst = shared_response(&c, &shared, err);
  bd_status *st = calloc(n ? n : 1, sizeof *st);
  bd_error *errs = calloc(n ? n : 1, sizeof *errs);
  bd_status res = sst;
  if (res == BD_OK && (!st || !errs))
    res = bd_error_set(err, BD_ERR_NOMEM, "bd_simulate_forces", "out of memory");
  if (res == BD_OK) run_speeds(&c, shared, out, st, errs);
  for (size_t k = 0; res == BD_OK && k < n; k++)
    if (st[k] != BD_OK) {
      if (err) *err = errs[k];
      res = st[k];
    }
  free(st);
  free(errs);
  bd_response_free(shared);
  return res;
}

bd_simulate_forces_max bd_simulate_forces_max_of(const bd_mf_result *res, size_t n) {
  bd_simulate_forces_max m = {0, 0};
  for (size_t k = 1; k < n; k++) {
    if (res[k].daf.daf_deflection > res[m.i_deflection].daf.daf_deflection) m.i_deflection = k;
    if (res[k].daf.daf_moment > res[m.i_moment].daf.daf_moment) m.i_moment = k;
  }
  return m;
}

bd_status bd_simulate_forces_history(const bd_model *md, const bd_modes *m, double v,
                                     bd_history_fn hist, void *ctx, bd_mf_result *out,
                                     bd_error *err) {
  if (!md || !m || !out)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_simulate_forces_history", "NULL argument");
  bd_response_params rp = bd_sim_response_params(md);
  bd_response *r = NULL;
  bd_status st = bd_response_alloc(m, &rp, md->analysis.output_section,
                                   md->analysis.n_output_sections, &r, err);
  if (st == BD_OK) st = bd_simulate_forces_crossing(md, m, r, v, hist, ctx, out, err);
  bd_response_free(r);
  return st;
}

/* ---- constant wheel forces on a deck with width ---- */

/* What the deck sweep cannot run yet, as an input error with its path. */
static bd_status deck_supported(const bd_model *md, bd_error *err) {
  if (md->vehicles[0].direction != +1)
    return bd_error_set(err, BD_ERR_INPUT, "$.vehicle.direction",
                        "a deck with width runs forward crossings only so far, got \"backward\"");
  if (!bd_model_is_moving_force(md))
    return bd_error_set(err, BD_ERR_INPUT, "$.bridge.type",
                        "the library's %s deck sweep runs one vehicle of model \"forces\" on a "
                        "smooth road without braking so far (interaction on a deck: the "
                        "bridgedyn simulate command)",
                        bd_deck_type_name(md->bridge.type));
  return BD_OK;
}

size_t bd_simulate_deck_points(const bd_model *md, bd_load_point **out) {
  const bd_bridge *b = &md->bridge;
  size_t n_user = md->analysis.n_response_lines;
  size_t ny = n_user ? n_user : b->type == BD_DECK_PLATE ? BD_SIMULATE_PLATE_LINES : 3;
  size_t per = md->analysis.sections_per_span ? md->analysis.sections_per_span
                                              : bd_response_params_default().sections_per_span;
  bd_load_point *p = malloc((per * b->n_spans + 1) * ny * sizeof *p);
  *out = p;
  if (!p) return 0;
  size_t k = 0;
  for (size_t s = 0; s < b->n_spans; s++)
    for (size_t i = (s == 0 ? 0 : 1); i <= per; i++) {
      double x = bd_bridge_support_x(b, s) + b->span[s] * (double)i / (double)per;
      for (size_t j = 0; j < ny; j++)
        p[k++] = (bd_load_point){x, n_user ? md->analysis.response_line[j]
                                           : 0.5 * b->width - b->width * (double)j / (double)(ny - 1)};
    }
  return k;
}

/* The response points of simulate.h, into r->point. */
static bd_status deck_points(const bd_model *md, bd_simulate_deck_result *r, bd_error *err) {
  r->n_points = bd_simulate_deck_points(md, &r->point);
  return r->n_points ? BD_OK : bd_error_set(err, BD_ERR_NOMEM, "bd_simulate_deck", "out of memory");
}

/* Vehicle 0's axles at its transverse position (deck_mf.h). */
static bd_deck_vehicle deck_vehicle(const bd_model *md) {
  bd_deck_vehicle v;
  memset(&v, 0, sizeof v);
  v.n_axles = md->vehicle.n_axles;
  for (size_t j = 0; j < v.n_axles && j < BD_DECK_MAX_AXLES; j++) {
    v.load[j] = md->vehicle.load[j];
    v.offset[j] = md->vehicle.offset[j];
  }
  v.y = bd_model_vehicle_y(md, 0);
  v.track = bd_model_vehicle_track(md, 0);
  return v;
}

/* The set-up of every crossing: the modes (r->modes, else solved into
 * r->modes_own), the static influence surfaces *s and the crossing tables
 * *mf with the parameters *p. */
static bd_status deck_setup(const bd_model *md, bd_simulate_deck_result *r, bd_deck_static **s,
                            bd_deck_mf **mf, bd_deck_mf_params *p, bd_error *err) {
  bd_modes_params mp = bd_sim_modes_params(md);
  bd_deck_static_params sp = bd_deck_static_params_default();
  sp.elements_per_span = md->analysis.elements_per_span;
  sp.moments = 1; /* the moment as well (beam_torsion: the section's, plate: Mx) */
  *p = bd_deck_mf_params_default();
  p->moments = 1;
  if (md->analysis.steps_per_crossing) p->steps_per_crossing = md->analysis.steps_per_crossing;
  double lines[2];
  size_t nl = bd_deck_vehicle_lines(&r->vehicle, lines);
  bd_status st = BD_OK;
  if (!r->modes) st = bd_deck_modes_solve(&md->bridge, &mp, &r->modes_own, err);
  if (!r->modes) r->modes = r->modes_own;
  if (st == BD_OK)
    st = bd_deck_static_alloc(&md->bridge, r->point, r->n_points, lines, nl, &sp, s, err);
  if (st == BD_OK) st = bd_deck_mf_alloc(r->modes, *s, r->point, r->n_points, &r->vehicle, p, mf, err);
  return st;
}

/* The set-up and every speed. */
static bd_status deck_sweep(const bd_model *md, bd_simulate_deck_result *r, bd_error *err) {
  bd_deck_static *s = NULL;
  bd_deck_mf *mf = NULL;
  bd_deck_mf_params p;
  bd_status st = deck_setup(md, r, &s, &mf, &p, err);
  for (size_t k = 0; st == BD_OK && k < r->n_speeds; k++)
    st = bd_deck_mf_run(mf, md->speeds.v[k], &r->result[k], err);
  for (size_t k = 1; st == BD_OK && k < r->n_speeds; k++) {
    if (r->result[k].daf > r->result[r->i_max].daf) r->i_max = k;
    if (r->result[k].moment.daf > r->result[r->i_moment].moment.daf) r->i_moment = k;
    if (bd_deck_mf_reaction_daf(&r->result[k]) > bd_deck_mf_reaction_daf(&r->result[r->i_reaction]))
      r->i_reaction = k;
  }
  r->summary.i_critical = r->i_max;
  if (st == BD_OK && r->n_speeds && md->analysis.convergence_check)
    st = bd_simulate_deck_mf_checks(md, r->modes, s, r->point, r->n_points, &r->vehicle, &p,
                                    &r->result[r->i_max], &r->summary, err);
  bd_deck_mf_free(mf);
  bd_deck_static_free(s);
  return st;
}

bd_status bd_simulate_deck(const bd_model *md, bd_simulate_deck_result **out, bd_error *err) {
  return bd_simulate_deck_with(md, NULL, out, err);
}

bd_status bd_simulate_deck_with(const bd_model *md, const bd_deck_modes *modes,
                                bd_simulate_deck_result **out, bd_error *err) {
  if (!md || !out) return bd_error_set(err, BD_ERR_INTERNAL, "bd_simulate_deck", "NULL argument");
  bd_simulate_deck_result *r = calloc(1, sizeof *r);
  *out = r;
  if (!r) return bd_error_set(err, BD_ERR_NOMEM, "bd_simulate_deck", "out of memory");
  r->modes = modes;
  r->vehicle = deck_vehicle(md);
  r->n_speeds = md->speeds.n;
  r->result = calloc(r->n_speeds ? r->n_speeds : 1, sizeof *r->result);
  bd_status st = deck_supported(md, err);
  if (st == BD_OK && !r->result)
    st = bd_error_set(err, BD_ERR_NOMEM, "bd_simulate_deck", "out of memory");
  if (st == BD_OK) st = deck_points(md, r, err);
  if (st == BD_OK) st = deck_sweep(md, r, err);
  if (st != BD_OK) bd_error_set_file(err, md->source_file); /* the input's errors name it */
  return st;
}

bd_status bd_simulate_deck_history(const bd_model *md, const bd_deck_modes *modes, double v,
                                   bd_deck_history_fn hist, void *ctx, bd_error *err) {
  if (!md || !hist)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_simulate_deck_history", "NULL argument");
  bd_simulate_deck_result r;
  memset(&r, 0, sizeof r);
  r.modes = modes;
  r.vehicle = deck_vehicle(md);
  bd_deck_static *s = NULL;
  bd_deck_mf *mf = NULL;
  bd_deck_mf_params p;
  bd_deck_mf_result res;
  bd_status st = deck_supported(md, err);
  if (st == BD_OK) st = deck_points(md, &r, err);
  if (st == BD_OK) st = deck_setup(md, &r, &s, &mf, &p, err);
  if (st == BD_OK) st = bd_deck_mf_history(mf, v, hist, ctx, &res, err);
  bd_deck_mf_free(mf);
  bd_deck_static_free(s);
  bd_deck_modes_free(r.modes_own);
  free(r.point);
  if (st != BD_OK) bd_error_set_file(err, md->source_file);
  return st;
}

void bd_simulate_deck_free(bd_simulate_deck_result *r) {
  if (!r) return;
  bd_deck_modes_free(r->modes_own);
  free(r->point);
  free(r->result);
  free(r);
}
