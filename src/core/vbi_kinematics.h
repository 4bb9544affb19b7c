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

#endif
