/* study.c - one (bridge, vehicle) task of a vehicle study: static extremes
 * in both directions, the fatigue damage of one crossing, the DAF versus
 * speed; then the comparison with the reference vehicle.  See study.h.
 *
 * Ref: [GonzalezSchmidt2017] sections 3 (static effects, fatigue life
 * relative to the reference truck) and 4 (DAF of moving forces and of the
 * interaction on ISO 8608 roads).
 */
#include "bridgedyn/study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/influence.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/moving_force.h"
#include "bridgedyn/response.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/simulate.h"
#include "bridgedyn/vehicle.h"

#ifdef BD_HAVE_OPENMP
#include <omp.h>
#endif

void bd_study_free(bd_study *s) {
  if (!s) return;
  free(s->bridges);
  free(s->vehicles);
  free(s->dyn);
  free(s);
}

size_t bd_study_task_count(const bd_study *s) { return s->n_bridges * s->n_vehicles; }

size_t bd_study_failed_entries(const bd_study *s) {
  size_t n = 0;
  for (size_t i = 0; i < s->n_bridges; i++) n += (size_t)s->bridges[i].failed;
  for (size_t i = 0; i < s->n_vehicles; i++) n += (size_t)s->vehicles[i].failed;
  return n;
}

size_t bd_study_n_speeds(const bd_study *s) {
  return (s->dynamic != BD_STUDY_DYN_NONE && s->dyn) ? s->dyn->speeds.n : 0;
}

static const char *const kind_names[BD_STUDY_N_KINDS] = {"moment", "hogging", "shear",
                                                           "reaction", "deflection"};
static const char *const kind_units[BD_STUDY_N_KINDS] = {"N m", "N m", "N", "N", "m"};

const char *bd_study_effect_kind_name(bd_study_effect_kind k) {
  return (unsigned)k < BD_STUDY_N_KINDS ? kind_names[k] : NULL;
}
const char *bd_study_effect_kind_unit(bd_study_effect_kind k) {
  return (unsigned)k < BD_STUDY_N_KINDS ? kind_units[k] : NULL;
}
int bd_study_effect_kind_of(const char *name) {
  for (int k = 0; name && k < BD_STUDY_N_KINDS; k++)
    if (strcmp(name, kind_names[k]) == 0) return k;
  return -1;
}

double bd_study_position_step(const bd_study *s, double L) {
  return s->position_step > 0.0 ? s->position_step : L / 500.0;
}

int bd_study_effect_applies(const bd_study_effect *e, const bd_bridge *b, double *section,
                            int *kind) {
  double x = 0.0;
  int k = BD_RESP_MOMENT, ok = 0;
  switch (e->kind) {
  case BD_STUDY_MOMENT:
    ok = e->span < b->n_spans;
    if (ok) x = bd_bridge_support_x(b, e->span) + e->at * b->span[e->span];
    break;
  case BD_STUDY_HOGGING: /* interior supports only */
    ok = e->support > 0 && e->support < b->n_spans;
    if (ok) x = bd_bridge_support_x(b, e->support);
    break;
  case BD_STUDY_SHEAR: /* just right of the support: not the last one */
    ok = e->support < b->n_spans;
    if (ok) x = bd_bridge_support_x(b, e->support);
    k = BD_RESP_SHEAR;
    break;
  case BD_STUDY_DEFLECTION:
    ok = e->span < b->n_spans;
    if (ok) x = bd_bridge_support_x(b, e->span) + e->at * b->span[e->span];
    k = BD_RESP_DEFLECTION;
    break;
  case BD_STUDY_N_KINDS:
    break;
  case BD_STUDY_REACTION:
    ok = e->support <= b->n_spans;
    x = (double)e->support;
    k = BD_RESP_REACTION;
    break;
  }
  if (section) *section = x;
  if (kind) *kind = k;
  return ok;
}

/* The governing value of an extreme for the effect kind (study.h). */
static double governing(bd_study_effect_kind k, double mx, double mn) {
  switch (k) {
  case BD_STUDY_HOGGING: return mn;
  case BD_STUDY_SHEAR: return fabs(mn) > fabs(mx) ? mn : mx;
  default: return mx;
  }
}

