/* vbi_multirate.c - own clocks for the vehicles wholly off the loaded
 * bridge (bd_vbi_params.multirate).
 *
 * Why: while one vehicle of a convoy is on the bridge the common step is the
 * bridge step (the response sampling), several times shorter than the
 * vehicle step a single truck takes on its approach; the trucks still on
 * the approach and those that have left were advanced at it, so a 4-truck
 * convoy cost twice the steps of its per-vehicle share.  A vehicle wholly
 * off the bridge does not interact with it (no mode is loaded by it, it
 * moves no mode shape), so it can be advanced on its own.
 *
 * Method: each eligible vehicle (not braking) has a workspace of its own
 * (the vehicle alone, its bridge never loaded).  While the bridge is loaded
 * a vehicle that is approaching, more than two common steps plus two own
 * steps from its entry, is detached: its state moves to its own workspace
 * and the common step holds it (vbi_step.c, vbi_kinematics.c, vbi_exact.c
 * skip it).  It is advanced lazily: before the common step that would bring
 * its front axle within two common steps of the entry, its own clock runs
 * to the common time t in equal steps of at most the approach step (the
 * last one lands on t), with the same Newmark vehicle step and event
 * location as on the approach, and its state moves back: it rejoins at a
 * step end, off the bridge.  A vehicle that has left the bridge (every axle
 * past it) is detached and advanced by free_vibration_time on its own
 * clock, then no longer: as in a crossing of its own, which ends then.  Its
 * steps, contact losses (in time order) and slip changes go to the result.
 * The history callback sees every vehicle at every step only on the single
 * clock, so a run with one does not detach.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vbi_internal.h"

typedef struct {
  ws_t w;        /* the vehicle alone */
  double t;      /* its own clock [s] */
  int used;      /* eligible (w set up) */
  int left;      /* detached after leaving the bridge: advanced, then frozen */
  size_t f0, nf; /* its sliders in the common workspace */
  size_t nd;     /* its DOFs */
} own_t;

struct bd_vbi_multirate {
  own_t v[BD_VBI_MAX_VEHICLES];
  double h;          /* the own step [s] */
  bd_vbi_result out; /* what the own steps report, merged into the run's */
};

void bd_vbi_multirate_free(bd_vbi_multirate *mr) {
  if (!mr) return;
  for (size_t k = 0; k < BD_VBI_MAX_VEHICLES; k++) bd_vbi_ws_free(&mr->v[k].w);
  free(mr);
}

/* A rigid tyre lands with an impact (a constraint that starts to act, the
 * rates projected): how its bounces go depends on the step, measured 5 % on
 * a DAF of the rigid sprung masses of test_vbi_exact.c at the vehicle step,
 * so such a vehicle stays on the common clock, as a braking one (its speed
 * and stop belong to the common clock).  The steps ending on the road's
 * slope kinks under a rigid tyre (vbi.c) are therefore the common clock's
 * only. */
static int has_rigid_tyre(const bd_vehicle *v) {
  for (size_t j = 0; j < v->n_axles; j++)
    if (v->tyre[j].rigid) return 1;
  return 0;
}

bd_status bd_vbi_multirate_alloc(const ws_t *w, const bd_structure *br, const bd_road *road,
                                 const bd_vbi_vehicle *veh, int has_hist, double dt_app,
                                 bd_vbi_multirate **out, bd_error *err) {
  const bd_vbi_params *p = w->p;
  *out = NULL;
  if (!p->multirate || w->nveh < 2 || has_hist || !has_bridge(w) ||
      p->integrator != BD_VBI_EXACT_MODAL || p->solver == BD_VBI_SOLVER_DENSE ||
      !(dt_app > 0.0))
    return BD_OK;
  bd_vbi_multirate *mr = calloc(1, sizeof *mr);
  if (!mr) return bd_error_set(err, BD_ERR_NOMEM, "bd_vbi_run", "out of memory (multirate)");
  mr->h = dt_app;
  bd_status st = BD_OK;
  size_t f = 0;
  for (size_t k = 0; k < w->nveh && st == BD_OK; k++) {
    own_t *o = &mr->v[k];
    o->f0 = f; /* setup_vehicle appends each vehicle's sliders in order */
    while (f < w->nfric && w->con[w->fr[f].c].veh == k) f++;
    o->nf = f - o->f0;
    o->nd = vehicle_dof_end(w, k) - w->veh[k].dof0;
    if (veh[k].braking || has_rigid_tyre(&veh[k].vehicle)) continue;
    st = bd_vbi_ws_setup(&o->w, br, road, &veh[k], 1, p, err);
    o->used = st == BD_OK;
  }
  if (st) {
    bd_vbi_multirate_free(mr);
    return st;
  }
  *out = mr;
  return BD_OK;
}

/* Vehicle k's state: from the common workspace w into its own (back = 0),
 * or back (the accepted state only: positions, DOFs, contact and slider
 * states).  Either side's factorisation is stale then. */
