/* vbi_kinematics.h - private to the VBI step (vbi_step.c, vbi_kinematics.c):
 * the vehicles' motion and the contact positions over a trial step (and the
 * lean step, vbi_lean.c).  The
 * workspace (ws_t, vbi_internal.h) is owned by the caller; these functions
 * write its trial fields (vrun_t x1, v1, t_brake1, stopped1; contact_t x1,
 * r1, s1; w->phi, w->dphi) and allocate nothing.
 */
#ifndef BD_CORE_VBI_KINEMATICS_H
#define BD_CORE_VBI_KINEMATICS_H

#include "vbi_internal.h"

/* Front-axle position of vehicle R after h [s] at constant speed, and the
 * trial position of contact C from its vehicle's [m] (one formula each for
 * the general and the lean step, vbi_lean.c). */
static inline double bd_vbi_vehicle_x1(const vrun_t *R, double h) {
  return R->x + R->dir * R->v * h;
}
static inline double bd_vbi_contact_x1(const ws_t *w, const contact_t *C) {
  const vrun_t *R = &w->veh[C->veh];
  return R->x1 - R->dir * R->in->vehicle.axle[C->axle].x;
}

/* Front-axle position x1 [m] and speed v1 [m/s] of every vehicle at t0 + h
 * [s] (trial), braking from the step that passes brake_x. */
void bd_vbi_kinematics_trial(ws_t *w, double t0, double h);

/* The braking force [N] of vehicle R at time t [s] on the trial state (0
 * when it does not brake). */
double bd_vbi_braking_force(const ws_t *w, const vrun_t *R, double t);

/* Contact positions at the trial time and the modal values there. */
void bd_vbi_contacts_trial(ws_t *w);

/* 1 when a contact is on the bridge at the trial position. */
int bd_vbi_any_contact_on_bridge(const ws_t *w);

/* ---- slope kinks of the road under rigid tyres (vbi.c's time loop) ----
 * A rigid tyre's massless axle follows the road: the trapezoidal rule turns
 * a jump J of its ground rate inside a step (a feature's slope kink, at
 * fraction theta of the step) into a velocity error (1 - 2 theta) J that
 * flips sign every step and never decays, and the suspension damper into a
 * force zigzag.  The step therefore ends on such a kink and the rates are
 * projected there (bd_vbi_kink_rates).  The kinks are the features' ones
 * (bd_road_kinks): the tabulated random or measured part has one at every
 * cell, too many to stop at, and is left to the rule as it is (its slope
 * jumps are small and of random sign). */

/* 1 when contact c stops the step at the road's feature kinks: a rigid tyre
 * under a massless axle on a road with kinks. */
int bd_vbi_kink_contact(const ws_t *w, size_t c);

/* The first kink [m] ahead of contact c (from its accepted position; one
 * within rounding behind it counts) beyond done [m], the last one treated:
 * 1 and *xk, or 0. */
int bd_vbi_kink_pending(const ws_t *w, size_t c, double done, double *xk);

/* Time [s] from the accepted state at t [s] until contact c is at xk [m]
 * (0 when it is there or past it; HUGE_VAL when its vehicle stops first or
 * does not move). */
double bd_vbi_kink_time(ws_t *w, size_t c, double t, double xk);

/* vbi_step.c: rigid tyre c (in contact, axle massless) at a kink of the road
 * at the accepted state: the axle's rates projected onto its constraint with
 * the slope [-] ahead of the kink (as at a landing), the suspension damper's
 * force change taken by the vehicle's massive DOFs (accelerations, the
 * joints held) and by the tyres to the bridge (accelerations, tyre forces
 * and their event functions).  Nothing where a stuck slider ties the axle to
 * its body. */
void bd_vbi_kink_rates(ws_t *w, size_t c, double slope);

#endif
