/* test_vbi_chatter.c - the interaction solver stops a crossing whose wheels
 * leave the road at almost every step (BD_VBI_MAX_LOSSES_PER_CONTACT, vbi.h).
 *
 * A two-axle truck with rigid tyres under axles of 600 and 1000 kg on a class
 * B road follows every kink of the profile: the CLI refuses such a vehicle at input
 * (tests/cli/rigid-tyres-rough-road.case), the C API runs it, and before the
 * guard a crossing like this ran for minutes into millions of contact losses
 * (examples/general-vehicle.json with rigid tyres: 4.3e6 per crossing, a
 * moment DAF of 3.2e6).  Expected: BD_ERR_NUMERIC within the first metres of
 * the approach, the message naming the losses and the rigid tyres.  The same
 * truck with its elastic tyres (the example's) crosses with at most a handful
 * of losses: the guard does not touch a real crossing.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "bridgedyn/road.h"
#include "bridgedyn/vbi.h"
#include "bridgedyn/vehicle.h"
#include "vbi_fixture.h"

static bd_road *class_b(void) {
  bd_road_params rp = bd_road_params_default();
  rp.bridge_length = 20.0;
  rp.exit_length = 20.0;
  rp.approach_length = 50.0;
  rp.iso_class = 'B';
  rp.seed = 11;
  bd_road *road = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_road_build(&rp, 0, &road, &err) != BD_OK) printf("FAIL: road: %s\n", err.message);
  return road;
}

/* examples/general-vehicle.json's two-axle truck (16.4 t body with pitch,
 * axles of 600 and 1000 kg), its tyres rigid (rigid) or as given. */
static bd_vehicle truck(int rigid) {
  bd_vehicle v = bd_vehicle_empty();
  v.n_bodies = 1;
  v.n_axles = 2;
  v.body[0].mass = 16400.0;
  v.body[0].pitch_inertia = 6.0e4;
  v.body[0].x_cg = 3.2;
  v.body[0].h_cg = 1.4;
  const double x[2] = {0.0, 5.0}, m[2] = {600.0, 1000.0}, ks[2] = {300e3, 700e3},
               cs[2] = {8e3, 12e3}, kt[2] = {1750e3, 3500e3}, ct[2] = {3e3, 6e3};
  for (size_t j = 0; j < 2; j++) {
    v.axle[j].x = x[j];
    v.axle[j].mass = m[j];
    v.axle[j].body = 0;
    v.suspension[j].stiffness = ks[j];
    v.suspension[j].damping = cs[j];
    v.tyre[j].rigid = rigid;
    v.tyre[j].stiffness = rigid ? 0.0 : kt[j];
    v.tyre[j].damping = rigid ? 0.0 : ct[j];
  }
  return v;
}

/* One crossing at 60 km/h, 50 m of approach; the status, *res and *err. */
static bd_status crossing(const bridge_t *b, const bd_road *road, int rigid, bd_vbi_result *res,
                          bd_error *err) {
  bd_vehicle tr = truck(rigid);
  bd_error_init(err);
  bd_vbi_vehicle v = bd_vbi_vehicle_default(&tr);
  v.speed = 60.0 / 3.6;
  v.start_x = -50.0;
  bd_vbi_params p = bd_vbi_params_default();
  return bd_vbi_run(b->m, b->r, road, &v, 1, &p, NULL, NULL, res, err);
}

int main(void) {
  gsl_set_error_handler_off();
  /* the example's 20 m slab: 15 m x 1.0 m, 35 GPa, 2500 kg/m^3: f1 = pi / (2 L^2) sqrt(EI / m) */
  double EI = 35e9 * 15.0 / 12.0, mass = 2500.0 * 15.0;
  bridge_t b = make_bridge(20.0, mass, PI / (2.0 * 400.0) * sqrt(EI / mass), 0.03, 4);
  bd_road *road = class_b();
  bd_vbi_result res;
  bd_error err;

  bd_status st = crossing(&b, road, 1, &res, &err);
  bd_test_int(st, BD_ERR_NUMERIC, "rigid tyres under 600 and 1000 kg on a class B road: stopped");
  bd_test_contains(err.message, "contact losses of 2 wheel(s)", "the message counts the losses");
  bd_test_contains(err.message, "give the tyres their stiffness", "and names the rigid tyre");
  bd_test_contains(err.where, "$.vehicle", "at the vehicle");
  printf("  %s (%zu losses in the result)\n", err.message, res.n_contact_loss);

  st = crossing(&b, road, 0, &res, &err);
  bd_test_int(st, BD_OK, "the same truck with its elastic tyres crosses (%s)", err.message);
  bd_test(res.n_contact_loss <= 10, "with %zu contact losses (a handful at most)",
          res.n_contact_loss);

  bd_road_free(road);
  free_bridge(&b);
  return bd_test_summary();
}
