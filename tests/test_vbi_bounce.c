/* test_vbi_bounce.c - the step rule of a prescribed initial bounce (vbi.c
 * bounce_rule): the trapezoidal rule lengthens the bounce's period by
 * (w h)^2 / 12, so its phase drifts over the run; the step holds the drift
 * until the vehicle has left the bridge within 0.01 rad.
 *
 * The case is examples/humar1993-bump.json ([HumarKashif1993] Table 1
 * bridge, the sprung mass W_v = 120 kip, f_v = 2.75 Hz, 2.2 % damping,
 * initial bounce A_v = -0.15 from 30 m before the bridge) without its bump
 * (a smooth road).  Before, its approach took the vehicle step (0.05 of the
 * bounce period, 18 ms), the bounce drifted 0.15 rad over the approach, and
 * the moment DAF was 1.03396 against 1.04398 at small steps (-0.96 %; the
 * dt/2 check flagged 0.97 %).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bridgedyn/input.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/response.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/vbi.h"
#include "harness.h"

static void test_bounce_phase(void) {
  bd_model md;
  bd_error err;
  bd_error_init(&err);
  bd_modes *modes = NULL;
  bd_response *resp = NULL;
  bd_status st = bd_input_load("examples/humar1993-bump.json", &md, &err);
  bd_modes_params mp = bd_sim_modes_params(&md);
  bd_response_params rp = bd_sim_response_params(&md);
  if (st == BD_OK) st = bd_modes_solve(&md.bridge, &mp, &modes, &err);
  if (st == BD_OK) st = bd_response_alloc(modes, &rp, NULL, 0, &resp, &err);
  bd_test_int(st, BD_OK, "load the example (%s %s)", err.where, err.message);
  if (st != BD_OK) return;
  bd_vbi_vehicle veh[BD_MAX_VEHICLES];
  size_t n = bd_sim_vehicles(&md, md.speeds.v[0], veh);
  bd_vbi_params p = bd_sim_vbi_params(&md), fine = p;
  p.convergence_check = 1; /* the default step, and the dt/2 check */
  fine.convergence_check = 0;
  fine.dt = 1.25e-4; /* 1/17 of the default bridge step: 1.04398 (2e-6 from 0.25 ms) */
  bd_vbi_result r, rf;
  st = bd_vbi_run(modes, resp, NULL, veh, n, &fine, NULL, NULL, &rf, &err);
  if (st == BD_OK) st = bd_vbi_run(modes, resp, NULL, veh, n, &p, NULL, NULL, &r, &err);
  bd_test_int(st, BD_OK, "the crossings on a smooth road (%s)", err.message);
  if (st == BD_OK) {
    printf("  moment DAF: default %.6f (dt/2 %.6f, change %.3g), at %g s %.6f\n",
           r.daf.daf_moment, r.daf_half_dt, r.daf_change, fine.dt, rf.daf.daf_moment);
    /* 1e-3: what is left at 0.01 rad (0.06 % of the DAF, the 18 ms step's
     * 0.96 % scaled by the drift) and the bridge step's sampling (3e-4 in
     * tests/test_vbi_kink.c) */
    bd_test_abs(r.daf.daf_moment, rf.daf.daf_moment, 1e-3,
                "initial bounce on the approach: the default step's moment DAF within 1e-3 "
                "of the fine step's");
    bd_test(r.daf_change < 0.1 * BD_SIM_CONVERGENCE_LIMIT,
            "the dt/2 check: %.3g %% (under a tenth of the %.2g %% warning limit)",
            100.0 * r.daf_change, 100.0 * BD_SIM_CONVERGENCE_LIMIT);
    /* no prescribed bounce: the rule does not apply, the step is as before
     * (the crossing time / 500 on the bridge, no drift to bound) */
    veh[0].initial_bounce = 0.0;
    p.convergence_check = 0;
    bd_vbi_result r0;
    double dt_bounce = r.dt;
    if (bd_vbi_run(modes, resp, NULL, veh, n, &p, NULL, NULL, &r0, &err) == BD_OK)
      bd_test(r0.steps < r.steps, "without a bounce fewer steps (%zu) than with it (%zu, dt %g s)",
              r0.steps, r.steps, dt_bounce);
  }
  bd_response_free(resp);
  bd_modes_free(modes);
}

int main(void) {
  test_bounce_phase();
  return bd_test_summary();
}
