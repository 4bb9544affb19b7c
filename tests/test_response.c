/* test_response.c - section grid, modal responses, static + dynamic
 * correction, DAF definitions.
 *
 * Bridge: the 20 m solid slab of [GonzalezSchmidt2017] Table 6
 * (V-F2): EI = 3.5e10 * 1.25 N m^2, m = 37500 kg/m.  Exact static values from
 * beam theory written out here (not from influence.c).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/influence.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/moving_force.h"
#include "bridgedyn/response.h"
#include "harness.h"

#define L20 20.0
#define EI20 (3.5e10 * 1.25)
#define M20 37500.0
#define MAXM 32

static bd_modes *make_modes(const bd_bridge *b, size_t n, bd_modes_method meth) {
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = n;
  mp.method = meth;
  mp.elements_per_span = 40;
  bd_modes *m = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_modes_solve(b, &mp, &m, &err) != BD_OK) {
    printf("FAIL: bd_modes_solve: %s: %s\n", err.where, err.message);
    exit(1);
  }
  return m;
}

static bd_response *make_response(const bd_modes *m, size_t spp, const double *xe,
                                  size_t ne) {
  bd_response_params rp = bd_response_params_default();
  rp.sections_per_span = spp;
  bd_response *r = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_response_alloc(m, &rp, xe, ne, &r, &err) != BD_OK) {
    printf("FAIL: bd_response_alloc: %s: %s\n", err.where, err.message);
    exit(1);
  }
  return r;
}

/* Simple span, force P at a: exact moment and deflection at x. */
static double ss_moment(double L, double P, double a, double x) {
  return x <= a ? P * (L - a) * x / L : P * a * (L - x) / L;
}
static double ss_deflection(double L, double EI, double P, double a, double x) {
  if (x > a) return ss_deflection(L, EI, P, L - a, L - x);
  double b = L - a;
  return P * b * x * (L * L - b * b - x * x) / (6.0 * EI * L);
}

/* ---- grid ----------------------------------------------------------------- */

static void test_grid(void) {
  bd_bridge b = bd_bridge_simple(L20, EI20, M20, 0.02);
  bd_modes *m = make_modes(&b, 4, BD_MODES_CLOSED_FORM);
  const double xe[] = {7.3, 10.0, 0.0}; /* 10 and 0 coincide with grid points */
  bd_response *r = make_response(m, 8, xe, 3);
  bd_test_int((long)bd_response_sections(r), 8 + 1 + 1, "8 divisions + 1 + one new extra");
  bd_test_abs(bd_response_section_x(r, 0), 0.0, 0.0, "first section at 0");
  bd_test_abs(bd_response_section_x(r, bd_response_sections(r) - 1), L20, 0.0,
              "last section at L exactly");
  int sorted = 1;
  for (size_t s = 1; s < bd_response_sections(r); s++)
    sorted &= bd_response_section_x(r, s) > bd_response_section_x(r, s - 1);
  bd_test(sorted, "sections strictly ascending");
  bd_test_abs(bd_response_section_x(r, bd_response_find(r, 7.3)), 7.3, 0.0,
              "extra section 7.3 m found exactly");
  bd_test_abs(bd_response_section_x(r, bd_response_find(r, 9.0)), 10.0, 0.0,
              "find: nearest of 7.5 and 10 for 9 m is 10 m");
  bd_test(isnan(bd_response_section_x(r, 99)), "section index out of range: NaN");
  bd_response_free(r);

  const double spans[] = {15.0, 20.0, 15.0};
  bd_bridge b3 = bd_bridge_continuous(3, spans, EI20, M20, 0.02);
  bd_modes *m3 = make_modes(&b3, 4, BD_MODES_FE);
  bd_response *r3 = make_response(m3, 10, NULL, 0);
  bd_test_int((long)bd_response_sections(r3), 31, "3 spans x 10 divisions + 1");
  bd_test_abs(bd_response_section_x(r3, 10), 15.0, 1e-12, "support 1 is a section");
  bd_test_abs(bd_response_section_x(r3, 20), 35.0, 1e-12, "support 2 is a section");
  bd_response_free(r3);
  bd_modes_free(m3);

  bd_error err;
  bd_error_init(&err);
  bd_response *bad = NULL;
  const double out_of_range[] = {25.0};
  bd_status st = bd_response_alloc(m, NULL, out_of_range, 1, &bad, &err);
  bd_test_int(st, BD_ERR_INPUT, "extra section beyond the bridge rejected");
  bd_test_contains(err.where, "bd_response_alloc", "where names the function");
  bd_test_contains(err.message, "25 m", "message carries the value and unit");
  bd_test(bad == NULL, "no object on error");
  bd_response_params rp = bd_response_params_default();
  rp.sections_per_span = 0;
  bd_error_init(&err);
  bd_test_int(bd_response_alloc(m, &rp, NULL, 0, &bad, &err), BD_ERR_INPUT,
              "sections_per_span = 0 rejected");
  bd_error_init(&err);
  bd_test_int(bd_response_alloc(NULL, NULL, NULL, 0, &bad, &err), BD_ERR_INPUT,
              "NULL modes rejected");
  bd_response_free(NULL); /* NULL-safe */
  bd_modes_free(m);
}

