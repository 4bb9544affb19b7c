/* deck_reaction.c - support reactions of a deck with width
 * (deck_reaction.h): the reaction influence lines of the deck's bending
 * beam, the modal reactions r_ik = omega_i^2 Gamma_ik by quadrature over the
 * deck, the static extremes of the vehicle. */
#include "bridgedyn/deck_reaction.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include "bridgedyn/influence.h"

struct bd_deck_reactions {
  const bd_deck_modes *d;
  size_t n, nm;
  size_t sup[BD_MAX_SPANS + 1];
  double x[BD_MAX_SPANS + 1], smax[BD_MAX_SPANS + 1], smin[BD_MAX_SPANS + 1];
  bd_influence *il; /* RIL of the supports sup[] in order */
  double *modal;    /* [k * nm + i] */
};

void bd_deck_reactions_free(bd_deck_reactions *r) {
  if (!r) return;
  bd_influence_free(r->il);
  free(r->modal);
  free(r);
}

size_t bd_deck_reactions_count(const bd_deck_reactions *r) { return r->n; }
size_t bd_deck_reactions_support(const bd_deck_reactions *r, size_t k) { return r->sup[k]; }
double bd_deck_reactions_x(const bd_deck_reactions *r, size_t k) { return r->x[k]; }
double bd_deck_reactions_static_max(const bd_deck_reactions *r, size_t k) { return r->smax[k]; }
double bd_deck_reactions_static_min(const bd_deck_reactions *r, size_t k) { return r->smin[k]; }
const double *bd_deck_reactions_modal(const bd_deck_reactions *r, size_t k) {
  return r->modal + k * r->nm;
}

double bd_deck_reactions_static(const bd_deck_reactions *r, size_t k, size_t n, const double *x,
                                const double *F) {
  double R = 0.0;
  for (size_t j = 0; j < n; j++)
    if (F[j] != 0.0) R += F[j] * bd_influence_eval(r->il, k, x[j]);
  return R;
}

void bd_deck_reactions_eval(const bd_deck_reactions *r, size_t n, const double *x,
                            const double *F, const double *qd, double *out) {
  for (size_t k = 0; k < r->n; k++) {
    double R = bd_deck_reactions_static(r, k, n, x, F);
    const double *rk = r->modal + k * r->nm;
    for (size_t i = 0; i < r->nm; i++) R += rk[i] * qd[i];
    out[k] = R;
  }
}

/* The reactions at the fraction a of the interval between the two
 * instants, axle j0 placed exactly on xs; the extremes updated. */
static void at_fraction(const bd_deck_reactions *r, size_t n, const double *x0, const double *x1,
                        const double *F0, const double *F1, const double *qd0,
                        const double *qd1, double a, size_t j0, double xs, double *max,
                        double *min) {
  double x[64], F[64], qd[BD_MAX_MODES], R[BD_MAX_SPANS + 1];
  for (size_t j = 0; j < n; j++) {
    x[j] = j == j0 ? xs : x0[j] + a * (x1[j] - x0[j]);
    F[j] = F0[j] + a * (F1[j] - F0[j]);
  }
  for (size_t i = 0; i < r->nm; i++) qd[i] = qd0[i] + a * (qd1[i] - qd0[i]);
  bd_deck_reactions_eval(r, n, x, F, qd, R);
  for (size_t k = 0; k < r->n; k++) {
    max[k] = fmax(max[k], R[k]);
    min[k] = fmin(min[k], R[k]);
  }
}

void bd_deck_reactions_between(const bd_deck_reactions *r, size_t n, const double *x0,
                               const double *x1, const double *F0, const double *F1,
                               const double *qd0, const double *qd1, double *max, double *min) {
  const bd_bridge *b = bd_deck_modes_bridge(r->d);
  if (n > 64) n = 64; /* more axles than any vehicle: the samples only */
  for (size_t j = 0; j < n; j++) {
    double lo = fmin(x0[j], x1[j]), hi = fmax(x0[j], x1[j]);
    if (!(hi > lo)) continue;
    for (size_t k = 0; k <= b->n_spans; k++) { /* every support line, free ends included */
      double xs = bd_bridge_support_x(b, k);
      if (xs < lo || xs > hi) continue;
      at_fraction(r, n, x0, x1, F0, F1, qd0, qd1, (xs - x0[j]) / (x1[j] - x0[j]), j, xs, max,
                  min);
    }
  }
}

/* One line of mass across the deck at x: the modes' integral over y of
 * mu phi_i into line[nm] (plate: Gauss across the width; beam types: the
 * mass per length times phi on the axis, where torsion modes vanish). */
static void mass_line(const bd_deck_reactions *r, const gsl_integration_glfixed_table *gl,
                      double x, double *phi, double *line) {
  const bd_bridge *b = bd_deck_modes_bridge(r->d);
  memset(line, 0, r->nm * sizeof *line);
  if (b->type != BD_DECK_PLATE) {
    double m = bd_bridge_segment_at(b, x)->mass;
    bd_deck_modes_eval(r->d, (bd_load_point){x, 0.0}, phi, NULL);
    for (size_t i = 0; i < r->nm; i++) line[i] = m * phi[i];
    return;
  }
  double h = b->width / BD_DECK_REACTION_INTERVALS;
  for (size_t c = 0; c < BD_DECK_REACTION_INTERVALS; c++) {
    double a = -0.5 * b->width + h * (double)c;
    for (size_t p = 0; p < BD_DECK_REACTION_GAUSS; p++) {
      double yp, wp;
      gsl_integration_glfixed_point(a, a + h, p, &yp, &wp, gl);
      bd_deck_modes_eval(r->d, (bd_load_point){x, yp}, phi, NULL);
      for (size_t i = 0; i < r->nm; i++) line[i] += wp * b->plate.mass_per_area * phi[i];
    }
  }
}

