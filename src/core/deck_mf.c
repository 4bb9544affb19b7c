/* deck_mf.c - constant wheel forces crossing a deck with width (deck_mf.h).
 *
 * Method: per step the wheel positions give the modal forces
 * f_i = sum_w P_w phi_i(x_w, y_w); each mode is advanced by the exact
 * propagator of modal_step.h (force linear within the step); the deflection
 * at each point is the static part, interpolated linearly in a table of the
 * exact influence surface sampled at table_points positions per wheel line
 * (second order in the sample spacing), plus the modal dynamic correction.
 * The step k puts the front axle at end k / steps whatever the speed, so the
 * modal forces and the static part minus its modal share are computed once
 * per set-up; a crossing is then the modal recursion and one product of the
 * point shapes with q per step.  The support reactions the same way
 * (deck_reaction.h): their static parts minus the modal share per step,
 * plus the modal reactions times q.  No allocation in the time loop.
 */
#include "bridgedyn/deck_mf.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "modal_step.h"

bd_deck_mf_params bd_deck_mf_params_default(void) {
  bd_deck_mf_params p = {1000, 0.0, 2001, 0};
  return p;
}

struct bd_deck_mf {
  const bd_deck_modes *d;
  bd_deck_vehicle v;
  bd_deck_mf_params p;
  double L;
  size_t n_points, n_modes;
  bd_deck_resp *resp; /* tables, shapes and static maxima at the points */
  /* The front-axle positions of step k are end k / steps for every speed, so
   * the modal forces and the static part are speed-independent: */
  double *fk;     /* [k * n_modes + i] modal forces at step k */
  double *sk;     /* [k * n_points + r] static deflection minus sum_i phi_i f_i / omega_i^2 */
  double *sm;     /* the same of the moment (p.moments), else NULL */
  double *sr;     /* [k * n_reactions + s] static reaction minus sum_i r_is f_i / omega_i^2 */
  size_t n_reactions;
};

void bd_deck_mf_free(bd_deck_mf *mf) {
  if (!mf) return;
  bd_deck_resp_free(mf->resp);
  free(mf->fk);
  free(mf->sk);
  free(mf->sm);
  free(mf->sr);
  free(mf);
}

double bd_deck_mf_static_max(const bd_deck_mf *mf, size_t i) {
  return bd_deck_resp_static_max(mf->resp, BD_DECK_DEFLECTION, i);
}

/* The axle positions with the front axle at xf. */
static void axle_positions(const bd_deck_mf *mf, double xf, double *x) {
  for (size_t j = 0; j < mf->v.n_axles; j++) x[j] = xf - mf->v.offset[j];
}

/* Static effect e at point r of the forces at x minus its modal share
 * sum_i R_i f_i / omega_i^2 (f the modal forces there). */
static double static_part(const bd_deck_mf *mf, bd_deck_effect e, size_t r, const double *x,
                          const double *f) {
  double w = bd_deck_resp_static(mf->resp, e, r, mf->v.n_axles, x, mf->v.load);
  const double *ph = bd_deck_resp_shape(mf->resp, e, r);
  for (size_t i = 0; i < mf->n_modes; i++) {
    double om = bd_deck_modes_omega(mf->d, i);
    w -= ph[i] * f[i] / (om * om);
  }
  return w;
}

