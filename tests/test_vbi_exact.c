/* test_vbi_exact.c - the exact modal integrator of the coupled vehicle-bridge
 * interaction (vbi_exact.c, vbi_approach.c): defaults, exactness, order,
 * agreement with the Newmark reference, the solvers and the approach.
 * Split from test_vbi.c (same fixtures, vbi_fixture.h).
 *
 * Each check states its reference and why its tolerance is what it is.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/moving_force.h"
#include "bridgedyn/response.h"
#include "bridgedyn/road.h"
#include "bridgedyn/vbi.h"
#include "bridgedyn/vehicle.h"
#include "bridgedyn/vehicle_io.h"
#include "bridgedyn/model.h"
#include "bridgedyn/sim.h"
#include "core/modal_step.h"
#include "vbi_fixture.h"

/* ---- the exact modal integrator (vbi_exact.c) ---------------------- */

/* Issue "one source of truth": an input file that leaves the step keys out
 * gets exactly each solver's default (model.c used to carry its own copies:
 * 1000 steps per crossing and h/T 0.05 where the VBI default is 500 / 0.1). */
static void test_defaults_one_source(void) {
  bd_model md;
  bd_model_default(&md);
  bd_vbi_params s = bd_sim_vbi_params(&md), d = bd_vbi_params_default();
  bd_test_int((long)s.steps_per_crossing, (long)d.steps_per_crossing,
              "model default = bd_vbi_params_default: steps_per_crossing");
  bd_test(s.bridge_mode_fraction == d.bridge_mode_fraction &&
              s.response_mode_fraction == d.response_mode_fraction &&
              s.vehicle_mode_fraction == d.vehicle_mode_fraction && s.dt == d.dt,
          "model default = bd_vbi_params_default: mode fractions and dt");
  bd_test_int(s.integrator, d.integrator, "model default = bd_vbi_params_default: integrator");
  bd_mf_params ms = bd_sim_mf_params(&md), mdf = bd_mf_params_default();
  bd_test(ms.steps_per_crossing == mdf.steps_per_crossing &&
              ms.mode_fraction == mdf.mode_fraction && ms.dt == mdf.dt,
          "model default = bd_mf_params_default (steps %zu, fraction %g)", ms.steps_per_crossing,
          ms.mode_fraction);
  bd_vbi_vehicle vd = bd_vbi_vehicle_default(NULL);
  bd_test(md.vehicles[0].brake_ratio == vd.brake_ratio &&
              md.vehicles[0].brake_rise_time == vd.brake_rise_time,
          "model default = bd_vbi_vehicle_default: braking");
}

/* The modal propagator is exact for a force constant in time (and any
 * step, w h from 1e-3 to 30): q(t) = F/w^2 (1 - e^{-zeta w t}(cos wd t +
 * zeta/sqrt(1 - zeta^2) sin wd t)), against the closed form to 1e-10 of
 * the static value (rounding over up to 1000 steps). */
static void test_exact_constant_force(void) {
  double w = 2.0 * PI * 5.0, z = 0.03, F = 2.5, wd = w * sqrt(1.0 - z * z);
  double hs[3] = {3e-5, 0.01, 1.0};
  bd_error err;
  bd_error_init(&err);
  for (int k = 0; k < 3; k++) {
    bd_sdof_coef c;
    bd_test_int(bd_sdof_coef_exact(w, z, hs[k], "test", &c, &err), BD_OK, "coefficients");
    double q = 0.0, v = 0.0, worst = 0.0;
    for (int n = 1; n <= 1000; n++) {
      double q1 = c.a * q + c.b * v + (c.c + c.d) * F, v1 = c.a2 * q + c.b2 * v + (c.c2 + c.d2) * F;
      q = q1;
      v = v1;
      double t = n * hs[k], e = exp(-z * w * t);
      double qx = F / (w * w) * (1.0 - e * (cos(wd * t) + z / sqrt(1.0 - z * z) * sin(wd * t)));
      worst = fmax(worst, fabs(q - qx) / (F / (w * w)));
    }
    bd_test(worst < 1e-10, "exact modal step, constant force, w h = %.3g: error %.2e < 1e-10",
            w * hs[k], worst);
  }
}

typedef struct {
  double t, q, u, f;
  int got;
} capture_t;

static void capture_fn(void *ctx, const bd_vbi_state *s) {
  capture_t *c = ctx;
  if (!c->got && fabs(s->t - c->t) < 1e-9) {
    c->q = s->q[0];
    c->u = s->u[0];
    c->f = s->force[0];
    c->got = 1;
  }
}

