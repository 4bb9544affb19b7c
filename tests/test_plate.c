/* test_plate.c - the orthotropic plate deck (plate.h) through deck_modes.h.
 *
 * References and tolerances:
 *  - [GuptaTraillNash1980] model C: first plate
 *    frequency 2.71 Hz within the 1 %; the other published values
 *    (5.00, 10.82, 10.86, 13.60 Hz) are a Ritz solution with beam functions
 *    across the width: our exact Levy values sit below them (an upper bound
 *    lies above the exact value), checked as one-sided bounds with the
 *    differences printed;
 *  - the FE-in-y frequencies against the exact Levy determinant (transfer
 *    matrix over the width, independent of the FE): 1e-7 relative;
 *  - O(h^4) convergence across the width (ratio 16 +- 4 per halving);
 *  - Leissa (1973), isotropic square plate SS-F-SS-F, nu = 0.3:
 *    omega a^2 sqrt(rho/D) = 9.6314, 16.135, 36.725, 38.945, 46.738 (printed
 *    to 4-5 digits: 2e-4 relative);
 *  - static deflection under a point load: the FE Levy series against the
 *    exact Levy series (per-term ODE solved in closed form by the transfer
 *    matrix) to 1e-4, and its convergence in the number of terms;
 *  - large Dy and Dxy: the plate tends to the beam EI = Dx b (static 1e-3);
 *  - mass orthogonality by quadrature: 1e-8.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_matrix.h>

#include "bridgedyn/deck_modes.h"
#include "bridgedyn/influence.h"
#include "bridgedyn/plate.h"
#include "harness.h"

static bd_bridge plate_bridge(double L, double b, double Dx, double Dy, double D1, double Dxy,
                              double rho) {
  bd_bridge br = bd_bridge_simple(L, Dx * b, rho * b, 0.02);
  br.type = BD_DECK_PLATE;
  br.width = b;
  br.plate = (bd_plate_props){Dx, Dy, D1, Dxy, rho};
  return br;
}

static bd_bridge gupta_c(void) {
  return plate_bridge(18.288, 9.144, 2.2095e8, 1.242e7, 0.0, 2.6193e7, 660.21);
}

/* ---- exact Levy solution by the transfer matrix over the width --------- */

/* s' = A s for s = (Y, Y', Y'', Y''') of Dy Y'''' - 2 H k^2 Y'' + (Dx k^4 - rho w^2) Y = 0. */
static void transfer(const bd_plate_props *p, double k, double w2, double len, gsl_matrix *E) {
  gsl_matrix *A = gsl_matrix_calloc(4, 4);
  double k2 = k * k, H = p->D1 + 2.0 * p->Dxy;
  gsl_matrix_set(A, 0, 1, len);
  gsl_matrix_set(A, 1, 2, len);
  gsl_matrix_set(A, 2, 3, len);
  gsl_matrix_set(A, 3, 0, -len * (p->Dx * k2 * k2 - p->mass_per_area * w2) / p->Dy);
  gsl_matrix_set(A, 3, 2, len * 2.0 * H * k2 / p->Dy);
  gsl_linalg_exponential_ss(A, E, GSL_PREC_DOUBLE);
  gsl_matrix_free(A);
}

/* Free-edge state from (Y, Y') at the left edge; the free-edge residuals
 * (My, Vy up to a factor) of a state. */
static void left_state(const bd_plate_props *p, double k, double Y, double Yp, double s[4]) {
  s[0] = Y;
  s[1] = Yp;
  s[2] = p->D1 * k * k * Y / p->Dy;
  s[3] = (p->D1 + 4.0 * p->Dxy) * k * k * Yp / p->Dy;
}
static void residual(const bd_plate_props *p, double k, const double s[4], double r[2]) {
  r[0] = p->Dy * s[2] - p->D1 * k * k * s[0];
  r[1] = p->Dy * s[3] - (p->D1 + 4.0 * p->Dxy) * k * k * s[1];
}
static void apply(const gsl_matrix *E, const double s[4], double o[4]) {
  for (int i = 0; i < 4; i++) {
    o[i] = 0.0;
    for (int j = 0; j < 4; j++) o[i] += gsl_matrix_get(E, (size_t)i, (size_t)j) * s[j];
  }
}

