/* test_vbi_kink.c - a rigid tyre over a slope kink of the road (vbi.c,
 * vbi_kinematics.h): the step ends on the kink and the rates are projected
 * there with the slope ahead of it.
 *
 * The case is examples/humar1993-bump.json ([HumarKashif1993] Table 1
 * bridge, the sprung mass W_v = 120 kip, f_v = 2.75 Hz, 2.2 % damping,
 * initial bounce A_v = -0.15, a 25 mm x 3 m half-sine bump on the approach).
 * Its tyre is rigid: the contact point is a massless DOF held to the road.
 * Before, the trapezoidal rule carried the jump J = v h pi / l = 0.73 m/s of
 * the ground rate at each end of the bump as a velocity error (1 - 2 theta) J
 * flipping sign every step and never decaying (theta: where the kink fell in
 * its step); the suspension damper turned it into a contact force zigzag of
 * about +-30 kN, and the moment DAF depended on the parity of the steps
 * between the two kinks: 1.28607 at dt = 36 ms / 10, 1.28308 at 36 ms / 11,
 * 1.29292 at the default step (0.77 % above the converged 1.2830).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/input.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/response.h"
#include "bridgedyn/road.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/vbi.h"
#include "bridgedyn/vehicle.h"
#include "harness.h"

#define PI 3.14159265358979323846

typedef struct {
  bd_model md;
  bd_modes *modes;
  bd_response *resp;
  bd_road *road;
  bd_vbi_vehicle veh[BD_MAX_VEHICLES];
  size_t n_veh;
  bd_vbi_params p;
} case_t;

static int case_load(case_t *k, const char *path) {
  memset(k, 0, sizeof *k);
  bd_error err;
  bd_error_init(&err);
  bd_status st = bd_input_load(path, &k->md, &err);
  bd_modes_params mp = bd_sim_modes_params(&k->md);
  bd_response_params rp = bd_sim_response_params(&k->md);
  if (st == BD_OK) st = bd_modes_solve(&k->md.bridge, &mp, &k->modes, &err);
  if (st == BD_OK) st = bd_response_alloc(k->modes, &rp, NULL, 0, &k->resp, &err);
  if (st == BD_OK) st = bd_sim_road(&k->md, 0, &k->road, &err);
  bd_test_int(st, BD_OK, "load %s (%s %s)", path, err.where, err.message);
  if (st != BD_OK) return 0;
  k->n_veh = bd_sim_vehicles(&k->md, k->md.speeds.v[0], k->veh);
  k->p = bd_sim_vbi_params(&k->md);
  k->p.convergence_check = 0;
  return 1;
}

static void case_free(case_t *k) {
  bd_road_free(k->road);
  bd_response_free(k->resp);
  bd_modes_free(k->modes);
}

/* The moment DAF at step dt [s] (0: the rule's), NAN on failure. */
static double daf_at(case_t *k, double dt, bd_vbi_result *res) {
  bd_error err;
  bd_error_init(&err);
  bd_vbi_params p = k->p;
  p.dt = dt;
  bd_status st =
      bd_vbi_run(k->modes, k->resp, k->road, k->veh, k->n_veh, &p, NULL, NULL, res, &err);
  if (st) {
    printf("FAIL: run at dt = %g s: %s: %s\n", dt, err.where, err.message);
    return NAN;
  }
  return res->daf.daf_moment;
}

/* The reference: the moment DAF at 0.125 ms (1/17 of the default step).  At
 * 0.36 ms it agrees to 1e-6, so 0.125 ms is converged far below the 1e-3
 * asked of the other steps. */
#define FINE_DT 1.25e-4

static void test_bump_converges(void) {
  case_t k;
  if (!case_load(&k, "examples/humar1993-bump.json")) return;
  bd_vbi_result res;
  double fine = daf_at(&k, FINE_DT, &res);
  printf("  moment DAF at %g s: %.6f\n", FINE_DT, fine);
  /* the default (2.1 ms on the bridge, 0.1 m / v = 3.6 ms on the approach)
   * and steps around it, both parities of the steps between the kinks
   * (36 ms / j: the kinks on step ends; others: inside steps).  Before, the
   * default was 9e-3 off.  1e-3: twice the largest remaining error (5e-4 at
   * the default: the bridge's moment peak sampled, which also moves the
   * crossing without the bump by 3e-4 at 3.6 ms) */
  double dts[] = {0.0, 3.6e-3, 3.6e-3 / 1.1, 2.5e-3, 1.8e-3, 1.0e-3, 3.6e-4, 3.6e-4 / 1.01};
  for (size_t i = 0; i < sizeof dts / sizeof dts[0]; i++) {
    double d = daf_at(&k, dts[i], &res);
    bd_test_abs(d, fine, 1e-3, "humar1993-bump: moment DAF at dt = %.4g s (%.4g s on the bridge) "
                               "within 1e-3 of the %g s value", dts[i], res.dt, FINE_DT);
  }
  case_free(&k);
}

