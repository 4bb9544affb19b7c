/* test_beam_torsion.c - the beam with torsion (beam_torsion.h) and its place
 * in the deck modes (deck_modes.h).
 *
 * References and tolerances:
 *  - [GuptaTraillNash1980] model B (V-G model B):
 *    bending 2.66 / 10.65 / 23.94 Hz, torsion 4.94 / 9.90 / 14.80 Hz, the
 *    issue's tolerance 0.5 %;
 *  - FE torsion against the closed form: linear elements with the averaged
 *    mass converge as O(h^4) (ratio ~16 per halving, checked within 12-20);
 *  - the modal sum over all FE modes equals the FE flexibility, which for
 *    linear elements is exact at the nodes: 1e-9 relative;
 *  - zero eccentricity: the bending modes are modes.h's, bit for bit.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "bridgedyn/beam_torsion.h"
#include "bridgedyn/deck_modes.h"
#include "gupta1980.h"
#include "harness.h"

static void test_gupta_model_b(void) {
  bd_bridge b = gupta_model_b();
  bd_error err;
  bd_error_init(&err);
  bd_test_int(bd_bridge_check(&b, "$.bridge", &err), BD_OK, "model B passes the check");
  bd_modes_params p = bd_modes_params_default();
  p.n_modes = 7; /* the paper's 3 + 3, and the 4th torsion mode below the 3rd bending */
  bd_deck_modes *d = NULL;
  bd_test_int(bd_deck_modes_solve(&b, &p, &d, &err), BD_OK, "model B modes");
  if (!d) return;
  /* mode 6: not in the paper, 4 x the first torsion frequency (closed form) */
  const double f[7] = {2.66, 4.94, 9.90, 10.65, 14.80, 4.0 * 4.94, 23.94};
  const bd_mode_kind k[7] = {BD_MODE_BENDING, BD_MODE_TORSION, BD_MODE_TORSION,
                             BD_MODE_BENDING, BD_MODE_TORSION, BD_MODE_TORSION,
                             BD_MODE_BENDING};
  for (size_t i = 0; i < 7; i++) {
    bd_test_rel(bd_deck_modes_frequency(d, i), f[i], 0.005,
                "[GuptaTraillNash1980] model B mode %zu (%s) [Hz]", i + 1,
                bd_mode_kind_name(k[i]));
    bd_test_int(bd_deck_modes_kind(d, i), k[i], "model B mode %zu kind", i + 1);
  }
  size_t m = 0;
  bd_deck_modes_order(d, 4, &m, NULL);
  bd_test_int((long)m, 3, "mode 5 is the third torsion mode");
  bd_test_int((long)bd_deck_modes_first_bending(d), 0, "first bending mode is mode 1");
  bd_deck_modes_free(d);
}

/* Zero eccentricity: on the axis a beam_torsion deck is the beam. */
static void test_axis_is_beam(void) {
  double spans[2] = {20.0, 28.0};
  bd_bridge beam = bd_bridge_continuous(2, spans, 7e10, 2e4, 0.02), bt = beam;
  bt.type = BD_DECK_BEAM_TORSION;
  bt.width = 10.0;
  bt.GJ[0] = 3e10;
  bt.polar_inertia[0] = 2e5;
  bd_error err;
  bd_error_init(&err);
  bd_modes_params p = bd_modes_params_default();
  p.n_modes = 12;
  bd_modes *m = NULL;
  bd_deck_modes *d = NULL, *da = NULL;
  bd_modes_solve(&beam, &p, &m, &err);
  bd_deck_modes_solve(&bt, &p, &d, &err);
  bd_deck_modes_solve(&beam, &p, &da, &err);
  if (!m || !d || !da) {
    bd_test(0, "solves");
    return;
  }
  double phi[64], pd[64], mo[64], md[64], pa[64];
  int same = 1, zero = 1, beam_same = 1;
  for (int s = 0; s <= 96; s++) {
    bd_load_point at = {48.0 * s / 96.0, 0.0}, off = {at.x, 3.7};
    bd_modes_eval(m, at.x, phi, NULL, NULL);
    bd_modes_moment(m, at.x, mo);
    bd_deck_modes_eval(d, at, pd, md);
    bd_deck_modes_eval(da, off, pa, NULL);
    size_t ib = 0;
    for (size_t i = 0; i < bd_deck_modes_count(d); i++) {
      if (bd_deck_modes_kind(d, i) == BD_MODE_BENDING) {
        same &= pd[i] == phi[ib] && md[i] == mo[ib];
        ib++;
      } else {
        zero &= pd[i] == 0.0;
      }
    }
    for (size_t i = 0; i < bd_deck_modes_count(da); i++) beam_same &= pa[i] == phi[i];
  }
  bd_test(same, "beam_torsion at y = 0: bending shapes and moments are the beam's, bit for bit");
  bd_test(zero, "beam_torsion at y = 0: torsion modes are not excited");
  bd_test(beam_same, "beam deck: y changes nothing (deck modes at y = 3.7 m = bd_modes_eval)");
  size_t ib = 0;
  int freq_same = 1;
  for (size_t i = 0; i < bd_deck_modes_count(d); i++)
    if (bd_deck_modes_kind(d, i) == BD_MODE_BENDING)
      freq_same &= bd_deck_modes_omega(d, i) == bd_modes_omega(m, ib++);
  bd_test(freq_same && ib > 0, "beam_torsion bending frequencies are the beam's (%zu)", ib);
  bd_modes_free(m);
  bd_deck_modes_free(d);
  bd_deck_modes_free(da);
}

