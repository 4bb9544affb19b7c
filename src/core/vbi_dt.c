/* vbi_dt.c - the time steps of a crossing (vbi.c): the vehicles' start
 * positions, the vehicle rule (the highest vehicle frequency, the road's
 * resolution, the initial bounce's phase drift) and the step of the run
 * (the vehicle rule, the sampling of the crossing, the bridge's modes).
 * Split from vbi.c, which runs the crossing with them.
 * Ref: [GuptaTraillNash1980] (h/T of the highest mode for Newmark).
 */
#include <math.h>

#include "bridgedyn/vehicle.h"
#include "vbi_internal.h"

/* The front axle's start position [m] of each vehicle into x0[n]: start_x,
 * else headway behind the vehicle before, else the approach's start (its
 * length before the entry end; the entry end itself on rigid ground). */
void bd_vbi_start_positions(const bd_vbi_vehicle *veh, size_t n, const bd_vbi_params *p,
                            int with_road, double L, double *x0) {
  for (size_t k = 0; k < n; k++) {
    int dir = veh[k].direction;
    x0[k] = veh[k].start_x;
    if (isnan(x0[k]) && k > 0 && veh[k].headway > 0.0) {
      x0[k] = x0[k - 1] - dir * veh[k].headway;
    } else if (isnan(x0[k])) {
      x0[k] = with_road ? -p->approach_length : 0.0;
      if (dir < 0) x0[k] = L + (with_road ? p->approach_length : 0.0);
    }
  }
}

/* The accumulated phase error [rad] of an initial bounce that the step
 * allows.  The trapezoidal rule lengthens a period by (w h)^2 / 12, so a
 * bounce at w drifts by w t (w h)^2 / 12 over a run of t: h <= sqrt(12 eps /
 * (t w^3)).  At the vehicle step (0.05 of its period) the 30 m approach of
 * humar1993-bump without its bump drifted 0.15 rad and its moment DAF was
 * 0.96 % low; 0.01 rad leaves 0.06 %. */
#define BD_VBI_BOUNCE_PHASE 0.01

/* The step [s] that holds every initial bounce within BD_VBI_BOUNCE_PHASE
 * until its vehicle has left the bridge (HUGE_VAL: no initial bounce).  Only
 * these runs take it: a bounce not prescribed is excited by the road and the
 * bridge, whose own rules resolve it. */
static double bounce_rule(const bd_vbi_bridge *br, const bd_vbi_vehicle *veh, size_t n,
                          const bd_vbi_params *p, int with_road) {
  double dt = HUGE_VAL, L, x0[BD_VBI_MAX_VEHICLES];
  bd_vbi_bridge_info(br, &L, NULL, NULL, NULL);
  bd_vbi_start_positions(veh, n, p, with_road, L, x0);
  for (size_t k = 0; k < n; k++) {
    double w = bd_vehicle_bounce_omega(&veh[k].vehicle, 0), S = bd_vehicle_length(&veh[k].vehicle);
    double dist = bd_vbi_exit_distance(veh[k].direction, x0[k], S, L);
    if (veh[k].initial_bounce == 0.0 || !(w > 0.0) || !(dist > 0.0)) continue;
    dt = fmin(dt, sqrt(12.0 * BD_VBI_BOUNCE_PHASE / (dist / veh[k].speed * w * w * w)));
  }
  return dt;
}

double bd_vbi_vehicle_rule(const bd_vbi_bridge *br, const bd_vbi_vehicle *veh, size_t n,
                           const bd_vbi_params *p, int with_road) {
  double dt = bounce_rule(br, veh, n, p, with_road);
  for (size_t k = 0; k < n; k++) {
    double w = bd_vehicle_max_omega(&veh[k].vehicle);
    for (size_t b = 0; bd_vbi_vehicle_rolls(br, &veh[k]) && b < veh[k].vehicle.n_bodies; b++)
      w = fmax(w, bd_vehicle_roll_omega(&veh[k].vehicle, b, veh[k].track));
    if (w > 0.0 && p->vehicle_mode_fraction > 0.0)
      dt = fmin(dt, p->vehicle_mode_fraction * 2.0 * PI / w);
    if (with_road && p->road_resolution > 0.0 && veh[k].speed > 0.0)
      dt = fmin(dt, p->road_resolution / veh[k].speed);
  }
  return dt;
}

double bd_vbi_time_step(const bd_vbi_bridge *br, const bd_vbi_vehicle *veh, size_t n,
                        const bd_vbi_params *p, int with_road) {
  if (p->dt > 0.0) return p->dt;
  double dt = bd_vbi_vehicle_rule(br, veh, n, p, with_road);
  double L, w_first, w_last;
  size_t nm;
  bd_vbi_bridge_info(br, &L, &nm, &w_first, &w_last);
  if (br->beam || br->deck) {
    double vmax = 0.0;
    for (size_t k = 0; k < n; k++) vmax = fmax(vmax, veh[k].speed);
    if (p->steps_per_crossing > 0 && vmax > 0.0)
      dt = fmin(dt, L / vmax / (double)p->steps_per_crossing);
    if (p->integrator == BD_VBI_NEWMARK && nm > 0 && p->bridge_mode_fraction > 0.0)
      dt = fmin(dt, p->bridge_mode_fraction * 2.0 * PI / w_last);
    if (p->integrator == BD_VBI_EXACT_MODAL && nm > 0 && p->response_mode_fraction > 0.0)
      dt = fmin(dt, p->response_mode_fraction * 2.0 * PI / w_first);
  }
  if (!isfinite(dt)) dt = 1e-3; /* nothing limits it: a documented fallback */
  return dt;
}