/* ---- modal responses per unit modal coordinate --------------------------- */

/* Record q = e_i with no force: current values are the modal responses. */
static void unit_mode(bd_response *r, size_t nm, size_t i) {
  double q[MAXM] = {0};
  q[i] = 1.0;
  bd_response_record(r, 0.0, q, 0, NULL, NULL);
  (void)nm;
}

static void test_modal_reactions(void) {
  /* Sine modes: r_0 = EI A k^3, r_1 = (-1)^(n+1) EI A k^3 (the modal shear
   * EI phi''' at the ends; [Fryba1972] ch. 1), A = sqrt(2/(m L)), k = n pi/L.
   * The quadrature (10-point Gauss per grid interval, 20 intervals) of
   * w^2 int m phi RIL is exact to ~1e-12 for n <= 8. */
  bd_bridge b = bd_bridge_simple(L20, EI20, M20, 0.02);
  size_t nm = 8;
  bd_modes *m = make_modes(&b, nm, BD_MODES_CLOSED_FORM);
  bd_response *r = make_response(m, 20, NULL, 0);
  double A = sqrt(2.0 / (M20 * L20));
  double shear_l[MAXM], shear_r[MAXM];
  bd_modes_shear(m, 0.0, shear_l);
  bd_modes_shear(m, L20, shear_r);
  for (size_t i = 0; i < nm; i++) {
    double k = (double)(i + 1) * M_PI / L20, ref = EI20 * A * k * k * k;
    unit_mode(r, nm, i);
    bd_test_rel(bd_response_current_reaction(r, 0), ref, 1e-9,
                "sine mode %zu: left modal reaction = EI A k^3", i + 1);
    bd_test_rel(bd_response_current_reaction(r, 1), (i % 2 == 0 ? 1.0 : -1.0) * ref, 1e-9,
                "sine mode %zu: right modal reaction = (-1)^(n+1) EI A k^3", i + 1);
    /* the same as the jump of bd_modes_shear (0 outside the beam) */
    bd_test_rel(bd_response_current_reaction(r, 0), shear_l[i], 1e-9,
                "sine mode %zu: left reaction = V(0+)", i + 1);
    bd_test_rel(bd_response_current_reaction(r, 1), -shear_r[i], 1e-9,
                "sine mode %zu: right reaction = -V(L-)", i + 1);
    /* deflection and moment per unit q at midspan */
    size_t s = bd_response_find(r, 0.5 * L20);
    double sn = sin((double)(i + 1) * M_PI_2);
    bd_test_abs(bd_response_current_deflection(r, s), A * sn, 1e-12 * A,
                "sine mode %zu: deflection per unit q = phi(L/2)", i + 1);
    bd_test_abs(bd_response_current_moment(r, s), EI20 * A * k * k * sn,
                1e-9 * EI20 * A * k * k, "sine mode %zu: moment per unit q = EI A k^2 sin", i + 1);
  }
  bd_response_free(r);
  bd_modes_free(m);

  /* Two equal spans, FE modes: mode 1 is antisymmetric, phi = +-A' sin(pi x/L)
   * on each span with A' = sqrt(1/(m L)) (mass-normalised over 2L), so the
   * end reactions are +- EI A' k^3 and the pier reaction is 0 (the shear does
   * not jump).  FE with 40 elements per span: f1 to ~1e-8, shape to ~1e-6;
   * tolerance 1e-5 (relative to EI A' k^3). */
  const double spans[] = {L20, L20};
  bd_bridge b2 = bd_bridge_continuous(2, spans, EI20, M20, 0.02);
  bd_modes *m2 = make_modes(&b2, 6, BD_MODES_FE);
  bd_response *r2 = make_response(m2, 20, NULL, 0);
  double A2 = sqrt(1.0 / (M20 * L20)), k = M_PI / L20, ref = EI20 * A2 * k * k * k;
  unit_mode(r2, 6, 0);
  bd_test_abs(bd_response_current_reaction(r2, 0), ref, 1e-5 * ref,
              "two-span mode 1 (antisymmetric): end reaction EI A' k^3");
  bd_test_abs(bd_response_current_reaction(r2, 1), 0.0, 1e-5 * ref,
              "two-span mode 1: pier reaction 0");
  bd_test_abs(bd_response_current_reaction(r2, 2), -ref, 1e-5 * ref,
              "two-span mode 1: far-end reaction -EI A' k^3");
  /* Equilibrium for every mode: sum of reactions = w^2 int m phi dx; the
   * integral here by Simpson's rule on 4000 intervals from bd_modes_eval:
   * the pairs align with the 0.5 m elements and Simpson is exact for the
   * cubic element shapes.  response.c's Gauss rule runs over the 1 m grid
   * intervals, inside which the FE shapes have curvature jumps at element
   * nodes: error O(jump h^3), observed <= 2e-8; tolerance 1e-7 of the
   * largest reaction. */
  for (size_t i = 0; i < 6; i++) {
    double phi[6], integral = 0.0;
    const int n = 4000;
    for (int j = 0; j <= n; j++) {
      bd_modes_eval(m2, 2.0 * L20 * j / n, phi, NULL, NULL);
      integral += (j == 0 || j == n ? 1.0 : (j % 2 ? 4.0 : 2.0)) * phi[i];
    }
    integral *= 2.0 * L20 / n / 3.0 * M20;
    double w = bd_modes_omega(m2, i);
    unit_mode(r2, 6, i);
    double sum = 0.0, big = 0.0;
    for (size_t kk = 0; kk < 3; kk++) {
      sum += bd_response_current_reaction(r2, kk);
      big = fmax(big, fabs(bd_response_current_reaction(r2, kk)));
    }
    bd_test_abs(sum, w * w * integral, 1e-7 * big,
                "two-span mode %zu: sum of modal reactions = w^2 int m phi", i + 1);
  }
  bd_response_free(r2);
  bd_modes_free(m2);
}

