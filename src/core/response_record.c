/* response_record.c - one instant of the response record: the exact static
 * part at every section and support, the modal correction from the
 * (sections x modes) tables, the running extremes; then the peaks between
 * samples (response_peak.c).  Method: see response.c. */
#include <math.h>
#include <string.h>

#include "bridgedyn/response.h"
#include "cols_dot.h"
#include "response_internal.h"

/* ---- the static part ----------------------------------------------------
 * Exact static moments at all sections by statics, from the exact reactions
 * (influence lines) and the moment at x = 0+: the free body [0, x] gives
 *   M(x) = M(0+) + sum_{e: x_e < x} c_e (x - x_e),
 * over the events e: the supports (c = R_k) and the forces on the bridge
 * (c = -F_j).  For a uniform EI, w'' = -M/EI integrates in closed form:
 *   w(x) = w(0) + theta0 x + P(x),
 *   P(x) = -[M(0+) x^2/2 + sum_e c_e (x - x_e)^3/6]/EI,
 * theta0 from the exact end deflection w(L) (influence line):
 * theta0 = (w(L) - w(0) - P(L))/L (P(L) is a few times w_max: about one
 * digit).  Both sums are polynomials in x whose coefficients change only at
 * an event: each event adds its moments c x_e^p (p = 0..3) at the first
 * section past it (acc), and one sweep over the sections accumulates them,
 *   sum_e c_e (x - x_e)   = S0 x - S1,
 *   sum_e c_e (x - x_e)^3 = ((S0 x - 3 S1) x + 3 S2) x - S3,
 * O(ns + events log ns) per instant instead of O(ns x events); the
 * expansion costs a few bits against the terms c L^3, far below the
 * influence lines' own accuracy.  Same result as the moment influence lines
 * at every section, with nsup + 1 influence evaluations per force instead of
 * ns (those evaluations were the hot spot of a crossing). */

/* Event c at xe into the sums of s, the first section past it (a force's
 * by bisection, add_event; a support's is fixed: r->sup_sec).  The sections
 * written are listed in r->ev_sec (once each) while they fit. */
static void add_event_at(bd_response *r, size_t s, double xe, double c) {
  if (s >= r->ns || c == 0.0) return;
  if (r->n_ev != BD_RESPONSE_EV_OVERFLOW) {
    size_t k = 0;
    while (k < r->n_ev && r->ev_sec[k] != s) k++;
    if (k == r->n_ev) {
      if (k < sizeof r->ev_sec / sizeof r->ev_sec[0]) r->ev_sec[r->n_ev++] = s;
      else r->n_ev = BD_RESPONSE_EV_OVERFLOW;
    }
  }
  double *a = r->acc + 4 * s, x2 = xe * xe;
  a[0] += c;
  a[1] += c * xe;
  a[2] += c * x2;
  a[3] += c * x2 * xe;
}

/* Force j's event (c = -F at xe): its section searched from where force j's
 * last search ended (j < BD_RESPONSE_PEAK_FORCES: the forces move little
 * between records). */
static void add_force_event(bd_response *r, size_t j, double xe, double c) {
  size_t s;
  if (j < BD_RESPONSE_PEAK_FORCES) {
    s = bd_response_first_above_from(r->x, r->ns, xe, r->hint_sec[j]);
    r->hint_sec[j] = s;
  } else {
    s = bd_response_first_above(r->x, r->ns, xe);
  }
  add_event_at(r, s, xe, c);
}

/* The event sections ascending (insertion sort: a handful); clear_events:
 * acc back to 0 for the next record, the entries written (all on overflow). */
static void sort_events(bd_response *r) {
  size_t *e = r->ev_sec;
  for (size_t i = 1; i < r->n_ev && r->n_ev != BD_RESPONSE_EV_OVERFLOW; i++)
    for (size_t k = i; k > 0 && e[k - 1] > e[k]; k--) {
      size_t tmp = e[k];
      e[k] = e[k - 1];
      e[k - 1] = tmp;
    }
}
static void clear_events(bd_response *r) {
  if (r->n_ev == BD_RESPONSE_EV_OVERFLOW) {
    memset(r->acc, 0, 4 * r->ns * sizeof *r->acc);
  } else {
    for (size_t k = 0; k < r->n_ev; k++) memset(r->acc + 4 * r->ev_sec[k], 0, 4 * sizeof *r->acc);
  }
}