/* Second order of the coupled step: a quarter car (elastic tyre, unsprung
 * mass) with an initial bounce on the 15 m slab, 5 modes; the state at
 * t = 0.512 s (a multiple of every step) with h = 8, 4, 2 ms.  The observed
 * order log2(e(h)/e(h/2)) of the first mode, the body and the tyre force is
 * 2 for both integrators (1.7..2.3: the axle entry is a kink of the
 * modal force inside one step; the exact one has the smaller error constant
 * in the modes). */
static void test_order(void) {
  bridge_t b = make_bridge(15.0, 28125.0, 5.655, 0.03, 5);
  bd_vehicle qc;
  bd_error err;
  bd_error_init(&err);
  double ws = 2.0 * PI * 2.5, ms = 20000.0;
  bd_vehicle_quarter_car(ms, 1500.0, ms * ws * ws, 2.0 * 0.05 * ms * ws, 3e6, 2000.0, &qc, &err);
  bd_vbi_vehicle v = bd_vbi_vehicle_default(&qc);
  v.speed = 80.0 / 3.6;
  v.initial_bounce = 0.2;
  const char *names[2] = {"exact modal", "Newmark"};
  for (int in = 0; in < 2; in++) {
    capture_t c[4];
    int ok = 1;
    for (int k = 0; k < 4; k++) {
      bd_vbi_params p = bd_vbi_params_default();
      p.integrator = in ? BD_VBI_NEWMARK : BD_VBI_EXACT_MODAL;
      p.dt = 0.016 / pow(2.0, k);
      c[k] = (capture_t){0.512, 0, 0, 0, 0};
      bd_vbi_result r;
      ok &= run(&b, NULL, &v, 1, &p, capture_fn, &c[k], &r) && c[k].got;
    }
    if (!ok) {
      bd_test(0, "%s: runs for the order", names[in]);
      continue;
    }
    for (int f = 0; f < 3; f++) {
      double x[4];
      for (int k = 0; k < 4; k++) x[k] = f == 0 ? c[k].q : f == 1 ? c[k].u : c[k].f;
      double o = log2(fabs(x[1] - x[2]) / fabs(x[2] - x[3]));
      bd_test(o > 1.7 && o < 2.3, "%s: observed order of %s: %.2f (2)", names[in],
              f == 0 ? "q_1" : f == 1 ? "the body" : "the tyre force", o);
    }
  }
  free_bridge(&b);
}

/* The class B road (seed 11) on the 15 m slab, and a rigid-tyre sprung
 * mass whose initial bounce (A_v = -1.5) makes it lose contact: the cases of
 * the solver comparisons below. */
static bd_road *road_b11(void) {
  bd_error err;
  bd_error_init(&err);
  bd_road_params rp = bd_road_params_default();
  rp.bridge_length = 15.0;
  rp.exit_length = 20.0;
  rp.iso_class = 'B';
  rp.seed = 11;
  bd_road *road = NULL;
  if (bd_road_build(&rp, 0, &road, &err)) printf("FAIL: road: %s\n", err.message);
  return road;
}

static bd_vbi_vehicle bouncing_sprung_mass(void) {
  bd_vehicle sm;
  bd_error err;
  bd_error_init(&err);
  bd_vehicle_sprung_mass(20000.0, 3.0, 0.02, &sm, &err);
  bd_vbi_vehicle s = bd_vbi_vehicle_default(&sm);
  s.speed = 20.0;
  s.initial_bounce = -1.5;
  return s;
}

/* The exact modal default against the Newmark reference at a fine step
 * (h/T = 0.02 of the highest of twice the modes): the truck on a class B
 * road (tolerance 1e-3 on the DAF, the brief's figure for mean DAFs) and a
 * rigid-tyre sprung mass that loses contact (5e-3: its moment peak is the
 * kink under the single force, sampled every v h = 3 cm of a 15 m span, a
 * first-order sampling error of up to v h/(L/2) = 4e-3 that the Newmark
 * reference's 0.18 mm spacing does not have). */