static void transfer(ws_t *w, own_t *o, size_t k, int back) {
  ws_t *s = &o->w, *dst = back ? w : s, *src = back ? s : w;
  vrun_t *R = &w->veh[k], *to = back ? R : &s->veh[0], *from = back ? &s->veh[0] : R;
  to->x = from->x, to->v = from->v, to->t_brake = from->t_brake, to->stopped = from->stopped;
  size_t d_dst = back ? R->dof0 : s->nm, d_src = back ? s->nm : R->dof0;
  memcpy(dst->u + d_dst, src->u + d_src, o->nd * sizeof(double));
  memcpy(dst->v + d_dst, src->v + d_src, o->nd * sizeof(double));
  memcpy(dst->a + d_dst, src->a + d_src, o->nd * sizeof(double));
  for (size_t j = 0; j < R->nc; j++) {
    contact_t *ct = &dst->con[back ? R->c0 + j : j];
    const contact_t *cf = &src->con[back ? j : R->c0 + j];
    ct->contact = cf->contact, ct->x = cf->x, ct->F = cf->F, ct->D = cf->D, ct->r = cf->r;
    ct->g0 = cf->g0;
  }
  for (size_t j = 0; j < o->nf; j++) {
    friction_t *ft = &dst->fr[back ? o->f0 + j : j];
    const friction_t *ff = &src->fr[back ? j : o->f0 + j];
    ft->state = ff->state, ft->lock = ff->lock, ft->force = ff->force, ft->g0 = ff->g0;
    ft->t_prev = ff->t_prev, ft->d_prev = ff->d_prev;
  }
  w->factor_valid = 0;
  s->factor_valid = 0;
}

/* Contact-loss event ev into out's list in time order (the list keeps the
 * first BD_VBI_MAX_EVENTS); out->n_contact_loss counts it. */
void bd_vbi_event_add(bd_vbi_result *out, const bd_vbi_event *ev) {
  size_t n = out->n_contact_loss < BD_VBI_MAX_EVENTS ? out->n_contact_loss : BD_VBI_MAX_EVENTS;
  size_t p = n;
  while (p > 0 && out->contact_loss[p - 1].t > ev->t) p--;
  out->n_contact_loss++;
  if (p >= BD_VBI_MAX_EVENTS) return;
  size_t last = n < BD_VBI_MAX_EVENTS ? n : BD_VBI_MAX_EVENTS - 1;
  memmove(out->contact_loss + p + 1, out->contact_loss + p, (last - p) * sizeof *ev);
  out->contact_loss[p] = *ev;
}

/* What vehicle k's own steps reported (r) into the run's result. */
static void merge(const bd_vbi_result *r, size_t k, bd_vbi_result *out) {
  out->steps += r->steps;
  out->event_cuts += r->event_cuts;
  out->n_slip_changes += r->n_slip_changes;
  out->n_chatter += r->n_chatter;
  out->min_speed = fmin(out->min_speed, r->min_speed);
  size_t listed = r->n_contact_loss < BD_VBI_MAX_EVENTS ? r->n_contact_loss : BD_VBI_MAX_EVENTS;
  for (size_t i = 0; i < listed; i++) {
    bd_vbi_event ev = r->contact_loss[i];
    ev.vehicle = k;
    bd_vbi_event_add(out, &ev);
  }
  out->n_contact_loss += r->n_contact_loss - listed;
}

/* Vehicle k on its own clock to t1: equal steps of at most the own step,
 * the last one ending on t1 (an event cut leaves a remainder, stepped the
 * same way). */
static bd_status advance(bd_vbi_multirate *mr, size_t k, double t1, bd_vbi_result *out,
                         bd_error *err) {
  own_t *o = &mr->v[k];
  bd_vbi_result *r = &mr->out;
  memset(r, 0, sizeof *r);
  r->min_speed = HUGE_VAL;
  bd_vbi_sink sink = {NULL, NULL, NULL, r, 0, NULL};
  bd_status st = BD_OK;
  while (st == BD_OK && t1 - o->t > 1e-9 * mr->h) {
    double rest = t1 - o->t, n = ceil(rest / mr->h * (1.0 - 1e-12));
    double h = rest / n; /* one h for all but the last: the factorisation is reused */
    for (; n > 1.5 && st == BD_OK; n -= 1.0) st = bd_vbi_step_advance(&o->w, &o->t, h, r, &sink, err);
    if (st == BD_OK) st = bd_vbi_step_advance(&o->w, &o->t, t1 - o->t, r, &sink, err);
  }
  o->t = t1; /* to rounding */
  merge(r, k, out);
  return st;
}

bd_status bd_vbi_multirate_schedule(ws_t *w, double t, double h, bd_vbi_result *out,
                                    bd_error *err) {
  bd_vbi_multirate *mr = w->mr;
  if (w->bk_n != w->nveh) return BD_OK; /* not factorised per vehicle (yet) */
  int moved = 0;
  for (size_t k = 0; k < w->nveh; k++) {
    own_t *o = &mr->v[k];
    vrun_t *R = &w->veh[k];
    if (!o->used || (R->detached && o->left)) continue;
    bd_status st = BD_OK;
    if (R->detached) { /* approaching: rejoin while two steps from the entry */
      double d = bd_vbi_entry_distance(&o->w, 0) - o->w.veh[0].v * (t + 2.0 * h - o->t);
      if (d > 0.0) continue;
      st = advance(mr, k, t, out, err);
      transfer(w, o, k, 1);
      R->detached = 0;
      moved = 1;
    } else if (bd_vbi_vehicle_done(w, k)) {
      transfer(w, o, k, 0);
      R->detached = o->left = moved = 1;
      o->t = t;
      st = advance(mr, k, t + w->p->free_vibration_time, out, err);
    } else if (bd_vbi_entry_distance(w, k) > R->v * (2.0 * h + 2.0 * mr->h)) {
      transfer(w, o, k, 0);
      R->detached = moved = 1;
      o->t = t;
    }
    if (st) return st;
  }
  if (moved) bd_vbi_live_update(w);
  return BD_OK;
}

void bd_vbi_live_update(ws_t *w) {
  w->n_live = w->n_live_fr = 0;
  for (size_t c = 0; c < w->ncont; c++)
    if (!w->veh[w->con[c].veh].detached) w->live[w->n_live++] = c;
  for (size_t f = 0; f < w->nfric; f++)
    if (!w->veh[w->con[w->fr[f].c].veh].detached) w->live_fr[w->n_live_fr++] = f;
}
