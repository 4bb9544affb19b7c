/* test_vbi_multirate.c - own clocks for the vehicles off the loaded bridge
 * (bd_vbi_params.multirate, vbi_multirate.c).
 *
 * The multirate run advances a convoy's trucks that are wholly off the
 * bridge at the approach step (the vehicle rule) instead of the bridge
 * step; the single-clock run (multirate = 0) is the reference.  The only
 * difference between the two is the vehicle step of a truck while it is
 * off the bridge: the Newmark vehicle step a single truck takes on its
 * approach anyway, so the state it enters the bridge with differs by that
 * step's discretisation error.  The tolerance on a DAF is therefore the
 * issue's accuracy target for a DAF, 1e-3 (the mean DAFs of the default
 * integrator against the fine Newmark reference already agree to 5e-5, see
 * README "Performance"); the measured differences are printed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "bridgedyn/input.h"
#include "bridgedyn/model.h"
#include "bridgedyn/sim.h"
#include "core/vbi_internal.h" /* bd_vbi_event_add */
#undef PI                      /* vbi_internal.h's and the fixture's: the same value */
#include "vbi_fixture.h"

#define N_TRUCKS 4

/* The bench's convoy (bench_vbi scale): 4 x 40 t trucks 30 m apart on the
 * 15 m slab, class-A road profile `profile`, optionally a bump on the
 * approach where the trailing trucks pass it on their own clock. */
static int convoy(const bridge_t *b, double kmh, size_t profile, int multirate, int bump,
                  bd_vbi_result *res) {
  bd_road_params rp = bd_road_params_default();
  rp.bridge_length = 15.0;
  rp.exit_length = 20.0;
  rp.iso_class = 'A';
  rp.seed = 7;
  bd_road_feature f = bd_road_feature_bump(-20.0, 0.05, 2.0);
  if (bump) {
    rp.features = &f;
    rp.n_features = 1;
  }
  bd_road *road = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_road_build(&rp, profile, &road, &err) != BD_OK) {
    printf("FAIL: road: %s\n", err.message);
    return 0;
  }
  bd_vehicle tr = truck40();
  bd_vbi_vehicle v[N_TRUCKS];
  for (size_t k = 0; k < N_TRUCKS; k++) {
    v[k] = bd_vbi_vehicle_default(&tr);
    v[k].speed = kmh / 3.6;
    v[k].start_x = -100.0 - 30.0 * (double)k;
  }
  bd_vbi_params p = bd_vbi_params_default();
  p.multirate = multirate;
  int ok = run(b, road, v, N_TRUCKS, &p, NULL, NULL, res);
  bd_road_free(road);
  return ok;
}

/* The largest change of one truck's axle force ratios over the speeds kmh
 * and two profiles when its approach is stepped at the bridge step (dt
 * fixed to it) instead of the vehicle rule: the accuracy of a force ratio
 * that a single truck has already, and the change the own clocks make to a
 * convoy's trailing trucks (in reverse). */
static double approach_step_effect(const bridge_t *b, const double *kmh, int n) {
  bd_road_params rp = bd_road_params_default();
  rp.bridge_length = 15.0;
  rp.exit_length = 20.0;
  rp.iso_class = 'A';
  rp.seed = 7;
  bd_vehicle tr = truck40();
  double worst = 0.0;
  for (int i = 0; i < n; i++)
    for (size_t prof = 0; prof < 2; prof++) {
      bd_road *road = NULL;
      bd_error err;
      bd_error_init(&err);
      if (bd_road_build(&rp, prof, &road, &err) != BD_OK) continue;
      bd_vbi_vehicle v = bd_vbi_vehicle_default(&tr);
      v.speed = kmh[i] / 3.6;
      bd_vbi_params p = bd_vbi_params_default();
      bd_vbi_result a, s;
      if (run(b, road, &v, 1, &p, NULL, NULL, &a)) {
        p.dt = a.dt;
        if (run(b, road, &v, 1, &p, NULL, NULL, &s))
          for (size_t c = 0; c < a.n_contacts; c++)
            worst = fmax(worst, fabs(a.force_ratio[c] - s.force_ratio[c]));
      }
      bd_road_free(road);
    }
  return worst;
}