/* The uniform-EI static deflection but for its linear part at x, from the
 * sums s0..s3 of the events left of x (static_sweep; m3 = 3 M(0+),
 * k = -1/(6 EI)). */
static inline double static_deflection(double m3, double k, double s0, double s1, double s2,
                                       double s3, double x) {
  return (m3 * x * x + (((s0 * x - 3.0 * s1) * x + 3.0 * s2) * x - s3)) * k;
}

/* The sweep: moments into v[ns..2ns), and for a uniform EI the deflections
 * into v[0..ns) but for their linear part w0 + theta0 x, which the record
 * adds point by point (lin: w0, theta0; w0, wl: the exact static deflections
 * at both ends). */
static void static_sweep(bd_response *r, double m0, double w0, double wl, double *v,
                         double *lin) {
  size_t ns = r->ns;
  const double *acc = r->acc, *xs = r->x;
  double sm[4] = {0.0, 0.0, 0.0, 0.0}, k = -1.0 / (6.0 * r->EI0);
  if (!r->uniform_ei) {
    for (size_t s = 0; s < ns; s++) {
      sm[0] += acc[4 * s];
      sm[1] += acc[4 * s + 1];
      v[ns + s] = m0 + sm[0] * xs[s] - sm[1];
    }
    return;
  }
  double m3 = 3.0 * m0;
  for (size_t s = 0; s < ns; s++) {
    const double *a = acc + 4 * s, x = xs[s];
    sm[0] += a[0];
    sm[1] += a[1];
    sm[2] += a[2];
    sm[3] += a[3];
    v[ns + s] = m0 + sm[0] * x - sm[1];
    v[s] = static_deflection(m3, k, sm[0], sm[1], sm[2], sm[3], x);
  }
  lin[0] = w0;
  lin[1] = (wl - w0 - v[ns - 1]) / r->length;
}

/* The static part's events (forces, supports) into acc, the reactions into
 * v[2ns..), for a non-uniform EI the deflections into v[0..ns) (influence
 * lines); the end values m0, w0, wl of static_sweep into ends[3]; the modal
 * static coordinates subtracted from r->dq. */
static void static_part(bd_response *r, size_t n_forces, const double *x_force,
                        const double *force, const double *phi, double *v, double *ends) {
  size_t nm = r->nm, ns = r->ns;
  double *vr = v + 2 * ns;
  memset(vr, 0, r->nsup * sizeof *vr);
  if (!r->uniform_ei) memset(v, 0, ns * sizeof *v);
  r->n_ev = 0;
  double m0 = 0.0; /* static moment at x = 0+ (nonzero at a fixed end) */
  double w0 = 0.0, wl = 0.0; /* static deflections at both ends (free ends) */
  /* a restrained end does not deflect and only a fixed one carries a moment:
   * their influence lines are 0 there, so skip them (the hot loop) */
  int free0 = r->b->support[0] == BD_SUPPORT_FREE;
  int free1 = r->b->support[r->nsup - 1] == BD_SUPPORT_FREE;
  int fixed0 = r->b->support[0] == BD_SUPPORT_FIXED;
  for (size_t j = 0; j < n_forces; j++) {
    double xj = x_force[j], fj = force[j];
    if (!(xj >= 0.0 && xj <= r->length) || fj == 0.0) continue; /* off the bridge */
    const double *ph = phi ? phi + j * nm : r->phi_buf;
    if (!phi) bd_modes_eval(r->m, xj, r->phi_buf, NULL, NULL);
    for (size_t i = 0; i < nm; i++) r->dq[i] -= fj * ph[i] * r->inv_w2[i];
    if (r->uniform_ei) { /* deflections by integration: two ends only */
      if (free0) w0 += fj * bd_influence_eval(r->il_w, 0, xj);
      if (free1) wl += fj * bd_influence_eval(r->il_w, ns - 1, xj);
    } else {
      bd_influence_eval_all(r->il_w, xj, r->il_buf);
      for (size_t s = 0; s < ns; s++) v[s] += fj * r->il_buf[s];
    }
    double ril[BD_MAX_SPANS + 1];
    if (j < BD_RESPONSE_PEAK_FORCES) bd_influence_eval_all_from(r->il_r, xj, ril, &r->hint_el[j]);
    else bd_influence_eval_all(r->il_r, xj, ril);
    for (size_t k = 0; k < r->n_rs; k++) vr[r->rs_idx[k]] += fj * ril[k];
    if (fixed0) m0 += fj * bd_influence_eval(r->il_m, 0, xj);
    add_force_event(r, j, xj, -fj);
  }
  for (size_t k = 0; k < r->nsup; k++) add_event_at(r, r->sup_sec[k], r->x_sup[k], vr[k]);
  ends[0] = m0;
  ends[1] = w0;
  ends[2] = wl;
}


