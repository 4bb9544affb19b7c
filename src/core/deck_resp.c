/* deck_resp.c - responses of a deck with width at load points (deck_resp.h).
 *
 * Method: the static surfaces of deck_static.h tabulated per (point, wheel
 * line) at table_points equally spaced load positions (linear interpolation:
 * second order in the spacing, and exact at the points' own x when the
 * spacing divides them, where the moment has its cusp); the static maxima by
 * a scan on the tables refined on the exact surfaces; the time response by
 * the static + dynamic correction form.  The tables of every effect are one
 * allocation; the recording allocates nothing.
 */
#include "bridgedyn/deck_resp.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NEFF 2 /* deflection, moment */

size_t bd_deck_vehicle_lines(const bd_deck_vehicle *v, double lines[2]) {
  if (!(v->track > 0.0)) {
    lines[0] = v->y;
    return 1;
  }
  lines[0] = v->y + 0.5 * v->track;
  lines[1] = v->y - 0.5 * v->track;
  return 2;
}

struct bd_deck_resp {
  const bd_deck_modes *d;
  const bd_deck_static *s;
  bd_deck_vehicle v;
  double L, static_step, lines[2];
  size_t n_lines, n_points, n_modes, n_tab, n_eff;
  bd_load_point *pt;
  double *shape[NEFF]; /* [i * n_modes + mode] */
  double *tab[NEFF];   /* [(k * n_points + i) * n_lines + l]: position-major, so that
                          the points' values at one position are contiguous */
  double *smax[NEFF];  /* static maxima per point */
  double *dmax[NEFF];  /* recorded maxima per point */
  double *iw2;         /* 1 / omega_i^2 */
  double *acc;         /* scratch of the recording, n_points */
  /* the bounds that let the recording skip a point that cannot govern
   * (record): */
  double *tabs[NEFF], *slope[NEFF]; /* per point and line: max |table|, max |slope| [1/m] */
  double *nsh[NEFF];   /* |shape_i|_2 per point */
  double *ub[NEFF];    /* per point: an upper bound of its value at the last instant */
  size_t pstat[NEFF];  /* point of the largest static maximum (always recorded) */
  double gmax[NEFF];   /* the largest recorded value so far over the points */
  int fresh;           /* 1: no instant recorded yet (every point computed) */
  size_t prev_n;       /* the last instant: its forces, positions, dynamic parts */
  double prev_x[BD_DECK_MAX_AXLES], prev_F[2][BD_DECK_MAX_AXLES], prev_qd[BD_MAX_MODES];
  double cur[NEFF];    /* the last instant's value at the governing point pstat */
  bd_deck_reactions *rx; /* the support reactions (deck_reaction.h) */
  double rcur[BD_DECK_MAX_SUPPORTS], rmax[BD_DECK_MAX_SUPPORTS], rmin[BD_DECK_MAX_SUPPORTS];
};

void bd_deck_resp_free(bd_deck_resp *r) {
  if (!r) return;
  free(r->pt);
  for (size_t e = 0; e < NEFF; e++) {
    free(r->shape[e]);
    free(r->tab[e]);
    free(r->smax[e]);
    free(r->dmax[e]);
  }
  free(r->iw2);
  free(r->acc);
  for (size_t e = 0; e < NEFF; e++) {
    free(r->tabs[e]);
    free(r->slope[e]);
    free(r->nsh[e]);
    free(r->ub[e]);
  }
  bd_deck_reactions_free(r->rx);
  free(r);
}

size_t bd_deck_resp_points(const bd_deck_resp *r) { return r->n_points; }
const bd_load_point *bd_deck_resp_point(const bd_deck_resp *r, size_t i) { return &r->pt[i]; }
int bd_deck_resp_has_moments(const bd_deck_resp *r) { return r->n_eff > 1; }
double bd_deck_resp_static_max(const bd_deck_resp *r, bd_deck_effect e, size_t i) {
  return (size_t)e < r->n_eff && i < r->n_points ? r->smax[e][i] : 0.0;
}
const double *bd_deck_resp_shape(const bd_deck_resp *r, bd_deck_effect e, size_t i) {
  return r->shape[e] + i * r->n_modes;
}

