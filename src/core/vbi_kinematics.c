/* vbi_kinematics.c - the VBI time step's kinematics: each vehicle's
 * front-axle position and speed over a trial step (constant speed, or
 * braking with a linear rise of the deceleration, integrated exactly) and
 * the contact positions with the modal values there.  Split from
 * vbi_step.c (the step: assembly, solution, events), which calls these.
 */
#include <math.h>
#include <stddef.h>

#include "vbi_kinematics.h"

/* Front-axle position and speed of vehicle k at t0 + h (trial). */
void bd_vbi_kinematics_trial(ws_t *w, double t0, double h) {
  for (size_t k = 0; k < w->nveh; k++) {
    vrun_t *R = &w->veh[k];
    const bd_vbi_vehicle *in = R->in;
    R->t_brake1 = R->t_brake;
    R->stopped1 = R->stopped;
    if (R->stopped || R->detached) { /* detached: on its own clock (vbi_multirate.c) */
      R->x1 = R->x;
      R->v1 = R->stopped ? 0.0 : R->v;
      continue;
    }
    double dir = R->dir;
    if (in->braking && isnan(R->t_brake) && dir * (R->x - in->brake_x) >= 0.0)
      R->t_brake1 = t0; /* passes brake_x: brakes from this step on */
    if (isnan(R->t_brake1)) {
      R->x1 = bd_vbi_vehicle_x1(R, h);
      R->v1 = R->v;
      continue;
    }
    /* deceleration d(t) = ratio g min(1, (t - tb)/rise): integrate exactly
     * over [t0, t0 + h] in at most two linear pieces */
    double dmax = in->brake_ratio * BD_STANDARD_GRAVITY, tb = R->t_brake1;
    double rise = in->brake_rise_time > 0.0 ? in->brake_rise_time : 0.0;
    double te = tb + rise, v = R->v, x = R->x, t = t0;
    double cut[2] = {fmin(fmax(te, t0), t0 + h), t0 + h};
    for (int s = 0; s < 2; s++) {
      double dtp = cut[s] - t;
      if (dtp <= 0.0) continue;
      double d0 = rise > 0.0 ? dmax * fmin(1.0, (t - tb) / rise) : dmax;
      double dd = (t < te && rise > 0.0) ? dmax / rise : 0.0; /* d' */
      double vn = v - d0 * dtp - 0.5 * dd * dtp * dtp;
      x += dir * (v * dtp - 0.5 * d0 * dtp * dtp - dd * dtp * dtp * dtp / 6.0);
      v = vn;
      t = cut[s];
    }
    if (v <= w->p->stop_speed) {
      v = 0.0;
      R->stopped1 = 1;
    }
    R->x1 = x;
    R->v1 = v;
  }
}

double bd_vbi_braking_force(const ws_t *w, const vrun_t *R, double t) {
  const bd_vbi_vehicle *in = R->in;
  if (isnan(R->t_brake1)) return 0.0;
  double s = in->brake_rise_time > 0.0 ? fmin(1.0, (t - R->t_brake1) / in->brake_rise_time) : 1.0;
  (void)w;
  return fmax(s, 0.0) * in->brake_ratio * R->mass * BD_STANDARD_GRAVITY;
}

/* Contact positions at the trial time and the modal values there. */
void bd_vbi_contacts_trial(ws_t *w) {
  for (size_t l = 0; l < w->n_live; l++) { /* a detached vehicle's stay, off the bridge */
    size_t c = w->live[l];
    contact_t *C = &w->con[c];
    C->x1 = bd_vbi_contact_x1(w, C);
    bd_road_eval(w->road, C->x1, &C->r1, &C->s1);
    double *ph = w->phi + c * w->nm, *dph = w->dphi + c * w->nm;
    if (w->nm && on_bridge(w, C->x1)) {
      bd_vbi_contact_modes(w, C, C->x1, ph, dph);
      w->phz[c] = 0;
    } else if (!w->phz[c]) {
      for (size_t i = 0; i < w->nm; i++) ph[i] = dph[i] = 0.0;
      w->phz[c] = 1;
    }
  }
}

int bd_vbi_any_contact_on_bridge(const ws_t *w) {
  for (size_t c = 0; c < w->ncont; c++)
    if (on_bridge(w, w->con[c].x1)) return 1;
  return 0;
}

int bd_vbi_kink_contact(const ws_t *w, size_t c) {
  const contact_t *C = &w->con[c];
  size_t n = 0;
  bd_road_kinks(w->road, &n);
  return n > 0 && C->dof != NONE && C->rigid && w->Mv[C->dof - w->nm] <= 0.0;
}

int bd_vbi_kink_pending(const ws_t *w, size_t c, double done, double *xk) {
  const contact_t *C = &w->con[c];
  const double dir = w->veh[C->veh].dir;
  double ref = C->x - dir * 1e-9 * (1.0 + fabs(C->x)); /* rounding behind it */
  if (dir * (done - ref) > 0.0) ref = done;
  return bd_road_next_kink(w->road, ref, dir > 0.0 ? 1 : -1, xk);
}

double bd_vbi_kink_time(ws_t *w, size_t c, double t, double xk) {
  const contact_t *C = &w->con[c];
  vrun_t *R = &w->veh[C->veh];
  const double d = R->dir * (xk - C->x);
  if (d <= 0.0) return 0.0;
  if (R->stopped || !(R->v > 0.0)) return HUGE_VAL;
  double h = d / R->v;
  if (!R->in->braking) return h;
  /* braking: Newton on the travelled distance, the trial kinematics as the
   * step will take them (their trial fields are rewritten by the step) */
  for (int it = 0; it < 20; it++) {
    bd_vbi_kinematics_trial(w, t, h);
    if (R->stopped1 || !(R->v1 > 0.0)) return HUGE_VAL;
    double f = R->dir * (R->x1 - R->x) - d;
    if (fabs(f) <= 1e-12 * (1.0 + d)) return h;
    h -= f / R->v1;
    if (!(h > 0.0)) return HUGE_VAL;
  }
  return h;
}