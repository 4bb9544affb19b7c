/* test_vbi_deck.c - the interaction solver on decks with width (vbi_deck.h).
 *
 * Properties (no published number needed):
 *  - beam_torsion with zero eccentricity (vehicle on the axis, one wheel
 *    line or two symmetric ones) is model A, the beam: the bending modal
 *    coordinates and the tyre forces of every step agree with bd_vbi_run on
 *    the beam (observed: bit for bit; checked to 1e-9 relative, room for
 *    round-off of the larger coupled solve: the torsion modes get no force);
 *  - an eccentric vehicle on beam_torsion twists the deck (torsion
 *    coordinates nonzero) and the mean of the two wheel lines' modal values
 *    is what the solver sees (a wheel line pair at +-y drives no torsion).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "bridgedyn/deck_modes.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/plate.h"
#include "bridgedyn/response.h"
#include "bridgedyn/road.h"
#include "bridgedyn/vbi.h"
#include "bridgedyn/vbi_deck.h"
#include "bridgedyn/vehicle.h"
#include "gupta1980.h"
#include "harness.h"

#define MAXS 20000

static void die(const char *what, const bd_error *err) {
  printf("FAIL: %s: %s: %s\n", what, err->where, err->message);
  exit(1);
}

/* Recorded history: the modal coordinates and the first tyre force. */
typedef struct {
  size_t n, nm;
  double t[MAXS], F[MAXS];
  double *q; /* MAXS x nm */
} hist_t;

static void record(void *ctx, const bd_vbi_state *s) {
  hist_t *h = ctx;
  if (h->n >= MAXS) return;
  h->t[h->n] = s->t;
  h->F[h->n] = s->force[0];
  memcpy(h->q + h->n * h->nm, s->q, h->nm * sizeof *s->q);
  h->n++;
}

static void test_axis_is_beam(void) {
  bd_error err;
  bd_error_init(&err);
  bd_bridge bt = gupta_model_b(), beam = bt;
  beam.type = BD_DECK_BEAM;
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = 3; /* model A: 3 bending modes */
  bd_modes *m = NULL;
  bd_deck_modes *d = NULL;
  bd_response *r = NULL;
  bd_response_params rp = bd_response_params_default();
  if (bd_modes_solve(&beam, &mp, &m, &err)) die("beam modes", &err);
  mp.n_modes = 7; /* model B: the same 3 bending modes and 4 torsion modes (the 4th,
                   * 19.8 Hz, lies below the 3rd bending mode) */
  if (bd_deck_modes_solve(&bt, &mp, &d, &err)) die("deck modes", &err);
  if (bd_response_alloc(m, &rp, NULL, 0, &r, &err)) die("response", &err);
  bd_road *road = gupta_ramp_road(0.02743, 18.288);
  bd_vbi_vehicle v = gupta_vbi_hs20(9.144, 1);
  bd_vbi_params p = bd_vbi_params_default();
  static hist_t hb, hd;
  hb.nm = bd_modes_count(m);
  hd.nm = bd_deck_modes_count(d);
  hb.q = calloc(MAXS * hb.nm, sizeof(double));
  hd.q = calloc(MAXS * hd.nm, sizeof(double));
  bd_vbi_result rb, rd;
  if (bd_vbi_run(m, r, road, &v, 1, &p, record, &hb, &rb, &err)) die("beam run", &err);
  for (int lines = 1; lines <= 2; lines++) {
    hd.n = 0;
    v.track = lines == 2 ? 1.8 : 0.0;
    if (bd_vbi_deck_crossing(d, road, &v, 1, &p, record, &hd, &rd, &err)) die("deck run", &err);
    bd_test_int((long)hd.n, (long)hb.n, "%d line(s): same number of steps", lines);
    double qmax = 0.0, dq = 0.0, dF = 0.0, qt = 0.0, Fmax = 0.0;
    for (size_t k = 0; k < hb.n && k < hd.n; k++) {
      for (size_t i = 0; i < hd.nm; i++) {
        const double qd = hd.q[k * hd.nm + i];
        if (bd_deck_modes_kind(d, i) == BD_MODE_TORSION) {
          qt = fmax(qt, fabs(qd));
          continue;
        }
        size_t nb;
        bd_deck_modes_order(d, i, &nb, NULL);
        double qb = hb.q[k * hb.nm + nb - 1];
        qmax = fmax(qmax, fabs(qb));
        dq = fmax(dq, fabs(qd - qb));
      }
      Fmax = fmax(Fmax, fabs(hb.F[k]));
      dF = fmax(dF, fabs(hd.F[k] - hb.F[k]));
    }
    bd_test_rel(dq / qmax, 0.0, 1e-9, "%d line(s) on the axis: bending coordinates = beam's "
                                      "(max diff / max |q|)", lines);
    bd_test_rel(dF / Fmax, 0.0, 1e-9, "%d line(s) on the axis: tyre force = beam's", lines);
    bd_test_abs(qt, 0.0, 0.0, "%d line(s) on the axis: no torsion", lines);
    bd_test_rel(rd.t_end, rb.t_end, 1e-12, "%d line(s): same end time (braking)", lines);
  }
  /* eccentric: the torsion modes respond */
  v.track = 0.0;
  v.y = 0.167 * 0.5 * 9.144;
  hd.n = 0;
  if (bd_vbi_deck_crossing(d, road, &v, 1, &p, record, &hd, &rd, &err)) die("deck run", &err);
  double qt = 0.0;
  for (size_t k = 0; k < hd.n; k++)
    for (size_t i = 0; i < hd.nm; i++)
      if (bd_deck_modes_kind(d, i) == BD_MODE_TORSION) qt = fmax(qt, fabs(hd.q[k * hd.nm + i]));
  bd_test(qt > 0.0, "eccentric vehicle twists the deck (max |q_torsion| = %g)", qt);
  free(hb.q);
  free(hd.q);
  bd_road_free(road);
  bd_response_free(r);
  bd_modes_free(m);
  bd_deck_modes_free(d);
}

