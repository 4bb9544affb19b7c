/* sim.c - the simulation driver: speeds x road profiles, statistics,
 * convergence check.  See sim.h.
 *
 * Work is split as flat tasks k = speed * n_profiles + profile so that OpenMP's
 * dynamic schedule balances slow (low-speed) and fast crossings; results land
 * in per-task slots and are reduced in index order afterwards, which keeps the
 * output independent of the thread count.
 */
#include "bridgedyn/sim.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h> /* M_PI */

#include "bridgedyn/method1959.h" /* the crossing frequency v / (2 L) */
#include "bridgedyn/modes.h"
#include "bridgedyn/vehicle.h"

#ifdef BD_HAVE_OPENMP
#include <omp.h>
#endif

bd_sim_options bd_sim_options_default(void) {
  bd_sim_options o;
  memset(&o, 0, sizeof o);
  o.response = bd_response_params_default();
  return o;
}

/* The modes solver's parameters of the model with n modes. */
static bd_modes_params modes_params_n(const bd_model *md, size_t n) {
  bd_modes_params p = bd_modes_params_default();
  p.n_modes = n;
  if (md->analysis.elements_per_span) p.elements_per_span = md->analysis.elements_per_span;
  p.method = (bd_modes_method)md->analysis.modes_method;
  return p;
}

/* The excitation band of the model's crossings (see sim.h). */
static void excitation_band(const bd_model *md, const bd_bridge *b, bd_sim_modes_choice *c) {
  double v_max = md->speeds.n ? md->speeds.v[md->speeds.n - 1] : 0.0, w_max = 0.0;
  for (size_t k = 0; k < md->speeds.n; k++) v_max = fmax(v_max, md->speeds.v[k]);
  for (size_t k = 0; k < md->n_vehicles && k < BD_MAX_VEHICLES; k++) {
    const bd_vehicle_entry *e = &md->vehicles[k];
    if (e->has_speed) v_max = fmax(v_max, e->speed);
    if (e->model != BD_VMODEL_FORCES) w_max = fmax(w_max, bd_vehicle_max_omega(&e->vehicle));
  }
  double l_min = HUGE_VAL;
  for (size_t k = 0; k < b->n_spans; k++) l_min = fmin(l_min, b->span[k]);
  c->f_vehicle = w_max / (2.0 * M_PI);
  c->f_road = bd_model_road_is_smooth(md) ? 0.0 : v_max * md->road.params.n_max;
  c->f_crossing = l_min < HUGE_VAL && l_min > 0.0 ? bd_method1959_load_frequency(v_max, l_min) : 0.0;
  c->f_band = fmax(c->f_vehicle, fmax(c->f_road, c->f_crossing));
  c->margin = BD_SIM_MODES_MARGIN;
  c->f_limit = c->margin * c->f_band;
}

/* The modes up to f_limit: probe with the documented default count, then
 * with the most an analysis keeps if that does not reach f_limit.  On a
 * failed probe the documented default (the caller's own solve then reports
 * the error). */
static size_t modes_below(const bd_model *md, const bd_bridge *b, double f_limit) {
  size_t n_probe = bd_modes_params_default().n_modes;
  for (int pass = 0; pass < 2; pass++) {
    bd_modes_params mp = modes_params_n(md, n_probe);
    bd_modes *m = NULL;
    bd_error err;
    bd_error_init(&err);
    if (bd_modes_solve(b, &mp, &m, &err) != BD_OK) return bd_modes_params_default().n_modes;
    size_t n = 0, nm = bd_modes_count(m);
    while (n < nm && bd_modes_frequency(m, n) <= f_limit) n++;
    bd_modes_free(m);
    if (n < nm || n_probe == BD_MAX_MODES) return n;
    n_probe = BD_MAX_MODES;
  }
  return BD_MAX_MODES;
}

bd_sim_modes_choice bd_sim_modes_band(const bd_model *md, const bd_bridge *b) {
  bd_sim_modes_choice c;
  memset(&c, 0, sizeof c);
  if (!b) b = &md->bridge;
  excitation_band(md, b, &c);
  c.n_modes = md->analysis.n_modes;
  c.from_rule = md->analysis.n_modes == 0;
  return c;
}

