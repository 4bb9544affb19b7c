/* vbi_lean.c - the lean step: one event-free step in the common case (the
 * exact modal integrator, every tyre elastic and on the road, no friction
 * slider, no braking, no vehicle on its own clock, the vehicle block
 * factorised for this step length), on the road before the bridge and on the
 * loaded bridge.
 *
 * Why a second path: the general step (vbi_step.c) dispatches every contact
 * on states that cannot occur here (a constant force, a rigid tyre, a tyre in
 * the air, a slider, a detached vehicle) in each of its passes: kinematics,
 * contact positions, right-hand side, trial forces, the event scan and the
 * acceptance.  Off the bridge (about two thirds of the steps of a crossing:
 * 100 m of road before a 15 m span) the arithmetic is small (one product with
 * each vehicle block's inverse, the tyre terms), so that bookkeeping
 * dominated; there the contacts are visited twice (trial with the
 * right-hand side, forces).  On the bridge the step keeps the general
 * contacts and the exact solve (vbi_exact.c) and drops the event machinery
 * (about 3 % of a crossing's time).  In both the operations are the general
 * step's, in the same order on the same state, so the state after the step
 * is bit for bit the one bd_vbi_step_advance leaves.  Whatever this step
 * cannot take (a tyre in tension at the trial end: an event to locate; a
 * contact on the bridge before it is loaded) returns 0 before the state is
 * touched (only trial values are written, which the general step writes
 * anew), and bd_vbi_step_advance takes the step.  tests/test_vbi_lean.c
 * compares the two paths on every state the step writes.
 */
#include <math.h>
#include <string.h>

#include "bridgedyn/road.h"
#include "vbi_internal.h"
#include "vbi_kinematics.h"

int bd_vbi_lean_applies(const ws_t *w) {
  if (w->p->integrator != BD_VBI_EXACT_MODAL || w->nfric > 0 || w->nv == 0) return 0;
  for (size_t c = 0; c < w->ncont; c++)
    if (w->con[c].dof == NONE || w->con[c].rigid) return 0;
  for (size_t k = 0; k < w->nveh; k++)
    if (w->veh[k].in->braking) return 0;
  return 1;
}

/* The trial end of every vehicle at constant speed (bd_vbi_kinematics_trial
 * without braking); 0 when one is stopped or on its own clock. */
static int lean_kinematics(ws_t *w, double h) {
  for (size_t k = 0; k < w->nveh; k++) {
    vrun_t *R = &w->veh[k];
    if (R->stopped || R->detached) return 0;
    R->t_brake1 = R->t_brake;
    R->stopped1 = R->stopped;
    R->x1 = bd_vbi_vehicle_x1(R, h);
    R->v1 = R->v;
  }
  return 1;
}

/* The contacts at the trial end and their right-hand side terms (after the
 * vehicles' in w->bd, as bd_vbi_assemble_rhs adds them); 0 when a contact is
 * on the bridge, in the air or has modal rows to clear. */
static int lean_contacts(ws_t *w, const double *y) {
  for (size_t c = 0; c < w->ncont; c++) {
    contact_t *C = &w->con[c];
    if (!C->contact || !w->phz[c]) return 0;
    C->x1 = bd_vbi_contact_x1(w, C);
    if (w->nm && on_bridge(w, C->x1)) return 0;
    bd_road_eval(w->road, C->x1, &C->r1, &C->s1);
    w->bd[C->dof - w->nm] += tyre_rhs(C, contact_speed(w, C), y[C->dof]);
  }
  return 1;
}

/* The vehicle block's solution into u1 and its Newmark rates (the
 * multipliers of the joints into lam); 0 on a non-finite state (the general
 * step reports it). */
static int lean_solve(ws_t *w, double h) {
  bd_vbi_vehicle_solve(w, w->bd, w->ex_y);
  for (size_t r = 0; r < w->ncon; r++) w->lam[r] = w->ex_y[w->nv + r];
  memcpy(w->u1 + w->nm, w->ex_y, w->nv * sizeof(double)); /* no vehicle held */
  return !bd_vbi_newmark_rates(w, h, w->nm, w->n);
}

/* The trial forces (the event functions of tyres in contact); 0 when one is
 * negative: the general step locates that event.  lean_bridge_forces with
 * the bridge terms dropped (off the bridge they are zero): one function for
 * both, through bd_vbi_trial_dots, ran the sweep of bench_vbi several per cent
 * slower (24 December), so the road's step keeps its own pass. */
static int lean_forces(ws_t *w) {
  for (size_t c = 0; c < w->ncont; c++) {
    contact_t *C = &w->con[c];
    double vc = contact_speed(w, C), du = 0.0; /* no bridge slope term off the bridge */
    double D = w->u1[C->dof] + C->r1;
    C->D1 = D;
    C->F1 = tyre_force(C, D, w->v1[C->dof] + du + vc * C->s1);
    C->g1 = C->F1;
    if (C->g1 < 0.0) return 0;
  }
  return 1;
}

/* The bridge step's trial forces: as lean_forces, with the bridge's motion
 * under each contact (bd_vbi_trial_dots: its rows are zero off the span). */
static int lean_bridge_forces(ws_t *w) {
  for (size_t c = 0; c < w->ncont; c++) {
    contact_t *C = &w->con[c];
    double vc = contact_speed(w, C), bu, bv, du;
    bd_vbi_trial_dots(w, c, vc, &bu, &bv, &du);
    double D = bu + C->r1;
    C->D1 = D;
    C->F1 = tyre_force(C, D, bv + du + vc * C->s1);
    C->g1 = C->F1;
    if (C->g1 < 0.0) return 0;
  }
  return 1;
}

/* The trial of a step on the loaded bridge: the general step's contacts
 * and exact solve, without its event and state dispatch; 0 when a tyre is in
 * the air or the solve fails (the general step reports it). */
static int lean_bridge(ws_t *w, double t, double h) {
  for (size_t c = 0; c < w->ncont; c++)
    if (!w->con[c].contact) return 0;
  bd_vbi_contacts_trial(w);
  bd_error err; /* a failure is the general step's to report */
  bd_error_init(&err);
  return bd_vbi_exact_solve(w, t + h, h, &err) == BD_OK && lean_bridge_forces(w);
}

/* The trial of a step off the bridge (see the file comment). */
static int lean_road(ws_t *w, double h) {
  if (w->app) return 0; /* the exact propagator's steps: the general step */
  nm_coef k = bd_vbi_newmark(w, h);
  memset(w->bd, 0, w->nloc * sizeof(double));
  bd_vbi_rhs_vehicles(w, k, w->tmp);
  return lean_contacts(w, w->tmp) && lean_solve(w, h) && lean_forces(w);
}

int bd_vbi_lean_step(ws_t *w, double *t, double h, bd_vbi_result *out, bd_vbi_sink *sink) {
  /* the general step's preconditions of one event-free sub-step of h */
  if (!w->factor_valid || w->factor_h != h || w->n_live != w->ncont ||
      !(h > w->p->event_tolerance * h))
    return 0;
  w->h_trial = h;
  w->t_trial0 = *t;
  if (!lean_kinematics(w, h)) return 0;
  if (!(w->active ? lean_bridge(w, *t, h) : lean_road(w, h))) return 0;
  for (size_t c = 0; c < w->ncont; c++) w->con[c].locked = 0; /* as a step starts */
  bd_vbi_accept(w);
  *t += h;
  out->steps++;
  w->n_lean++;
  bd_vbi_sink_accept(w, sink, *t);
  return 1;
}
