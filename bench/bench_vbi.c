/* bench_vbi.c - speed, accuracy and scaling of the VBI solver (a program,
 * not a test; the figures in README.md "Performance" come from it).
 *
 * Cases:
 *   (a) the quarter car of the VBI-2D example (Cantero's VBI-2D tool, main
 *       script: body 10 t, axle 1 t, k_s = k_t = 1e6 N/m, c_s = c_t = 1e4
 *       N s/m) on its 25 m beam (rho 18358 kg/m, E 3.5e10 Pa, I 1.3901 m^4,
 *       3 %), 20 m/s from 10 m before the bridge, smooth road, 10 modes;
 *   (b) the reference sweep: the 40 t 5-axle truck (rules/vehicles/
 *       truck5-40t.json) on the 15 m slab of [GonzalezSchmidt2017]
 *       (f1 = 5.655 Hz, 3 %), 10 modes, ISO class A road (seed 7) with a
 *       100 m approach, 10..130 km/h in 1 km/h steps x 20 profiles (2420
 *       crossings), OpenMP over crossings, default parameters (exact modal
 *       integrator).
 * Usage:
 *   bench_vbi                          (a), (b), the floating-point floor, memory
 *   bench_vbi sweep [modes] [profiles] [step_kmh] [exact|newmark]
 *   bench_vbi ref [step_kmh] [profiles] [steps_per_crossing]
 *                                      mean DAFs of (b), and of (b) with the
 *                                      exact approach propagator, against the
 *                                      Newmark reference at h/T = 0.02 of 20
 *                                      modes (its approach at 0.005 of the
 *                                      vehicle period and 1 cm of road)
 *   bench_vbi scale                    CPU per crossing vs modes and vehicles,
 *                                      with the linear model checked
 * Times: wall (CLOCK_MONOTONIC) and CPU of all threads (CLOCK_PROCESS_CPUTIME_ID);
 * on a shared machine the CPU time is the stable figure, CPU / cores the wall
 * time on free cores.
 *
 * Floating-point floor: the arithmetic a step needs (flop model in
 * step_flops, counting each multiply and add once, 4 flops per mode for the
 * mode shape and slope at a contact, 10 per influence-line evaluation) over
 * the rate this machine reaches on an in-cache dot product (measured here,
 * one thread, the best of 9 runs).  The ratio measured / floor says how far the code is from
 * doing nothing but that arithmetic.
 */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#ifdef BD_HAVE_OPENMP
#include <omp.h>
#endif

#include "bridgedyn/bridge.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/response.h"
#include "bridgedyn/road.h"
#include "bridgedyn/vbi.h"
#include "bridgedyn/vehicle.h"
#include "bridgedyn/vehicle_io.h"

#include "bench_clock.h"

#define MAX_PROFILES 64
#define MAX_SPEEDS 256

static int threads(void) {
#ifdef BD_HAVE_OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

static void die(const char *what, const bd_error *err) {
  fprintf(stderr, "bench_vbi: %s: %s %s\n", what, err->where, err->message);
  exit(1);
}

/* Simple uniform span of length L with first frequency f1. */
static bd_modes *span(double L, double mass, double f1, double zeta, size_t nm) {
  double EI = mass * pow(2.0 * L * L * f1 / 3.141592653589793, 2.0);
  bd_bridge b = bd_bridge_simple(L, EI, mass, zeta);
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = nm;
  bd_modes *m = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_modes_solve(&b, &mp, &m, &err)) die("modes", &err);
  return m;
}

static bd_vehicle truck40(void) {
  bd_vehicle v;
  char name[128];
  bd_error err;
  bd_error_init(&err);
  if (bd_vehicle_io_load(BD_SOURCE_DIR "/rules/vehicles/truck5-40t.json", &v, name, sizeof name,
                         &err))
    die("truck", &err);
  return v;
}

static void roads_build(bd_road **roads, size_t n) {
  bd_error err;
  bd_error_init(&err);
  for (size_t k = 0; k < n; k++) {
    bd_road_params rdp = bd_road_params_default();
    rdp.bridge_length = 15.0;
    rdp.exit_length = 20.0;
    rdp.iso_class = 'A';
    rdp.seed = 7;
    if (bd_road_build(&rdp, k, &roads[k], &err)) die("road", &err);
  }
}