bd_sim_modes_choice bd_sim_modes_choose(const bd_model *md, const bd_bridge *b) {
  if (!b) b = &md->bridge;
  bd_sim_modes_choice c = bd_sim_modes_band(md, b);
  if (!c.from_rule) return c;
  if (b->type != BD_DECK_BEAM) { /* the 2-D decks: their own modes (deck.h) */
    c.n_modes = bd_modes_params_default().n_modes;
    return c;
  }
  size_t n_min = BD_SIM_MODES_PER_SPAN * (b->n_spans > 0 ? b->n_spans : 1);
  size_t n = modes_below(md, b, c.f_limit);
  c.n_modes = n < n_min ? n_min : n > BD_MAX_MODES ? BD_MAX_MODES : n;
  return c;
}

bd_modes_params bd_sim_modes_params_for(const bd_model *md, const bd_bridge *b) {
  return modes_params_n(md, bd_sim_modes_choose(md, b).n_modes);
}

bd_modes_params bd_sim_modes_params(const bd_model *md) {
  return bd_sim_modes_params_for(md, &md->bridge);
}

bd_response_params bd_sim_response_params(const bd_model *md) {
  bd_response_params p = bd_response_params_default();
  if (md->analysis.sections_per_span) p.sections_per_span = md->analysis.sections_per_span;
  if (md->analysis.elements_per_span) p.elements_per_span = md->analysis.elements_per_span;
  return p;
}

bd_mf_params bd_sim_mf_params(const bd_model *md) {
  const bd_analysis *a = &md->analysis;
  bd_mf_params p = bd_mf_params_default();
  if (a->dt > 0) p.dt = a->dt;
  if (a->steps_per_crossing > 0) p.steps_per_crossing = a->steps_per_crossing;
  if (a->mode_fraction > 0) p.mode_fraction = a->mode_fraction;
  p.free_vibration_time = a->free_vibration_time;
  p.direction = md->n_vehicles > 0 && md->vehicles[0].direction < 0 ? -1 : 1;
  p.y = md->n_vehicles > 0 ? bd_model_vehicle_y(md, 0) : 0.0; /* its lane (load_point.h) */
  return p;
}

/* The road resolution of the interaction step: the solver meets the road at
 * the step ends only (the tyre's elevation and slope there, the road linear
 * between), so a ramp or bump shorter than a few steps is smeared over a step
 * and its impulse depends on where the step ends fall.  At least
 * FEATURE_STEPS steps over each ramp's run and each bump's length (planks and
 * gaps are steps in height: no step rule resolves them).  The 27.43 mm ramp
 * of [GuptaTraillNash1980] at the default 0.1 m changed the moment DAmF by
 * 0.8-1.0 % under dt/2; 2 steps over it still 0.27 %, 4 steps at most 0.03 %
 * (examples/decks/gupta1980-model-c-*.json, 6.1-12.2 m/s). */
#define FEATURE_STEPS 4.0

static double feature_resolution(const bd_road_spec *road, double resolution) {
  for (size_t i = 0; i < road->n_features; i++) {
    const bd_road_feature *f = &road->feature[i];
    if ((f->kind == BD_ROAD_RAMP || f->kind == BD_ROAD_BUMP) && f->length > 0.0)
      resolution = fmin(resolution, f->length / FEATURE_STEPS);
  }
  return resolution;
}

bd_vbi_params bd_sim_vbi_params(const bd_model *md) {
  const bd_analysis *a = &md->analysis;
  bd_vbi_params p = bd_vbi_params_default();
  if (a->dt > 0) p.dt = a->dt;
  if (a->steps_per_crossing > 0) p.steps_per_crossing = a->steps_per_crossing;
  if (a->mode_fraction > 0) p.bridge_mode_fraction = a->mode_fraction;
  if (a->vehicle_mode_fraction > 0) p.vehicle_mode_fraction = a->vehicle_mode_fraction;
  p.integrator = (bd_vbi_integrator)a->integrator;
  p.free_vibration_time = a->free_vibration_time;
  if (md->road.given) {
    p.approach_length = md->road.params.approach_length;
    p.road_resolution = feature_resolution(&md->road, p.road_resolution);
  }
  p.convergence_check = 0; /* done once, at the critical speed (bd_sim_run) */
  return p;
}

/* Default start of a vehicle's front axle: on the approach with a road (the
 * road table starts at -approach and ends at L + exit), at the bridge end
 * without one. */