/* ---- the contact force does not zigzag after a kink --------------------- */

/* The largest second difference of contact 0's force over the accepted
 * steps while it is in [x0, x1]. */
typedef struct {
  double x0, x1, f[3], d2max;
  size_t n;
} zig_t;

static void zig_fn(void *ctx, const bd_vbi_state *s) {
  zig_t *Z = ctx;
  if (s->x_contact[0] < Z->x0 || s->x_contact[0] > Z->x1) {
    Z->n = 0;
    return;
  }
  Z->f[0] = Z->f[1];
  Z->f[1] = Z->f[2];
  Z->f[2] = s->force[0];
  if (++Z->n >= 3) Z->d2max = fmax(Z->d2max, fabs(Z->f[2] - 2.0 * Z->f[1] + Z->f[0]));
}

static double zigzag(case_t *k, double dt) {
  zig_t Z = {-16.99, -0.01, {0.0, 0.0, 0.0}, 0.0, 0}; /* the flat approach after the bump */
  bd_vbi_params p = k->p;
  p.dt = dt;
  bd_vbi_result res;
  bd_error err;
  bd_error_init(&err);
  bd_status st =
      bd_vbi_run(k->modes, k->resp, k->road, k->veh, k->n_veh, &p, zig_fn, &Z, &res, &err);
  bd_test_int(st, BD_OK, "run at dt = %g s (%s)", dt, err.message);
  return Z.d2max;
}

static void test_parity(void) {
  case_t k;
  if (!case_load(&k, "examples/humar1993-bump.json")) return;
  /* The contact force after the bump, on the flat approach: before, its
   * second difference stayed at 1.2e5 N (the zigzag of +-c J = +-30 kN)
   * whatever the step; the smooth bounce gives (w_v h)^2 times its amplitude,
   * 1.5e3 N at 3.6 ms, and falls as h^2.  Both parities of the steps between
   * the kinks (36 ms / 10 and / 11: the kinks on step ends), and 36 ms / 10.5
   * (inside steps: the cut). */
  double h[3] = {3.6e-3, 3.6e-3 / 1.1, 3.6e-3 / 1.05};
  for (int i = 0; i < 3; i++) {
    double z1 = zigzag(&k, h[i]), z2 = zigzag(&k, 0.5 * h[i]);
    printf("  force second difference after the bump: %.1f N at %.4g s, %.1f N at half\n", z1,
           h[i], z2);
    bd_test(z1 < 3e3, "no force zigzag after the bump at dt = %.4g s: %.0f N < 3e3 N", h[i], z1);
    bd_test(z1 / z2 > 3.5 && z1 / z2 < 4.5,
            "the force's second difference falls as h^2 (no zigzag left): ratio %.2f at "
            "dt = %.4g s and half",
            z1 / z2, h[i]);
  }
  /* The note's parity: the moment DAF at 36 ms / 100 and / 101 (0.36 ms),
   * before 1.28427 and 1.28303.  1e-4: the step error at 0.36 ms is 1e-6.
   * At 36 ms / 10 and / 11 the DAFs differ by 2.1e-4, but without the bump
   * too (1.04369 and 1.04343): that is the bridge's own step error at
   * 3.6 ms (the moment peak sampled, the high modes), not the kinks. */
  bd_vbi_result res;
  double d100 = daf_at(&k, 3.6e-4, &res), d101 = daf_at(&k, 3.6e-2 / 101.0, &res);
  bd_test_abs(d100, d101, 1e-4, "moment DAF at 36 ms / 100 and / 101 equal: %.6f, %.6f", d100,
              d101);
  case_free(&k);
}

/* ---- the limit of a stiff elastic tyre ------------------------------------ */

/* The rigid tyre is the limit k_t -> inf, m_u -> 0 of an elastic one, which
 * the kinks do not touch (its contact point has a mass and a spring: its
 * motion is smooth through a kink to O(h^2)).  k_t = 1e11 N/m (6000 times the
 * suspension's 1.6e7 N/m), m_u = 10 kg, no tyre damping: the step rule gives
 * 3.1 us (its hop at 16 kHz).  Against 1.2831: the note's stiff-tyre value
 * (1.28305 .. 1.28312 as k_t grows); 2e-4: k_t = 1e11 still softens the
 * vehicle by 1.6e-4 (series springs; 1e10 gives 1.28450, 1e11 1.28311: the
 * 1/k_t extrapolation is 1.28296). */