double bd_deck_vehicle_length(const bd_deck_vehicle *v) {
  double s = 0.0;
  for (size_t j = 0; j < v->n_axles; j++) s = fmax(s, v->offset[j]);
  return s;
}

static double exact_eval(const bd_deck_resp *r, bd_deck_effect e, size_t i, size_t l,
                         double xs) {
  return e == BD_DECK_DEFLECTION ? bd_deck_static_eval(r->s, i, l, xs)
                                 : bd_deck_static_moment(r->s, i, l, xs);
}

static double table_eval(const bd_deck_resp *r, bd_deck_effect e, size_t i, size_t l,
                         double xs) {
  if (!(xs >= 0.0 && xs <= r->L)) return 0.0;
  size_t np = r->n_points, nl = r->n_lines;
  const double *t = r->tab[e] + i * nl + l;
  double u = xs / r->L * (double)(r->n_tab - 1);
  size_t k = (size_t)u;
  if (k >= r->n_tab - 1) return t[(r->n_tab - 1) * np * nl];
  double a = u - (double)k;
  return (1.0 - a) * t[k * np * nl] + a * t[(k + 1) * np * nl];
}

double bd_deck_resp_static(const bd_deck_resp *r, bd_deck_effect e, size_t i, size_t n,
                           const double *x, const double *F) {
  double w = 0.0;
  for (size_t j = 0; j < n; j++)
    for (size_t l = 0; l < r->n_lines; l++)
      w += F[j] / (double)r->n_lines * table_eval(r, e, i, l, x[j]);
  return w;
}

/* Static effect at point i of the vehicle's static loads, front axle at xf:
 * exact or from the tables. */
static double vehicle_at(const bd_deck_resp *r, bd_deck_effect e, size_t i, double xf,
                         int exact) {
  double w = 0.0;
  for (size_t j = 0; j < r->v.n_axles; j++)
    for (size_t l = 0; l < r->n_lines; l++) {
      double xs = xf - r->v.offset[j];
      w += r->v.load[j] / (double)r->n_lines *
           (exact ? exact_eval(r, e, i, l, xs) : table_eval(r, e, i, l, xs));
    }
  return w;
}

/* Static maximum of point i: a scan on the tables, the best sample refined by
 * golden-section search on the exact surface (smooth there unless an axle
 * stands on the point: those positions are evaluated exactly as well). */
static double static_max(const bd_deck_resp *r, bd_deck_effect e, size_t i) {
  double end = r->L + bd_deck_vehicle_length(&r->v);
  double step = r->static_step > 0.0 ? r->static_step : r->L / 2000.0;
  size_t n = (size_t)ceil(end / step);
  double best = 0.0, xb = 0.0;
  for (size_t k = 0; k <= n; k++) {
    double xf = end * (double)k / (double)n, w = vehicle_at(r, e, i, xf, 0);
    if (w > best) {
      best = w;
      xb = xf;
    }
  }
  double a = fmax(0.0, xb - end / (double)n), c = fmin(end, xb + end / (double)n);
  const double g = 0.5 * (sqrt(5.0) - 1.0);
  double x1 = c - g * (c - a), x2 = a + g * (c - a);
  double w1 = vehicle_at(r, e, i, x1, 1), w2 = vehicle_at(r, e, i, x2, 1);
  for (int it = 0; it < 60; it++) {
    if (w1 > w2) {
      c = x2;
      x2 = x1;
      w2 = w1;
      x1 = c - g * (c - a);
      w1 = vehicle_at(r, e, i, x1, 1);
    } else {
      a = x1;
      x1 = x2;
      w1 = w2;
      x2 = a + g * (c - a);
      w2 = vehicle_at(r, e, i, x2, 1);
    }
  }
  best = fmax(vehicle_at(r, e, i, xb, 1), fmax(w1, w2));
  for (size_t j = 0; j < r->v.n_axles; j++) /* an axle over the point */
    best = fmax(best, vehicle_at(r, e, i, r->pt[i].x + r->v.offset[j], 1));
  return best;
}