static double fe_error(size_t eps, size_t mode) {
  bd_bridge b = gupta_model_b();
  bd_modes_params p = bd_modes_params_default();
  p.n_modes = 4;
  p.elements_per_span = eps;
  p.method = BD_MODES_FE;
  bd_torsion_modes *t = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_torsion_modes_solve(&b, &p, &t, &err) != BD_OK) return NAN;
  double exact = (double)(mode + 1) * M_PI / 18.288 * sqrt(1.353e9 / 4.144e4);
  double e = bd_torsion_modes_omega(t, mode) / exact - 1.0;
  bd_torsion_modes_free(t);
  return e;
}

static void test_fe_convergence(void) {
  for (size_t i = 0; i < 3; i++) {
    double e20 = fe_error(20, i), e40 = fe_error(40, i);
    bd_test(fabs(e40) < 2e-5 * (double)((i + 1) * (i + 1) * (i + 1) * (i + 1)),
            "FE torsion mode %zu, 40 elements: relative error %.2e", i + 1, e40);
    bd_test(e20 / e40 > 12.0 && e20 / e40 < 20.0,
            "FE torsion mode %zu converges as h^4 (error ratio %.2f for h/2)", i + 1, e20 / e40);
  }
}

/* Two unequal spans: the fork support decouples them; the torsion
 * frequencies are those of each span alone, merged. */
static void test_continuous(void) {
  double spans[2] = {15.0, 25.0};
  bd_bridge b = bd_bridge_continuous(2, spans, 5e10, 1.5e4, 0.02);
  b.type = BD_DECK_BEAM_TORSION;
  b.width = 8.0;
  b.GJ[0] = 2e10;
  b.polar_inertia[0] = 1e5;
  bd_modes_params p = bd_modes_params_default();
  p.n_modes = 5;
  p.elements_per_span = 80;
  bd_torsion_modes *t = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_torsion_modes_solve(&b, &p, &t, &err) != BD_OK) {
    bd_test(0, "continuous torsion solve: %s", err.message);
    return;
  }
  double c = sqrt(2e10 / 1e5), w[6];
  size_t k = 0;
  /* merged per-span closed forms: n pi c / L_s, ascending */
  double cand[8] = {M_PI * c / 25, M_PI * c / 15, 2 * M_PI * c / 25, 3 * M_PI * c / 25,
                    2 * M_PI * c / 15, 4 * M_PI * c / 25};
  for (k = 0; k < 5; k++) w[k] = cand[k];
  for (k = 0; k < 5; k++)
    bd_test_rel(bd_torsion_modes_omega(t, k), w[k], 2e-5, "two spans: torsion mode %zu [rad/s]",
                k + 1);
  bd_test_int(bd_torsion_modes_method_used(t), BD_MODES_FE, "two spans use FE");
  /* the first mode lives in the long span only */
  double th[8];
  bd_torsion_modes_eval(t, 7.5, th);
  double a = th[0];
  bd_torsion_modes_eval(t, 27.5, th);
  bd_test(a == 0.0 && th[0] > 0.0, "mode 1 twists the long span only (%g, %g)", a, th[0]);
  bd_torsion_modes_free(t);
}