/* The speed-independent histories fk, sk and sm (struct bd_deck_mf). */
static bd_status histories(bd_deck_mf *mf, bd_error *err) {
  size_t nm = mf->n_modes, np = mf->n_points, ns = mf->p.steps_per_crossing;
  double end = mf->L + bd_deck_vehicle_length(&mf->v);
  mf->fk = malloc((ns + 1) * (nm ? nm : 1) * sizeof *mf->fk);
  mf->sk = malloc((ns + 1) * np * sizeof *mf->sk);
  if (mf->p.moments) mf->sm = malloc((ns + 1) * np * sizeof *mf->sm);
  const bd_deck_reactions *rx = bd_deck_resp_reactions(mf->resp);
  size_t nr = mf->n_reactions = bd_deck_reactions_count(rx);
  mf->sr = malloc((ns + 1) * (nr ? nr : 1) * sizeof *mf->sr);
  double *phi = malloc((nm ? nm : 1) * sizeof *phi);
  if (!mf->fk || !mf->sk || !mf->sr || !phi || (mf->p.moments && !mf->sm)) {
    free(phi);
    return bd_error_set(err, BD_ERR_NOMEM, "bd_deck_mf_alloc", "histories of %zu steps", ns);
  }
  double x[BD_DECK_MAX_AXLES];
  for (size_t k = 0; k <= ns; k++) {
    double *f = mf->fk + k * nm;
    axle_positions(mf, end * (double)k / (double)ns, x);
    bd_deck_resp_modal_forces(mf->resp, mf->v.n_axles, x, mf->v.load, phi, f);
    for (size_t r = 0; r < np; r++) {
      mf->sk[k * np + r] = static_part(mf, BD_DECK_DEFLECTION, r, x, f);
      if (mf->sm) mf->sm[k * np + r] = static_part(mf, BD_DECK_MOMENT, r, x, f);
    }
    for (size_t s = 0; s < nr; s++) {
      double R = bd_deck_reactions_static(rx, s, mf->v.n_axles, x, mf->v.load);
      const double *rs = bd_deck_reactions_modal(rx, s);
      for (size_t i = 0; i < nm; i++) R -= rs[i] * f[i] / bd_deck_modes_omega(mf->d, i) /
                                           bd_deck_modes_omega(mf->d, i);
      mf->sr[k * nr + s] = R;
    }
  }
  free(phi);
  return BD_OK;
}

bd_status bd_deck_mf_alloc(const bd_deck_modes *d, const bd_deck_static *s,
                           const bd_load_point *points, size_t n_points,
                           const bd_deck_vehicle *v, const bd_deck_mf_params *p,
                           bd_deck_mf **out, bd_error *err) {
  *out = NULL;
  if (!d || !s || !points || !v || !p || n_points < 1 || v->n_axles < 1 ||
      v->n_axles > BD_DECK_MAX_AXLES || p->steps_per_crossing < 1 || p->table_points < 2)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_deck_mf_alloc", "bad arguments");
  bd_deck_mf *mf = calloc(1, sizeof *mf);
  if (!mf) return bd_error_set(err, BD_ERR_NOMEM, "bd_deck_mf_alloc", "set-up");
  mf->d = d;
  mf->v = *v;
  mf->p = *p;
  mf->L = bd_bridge_length(bd_deck_modes_bridge(d));
  mf->n_points = n_points;
  mf->n_modes = bd_deck_modes_count(d);
  bd_status st = bd_deck_resp_alloc(d, s, points, n_points, v, p->table_points, p->static_step,
                                    p->moments, &mf->resp, err);
  if (st == BD_OK) st = histories(mf, err);
  if (st != BD_OK) {
    bd_deck_mf_free(mf);
    return st;
  }
  *out = mf;
  return BD_OK;
}

/* The point of the largest static effect e (its DAFs in o, zero so far). */
static void effect_start(const bd_deck_mf *mf, bd_deck_effect e, bd_deck_daf *o) {
  memset(o, 0, sizeof *o);
  o->point_static = bd_deck_resp_governing(mf->resp, e, &o->static_max); /* its tie rule */
}

/* One step of effect e: s its static part at the step (minus the modal
 * share), q the modal coordinates; the maxima over time in o. */
static double effect_step(const bd_deck_mf *mf, bd_deck_effect e, const double *s,
                          const double *q, bd_deck_daf *o) {
  double at = 0.0;
  for (size_t r = 0; r < mf->n_points; r++) {
    double tot = s[r];
    const double *ph = bd_deck_resp_shape(mf->resp, e, r);
    for (size_t i = 0; i < mf->n_modes; i++) tot += ph[i] * q[i];
    if (r == o->point_static) {
      at = tot;
      if (tot > o->dynamic_at) o->dynamic_at = tot;
    }
    if (tot > o->dynamic_max) {
      o->dynamic_max = tot;
      o->point_dynamic = r;
    }
  }
  return at;
}

/* The reactions of one step into R (s their static parts at the step), the
 * extremes over time in out. */
static void reaction_step(const bd_deck_mf *mf, const double *s, const double *q, double *R,
                          bd_deck_mf_result *out) {
  const bd_deck_reactions *rx = bd_deck_resp_reactions(mf->resp);
  for (size_t k = 0; k < mf->n_reactions; k++) {
    const double *rk = bd_deck_reactions_modal(rx, k);
    R[k] = s[k];
    for (size_t i = 0; i < mf->n_modes; i++) R[k] += rk[i] * q[i];
    bd_deck_reaction *o = &out->reaction[k];
    o->dynamic_max = fmax(o->dynamic_max, R[k]);
    o->dynamic_min = fmin(o->dynamic_min, R[k]);
  }
}