static bd_status alloc_arrays(bd_deck_resp *r, bd_error *err) {
  size_t nm = r->n_modes ? r->n_modes : 1, np = r->n_points;
  r->pt = malloc(np * sizeof *r->pt);
  r->iw2 = malloc(nm * sizeof *r->iw2);
  r->acc = malloc(np * sizeof *r->acc);
  int ok = r->pt && r->iw2 && r->acc;
  for (size_t e = 0; e < r->n_eff; e++) {
    r->shape[e] = malloc(np * nm * sizeof *r->shape[e]);
    r->tab[e] = malloc(np * r->n_lines * r->n_tab * sizeof *r->tab[e]);
    r->smax[e] = malloc(np * sizeof *r->smax[e]);
    r->dmax[e] = malloc(np * sizeof *r->dmax[e]);
    r->tabs[e] = malloc(np * r->n_lines * sizeof *r->tabs[e]);
    r->slope[e] = malloc(np * r->n_lines * sizeof *r->slope[e]);
    r->nsh[e] = malloc(np * sizeof *r->nsh[e]);
    r->ub[e] = malloc(np * sizeof *r->ub[e]);
    ok = ok && r->shape[e] && r->tab[e] && r->smax[e] && r->dmax[e] && r->tabs[e] &&
         r->slope[e] && r->nsh[e] && r->ub[e];
  }
  return ok ? BD_OK
            : bd_error_set(err, BD_ERR_NOMEM, "bd_deck_resp_alloc", "tables of %zu points", np);
}

/* What the recording's bounds need (record): the largest table value and
 * slope per point and line (the tables are piecewise linear, so the slope
 * bounds the change between any two positions), the norms of the point shapes, the point of the largest static
 * maximum (the first of equal ones, as bd_deck_resp_daf). */
static void skip_bounds(bd_deck_resp *r) {
  size_t np = r->n_points, nl = r->n_lines, nm = r->n_modes;
  for (size_t e = 0; e < r->n_eff; e++) {
    r->pstat[e] = 0;
    for (size_t i = 0; i < np; i++) {
      if (r->smax[e][i] > r->smax[e][r->pstat[e]]) r->pstat[e] = i;
      double n2 = 0.0;
      for (size_t k = 0; k < nm; k++) n2 += r->shape[e][i * nm + k] * r->shape[e][i * nm + k];
      r->nsh[e][i] = sqrt(n2);
      double h = r->L / (double)(r->n_tab - 1);
      for (size_t l = 0; l < nl; l++) {
        double a = 0.0, sl = 0.0;
        for (size_t k = 0; k < r->n_tab; k++) {
          double t = r->tab[e][(k * np + i) * nl + l];
          a = fmax(a, fabs(t));
          if (k > 0) sl = fmax(sl, fabs(t - r->tab[e][((k - 1) * np + i) * nl + l]) / h);
        }
        r->tabs[e][i * nl + l] = a;
        r->slope[e][i * nl + l] = sl;
      }
    }
  }
}