/* ---- the sweep ------------------------------------------------------ */

typedef struct {
  size_t n_modes, n_profiles, n_speeds, n_trucks;
  double step_kmh, headway;
  bd_vbi_params p;
} sweep_cfg;

typedef struct {
  double wall, cpu;
  size_t crossings, steps, bridge_steps;
  double daf_m[MAX_SPEEDS], daf_w[MAX_SPEEDS]; /* means over the profiles */
  int fail;
} sweep_out;

static void sweep(const sweep_cfg *c, bd_road *const *roads, sweep_out *o) {
  memset(o, 0, sizeof *o);
  bd_modes *m = span(15.0, 28125.0, 5.655, 0.03, c->n_modes);
  bd_vehicle tr = truck40();
  size_t n = c->n_speeds * c->n_profiles, steps = 0, bsteps = 0;
  double *dm = calloc(n, sizeof *dm), *dw = calloc(n, sizeof *dw);
  int fail = 0;
  double w0 = bench_wall_s(), c0 = bench_cpu_s();
#ifdef BD_HAVE_OPENMP
#pragma omp parallel reduction(+ : steps, bsteps, fail)
#endif
  {
    bd_response *r = NULL;
    bd_error e;
    bd_error_init(&e);
    bd_response_params rp = bd_response_params_default();
    if (bd_response_alloc(m, &rp, NULL, 0, &r, &e)) fail++;
#ifdef BD_HAVE_OPENMP
#pragma omp for schedule(dynamic)
#endif
    for (size_t i = 0; i < n; i++) {
      if (!r) continue;
      double v = (10.0 + c->step_kmh * (double)(i / c->n_profiles)) / 3.6;
      bd_vbi_vehicle veh[BD_VBI_MAX_VEHICLES];
      for (size_t k = 0; k < c->n_trucks; k++) {
        veh[k] = bd_vbi_vehicle_default(&tr);
        veh[k].speed = v;
        veh[k].start_x = -c->p.approach_length - (double)k * c->headway;
      }
      bd_vbi_result res;
      if (bd_vbi_run(m, r, roads[i % c->n_profiles], veh, c->n_trucks, &c->p, NULL, NULL, &res,
                     &e)) {
        fail++;
        continue;
      }
      steps += res.steps;
      /* steps on the bridge: its window over the step (the rest is approach) */
      double window = (15.0 + bd_vehicle_length(&tr) + (double)(c->n_trucks - 1) * c->headway) / v;
      bsteps += (size_t)ceil(window / res.dt);
      dm[i] = res.daf.daf_moment;
      dw[i] = res.daf.daf_deflection;
    }
    bd_response_free(r);
  }
  o->wall = bench_wall_s() - w0;
  o->cpu = bench_cpu_s() - c0;
  o->crossings = n;
  o->steps = steps;
  o->bridge_steps = bsteps;
  o->fail = fail;
  for (size_t i = 0; i < n; i++) {
    o->daf_m[i / c->n_profiles] += dm[i] / (double)c->n_profiles;
    o->daf_w[i / c->n_profiles] += dw[i] / (double)c->n_profiles;
  }
  free(dm);
  free(dw);
  bd_modes_free(m);
}

static sweep_cfg reference_sweep(void) {
  sweep_cfg c;
  memset(&c, 0, sizeof c);
  c.n_modes = 10;
  c.n_profiles = 20;
  c.step_kmh = 1.0;
  c.n_speeds = 121;
  c.n_trucks = 1;
  c.headway = 30.0;
  c.p = bd_vbi_params_default();
  return c;
}

static void print_sweep(const char *name, const sweep_cfg *c, const sweep_out *o) {
  double mean = 0.0;
  for (size_t k = 0; k < c->n_speeds; k++) mean += o->daf_m[k] / (double)c->n_speeds;
  printf("%s: %zu modes, %s, %zu truck(s), 10..%.0f km/h step %.3g x %zu profiles = %zu "
         "crossings: %.2f s wall on %d thread(s), %.2f s CPU = %.3f ms CPU/crossing (%.0f "
         "steps/crossing, %.0f on the bridge; mean DAmF %.5f)%s\n",
         name, c->n_modes, c->p.integrator == BD_VBI_NEWMARK ? "newmark" : "exact", c->n_trucks,
         10.0 + c->step_kmh * (double)(c->n_speeds - 1), c->step_kmh, c->n_profiles,
         o->crossings, o->wall, threads(), o->cpu, 1e3 * o->cpu / (double)o->crossings,
         (double)o->steps / (double)o->crossings, (double)o->bridge_steps / (double)o->crossings,
         mean, o->fail ? " FAILURES" : "");
}

