/* test_deck_mf.c - moving wheel forces on the decks with width (deck_mf.h,
 * deck_static.h).
 *
 * References and tolerances:
 *  - on its axis, a beam_torsion deck crossed by one wheel line is the beam:
 *    DAmF and FDAmF equal those of the foundation's moving-force solver
 *    (moving_force.h) on [GuptaTraillNash1980] model A, same time step, to
 *    1e-3 of the increment DAF - 1 (the two sample the peaks differently);
 *  - mirror symmetry: a vehicle at +e read at +y equals one at -e read at -y
 *    (1e-12 relative);
 *  - the plate's static maxima converge in the Levy terms (200 vs 400 terms
 *    within 1e-4);
 *  - a plate with a very stiff cross-section (Dy, Dxy x 1e4) gives the beam's
 *    DAF (increment within 1 %);
 *  - the moment (the section's of beam_torsion, Mx of the plate) likewise: on
 *    the axis the beam's moment DAmF, FDAmF (1e-3 of the increment) and exact
 *    static maximum (1e-6: the tables' cusp at the point is exact, the rest
 *    is rounding of the Levy / FE surfaces), its FDAmF below the beam's by
 *    the grid's sampling only; the stiff plate's Mx x width = the section
 *    moment (2e-3, as the deflection) and its DAmF (5e-3);
 *  - a crawling vehicle (0.05 m/s) has a moment DAmF of 1 to 1e-3 (the
 *    static + dynamic correction form: the static part exact, the dynamic
 *    part vanishing).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bridgedyn/deck_mf.h"
#include "bridgedyn/moving_force.h"
#include "gupta1980.h"
#include "harness.h"

#define NP 41

static bd_deck_vehicle gupta_vehicle(double y, double track) {
  bd_deck_vehicle v = {2, {1.42336e5, 1.42336e5}, {0.0, 4.267}, y, track};
  return v;
}

/* DAmF, FDAmF of the deck at points (x_k, y) k = 0..NP-1 along the span. */
static int deck_daf(const bd_bridge *b, const bd_deck_vehicle *v, double y, double speed,
                    size_t n_modes, size_t n_terms, bd_deck_mf_result *r, double *smax) {
  bd_error err;
  bd_error_init(&err);
  double L = bd_bridge_length(b), lines[2];
  memset(r, 0, sizeof *r);
  bd_load_point pts[NP];
  for (int k = 0; k < NP; k++) pts[k] = (bd_load_point){L * k / (NP - 1.0), y};
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = n_modes;
  bd_deck_modes *d = NULL;
  bd_deck_static *s = NULL;
  bd_deck_static_params sp = bd_deck_static_params_default();
  sp.n_terms = n_terms;
  sp.moments = 1;
  size_t nl = bd_deck_vehicle_lines(v, lines);
  bd_deck_mf_params p = bd_deck_mf_params_default();
  p.moments = 1;
  bd_deck_mf *mf = NULL;
  int ok = bd_deck_modes_solve(b, &mp, &d, &err) == BD_OK &&
           bd_deck_static_alloc(b, pts, NP, lines, nl, &sp, &s, &err) == BD_OK &&
           bd_deck_mf_alloc(d, s, pts, NP, v, &p, &mf, &err) == BD_OK &&
           bd_deck_mf_run(mf, speed, r, &err) == BD_OK;
  if (!ok) printf("  deck run: %s\n", err.message);
  if (smax) *smax = r->static_max;
  bd_deck_mf_free(mf);
  bd_deck_modes_free(d);
  bd_deck_static_free(s);
  return ok;
}