/* Multirate against the single clock: DAFs within 1e-3 (file comment), the
 * axles' force ratios on the bridge within twice what the approach step
 * changes for one truck (approach_step_effect); the multirate path ran (its own
 * steps are counted, so the step counts differ). */
static void test_against_single_clock(void) {
  bridge_t b = make_bridge(15.0, 28125.0, 5.655, 0.03, 10);
  double kmh[3] = {30.0, 70.0, 110.0}, worst_daf = 0.0, worst_ratio = 0.0;
  for (int i = 0; i < 3; i++)
    for (size_t prof = 0; prof < 2; prof++) {
      bd_vbi_result a, s;
      if (!convoy(&b, kmh[i], prof, 1, 0, &a) || !convoy(&b, kmh[i], prof, 0, 0, &s)) {
        bd_test(0, "convoy runs at %g km/h", kmh[i]);
        continue;
      }
      double dm = fabs(a.daf.daf_moment - s.daf.daf_moment);
      double dw = fabs(a.daf.daf_deflection - s.daf.daf_deflection);
      worst_daf = fmax(worst_daf, fmax(dm, dw));
      for (size_t c = 0; c < a.n_contacts; c++)
        worst_ratio = fmax(worst_ratio, fabs(a.force_ratio[c] - s.force_ratio[c]));
      bd_test(a.steps != s.steps, "%g km/h, profile %zu: own clocks ran (%zu steps, single clock %zu)",
              kmh[i], prof, a.steps, s.steps);
      bd_test_abs(a.daf.daf_moment, s.daf.daf_moment, 1e-3,
                  "%g km/h, profile %zu: DAmF multirate %.6f, single clock %.6f", kmh[i], prof,
                  a.daf.daf_moment, s.daf.daf_moment);
      bd_test_abs(a.daf.daf_deflection, s.daf.daf_deflection, 1e-3,
                  "%g km/h, profile %zu: deflection DAF multirate %.6f, single clock %.6f",
                  kmh[i], prof, a.daf.daf_deflection, s.daf.daf_deflection);
    }
  double own = approach_step_effect(&b, kmh, 3);
  bd_test(worst_ratio <= 2.0 * own, "largest axle force ratio change %.2e (<= 2 x %.2e, what the "
          "approach step changes for one truck)", worst_ratio, own);
  printf("  largest DAF change %.2e, largest force ratio change %.2e\n", worst_daf, worst_ratio);
  free_bridge(&b);
}

/* The first contact loss of vehicle k in r, or -1 (none listed). */
static double first_loss(const bd_vbi_result *r, size_t k) {
  size_t n = r->n_contact_loss < BD_VBI_MAX_EVENTS ? r->n_contact_loss : BD_VBI_MAX_EVENTS;
  for (size_t e = 0; e < n; e++)
    if (r->contact_loss[e].vehicle == k) return r->contact_loss[e].t;
  return -1.0;
}

/* A bump 20 m before the bridge: the trailing trucks cross it on their own
 * clocks.  Their losses are reported, in time order, with the vehicle; each
 * truck's first one at the time of the single clock's to the event
 * location's accuracy over the vehicle step, a quarter of that 4 ms step
 * (1e-3 s; the wheel leaves the bump at
 * the same place; what follows, the bounces of the airborne axle, depends
 * on the step, so their count is not compared). */