/* ---- static + dynamic correction: exact static by construction ----------- */

static void quasi_static_q(const bd_modes *m, size_t nf, const double *x, const double *F,
                           double *q) {
  size_t nm = bd_modes_count(m);
  double phi[MAXM];
  memset(q, 0, nm * sizeof *q);
  for (size_t j = 0; j < nf; j++) {
    bd_modes_eval(m, x[j], phi, NULL, NULL);
    for (size_t i = 0; i < nm; i++) {
      double w = bd_modes_omega(m, i);
      q[i] += F[j] * phi[i] / (w * w);
    }
  }
}

static void test_exact_static(void) {
  /* q = q^s (the quasi-static modal state): R = R_static exactly, whatever
   * the number of modes.  Beam formulas: simple span; two equal spans with P
   * at midspan of span 1 (three-moment equation): M_pier = -3 P L/32,
   * reactions 13/32, 22/32, -3/32 P.  Tolerance 1e-9 (exact influence lines). */
  bd_bridge b = bd_bridge_simple(L20, EI20, M20, 0.02);
  bd_modes *m = make_modes(&b, 2, BD_MODES_CLOSED_FORM);
  bd_response *r = make_response(m, 20, NULL, 0);
  const double xf[] = {6.5, 13.0, -2.0, 25.0}; /* the last two are off the bridge */
  const double F[] = {1.0e5, 2.0e5, 5.0e5, 5.0e5};
  double q[MAXM];
  quasi_static_q(m, 2, xf, F, q);
  bd_response_record(r, 0.0, q, 4, xf, F);
  double emax_m = 0.0, emax_w = 0.0;
  for (size_t s = 0; s < bd_response_sections(r); s++) {
    double x = bd_response_section_x(r, s);
    double mx = ss_moment(L20, F[0], xf[0], x) + ss_moment(L20, F[1], xf[1], x);
    double wx = ss_deflection(L20, EI20, F[0], xf[0], x) + ss_deflection(L20, EI20, F[1], xf[1], x);
    emax_m = fmax(emax_m, fabs(bd_response_current_moment(r, s) - mx));
    emax_w = fmax(emax_w, fabs(bd_response_current_deflection(r, s) - wx));
  }
  double Mref = F[1] * L20 / 4.0, wref = F[1] * pow(L20, 3) / (48.0 * EI20);
  bd_test_abs(emax_m / Mref, 0.0, 1e-9, "q = q^s, 2 modes: moment = exact static everywhere");
  bd_test_abs(emax_w / wref, 0.0, 1e-9, "q = q^s, 2 modes: deflection = exact static everywhere");
  bd_test_rel(bd_response_current_reaction(r, 0),
              F[0] * (L20 - xf[0]) / L20 + F[1] * (L20 - xf[1]) / L20, 1e-9,
              "q = q^s: left reaction exact (forces off the bridge ignored)");
  bd_test_rel(bd_response_current_reaction(r, 1), F[0] * xf[0] / L20 + F[1] * xf[1] / L20,
              1e-9, "q = q^s: right reaction exact");
  /* forces all off the bridge and q = 0: everything 0 */
  double q0[MAXM] = {0};
  bd_response_record(r, 0.1, q0, 2, xf + 2, F + 2);
  bd_test_abs(bd_response_current_moment(r, bd_response_find(r, 10.0)), 0.0, 0.0,
              "forces off the bridge, q = 0: moment 0");
  bd_response_free(r);
  bd_modes_free(m);

  const double spans[] = {L20, L20};
  bd_bridge b2 = bd_bridge_continuous(2, spans, EI20, M20, 0.02);
  bd_modes *m2 = make_modes(&b2, 3, BD_MODES_FE);
  bd_response *r2 = make_response(m2, 20, NULL, 0);
  double P = 1.0e5, xp = 10.0;
  quasi_static_q(m2, 1, &xp, &P, q);
  bd_response_record(r2, 0.0, q, 1, &xp, &P);
  bd_test_rel(bd_response_current_moment(r2, bd_response_find(r2, 20.0)), -3.0 * P * L20 / 32.0,
              1e-9, "two-span, q = q^s: pier moment -3PL/32");
  bd_test_rel(bd_response_current_moment(r2, bd_response_find(r2, 10.0)),
              13.0 / 32.0 * P * 10.0, 1e-9, "two-span: moment under the load 13/64 P L");
  bd_test_rel(bd_response_current_reaction(r2, 0), 13.0 / 32.0 * P, 1e-9, "two-span R_A = 13P/32");
  bd_test_rel(bd_response_current_reaction(r2, 1), 22.0 / 32.0 * P, 1e-9, "two-span R_B = 11P/16");
  bd_test_rel(bd_response_current_reaction(r2, 2), -3.0 / 32.0 * P, 1e-9, "two-span R_C = -3P/32");
  bd_response_free(r2);
  bd_modes_free(m2);
}

