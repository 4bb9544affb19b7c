/* test_influence.c - exact static influence lines and static extremes.
 *
 * References: hand formulas of elementary beam statics (simple span:
 * moment, shear, reactions, Maxwell deflection; fixed-fixed and cantilever
 * end moments; two equal continuous spans by the three-moment equation:
 * M_B = -P a b (L + a) / (4 L^2)).  The claim under test is exactness: the
 * Hermite FE influence lines equal the closed forms everywhere, BETWEEN nodes
 * too, so the tolerance is 1e-10 relative to the largest ordinate (round-off
 * of a Cholesky solve on a few hundred DOFs is ~1e-13).  Static extremes of
 * the HS20-44 truck (8, 32, 32 kip at 14 ft, 14 ft; 1 kip = 4448.2216 N,
 * 1 ft = 0.3048 m) are hand-derived in the comments.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "bridgedyn/influence.h"
#include "harness.h"

#define KIP 4448.2216 /* [N] */
#define FT 0.3048     /* [m] */
#define EXACT 1e-10   /* relative to the largest ordinate */

static bd_influence *make(const bd_bridge *b, bd_response_kind kind,
                          const double *x, size_t n, size_t eps) {
  bd_influence *il = NULL;
  bd_error err;
  bd_error_init(&err);
  bd_status st = bd_influence_alloc(b, kind, x, n, eps, &il, &err);
  bd_test_int(st, BD_OK, "influence alloc kind %d (%s)", (int)kind, err.message);
  return il;
}

/* Largest |IL - closed form| over 997 load positions (most between nodes),
 * relative to `scale`. */
static double worst(const bd_influence *il, size_t s, double L,
                    double (*ref)(double a, const void *ctx), const void *ctx,
                    double scale) {
  double w = 0.0;
  for (int i = 0; i <= 996; i++) {
    double a = L * (double)i / 996.0;
    w = fmax(w, fabs(bd_influence_eval(il, s, a) - ref(a, ctx)) / scale);
  }
  return w;
}

typedef struct {
  double L, xs, EI;
} simple_ctx;

static double ref_moment(double a, const void *c) {
  const simple_ctx *p = c;
  return a <= p->xs ? a * (p->L - p->xs) / p->L : p->xs * (p->L - a) / p->L;
}
/* V(x_s) = -a/L for a load left of the section, 1 - a/L for a load at or right of it. */
static double ref_shear(double a, const void *c) {
  const simple_ctx *p = c;
  return a < p->xs ? -a / p->L : 1.0 - a / p->L;
}
/* Maxwell: deflection at x_s for a unit load at a (x <= a: b x (L^2-b^2-x^2)/(6 EI L)). */
static double ref_deflection(double a, const void *c) {
  const simple_ctx *p = c;
  double L = p->L, x = p->xs;
  if (x <= a) {
    double b = L - a;
    return b * x * (L * L - b * b - x * x) / (6.0 * p->EI * L);
  }
  double xr = L - x;
  return a * xr * (L * L - a * a - xr * xr) / (6.0 * p->EI * L);
}
static double ref_r0(double a, const void *c) { return 1.0 - a / ((const simple_ctx *)c)->L; }
static double ref_r1(double a, const void *c) { return a / ((const simple_ctx *)c)->L; }