static void test_events(void) {
  bridge_t b = make_bridge(15.0, 28125.0, 5.655, 0.03, 10);
  bd_vbi_result a, s;
  if (convoy(&b, 90.0, 0, 1, 1, &a) && convoy(&b, 90.0, 0, 0, 1, &s)) {
    size_t n = a.n_contact_loss < BD_VBI_MAX_EVENTS ? a.n_contact_loss : BD_VBI_MAX_EVENTS;
    int sorted = 1;
    for (size_t e = 1; e < n; e++) sorted &= a.contact_loss[e].t >= a.contact_loss[e - 1].t;
    bd_test(sorted, "the %zu losses are listed in time order", a.n_contact_loss);
    for (size_t k = 0; k < N_TRUCKS; k++) {
      double ta = first_loss(&a, k), ts = first_loss(&s, k);
      bd_test(ta >= 0.0 && ts >= 0.0, "truck %zu loses contact on the bump", k);
      bd_test_abs(ta, ts, 1e-3, "truck %zu: first loss at %.5f s (single clock %.5f s)", k, ta, ts);
    }
  }
  free_bridge(&b);
}

/* The event list keeps the first BD_VBI_MAX_EVENTS in time order whatever
 * the order they are reported in (own clocks report late). */
static void test_event_list(void) {
  bd_vbi_result r;
  memset(&r, 0, sizeof r);
  for (size_t i = 0; i < BD_VBI_MAX_EVENTS + 6; i++) {
    bd_vbi_event ev = {(double)((i * 37) % (BD_VBI_MAX_EVENTS + 6)), 0.0, i, 0};
    bd_vbi_event_add(&r, &ev);
  }
  int ok = 1;
  for (size_t i = 0; i < BD_VBI_MAX_EVENTS; i++) ok &= r.contact_loss[i].t == (double)i;
  bd_test_int((long)r.n_contact_loss, BD_VBI_MAX_EVENTS + 6, "every event counted");
  bd_test(ok, "the list holds the earliest %d in time order", BD_VBI_MAX_EVENTS);
}

/* A multi-vehicle sweep (examples/convoy-two-lanes.json on the class-A road
 * of examples/truck5-slab15-iso-a.json) gives the same results bit for bit
 * with 1 and 2 threads. */
static void test_threads(void) {
  static bd_model md, iso;
  bd_error err;
  bd_error_init(&err);
  if (bd_input_load("examples/convoy-two-lanes.json", &md, &err) != BD_OK ||
      bd_input_load("examples/truck5-slab15-iso-a.json", &iso, &err) != BD_OK) {
    bd_test(0, "examples load (%s %s)", err.where, err.message);
    return;
  }
  md.road = iso.road;
  md.road.n_profiles = 3;
  md.analysis.n_modes = 5;
  md.analysis.convergence_check = 0;
  bd_modes *modes = NULL;
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = md.analysis.n_modes;
  bd_sim_speed *r[2] = {calloc(md.speeds.n, sizeof **r), calloc(md.speeds.n, sizeof **r)};
  bd_sim_summary sum[2];
  bd_status st = r[0] && r[1] ? bd_modes_solve(&md.bridge, &mp, &modes, &err) : BD_ERR_NOMEM;
  for (int t = 0; t < 2 && st == BD_OK; t++) {
    bd_sim_options o = bd_sim_options_default();
    o.threads = t + 1;
    st = bd_sim_run(&md, modes, &o, r[t], &sum[t], &err);
  }
  bd_test_int(st, BD_OK, "the convoy sweeps run (%s %s)", err.where, err.message);
  for (size_t k = 0; st == BD_OK && k < md.speeds.n; k++)
    bd_test(r[0][k].daf_moment.mean == r[1][k].daf_moment.mean &&
                r[0][k].daf_moment.sd == r[1][k].daf_moment.sd &&
                r[0][k].daf_deflection.mean == r[1][k].daf_deflection.mean &&
                r[0][k].max_force_ratio == r[1][k].max_force_ratio,
            "speed %zu: the same DAFs (%.9f) with 1 and 2 threads", k,
            r[0][k].daf_moment.mean);
  bd_modes_free(modes);
  free(r[0]);
  free(r[1]);
}

int main(void) {
  gsl_set_error_handler_off();
  test_against_single_clock();
  test_events();
  test_event_list();
  test_threads();
  return bd_test_summary();
}