/* ---- responses: DAFs on the deck against the beam ------------------- */

#define NP 41 /* points along the span, as the beam's 40 sections per span */

/* DAmF of deflection and moment of one crossing on the deck b at points
 * (x_k, y_pt) (n_modes modes, n_terms Levy terms for the plate). */
static int deck_vbi(const bd_bridge *b, size_t n_modes, const bd_vbi_vehicle *v,
                    const bd_road *road, double y_pt, bd_vbi_deck_result *out) {
  bd_error err;
  bd_error_init(&err);
  double L = bd_bridge_length(b), lines[2];
  bd_load_point pts[NP];
  for (int k = 0; k < NP; k++) pts[k] = (bd_load_point){L * k / (NP - 1.0), y_pt};
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = n_modes;
  bd_deck_modes *d = NULL;
  bd_deck_static *s = NULL;
  bd_deck_resp *r = NULL;
  bd_deck_static_params sp = bd_deck_static_params_default();
  sp.moments = 1;
  bd_deck_vehicle dv;
  bd_vbi_params p = bd_vbi_params_default();
  p.road_resolution = 0.005; /* the 27 mm ramp, as test_slow_vbi.c */
  int ok = bd_vbi_deck_vehicle(v, &dv, &err) == BD_OK;
  size_t nl = bd_deck_vehicle_lines(&dv, lines);
  ok = ok && bd_deck_modes_solve(b, &mp, &d, &err) == BD_OK &&
       bd_deck_static_alloc(b, pts, NP, lines, nl, &sp, &s, &err) == BD_OK &&
       bd_deck_resp_alloc(d, s, pts, NP, &dv, 4001, 0.0, 1, &r, &err) == BD_OK &&
       bd_vbi_deck_run(d, r, road, v, &p, out, &err) == BD_OK;
  if (!ok) printf("  deck run: %s: %s\n", err.where, err.message);
  bd_deck_resp_free(r);
  bd_deck_static_free(s);
  bd_deck_modes_free(d);
  return ok;
}

/* The beam's DAFs (vbi.h with response.h, 40 sections). */
static int beam_vbi(const bd_bridge *b, size_t n_modes, const bd_vbi_vehicle *v,
                    const bd_road *road, bd_daf *out) {
  bd_error err;
  bd_error_init(&err);
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = n_modes;
  bd_modes *m = NULL;
  bd_response *r = NULL;
  bd_response_params rp = bd_response_params_default();
  rp.sections_per_span = NP - 1;
  bd_vbi_params p = bd_vbi_params_default();
  p.road_resolution = 0.005;
  bd_vbi_result res;
  int ok = bd_modes_solve(b, &mp, &m, &err) == BD_OK &&
           bd_response_alloc(m, &rp, NULL, 0, &r, &err) == BD_OK &&
           bd_vbi_run(m, r, road, v, 1, &p, NULL, NULL, &res, &err) == BD_OK;
  if (!ok) printf("  beam run: %s: %s\n", err.where, err.message);
  *out = res.daf;
  bd_response_free(r);
  bd_modes_free(m);
  return ok;
}

static bd_vbi_vehicle gupta_vehicle(double speed, int brake) { return gupta_vbi_hs20(speed, brake); }

/* DAFs within tol x (DAF - 1) of the beam's: the increment is what matters. */
static void check_daf(const char *what, double obs, double beam, double tol) {
  bd_test(fabs(obs - beam) <= tol * (beam - 1.0), "%s: DAmF %.6f vs the beam's %.6f (tol %g of "
                                                  "DAF - 1)", what, obs, beam, tol);
}