bd_status bd_deck_resp_alloc(const bd_deck_modes *d, const bd_deck_static *s,
                             const bd_load_point *points, size_t n_points,
                             const bd_deck_vehicle *v, size_t table_points, double static_step,
                             int moments, bd_deck_resp **out, bd_error *err) {
  *out = NULL;
  if (!d || !s || !points || !v || n_points < 1 || v->n_axles < 1 ||
      v->n_axles > BD_DECK_MAX_AXLES || table_points < 2)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_deck_resp_alloc", "bad arguments");
  bd_deck_resp *r = calloc(1, sizeof *r);
  if (!r) return bd_error_set(err, BD_ERR_NOMEM, "bd_deck_resp_alloc", "set-up");
  r->d = d;
  r->s = s;
  r->v = *v;
  r->L = bd_bridge_length(bd_deck_modes_bridge(d));
  r->static_step = static_step;
  r->n_lines = bd_deck_vehicle_lines(v, r->lines);
  r->n_points = n_points;
  r->n_modes = bd_deck_modes_count(d);
  r->n_tab = table_points;
  r->n_eff = moments ? 2 : 1;
  bd_status st = alloc_arrays(r, err);
  for (size_t i = 0; st == BD_OK && i < r->n_modes; i++) {
    double om = bd_deck_modes_omega(d, i);
    r->iw2[i] = 1.0 / (om * om);
  }
  for (size_t i = 0; st == BD_OK && i < n_points; i++) {
    r->pt[i] = points[i];
    bd_deck_modes_eval(d, points[i], r->shape[0] + i * r->n_modes,
                       moments ? r->shape[1] + i * r->n_modes : NULL);
    for (size_t e = 0; e < r->n_eff; e++)
      for (size_t l = 0; l < r->n_lines; l++)
        for (size_t k = 0; k < r->n_tab; k++)
          r->tab[e][(k * n_points + i) * r->n_lines + l] =
              exact_eval(r, (bd_deck_effect)e, i, l, r->L * (double)k / (double)(r->n_tab - 1));
  }
  for (size_t e = 0; st == BD_OK && e < r->n_eff; e++)
    for (size_t i = 0; i < n_points; i++) r->smax[e][i] = static_max(r, (bd_deck_effect)e, i);
  if (st == BD_OK) skip_bounds(r);
  if (st == BD_OK)
    st = bd_deck_reactions_alloc(d, v->load, v->offset, v->n_axles, static_step, &r->rx, err);
  if (st != BD_OK) {
    bd_deck_resp_free(r);
    return st;
  }
  bd_deck_resp_reset(r);
  *out = r;
  return BD_OK;
}

/* The force on wheel line l of axle j: F line-major (F[l n + j]) with
 * `lines`, else F[j] shared equally by the lines. */
static double line_force(const bd_deck_resp *r, size_t n, const double *F, int lines, size_t j,
                         size_t l) {
  return lines ? F[l * n + j] : F[j] / (double)r->n_lines;
}

static void modal_forces(const bd_deck_resp *r, size_t n, const double *x, const double *F,
                         int lines, double *phi, double *f) {
  memset(f, 0, r->n_modes * sizeof *f);
  for (size_t j = 0; j < n; j++)
    for (size_t l = 0; l < r->n_lines; l++) {
      bd_deck_modes_eval(r->d, (bd_load_point){x[j], r->lines[l]}, phi, NULL);
      double P = line_force(r, n, F, lines, j, l);
      for (size_t i = 0; i < r->n_modes; i++) f[i] += P * phi[i];
    }
}

void bd_deck_resp_modal_forces(const bd_deck_resp *r, size_t n, const double *x,
                               const double *F, double *phi, double *f) {
  modal_forces(r, n, x, F, 0, phi, f);
}

void bd_deck_resp_modal_forces_lines(const bd_deck_resp *r, size_t n, const double *x,
                                     const double *F, double *phi, double *f) {
  modal_forces(r, n, x, F, 1, phi, f);
}

void bd_deck_resp_reset(bd_deck_resp *r) {
  for (size_t e = 0; e < r->n_eff; e++) {
    for (size_t i = 0; i < r->n_points; i++) r->dmax[e][i] = -HUGE_VAL;
    r->gmax[e] = -HUGE_VAL;
    r->cur[e] = 0.0;
  }
  for (size_t k = 0; k < BD_DECK_MAX_SUPPORTS; k++) {
    r->rcur[k] = 0.0;
    r->rmax[k] = -HUGE_VAL;
    r->rmin[k] = HUGE_VAL;
  }
  r->fresh = 1;
}