/* Static part against direct influence-line sums at every section, for
 * layouts that exercise the statics paths of response.c (moments from
 * reactions, deflections by closed-form integration for uniform EI, influence
 * lines for varying EI, fixed-end moment, free end).  Independent reference:
 * sum_j F_j bd_influence_eval on influence objects built here.  Both exact
 * up to rounding; the FE influence lines carry the rounding of the FE solve
 * (observed up to 2e-10 relative, three spans): tolerance 1e-9 of the largest
 * value. */
static void check_static_vs_il(const char *name, const bd_bridge *b) {
  bd_modes *m = make_modes(b, 4, BD_MODES_FE);
  bd_response *r = make_response(m, 16, NULL, 0);
  double L = bd_bridge_length(b);
  const double xf[] = {0.13 * L, 0.41 * L, 0.55 * L, 0.9 * L, 1.2 * L};
  const double F[] = {7.0e4, 1.2e5, 1.2e5, 9.0e4, 3.0e5};
  double q[MAXM];
  quasi_static_q(m, 4, xf, F, q);
  bd_response_record(r, 0.0, q, 5, xf, F);
  size_t ns = bd_response_sections(r);
  double xs[128];
  for (size_t s = 0; s < ns; s++) xs[s] = bd_response_section_x(r, s);
  bd_influence *ilw = NULL, *ilm = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_influence_alloc(b, BD_RESP_DEFLECTION, xs, ns, 40, &ilw, &err) != BD_OK ||
      bd_influence_alloc(b, BD_RESP_MOMENT, xs, ns, 40, &ilm, &err) != BD_OK) {
    printf("FAIL: %s: influence: %s\n", name, err.message);
    return;
  }
  double ew = 0, em = 0, wmax = 0, mmax = 0;
  for (size_t s = 0; s < ns; s++) {
    double w = 0, mo = 0;
    for (size_t j = 0; j < 4; j++) { /* the 5th force is off the bridge */
      w += F[j] * bd_influence_eval(ilw, s, xf[j]);
      mo += F[j] * bd_influence_eval(ilm, s, xf[j]);
    }
    ew = fmax(ew, fabs(bd_response_current_deflection(r, s) - w));
    em = fmax(em, fabs(bd_response_current_moment(r, s) - mo));
    wmax = fmax(wmax, fabs(w));
    mmax = fmax(mmax, fabs(mo));
  }
  bd_test_abs(ew / wmax, 0.0, 1e-9, "%s: static deflection = sum F IL at all sections", name);
  bd_test_abs(em / mmax, 0.0, 1e-9, "%s: static moment = sum F IL at all sections", name);
  bd_influence_free(ilw);
  bd_influence_free(ilm);
  bd_response_free(r);
  bd_modes_free(m);
}