static void test_daf_axis_is_beam(void) {
  bd_bridge bt = gupta_model_b(), beam = bt;
  beam.type = BD_DECK_BEAM;
  bd_road *road = gupta_ramp_road(0.02743, 18.288);
  for (int brake = 0; brake <= 1; brake++) {
    bd_vbi_vehicle v = gupta_vehicle(brake ? 9.144 : 12.192, brake);
    bd_vbi_deck_result dr;
    bd_daf br;
    if (!deck_vbi(&bt, 7, &v, road, 0.0, &dr) || !beam_vbi(&beam, 3, &v, road, &br)) {
      bd_test(0, "runs");
      continue;
    }
    /* the deck's static part is interpolated in 4001-point tables, the beam's exact:
     * 1e-3 of the increment */
    check_daf(brake ? "axis, braking: deflection" : "axis, ramp: deflection", dr.deflection.daf,
              br.daf_deflection, 1e-3);
    check_daf(brake ? "axis, braking: moment" : "axis, ramp: moment", dr.moment.daf,
              br.daf_moment, 1e-3);
    bd_test_rel(dr.moment.static_max, br.static_max_moment, 1e-6,
                "axis: static maximum moment = the beam's exact one [N m]");
  }
  bd_road_free(road);
}

/* A plate with very large Dy and torsional rigidity is the beam
 * (EI = Dx b, m = rho b): its modes (m, 1) are uniform across, Mx = M / b. */
static void test_stiff_plate_is_beam(void) {
  bd_bridge p = bd_bridge_simple(18.288, 2.2095e8 * 9.144, 660.21 * 9.144, 0.02);
  bd_bridge beam = p;
  p.type = BD_DECK_PLATE;
  p.width = 9.144;
  p.plate = (bd_plate_props){2.2095e8, 1.242e7 * 1e4, 0.0, 2.6193e7 * 1e4, 660.21};
  bd_road *road = gupta_ramp_road(0.02743, 18.288);
  bd_vbi_vehicle v = gupta_vehicle(12.192, 0);
  v.track = 1.8;
  bd_vbi_deck_result dr;
  bd_daf br;
  if (deck_vbi(&p, 3, &v, road, 0.0, &dr) && beam_vbi(&beam, 3, &v, road, &br)) {
    check_daf("stiff plate -> beam: deflection", dr.deflection.daf, br.daf_deflection, 0.01);
    check_daf("stiff plate -> beam: moment Mx", dr.moment.daf, br.daf_moment, 0.01);
    bd_test_rel(dr.moment.static_max * 9.144, br.static_max_moment, 2e-3,
                "stiff plate -> beam: static Mx x width = the beam's moment");
  } else {
    bd_test(0, "runs");
  }
  bd_road_free(road);
}

/* [GuptaTraillNash1980] model C, the orthotropic plate. */
static bd_bridge gupta_plate(void) {
  bd_bridge p = bd_bridge_simple(18.288, 2.2095e8 * 9.144, 660.21 * 9.144, 0.02);
  p.type = BD_DECK_PLATE;
  p.width = 9.144;
  p.plate = (bd_plate_props){2.2095e8, 1.242e7, 0.0, 2.6193e7, 660.21};
  return p;
}

/* The static Mx surface (deck_static.h, tabulated Green functions) against
 * the Levy series evaluated point by point (plate.h bd_plate_static, its own
 * transverse solve per term) with 800 terms: away from the load's line the
 * terms decay like exp(-k_m |y - ys|), so 200 terms agree to 1e-6; the
 * deflection too. */
static void test_static_mx_levy(void) {
  bd_bridge p = gupta_plate();
  bd_error err;
  bd_error_init(&err);
  bd_load_point pts[3] = {{9.144, 0.0}, {4.572, 1.5}, {12.0, -3.0}};
  double line = 0.9145;
  bd_deck_static_params sp = bd_deck_static_params_default();
  sp.moments = 1;
  bd_deck_static *s = NULL;
  if (bd_deck_static_alloc(&p, pts, 3, &line, 1, &sp, &s, &err)) die("static", &err);
  const double xs[3] = {9.144, 7.0, 13.5};
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++) {
      double w, mx;
      if (bd_plate_static(&p, 40, 800, pts[i], (bd_load_point){xs[k], line}, &w, &mx, &err))
        die("levy", &err);
      bd_test_rel(bd_deck_static_moment(s, (size_t)i, 0, xs[k]), mx, 1e-6,
                  "static Mx at (%.3f, %.3f) under a unit force at (%.3f, %.4f) = Levy series "
                  "[N m/m per N]", pts[i].x, pts[i].y, xs[k], line);
      bd_test_rel(bd_deck_static_eval(s, (size_t)i, 0, xs[k]), w, 1e-6,
                  "static w at the same = Levy series [m/N]");
    }
  bd_deck_static_free(s);
}