static void test_exact_vs_newmark(void) {
  bridge_t b = make_bridge(15.0, 28125.0, 5.655, 0.03, 10);
  bridge_t b2 = make_bridge(15.0, 28125.0, 5.655, 0.03, 20);
  bd_road *road = road_b11();
  if (!road) return;
  bd_vbi_vehicle v = bd_vbi_vehicle_default(NULL);
  v.vehicle = truck40();
  v.speed = 90.0 / 3.6;
  bd_vbi_params pe = bd_vbi_params_default(), pn = pe;
  pn.integrator = BD_VBI_NEWMARK;
  pn.bridge_mode_fraction = 0.02;
  bd_vbi_result re, rn;
  if (run(&b, road, &v, 1, &pe, NULL, NULL, &re) && run(&b2, road, &v, 1, &pn, NULL, NULL, &rn)) {
    printf("  truck, road B: exact %.6f (dt %.3g s, %zu steps), Newmark %.6f (dt %.3g s, %zu)\n",
           re.daf.daf_moment, re.dt, re.steps, rn.daf.daf_moment, rn.dt, rn.steps);
    bd_test_abs(re.daf.daf_moment, rn.daf.daf_moment, 1e-3, "exact = Newmark reference: DAmF");
    bd_test_abs(re.daf.daf_deflection, rn.daf.daf_deflection, 1e-3,
                "exact = Newmark reference: deflection DAF");
    bd_test_rel(re.max_force[4], rn.max_force[4], 1e-3, "exact = Newmark reference: tyre force");
  }
  bd_vbi_vehicle s = bouncing_sprung_mass();
  if (run(&b, NULL, &s, 1, &pe, NULL, NULL, &re) && run(&b2, NULL, &s, 1, &pn, NULL, NULL, &rn)) {
    printf("  rigid sprung mass, contact loss: exact %.6f, Newmark %.6f, losses %zu / %zu\n",
           re.daf.daf_moment, rn.daf.daf_moment, re.n_contact_loss, rn.n_contact_loss);
    bd_test_abs(re.daf.daf_moment, rn.daf.daf_moment, 5e-3,
                "exact = Newmark reference (rigid tyre, contact loss)");
    bd_test_int((long)re.n_contact_loss, (long)rn.n_contact_loss, "same contact-loss events");
  }
  bd_road_free(road);
  free_bridge(&b);
  free_bridge(&b2);
}

static void test_solvers(void) {
  /* same equations, two factorisations: agreement to rounding (1e-9) for
   * the truck on a random road (elastic tyres, joint) and a rigid-tyre
   * sprung mass with contact loss (constraints coupling the bridge) */
  bridge_t b = make_bridge(15.0, 28125.0, 5.655, 0.03, 8);
  bd_road *road = road_b11();
  if (!road) return;
  bd_vbi_vehicle v = bd_vbi_vehicle_default(NULL);
  v.vehicle = truck40();
  v.speed = 90.0 / 3.6;
  bd_vbi_params p = bd_vbi_params_default();
  p.integrator = BD_VBI_NEWMARK; /* the solver choice is Newmark's */
  bd_vbi_result r1, r2;
  p.solver = BD_VBI_SOLVER_SCHUR;
  int ok = run(&b, road, &v, 1, &p, NULL, NULL, &r1);
  p.solver = BD_VBI_SOLVER_DENSE;
  ok &= run(&b, road, &v, 1, &p, NULL, NULL, &r2);
  if (ok) {
    bd_test_rel(r1.daf.daf_moment, r2.daf.daf_moment, 1e-9, "Schur solve = dense (truck, road B)");
    bd_test_rel(r1.max_force[4], r2.max_force[4], 1e-9, "Schur = dense: max tyre force");
  }
  bd_vbi_vehicle s = bouncing_sprung_mass();
  p.solver = BD_VBI_SOLVER_SCHUR;
  ok = run(&b, NULL, &s, 1, &p, NULL, NULL, &r1);
  p.solver = BD_VBI_SOLVER_DENSE;
  ok &= run(&b, NULL, &s, 1, &p, NULL, NULL, &r2);
  if (ok) {
    bd_test_rel(r1.daf.daf_moment, r2.daf.daf_moment, 1e-9,
                "Schur solve = dense (rigid tyre, contact loss)");
    bd_test_int((long)r1.n_contact_loss, (long)r2.n_contact_loss, "same contact-loss events");
  }
  bd_road_free(road);
  free_bridge(&b);
}

