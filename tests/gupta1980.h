/* tests/gupta1980.h - fixtures of the [GuptaTraillNash1980] example shared
 * by the tests: the HS20-44 friction vehicle, the entry ramp road,
 * model B and model C.  Header-only
 * (static inline), each test program includes what it uses.
 */
#ifndef BD_TEST_GUPTA1980_H
#define BD_TEST_GUPTA1980_H

#include <stdio.h>
#include <stdlib.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/road.h"
#include "bridgedyn/vbi.h"
#include "bridgedyn/vehicle.h"

/* The HS20-44 friction vehicle (the paper's numbers; rules/vehicles/
 * hs20-44-gupta1980.json is the same with massless axles), axles of
 * axle_mass [kg]; loads from equilibrium (the paper's 1.42336e5 N within 5e-5). */
static inline bd_vehicle gupta_hs20(double axle_mass) {
  bd_vehicle v = bd_vehicle_empty();
  v.n_bodies = 1;
  v.n_axles = 2;
  v.body[0] = (bd_vehicle_body){2.903e4, 5.22e4, 0.5 * 4.267, 1.829, 0.0};
  for (size_t j = 0; j < 2; j++) {
    v.axle[j].x = j ? 4.267 : 0.0;
    v.axle[j].mass = axle_mass;
    v.suspension[j] = (bd_vehicle_suspension){3.939e6, 0.0, 2.135e4};
    v.tyre[j] = (bd_vehicle_tyre){7.003e6, 0.0, 0};
  }
  return v;
}

/* A 45-degree ramp of height g_star [m] whose top is the entry of a bridge of
 * length L [m], 30 m of road either side, no tyre patch, 5 mm sampling (the
 * ramp resolved); exits on failure. */
static inline bd_road *gupta_ramp_road(double g_star, double L) {
  bd_road_params rp = bd_road_params_default();
  rp.approach_length = 30.0;
  rp.bridge_length = L;
  rp.exit_length = 30.0;
  rp.tyre_patch = 0.0;
  rp.dx = 0.005;
  bd_road_feature f = bd_road_feature_ramp45(0.0, g_star);
  rp.features = &f;
  rp.n_features = 1;
  bd_road *road = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_road_build(&rp, 0, &road, &err)) {
    printf("FAIL: road: %s: %s\n", err.where, err.message);
    exit(1);
  }
  return road;
}

/* The HS20-44 friction vehicle (massless axles) at speed [m/s] from 10 m
 * before the bridge, braking (brake = 1) from a quarter of the span with
 * the rise time 0.225 s. */
static inline bd_vbi_vehicle gupta_vbi_hs20(double speed, int brake) {
  bd_vbi_vehicle v = bd_vbi_vehicle_default(NULL);
  v.vehicle = gupta_hs20(0.0);
  v.speed = speed;
  v.start_x = -10.0;
  v.braking = brake;
  v.brake_x = 0.25 * 18.288;
  v.brake_rise_time = 0.225;
  return v;
}

/* Model B: the beam of model A with torsional freedom, 9.144 m wide. */
static inline bd_bridge gupta_model_b(void) {
  bd_bridge b = bd_bridge_simple(18.288, 1.942e9, 6037.0, 0.02);
  b.type = BD_DECK_BEAM_TORSION;
  b.width = 9.144;
  b.GJ[0] = 1.353e9;
  b.polar_inertia[0] = 4.144e4;
  return b;
}

/* Model C: the orthotropic plate 18.288 x 9.144 m (Dx, Dy, D1 = 0, Dxy,
 * mass per area), Dy and Dxy times `stiff` (1: the paper's); its bending
 * beam is EI = Dx b, m = rho b (model A of the plate). */
static inline bd_bridge gupta_model_c(double stiff) {
  bd_bridge b = bd_bridge_simple(18.288, 2.2095e8 * 9.144, 660.21 * 9.144, 0.02);
  b.type = BD_DECK_PLATE;
  b.width = 9.144;
  b.plate = (bd_plate_props){2.2095e8, 1.242e7 * stiff, 0.0, 2.6193e7 * stiff, 660.21};
  return b;
}

#endif