static void test_simple_span(void) {
  const double L = 20.0, EI = 3.0e10;
  bd_bridge b = bd_bridge_simple(L, EI, 1e4, 0.0);
  const double xs[3] = {10.0, 7.3, 0.0};
  /* 7 elements per span: nodes at irrational-ish positions, so most of the
   * 997 test positions are between nodes. */
  bd_influence *M = make(&b, BD_RESP_MOMENT, xs, 3, 7);
  bd_influence *V = make(&b, BD_RESP_SHEAR, xs, 3, 7);
  bd_influence *W = make(&b, BD_RESP_DEFLECTION, xs, 3, 7);
  const double sup[2] = {0.0, 1.0};
  bd_influence *R = make(&b, BD_RESP_REACTION, sup, 2, 7);
  if (!M || !V || !W || !R) return;
  for (size_t s = 0; s < 3; s++) {
    simple_ctx c = {L, xs[s], EI};
    double mmax = xs[s] * (L - xs[s]) / L;
    if (mmax > 0.0)
      bd_test_abs(worst(M, s, L, ref_moment, &c, mmax), 0.0, EXACT,
                  "simple span moment IL at %g m (a/2 at midspan) exact between nodes", xs[s]);
    bd_test_abs(worst(V, s, L, ref_shear, &c, 1.0), 0.0, EXACT,
                "simple span shear IL at %g m exact", xs[s]);
    if (mmax > 0.0) {
      double wmax = ref_deflection(xs[s], &c);
      bd_test_abs(worst(W, s, L, ref_deflection, &c, wmax), 0.0, EXACT,
                  "simple span deflection IL at %g m = Maxwell closed form", xs[s]);
    }
  }
  /* Midspan deflection under a midspan load: L^3 / (48 EI). */
  bd_test_rel(bd_influence_eval(W, 0, 10.0), L * L * L / (48.0 * EI), EXACT, "w(L/2) = L^3/(48 EI)");
  bd_test_rel(bd_influence_eval(M, 0, 10.0), L / 4.0, EXACT, "M(L/2) = L/4");
  /* Shear convention: a load exactly at the section counts as just right of it. */
  bd_test_rel(bd_influence_eval(V, 1, 7.3), 1.0 - 7.3 / L, EXACT, "V(7.3; a = 7.3) = 1 - a/L (right limit)");
  bd_test_rel(bd_influence_eval(V, 1, 7.3 - 1e-9), -(7.3 - 1e-9) / L, 1e-8, "V(7.3; a = 7.3-) = -a/L");
  bd_test_rel(bd_influence_eval(V, 2, 0.0), 1.0, EXACT, "end shear V(0+; a = 0) = 1");
  /* At x_s = L the section is L- and a load at L counts as left of it:
   * V(L-; a) = -a/L on the whole span, -1 at a = L. */
  const double xl[1] = {L};
  bd_influence *VL = make(&b, BD_RESP_SHEAR, xl, 1, 7);
  if (VL) {
    double w = 0.0;
    for (int i = 0; i <= 100; i++) {
      double a = L * (double)i / 100.0;
      w = fmax(w, fabs(bd_influence_eval(VL, 0, a) + a / L));
    }
    bd_test_abs(w, 0.0, EXACT, "end shear V(L-; a) = -a/L, -1 at a = L");
  }
  bd_influence_free(VL);
  simple_ctx c = {L, 0.0, EI};
  bd_test_abs(worst(R, 0, L, ref_r0, &c, 1.0), 0.0, EXACT, "reaction at support 0 = 1 - a/L");
  bd_test_abs(worst(R, 1, L, ref_r1, &c, 1.0), 0.0, EXACT, "reaction at support 1 = a/L");
  bd_test_rel(bd_influence_section(R, 1), L, 1e-15, "reaction section 1 at x = L");
  bd_test_int((long)bd_influence_count(M), 3, "count");
  bd_test_int(bd_influence_kind(V), BD_RESP_SHEAR, "kind");
  bd_test_abs(bd_influence_eval(M, 0, -1.0), 0.0, 0.0, "outside: 0");
  bd_test_abs(bd_influence_eval(M, 0, L + 1.0), 0.0, 0.0, "outside: 0");
  bd_influence_free(M);
  bd_influence_free(V);
  bd_influence_free(W);
  bd_influence_free(R);
}

/* Two equal continuous spans L (pinned A, B, C).  Load at a from A in span 1
 * (b = L - a): M_B = -a b (L + a) / (4 L^2) (three-moment equation),
 * R_C = M_B / L, R_A = (b + M_B)/L, R_B = a/L - 2 M_B / L; span 2 by symmetry.
 * V(B+) = -R_C for a load in span 1. */
static double mb(double a, double L) {
  if (a > L) a = 2.0 * L - a;
  double b = L - a;
  return -a * b * (L + a) / (4.0 * L * L);
}
static double ref_mb(double a, const void *c) { return mb(a, *(const double *)c); }
static double ref_rb(double a, const void *c) {
  double L = *(const double *)c, aa = a > L ? 2.0 * L - a : a;
  return aa / L - 2.0 * mb(a, L) / L;
}
static double ref_ra(double a, const void *c) {
  double L = *(const double *)c;
  if (a <= L) return (L - a + mb(a, L)) / L;
  return mb(a, L) / L; /* load in span 2: R_A like R_C of the mirror case */
}