/* ---- the floor ------------------------------------------------------- */

/* Flops of one step of the exact modal integrator (see the file comment):
 * the vehicle solve and rhs, and on the bridge the modal step, the contact
 * couplings, the m x m system, the mode shapes at the contacts and the
 * response record at ns sections and nsup supports. */
static double step_flops(int on_bridge, double nm, double nv, double nloc, double nc, double m,
                         double ns, double nsup) {
  double f = 2.0 * nloc * nloc + 2.0 * nv * nv + 4.0 * nv + 10.0 * nc + 4.0 * (nm + nv);
  if (!on_bridge) return f;
  f += 8.0 * nm + 2.0 * nm * nc;                       /* free response */
  f += m * (7.0 * nm + 4.0 * m * nm);                  /* G, K, rhs terms */
  f += m * m * m + 2.0 / 3.0 * m * m * m + 2.0 * m * nloc + 2.0 * m * nm + 10.0 * nm;
  f += nc * 4.0 * nm;                                  /* shapes at the contacts */
  f += 4.0 * ns * nm + 2.0 * nsup * nm + 3.0 * nc * nm; /* record: modal part */
  /* record: static part, one free-body sweep (response_record.c): 4 sums and
   * the moment and deflection polynomials per section, 8 flops per event
   * (supports and axles), one influence evaluation per axle for all supports */
  f += 14.0 * ns + 8.0 * (nsup + nc) + nc * (10.0 + 8.0 * nsup);
  return f;
}

/* Flop rate of an in-cache dot product on one thread [flop/s]: the best of
 * 9 short runs (a floor is the machine at its fastest; on a shared machine
 * a single run can read 40 % low). */
static double machine_rate(void) {
  enum { N = 256 };
  static double a[N], b[N];
  for (int i = 0; i < N; i++) a[i] = b[i] = 1.0 + 1e-3 * i;
  volatile double sink = 0.0;
  long reps = 40000;
  double best = HUGE_VAL;
  for (int run = 0; run < 9; run++) {
    double t0 = bench_cpu_s();
    for (long r = 0; r < reps; r++) {
      double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
      for (int i = 0; i < N; i += 4) {
        s0 += a[i] * b[i];
        s1 += a[i + 1] * b[i + 1];
        s2 += a[i + 2] * b[i + 2];
        s3 += a[i + 3] * b[i + 3];
      }
      sink += s0 + s1 + s2 + s3;
      a[r % N] += 1e-300 * sink; /* keep the loop from being hoisted */
    }
    best = fmin(best, bench_cpu_s() - t0);
  }
  return 2.0 * N * (double)reps / best;
}

static void floor_report(const sweep_out *o, double per_crossing_cpu) {
  bd_vehicle tr = truck40();
  double nv = (double)bd_vehicle_dofs(&tr), nc = (double)tr.n_axles;
  double nloc = nv + (double)tr.n_joints; /* elastic tyres: no tyre multipliers */
  double bridge = (double)o->bridge_steps / (double)o->crossings;
  double approach = (double)o->steps / (double)o->crossings - bridge;
  double flops = approach * step_flops(0, 10, nv, nloc, nc, 0, 41, 2) +
                 bridge * step_flops(1, 10, nv, nloc, nc, nc, 41, 2);
  double rate = machine_rate();
  double floor_s = flops / rate;
  printf("floor: %.0f flops/crossing (%.0f approach + %.0f bridge steps), machine %.2f Gflop/s "
         "(dot product, 1 thread) -> floor %.3f ms/crossing; measured %.3f ms CPU/crossing = "
         "%.1f x the floor\n",
         flops, approach, bridge, 1e-9 * rate, 1e3 * floor_s, 1e3 * per_crossing_cpu,
         per_crossing_cpu / floor_s);
}

/* ---- cases ------------------------------------------------------------ */