/* The reactions' extremes between steps k - 1 and k, where an axle passes a
 * support (bd_deck_reactions_between); qd[2][nm]: the dynamic corrections
 * q - f / omega^2 of the last step in qd[(k - 1) % 2], this one's written to
 * qd[k % 2]. */
static void reaction_between(const bd_deck_mf *mf, size_t k, const double *q, double *qd,
                             bd_deck_mf_result *out) {
  size_t nm = mf->n_modes, nr = mf->n_reactions;
  double *now = qd + (k % 2) * nm, *prev = qd + ((k - 1) % 2) * nm;
  for (size_t i = 0; i < nm; i++) {
    double om = bd_deck_modes_omega(mf->d, i);
    now[i] = q[i] - mf->fk[k * nm + i] / (om * om);
  }
  double end = mf->L + bd_deck_vehicle_length(&mf->v), x0[BD_DECK_MAX_AXLES],
         x1[BD_DECK_MAX_AXLES], mx[BD_DECK_MAX_SUPPORTS], mn[BD_DECK_MAX_SUPPORTS];
  axle_positions(mf, end * (double)(k - 1) / (double)mf->p.steps_per_crossing, x0);
  axle_positions(mf, end * (double)k / (double)mf->p.steps_per_crossing, x1);
  for (size_t s = 0; s < nr; s++) {
    mx[s] = out->reaction[s].dynamic_max;
    mn[s] = out->reaction[s].dynamic_min;
  }
  bd_deck_reactions_between(bd_deck_resp_reactions(mf->resp), mf->v.n_axles, x0, x1, mf->v.load,
                            mf->v.load, prev, now, mx, mn);
  for (size_t s = 0; s < nr; s++) {
    out->reaction[s].dynamic_max = mx[s];
    out->reaction[s].dynamic_min = mn[s];
  }
}

/* The row of step k for a history (row: its constant members set). */
static void history_row(const bd_deck_mf *mf, size_t k, double dt, double w, double M,
                        bd_deck_history_row *row, bd_deck_history_fn hist, void *ctx) {
  double end = mf->L + bd_deck_vehicle_length(&mf->v);
  row->t = (double)k * dt;
  row->x_front = end * (double)k / (double)mf->p.steps_per_crossing;
  row->deflection = w;
  row->moment = M;
  hist(ctx, row);
}

/* The crossing's time loop: the modal recursion with coefficients c, the
 * effects recorded at every step. */
static void crossing(const bd_deck_mf *mf, const bd_sdof_coef *c, double dt, double *q,
                     double *qd, bd_deck_daf *defl, bd_deck_mf_result *out,
                     bd_deck_history_fn hist, void *ctx) {
  size_t nm = mf->n_modes, np = mf->n_points, nr = mf->n_reactions;
  double R[BD_DECK_MAX_SUPPORTS], qdr[2 * BD_MAX_MODES];
  for (size_t i = 0; i < nm; i++) /* at rest: q = 0 */
    qdr[i] = -mf->fk[i] / (bd_deck_modes_omega(mf->d, i) * bd_deck_modes_omega(mf->d, i));
  bd_deck_history_row row = {0.0, 0.0, *bd_deck_resp_point(mf->resp, defl->point_static),
                             *bd_deck_resp_point(mf->resp, out->moment.point_static), 0.0, 0.0,
                             bd_deck_resp_reactions(mf->resp), nr, R, mf->v.n_axles,
                             mf->v.load};
  if (hist) { /* the initial instant: at rest, the vehicle entering */
    for (size_t k = 0; k < nr; k++) R[k] = mf->sr[k];
    history_row(mf, 0, dt, mf->sk[defl->point_static],
                mf->sm ? mf->sm[out->moment.point_static] : 0.0, &row, hist, ctx);
  }
  for (size_t k = 1; k <= mf->p.steps_per_crossing; k++) {
    const double *fa = mf->fk + (k - 1) * nm, *fb = mf->fk + k * nm;
    for (size_t i = 0; i < nm; i++) {
      const bd_sdof_coef *ci = &c[i];
      double q1 = ci->a * q[i] + ci->b * qd[i] + ci->c * fa[i] + ci->d * fb[i];
      qd[i] = ci->a2 * q[i] + ci->b2 * qd[i] + ci->c2 * fa[i] + ci->d2 * fb[i];
      q[i] = q1;
    }
    double w = effect_step(mf, BD_DECK_DEFLECTION, mf->sk + k * np, q, defl), M = 0.0;
    if (mf->sm) M = effect_step(mf, BD_DECK_MOMENT, mf->sm + k * np, q, &out->moment);
    reaction_step(mf, mf->sr + k * nr, q, R, out);
    reaction_between(mf, k, q, qdr, out);
    if (hist) history_row(mf, k, dt, w, M, &row, hist, ctx);
  }
}