static void test_two_spans(void) {
  const double L = 20.0, EI = 3.0e10;
  const double spans[2] = {L, L};
  bd_bridge b = bd_bridge_continuous(2, spans, EI, 1e4, 0.0);
  const double xs[1] = {L};
  bd_influence *M = make(&b, BD_RESP_MOMENT, xs, 1, 7);
  bd_influence *V = make(&b, BD_RESP_SHEAR, xs, 1, 7);
  const double sup[2] = {1.0, 0.0};
  bd_influence *R = make(&b, BD_RESP_REACTION, sup, 2, 7);
  if (!M || !V || !R) return;
  double scale = L / (6.0 * sqrt(3.0)); /* |M_B| max, at a = L/sqrt(3) */
  bd_test_abs(worst(M, 0, 2.0 * L, ref_mb, &L, scale), 0.0, EXACT,
              "2 spans: hogging M_B IL = -a b (L+a)/(4L^2), exact between nodes");
  bd_test_rel(bd_influence_eval(M, 0, 10.0), -10.0 * 10.0 * 30.0 / (4.0 * L * L), EXACT,
              "2 spans: M_B for a unit load at mid first span = -3L/32");
  bd_test_abs(worst(R, 0, 2.0 * L, ref_rb, &L, 1.0), 0.0, EXACT, "2 spans: R_B IL exact");
  bd_test_rel(bd_influence_eval(R, 0, 10.0), 0.5 + 2.0 * 3.0 / 32.0, EXACT,
              "2 spans: R_B for a load at mid first span = 11/16");
  bd_test_abs(worst(R, 1, 2.0 * L, ref_ra, &L, 1.0), 0.0, EXACT, "2 spans: R_A IL exact");
  /* Shear just right of the pier (includes R_B): load in span 1: V = -R_C = -M_B/L. */
  double vmax = 0.0;
  for (int i = 1; i < 200; i++) {
    double a = L * (double)i / 200.0;
    vmax = fmax(vmax, fabs(bd_influence_eval(V, 0, a) + mb(a, L) / L));
  }
  bd_test_abs(vmax, 0.0, EXACT, "2 spans: V(B+) = -M_B/L for loads in span 1");
  bd_influence_free(M);
  bd_influence_free(V);
  bd_influence_free(R);
}

/* Two spans with EI2 = 3 EI1 (segment boundary on the pier): the
 * three-moment equation 2 M_B (L/EI1 + L/EI2) = -a (L^2 - a^2)/(L EI1) gives
 * M_B = -a (L^2 - a^2) EI2 / (2 L^2 (EI1 + EI2)) for a load in span 1. */
static void test_two_spans_two_sections(void) {
  const double L = 20.0, EI1 = 2e10, EI2 = 6e10;
  const double spans[2] = {L, L};
  bd_bridge b = bd_bridge_continuous(2, spans, EI1, 1e4, 0.0);
  b.n_segments = 2;
  b.segment[0] = (bd_segment){L, EI1, 1e4};
  b.segment[1] = (bd_segment){L, EI2, 2e4};
  const double xs[1] = {L};
  bd_influence *M = make(&b, BD_RESP_MOMENT, xs, 1, 7);
  if (!M) return;
  double w = 0.0;
  for (int i = 0; i <= 333; i++) {
    double a = L * (double)i / 333.0;
    double ref = -a * (L * L - a * a) * EI2 / (2.0 * L * L * (EI1 + EI2));
    w = fmax(w, fabs(bd_influence_eval(M, 0, a) - ref) / (0.1 * L));
  }
  bd_test_abs(w, 0.0, EXACT, "2 spans, EI2 = 3 EI1: M_B IL exact (three-moment equation)");
  bd_influence_free(M);
}

/* Fixed-fixed span: M_A = -a b^2 / L^2; cantilever (fixed at 0): M(0) = -a,
 * V(0+) = 1, reaction 1. */
static double ref_ma_ff(double a, const void *c) {
  double L = *(const double *)c, b = L - a;
  return -a * b * b / (L * L);
}
static double ref_cant_m(double a, const void *c) { (void)c; return -a; }
static double ref_one(double a, const void *c) { (void)a; (void)c; return 1.0; }