static void test_static_paths(void) {
  const double spans3[] = {15.0, 20.0, 15.0};
  bd_bridge b3 = bd_bridge_continuous(3, spans3, EI20, M20, 0.02);
  check_static_vs_il("3 unequal spans", &b3);
  bd_bridge bv = bd_bridge_simple(L20, EI20, M20, 0.02); /* two EI: IL path */
  bv.n_segments = 2;
  bv.segment[0].length = 8.0;
  bv.segment[1] = bv.segment[0];
  bv.segment[1].length = 12.0;
  bv.segment[1].EI = 2.0 * EI20;
  check_static_vs_il("simple span, two EI", &bv);
  bd_bridge bp = bd_bridge_simple(L20, EI20, M20, 0.02); /* fixed-end moment */
  bp.support[0] = BD_SUPPORT_FIXED;
  check_static_vs_il("propped cantilever (fixed-pinned)", &bp);
  bd_bridge bc = bd_bridge_simple(L20, EI20, M20, 0.02); /* free end deflects */
  bc.support[0] = BD_SUPPORT_FIXED;
  bc.support[1] = BD_SUPPORT_FREE;
  check_static_vs_il("cantilever (fixed-free)", &bc);
  /* cantilever: the free end has no reaction (0), the fixed end carries all */
  bd_modes *m = make_modes(&bc, 3, BD_MODES_FE);
  bd_response *r = make_response(m, 10, NULL, 0);
  double P = 1e5, xp = 15.0, q[MAXM];
  quasi_static_q(m, 1, &xp, &P, q);
  bd_response_record(r, 0.0, q, 1, &xp, &P);
  bd_test_rel(bd_response_current_reaction(r, 0), P, 1e-9, "cantilever: fixed-end reaction P");
  bd_test_abs(bd_response_current_reaction(r, 1), 0.0, 0.0, "cantilever: free end reaction 0");
  bd_test_rel(bd_response_current_moment(r, 0), -P * xp, 1e-9, "cantilever: root moment -P a");
  bd_test_rel(bd_response_current_deflection(r, bd_response_sections(r) - 1),
              P * xp * xp * (3.0 * L20 - xp) / (6.0 * EI20), 1e-9,
              "cantilever: tip deflection P a^2 (3L - a)/(6 EI)");
  bd_response_free(r);
  bd_modes_free(m);
}

/* ---- crawl, 1 mode: corrected vs pure modal moment ------------------------ */

typedef struct {
  const bd_modes *m;
  size_t s_mid, nm;
  double Mi[MAXM];     /* modal moments at the watched section */
  double err_corr;     /* max |corrected - exact static| at midspan */
  double pure_max;     /* max of sum_i M_i q_i */
  double corr_max;     /* max of the corrected moment */
  double L, P;
} crawl_ctx;

static void crawl_hist(void *ctx, double t, const double *q, size_t nf, const double *xf,
                       const double *f, const bd_response *r) {
  (void)t;
  crawl_ctx *c = ctx;
  double exact = 0.0;
  for (size_t j = 0; j < nf; j++)
    if (xf[j] >= 0.0 && xf[j] <= c->L) exact += ss_moment(c->L, f[j], xf[j], 0.5 * c->L);
  double corr = bd_response_current_moment(r, c->s_mid), pure = 0.0;
  for (size_t i = 0; i < c->nm; i++) pure += c->Mi[i] * q[i];
  c->err_corr = fmax(c->err_corr, fabs(corr - exact));
  c->pure_max = fmax(c->pure_max, pure);
  c->corr_max = fmax(c->corr_max, corr);
}

static void test_correction_crawl(void) {
  /* One force, one sine mode, crawl (alpha = 1e-4, 3 % damping).  Corrected:
   * exact static + M_1 (q_1 - q_1^s), the dynamic part O(alpha): equals the
   * beam-theory moment within 1e-3 of P L/4.  Pure modal: M_1 q_1^s at
   * midspan with the force there is 2 P L/pi^2 = (8/pi^2) P L/4, 19 % low
   * (derivation: A^2 EI k^2 / w^2 = 2/(L k^2)); tolerance 1e-3. */
  bd_bridge b = bd_bridge_simple(L20, EI20, M20, 0.03);
  bd_modes *m = make_modes(&b, 1, BD_MODES_CLOSED_FORM);
  bd_response *r = make_response(m, 20, NULL, 0);
  double P = 1.0e5, off = 0.0;
  crawl_ctx c = {m, bd_response_find(r, 0.5 * L20), 1, {0}, 0.0, -INFINITY, -INFINITY, L20, P};
  bd_modes_moment(m, 0.5 * L20, c.Mi);
  bd_mf_params p = bd_mf_params_default();
  p.dt = 0.01; /* closed form: exact at the samples; the force moves 0.17 mm per step */
  double v = 1e-4 * 2.0 * L20 * bd_modes_frequency(m, 0);
  bd_mf_result res;
  bd_error err;
  bd_error_init(&err);
  bd_test_int(bd_moving_force_run(m, r, &P, &off, 1, v, &p, crawl_hist, &c, &res, &err), BD_OK,
              "1-mode crawl run");
  double M0 = P * L20 / 4.0;
  bd_test_abs(c.err_corr / M0, 0.0, 1e-3, "1 mode, crawl: corrected midspan moment = exact static");
  bd_test_rel(c.corr_max / M0, 1.0, 1e-3, "1 mode, crawl: corrected max = P L/4");
  bd_test_rel(c.pure_max / M0, 8.0 / (M_PI * M_PI), 1e-3,
              "1 mode, crawl: pure modal max = (8/pi^2) P L/4 (19 %% low)");
  bd_test(fabs(c.pure_max / M0 - 1.0) > 0.15, "pure modal moment is not the static one");
  bd_response_free(r);
  bd_modes_free(m);
}