/* Offsets of the same vehicle travelling backward (front axle leading to the
 * left): the forward layout mirrored about its centre. */
static void mirrored(const bd_force_vehicle *f, double *load, double *offset) {
  double spread = f->offset[f->n_axles - 1];
  for (size_t j = 0; j < f->n_axles; j++) {
    size_t i = f->n_axles - 1 - j;
    load[j] = f->load[i];
    offset[j] = spread - f->offset[i];
  }
}

static void static_extremes(const bd_study *s, const bd_influence *il, const bd_bridge *b,
                            const bd_force_vehicle *f, bd_study_effect_kind kind,
                            bd_study_effect_result *e) {
  double step = bd_study_position_step(s, bd_bridge_length(b));
  bd_extreme fw = bd_influence_extreme(il, 0, f->load, f->offset, f->n_axles, step);
  double load[BD_MAX_AXLES], off[BD_MAX_AXLES];
  mirrored(f, load, off);
  bd_extreme bw = bd_influence_extreme(il, 0, load, off, f->n_axles, step);
  e->max = fw.max;
  e->front_max = fw.front_max;
  e->dir_max = 1;
  /* backward: the mirrored vehicle's leading axle is the real rear axle, so
   * the real front axle stands `spread` to its left */
  double spread = f->offset[f->n_axles - 1];
  if (bw.max > fw.max) {
    e->max = bw.max;
    e->front_max = bw.front_max - spread;
    e->dir_max = -1;
  }
  e->min = fw.min;
  e->front_min = fw.front_min;
  e->dir_min = 1;
  if (bw.min < fw.min) {
    e->min = bw.min;
    e->front_min = bw.front_min - spread;
    e->dir_min = -1;
  }
  e->governing = governing(kind, e->max, e->min);
}

/* Static effect history of one forward crossing: front-axle positions of
 * the grid merged with those that put an axle on the section x_kink
 * (x_kink < 0: none), into h[] (room for n_grid + n_axles); returns n. */
static size_t crossing_history(const bd_influence *il, const bd_force_vehicle *f, double L,
                               double step, double x_kink, double *h) {
  double spread = f->offset[f->n_axles - 1], end = L + spread;
  size_t n_grid = (size_t)ceil(end / step) + 1, n = 0, j = 0;
  for (size_t i = 0; i < n_grid; i++) {
    double p = fmin((double)i * step, end);
    /* kink positions x_kink + offset[j] ascend with j */
    while (x_kink >= 0.0 && j < f->n_axles && x_kink + f->offset[j] <= p) {
      double q = x_kink + f->offset[j++];
      if (q < p) {
        double r = 0.0;
        for (size_t a = 0; a < f->n_axles; a++) r += f->load[a] * bd_influence_eval(il, 0, q - f->offset[a]);
        h[n++] = r;
      }
    }
    double r = 0.0;
    for (size_t a = 0; a < f->n_axles; a++) r += f->load[a] * bd_influence_eval(il, 0, p - f->offset[a]);
    h[n++] = r;
  }
  return n;
}

static size_t history_room(const bd_force_vehicle *f, double L, double step) {
  return (size_t)ceil((L + f->offset[f->n_axles - 1]) / step) + 1 + f->n_axles;
}

/* Largest rainflow range of the history (effect units). */
static double largest_range(const bd_cycle *c, size_t n) {
  double m = 0.0;
  for (size_t i = 0; i < n; i++) m = fmax(m, c[i].range);
  return m;
}

/* A thread's workspace: the fatigue buffers, the task's model, and of the
 * last bridge seen the influence lines, the modes and the fatigue response
 * grid, with the reference vehicle's largest range per effect.  Tasks of one
 * bridge reuse them (they are what a fresh computation gives: results do not
 * depend on which thread ran what). */
typedef struct {
  double *h, *work;
  bd_cycle *cyc;
  size_t room;
  int valid;
  size_t bridge;
  bd_influence *il[BD_STUDY_MAX_EFFECTS];
  double x[BD_STUDY_MAX_EFFECTS];
  int kind[BD_STUDY_MAX_EFFECTS];
  int has_ref[BD_STUDY_MAX_EFFECTS];
  double ref_range[BD_STUDY_MAX_EFFECTS];
  bd_modes *modes;        /* the bridge's modes (dynamic parts), or NULL */
  bd_response *resp;      /* dynamic fatigue history: responses at the effects' sections */
  bd_model *md;           /* the model of one crossing (task_model) */
} study_ws;