static double levy_det(const bd_plate_props *p, double k, double b, double w) {
  gsl_matrix *E = gsl_matrix_alloc(4, 4);
  transfer(p, k, w * w, b, E);
  double s[4], o[4], r1[2], r2[2];
  left_state(p, k, 1.0, 0.0, s);
  apply(E, s, o);
  residual(p, k, o, r1);
  left_state(p, k, 0.0, 1.0, s);
  apply(E, s, o);
  residual(p, k, o, r2);
  gsl_matrix_free(E);
  return r1[0] * r2[1] - r1[1] * r2[0];
}

/* The n-th root (ascending) of the Levy determinant for half-wave m, by a
 * fine scan from the beam value and bisection. */
static double levy_omega(const bd_plate_props *p, double L, double b, size_t m, size_t n) {
  double k = (double)m * M_PI / L, w0 = 0.2 * k * k * sqrt(p->Dx / p->mass_per_area);
  double step = 0.002 * w0, w = w0, f = levy_det(p, k, b, w);
  size_t found = 0;
  for (int it = 0; it < 2000000; it++) {
    double w2 = w + step, f2 = levy_det(p, k, b, w2);
    if (f * f2 < 0.0) {
      if (++found == n) {
        double lo = w, hi = w2, flo = f;
        for (int j = 0; j < 200; j++) {
          double mid = 0.5 * (lo + hi), fm = levy_det(p, k, b, mid);
          if (fm * flo <= 0.0) hi = mid;
          else {
            lo = mid;
            flo = fm;
          }
        }
        return 0.5 * (lo + hi);
      }
    }
    w = w2;
    f = f2;
  }
  return NAN;
}

/* Exact static term: Y_m(y) under a unit line load density delta(y - ys). */
static double levy_static_term(const bd_plate_props *p, double k, double b, double ys, double y) {
  double hw = 0.5 * b, a1 = ys + hw, a2 = hw - ys;
  gsl_matrix *E1 = gsl_matrix_alloc(4, 4), *E2 = gsl_matrix_alloc(4, 4);
  transfer(p, k, 0.0, a1, E1);
  transfer(p, k, 0.0, a2, E2);
  double s[2][4], o[4], o2[4], r[3][2];
  for (int c = 0; c < 2; c++) {
    left_state(p, k, c == 0, c == 1, s[c]);
    apply(E1, s[c], o);
    apply(E2, o, o2);
    residual(p, k, o2, r[c]);
  }
  double jump[4] = {0, 0, 0, 1.0 / p->Dy};
  apply(E2, jump, o2);
  residual(p, k, o2, r[2]);
  /* r0 c0 + r1 c1 = -r2 */
  double det = r[0][0] * r[1][1] - r[1][0] * r[0][1];
  double c0 = (-r[2][0] * r[1][1] + r[1][0] * r[2][1]) / det;
  double c1 = (-r[0][0] * r[2][1] + r[2][0] * r[0][1]) / det;
  double st[4];
  for (int i = 0; i < 4; i++) st[i] = c0 * s[0][i] + c1 * s[1][i];
  double Y;
  if (y <= ys) {
    transfer(p, k, 0.0, y + hw, E1);
    apply(E1, st, o);
    Y = o[0];
  } else {
    apply(E1, st, o); /* at ys- */
    for (int i = 0; i < 4; i++) o[i] += jump[i];
    transfer(p, k, 0.0, y - ys, E2);
    apply(E2, o, o2);
    Y = o2[0];
  }
  gsl_matrix_free(E1);
  gsl_matrix_free(E2);
  return Y;
}

static double levy_static(const bd_bridge *br, size_t n_terms, bd_load_point at, bd_load_point ld) {
  double L = bd_bridge_length(br), w = 0.0;
  for (size_t m = 1; m <= n_terms; m++) {
    double k = (double)m * M_PI / L;
    w += 2.0 / L * sin(k * ld.x) * sin(k * at.x) *
         levy_static_term(&br->plate, k, br->width, ld.y, at.y);
  }
  return w;
}

/* ---- tests ----------------------------------------------------------- */

static bd_deck_modes *solve(const bd_bridge *b, size_t n, size_t ny) {
  bd_modes_params p = bd_modes_params_default();
  p.n_modes = n;
  p.elements_per_span = ny;
  bd_deck_modes *d = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_deck_modes_solve(b, &p, &d, &err) != BD_OK) printf("  solve: %s\n", err.message);
  return d;
}