static void test_fixed(void) {
  const double L = 15.0;
  bd_bridge b = bd_bridge_simple(L, 2e10, 1e4, 0.0);
  b.support[0] = b.support[1] = BD_SUPPORT_FIXED;
  const double x0[1] = {0.0};
  bd_influence *M = make(&b, BD_RESP_MOMENT, x0, 1, 9);
  if (M) bd_test_abs(worst(M, 0, L, ref_ma_ff, &L, 4.0 * L / 27.0), 0.0, EXACT,
                     "fixed-fixed: M_A = -a b^2/L^2");
  bd_influence_free(M);
  b.support[1] = BD_SUPPORT_FREE;
  M = make(&b, BD_RESP_MOMENT, x0, 1, 9);
  bd_influence *V = make(&b, BD_RESP_SHEAR, x0, 1, 9);
  bd_influence *R = make(&b, BD_RESP_REACTION, x0, 1, 9);
  if (M && V && R) {
    bd_test_abs(worst(M, 0, L, ref_cant_m, NULL, L), 0.0, EXACT, "cantilever: M(0) = -a");
    bd_test_abs(worst(V, 0, L, ref_one, NULL, 1.0), 0.0, EXACT, "cantilever: V(0+) = 1");
    bd_test_abs(worst(R, 0, L, ref_one, NULL, 1.0), 0.0, EXACT, "cantilever: reaction = 1");
  }
  bd_influence_free(M);
  bd_influence_free(V);
  bd_influence_free(R);
}

static const double HS_F[3] = {8.0 * KIP, 32.0 * KIP, 32.0 * KIP};
static const double HS_O[3] = {0.0, 14.0 * FT, 28.0 * FT};

static void test_extremes_simple(void) {
  for (int k = 0; k < 2; k++) {
    double Lft = k == 0 ? 100.0 : 300.0, L = Lft * FT;
    bd_bridge b = bd_bridge_simple(L, 5e10, 1e4, 0.0);
    const double mid[1] = {0.5 * L};
    bd_influence *M = make(&b, BD_RESP_MOMENT, mid, 1, 40);
    const double sup[2] = {0.0, 1.0};
    bd_influence *R = make(&b, BD_RESP_REACTION, sup, 2, 40);
    if (!M || !R) continue;
    /* Midspan IL = a/2 (a <= L/2), peak L/4.  The IL is piecewise linear, so
     * the maximum has an axle on the peak; with the middle 32 kip axle there:
     * M = 8 (L/2-14)/2 + 32 L/4 + 32 (L/2-14)/2 [kip ft]:
     *   100 ft: 8*18 + 32*25 + 32*18 = 1520 kip ft (rear axle on the peak:
     *   1464, front: 1128);  300 ft: 8*68 + 32*75 + 32*68 = 5120 kip ft. */
    double hand = 8.0 * (Lft / 2.0 - 14.0) / 2.0 + 32.0 * Lft / 4.0 + 32.0 * (Lft / 2.0 - 14.0) / 2.0;
    bd_test_rel(hand, k == 0 ? 1520.0 : 5120.0, 1e-15, "hand value %g ft", Lft);
    bd_extreme e = bd_influence_extreme(M, 0, HS_F, HS_O, 3, 0.0);
    bd_test_rel(e.max, hand * KIP * FT, 1e-10, "HS20-44 max midspan moment, %g ft span", Lft);
    bd_test_rel(e.front_max, 0.5 * L + 14.0 * FT, 1e-9, "front axle 14 ft past midspan");
    bd_test_abs(e.min, 0.0, 1e-9 * hand * KIP * FT, "simple span: no hogging");
    /* Left reaction, IL 1 - a/L: rear axle on the support (front at 28 ft):
     * 32 + 32 (L-14)/L + 8 (L-28)/L.  Right reaction, IL a/L: either the
     * front axle on the support, 8 + 32 (L-14)/L + 32 (L-28)/L, or the front
     * axle already off and the middle one on it, 32 + 32 (L-14)/L [kip]:
     * 100 ft: 58.56 vs 59.52 (the latter, front at L + 14 ft);
     * 300 ft: 67.52 vs 62.51 (the former, front at L). */
    double r0 = 32.0 + 32.0 * (Lft - 14.0) / Lft + 8.0 * (Lft - 28.0) / Lft;
    double r1a = 8.0 + 32.0 * (Lft - 14.0) / Lft + 32.0 * (Lft - 28.0) / Lft;
    double r1b = 32.0 + 32.0 * (Lft - 14.0) / Lft;
    double r1 = fmax(r1a, r1b), p1 = r1a > r1b ? L : L + 14.0 * FT;
    bd_extreme e0 = bd_influence_extreme(R, 0, HS_F, HS_O, 3, 0.0);
    bd_extreme e1 = bd_influence_extreme(R, 1, HS_F, HS_O, 3, 0.0);
    bd_test_rel(e0.max, r0 * KIP, 1e-10, "HS20-44 max left reaction %g ft = %.4f kip", Lft, r0);
    bd_test_rel(e0.front_max, 28.0 * FT, 1e-9, "left reaction: front at 28 ft");
    bd_test_rel(e1.max, r1 * KIP, 1e-10, "HS20-44 max right reaction %g ft = %.4f kip", Lft, r1);
    bd_test_rel(e1.front_max, p1, 1e-9, "right reaction: front at %s", r1a > r1b ? "L" : "L + 14 ft");
    bd_influence_free(M);
    bd_influence_free(R);
  }
}