/* The table cell and weights of the forces at x (the same for every point),
 * so that the loop over the points is loads and multiply-adds only. */
typedef struct {
  size_t k;         /* table cell */
  double w0[2], w1[2]; /* per wheel line: force x (1 - a), force x a */
} cell_t;

static size_t cells(const bd_deck_resp *r, size_t n, const double *x, const double *F,
                    int lines, cell_t *c) {
  size_t m = 0;
  for (size_t j = 0; j < n && j < BD_DECK_MAX_AXLES; j++) {
    int zero = 1;
    for (size_t l = 0; l < r->n_lines; l++) zero &= line_force(r, n, F, lines, j, l) == 0.0;
    if (!(x[j] >= 0.0 && x[j] <= r->L) || zero) continue;
    double u = x[j] / r->L * (double)(r->n_tab - 1);
    size_t k = (size_t)u;
    if (k >= r->n_tab - 1) k = r->n_tab - 2; /* the last cell, a = 1 (table_eval's end value) */
    double a = u - (double)k;
    c[m].k = k;
    for (size_t l = 0; l < r->n_lines; l++) {
      double P = line_force(r, n, F, lines, j, l);
      c[m].w0[l] = P * (1.0 - a);
      c[m].w1[l] = P * a;
    }
    m++;
  }
  return m;
}

/* Effect e at point i of the cells c[nc] and the dynamic correction qd. */
static double point_total(const bd_deck_resp *r, size_t e, size_t i, const cell_t *c, size_t nc,
                          const double *qd) {
  size_t nm = r->n_modes, np = r->n_points, nl = r->n_lines, row = np * nl;
  double acc = 0.0;
  for (size_t j = 0; j < nc; j++) {
    const double *t0 = r->tab[e] + c[j].k * row + i * nl, *t1 = t0 + row;
    for (size_t l = 0; l < nl; l++) acc += c[j].w0[l] * t0[l] + c[j].w1[l] * t1[l];
  }
  const double *sh = r->shape[e] + i * nm;
  double tot = acc;
  for (size_t k = 0; k < nm; k++) tot += sh[k] * qd[k];
  return tot;
}

/* How much any point's value can have changed since the last instant, per
 * unit of its bound coefficients: dF[l] the change of the forces on line l,
 * Fdx[l] the forces times the distances moved, *dq |qd - qd_prev|.  Returns 0
 * when an axle entered or left the deck (then every point is computed). */
static int changes(const bd_deck_resp *r, size_t n, const double *x, const double *F, int lines,
                   const double *qd, double dF[2], double Fdx[2], double *dq) {
  if (r->fresh || n != r->prev_n) return 0;
  dF[0] = dF[1] = Fdx[0] = Fdx[1] = 0.0;
  for (size_t j = 0; j < n && j < BD_DECK_MAX_AXLES; j++) {
    int on = x[j] >= 0.0 && x[j] <= r->L, was = r->prev_x[j] >= 0.0 && r->prev_x[j] <= r->L;
    if (on != was) return 0;
    if (!on) continue;
    for (size_t l = 0; l < r->n_lines; l++) {
      double P = line_force(r, n, F, lines, j, l);
      dF[l] += fabs(P - r->prev_F[l][j]);
      Fdx[l] += fabs(P) * fabs(x[j] - r->prev_x[j]);
    }
  }
  double s = 0.0;
  for (size_t k = 0; k < r->n_modes; k++) s += (qd[k] - r->prev_qd[k]) * (qd[k] - r->prev_qd[k]);
  *dq = sqrt(s);
  return 1;
}

/* The reactions at one instant (the axle's total force: the reaction does
 * not depend on the wheel line), their extremes over time, refined between
 * the last instant and this one (bd_deck_reactions_between). */