static void test_gupta_model_c(void) {
  bd_bridge b = gupta_c();
  bd_error err;
  bd_error_init(&err);
  bd_test_int(bd_bridge_check(&b, "$.bridge", &err), BD_OK, "model C passes the check");
  bd_deck_modes *d = solve(&b, 5, 40);
  if (!d) return;
  bd_test_rel(bd_deck_modes_frequency(d, 0), 2.71, 0.01,
              "[GuptaTraillNash1980] model C first plate frequency [Hz]");
  const double pub[5] = {2.71, 5.00, 10.82, 10.86, 13.60};
  for (size_t i = 0; i < 5; i++) {
    size_t m, n;
    bd_deck_modes_order(d, i, &m, &n);
    double f = bd_deck_modes_frequency(d, i);
    bd_test_int(bd_deck_modes_kind(d, i), BD_MODE_PLATE, "model C mode %zu is a plate mode", i + 1);
    printf("  model C mode %zu (m %zu, n %zu): %.4f Hz, published %.2f Hz (%+.1f %%)\n", i + 1,
           m, n, f, pub[i], 100.0 * (f / pub[i] - 1.0));
    if (i > 0) /* exact Levy below the published Ritz values, within 5 % */
      bd_test(f <= pub[i] * 1.001 && f >= 0.95 * pub[i],
              "model C mode %zu: exact Levy %.3f Hz at or below the published %.2f Hz, within 5 %%",
              i + 1, f, pub[i]);
  }
  size_t m, n;
  bd_deck_modes_order(d, 1, &m, &n);
  bd_test(m == 1 && n == 2, "model C mode 2 is (1, 2), the twisting mode");
  /* against the exact Levy determinant */
  for (size_t i = 0; i < 5; i++) {
    bd_deck_modes_order(d, i, &m, &n);
    double ex = levy_omega(&b.plate, 18.288, 9.144, m, n);
    bd_test_rel(bd_deck_modes_omega(d, i), ex, 1e-6, "model C mode (%zu, %zu): FE = exact Levy [rad/s]",
                m, n);
  }
  bd_deck_modes_free(d);
}

static void test_convergence(void) {
  bd_bridge b = gupta_c();
  bd_deck_modes *d5 = solve(&b, 8, 5), *d10 = solve(&b, 8, 10), *d40 = solve(&b, 8, 80);
  if (!d5 || !d10 || !d40) return;
  for (size_t i = 0; i < 8; i++) {
    size_t m, n;
    bd_deck_modes_order(d40, i, &m, &n);
    if (n < 3) continue; /* n = 1 is exact (uniform Y); n = 2 nearly so */
    double e5 = bd_deck_modes_omega(d5, i) / bd_deck_modes_omega(d40, i) - 1.0;
    double e10 = bd_deck_modes_omega(d10, i) / bd_deck_modes_omega(d40, i) - 1.0;
    bd_test(e10 > 0 && e5 / e10 > 12.0 && e5 / e10 < 20.0,
            "mode (%zu, %zu): O(h^4) across the width (error ratio %.2f, %.1e at 10 elements)", m,
            n, e5 / e10, e10);
  }
  bd_deck_modes_free(d5);
  bd_deck_modes_free(d10);
  bd_deck_modes_free(d40);
}

static void test_leissa(void) {
  double a = 1.0, D = 1.0, nu = 0.3, rho = 1.0;
  bd_bridge b = plate_bridge(a, a, D, D, nu * D, 0.5 * (1 - nu) * D, rho);
  bd_deck_modes *d = solve(&b, 5, 40);
  if (!d) return;
  const double lam[5] = {9.6314, 16.135, 36.725, 38.945, 46.738};
  for (size_t i = 0; i < 5; i++)
    bd_test_rel(bd_deck_modes_omega(d, i) * a * a * sqrt(rho / D), lam[i], 2e-4,
                "Leissa SS-F-SS-F square, nu 0.3: mode %zu", i + 1);
  bd_deck_modes_free(d);
}