static void test_stiff_elastic_limit(void) {
  case_t k;
  if (!case_load(&k, "examples/humar1993-bump.json")) return;
  bd_vbi_result res;
  double rigid = daf_at(&k, FINE_DT, &res);
  bd_vehicle *v = &k.veh[0].vehicle;
  v->tyre[0].rigid = 0;
  v->tyre[0].stiffness = 1e11;
  v->tyre[0].damping = 0.0;
  v->axle[0].mass = 10.0;
  double elastic = daf_at(&k, 0.0, &res);
  printf("  moment DAF: stiff elastic tyre %.6f (dt %.3g s), rigid %.6f\n", elastic, res.dt, rigid);
  bd_test_abs(elastic, 1.2831, 2e-4, "stiff elastic tyre: moment DAF 1.2831");
  bd_test_abs(rigid, elastic, 2e-4, "the rigid tyre is its limit");
  case_free(&k);
}

/* ---- the road's kinks (road.h) -------------------------------------------- */

static void test_road_kinks(void) {
  bd_road_params rp = bd_road_params_default();
  rp.approach_length = 40.0;
  rp.bridge_length = 30.0;
  rp.tyre_patch = 0.0;
  /* a bump -20 .. -17, a ramp rising -1 .. 0 (45 degrees, 1 m) and a bump
   * starting where the ramp ends, a plank (steps only: no kink) */
  bd_road_feature f[4] = {bd_road_feature_bump(-20.0, 0.025, 3.0), bd_road_feature_ramp45(0.0, 1.0),
                          bd_road_feature_bump(0.0, 0.01, 2.0), bd_road_feature_plank(10.0)};
  rp.features = f;
  rp.n_features = 4;
  bd_road *road = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_road_build(&rp, 0, &road, &err)) {
    printf("FAIL: road: %s\n", err.message);
    return;
  }
  size_t n = 0;
  const double *k = bd_road_kinks(road, &n);
  const double want[5] = {-20.0, -17.0, -1.0, 0.0, 2.0}; /* 0 twice: merged */
  bd_test_int((long)n, 5, "kinks: bump ends, ramp ends, merged where they meet, no plank");
  for (size_t i = 0; i < n && i < 5; i++) bd_test_rel(k[i], want[i], 0.0, "kink %zu", i);
  double xk = 99.0;
  bd_test(bd_road_next_kink(road, -20.0, 1, &xk) && xk == -17.0, "next +x after -20: -17 (%g)", xk);
  bd_test(bd_road_next_kink(road, -20.0, -1, &xk) == 0, "none -x of -20");
  bd_test(bd_road_next_kink(road, 0.0, -1, &xk) && xk == -1.0, "next -x before 0: -1 (%g)", xk);
  bd_test(bd_road_next_kink(road, 5.0, 1, &xk) == 0, "none +x of 5");
  bd_test(bd_road_next_kink(road, 5.0, -1, &xk) && xk == 2.0, "next -x of 5: 2 (%g)", xk);
  /* the slope on either side of a kink */
  double s0 = 0.025 * PI / 3.0;
  bd_test_rel(bd_road_slope_ahead(road, -20.0, 1), s0, 1e-15, "bump start, +x: h pi / l");
  bd_test_abs(bd_road_slope_ahead(road, -20.0, -1), 0.0, 0.0, "bump start, -x: flat");
  bd_test_abs(bd_road_slope_ahead(road, -17.0, 1), 0.0, 0.0, "bump end, +x: flat");
  bd_test_rel(bd_road_slope_ahead(road, -17.0, -1), -s0, 1e-14, "bump end, -x: -h pi / l");
  bd_test_rel(bd_road_slope_ahead(road, 0.0, 1), 0.01 * PI / 2.0, 1e-15, "ramp top, +x: the bump");
  bd_test_rel(bd_road_slope_ahead(road, 0.0, -1), 1.0, 1e-15, "ramp top, -x: the ramp");
  bd_test_rel(bd_road_slope_ahead(road, -18.0, 1), bd_road_slope(road, -18.0), 0.0,
              "inside a feature: the slope");
  bd_road_free(road);
  bd_test(bd_road_kinks(NULL, &n) == NULL && n == 0, "no road: no kinks");
}

/* ---- a step ends on each kink: braking, and the way back ------------------- */

typedef struct {
  double xk[2];
  int hit[2];
} hit_t;

static void hit_fn(void *ctx, const bd_vbi_state *s) {
  hit_t *H = ctx;
  for (int i = 0; i < 2; i++)
    if (fabs(s->x_contact[0] - H->xk[i]) < 1e-9) H->hit[i] = 1;
}

