/* bench_vbi.c - crossings per second of the VBI solver.
 *
 * (a) sprung mass (kappa 0.2, phi 0.7) on a 20 m simple span, 5 modes, flat
 *     road, 20 m/s;
 * (b) the 40 t 5-axle truck (rules/vehicles/truck5-40t.json) on the 15 m slab
 *     of [GonzalezSchmidt2017] (f1 = 5.655 Hz, 3%), 10 modes, ISO class A
 *     road with a 100 m approach: the sweep 10..130 km/h in 1 km/h steps x
 *     20 profiles (2420 crossings, the figure), OpenMP over crossings.
 * Usage: bench_vbi [n_modes_b] [profiles] [bridge_mode_fraction] [speed_step_kmh]
 *        (defaults 10, 20, the bd_vbi_params default, 1)
 */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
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

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The library truck (the same data the CLI uses). */
static int truck40(bd_vehicle *v, bd_error *err) {
  char name[128];
  return bd_vehicle_io_load(BD_SOURCE_DIR "/rules/vehicles/truck5-40t.json", v, name, sizeof name,
                            err) == BD_OK;
}

static int setup(double L, double mass, double f1, double zeta, size_t nm, bd_modes **m,
                 bd_error *err) {
  double EI = mass * pow(2.0 * L * L * f1 / 3.141592653589793, 2.0);
  bd_bridge b = bd_bridge_simple(L, EI, mass, zeta);
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = nm;
  return bd_modes_solve(&b, &mp, m, err) == BD_OK;
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off();
  size_t nm_b = argc > 1 ? (size_t)atoi(argv[1]) : 10;
  size_t nprof = argc > 2 ? (size_t)atoi(argv[2]) : 20;
  double frac = argc > 3 ? atof(argv[3]) : bd_vbi_params_default().bridge_mode_fraction;
  double step_kmh = argc > 4 ? atof(argv[4]) : 1.0;
  if (!(step_kmh > 0.0)) step_kmh = 1.0;
  bd_error err;
  bd_error_init(&err);
  bd_response_params rp = bd_response_params_default();

  /* (a) */
  bd_modes *ma = NULL;
  bd_response *ra = NULL;
  if (!setup(20.0, 5000.0, 4.0, 0.02, 5, &ma, &err) ||
      bd_response_alloc(ma, &rp, NULL, 0, &ra, &err)) {
    fprintf(stderr, "setup: %s\n", err.message);
    return 1;
  }
  bd_vehicle sm;
  bd_vehicle_sprung_mass(0.2 * 1e5, 0.7 * 4.0, 0.02, &sm, &err);
  bd_vbi_vehicle va = bd_vbi_vehicle_default(&sm);
  bd_vbi_params p = bd_vbi_params_default();
  bd_vbi_result res;
  int n_a = 200;
  double t0 = now();
  for (int k = 0; k < n_a; k++)
    if (bd_vbi_run(ma, ra, NULL, &va, 1, &p, NULL, NULL, &res, &err)) {
      fprintf(stderr, "run: %s\n", err.message);
      return 1;
    }
  double ta = now() - t0;
  printf("(a) sprung mass, 20 m, 5 modes: %.1f crossings/s (%zu steps, dt %.3g s, DAF %.4f)\n",
         n_a / ta, res.steps, res.dt, res.daf.daf_moment);

  /* (b) */
  bd_modes *mb = NULL;
  if (!setup(15.0, 28125.0, 5.655, 0.03, nm_b, &mb, &err)) {
    fprintf(stderr, "setup: %s\n", err.message);
    return 1;
  }
  bd_vehicle tr;
  if (!truck40(&tr, &err)) {
    fprintf(stderr, "truck: %s\n", err.message);
    return 1;
  }
  int n_speeds = (int)floor(120.0 / step_kmh + 1e-9) + 1;
  /* the profiles are built once and shared by all speeds (read-only, as in
   * the simulation driver); their build time is reported apart */
  bd_road *roads[64] = {NULL};
  if (nprof > 64) nprof = 64;
  double tr0 = now();
  for (size_t k = 0; k < nprof; k++) {
    bd_road_params rdp = bd_road_params_default();
    rdp.bridge_length = 15.0;
    rdp.exit_length = 20.0;
    rdp.iso_class = 'A';
    rdp.seed = 7;
    if (bd_road_build(&rdp, k, &roads[k], &err)) {
      fprintf(stderr, "road: %s\n", err.message);
      return 1;
    }
  }
  double t_roads = now() - tr0;
  size_t n_b = (size_t)n_speeds * nprof, steps_total = 0;
  double daf_sum = 0.0;
  int fail = 0;
  t0 = now();
#ifdef BD_HAVE_OPENMP
#pragma omp parallel reduction(+ : steps_total, daf_sum, fail)
#endif
  {
    bd_response *rb = NULL;
    bd_error e2;
    bd_error_init(&e2);
    if (bd_response_alloc(mb, &rp, NULL, 0, &rb, &e2)) fail++;
#ifdef BD_HAVE_OPENMP
#pragma omp for schedule(dynamic)
#endif
    for (size_t i = 0; i < n_b; i++) {
      if (!rb) continue;
      size_t prof = i % nprof;
      double kmh = 10.0 + step_kmh * (double)(i / nprof);
      const bd_road *road = roads[prof];
      bd_vbi_result r;
      bd_vbi_vehicle vb = bd_vbi_vehicle_default(&tr);
      vb.speed = kmh / 3.6;
      bd_vbi_params pb = bd_vbi_params_default();
      pb.bridge_mode_fraction = frac;
      if (bd_vbi_run(mb, rb, road, &vb, 1, &pb, NULL, NULL, &r, &e2)) fail++;
      steps_total += r.steps;
      daf_sum += r.daf.daf_moment;
    }
    bd_response_free(rb);
  }
  double tb = now() - t0;
  int threads = 1;
#ifdef BD_HAVE_OPENMP
  threads = omp_get_max_threads();
#endif
  printf("(b) 5-axle truck, 15 m, %zu modes (mode fraction %.3g), 100 m approach, class A, "
         "10-130 km/h step %.3g km/h x %zu profiles: %zu crossings in %.2f s wall on %d "
         "thread(s) = %.1f crossings/s (%.0f steps/crossing, mean DAmF %.5f)%s\n",
         nm_b, frac, step_kmh, nprof, n_b, tb, threads, (double)n_b / tb,
         (double)steps_total / (double)n_b, daf_sum / (double)n_b, fail ? " FAILURES" : "");
  printf("    (+ %.2f s to build the %zu road profiles once)\n", t_roads, nprof);
  for (size_t k = 0; k < nprof; k++) bd_road_free(roads[k]);
  bd_response_free(ra);
  bd_modes_free(ma);
  bd_modes_free(mb);
  return fail ? 1 : 0;
}