typedef struct {
  const double *v1;
  signed char *state;
  size_t *cand;
  bd_track *tr;
} rec_view;

/* The arrays record_point writes, as locals: a store through state (a char
 * pointer may alias anything) would else make the compiler reload every
 * pointer of the peak state at each point. */
static rec_view view_of(bd_response *r) {
  rec_view w = {r->pk.v1, r->pk.state, r->pk.cand, r->tr_w};
  return w;
}

/* One point of an instant that refines (bd_response_peak_ok): the total vp
 * (the caller has stored it in pk.v0[p]) into the running extremes and the
 * test for a candidate of a smooth peak (response_peak.c): in a smooth
 * interval so far, the middle sample (t1) an
 * extreme of the last three, i.e. the differences d2 = v(t1) - v(t2) and
 * d0 = v(t1) - v(t) both >= 0 or both <= 0, not both 0 (flat: the parabola
 * c = 0, which the refinement rejects).  With the sign of the rise
 * s = sign(v(t) - v(t1)) = -sign(d0) and the last interval's st (the sign of
 * -d2, as a - b = -(b - a) in floating point, or BD_PEAK_ROUGH), that is
 * st != s and st not rough: st <= 0 for a rise, st 0 or 1 for a fall, st odd
 * (-1 or 1) when level.  The running maximum holds v(t1) (recorded last
 * step), so a fall cannot raise it and a rise cannot lower the minimum: one
 * comparison in the common case (both when level: equal, or a NaN, never in
 * a valid run, which makes a candidate whose refinement tracks nothing).
 * Returns the new count of candidates (cand[nc] is written in any case: it
 * has room for every point). */
static inline size_t record_point(const rec_view *w, size_t p, double vp, double t, size_t nc) {
  double u = w->v1[p];
  int st = w->state[p], c;
  bd_track *tr = w->tr + p;
  w->cand[nc] = p;
  if (vp > u) {
    w->state[p] = 1;
    c = st <= 0;
    if (vp > tr->max) {
      tr->max = vp;
      tr->t_max = t;
    }
  } else if (vp < u) {
    w->state[p] = -1;
    c = (unsigned)st <= 1u;
    if (vp < tr->min) {
      tr->min = vp;
      tr->t_min = t;
    }
  } else {
    w->state[p] = 0;
    c = st & 1;
    bd_response_track(tr, vp, t);
  }
  return nc + (size_t)c;
}

void bd_response_record(bd_response *r, double t, const double *q, size_t n_forces,
                        const double *x_force, const double *force) {
  bd_response_record_phi(r, t, q, n_forces, x_force, force, NULL);
}

/* The hot path of the record (a uniform EI, refined, the events listed):
 * the sweep of static_sweep writes the totals (static + dynamic) straight
 * into pk.v0, segment by segment between the event sections (the sums
 * advance only there), then one lean pass over all points tracks them (two
 * loops: one with every array live spilled registers at each point).  The
 * same arithmetic as static_sweep and the generic pass.  The linear part
 * needs the sweep's deflection at the last section first: the sums there are
 * those of every event section, added in section order (a sum that starts
 * at +0 is never -0, so the zero entries the sweep adds change nothing).
 * Returns the count of candidates. */