static void test_braking_and_reverse(void) {
  case_t k;
  if (!case_load(&k, "examples/humar1993-bump.json")) return;
  bd_vbi_result res;
  bd_error err;
  bd_error_init(&err);
  bd_vbi_params p = k.p;
  p.dt = 3.6e-3 / 1.05; /* the kinks inside steps */
  bd_vbi_vehicle v = k.veh[0];
  v.braking = 1;
  v.brake_x = -25.0;
  v.brake_ratio = 0.3;
  v.brake_rise_time = 0.2;
  hit_t H = {{-20.0, -17.0}, {0, 0}};
  bd_status st = bd_vbi_run(k.modes, k.resp, k.road, &v, 1, &p, hit_fn, &H, &res, &err);
  bd_test_int(st, BD_OK, "braking over the bump (%s)", err.message);
  bd_test(H.hit[0] && H.hit[1], "braking: a step ends on each end of the bump (%d %d)", H.hit[0],
          H.hit[1]);
  /* the crossing mirrored: the bump beyond the far end, travelling -x: the
   * same DAF to rounding (the symmetric span) */
  double L = bd_bridge_length(&k.md.bridge);
  bd_road_params rp = bd_road_params_default();
  rp.approach_length = 40.0;
  rp.bridge_length = L;
  rp.exit_length = 40.0;
  rp.tyre_patch = 0.0;
  bd_road_feature fwd = bd_road_feature_bump(-20.0, 0.025, 3.0);
  bd_road_feature back = bd_road_feature_bump(L + 17.0, 0.025, 3.0);
  bd_road *r1 = NULL, *r2 = NULL;
  rp.features = &fwd;
  rp.n_features = 1;
  st = bd_road_build(&rp, 0, &r1, &err);
  rp.features = &back;
  if (st == BD_OK) st = bd_road_build(&rp, 0, &r2, &err);
  bd_test_int(st, BD_OK, "mirrored roads (%s)", err.message);
  v = k.veh[0];
  v.start_x = -30.0;
  double d1 = NAN, d2 = NAN;
  if (st == BD_OK && bd_vbi_run(k.modes, k.resp, r1, &v, 1, &p, NULL, NULL, &res, &err) == BD_OK)
    d1 = res.daf.daf_moment;
  v.start_x = L + 30.0;
  v.direction = -1;
  H = (hit_t){{L + 20.0, L + 17.0}, {0, 0}};
  if (st == BD_OK && bd_vbi_run(k.modes, k.resp, r2, &v, 1, &p, hit_fn, &H, &res, &err) == BD_OK)
    d2 = res.daf.daf_moment;
  printf("  moment DAF +x %.9f, -x %.9f\n", d1, d2);
  bd_test_abs(d2, d1, 1e-6, "travelling -x over the mirrored bump: the same DAF");
  bd_test(H.hit[0] && H.hit[1], "-x: a step ends on each end of the bump (%d %d)", H.hit[0],
          H.hit[1]);
  bd_road_free(r1);
  bd_road_free(r2);
  case_free(&k);
}

/* ---- a bump on the bridge ------------------------------------------------- */

/* The same crossing with the bump on the span (12 .. 15 m): the kinks under
 * the tyre while it loads the bridge (the damper's force change goes through
 * the tyre to the modes).  At fine steps the moment DAF settles (before, it
 * moved by 3.8e-4 between 0.36 ms steps of either parity, 0.25 and 0.125 ms:
 * the zigzag); coarser steps sample the sharp moment peak the bump makes
 * (1e-3 .. 4e-3 at 1.7 .. 3.6 ms, with or without the fix). */
static void test_bump_on_bridge(void) {
  case_t k;
  if (!case_load(&k, "examples/humar1993-bump.json")) return;
  bd_road_params rp = bd_road_params_default();
  rp.approach_length = 40.0;
  rp.bridge_length = bd_bridge_length(&k.md.bridge);
  rp.exit_length = 20.0;
  rp.tyre_patch = 0.0;
  bd_road_feature f = bd_road_feature_bump(12.0, 0.025, 3.0);
  rp.features = &f;
  rp.n_features = 1;
  bd_error err;
  bd_error_init(&err);
  bd_road_free(k.road);
  k.road = NULL;
  bd_status st = bd_road_build(&rp, 0, &k.road, &err);
  bd_test_int(st, BD_OK, "road with the bump on the span (%s)", err.message);
  if (st == BD_OK) {
    bd_vbi_result res;
    double ref = daf_at(&k, FINE_DT, &res);
    double dts[3] = {3.6e-4, 3.6e-2 / 101.0, 2.5e-4};
    for (int i = 0; i < 3; i++)
      bd_test_abs(daf_at(&k, dts[i], &res), ref, 5e-5,
                  "bump on the span: moment DAF at %.4g s = its %g s value %.6f", dts[i], FINE_DT,
                  ref);
  }
  case_free(&k);
}

int main(void) {
  test_bump_on_bridge();
  test_road_kinks();
  test_braking_and_reverse();
  test_bump_converges();
  test_parity();
  test_stiff_elastic_limit();
  return bd_test_summary();
}