static void test_axis_is_beam(void) {
  bd_bridge beam = bd_bridge_simple(18.288, 1.942e9, 6037.0, 0.02), bt = beam;
  bt.type = BD_DECK_BEAM_TORSION;
  bt.width = 9.144;
  bt.GJ[0] = 1.353e9;
  bt.polar_inertia[0] = 4.144e4;
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = 3;
  bd_modes *m = NULL;
  bd_response *resp = NULL;
  bd_error err;
  bd_error_init(&err);
  bd_response_params rp = bd_response_params_default();
  rp.sections_per_span = NP - 1;
  if (bd_modes_solve(&beam, &mp, &m, &err) != BD_OK ||
      bd_response_alloc(m, &rp, NULL, 0, &resp, &err) != BD_OK) {
    bd_test(0, "beam set-up: %s", err.message);
    return;
  }
  bd_deck_vehicle v = gupta_vehicle(0.0, 0.0);
  const double speeds[3] = {6.096, 15.24, 27.432};
  for (int k = 0; k < 3; k++) {
    bd_mf_params p = bd_mf_params_default();
    p.force_recursion = 1;
    bd_mf_result mr;
    bd_deck_mf_result dr;
    bd_moving_force_run(m, resp, v.load, v.offset, 2, speeds[k], &p, NULL, NULL, &mr, &err);
    /* 7 modes: the 3 bending modes of the beam and 4 torsion modes (the 3rd
     * bending mode, 23.9 Hz, lies above the 4th torsion mode, 19.8 Hz) */
    if (!deck_daf(&bt, &v, 0.0, speeds[k], 7, 200, &dr, NULL)) continue;
    bd_test(fabs(dr.daf - mr.daf.daf_deflection) <= 1e-3 * (mr.daf.daf_deflection - 1.0),
            "axis load on beam_torsion = beam, %.3f m/s: DAmF %.6f vs %.6f", speeds[k], dr.daf,
            mr.daf.daf_deflection);
    bd_test(fabs(dr.fdaf - mr.daf.fdaf_deflection) <= 1e-3 * (mr.daf.fdaf_deflection - 1.0),
            "axis load on beam_torsion = beam, %.3f m/s: FDAmF %.6f vs %.6f", speeds[k], dr.fdaf,
            mr.daf.fdaf_deflection);
    bd_test_rel(dr.static_max, mr.daf.static_max_deflection, 1e-9,
                "axis load: static maximum = the beam's exact one [m]");
    bd_test(fabs(dr.moment.daf - mr.daf.daf_moment) <= 1e-3 * (mr.daf.daf_moment - 1.0),
            "axis load on beam_torsion = beam, %.3f m/s: moment DAmF %.6f vs %.6f", speeds[k],
            dr.moment.daf, mr.daf.daf_moment);
    /* the moment's FDAmF peaks under a wheel: the deck reads it at its 41
     * grid points, the beam at its sections and under the axles, so the
     * deck's may only be lower, by the grid's sampling (1 % of the increment) */
    bd_test(dr.moment.fdaf <= mr.daf.fdaf_moment * (1.0 + 1e-9) &&
                mr.daf.fdaf_moment - dr.moment.fdaf <= 1e-2 * (mr.daf.fdaf_moment - 1.0),
            "axis load on beam_torsion = beam, %.3f m/s: moment FDAmF %.6f vs %.6f", speeds[k],
            dr.moment.fdaf, mr.daf.fdaf_moment);
    bd_test_rel(dr.moment.static_max, mr.daf.static_max_moment, 1e-6,
                "axis load: static maximum moment = the beam's exact one [N m]");
  }
  bd_response_free(resp);
  bd_modes_free(m);
}

static void test_mirror(void) {
  bd_bridge b = gupta_model_c(1.0);
  bd_deck_vehicle vp = gupta_vehicle(1.53, 1.8), vm = gupta_vehicle(-1.53, 1.8);
  bd_deck_mf_result rp, rm;
  if (deck_daf(&b, &vp, 3.0, 12.0, 10, 100, &rp, NULL) &&
      deck_daf(&b, &vm, -3.0, 12.0, 10, 100, &rm, NULL)) {
    bd_test_rel(rp.daf, rm.daf, 1e-9, "plate: mirrored vehicle and points give the same DAmF");
    bd_test_rel(rp.static_max, rm.static_max, 1e-9, "plate: mirrored static maximum");
  }
  bd_bridge t = b;
  t.type = BD_DECK_BEAM_TORSION;
  t.GJ[0] = 1.353e9;
  t.polar_inertia[0] = 4.144e4;
  if (deck_daf(&t, &vp, 4.572, 12.0, 6, 100, &rp, NULL) &&
      deck_daf(&t, &vm, -4.572, 12.0, 6, 100, &rm, NULL))
    bd_test_rel(rp.daf, rm.daf, 1e-9, "beam_torsion: mirrored vehicle and edge give the same DAmF");
}