static void case_vbi2d(void) {
  double L = 25.0, rho = 18358.0, EI = 3.5e10 * 1.3901;
  bd_bridge b = bd_bridge_simple(L, EI, rho, 0.03);
  bd_modes_params mp = bd_modes_params_default();
  bd_modes *m = NULL;
  bd_response *r = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_modes_solve(&b, &mp, &m, &err) || bd_response_alloc(m, NULL, NULL, 0, &r, &err))
    die("VBI-2D beam", &err);
  bd_vehicle qc;
  if (bd_vehicle_quarter_car(10000.0, 1000.0, 1e6, 1e4, 1e6, 1e4, &qc, &err)) die("qc", &err);
  bd_vbi_vehicle v = bd_vbi_vehicle_default(&qc);
  v.speed = 20.0;
  v.start_x = -10.0;
  bd_vbi_params p = bd_vbi_params_default();
  bd_vbi_result res;
  int n = 200;
  double c0 = bench_cpu_s(), w0 = bench_wall_s();
  for (int k = 0; k < n; k++)
    if (bd_vbi_run(m, r, NULL, &v, 1, &p, NULL, NULL, &res, &err)) die("run", &err);
  double cpu = (bench_cpu_s() - c0) / n, wall = (bench_wall_s() - w0) / n;
  printf("(a) VBI-2D quarter car, 25 m beam, 10 modes, 20 m/s: %.3f ms CPU per crossing "
         "(%.3f ms wall), %zu steps of %.3g s, DAmF %.4f; VBI-2D under GNU Octave about "
         "1.1 s per crossing: %.0f x\n",
         1e3 * cpu, 1e3 * wall, res.steps, res.dt, res.daf.daf_moment, 1.1 / cpu);
  bd_response_free(r);
  bd_modes_free(m);
}

static long peak_rss_kb(void) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

static void run_default(void) {
  case_vbi2d();
  sweep_cfg c = reference_sweep();
  bd_road *roads[MAX_PROFILES] = {NULL};
  roads_build(roads, c.n_profiles);
  sweep_out o;
  sweep(&c, roads, &o);
  print_sweep("(b) reference sweep", &c, &o);
  printf("    wall on %d free cores: about %.2f s (CPU / cores)\n", threads(),
         o.cpu / (double)threads());
  floor_report(&o, o.cpu / (double)o.crossings);
  printf("peak memory: %ld kB (resident, whole program)\n", peak_rss_kb());
  for (size_t k = 0; k < c.n_profiles; k++) bd_road_free(roads[k]);
}

static void run_sweep(int argc, char **argv) {
  sweep_cfg c = reference_sweep();
  if (argc > 2) c.n_modes = (size_t)atoi(argv[2]);
  if (argc > 3) c.n_profiles = (size_t)atoi(argv[3]);
  if (argc > 4) c.step_kmh = atof(argv[4]);
  if (argc > 5 && strcmp(argv[5], "newmark") == 0) c.p.integrator = BD_VBI_NEWMARK;
  if (c.n_profiles < 1 || c.n_profiles > MAX_PROFILES) c.n_profiles = 20;
  if (!(c.step_kmh > 0.0)) c.step_kmh = 1.0;
  c.n_speeds = (size_t)floor(120.0 / c.step_kmh + 1e-9) + 1;
  if (c.n_speeds > MAX_SPEEDS) c.n_speeds = MAX_SPEEDS;
  bd_road *roads[MAX_PROFILES] = {NULL};
  roads_build(roads, c.n_profiles);
  sweep_out o;
  sweep(&c, roads, &o);
  print_sweep("sweep", &c, &o);
  printf("peak memory: %ld kB\n", peak_rss_kb());
  for (size_t k = 0; k < c.n_profiles; k++) bd_road_free(roads[k]);
}