/* ---- convergence with modes --------------------------------------------- */

typedef struct {
  size_t nm;
  double Mi[MAXM];
  double pure_max;
} pure_ctx;

static void pure_hist(void *ctx, double t, const double *q, size_t nf, const double *xf,
                      const double *f, const bd_response *r) {
  (void)t, (void)nf, (void)xf, (void)f, (void)r;
  pure_ctx *c = ctx;
  double s = 0.0;
  for (size_t i = 0; i < c->nm; i++) s += c->Mi[i] * q[i];
  c->pure_max = fmax(c->pure_max, s);
}

static void test_convergence_modes(void) {
  /* 5 forces (40 t truck) at 80 km/h on the 20 m slab, 3 % damping; moment
   * DAmF with n = 1, 2, 4, 8, 16 sine modes, reference: corrected, 32 modes.
   * Same sample instants (dt = 1e-4 s; the closed form is exact at each).
   * The corrected form's error is the dynamic part of the dropped modes,
   * ~(W/w_n)^2 small; the pure modal sum misses their static part, ~1/n for a
   * moment under point loads.  Shown: corrected error < pure error for every
   * n, corrected within 1e-3 of the reference from n = 2, pure worse than
   * 1e-2 at n = 2. */
  bd_bridge b = bd_bridge_simple(L20, EI20, M20, 0.03);
  const double F[] = {6.4e4, 1.0e5, 7.9e4, 7.9e4, 7.9e4};
  const double a[] = {0.0, 3.6, 9.6, 10.91, 12.22};
  bd_mf_params p = bd_mf_params_default();
  p.dt = 1e-4;
  double v = 80.0 / 3.6;
  const size_t ns[] = {1, 2, 4, 8, 16, 32};
  double dc[6], dp[6], xstar = 0.0;
  for (int k = 5; k >= 0; k--) {
    bd_modes *m = make_modes(&b, ns[k], BD_MODES_CLOSED_FORM);
    bd_response *r = make_response(m, 40, NULL, 0);
    pure_ctx c = {ns[k], {0}, -INFINITY};
    if (k == 5) { /* x* from a first static scan with the reference */
      bd_mf_result r0;
      bd_error e0;
      bd_error_init(&e0);
      bd_moving_force_run(m, r, F, a, 5, v, &p, NULL, NULL, &r0, &e0);
      xstar = r0.daf.x_static_moment;
    }
    bd_modes_moment(m, xstar, c.Mi);
    bd_mf_result res;
    bd_error err;
    bd_error_init(&err);
    bd_status st = bd_moving_force_run(m, r, F, a, 5, v, &p, pure_hist, &c, &res, &err);
    bd_test_int(st, BD_OK, "convergence run, %zu modes", ns[k]);
    dc[k] = res.daf.daf_moment;
    dp[k] = c.pure_max / res.daf.static_max_moment;
    bd_response_free(r);
    bd_modes_free(m);
  }
  printf("  x* = %.2f m; moment DAmF vs modes (reference corrected, 32 modes: %.6f)\n", xstar,
         dc[5]);
  for (int k = 0; k < 5; k++) {
    double ec = fabs(dc[k] - dc[5]), ep = fabs(dp[k] - dc[5]);
    printf("  n = %2zu: corrected %.6f (err %.2e)   pure modal %.6f (err %.2e)\n", ns[k], dc[k],
           ec, dp[k], ep);
    bd_test(ec < ep, "n = %zu: corrected error %.2e < pure modal error %.2e", ns[k], ec, ep);
    if (k >= 1) bd_test(ec < 1e-3, "n = %zu: corrected DAmF within 1e-3 of reference", ns[k]);
  }
  bd_test(fabs(dp[1] - dc[5]) > 1e-2, "pure modal DAmF with 2 modes is off by > 1e-2");
}

/* ---- DAF definitions on a single force ----------------------------------- */