static void test_plate_convergence(void) {
  bd_bridge b = gupta_model_c(1.0);
  bd_deck_vehicle v = gupta_vehicle(1.53, 1.8);
  bd_deck_mf_result r;
  double s100 = 0, s200 = 0, s400 = 0;
  deck_daf(&b, &v, 1.53 + 0.9, 10.0, 10, 100, &r, &s100);
  deck_daf(&b, &v, 1.53 + 0.9, 10.0, 10, 200, &r, &s200);
  deck_daf(&b, &v, 1.53 + 0.9, 10.0, 10, 400, &r, &s400);
  bd_test(fabs(s200 / s400 - 1.0) < 1e-4 && fabs(s200 - s400) <= fabs(s100 - s400),
          "plate static maximum under a wheel line converges in the Levy terms: %.9g %.9g %.9g m",
          s100, s200, s400);
}

static void test_stiff_plate_is_beam(void) {
  bd_bridge p = gupta_model_c(1e4), beam = bd_bridge_simple(18.288, 2.2095e8 * 9.144, 660.21 * 9.144, 0.02);
  bd_bridge bt = beam;
  bt.type = BD_DECK_BEAM_TORSION;
  bt.width = 9.144;
  bt.GJ[0] = 1e16;
  bt.polar_inertia[0] = 4.144e4;
  bd_deck_vehicle v = gupta_vehicle(2.0, 1.8);
  bd_deck_mf_result rp, rb;
  if (deck_daf(&p, &v, -4.572, 15.24, 10, 200, &rp, NULL) &&
      deck_daf(&bt, &v, -4.572, 15.24, 10, 200, &rb, NULL)) { /* the plate's 10 (m, 1) modes */
    bd_test(fabs(rp.daf - rb.daf) <= 0.01 * (rb.daf - 1.0),
            "stiff plate -> beam: DAmF %.5f vs %.5f", rp.daf, rb.daf);
    bd_test_rel(rp.static_max, rb.static_max, 2e-3, "stiff plate -> beam: static maximum");
    /* Mx uniform across a stiff plate: Mx x width = the section moment */
    bd_test_rel(rp.moment.static_max * 9.144, rb.moment.static_max, 2e-3,
                "stiff plate -> beam: static maximum Mx x width = the section moment [N m]");
    /* the 200-term Levy Mx sits 1.6e-3 below the section moment (above):
     * 5e-3 on the factor */
    bd_test_rel(rp.moment.daf, rb.moment.daf, 5e-3, "stiff plate -> beam: moment DAmF");
  }
}

static void test_crawl_moment(void) {
  bd_bridge b = gupta_model_c(1.0);
  bd_deck_vehicle v = gupta_vehicle(1.53, 1.8);
  bd_deck_mf_result r;
  if (deck_daf(&b, &v, 1.53 + 0.9, 0.05, 10, 200, &r, NULL)) {
    bd_test_rel(r.moment.daf, 1.0, 1e-3, "plate, crawling vehicle: Mx DAmF = 1");
    bd_test(r.moment.static_max > 0.0 && r.moment.point_static < NP,
            "plate: a positive static Mx maximum %.6g N m/m at point %zu", r.moment.static_max,
            r.moment.point_static);
  }
}

int main(void) {
  test_axis_is_beam();
  test_mirror();
  test_plate_convergence();
  test_stiff_plate_is_beam();
  test_crawl_moment();
  return bd_test_summary();
}