static void run_ref(int argc, char **argv) {
  sweep_cfg c = reference_sweep();
  c.step_kmh = argc > 2 ? atof(argv[2]) : 20.0;
  c.n_profiles = argc > 3 ? (size_t)atoi(argv[3]) : 4;
  if (!(c.step_kmh > 0.0)) c.step_kmh = 20.0;
  if (c.n_profiles < 1 || c.n_profiles > MAX_PROFILES) c.n_profiles = 4;
  if (argc > 4) c.p.steps_per_crossing = (size_t)atoi(argv[4]);
  c.n_speeds = (size_t)floor(120.0 / c.step_kmh + 1e-9) + 1;
  bd_road *roads[MAX_PROFILES] = {NULL};
  roads_build(roads, c.n_profiles);
  sweep_out oe, on, oa;
  sweep(&c, roads, &oe);
  sweep_cfg ca = c; /* the approach by the exact propagator instead */
  ca.p.approach_exact = 1;
  sweep(&ca, roads, &oa);
  sweep_cfg cn = c;
  cn.n_modes = 20;
  cn.p.integrator = BD_VBI_NEWMARK;
  cn.p.bridge_mode_fraction = 0.02;
  /* the approach resolved as finely: h/T = 0.005 of the highest vehicle
   * mode, 1 cm of road per step */
  cn.p.vehicle_mode_fraction = 0.005;
  cn.p.road_resolution = 0.01;
  sweep(&cn, roads, &on);
  print_sweep("exact (default)", &c, &oe);
  print_sweep("exact, exact approach (approach_exact = 1)", &ca, &oa);
  print_sweep("Newmark reference, h/T = 0.02, fine approach", &cn, &on);
  double wa = 0.0;
  for (size_t k = 0; k < c.n_speeds; k++) wa = fmax(wa, fabs(oa.daf_m[k] - on.daf_m[k]));
  printf("largest |mean DAmF difference| with the exact approach: %.2e\n", wa);
  double worst_m = 0.0, worst_w = 0.0;
  printf("speed [km/h]  mean DAmF exact  Newmark   diff      mean DAF_w exact  Newmark   diff\n");
  for (size_t k = 0; k < c.n_speeds; k++) {
    double dm = oe.daf_m[k] - on.daf_m[k], dw = oe.daf_w[k] - on.daf_w[k];
    worst_m = fmax(worst_m, fabs(dm));
    worst_w = fmax(worst_w, fabs(dw));
    printf("%8.0f      %.6f       %.6f  %+.2e  %.6f          %.6f  %+.2e\n",
           10.0 + c.step_kmh * (double)k, oe.daf_m[k], on.daf_m[k], dm, oe.daf_w[k],
           on.daf_w[k], dw);
  }
  printf("largest |mean DAF difference|: moment %.2e, deflection %.2e (target 1e-3)\n", worst_m,
         worst_w);
  for (size_t k = 0; k < c.n_profiles; k++) bd_road_free(roads[k]);
}

/* CPU [s] of what a sweep of k trucks headway apart pays once, not per
 * crossing: the response tables and the group's exact static extremes
 * (bd_response_prepare_static, the work of the sweep's first DAF; 1
 * thread), so that the scaling compares the crossings themselves. */
static double group_static_cpu(size_t n_trucks, double headway) {
  bd_modes *m = span(15.0, 28125.0, 5.655, 0.03, 10);
  bd_vehicle tr = truck40();
  double load[BD_VEHICLE_MAX_AXLES], force[BD_VBI_MAX_CONTACTS], off[BD_VBI_MAX_CONTACTS];
  bd_error err;
  bd_error_init(&err);
  if (bd_vehicle_static_loads(&tr, "truck", load, NULL, &err)) die("loads", &err);
  size_t n = 0;
  for (size_t k = 0; k < n_trucks; k++)
    for (size_t j = 0; j < tr.n_axles; j++) {
      force[n] = load[j];
      off[n++] = headway * (double)k + tr.axle[j].x;
    }
  bd_response *r = NULL;
  bd_response_params rp = bd_response_params_default();
  double c0 = bench_cpu_s();
  if (bd_response_alloc(m, &rp, NULL, 0, &r, &err) ||
      bd_response_prepare_static(r, force, off, n, 1, &err))
    die("static extremes", &err);
  double cpu = bench_cpu_s() - c0;
  bd_response_free(r);
  bd_modes_free(m);
  return cpu;
}

/* CPU per crossing against the modes and the vehicles, with the linear
 * model fitted through the ends and checked in the middle: the issue asks
 * for cost per crossing at most linear in both.  The vehicles: also per
 * crossing without the group's once-per-sweep static extremes (a sweep of
 * 14 crossings pays them once; the reference sweep, 2420). */