size_t bd_sim_vehicles(const bd_model *md, double v, bd_vbi_vehicle *veh) {
  size_t n = md->n_vehicles < BD_MAX_VEHICLES ? md->n_vehicles : BD_MAX_VEHICLES;
  double x_front[BD_MAX_VEHICLES];
  for (size_t k = 0; k < n; k++) {
    const bd_vehicle_entry *e = &md->vehicles[k];
    veh[k] = bd_vbi_vehicle_default(&e->vehicle);
    veh[k].lane = e->lane;
    veh[k].y = bd_model_vehicle_y(md, k); /* the 2-D decks only (vbi_deck.h) */
    veh[k].track = bd_model_vehicle_track(md, k);
    veh[k].speed = e->has_speed ? e->speed : v;
    veh[k].direction = e->direction < 0 ? -1 : 1;
    veh[k].initial_bounce = e->initial_bounce;
    veh[k].braking = e->braking;
    veh[k].brake_x = e->brake_x;
    veh[k].brake_ratio = e->brake_ratio;
    veh[k].brake_rise_time = e->brake_rise_time;
    /* Explicit starts for every vehicle, so that headways chain. */
    x_front[k] = veh[k].start_x = bd_model_start(md, k, x_front);
  }
  return n;
}

bd_status bd_sim_road(const bd_model *md, size_t k, bd_road **out, bd_error *err) {
  *out = NULL;
  if (bd_model_road_is_smooth(md)) return BD_OK;
  bd_road_params p = bd_model_road_params(md);
  return bd_road_build(&p, k, out, err);
}

bd_status bd_sim_roads(const bd_model *md, bd_road **roads, size_t *n, bd_error *err) {
  size_t np = bd_model_road_profiles(md);
  *n = np;
  for (size_t k = 0; k < np; k++) roads[k] = NULL;
  bd_status st = BD_OK;
#pragma omp parallel for schedule(dynamic)
  for (long k = 0; k < (long)np; k++) {
    bd_error e;
    bd_error_init(&e);
    if (bd_sim_road(md, (size_t)k, &roads[k], &e) != BD_OK) {
#pragma omp critical
      {
        if (st == BD_OK) {
          st = e.code;
          *err = e;
        }
      }
    }
  }
  if (st != BD_OK) bd_sim_roads_free(roads, np);
  return st;
}

void bd_sim_roads_free(bd_road **roads, size_t n) {
  if (!roads) return;
  for (size_t k = 0; k < n; k++) {
    bd_road_free(roads[k]);
    roads[k] = NULL;
  }
}

/* Per-task result slot. */
typedef struct {
  bd_status st;
  bd_error err;
  bd_vbi_result res;
} task_slot;

static void run_task(const bd_model *md, const bd_modes *m, bd_road *const *roads,
                     size_t np, const bd_vbi_params *vp, bd_response *r, size_t k,
                     task_slot *slot) {
  bd_vbi_vehicle veh[BD_MAX_VEHICLES];
  size_t iv = k / np, ip = k % np;
  size_t nv = bd_sim_vehicles(md, md->speeds.v[iv], veh);
  bd_error_init(&slot->err);
  slot->st = bd_vbi_run(m, r, roads[ip], veh, nv, vp, NULL, NULL, &slot->res, &slot->err);
}

static bd_status run_tasks(const bd_model *md, const bd_modes *m, bd_road *const *roads,
                           size_t np, const bd_sim_options *o, task_slot *slots,
                           bd_error *err) {
  size_t ntask = md->speeds.n * np, done = 0;
  bd_vbi_params vp = bd_sim_vbi_params(md);
  bd_status alloc_st = BD_OK;
  /* the grid, influence lines and modal tables once; each thread clones */
  bd_response *shared = NULL;
  bd_status sst = bd_response_alloc(m, &o->response, md->analysis.output_section,
                                    md->analysis.n_output_sections, &shared, err);
  if (sst != BD_OK) return sst;
#ifdef BD_HAVE_OPENMP
  if (o->threads > 0) omp_set_num_threads(o->threads);
#endif
#pragma omp parallel
  {
    bd_response *r = NULL;
    bd_error e;
    bd_error_init(&e);
    bd_status ast = bd_response_clone(shared, &r, &e);
    if (ast != BD_OK) {
#pragma omp critical
      {
        if (alloc_st == BD_OK) {
          alloc_st = ast;
          *err = e;
        }
      }
    }
#pragma omp for schedule(dynamic)
    for (long k = 0; k < (long)ntask; k++) {
      if (ast != BD_OK) continue;
      run_task(md, m, roads, np, &vp, r, (size_t)k, &slots[k]);
      size_t now;
#pragma omp atomic capture
      now = ++done;
#ifdef BD_HAVE_OPENMP
      if (omp_get_thread_num() == 0 && o->progress) o->progress(o->progress_ctx, now, ntask);
#else
      if (o->progress) o->progress(o->progress_ctx, now, ntask);
#endif
    }
    bd_response_free(r);
  }
  bd_response_free(shared);
  /* Only thread 0 reports inside the loop: close the count here. */
  if (o->progress && alloc_st == BD_OK) o->progress(o->progress_ctx, ntask, ntask);
  if (alloc_st != BD_OK) return alloc_st;
  for (size_t k = 0; k < ntask; k++)
    if (slots[k].st != BD_OK) {
      *err = slots[k].err;
      return slots[k].st;
    }
  return BD_OK;
}