/* Gamma_ik on the interval [a, c] along x, added into r->modal. */
static void interval(bd_deck_reactions *r, const gsl_integration_glfixed_table *gl, double a,
                     double c, double *phi, double *line) {
  for (size_t p = 0; p < BD_DECK_REACTION_GAUSS; p++) {
    double xp, wp;
    gsl_integration_glfixed_point(a, c, p, &xp, &wp, gl);
    mass_line(r, gl, xp, phi, line);
    for (size_t k = 0; k < r->n; k++) {
      double w = wp * bd_influence_eval(r->il, k, xp);
      for (size_t i = 0; i < r->nm; i++) r->modal[k * r->nm + i] += w * line[i];
    }
  }
}

/* r_ik = omega_i^2 Gamma_ik over every span's intervals, split at the
 * segment ends (where the mass may jump). */
static bd_status modal_reactions(bd_deck_reactions *r, bd_error *err) {
  const bd_bridge *b = bd_deck_modes_bridge(r->d);
  gsl_integration_glfixed_table *gl = gsl_integration_glfixed_table_alloc(BD_DECK_REACTION_GAUSS);
  if (!gl) return bd_error_set(err, BD_ERR_NOMEM, "bd_deck_reactions_alloc", "Gauss table");
  double phi[BD_MAX_MODES], line[BD_MAX_MODES];
  for (size_t s = 0; s < b->n_spans; s++) {
    double x0 = bd_bridge_support_x(b, s), h = b->span[s] / BD_DECK_REACTION_INTERVALS;
    for (size_t c = 0; c < BD_DECK_REACTION_INTERVALS; c++) {
      double a = x0 + h * (double)c, e = c + 1 == BD_DECK_REACTION_INTERVALS ? x0 + b->span[s] : a + h;
      double g = 0.0; /* segment ends inside (a, e) */
      for (size_t k = 0; k + 1 < b->n_segments; k++) {
        g += b->segment[k].length;
        if (g > a && g < e) {
          interval(r, gl, a, g, phi, line);
          a = g;
        }
      }
      interval(r, gl, a, e, phi, line);
    }
  }
  gsl_integration_glfixed_table_free(gl);
  for (size_t i = 0; i < r->nm; i++) {
    double om = bd_deck_modes_omega(r->d, i);
    for (size_t k = 0; k < r->n; k++) r->modal[k * r->nm + i] *= om * om;
  }
  return BD_OK;
}

bd_status bd_deck_reactions_alloc(const bd_deck_modes *d, const double *load,
                                  const double *offset, size_t n, double static_step,
                                  bd_deck_reactions **out, bd_error *err) {
  *out = NULL;
  if (!d || !load || !offset || n < 1)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_deck_reactions_alloc", "bad arguments");
  bd_deck_reactions *r = calloc(1, sizeof *r);
  if (!r) return bd_error_set(err, BD_ERR_NOMEM, "bd_deck_reactions_alloc", "set-up");
  const bd_bridge *b = bd_deck_modes_bridge(d);
  r->d = d;
  r->nm = bd_deck_modes_count(d);
  double idx[BD_MAX_SPANS + 1];
  for (size_t k = 0; k <= b->n_spans; k++) {
    if (b->support[k] == BD_SUPPORT_FREE) continue;
    idx[r->n] = (double)k;
    r->x[r->n] = bd_bridge_support_x(b, k);
    r->sup[r->n++] = k;
  }
  r->modal = calloc(r->n * (r->nm ? r->nm : 1), sizeof *r->modal);
  bd_status st = r->modal ? BD_OK
                          : bd_error_set(err, BD_ERR_NOMEM, "bd_deck_reactions_alloc", "modal");
  if (st == BD_OK) st = bd_influence_alloc(b, BD_RESP_REACTION, idx, r->n, 0, &r->il, err);
  if (st == BD_OK) st = modal_reactions(r, err);
  for (size_t k = 0; st == BD_OK && k < r->n; k++) {
    bd_extreme e = bd_influence_extreme(r->il, k, load, offset, n, static_step);
    r->smax[k] = e.max;
    r->smin[k] = e.min;
  }
  if (st != BD_OK) {
    bd_deck_reactions_free(r);
    return st;
  }
  *out = r;
  return BD_OK;
}

const char *bd_deck_reaction_rule(void) {
  return "the total reaction of each support line, positive upward: the exact static part "
         "sum_j F_j RIL_k(x_j) (the lever rule of one span; beam_torsion: the bending beam's "
         "influence line, the torques go to the fork supports) plus sum_i omega_i^2 Gamma_ik "
         "(q_i - f_i / omega_i^2), Gamma_ik = integral of the mass times phi_i RIL_k over the "
         "deck; daf = the largest dynamic / the largest static reaction of the support, "
         "daf_reaction that of the support of the largest static reaction";
}
