/* response_peak.c - the maxima of the response record between samples. */
#include <math.h>
#include <string.h>

#include "bridgedyn/influence.h"
#include "response_internal.h"

/* ---- peaks between samples ----------------------------------------------
 * The recorded maxima are refined inside each sampling interval (t1, t], so
 * that a coarse time step loses no peak:
 *  - kinks: the static part has a slope discontinuity where a force passes
 *    a section (moment; the point of a tent) and where it enters or leaves
 *    the bridge (reactions at the ends).  At that instant (positions and
 *    forces interpolated linearly between the samples, exact for constant
 *    speed and forces) the static part is evaluated exactly from the
 *    influence lines, the dynamic part interpolated linearly (it is smooth:
 *    the exact modal solution at the samples);
 *  - smooth peaks: where neither of the last two intervals had a kink at a
 *    point and the middle sample is a local extreme, the vertex of the
 *    parabola through the three samples (error O(h^3) instead of O(h^2)).
 * Points: deflection at the sections (0..ns-1), moment (ns..2ns-1),
 * reaction at the supports (2ns..). */

static bd_track *point_track(bd_response *r, size_t p) { return &r->tr_w[p]; /* point order */ }

/* Static response of influence line il at point s, th in [0, 1] of the way
 * from the last sample to the current one; force jfix sits at xfix. */
static double static_between(const bd_response *r, const bd_influence *il, size_t s, double th,
                             size_t nf, const double *x, const double *f, size_t jfix,
                             double xfix) {
  const bd_peak *pk = &r->pk;
  double sum = 0.0;
  for (size_t i = 0; i < nf; i++) {
    double xi = i == jfix ? xfix : pk->x1[i] + th * (x[i] - pk->x1[i]);
    double fi = pk->f1[i] + th * (f[i] - pk->f1[i]);
    if (xi >= 0.0 && xi <= r->length && fi != 0.0) sum += fi * bd_influence_eval(il, s, xi);
  }
  return sum;
}

static void track_between(bd_response *r, size_t p, double value_static, double th, double t) {
  const bd_peak *pk = &r->pk;
  double dyn = pk->dyn[p] + th * (pk->dnew[p] - pk->dyn[p]);
  bd_response_track(point_track(r, p), value_static + dyn, pk->t1 + th * (t - pk->t1));
  r->pk.state[p] = BD_PEAK_ROUGH;
}

/* Force j moved from x0 to x1 in (t1, t]: the kinks it made. */
static void force_kinks(bd_response *r, double t, size_t j, size_t nf, const double *x,
                        const double *f) {
  /* lo, hi only compared (fmin and fmax are calls; NaN returns below) */
  double x0 = r->pk.x1[j], x1 = x[j], lo = x0 < x1 ? x0 : x1, hi = x0 < x1 ? x1 : x0;
  size_t ns = r->ns, NONE_J = (size_t)-1;
  /* not moved, or wholly before or past the bridge: no section, support or
   * end passed */
  if (!(hi > lo) || hi < 0.0 || lo > r->length) return;
  /* the search from where force j's last one ended (j < BD_RESPONSE_PEAK_FORCES
   * whenever the instant is refined) */
  size_t s0 = bd_response_first_above_from(r->x, ns, lo, r->hint_sec[j]);
  for (size_t s = s0; s < ns && r->x[s] < hi; s++) {
    double th = (r->x[s] - x0) / (x1 - x0);
    track_between(r, s, static_between(r, r->il_w, s, th, nf, x, f, NONE_J, 0.0), th, t);
    track_between(r, ns + s, static_between(r, r->il_m, s, th, nf, x, f, NONE_J, 0.0), th, t);
  }
  for (size_t k = 0; k < r->n_rs; k++) {
    size_t sup = r->rs_idx[k];
    double xs = r->x_sup[sup];
    int at_end = xs <= 0.0 || xs >= r->length;
    if (!(xs > lo && xs < hi) && !(at_end && ((xs <= 0.0 && lo < 0.0 && hi >= 0.0) ||
                                             (xs >= r->length && lo <= r->length && hi > r->length))))
      continue;
    /* the force over the support (at an end: just on the bridge) */
    double th = (xs - x0) / (x1 - x0);
    track_between(r, 2 * ns + sup, static_between(r, r->il_r, k, th, nf, x, f, j, xs), th, t);
  }
  if ((x0 < 0.0) != (x1 < 0.0) || (x0 > r->length) != (x1 > r->length))
    memset(r->pk.state, BD_PEAK_ROUGH, 2 * ns + r->nsup); /* entry or exit: no smooth interval */
}