/* Modal sum over all FE modes = exact static twist at the nodes, here for a
 * span of two GJ segments and a cantilever with a free end. */
static void test_static(void) {
  for (int cant = 0; cant < 2; cant++) {
    bd_bridge b = bd_bridge_simple(20.0, 5e10, 1.5e4, 0.02);
    b.type = BD_DECK_BEAM_TORSION;
    b.width = 8.0;
    b.n_segments = 2;
    b.segment[0] = (bd_segment){8.0, 5e10, 1.5e4};
    b.segment[1] = (bd_segment){12.0, 5e10, 1.5e4};
    b.GJ[0] = 2e10;
    b.polar_inertia[0] = 1e5;
    b.GJ[1] = 5e9;
    b.polar_inertia[1] = 1.5e5;
    if (cant) {
      b.support[0] = BD_SUPPORT_FIXED;
      b.support[1] = BD_SUPPORT_FREE;
    }
    bd_modes_params p = bd_modes_params_default();
    p.elements_per_span = 20;
    p.n_modes = 20; /* all twist DOFs (19 or 20) */
    bd_torsion_modes *t = NULL;
    bd_error err;
    bd_error_init(&err);
    if (bd_torsion_modes_solve(&b, &p, &t, &err) != BD_OK) {
      bd_test(0, "static solve: %s", err.message);
      return;
    }
    double ts[32], tx[32], worst = 0.0;
    for (int j = 1; j <= 20; j++)
      for (int l = 1; l <= 20; l++) {
        double x = j, xs = l, sum = 0.0;
        bd_torsion_modes_eval(t, x, tx);
        bd_torsion_modes_eval(t, xs, ts);
        for (size_t i = 0; i < bd_torsion_modes_count(t); i++)
          sum += tx[i] * ts[i] / (bd_torsion_modes_omega(t, i) * bd_torsion_modes_omega(t, i));
        double ex = bd_torsion_static(&b, x, xs);
        if (ex != 0.0) worst = fmax(worst, fabs(sum / ex - 1.0));
      }
    bd_test(worst < 1e-9, "%s: modal flexibility = exact static twist at the nodes (worst %.1e)",
            cant ? "cantilever" : "two GJ segments", worst);
    bd_torsion_modes_free(t);
  }
}

static void test_bad_input(void) {
  bd_bridge b = gupta_model_b();
  bd_error err;
  bd_error_init(&err);
  b.GJ[0] = -1.0;
  bd_test_int(bd_bridge_check(&b, "$.bridge", &err), BD_ERR_INPUT, "negative GJ rejected");
  bd_test_contains(err.where, "$.bridge.section[0].GJ", "path of GJ");
  bd_test_contains(err.message, "N m^2", "unit of GJ");
  for (int neg = 0; neg < 2; neg++) { /* zero and negative polar inertia, and zero GJ */
    b = gupta_model_b();
    b.polar_inertia[0] = neg ? -1.0 : 0.0;
    bd_error_init(&err);
    bd_test_int(bd_bridge_check(&b, "$.bridge", &err), BD_ERR_INPUT, "polar inertia %g rejected",
                b.polar_inertia[0]);
    bd_test_contains(err.where, "$.bridge.section[0].polar_inertia", "path of the polar inertia");
    bd_test_contains(err.message, "kg m^2/m", "unit of the polar inertia");
  }
  b = gupta_model_b();
  b.GJ[0] = 0.0;
  bd_error_init(&err);
  bd_test_int(bd_bridge_check(&b, "$.bridge", &err), BD_ERR_INPUT, "zero GJ rejected");
  bd_test_contains(err.where, "$.bridge.section[0].GJ", "path of GJ = 0");
  b = gupta_model_b();
  b.width = 0.0;
  bd_error_init(&err);
  bd_test_int(bd_bridge_check(&b, "$.bridge", &err), BD_ERR_INPUT, "zero width rejected");
  bd_test_contains(err.where, "$.bridge.width", "path of the width");
}

int main(void) {
  test_gupta_model_b();
  test_axis_is_beam();
  test_fe_convergence();
  test_continuous();
  test_static();
  test_bad_input();
  return bd_test_summary();
}