/* Two 20 m continuous spans: the M_B influence line is the smooth cubic
 * -a b (L+a)/(4L^2) in each span, so the HS20 extreme is an interior
 * stationary point, found here independently by a fine scan of the closed
 * form (step 1 mm) refined by golden section. */
static double truck_mb(double p, double L) {
  double r = 0.0;
  for (int j = 0; j < 3; j++) {
    double a = p - HS_O[j];
    if (a >= 0.0 && a <= 2.0 * L) r += HS_F[j] * mb(a, L);
  }
  return r;
}

static void test_extremes_two_spans(void) {
  const double L = 20.0;
  const double spans[2] = {L, L};
  bd_bridge b = bd_bridge_continuous(2, spans, 3e10, 1e4, 0.0);
  const double xs[1] = {L};
  bd_influence *M = make(&b, BD_RESP_MOMENT, xs, 1, 40);
  if (!M) return;
  double pmax = 2.0 * L + 28.0 * FT, best = 0.0, pbest = 0.0;
  for (int i = 0; i <= (int)(pmax * 1000.0); i++) {
    double p = (double)i / 1000.0, r = truck_mb(p, L);
    if (r < best) {
      best = r;
      pbest = p;
    }
  }
  double lo = pbest - 1e-3, hi = pbest + 1e-3;
  for (int it = 0; it < 80; it++) {
    double c = hi - 0.618034 * (hi - lo), d = lo + 0.618034 * (hi - lo);
    if (truck_mb(c, L) < truck_mb(d, L)) hi = d; else lo = c;
  }
  best = truck_mb(0.5 * (lo + hi), L);
  bd_extreme e = bd_influence_extreme(M, 0, HS_F, HS_O, 3, 0.0);
  bd_test_rel(e.min, best, 1e-9, "2 x 20 m: HS20-44 max hogging M_B = %.1f N m", best);
  bd_test_rel(truck_mb(e.front_min, L), e.min, 1e-9, "reported front position gives the value");
  bd_test_abs(e.max, 0.0, 1e-9 * fabs(best), "M_B is never sagging under downward loads");
  bd_test(best < -0.05 * 72.0 * KIP * L, "the extreme is substantial (test can fail)");
  bd_influence_free(M);
}

static void test_errors(void) {
  bd_bridge b = bd_bridge_simple(20.0, 3e10, 1e4, 0.0);
  bd_influence *il = NULL;
  bd_error err;
  const double bad[1] = {25.0};
  bd_error_init(&err);
  bd_test_int(bd_influence_alloc(&b, BD_RESP_MOMENT, bad, 1, 0, &il, &err), BD_ERR_INPUT,
              "section outside the bridge: error");
  bd_test_contains(err.message, "25 m is outside", "message: %s", err.message);
  bd_test(il == NULL, "no object on error");
  const double sup[1] = {2.0};
  bd_error_init(&err);
  bd_test_int(bd_influence_alloc(&b, BD_RESP_REACTION, sup, 1, 0, &il, &err), BD_ERR_INPUT,
              "reaction at support 2 of a single span: error");
  const double half[1] = {0.5};
  bd_error_init(&err);
  bd_test_int(bd_influence_alloc(&b, BD_RESP_REACTION, half, 1, 0, &il, &err), BD_ERR_INPUT,
              "reaction at a non-integer index: error");
  b.support[1] = BD_SUPPORT_FREE;
  bd_error_init(&err);
  bd_test_int(bd_influence_alloc(&b, BD_RESP_MOMENT, half, 1, 0, &il, &err), BD_ERR_INPUT,
              "mechanism: error");
  bd_test(strcmp(err.where, "$.bridge.supports") == 0, "mechanism: where %s", err.where);
  bd_influence_free(NULL);
  bd_extreme e = bd_influence_extreme(NULL, 0, HS_F, HS_O, 3, 0.0);
  bd_test(e.max == 0.0 && e.min == 0.0, "NULL-safe extreme");
}