static void test_daf_single_force(void) {
  /* One force: exact static maxima PL/4 at midspan, PL^3/(48 EI), reaction P
   * (force over the support), no hogging on a simple span; two equal spans:
   * hogging -0.0962 P L, max of -P L u (1 - u^2)/4 at u = a/L = 1/sqrt(3)
   * (three-moment equation).  The scan is bd_influence_extreme (step L/2000
   * plus refinement): tolerance 1e-6. */
  bd_bridge b = bd_bridge_simple(L20, EI20, M20, 0.02);
  bd_modes *m = make_modes(&b, 3, BD_MODES_CLOSED_FORM);
  bd_response *r = make_response(m, 40, NULL, 0);
  double P = 1.0e5, off = 0.0;
  bd_daf d;
  bd_error err;
  bd_error_init(&err);
  bd_test_int(bd_response_daf(r, &P, &off, 1, &d, &err), BD_ERR_INPUT,
              "daf before any record rejected");
  bd_test_contains(err.where, "bd_response_daf", "where names the function");
  bd_mf_params p = bd_mf_params_default();
  bd_mf_result res;
  bd_error_init(&err);
  bd_test_int(bd_moving_force_run(m, r, &P, &off, 1, 25.0, &p, NULL, NULL, &res, &err), BD_OK,
              "single force run");
  d = res.daf;
  bd_test_rel(d.static_max_moment, P * L20 / 4.0, 1e-6, "static max moment PL/4");
  bd_test_abs(d.x_static_moment, 10.0, 1e-9, "at midspan");
  bd_test_rel(d.static_max_deflection, P * pow(L20, 3) / (48.0 * EI20), 1e-6,
              "static max deflection PL^3/48EI");
  bd_test_rel(d.static_max_reaction, P, 1e-6, "static max reaction P");
  bd_test_abs(d.static_min_moment, 0.0, 0.0, "simple span: no hogging");
  bd_test(d.fdaf_moment >= d.daf_moment && d.fdaf_deflection >= d.daf_deflection,
          "FDAF >= DAF");
  /* The static extremes are cached per vehicle: a different vehicle must not
   * get the cached ones (linearity: twice the load, twice the static max, to
   * rounding), and the first vehicle again gets its own back. */
  double P2 = 2.0 * P;
  bd_daf d2, d1;
  bd_error_init(&err);
  bd_test_int(bd_response_daf(r, &P2, &off, 1, &d2, &err), BD_OK, "daf with a second vehicle");
  bd_test_rel(d2.static_max_moment, 2.0 * d.static_max_moment, 1e-14,
              "second vehicle: its own static max (2x), not the cached one");
  bd_test_rel(d2.daf_moment, 0.5 * d.daf_moment, 1e-14, "second vehicle: DAF against its static");
  bd_error_init(&err);
  bd_test_int(bd_response_daf(r, &P, &off, 1, &d1, &err), BD_OK, "daf with the first vehicle again");
  bd_test_rel(d1.static_max_moment, d.static_max_moment, 1e-15, "first vehicle again: same static");
  const double off_b = 1.0; /* same load, other offset: also a new key */
  bd_error_init(&err);
  bd_test_int(bd_response_daf(r, &P, &off_b, 1, &d1, &err), BD_OK, "daf, same load other offset");
  bd_test_rel(d1.static_max_moment, d.static_max_moment, 1e-12,
              "one force: the offset shifts the passage only (same static max)");
  /* reset forgets */
  bd_response_reset(r);
  bd_error_init(&err);
  bd_test_int(bd_response_daf(r, &P, &off, 1, &d, &err), BD_ERR_INPUT,
              "after reset nothing is recorded");
  const double zero = 0.0;
  bd_error_init(&err);
  bd_test_int(bd_response_daf(r, &zero, &off, 1, &d, &err), BD_ERR_INPUT, "zero load rejected");
  bd_test_contains(err.message, "0 N", "message carries value and unit");
  bd_response_free(r);
  bd_modes_free(m);

  const double spans[] = {L20, L20};
  bd_bridge b2 = bd_bridge_continuous(2, spans, EI20, M20, 0.02);
  bd_modes *m2 = make_modes(&b2, 4, BD_MODES_FE);
  bd_response *r2 = make_response(m2, 20, NULL, 0);
  bd_error_init(&err);
  bd_test_int(bd_moving_force_run(m2, r2, &P, &off, 1, 25.0, &p, NULL, NULL, &res, &err), BD_OK,
              "two-span single force run");
  double u = 1.0 / sqrt(3.0);
  bd_test_rel(res.daf.static_min_moment, -P * L20 * u * (1.0 - u * u) / 4.0, 1e-6,
              "two-span static hogging -0.0962 P L");
  bd_test_abs(res.daf.x_static_min_moment, 20.0, 1e-9, "hogging at the pier");
  bd_test(res.daf.daf_hogging > 0.5 && res.daf.daf_hogging < 2.0, "hogging DAF %g plausible",
          res.daf.daf_hogging);
  /* one force: the end and pier reactions both reach P (force over the support) */
  bd_test_rel(res.daf.static_max_reaction, P, 1e-6, "two-span static max reaction P");
  bd_response_free(r2);
  bd_modes_free(m2);
}