static void run_scale(void) {
#ifdef BD_HAVE_OPENMP
  omp_set_num_threads(1);
#endif
  sweep_cfg c = reference_sweep();
  c.n_profiles = 2;
  c.step_kmh = 20.0;
  c.n_speeds = 7;
  bd_road *roads[MAX_PROFILES] = {NULL};
  roads_build(roads, c.n_profiles);
  size_t modes[4] = {5, 10, 20, 40};
  double per[4], steps[3], bsteps[3];
  printf("scaling, 1 thread, 10..130 km/h step 20 x 2 profiles:\n");
  for (int k = 0; k < 4; k++) {
    c.n_modes = modes[k];
    sweep_out o;
    sweep(&c, roads, &o);
    per[k] = o.cpu / (double)o.crossings;
    printf("  %2zu modes: %.3f ms CPU/crossing (%.2f x 5 modes; modes x %.0f)\n", modes[k],
           1e3 * per[k], per[k] / per[0], (double)modes[k] / 5.0);
  }
  double b = (per[3] - per[0]) / 35.0, a = per[0] - 5.0 * b;
  printf("  linear in the modes: %.3f + %.4f n ms per crossing (through 5 and 40 modes); "
         "10 / 20 modes predicted %.3f / %.3f, measured %.3f / %.3f ms\n",
         1e3 * a, 1e3 * b, 1e3 * (a + 10.0 * b), 1e3 * (a + 20.0 * b), 1e3 * per[1],
         1e3 * per[2]);
  c.n_modes = 10;
  size_t trucks[3] = {1, 2, 4};
  double pt[3], px[3], daf4 = 0.0;
  for (int k = 0; k < 3; k++) {
    c.n_trucks = trucks[k];
    sweep_out o;
    sweep(&c, roads, &o);
    double once = group_static_cpu(trucks[k], c.headway);
    pt[k] = o.cpu / (double)o.crossings;
    px[k] = (o.cpu - once) / (double)o.crossings;
    steps[k] = (double)o.steps / (double)o.crossings;
    bsteps[k] = (double)o.bridge_steps / (double)o.crossings;
    daf4 = o.daf_m[3];
    printf("  %zu truck(s) %.0f m apart: %.3f ms CPU/crossing (%.2f x one truck; %.0f steps, "
           "%.0f on the bridge; %.3f us per step, %.2f x one truck's); without the group's "
           "static extremes (%.1f ms once per sweep): %.3f ms (%.2f x one truck)\n",
           trucks[k], c.headway, 1e3 * pt[k], pt[k] / pt[0], steps[k], bsteps[k],
           1e6 * pt[k] / steps[k], (pt[k] / steps[k]) / (pt[0] / steps[0]), 1e3 * once,
           1e3 * px[k], px[k] / px[0]);
  }
  c.n_trucks = 4; /* the same convoy on the single clock (bd_vbi_params.multirate = 0) */
  c.p.multirate = 0;
  sweep_out o1;
  sweep(&c, roads, &o1);
  double p1 = (o1.cpu - group_static_cpu(4, c.headway)) / (double)o1.crossings;
  printf("  4 trucks on the single clock (multirate 0): %.3f ms CPU/crossing without the static "
         "extremes (%.2f x one truck; %.0f steps); mean DAmF at %.0f km/h %.6f, multirate "
         "%.6f\n",
         1e3 * p1, p1 / px[0], (double)o1.steps / (double)o1.crossings, 10.0 + 20.0 * 3.0,
         o1.daf_m[3], daf4);
  c.p.multirate = 1;
  double s1 = pt[0] / steps[0], s4 = pt[2] / steps[2], bv = (s4 - s1) / 3.0;
  printf("  linear in the vehicles: %.3f + %.3f k us per step (through 1 and 4 trucks); 2 trucks "
         "predicted %.3f, measured %.3f us; the convoy takes %.2f x the steps of one truck "
         "(those of the own clocks off the bridge included)\n",
         1e6 * (s1 - bv), 1e6 * bv, 1e6 * (s1 + bv), 1e6 * pt[1] / steps[1], steps[2] / steps[0]);
  for (size_t k = 0; k < c.n_profiles; k++) bd_road_free(roads[k]);
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off();
  const char *mode = argc > 1 ? argv[1] : "";
  if (strcmp(mode, "sweep") == 0) run_sweep(argc, argv);
  else if (strcmp(mode, "ref") == 0) run_ref(argc, argv);
  else if (strcmp(mode, "scale") == 0) run_scale();
  else run_default();
  return 0;
}