/* bd_influence_extremes shares each axle position's element search among a
 * batch of sections; every section must get bd_influence_extreme's result
 * alone, bit for bit (the value and the front position: the same positions
 * in the same order), for every kind, across the batch limit (70 sections)
 * and for a range that starts inside the lines.  Fails if a batch mixes up
 * its sections or the order of the positions. */
static void test_extremes_batch(void) {
  const double spans[3] = {12.0, 16.0, 12.0};
  bd_bridge b = bd_bridge_continuous(3, spans, 3e10, 1e4, 0.0);
  double xs[70];
  for (int i = 0; i < 70; i++) xs[i] = 40.0 * (double)i / 69.0;
  const double sup[4] = {0.0, 1.0, 2.0, 3.0};
  const double F[4] = {60e3, 120e3, 120e3, 90e3}, O[4] = {0.0, 3.5, 4.9, 31.0};
  bd_response_kind kinds[4] = {BD_RESP_DEFLECTION, BD_RESP_MOMENT, BD_RESP_SHEAR,
                               BD_RESP_REACTION};
  for (int k = 0; k < 4; k++) {
    size_t n = kinds[k] == BD_RESP_REACTION ? 4 : 70, s0 = kinds[k] == BD_RESP_REACTION ? 1 : 3;
    bd_influence *il = make(&b, kinds[k], kinds[k] == BD_RESP_REACTION ? sup : xs, n, 20);
    if (!il) return;
    bd_extreme all[70];
    size_t bad = 0;
    bd_influence_extremes(il, s0, n - s0, F, O, 4, 0.0, all);
    for (size_t s = s0; s < n; s++) {
      bd_extreme one = bd_influence_extreme(il, s, F, O, 4, 0.0);
      if (memcmp(&one, &all[s - s0], sizeof one) != 0) bad++;
    }
    bd_test_int((long)bad, 0, "kind %d: %zu batched extremes = one section's, bit for bit", k,
                n - s0);
    bd_influence_extremes(il, n, 1, F, O, 4, 0.0, all);
    bd_test(all[0].max == 0.0 && all[0].min == 0.0, "kind %d: section out of range: zero", k);
    bd_influence_free(il);
  }
}

/* bd_influence_eval_all_from walks to the element from a hint: the values
 * must be bd_influence_eval_all's bit for bit, whatever the hint (0, the
 * last position's, past the mesh), at nodes, between them, at both ends and
 * off the bridge; the hint it leaves is the one a moving load reuses.
 * Fails if the walk stops in a wrong element (down from a hint past the
 * mesh, up from 0). */
static void test_eval_from(void) {
  const double spans[2] = {12.0, 16.0};
  bd_bridge b = bd_bridge_continuous(2, spans, 3e10, 1e4, 0.0);
  const double sup[3] = {0.0, 1.0, 2.0};
  bd_influence *R = make(&b, BD_RESP_REACTION, sup, 3, 8);
  if (!R) return;
  size_t bad = 0, moving = 0, far = (size_t)-1;
  for (int i = -3; i <= 283; i++) {
    double a = 0.1 * (double)i, ref[3], out[3];
    if (i == 120) a = 12.0; /* the pier node exactly */
    bd_influence_eval_all(R, a, ref);
    size_t starts[3] = {0, moving, far};
    for (int k = 0; k < 3; k++) {
      size_t h = starts[k];
      bd_influence_eval_all_from(R, a, out, &h);
      if (memcmp(ref, out, sizeof ref) != 0) bad++;
      if (k == 1) moving = h;
    }
  }
  bd_test_int((long)bad, 0, "eval_all_from = eval_all bit for bit (287 positions x 3 hints)");
  bd_influence_free(R);
}

int main(void) {
  gsl_set_error_handler_off();
  test_simple_span();
  test_two_spans();
  test_two_spans_two_sections();
  test_fixed();
  test_extremes_simple();
  test_extremes_two_spans();
  test_extremes_batch();
  test_eval_from();
  test_errors();
  return bd_test_summary();
}