static void ws_drop_bridge(study_ws *w) {
  for (size_t k = 0; k < BD_STUDY_MAX_EFFECTS; k++) {
    bd_influence_free(w->il[k]);
    w->il[k] = NULL;
    w->has_ref[k] = 0;
  }
  bd_response_free(w->resp);
  bd_modes_free(w->modes);
  w->resp = NULL;
  w->modes = NULL;
  w->valid = 0;
}

static void ws_free(study_ws *w) {
  ws_drop_bridge(w);
  free(w->md);
  free(w->h);
  free(w->work);
  free(w->cyc);
}

static bd_status ws_reserve(study_ws *w, size_t n, bd_error *err) {
  if (n <= w->room) return BD_OK;
  free(w->h);
  free(w->work);
  free(w->cyc);
  w->h = malloc(n * sizeof *w->h);
  w->work = malloc(2 * n * sizeof *w->work);
  w->cyc = malloc(n * sizeof *w->cyc);
  w->room = (w->h && w->work && w->cyc) ? n : 0;
  return w->room ? BD_OK : bd_error_set(err, BD_ERR_NOMEM, "bd_study_task_run", "out of memory");
}

/* study.h.  The output sections are not used: they would be one bridge's
 * positions on every bridge of the stock. */
void bd_study_crossing_model(const bd_study *s, const bd_bridge *b, const bd_study_vehicle *sv,
                             int forces, bd_model *md) {
  *md = *s->dyn;
  md->bridge = *b;
  md->n_vehicles = 1;
  md->vehicles[0] = sv->entry;
  md->vehicle = sv->forces;
  md->analysis.n_output_sections = 0;
  if (forces) md->vehicles[0].direction = +1;
}

/* The crossing model of vehicle sv into the workspace's w->md. */
static bd_status task_model(study_ws *w, const bd_study *s, const bd_bridge *b,
                            const bd_study_vehicle *sv, int forces, bd_error *err) {
  if (!w->md && !(w->md = malloc(sizeof *w->md)))
    return bd_error_set(err, BD_ERR_NOMEM, "study", "out of memory");
  bd_study_crossing_model(s, b, sv, forces, w->md);
  return BD_OK;
}

/* The largest count over the crossings (study.h): on one bridge the rule's
 * count only grows with the band's f_limit (the same probe solves, more
 * modes below a higher limit), so the crossing with the highest f_limit
 * gives it and only that one is solved.  s->dyn's vehicle is a placeholder
 * of constant forces (study_io.c): the count with no vehicle read. */
bd_status bd_study_modes_params(const bd_study *s, const bd_bridge *b, bd_modes_params *mp,
                                bd_error *err) {
  if (s->dyn->analysis.n_modes) {
    *mp = bd_sim_modes_params_for(s->dyn, b);
    return BD_OK;
  }
  bd_model *md = malloc(sizeof *md), *best = malloc(sizeof *best);
  if (!md || !best) {
    free(md);
    free(best);
    return bd_error_set(err, BD_ERR_NOMEM, "study", "out of memory");
  }
  *best = *s->dyn;
  best->bridge = *b;
  double f_best = -HUGE_VAL;
  int forces = s->dynamic != BD_STUDY_DYN_INTERACTION;
  int fatigue_dyn = s->do_fatigue && s->fatigue_speed > 0.0;
  for (size_t i = 0; i < s->n_vehicles; i++) {
    for (int fat = 0; fat < 2 && !s->vehicles[i].failed; fat++) {
      if (fat ? !fatigue_dyn : !bd_study_n_speeds(s)) continue;
      bd_study_crossing_model(s, b, &s->vehicles[i], 0, md);
      if (fat || forces) md->vehicles[0].model = BD_VMODEL_FORCES; /* constant axle loads */
      if (fat) md->speeds = (bd_speeds){1, {s->fatigue_speed}};
      double f = bd_sim_modes_band(md, b).f_limit;
      if (f > f_best) {
        bd_model *t = best;
        best = md;
        md = t;
        f_best = f;
      }
    }
  }
  *mp = bd_sim_modes_params_for(best, b);
  free(md);
  free(best);
  return BD_OK;
}