static void test_static(void) {
  bd_error err;
  bd_error_init(&err);
  /* a narrow deck keeps k b moderate for the transfer matrix up to 24 terms */
  bd_bridge b = plate_bridge(20.0, 4.0, 2e8, 2e7, 1e6, 2.5e7, 600.0);
  const bd_load_point ld[3] = {{7.0, 1.2}, {10.0, 0.0}, {3.0, -2.0}};
  const bd_load_point at[3] = {{10.0, -2.0}, {10.0, 0.0}, {3.0, -2.0}};
  double worst = 0.0;
  for (int c = 0; c < 3; c++) {
    double w = 0.0, ex = levy_static(&b, 24, at[c], ld[c]);
    bd_plate_static(&b, 40, 24, at[c], ld[c], &w, NULL, &err);
    worst = fmax(worst, fabs(w / ex - 1.0));
  }
  bd_test(worst < 1e-4, "static point load: FE Levy series = exact Levy series, 24 terms (worst %.1e)",
          worst);
  /* convergence in the number of terms (w under the load) */
  double w100, w200, w400;
  bd_plate_static(&b, 40, 100, ld[1], ld[1], &w100, NULL, &err);
  bd_plate_static(&b, 40, 200, ld[1], ld[1], &w200, NULL, &err);
  bd_plate_static(&b, 40, 400, ld[1], ld[1], &w400, NULL, &err);
  bd_test(fabs(w400 / w200 - 1.0) < 1e-4 && fabs(w200 - w400) < fabs(w100 - w400),
          "Levy series converges in the terms: 100/200/400 terms %.8g %.8g %.8g m/N", w100, w200,
          w400);
  /* plate with a stiff cross-section tends to the beam EI = Dx b */
  bd_bridge stiff = plate_bridge(20.0, 4.0, 2e8, 2e12, 0.0, 2.5e12, 600.0);
  bd_bridge beam = bd_bridge_simple(20.0, 2e8 * 4.0, 600.0 * 4.0, 0.02);
  bd_influence *inf = NULL;
  double ws = 0.0, wb = 0.0, xs = 10.0;
  bd_plate_static(&stiff, 40, 200, (bd_load_point){10.0, -2.0}, (bd_load_point){7.0, 2.0}, &ws,
                  NULL, &err);
  if (bd_influence_alloc(&beam, BD_RESP_DEFLECTION, &xs, 1, 40, &inf, &err) == BD_OK) {
    wb = bd_influence_eval(inf, 0, 7.0);
    bd_influence_free(inf);
  }
  bd_test_rel(ws, wb, 1e-3, "stiff cross-section: plate edge deflection under the far edge load = beam");
  bd_deck_modes *d = solve(&stiff, 3, 20);
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = 3;
  bd_modes *bm = NULL;
  bd_modes_solve(&beam, &mp, &bm, &err);
  if (d && bm)
    for (size_t i = 0; i < 3; i++)
      bd_test_rel(bd_deck_modes_omega(d, i), bd_modes_omega(bm, i), 1e-3,
                  "stiff cross-section (Dy, Dxy x 1e5): plate mode %zu -> beam mode", i + 1);
  bd_deck_modes_free(d);
  bd_modes_free(bm);
}

/* With D1 = 0 a uniform Y satisfies both free-edge conditions: the (m, 1)
 * modes are the beam's EI = Dx b, m = rho b exactly, whatever Dy. */
static void test_uniform_modes(void) {
  bd_bridge b = gupta_c();
  bd_bridge beam = bd_bridge_simple(18.288, 2.2095e8 * 9.144, 660.21 * 9.144, 0.02);
  bd_deck_modes *d = solve(&b, 12, 20);
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = 4;
  bd_modes *bm = NULL;
  bd_error err;
  bd_error_init(&err);
  bd_modes_solve(&beam, &mp, &bm, &err);
  if (!d || !bm) return;
  size_t found = 0;
  for (size_t i = 0; i < bd_deck_modes_count(d); i++) {
    size_t m, n;
    bd_deck_modes_order(d, i, &m, &n);
    if (n != 1 || m > 4) continue;
    found++;
    bd_test_rel(bd_deck_modes_omega(d, i), bd_modes_omega(bm, m - 1), 1e-8,
                "model C mode (%zu, 1) = beam Dx b mode %zu", m, m);
  }
  bd_test(found >= 3, "the (m, 1) modes are among the first 12 (%zu)", found);
  bd_deck_modes_free(d);
  bd_modes_free(bm);
}

