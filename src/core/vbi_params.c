/* vbi_params.c - the VBI solver's closed forms (bump, initial bounce), its
 * parameter defaults and the vehicle DOF numbering (vbi.h).  Split from
 * vbi.c (one crossing), which uses them.
 * Ref: [HumarKashif1993] eq. (10) (approach bump), (11)-(12) (initial bounce).
 */
#include <math.h>
#include <string.h>

#include "vbi_internal.h"

/* ------------------------------------------------------------------ */
/* closed forms                                                        */

double bd_vbi_bump_beta(double speed, double f_v, double H) {
  return speed / (2.0 * f_v * H);
}

double bd_vbi_bump_amplitude(double beta) {
  if (!(beta > 0.0)) return 0.0;
  if (fabs(beta - 1.0) < 1e-6) return PI / 2.0; /* limit of the 0/0 form */
  return fabs(2.0 * beta * cos(PI / (2.0 * beta)) / (1.0 - beta * beta));
}

double bd_vbi_bounce_av(double p, double f_v) {
  double w = 2.0 * PI * f_v;
  return p * w * w / BD_STANDARD_GRAVITY;
}

double bd_vbi_bounce_p(double av, double f_v) {
  double w = 2.0 * PI * f_v;
  return av * BD_STANDARD_GRAVITY / (w * w);
}

/* ------------------------------------------------------------------ */
/* parameters                                                          */

bd_vbi_vehicle bd_vbi_vehicle_default(const bd_vehicle *v) {
  bd_vbi_vehicle x;
  memset(&x, 0, sizeof x);
  if (v) x.vehicle = *v;
  x.start_x = NAN;
  x.speed = 20.0;
  x.direction = 1;
  x.brake_ratio = 0.6;
  x.brake_rise_time = 0.5;
  return x;
}

bd_vbi_params bd_vbi_params_default(void) {
  bd_vbi_params p;
  memset(&p, 0, sizeof p);
  p.integrator = BD_VBI_EXACT_MODAL;
  p.steps_per_crossing = 500;
  p.bridge_mode_fraction = 0.1;
  p.response_mode_fraction = 0.05;
  p.vehicle_mode_fraction = 0.05;
  p.road_resolution = 0.1;
  p.approach_length = 100.0;
  p.stop_speed = 0.015;
  p.event_tolerance = 1e-6;
  p.max_event_iterations = 50;
  p.solver = BD_VBI_SOLVER_SCHUR;
  p.approach_exact = 0;
  p.multirate = 1;
  return p;
}

size_t bd_vbi_dof_body(const bd_vehicle *v, size_t b) {
  size_t k = 0;
  for (size_t i = 0; i < b && i < v->n_bodies; i++) k += 1 + (size_t)bd_vehicle_body_has_pitch(v, i);
  return k;
}

size_t bd_vbi_dof_axle(const bd_vehicle *v, size_t j) {
  return bd_vbi_dof_body(v, v->n_bodies) + j;
}