/* The recording skips the points that cannot govern (deck_resp.c record):
 * the DAFs must be those of evaluating every point at every instant.  A
 * synthetic crossing (axle forces varying +-20 %, modal coordinates
 * oscillating) on the plate, brute force from the public
 * functions (static part from the same tables, summed in another order:
 * 1e-12 relative; the governing points exactly). */
static void test_record_skip_exact(void) {
  bd_bridge p = gupta_plate();
  bd_error err;
  bd_error_init(&err);
  enum { NXP = 21, NYP = 5, NPT = NXP * NYP, NSTEP = 600 };
  bd_load_point pts[NPT];
  for (int i = 0; i < NXP; i++)
    for (int j = 0; j < NYP; j++)
      pts[i * NYP + j] = (bd_load_point){18.288 * i / (NXP - 1.0), -4.0 + 2.0 * j};
  bd_deck_vehicle v = {2, {1.42336e5, 1.42336e5}, {0.0, 4.267}, 1.0, 1.8};
  double lines[2];
  size_t nl = bd_deck_vehicle_lines(&v, lines);
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = 5;
  bd_deck_modes *d = NULL;
  bd_deck_static *s = NULL;
  bd_deck_resp *r = NULL;
  bd_deck_static_params sp = bd_deck_static_params_default();
  sp.moments = 1;
  if (bd_deck_modes_solve(&p, &mp, &d, &err) ||
      bd_deck_static_alloc(&p, pts, NPT, lines, nl, &sp, &s, &err) ||
      bd_deck_resp_alloc(d, s, pts, NPT, &v, 2001, 0.0, 1, &r, &err))
    die("record set-up", &err);
  size_t nm = bd_deck_modes_count(d);
  static double best[2][NPT];
  for (int e = 0; e < 2; e++)
    for (int i = 0; i < NPT; i++) best[e][i] = -HUGE_VAL;
  bd_deck_resp_reset(r);
  double end = 18.288 + 4.267, phi[BD_MAX_MODES], f[BD_MAX_MODES], q[BD_MAX_MODES];
  for (int k = 0; k <= NSTEP; k++) {
    double t = (double)k / NSTEP, x[2], F[2];
    for (int j = 0; j < 2; j++) {
      x[j] = end * t - v.offset[j];
      F[j] = v.load[j] * (1.0 + 0.2 * sin(37.0 * t + 1.3 * j));
    }
    bd_deck_resp_modal_forces(r, 2, x, F, phi, f);
    for (size_t m = 0; m < nm; m++) {
      double om = bd_deck_modes_omega(d, m);
      q[m] = f[m] / (om * om) * (1.0 + 0.3 * sin(om * 3.0 * t + (double)m));
    }
    bd_deck_resp_record(r, q, f, 2, x, F);
    for (int e = 0; e < 2; e++)
      for (int i = 0; i < NPT; i++) {
        double tot = bd_deck_resp_static(r, (bd_deck_effect)e, (size_t)i, 2, x, F);
        const double *sh = bd_deck_resp_shape(r, (bd_deck_effect)e, (size_t)i);
        for (size_t m = 0; m < nm; m++) {
          double om = bd_deck_modes_omega(d, m);
          tot += sh[m] * (q[m] - f[m] / (om * om));
        }
        if (tot > best[e][i]) best[e][i] = tot;
      }
  }
  for (int e = 0; e < 2; e++) {
    bd_deck_daf o;
    if (bd_deck_resp_daf(r, (bd_deck_effect)e, &o, &err)) die("daf", &err);
    size_t ib = 0;
    for (int i = 1; i < NPT; i++)
      if (best[e][i] > best[e][ib]) ib = (size_t)i;
    bd_test_rel(o.dynamic_max, best[e][ib], 1e-12, "%s: the skipping recording's maximum = "
                "every point's", e ? "Mx" : "w");
    bd_test_int((long)o.point_dynamic, (long)ib, "%s: the same governing point", e ? "Mx" : "w");
    bd_test_rel(o.dynamic_at, best[e][o.point_static], 1e-12,
                "%s: the value at the point of the largest static maximum", e ? "Mx" : "w");
  }
  bd_deck_resp_free(r);
  bd_deck_static_free(s);
  bd_deck_modes_free(d);
}

int main(void) {
  gsl_set_error_handler_off();
  test_record_skip_exact();
  test_static_mx_levy();
  test_axis_is_beam();
  test_daf_axis_is_beam();
  test_stiff_plate_is_beam();
  return bd_test_summary();
}