/* The reactions' static extremes, their dynamic ones cleared. */
static void reactions_start(const bd_deck_mf *mf, bd_deck_mf_result *out) {
  bd_deck_reaction all[BD_DECK_MAX_SUPPORTS];
  out->n_reactions = bd_deck_resp_reaction_extremes(mf->resp, all); /* nothing recorded: 0 */
  for (size_t k = 0; k < out->n_reactions; k++) {
    out->reaction[k] = all[k];
    out->reaction[k].dynamic_max = -HUGE_VAL;
    out->reaction[k].dynamic_min = HUGE_VAL;
  }
  out->reaction_governing = bd_deck_reaction_governing(all, out->n_reactions);
}

static void reactions_end(bd_deck_mf_result *out) {
  for (size_t k = 0; k < out->n_reactions; k++) {
    bd_deck_reaction *o = &out->reaction[k];
    o->daf = o->static_max > 0.0 ? o->dynamic_max / o->static_max : 0.0;
  }
}

bd_status bd_deck_mf_run(const bd_deck_mf *mf, double speed, bd_deck_mf_result *out,
                         bd_error *err) {
  return bd_deck_mf_history(mf, speed, NULL, NULL, out, err);
}

bd_status bd_deck_mf_history(const bd_deck_mf *mf, double speed, bd_deck_history_fn hist,
                             void *ctx, bd_deck_mf_result *out, bd_error *err) {
  memset(out, 0, sizeof *out);
  if (!(speed > 0.0)) return bd_error_set(err, BD_ERR_INTERNAL, "bd_deck_mf_run", "speed <= 0");
  size_t nm = mf->n_modes;
  double *buf = calloc(2 * (nm ? nm : 1), sizeof *buf);
  bd_sdof_coef *c = calloc(nm ? nm : 1, sizeof *c);
  bd_status st = buf && c ? BD_OK : bd_error_set(err, BD_ERR_NOMEM, "bd_deck_mf_run", "workspace");
  double T = (mf->L + bd_deck_vehicle_length(&mf->v)) / speed, dt = T / (double)mf->p.steps_per_crossing;
  for (size_t i = 0; st == BD_OK && i < nm; i++)
    st = bd_sdof_coef_exact(bd_deck_modes_omega(mf->d, i), bd_deck_modes_damping(mf->d, i), dt,
                            "bd_deck_mf_run", &c[i], err);
  bd_deck_daf defl;
  effect_start(mf, BD_DECK_DEFLECTION, &defl);
  if (mf->sm) effect_start(mf, BD_DECK_MOMENT, &out->moment);
  reactions_start(mf, out);
  if (st == BD_OK) crossing(mf, c, dt, buf, buf + nm, &defl, out, hist, ctx);
  reactions_end(out);
  free(buf);
  free(c);
  if (st != BD_OK) return st;
  out->speed = speed;
  out->dt = dt;
  out->point_static = defl.point_static;
  out->static_max = defl.static_max;
  out->dynamic_at = defl.dynamic_at;
  out->point_dynamic = defl.point_dynamic;
  out->dynamic_max = defl.dynamic_max;
  if (!(out->static_max > 0.0))
    return bd_error_set(err, BD_ERR_NUMERIC, "bd_deck_mf_run", "no static deflection at the points");
  out->daf = out->dynamic_at / out->static_max;
  out->fdaf = out->dynamic_max / out->static_max;
  if (mf->sm && !(out->moment.static_max > 0.0))
    return bd_error_set(err, BD_ERR_NUMERIC, "bd_deck_mf_run", "no static moment at the points");
  if (mf->sm) {
    out->moment.daf = out->moment.dynamic_at / out->moment.static_max;
    out->moment.fdaf = out->moment.dynamic_max / out->moment.static_max;
  }
  return BD_OK;
}

double bd_deck_mf_reaction_daf(const bd_deck_mf_result *r) {
  return r->n_reactions ? r->reaction[r->reaction_governing].daf : 0.0;
}