/* Vertex of the parabola through the last three samples at point p (the
 * middle one an extreme). */
static void smooth_peak(bd_response *r, size_t p, double t, int top) {
  const bd_peak *pk = &r->pk;
  double v2 = pk->v2[p], v1 = pk->v1[p], v = pk->v0[p];
  double h1 = pk->t1 - pk->t2, h2 = t - pk->t1;
  double d1 = (v1 - v2) / h1, d2 = (v - v1) / h2, c = (d2 - d1) / (h1 + h2);
  if (!(top ? c < 0.0 : c > 0.0)) return;
  double tau = 0.5 * (pk->t2 + pk->t1) - d1 / (2.0 * c);
  tau = tau > pk->t2 ? tau : pk->t2; /* fmax(tau, t2), NaN included, without the call */
  tau = tau < t ? tau : t;           /* fmin(tau, t): tau is not NaN here */
  bd_response_track(point_track(r, p), v2 + d1 * (tau - pk->t2) + c * (tau - pk->t2) * (tau - pk->t1), tau);
}

/* 1 when the parabola of smooth_peak through point p's last three samples
 * cannot raise its running maximum (top) or lower its minimum: the peak
 * refinement would track nothing.  Bound: the parabola is concave (top)
 * through (t2, v2), (t1, v1), (t, v0) with v1 the largest, so it lies below
 * its tangent at t1, whose slope is at most the secant's over [t2, t1],
 * (v1 - v2) / h1, and at least the secant's over [t1, t], (v0 - v1) / h2:
 * on [t2, t] it exceeds v1 by at most B = max((v1 - v2) h2 / h1,
 * (v1 - v0) h1 / h2) (r21 = h2 / h1, r12 = h1 / h2), and below v1 the same
 * for a bottom.  The margin (twice B and 1e-9 of the magnitudes) covers the
 * rounding of the evaluation many times over; a NaN skips nothing.  A
 * candidate that passes is refined as before, so the tracks are bit for bit
 * those without the test (most candidates, late in a crossing, are far
 * below the extreme of their point: the three divisions of a refinement
 * are saved). */
static int cannot_raise(const bd_peak *pk, const bd_track *tr, size_t p, int top, double r21,
                        double r12) {
  double v1 = pk->v1[p], da = fabs(v1 - pk->v2[p]), db = fabs(v1 - pk->v0[p]);
  double b = da * r21 > db * r12 ? da * r21 : db * r12;
  double m = 2.0 * b + 1e-9 * (fabs(v1) + da + db + b);
  return top ? v1 + m < tr->max : v1 - m > tr->min;
}

void bd_response_peak_refine(bd_response *r, double t, size_t nf, const double *x, const double *f) {
  bd_peak *pk = &r->pk;
  size_t ns = r->ns, np = 2 * ns + r->nsup;
  if (bd_response_peak_ok(r, t, nf)) {
    for (size_t j = 0; j < nf; j++) force_kinks(r, t, j, nf, x, f);
    /* the candidates (found by the record; each point's refinement touches
     * only its own track, so their order does not matter) whose two intervals
     * had no kink: the vertex of their parabola */
    double h1 = pk->t1 - pk->t2, h2 = t - pk->t1, r21 = h2 / h1, r12 = h1 / h2;
    for (size_t k = 0; k < pk->n_cand; k++) {
      size_t p = pk->cand[k];
      if (pk->state[p] == BD_PEAK_ROUGH) continue;
      double d2 = pk->v1[p] - pk->v2[p], d0 = pk->v1[p] - pk->v0[p];
      int top = (d2 >= 0.0) & (d0 >= 0.0);
      if (cannot_raise(pk, point_track(r, p), p, top, r21, r12)) continue;
      smooth_peak(r, p, t, top);
    }
  } else {
    memset(pk->state, BD_PEAK_ROUGH, np);
  }
  double *tmp = pk->v2; /* rotate: t1 -> t2, t -> t1 */
  pk->v2 = pk->v1;
  pk->v1 = pk->v0;
  pk->v0 = tmp;
  tmp = pk->dyn;
  pk->dyn = pk->dnew;
  pk->dnew = tmp;
  pk->t2 = pk->t1;
  pk->t1 = t;
  pk->nf = nf <= BD_RESPONSE_PEAK_FORCES ? nf : 0;
  if (pk->nf) {
    memcpy(pk->x1, x, nf * sizeof *x);
    memcpy(pk->f1, f, nf * sizeof *f);
  }
}