static void record_reactions(bd_deck_resp *r, size_t n, const double *x, const double *F,
                             int lines, const double *qd) {
  double Ft[BD_DECK_MAX_AXLES];
  size_t m = n < BD_DECK_MAX_AXLES ? n : BD_DECK_MAX_AXLES;
  for (size_t j = 0; j < m; j++) {
    Ft[j] = 0.0;
    for (size_t l = 0; l < r->n_lines; l++) Ft[j] += line_force(r, n, F, lines, j, l);
  }
  bd_deck_reactions_eval(r->rx, m, x, Ft, qd, r->rcur);
  for (size_t k = 0; k < bd_deck_reactions_count(r->rx); k++) {
    r->rmax[k] = fmax(r->rmax[k], r->rcur[k]);
    r->rmin[k] = fmin(r->rmin[k], r->rcur[k]);
  }
  if (r->fresh || n != r->prev_n) return;
  double F0[BD_DECK_MAX_AXLES]; /* the last instant's, between the two */
  for (size_t j = 0; j < m; j++) {
    F0[j] = 0.0;
    for (size_t l = 0; l < r->n_lines; l++) F0[j] += r->prev_F[l][j];
  }
  bd_deck_reactions_between(r->rx, m, r->prev_x, x, F0, Ft, r->prev_qd, qd, r->rmax, r->rmin);
}

/* One instant.  Only the largest value over the points and the value at the
 * point of the largest static maximum are read (bd_deck_resp_daf), so a
 * point that cannot exceed the largest value so far is skipped (exact: the
 * values computed are the same, the maxima too).  Each point keeps an upper
 * bound of its value, raised every instant by how much the value can have
 * changed: the static part by the change of the wheel forces times the
 * table's largest value plus the forces times the distance moved times its
 * largest slope, the dynamic part by |shape| |qd - qd_prev| (Cauchy-
 * Schwarz); a computed point's bound is its value.  The margin (1e-9
 * relative) covers the rounding of the bounds. */
static void record(bd_deck_resp *r, const double *q, const double *f, size_t n, const double *x,
                   const double *F, int lines) {
  size_t nm = r->n_modes, np = r->n_points, nl = r->n_lines;
  cell_t c[BD_DECK_MAX_AXLES];
  size_t nc = cells(r, n, x, F, lines, c);
  double qd[BD_MAX_MODES], dF[2] = {0.0, 0.0}, Fdx[2] = {0.0, 0.0}, dq = 0.0;
  for (size_t k = 0; k < nm; k++) qd[k] = q[k] - f[k] * r->iw2[k];
  int bounded = changes(r, n, x, F, lines, qd, dF, Fdx, &dq);
  for (size_t e = 0; e < r->n_eff; e++) {
    double g = r->gmax[e], *ub = r->ub[e], *d = r->acc;
    const double *ta = r->tabs[e], *sl = r->slope[e], *ns = r->nsh[e];
    if (bounded) { /* the raise of every bound first: one vectorisable pass */
      for (size_t i = 0; i < np; i++) d[i] = ns[i] * dq;
      for (size_t l = 0; l < nl; l++)
        for (size_t i = 0; i < np; i++) d[i] += dF[l] * ta[i * nl + l] + Fdx[l] * sl[i * nl + l];
    }
    for (size_t i = 0; i < np; i++) {
      if (bounded && i != r->pstat[e]) {
        double b = ub[i] + d[i];
        ub[i] = b + 1e-9 * (fabs(b) + d[i]);
        if (ub[i] < g) continue;
      }
      double tot = point_total(r, e, i, c, nc, qd);
      ub[i] = tot;
      if (i == r->pstat[e]) r->cur[e] = tot;
      if (tot > r->dmax[e][i]) r->dmax[e][i] = tot;
      if (tot > g) g = tot;
    }
    r->gmax[e] = g;
  }
  record_reactions(r, n, x, F, lines, qd);
  r->fresh = 0;
  r->prev_n = n;
  for (size_t j = 0; j < n && j < BD_DECK_MAX_AXLES; j++) {
    r->prev_x[j] = x[j];
    for (size_t l = 0; l < nl; l++) r->prev_F[l][j] = line_force(r, n, F, lines, j, l);
  }
  memcpy(r->prev_qd, qd, nm * sizeof *qd);
}