/* The influence lines (static, fatigue), the modes (dynamic parts) and the
 * fatigue response grid of bridge index bi (cached). */
static bd_status ws_bridge(study_ws *w, const bd_study *s, size_t bi, bd_error *err) {
  if (w->valid && w->bridge == bi) return BD_OK;
  ws_drop_bridge(w);
  const bd_bridge *b = &s->bridges[bi].bridge;
  for (size_t k = 0; (s->do_static || s->do_fatigue) && k < s->n_effects; k++) {
    if (!bd_study_effect_applies(&s->effect[k], b, &w->x[k], &w->kind[k])) continue;
    bd_status st = bd_influence_alloc(b, (bd_response_kind)w->kind[k], &w->x[k], 1,
                                      s->elements_per_span, &w->il[k], err);
    if (st != BD_OK) {
      ws_drop_bridge(w);
      return st;
    }
  }
  int fatigue_dyn = s->do_fatigue && s->fatigue_speed > 0.0;
  if (fatigue_dyn || bd_study_n_speeds(s)) {
    bd_modes_params mp;
    bd_status st = bd_study_modes_params(s, b, &mp, err);
    if (st == BD_OK) st = bd_modes_solve(b, &mp, &w->modes, err);
    /* fatigue: responses at the effects' own sections (x_extra: exact grid points) */
    double xs[BD_STUDY_MAX_EFFECTS];
    size_t nx = 0;
    for (size_t k = 0; k < s->n_effects; k++)
      if (w->il[k] && w->kind[k] != BD_RESP_REACTION) xs[nx++] = w->x[k];
    bd_response_params rp = bd_sim_response_params(s->dyn);
    if (st == BD_OK && fatigue_dyn) st = bd_response_alloc(w->modes, &rp, xs, nx, &w->resp, err);
    if (st != BD_OK) {
      ws_drop_bridge(w);
      return st;
    }
  }
  w->valid = 1;
  w->bridge = bi;
  return BD_OK;
}

typedef struct {
  size_t idx;     /* response section, or support index */
  int reaction, deflection;
  double *h;
  size_t n, cap;
} dyn_history;

static void dyn_history_step(void *ctx, double t, const double *q, size_t n_forces,
                             const double *x_force, const double *force, const bd_response *r) {
  (void)t, (void)q, (void)n_forces, (void)x_force, (void)force;
  dyn_history *d = ctx;
  if (d->n < d->cap)
    d->h[d->n++] = d->reaction     ? bd_response_current_reaction(r, d->idx)
                   : d->deflection ? bd_response_current_deflection(r, d->idx)
                                   : bd_response_current_moment(r, d->idx);
  else
    d->n = d->cap + 1; /* overflow: reported by the caller */
}

/* The moving-force history of effect k at s->fatigue_speed into w->h. */
static size_t dynamic_history(const bd_study *s, size_t k, const bd_bridge *b,
                              const bd_study_vehicle *sv, study_ws *w, bd_error *err) {
  if (task_model(w, s, b, sv, 1, err) != BD_OK) return 0;
  bd_mf_params mf = bd_sim_mf_params(w->md);
  const bd_force_vehicle *f = &sv->forces;
  double L = bd_bridge_length(b), spread = f->offset[f->n_axles - 1], v = s->fatigue_speed;
  double dt = bd_mf_time_step(w->modes, v, L, spread, &mf);
  /* steps of the window (bd_moving_force_run), with room to spare */
  size_t cap = (size_t)ceil(((L + spread) / v + mf.free_vibration_time) / dt) * 2 + 64;
  if (ws_reserve(w, cap, err) != BD_OK) return 0;
  dyn_history d = {w->kind[k] == BD_RESP_REACTION ? (size_t)w->x[k] : bd_response_find(w->resp, w->x[k]),
                   w->kind[k] == BD_RESP_REACTION, w->kind[k] == BD_RESP_DEFLECTION, w->h, 0, cap};
  bd_mf_result res;
  if (bd_simulate_forces_crossing(w->md, w->modes, w->resp, v, dyn_history_step, &d, &res, err) !=
      BD_OK)
    return 0;
  if (d.n > cap) {
    bd_error_set(err, BD_ERR_INTERNAL, "study fatigue", "history of %zu steps overflowed", res.steps);
    return 0;
  }
  return d.n;
}