/* The record's hot path (a uniform EI, an instant refined against the last
 * one: the static sweep fused with the pass over the points) must give the
 * exact statics too, with two forces in one section interval and one on a
 * section; and the free-body sums it leaves behind must be clear: a record
 * with more forces than the refinement takes (90: the events' list overflows,
 * every sum cleared) before the same instants leaves them bit for bit as a
 * fresh object's.  Fails if a record leaves a stale sum or the fused sweep
 * drops an event. */
static void test_record_paths(void) {
  bd_bridge b = bd_bridge_simple(L20, EI20, M20, 0.02);
  bd_modes *m = make_modes(&b, 4, BD_MODES_CLOSED_FORM);
  bd_response *r1 = make_response(m, 100, NULL, 0), *r2 = make_response(m, 100, NULL, 0);
  double xm[90], Fm[90], q[MAXM];
  for (int j = 0; j < 90; j++) { /* 90 section intervals (0.2 m) */
    xm[j] = 0.21 * (double)j + 0.05;
    Fm[j] = 1.0e4;
  }
  quasi_static_q(m, 90, xm, Fm, q);
  bd_response_record(r1, 0.0, q, 90, xm, Fm);
  const double F[3] = {1.0e5, 2.0e5, 1.5e5};
  double x[3] = {6.1, 6.4, 13.0}; /* 13 m is a section (0.2 m apart) */
  size_t bad = 0;
  double emax_m = 0.0, emax_w = 0.0;
  for (int i = 1; i <= 3; i++) {
    quasi_static_q(m, 3, x, F, q);
    bd_response_record(r1, 0.1 * i, q, 3, x, F);
    bd_response_record(r2, 0.1 * i, q, 3, x, F);
    for (size_t s = 0; s < bd_response_sections(r1); s++) {
      double a1 = bd_response_current_moment(r1, s), a2 = bd_response_current_moment(r2, s);
      double w1 = bd_response_current_deflection(r1, s);
      double w2 = bd_response_current_deflection(r2, s);
      if (memcmp(&a1, &a2, sizeof a1) != 0 || memcmp(&w1, &w2, sizeof w1) != 0) bad++;
      double xs = bd_response_section_x(r1, s), mx = 0.0, wx = 0.0;
      for (int j = 0; j < 3; j++) {
        mx += ss_moment(L20, F[j], x[j], xs);
        wx += ss_deflection(L20, EI20, F[j], x[j], xs);
      }
      emax_m = fmax(emax_m, fabs(a1 - mx));
      emax_w = fmax(emax_w, fabs(w1 - wx));
    }
    for (int j = 0; j < 3; j++) x[j] += 0.15;
  }
  bd_test_int((long)bad, 0, "after a record of 90 forces: the same as a fresh object, bit for bit");
  double Mref = F[1] * L20 / 4.0, wref = F[1] * pow(L20, 3) / (48.0 * EI20);
  bd_test_abs(emax_m / Mref, 0.0, 1e-9, "refined records, q = q^s: moment = exact static");
  bd_test_abs(emax_w / wref, 0.0, 1e-9, "refined records, q = q^s: deflection = exact static");
  bd_response_free(r1);
  bd_response_free(r2);
  bd_modes_free(m);
}

/* bd_daf_reaction_change: the largest relative change over the supports with a
 * reaction in both records; -1 when none has one (a free end has none). */
static void test_reaction_change(void) {
  bd_daf a, b;
  memset(&a, 0, sizeof a);
  memset(&b, 0, sizeof b);
  a.n_supports = b.n_supports = 3;
  a.support[0].has_reaction = b.support[0].has_reaction = 1;
  a.support[0].daf_reaction = 1.20;
  b.support[0].daf_reaction = 1.25;
  a.support[1].has_reaction = b.support[1].has_reaction = 1;
  a.support[1].daf_reaction = 1.10;
  b.support[1].daf_reaction = 1.10;
  a.support[2].daf_reaction = 9.0; /* no reaction (a free end): ignored */
  b.support[2].daf_reaction = 1.0;
  double c = bd_daf_reaction_change(&a, &b);
  bd_test(fabs(c - 0.05 / 1.25) < 1e-15, "reaction change: the larger support, %.6f = 0.04", c);
  a.support[0].has_reaction = a.support[1].has_reaction = 0;
  bd_test(bd_daf_reaction_change(&a, &b) == -1.0, "no support with a reaction: -1");
}

int main(void) {
  gsl_set_error_handler_off();
  test_grid();
  test_modal_reactions();
  test_exact_static();
  test_static_paths();
  test_record_paths();
  test_correction_crawl();
  test_convergence_modes();
  test_reaction_change();
  test_daf_single_force();
  return bd_test_summary();
}