void bd_deck_resp_record(bd_deck_resp *r, const double *q, const double *f, size_t n,
                         const double *x, const double *F) {
  record(r, q, f, n, x, F, 0);
}

void bd_deck_resp_record_lines(bd_deck_resp *r, const double *q, const double *f, size_t n,
                               const double *x, const double *F) {
  record(r, q, f, n, x, F, 1);
}

size_t bd_deck_resp_governing(const bd_deck_resp *r, bd_deck_effect e, double *static_max) {
  size_t g = 0;
  *static_max = 0.0;
  for (size_t i = 0; i < r->n_points; i++)
    if (r->smax[e][i] > *static_max) { /* strict: the first of equal values */
      *static_max = r->smax[e][i];
      g = i;
    }
  return g;
}

const char *bd_deck_governing_rule(void) {
  return "the point of the largest static value; of equal values the first in the order of "
         "the points, x ascending, then y from +b/2 to -b/2 (the section moment of beam_torsion "
         "is the same at every y of a section: its governing y is the left edge, +b/2)";
}

bd_status bd_deck_resp_daf(const bd_deck_resp *r, bd_deck_effect e, bd_deck_daf *out,
                           bd_error *err) {
  memset(out, 0, sizeof *out);
  if ((size_t)e >= r->n_eff)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_deck_resp_daf", "moments not tabulated");
  out->point_static = bd_deck_resp_governing(r, e, &out->static_max);
  out->dynamic_max = -HUGE_VAL;
  for (size_t i = 0; i < r->n_points; i++) {
    if (r->dmax[e][i] > out->dynamic_max) {
      out->dynamic_max = r->dmax[e][i];
      out->point_dynamic = i;
    }
  }
  if (!(out->static_max > 0.0))
    return bd_error_set(err, BD_ERR_NUMERIC, "bd_deck_resp_daf",
                        "no positive static %s at the points",
                        e == BD_DECK_DEFLECTION ? "deflection" : "moment");
  if (out->dynamic_max == -HUGE_VAL) out->dynamic_max = 0.0; /* nothing recorded */
  out->dynamic_at = fmax(r->dmax[e][out->point_static], 0.0);
  out->daf = out->dynamic_at / out->static_max;
  out->fdaf = out->dynamic_max / out->static_max;
  return BD_OK;
}

const bd_deck_reactions *bd_deck_resp_reactions(const bd_deck_resp *r) { return r->rx; }

double bd_deck_resp_current(const bd_deck_resp *r, bd_deck_effect e) {
  return (size_t)e < r->n_eff ? r->cur[e] : 0.0;
}

const double *bd_deck_resp_current_reactions(const bd_deck_resp *r) { return r->rcur; }

size_t bd_deck_resp_reaction_extremes(const bd_deck_resp *r, bd_deck_reaction *out) {
  size_t n = bd_deck_reactions_count(r->rx);
  for (size_t k = 0; k < n; k++) {
    bd_deck_reaction *o = &out[k];
    o->support = bd_deck_reactions_support(r->rx, k);
    o->x = bd_deck_reactions_x(r->rx, k);
    o->static_max = bd_deck_reactions_static_max(r->rx, k);
    o->static_min = bd_deck_reactions_static_min(r->rx, k);
    int rec = r->rmax[k] != -HUGE_VAL; /* something recorded */
    o->dynamic_max = rec ? r->rmax[k] : 0.0;
    o->dynamic_min = rec ? r->rmin[k] : 0.0;
    o->daf = o->static_max > 0.0 ? o->dynamic_max / o->static_max : 0.0;
  }
  return n;
}

size_t bd_deck_reaction_governing(const bd_deck_reaction *r, size_t n) {
  size_t g = 0;
  for (size_t k = 1; k < n; k++)
    if (r[k].static_max > r[g].static_max * (1.0 + 1e-9)) g = k; /* not by rounding */
  return g;
}