static size_t record_fused(bd_response *r, double t, const double *ends) {
  size_t ns = r->ns, np = r->np, nc = 0;
  const double *acc = r->acc, *xs = r->x, *dn = r->pk.dnew;
  double *v = r->pk.v0;
  double m0 = ends[0], m3 = 3.0 * m0, k = -1.0 / (6.0 * r->EI0);
  const size_t *ev = r->ev_sec, n_ev = r->n_ev;
  double sm[4] = {0.0, 0.0, 0.0, 0.0};
  for (size_t e = 0; e < n_ev; e++)
    for (size_t i = 0; i < 4; i++) sm[i] += acc[4 * ev[e] + i];
  double lin0 = ends[1];
  double lin1 = (ends[2] - ends[1] -
                 static_deflection(m3, k, sm[0], sm[1], sm[2], sm[3], xs[ns - 1])) / r->length;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  for (size_t q = 0, s = 0; s < ns; q++) {
    size_t end = q < n_ev ? ev[q] : ns; /* the sums hold until the next event section */
    for (; s < end; s++) {
      double x = xs[s];
      v[s] = (static_deflection(m3, k, s0, s1, s2, s3, x) + (lin0 + lin1 * x)) + dn[s];
      v[ns + s] = (m0 + s0 * x - s1) + dn[ns + s];
    }
    if (q < n_ev) {
      const double *a = acc + 4 * end;
      s0 += a[0];
      s1 += a[1];
      s2 += a[2];
      s3 += a[3];
    }
  }
  for (size_t p = 2 * ns; p < np; p++) v[p] += dn[p];
  rec_view rv = view_of(r);
  for (size_t p = 0; p < np; p++) nc = record_point(&rv, p, v[p], t, nc);
  return nc;
}

/* The totals of the instant go straight into the peak state's slot for t
 * (pk.v0, point order), the dynamic parts into pk.dnew: the modal sum runs
 * mode by mode along all points (modal_t is mode-major), which keeps the
 * summation order of a dot product per point (the same rounding) with
 * independent accumulators.  A total is (static + linear part) + dynamic,
 * the linear part only for the deflections of a uniform EI. */
void bd_response_record_phi(bd_response *r, double t, const double *q, size_t n_forces,
                            const double *x_force, const double *force, const double *phi) {
  if (!r || !q) return;
  size_t nm = r->nm, np = r->np, ns = r->ns;
  bd_peak *pk = &r->pk;
  double *v = pk->v0, *dn = pk->dnew, lin[2] = {0.0, 0.0}, ends[3];
  memcpy(r->dq, q, nm * sizeof *q);
  static_part(r, n_forces, x_force, force, phi, v, ends);
  sort_events(r);
  /* dn = the (modes x points) table times dq: mode by mode along all points, per point
   * the order of a dot product (the table rows padded to whole blocks of 8) */
  bd_cols_dot(r->modal_t, r->np_pad, r->dq, nm, r->np_pad, 0, dn);
  int ok = bd_response_peak_ok(r, t, n_forces);
  if (ok && r->uniform_ei && r->n_ev != BD_RESPONSE_EV_OVERFLOW) {
    pk->n_cand = record_fused(r, t, ends);
    clear_events(r);
    bd_response_peak_refine(r, t, n_forces, x_force, force);
    r->n_recorded++;
    return;
  }
  static_sweep(r, ends[0], ends[1], ends[2], v, lin);
  clear_events(r);
  size_t p0 = 0, nc = 0;
  rec_view rv = view_of(r);
  if (r->uniform_ei) { /* the deflections with their linear part (static_sweep) */
    for (size_t s = 0; s < ns; s++) {
      double vp = (v[s] + (lin[0] + lin[1] * r->x[s])) + dn[s];
      v[s] = vp;
      if (ok) nc = record_point(&rv, s, vp, t, nc);
      else bd_response_track(&r->tr_w[s], vp, t);
    }
    p0 = ns;
  }
  if (ok) {
    for (size_t p = p0; p < np; p++) {
      v[p] += dn[p];
      nc = record_point(&rv, p, v[p], t, nc);
    }
  } else {
    for (size_t p = p0; p < np; p++) {
      v[p] += dn[p];
      bd_response_track(&r->tr_w[p], v[p], t);
    }
  }
  pk->n_cand = nc;
  bd_response_peak_refine(r, t, n_forces, x_force, force);
  r->n_recorded++;
}

double bd_response_current_deflection(const bd_response *r, size_t s) {
  return (r && s < r->ns) ? r->pk.v1[s] : (double)NAN;
}
double bd_response_current_moment(const bd_response *r, size_t s) {
  return (r && s < r->ns) ? r->pk.v1[r->ns + s] : (double)NAN;
}
double bd_response_current_reaction(const bd_response *r, size_t k) {
  return (r && k < r->nsup) ? r->pk.v1[2 * r->ns + k] : (double)NAN;
}