bd_status bd_sim_stats(const bd_model *md, const double *x, size_t n, bd_stats *out,
                       bd_error *err) {
  const double conf = md->analysis.confidence > 0 ? md->analysis.confidence : 0.95;
  return bd_stats_compute(x, n, conf, md->analysis.characteristic_k, out, err);
}

static bd_status reduce_speed(const bd_model *md, const task_slot *slots, size_t np,
                              size_t iv, double *buf, bd_sim_speed *s, bd_error *err) {
  const task_slot *t = &slots[iv * np];
  memset(s, 0, sizeof *s);
  s->speed = md->speeds.v[iv];
  s->n_profiles = np;
  s->first = t[0].res.daf;
  s->dt = t[0].res.dt;
  s->steps = t[0].res.steps;
  s->stopped = t[0].res.stopped;
  s->min_speed = t[0].res.min_speed;
  s->n_contacts = t[0].res.n_contacts;
  for (size_t c = 0; c < s->n_contacts; c++) s->static_force[c] = t[0].res.static_force[c];
  for (size_t p = 0; p < np; p++) {
    const bd_vbi_result *r = &t[p].res;
    for (size_t c = 0; c < r->n_contacts && c < BD_VBI_MAX_CONTACTS; c++)
      if (r->max_force[c] > s->max_force[c]) s->max_force[c] = r->max_force[c];
    for (size_t c = 0; c < r->n_contacts; c++)
      if (r->force_ratio[c] > s->max_force_ratio) {
        s->max_force_ratio = r->force_ratio[c];
        s->max_force_axle = c;
      }
    s->contact_losses += r->n_contact_loss;
    if (!s->has_loss && r->n_contact_loss > 0) {
      s->has_loss = 1;
      s->first_loss = r->contact_loss[0];
      s->profile_first_loss = p;
    }
  }
  struct {
    size_t off;
    bd_stats *dst;
  } fields[] = {{offsetof(bd_daf, daf_deflection), &s->daf_deflection},
                {offsetof(bd_daf, daf_moment), &s->daf_moment},
                {offsetof(bd_daf, fdaf_deflection), &s->fdaf_deflection},
                {offsetof(bd_daf, fdaf_moment), &s->fdaf_moment}};
  for (size_t f = 0; f < sizeof fields / sizeof fields[0]; f++) {
    for (size_t p = 0; p < np; p++)
      buf[p] = *(const double *)((const char *)&t[p].res.daf + fields[f].off);
    bd_status st = bd_sim_stats(md, buf, np, fields[f].dst, err);
    if (st != BD_OK) return st;
  }
  return BD_OK;
}

static void find_extremes(const bd_sim_speed *out, size_t n, bd_sim_summary *sum) {
  for (size_t k = 1; k < n; k++) {
    if (out[k].daf_deflection.mean > out[sum->i_critical].daf_deflection.mean) sum->i_critical = k;
    if (out[k].daf_moment.mean > out[sum->i_moment].daf_moment.mean) sum->i_moment = k;
    if (out[k].daf_moment.characteristic > out[sum->i_characteristic].daf_moment.characteristic)
      sum->i_characteristic = k;
  }
}