/* Per-vehicle solve of the exact integrator (each vehicle's block factorised
 * on its own) against the dense LU of the whole vehicle block: the same
 * equations, so agreement to rounding (1e-9).  Convoys of 2 and 4 trucks
 * (tractor-semitrailer: pin joint) on a class B road, and 2 and 4 rigid-tyre
 * sprung masses bouncing off the span (contact loss events, tyre
 * constraints on the bridge), with the events counted. */
static void test_per_vehicle_solve(void) {
  bridge_t b = make_bridge(15.0, 28125.0, 5.655, 0.03, 8);
  bd_road *road = road_b11();
  if (!road) return;
  bd_vbi_params p = bd_vbi_params_default();
  p.multirate = 0; /* the dense solver keeps the single clock: compare the solves alone */
  bd_vbi_vehicle v[4];
  size_t counts[2] = {2, 4};
  for (int kind = 0; kind < 2; kind++)
    for (int c = 0; c < 2; c++) {
      size_t n = counts[c];
      for (size_t k = 0; k < n; k++) {
        if (kind == 0) {
          v[k] = bd_vbi_vehicle_default(NULL);
          v[k].vehicle = truck40();
          v[k].speed = 90.0 / 3.6;
          v[k].start_x = -20.0 - 25.0 * (double)k;
        } else {
          v[k] = bouncing_sprung_mass();
          v[k].start_x = -8.0 * (double)k;
          v[k].initial_bounce = -1.2 - 0.1 * (double)k;
        }
      }
      bd_vbi_result r1, r2;
      p.solver = BD_VBI_SOLVER_SCHUR;
      int ok = run(&b, kind == 0 ? road : NULL, v, n, &p, NULL, NULL, &r1);
      p.solver = BD_VBI_SOLVER_DENSE;
      ok &= run(&b, kind == 0 ? road : NULL, v, n, &p, NULL, NULL, &r2);
      if (!ok) continue;
      const char *what = kind == 0 ? "trucks, road B" : "rigid sprung masses";
      printf("  %zu %s: DAmF %.9f / %.9f, contact losses %zu / %zu\n", n, what,
             r1.daf.daf_moment, r2.daf.daf_moment, r1.n_contact_loss, r2.n_contact_loss);
      bd_test_rel(r1.daf.daf_moment, r2.daf.daf_moment, 1e-9, "per vehicle = dense: DAmF (%zu %s)",
                  n, what);
      bd_test_rel(r1.daf.daf_deflection, r2.daf.daf_deflection, 1e-9,
                  "per vehicle = dense: deflection DAF (%zu %s)", n, what);
      for (size_t a = 0; a < r1.n_contacts; a++)
        bd_test_rel(r1.max_force[a], r2.max_force[a], 1e-9,
                    "per vehicle = dense: max force of contact %zu (%zu %s)", a, n, what);
      bd_test_int((long)r1.n_contact_loss, (long)r2.n_contact_loss,
                  "per vehicle = dense: contact losses (%zu %s)", n, what);
      if (kind == 1)
        bd_test(r1.n_contact_loss >= n, "every sprung mass loses contact (%zu losses)",
                r1.n_contact_loss);
    }
  bd_road_free(road);
  free_bridge(&b);
}

/* ---- the exact propagator off the bridge (vbi_approach.c) ------------- */

typedef struct {
  double t, u[BD_VEHICLE_MAX_DOFS];
  size_t n;
} entry_t;

/* The last state before the bridge is loaded: the state at the entry. */
static void entry_fn(void *ctx, const bd_vbi_state *s) {
  entry_t *E = ctx;
  if (s->recording) return;
  E->t = s->t;
  E->n = s->n_vehicle_dofs < BD_VEHICLE_MAX_DOFS ? s->n_vehicle_dofs : BD_VEHICLE_MAX_DOFS;
  for (size_t i = 0; i < E->n; i++) E->u[i] = s->u[i];
}

static double entry_diff(const entry_t *a, const entry_t *b) {
  double d = 0.0, n = 0.0;
  for (size_t i = 0; i < a->n; i++) {
    d = fmax(d, fabs(a->u[i] - b->u[i]));
    n = fmax(n, fabs(b->u[i]));
  }
  return n > 0.0 ? d / n : d;
}