/* Rainflow of the vehicle's crossing (effect k): cycles in w->cyc, returns
 * their number. */
static size_t crossing_cycles(const bd_study *s, size_t k, const bd_bridge *b,
                              const bd_study_vehicle *sv, double x_kink, study_ws *w,
                              bd_error *err) {
  const bd_force_vehicle *f = &sv->forces;
  double L = bd_bridge_length(b), step = bd_study_position_step(s, L);
  size_t n = 0;
  if (s->fatigue_speed > 0.0) {
    n = dynamic_history(s, k, b, sv, w, err);
  } else {
    if (ws_reserve(w, history_room(f, L, step), err) != BD_OK) return 0;
    n = crossing_history(w->il[k], f, L, step, x_kink, w->h);
  }
  if (err->code != BD_OK) return 0;
  for (size_t i = 0; i < n; i++) w->h[i] *= s->amplification;
  return bd_rainflow(w->h, n, w->work, w->cyc);
}

static bd_status fatigue_effect(const bd_study *s, size_t k, const bd_bridge *b,
                                const bd_study_vehicle *f, const bd_study_vehicle *ref,
                                double x_kink, study_ws *w, bd_study_effect_result *e,
                                bd_error *err) {
  const bd_study_effect *ef = &s->effect[k];
  double scale = ef->stress_per_effect;
  if (s->reference_stress_range > 0.0) {
    if (!w->has_ref[k]) {
      size_t nr = crossing_cycles(s, k, b, ref, x_kink, w, err);
      if (err->code != BD_OK) return err->code;
      w->ref_range[k] = largest_range(w->cyc, nr);
      w->has_ref[k] = 1;
    }
    double r = w->ref_range[k];
    if (!(r > 0.0))
      return bd_error_set(err, BD_ERR_NUMERIC, "fatigue",
                          "the reference vehicle gives no stress range for effect \"%s\": "
                          "reference_stress_range cannot scale it",
                          ef->name);
    scale = s->reference_stress_range / r;
  }
  size_t nc = crossing_cycles(s, k, b, f, x_kink, w, err);
  if (err->code != BD_OK) return err->code;
  double cycles = 0.0;
  for (size_t i = 0; i < nc; i++) cycles += w->cyc[i].count;
  e->has_fatigue = 1;
  e->scale = scale;
  e->cycles = cycles;
  e->max_range = largest_range(w->cyc, nc) * scale;
  e->damage = bd_sn_damage(&ef->curve, w->cyc, nc, scale);
  return BD_OK;
}

static bd_status static_and_fatigue(const bd_study *s, size_t bi, const bd_study_vehicle *f,
                                    const bd_study_vehicle *ref, study_ws *w,
                                    bd_study_result *r, bd_error *err) {
  const bd_bridge *b = &s->bridges[bi].bridge;
  bd_status st = BD_OK;
  for (size_t k = 0; k < s->n_effects && st == BD_OK; k++) {
    bd_study_effect_result *e = &r->e[k];
    e->applicable = w->il[k] != NULL;
    if (!e->applicable) continue;
    if (s->do_static) static_extremes(s, w->il[k], b, &f->forces, s->effect[k].kind, e);
    /* kinks: an axle on the section (none on a reaction line) */
    double x_kink = w->kind[k] == BD_RESP_REACTION ? -1.0 : w->x[k];
    if (s->do_fatigue && s->effect[k].fatigue)
      st = fatigue_effect(s, k, b, f, ref, x_kink, w, e, err);
  }
  return st;
}

/* The DAF at every speed on one thread (the study runs its tasks in
 * parallel): the moving-force sweep of `simulate` (bd_simulate_forces:
 * static extremes prepared once, one response grid), or the interaction at
 * every speed and road profile (bd_sim_run). */