/* Halve dt at the critical speed on profile 0 and compare. */
static bd_status convergence(const bd_model *md, const bd_modes *m, bd_road *road,
                             const bd_sim_options *o, const bd_sim_speed *crit,
                             bd_sim_summary *sum, bd_error *err) {
  bd_vbi_params vp = bd_sim_vbi_params(md);
  vp.dt = 0.5 * crit->dt;
  bd_vbi_vehicle veh[BD_MAX_VEHICLES];
  size_t nv = bd_sim_vehicles(md, crit->speed, veh);
  bd_response *r = NULL;
  bd_vbi_result res;
  bd_status st = bd_response_alloc(m, &o->response, md->analysis.output_section,
                                   md->analysis.n_output_sections, &r, err);
  if (st == BD_OK) st = bd_vbi_run(m, r, road, veh, nv, &vp, NULL, NULL, &res, err);
  bd_response_free(r);
  if (st != BD_OK) return st;
  sum->convergence_checked = 1;
  sum->convergence_dt = vp.dt;
  sum->convergence_daf = res.daf.daf_moment;
  sum->convergence_change = fabs(crit->first.daf_moment - res.daf.daf_moment) / res.daf.daf_moment;
  sum->convergence_change_deflection =
      fabs(crit->first.daf_deflection - res.daf.daf_deflection) / res.daf.daf_deflection;
  sum->convergence_change_reaction = bd_daf_reaction_change(&crit->first, &res.daf);
  return BD_OK;
}

/* Double the modes at the critical speed on profile 0 and compare (the
 * static + dynamic correction makes the moments converge fast in the modes;
 * this says by how much the kept ones miss). */
static bd_status modes_check(const bd_model *md, const bd_modes *m, bd_road *road,
                             const bd_sim_options *o, const bd_sim_speed *crit,
                             bd_sim_summary *sum, bd_error *err) {
  size_t n = bd_modes_count(m), n2 = 2 * n < BD_MAX_MODES ? 2 * n : BD_MAX_MODES;
  if (n2 <= n) return BD_OK;
  bd_modes_params mp = modes_params_n(md, n2);
  bd_modes *m2 = NULL;
  bd_response *r = NULL;
  bd_vbi_result res;
  bd_vbi_params vp = bd_sim_vbi_params(md);
  bd_vbi_vehicle veh[BD_MAX_VEHICLES];
  size_t nv = bd_sim_vehicles(md, crit->speed, veh);
  bd_status st = bd_modes_solve(&md->bridge, &mp, &m2, err);
  if (st == BD_OK)
    st = bd_response_alloc(m2, &o->response, md->analysis.output_section,
                           md->analysis.n_output_sections, &r, err);
  if (st == BD_OK) st = bd_vbi_run(m2, r, road, veh, nv, &vp, NULL, NULL, &res, err);
  bd_response_free(r);
  bd_modes_free(m2);
  if (st != BD_OK) return st;
  sum->modes_checked = 1;
  sum->modes_n = n;
  sum->modes_n_check = n2;
  sum->modes_daf = res.daf.daf_moment;
  sum->modes_change = fabs(crit->first.daf_moment - res.daf.daf_moment) / res.daf.daf_moment;
  sum->modes_change_deflection =
      fabs(crit->first.daf_deflection - res.daf.daf_deflection) / res.daf.daf_deflection;
  sum->modes_change_reaction = bd_daf_reaction_change(&crit->first, &res.daf);
  return BD_OK;
}

bd_status bd_sim_run(const bd_model *md, const bd_modes *m, const bd_sim_options *o,
                     bd_sim_speed *out, bd_sim_summary *sum, bd_error *err) {
  memset(sum, 0, sizeof *sum);
  if (md->speeds.n == 0) return bd_error_set(err, BD_ERR_INPUT, "$.speeds", "no speeds to analyse");
  size_t np = bd_model_road_profiles(md);
  bd_road **roads = calloc(np, sizeof *roads);
  task_slot *slots = calloc(md->speeds.n * np, sizeof *slots);
  double *buf = calloc(np, sizeof *buf);
  bd_status st = (roads && slots && buf) ? BD_OK
                                         : bd_error_set(err, BD_ERR_NOMEM, "bd_sim_run", "out of memory");
  if (st == BD_OK) st = bd_sim_roads(md, roads, &np, err);
  if (st == BD_OK) st = run_tasks(md, m, roads, np, o, slots, err);
  for (size_t iv = 0; st == BD_OK && iv < md->speeds.n; iv++)
    st = reduce_speed(md, slots, np, iv, buf, &out[iv], err);
  if (st == BD_OK) find_extremes(out, md->speeds.n, sum);
  if (st == BD_OK && md->analysis.convergence_check)
    st = convergence(md, m, roads[0], o, &out[sum->i_critical], sum, err);
  if (st == BD_OK && md->analysis.convergence_check)
    st = modes_check(md, m, roads[0], o, &out[sum->i_critical], sum, err);
  bd_sim_roads_free(roads, np);
  free(roads);
  free(slots);
  free(buf);
  return st;
}