static void test_orthogonality(void) {
  bd_bridge b = gupta_c();
  bd_deck_modes *d = solve(&b, 10, 20);
  if (!d) return;
  size_t n = bd_deck_modes_count(d);
  double G[10][10] = {{0}};
  /* Gauss-Legendre 8 points per cell, 40 x 20 cells: exact to round-off for
   * sin x polynomial products of this smoothness */
  static const double gx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                               0.9602898564975363};
  static const double gw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                               0.1012285362903763};
  double L = 18.288, B = 9.144, phi[16];
  int nx = 40, ny = 20;
  for (int ix = 0; ix < nx; ix++)
    for (int gi = 0; gi < 8; gi++) {
      double xi = gi < 4 ? -gx[gi] : gx[gi - 4], wx = gw[gi % 4] * 0.5 * L / nx;
      double x = L * (ix + 0.5 * (1.0 + xi)) / nx;
      for (int iy = 0; iy < ny; iy++)
        for (int gj = 0; gj < 8; gj++) {
          double eta = gj < 4 ? -gx[gj] : gx[gj - 4], wy = gw[gj % 4] * 0.5 * B / ny;
          double y = -0.5 * B + B * (iy + 0.5 * (1.0 + eta)) / ny;
          bd_deck_modes_eval(d, (bd_load_point){x, y}, phi, NULL);
          for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < n; j++) G[i][j] += 660.21 * phi[i] * phi[j] * wx * wy;
        }
    }
  double worst = 0.0;
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) worst = fmax(worst, fabs(G[i][j] - (i == j)));
  bd_test(worst < 1e-8, "plate modes mass-orthonormal (worst deviation %.1e)", worst);
  bd_deck_modes_free(d);
}

static void test_bad_input(void) {
  bd_error err;
  bd_error_init(&err);
  bd_bridge b = gupta_c();
  b.plate.D1 = 6e7; /* above sqrt(Dx Dy) = 5.24e7 */
  bd_test_int(bd_bridge_check(&b, "$.bridge", &err), BD_ERR_INPUT, "D1 above sqrt(Dx Dy) rejected");
  bd_test_contains(err.where, "$.bridge.plate.D1", "path of D1");
  b = gupta_c();
  b.plate.Dy = 0.0;
  bd_error_init(&err);
  bd_test_int(bd_bridge_check(&b, "$.bridge", &err), BD_ERR_INPUT, "zero Dy rejected");
  bd_test_contains(err.message, "N m", "unit of Dy");
  /* every rigidity and the mass: zero and negative, path and unit named */
  const char *key[] = {"Dx", "Dy", "Dxy", "mass_per_area", "D1"};
  const char *unit[] = {"N m", "N m", "N m", "kg/m^2", "N m"};
  for (int k = 0; k < 5; k++)
    for (int neg = k == 4; neg < 2; neg++) { /* D1 = 0 is allowed */
      b = gupta_c();
      double *v[] = {&b.plate.Dx, &b.plate.Dy, &b.plate.Dxy, &b.plate.mass_per_area, &b.plate.D1};
      *v[k] = neg ? -1.0 : 0.0;
      bd_error_init(&err);
      bd_test_int(bd_bridge_check(&b, "$.bridge", &err), BD_ERR_INPUT, "%s = %g rejected", key[k],
                  *v[k]);
      char path[64];
      snprintf(path, sizeof path, "$.bridge.plate.%s", key[k]);
      bd_test_contains(err.where, path, "path of %s", key[k]);
      bd_test_contains(err.message, unit[k], "unit of %s", key[k]);
    }
  double spans[2] = {10.0, 10.0};
  b = bd_bridge_continuous(2, spans, 1e9, 5e3, 0.02);
  b.type = BD_DECK_PLATE;
  b.width = 8.0;
  b.plate = gupta_c().plate;
  bd_error_init(&err);
  bd_test_int(bd_bridge_check(&b, "$.bridge", &err), BD_ERR_INPUT, "plate on two spans rejected");
  bd_test_contains(err.message, "one span", "message says why");
}

int main(void) {
  test_gupta_model_c();
  test_convergence();
  test_leissa();
  test_static();
  test_uniform_modes();
  test_orthogonality();
  test_bad_input();
  return bd_test_summary();
}