static bd_status dyn_speeds(const bd_study *s, const study_ws *w, bd_study_speed *out,
                            bd_error *err) {
  const bd_model *md = w->md;
  size_t n = md->speeds.n;
  int forces = s->dynamic == BD_STUDY_DYN_FORCES;
  bd_mf_result *mf = forces ? malloc(n * sizeof *mf) : NULL;
  bd_sim_speed *sp = forces ? NULL : calloc(n, sizeof *sp);
  if (!mf && !sp) return bd_error_set(err, BD_ERR_NOMEM, "study", "out of memory");
  bd_sim_options so = bd_sim_options_default();
  so.threads = 1;
  so.response = bd_sim_response_params(md);
  bd_sim_summary sum;
  bd_status st = forces ? bd_simulate_forces(md, w->modes, &so, mf, err)
                        : bd_sim_run(md, w->modes, &so, sp, &sum, err);
  for (size_t k = 0; k < n && st == BD_OK; k++)
    out[k] = forces ? (bd_study_speed){mf[k].speed, mf[k].daf.daf_moment, mf[k].daf.daf_moment,
                                       mf[k].daf.fdaf_moment, mf[k].daf.daf_deflection}
                    : (bd_study_speed){sp[k].speed, sp[k].daf_moment.mean,
                                       sp[k].daf_moment.characteristic, sp[k].fdaf_moment.mean,
                                       sp[k].daf_deflection.mean};
  free(mf);
  free(sp);
  return st;
}

static bd_status dynamic(const bd_study *s, const bd_bridge *b, const bd_study_vehicle *veh,
                         study_ws *w, bd_study_result *r, bd_study_speed *out, bd_error *err) {
  bd_status st = task_model(w, s, b, veh, s->dynamic == BD_STUDY_DYN_FORCES, err);
  if (st != BD_OK) return st;
  r->f1 = bd_modes_frequency(w->modes, 0);
  st = dyn_speeds(s, w, out, err);
  if (st != BD_OK) return st;
  size_t n = s->dyn->speeds.n;
  for (size_t k = 0; k < n; k++) {
    if (k == 0 || out[k].daf_moment > r->daf_max) {
      r->daf_max = out[k].daf_moment;
      r->speed_daf_max = out[k].speed;
    }
    if (k == 0 || out[k].daf_moment_char > r->daf_char_max) {
      r->daf_char_max = out[k].daf_moment_char;
      r->speed_char_max = out[k].speed;
    }
  }
  r->has_dynamic = n > 0;
  return BD_OK;
}

static bd_status entry_failed(const char *what, const char *path, const bd_error *e,
                              bd_study_result *r) {
  char buf[BD_ERROR_MESSAGE_MAX];
  bd_error_format(e, buf, sizeof buf);
  snprintf(r->message, sizeof r->message, "%s entry %s failed: %.600s", what, path, buf);
  r->status = e->code != BD_OK ? e->code : BD_ERR_INPUT;
  return r->status;
}

static bd_status task_run(const bd_study *s, size_t task, study_ws *w, bd_study_result *r,
                          bd_study_speed *speeds) {
  size_t nsp = bd_study_n_speeds(s);
  memset(r, 0, sizeof *r);
  if (nsp) memset(speeds, 0, nsp * sizeof *speeds);
  const bd_study_bridge *sb = &s->bridges[task / s->n_vehicles];
  const bd_study_vehicle *sv = &s->vehicles[task % s->n_vehicles];
  const bd_study_vehicle *ref = &s->vehicles[s->reference];
  if (sb->failed) return entry_failed("bridge", sb->path, &sb->error, r);
  if (sv->failed) return entry_failed("vehicle", sv->path, &sv->error, r);
  bd_error err;
  bd_error_init(&err);
  bd_status st = BD_OK;
  if (s->reference_stress_range > 0.0 && s->do_fatigue && ref->failed)
    st = bd_error_set(&err, BD_ERR_INPUT, ref->path,
                      "the reference vehicle failed: reference_stress_range cannot scale the "
                      "fatigue stresses");
  if (st == BD_OK) st = ws_bridge(w, s, task / s->n_vehicles, &err);
  if (st == BD_OK && (s->do_static || s->do_fatigue))
    st = static_and_fatigue(s, task / s->n_vehicles, sv, ref, w, r, &err);
  if (st == BD_OK && nsp) st = dynamic(s, &sb->bridge, sv, w, r, speeds, &err);
  if (st != BD_OK) {
    memset(r, 0, sizeof *r);
    bd_error_format(&err, r->message, sizeof r->message);
    r->status = st;
    if (nsp) memset(speeds, 0, nsp * sizeof *speeds);
  }
  return st;
}