/* Exactness for a constant road: a bouncing quarter car (the VBI-2D
 * vehicle, A_v = 0.3) on a road 10 mm above the grade line everywhere
 * reaches the entry in the same state whatever the step (5 ms and 3.7 ms:
 * rounding, 1e-9), while the Newmark vehicle step at 0.05 of its shortest
 * period differs by its truncation error (> 1e-4 after 1 s, 4 periods of
 * the body).  Agreement on a rough road: the truck on class B at 90 km/h,
 * the default (propagator, road sampled every 0.1 m) against the Newmark
 * approach at 0.005 of the shortest vehicle period and 1 cm of road (the
 * bench's reference settings): the DAF within 1e-3 (the brief's accuracy
 * for DAFs; the entry states differ by the road's linear interpolation
 * between 0.1 m samples, printed).  The propagator is an option
 * (approach_exact, off by default). */
static void test_approach_exact(void) {
  bridge_t b = make_bridge(15.0, 28125.0, 5.655, 0.03, 8);
  double mx[2] = {-300.0, 100.0}, mr[2] = {0.01, 0.01};
  bd_road_params rp = bd_road_params_default();
  rp.bridge_length = 15.0;
  rp.measured_x = mx;
  rp.measured_r = mr;
  rp.n_measured = 2;
  bd_road *flat = NULL, *rough = road_b11();
  bd_error err;
  bd_error_init(&err);
  if (bd_road_build(&rp, 0, &flat, &err) || !rough) {
    printf("FAIL: road: %s\n", err.message);
    bd_road_free(rough);
    free_bridge(&b);
    return;
  }
  bd_vehicle qc;
  bd_vehicle_quarter_car(10000.0, 1000.0, 1e6, 1e4, 1e6, 1e4, &qc, &err);
  bd_vbi_vehicle v = bd_vbi_vehicle_default(&qc);
  v.speed = 20.0;
  v.initial_bounce = 0.3;
  bd_vbi_params p = bd_vbi_params_default();
  p.approach_length = 20.0;
  p.approach_exact = 1;
  entry_t e1 = {0}, e2 = {0}, e3 = {0};
  bd_vbi_result r1, r2, r3;
  int ok = run(&b, flat, &v, 1, &p, entry_fn, &e1, &r1);
  p.dt = 0.0037;
  ok &= run(&b, flat, &v, 1, &p, entry_fn, &e2, &r2);
  p.dt = 0.0;
  p.approach_exact = 0;
  ok &= run(&b, flat, &v, 1, &p, entry_fn, &e3, &r3);
  if (ok) {
    printf("  constant road: entry at t = %.6f / %.6f / %.6f s, body %.9e / %.9e m, Newmark "
           "approach %.9e m\n",
           e1.t, e2.t, e3.t, e1.u[0], e2.u[0], e3.u[0]);
    bd_test_rel(e1.t, 1.0, 1e-12, "the approach lands on the entry (20 m at 20 m/s)");
    bd_test_abs(entry_diff(&e1, &e2), 0.0, 1e-9, "constant road: entry state independent of the step (exact)");
    bd_test(entry_diff(&e3, &e1) > 1e-4, "the Newmark approach differs by its truncation error (%.2e)",
            entry_diff(&e3, &e1));
  }
  v = bd_vbi_vehicle_default(NULL);
  v.vehicle = truck40();
  v.speed = 90.0 / 3.6;
  p = bd_vbi_params_default();
  p.approach_exact = 1;
  ok = run(&b, rough, &v, 1, &p, entry_fn, &e1, &r1);
  p.approach_exact = 0;
  p.vehicle_mode_fraction = 0.005;
  p.road_resolution = 0.01;
  ok &= run(&b, rough, &v, 1, &p, entry_fn, &e2, &r2);
  if (ok) {
    printf("  road B, truck: DAmF %.6f (propagator, %zu steps) / %.6f (fine Newmark approach, %zu "
           "steps); entry states differ by %.2e\n",
           r1.daf.daf_moment, r1.steps, r2.daf.daf_moment, r2.steps, entry_diff(&e1, &e2));
    bd_test_abs(r1.daf.daf_moment, r2.daf.daf_moment, 1e-3, "road B: propagator = fine Newmark approach (DAmF)");
    bd_test_abs(r1.daf.daf_deflection, r2.daf.daf_deflection, 1e-3,
                "road B: propagator = fine Newmark approach (deflection DAF)");
  }
  bd_road_free(flat);
  bd_road_free(rough);
  free_bridge(&b);
}

int main(void) {
  gsl_set_error_handler_off();
  test_solvers();
  test_per_vehicle_solve();
  test_approach_exact();
  test_defaults_one_source();
  test_exact_constant_force();
  test_order();
  test_exact_vs_newmark();
  return bd_test_summary();
}