bd_status bd_study_task_run(const bd_study *s, size_t task, bd_study_result *r,
                            bd_study_speed *speeds) {
  study_ws w;
  memset(&w, 0, sizeof w);
  bd_status st = task_run(s, task, &w, r, speeds);
  ws_free(&w);
  return st;
}

bd_study_options bd_study_options_default(void) {
  bd_study_options o;
  memset(&o, 0, sizeof o);
  return o;
}

void bd_study_run(const bd_study *s, const bd_study_options *o, bd_study_result *results,
                  bd_study_speed *speeds) {
  size_t n = bd_study_task_count(s), nsp = bd_study_n_speeds(s), done = 0;
  for (size_t t = 0; t < n; t++) done += o->skip && o->skip[t];
  if (o->progress) o->progress(o->progress_ctx, done, n);
#ifdef BD_HAVE_OPENMP
  if (o->threads > 0) omp_set_num_threads(o->threads);
#endif
  /* without dynamics a task is short: hand out a bridge's vehicles together so
   * that its influence lines are built once */
  long chunk = nsp ? 1 : (long)s->n_vehicles;
#pragma omp parallel
  {
    study_ws w;
    memset(&w, 0, sizeof w);
#pragma omp for schedule(dynamic, chunk)
    for (long t = 0; t < (long)n; t++) {
      if (o->skip && o->skip[t]) continue;
      task_run(s, (size_t)t, &w, &results[t], speeds + (size_t)t * nsp);
#pragma omp critical(bd_study_done)
      {
        done++;
        if (o->done) o->done(o->done_ctx, (size_t)t, &results[t], speeds + (size_t)t * nsp);
        if (o->progress) o->progress(o->progress_ctx, done, n);
      }
    }
    ws_free(&w);
  }
}

void bd_study_finish(const bd_study *s, bd_study_result *results) {
  size_t nv = s->n_vehicles;
  for (size_t b = 0; b < s->n_bridges; b++) {
    const bd_study_result *ref = &results[b * nv + s->reference];
    double pay_ref = s->vehicles[s->reference].payload;
    for (size_t v = 0; v < nv; v++) {
      bd_study_result *r = &results[b * nv + v];
      if (r->status != BD_OK || ref->status != BD_OK) continue;
      double pay = s->vehicles[v].payload;
      for (size_t k = 0; k < s->n_effects; k++) {
        bd_study_effect_result *e = &r->e[k];
        const bd_study_effect_result *er = &ref->e[k];
        if (!e->applicable) continue;
        e->has_ratio = s->do_static && er->governing != 0.0;
        e->ratio = e->has_ratio ? e->governing / er->governing : 0.0;
        if (!e->has_fatigue || !(er->damage > 0.0)) continue;
        e->has_life = 1;
        e->life_infinite = !(e->damage > 0.0);
        e->life_count = e->life_infinite ? 0.0 : er->damage / e->damage;
        e->has_life_payload = pay > 0.0 && pay_ref > 0.0;
        e->life_payload = (e->has_life_payload && !e->life_infinite)
                              ? e->life_count * pay / pay_ref
                              : 0.0;
      }
    }
  }
}

size_t bd_study_record_size(const bd_study *s) {
  return sizeof(bd_study_result) + bd_study_n_speeds(s) * sizeof(bd_study_speed);
}

void bd_study_pack(const bd_study *s, const bd_study_result *r, const bd_study_speed *speeds,
                   unsigned char *out) {
  memcpy(out, r, sizeof *r);
  size_t nsp = bd_study_n_speeds(s);
  if (nsp) memcpy(out + sizeof *r, speeds, nsp * sizeof *speeds);
}

void bd_study_unpack(const bd_study *s, const unsigned char *in, bd_study_result *r,
                     bd_study_speed *speeds) {
  memcpy(r, in, sizeof *r);
  size_t nsp = bd_study_n_speeds(s);
  if (nsp) memcpy(speeds, in + sizeof *r, nsp * sizeof *speeds);
}
