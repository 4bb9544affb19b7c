/* response.c - total bridge responses at a grid of sections, running extremes
 * and the dynamic amplification factors (DAmF, FDAmF).
 *
 * Method: "static + dynamic correction" (Ref: [GonzalezSchmidt2017] eq. (14)-(15),
 * there for strain; here for any response R):
 *   R(x,t) = R_static(x; forces at t) + sum_i R_i(x) (q_i(t) - q_i^s(t)),
 *   q_i^s  = sum_j F_j phi_i(x_j) / w_i^2,
 * R_static is exact: reactions from the influence lines (influence.h),
 * moments by statics from those reactions (static_moments), deflections by
 * integrating M/EI in closed form when EI is uniform (static_deflections),
 * else from the influence lines;
 * R_i is the modal response of mode i per unit modal coordinate:
 *   deflection  R_i = phi_i(x),
 *   moment      R_i = -EI phi_i''(x)  (bd_modes_moment),
 *   reaction    r_ik = w_i^2 * integral m(a) phi_i(a) RIL_k(a) da.
 * The reaction choice: a deflected shape q phi_i is held in static equilibrium
 * by the distributed load q w_i^2 m phi_i (EI phi'''' = w^2 m phi), whose
 * reaction at support k is the integral of that load times the exact reaction
 * influence line RIL_k.  This uses only phi (not phi''', which is piecewise
 * constant and poor for Hermite FE modes); for sine modes it equals the jump of
 * the modal shear EI phi''' at the support exactly (tested).  The integral is a
 * fixed Gauss-Legendre rule on every grid interval (split at segment ends);
 * FE shapes have curvature jumps at element nodes inside the intervals, which
 * limits it to ~1e-8 relative (tests/test_response.c), ample for a response.
 *
 * DAF definitions: see response.h.  The static extremes come from
 * bd_influence_extreme with the static axle loads (exact, not sampled); they
 * do not depend on the speed, so the last vehicle's are cached (a sweep pays
 * for them once).
 *
 * This file: the grid of sections, the influence lines and modal tables, the
 * object's lifecycle (alloc, clone, free, reset).  The module's other files
 * are listed in response_internal.h.
 */
#include "bridgedyn/response.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_integration.h>

#include "bridgedyn/bridge.h"
#include "response_internal.h"

bd_response_params bd_response_params_default(void) {
  bd_response_params p;
  p.sections_per_span = 40;
  p.elements_per_span = 40;
  return p;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Grid positions: equal divisions of each span plus extras, sorted, merged.
 * Returns the count; xs must hold n_spans*spp + 1 + n_extra entries. */
static size_t build_grid(const bd_bridge *b, size_t spp, const double *x_extra,
                         size_t n_extra, double *xs) {
  size_t n = 0;
  for (size_t k = 0; k < b->n_spans; k++) {
    double x0 = bd_bridge_support_x(b, k), len = b->span[k];
    for (size_t i = (k == 0 ? 0 : 1); i <= spp; i++)
      xs[n++] = x0 + len * (double)i / (double)spp;
  }
  xs[n - 1] = bd_bridge_length(b); /* exact right end */
  for (size_t e = 0; e < n_extra; e++) xs[n++] = x_extra[e];
  qsort(xs, n, sizeof *xs, cmp_double);
  double tol = BD_RESPONSE_MERGE_REL * bd_bridge_length(b);
  size_t w = 1;
  for (size_t i = 1; i < n; i++)
    if (xs[i] - xs[w - 1] > tol) xs[w++] = xs[i];
  return w;
}

static void free_state(bd_response *r) {
  free(r->phi_buf);
  free(r->dq);
  free(r->acc);
  free(r->il_buf);
  free(r->tr_w);
  free(r->st_wmax);
  free(r->st_mmax);
  free(r->st_mmin);
  free(r->st_rmax);
  free(r->st_rmin);
  free(r->veh);
  free(r->pk.buf);
  free(r->pk.state);
  free(r->pk.cand);
}

void bd_response_free(bd_response *r) {
  if (!r) return;
  if (r->owns_tables) {
    bd_influence_free(r->il_w);
    bd_influence_free(r->il_m);
    bd_influence_free(r->il_r);
    free(r->x);
    free(r->modal_t);
    free(r->reac_s);
    free(r->inv_w2);
  }
  free_state(r);
  free(r);
}

/* The recording state of r (ns, nm and nsup set). */
static bd_status alloc_state(bd_response *r) {
  size_t ns = r->ns, nm = r->nm, nsup = r->nsup;
  r->phi_buf = malloc(nm * sizeof *r->phi_buf);
  r->dq = malloc(nm * sizeof *r->dq);
  r->acc = calloc(4 * ns, sizeof *r->acc); /* 0 between records */
  r->il_buf = malloc(ns * sizeof *r->il_buf);
  r->tr_w = malloc((2 * ns + nsup) * sizeof *r->tr_w);
  if (r->tr_w) {
    r->tr_m = r->tr_w + ns;
    r->tr_r = r->tr_m + ns;
  }
  r->st_wmax = calloc(ns, sizeof *r->st_wmax);
  r->st_mmax = calloc(ns, sizeof *r->st_mmax);
  r->st_mmin = calloc(ns, sizeof *r->st_mmin);
  r->st_rmax = calloc(nsup, sizeof *r->st_rmax);
  r->st_rmin = calloc(nsup, sizeof *r->st_rmin);
  size_t np = 2 * ns + nsup; /* peak points: deflection, moment, reaction */
  r->pk.buf = calloc(3 * np + 2 * r->np_pad, sizeof *r->pk.buf);
  r->pk.state = calloc(np, 1);
  if (r->pk.buf) {
    r->pk.dyn = r->pk.buf;
    r->pk.dnew = r->pk.dyn + r->np_pad;
    r->pk.v0 = r->pk.dnew + r->np_pad;
    r->pk.v1 = r->pk.v0 + np;
    r->pk.v2 = r->pk.v1 + np;
  }
  r->pk.cand = malloc(np * sizeof *r->pk.cand);
  return (r->phi_buf && r->dq && r->acc && r->il_buf && r->tr_w && r->st_wmax && r->st_mmax && r->st_mmin && r->st_rmax && r->st_rmin &&
          r->pk.buf && r->pk.state && r->pk.cand)
             ? BD_OK
             : BD_ERR_NOMEM;
}

/* Modal reactions r_ik = w_i^2 int m phi_i RIL_k (see the file comment). */
static bd_status modal_reactions(bd_response *r, bd_error *err) {
  gsl_integration_glfixed_table *gl =
      gsl_integration_glfixed_table_alloc(BD_RESPONSE_GAUSS_POINTS);
  if (!gl)
    return bd_error_set(err, BD_ERR_NOMEM, "bd_response_alloc",
                        "out of memory (Gauss-Legendre table)");
  /* interval ends: grid sections plus segment boundaries */
  memset(r->reac_s, 0, r->nsup * r->nm * sizeof *r->reac_s);
  double seg_end[BD_MAX_SEGMENTS];
  double acc = 0.0;
  for (size_t g = 0; g < r->b->n_segments; g++) {
    acc += r->b->segment[g].length;
    seg_end[g] = acc;
  }
  size_t g = 0;
  for (size_t s = 0; s + 1 < r->ns; s++) {
    double a = r->x[s];
    while (a < r->x[s + 1]) {
      while (g + 1 < r->b->n_segments && seg_end[g] <= a) g++;
      double bnd = r->x[s + 1]; /* split at a segment end inside the interval */
      if (seg_end[g] > a && seg_end[g] < bnd) bnd = seg_end[g];
      for (size_t p = 0; p < BD_RESPONSE_GAUSS_POINTS; p++) {
        double xp, wp;
        if (gsl_integration_glfixed_point(a, bnd, p, &xp, &wp, gl) != 0) {
          gsl_integration_glfixed_table_free(gl);
          return bd_error_set(err, BD_ERR_NUMERIC, "bd_response_alloc",
                              "Gauss-Legendre point %zu on [%g, %g] m failed", p, a, bnd);
        }
        double mass = bd_bridge_segment_at(r->b, xp)->mass;
        bd_modes_eval(r->m, xp, r->phi_buf, NULL, NULL);
        for (size_t k = 0; k < r->n_rs; k++) {
          double ril = bd_influence_eval(r->il_r, k, xp);
          double *rk = r->reac_s + r->rs_idx[k] * r->nm;
          for (size_t i = 0; i < r->nm; i++) rk[i] += wp * mass * r->phi_buf[i] * ril;
        }
      }
      a = bnd;
    }
  }
  gsl_integration_glfixed_table_free(gl);
  for (size_t k = 0; k < r->nsup; k++)
    for (size_t i = 0; i < r->nm; i++)
      r->reac_s[k * r->nm + i] /= r->inv_w2[i];
  return BD_OK;
}

/* The modal responses per unit modal coordinate at every point, mode-major
 * (modal_t, rows of np_pad): deflection phi_i(x_s), moment -EI phi_i''(x_s), reaction r_ik. */
static void modal_table(bd_response *r) {
  size_t nm = r->nm, ns = r->ns, np = r->np_pad;
  for (size_t s = 0; s < ns; s++) {
    bd_modes_eval(r->m, r->x[s], r->phi_buf, NULL, NULL);
    for (size_t i = 0; i < nm; i++) r->modal_t[i * np + s] = r->phi_buf[i];
    bd_modes_moment(r->m, r->x[s], r->phi_buf);
    for (size_t i = 0; i < nm; i++) r->modal_t[i * np + ns + s] = r->phi_buf[i];
  }
  for (size_t k = 0; k < r->nsup; k++)
    for (size_t i = 0; i < nm; i++) r->modal_t[i * np + 2 * ns + k] = r->reac_s[k * nm + i];
}

static bd_status alloc_tables(bd_response *r, size_t cap) {
  size_t nm = r->nm, nsup = r->nsup;
  r->x = malloc(cap * sizeof *r->x);
  r->inv_w2 = malloc(nm * sizeof *r->inv_w2);
  r->reac_s = malloc(nsup * nm * sizeof *r->reac_s);
  return (r->x && r->inv_w2 && r->reac_s) ? BD_OK : BD_ERR_NOMEM;
}

static bd_status alloc_section_tables(bd_response *r) {
  r->np = 2 * r->ns + r->nsup;
  r->np_pad = (r->np + BD_RESPONSE_MODAL_BLOCK - 1) / BD_RESPONSE_MODAL_BLOCK * BD_RESPONSE_MODAL_BLOCK;
  r->modal_t = calloc(r->nm * r->np_pad, sizeof *r->modal_t); /* the padding stays 0 */
  return (r->modal_t && alloc_state(r) == BD_OK) ? BD_OK : BD_ERR_NOMEM;
}

static bd_status check_alloc_input(const bd_modes *m, const bd_response_params *p,
                                   const double *x_extra, size_t n_extra,
                                   bd_error *err) {
  const char *fn = "bd_response_alloc";
  if (!m) return bd_error_set(err, BD_ERR_INPUT, fn, "modes must not be NULL");
  if (bd_modes_count(m) == 0)
    return bd_error_set(err, BD_ERR_INPUT, fn, "need at least 1 mode, got 0");
  if (p->sections_per_span < 1)
    return bd_error_set(err, BD_ERR_INPUT, fn,
                        "sections_per_span must be >= 1, got %zu", p->sections_per_span);
  if (n_extra > 0 && !x_extra)
    return bd_error_set(err, BD_ERR_INPUT, fn, "x_extra is NULL with n_extra = %zu", n_extra);
  double len = bd_modes_length(m);
  for (size_t e = 0; e < n_extra; e++)
    if (!(x_extra[e] >= 0.0 && x_extra[e] <= len))
      return bd_error_set(err, BD_ERR_INPUT, fn,
                          "extra section %zu must lie in [0, %g] m, got %g m", e, len,
                          x_extra[e]);
  return BD_OK;
}

bd_status bd_response_alloc(const bd_modes *m, const bd_response_params *p,
                            const double *x_extra, size_t n_extra,
                            bd_response **out, bd_error *err) {
  const char *fn = "bd_response_alloc";
  if (!out) return bd_error_set(err, BD_ERR_INPUT, fn, "out must not be NULL");
  *out = NULL;
  bd_response_params def = bd_response_params_default();
  if (!p) p = &def;
  bd_status st = check_alloc_input(m, p, x_extra, n_extra, err);
  if (st != BD_OK) return st;

  bd_response *r = calloc(1, sizeof *r);
  if (!r) return bd_error_set(err, BD_ERR_NOMEM, fn, "out of memory");
  r->m = m;
  r->b = bd_modes_bridge(m);
  r->nm = bd_modes_count(m);
  r->nsup = r->b->n_spans + 1;
  r->length = bd_bridge_length(r->b);
  r->EI0 = r->b->segment[0].EI;
  r->uniform_ei = 1;
  for (size_t g = 1; g < r->b->n_segments; g++)
    if (r->b->segment[g].EI != r->EI0) r->uniform_ei = 0;
  size_t cap = r->b->n_spans * p->sections_per_span + 1 + n_extra;
  r->owns_tables = 1;
  if (alloc_tables(r, cap) != BD_OK) {
    bd_response_free(r);
    return bd_error_set(err, BD_ERR_NOMEM, fn, "out of memory (%zu sections)", cap);
  }
  r->ns = build_grid(r->b, p->sections_per_span, x_extra, n_extra, r->x);
  if (alloc_section_tables(r) != BD_OK) {
    bd_response_free(r);
    return bd_error_set(err, BD_ERR_NOMEM, fn, "out of memory (%zu sections)", r->ns);
  }
  for (size_t i = 0; i < r->nm; i++) {
    double w = bd_modes_omega(m, i);
    if (!(w > 0.0 && isfinite(w))) {
      bd_response_free(r);
      return bd_error_set(err, BD_ERR_NUMERIC, fn,
                          "mode %zu: circular frequency must be > 0 rad/s, got %g rad/s",
                          i + 1, w);
    }
    r->inv_w2[i] = 1.0 / (w * w);
  }
  double sup[BD_MAX_SPANS + 1]; /* reaction influence lines: restrained supports */
  for (size_t k = 0; k < r->nsup; k++) {
    r->x_sup[k] = bd_bridge_support_x(r->b, k);
    r->sup_sec[k] = bd_response_first_above(r->x, r->ns, r->x_sup[k]);
    if (r->b->support[k] == BD_SUPPORT_FREE) continue; /* no reaction: stays 0 */
    sup[r->n_rs] = (double)k;
    r->rs_idx[r->n_rs++] = k;
  }
  size_t eps = p->elements_per_span;
  if ((st = bd_influence_alloc(r->b, BD_RESP_DEFLECTION, r->x, r->ns, eps, &r->il_w, err)) ||
      (st = bd_influence_alloc(r->b, BD_RESP_MOMENT, r->x, r->ns, eps, &r->il_m, err)) ||
      (st = bd_influence_alloc(r->b, BD_RESP_REACTION, sup, r->n_rs, eps, &r->il_r, err))) {
    bd_response_free(r);
    return st;
  }
  if ((st = modal_reactions(r, err)) != BD_OK) {
    bd_response_free(r);
    return st;
  }
  modal_table(r);
  bd_response_reset(r);
  *out = r;
  return BD_OK;
}

bd_status bd_response_clone(const bd_response *src, bd_response **out, bd_error *err) {
  const char *fn = "bd_response_clone";
  if (!out) return bd_error_set(err, BD_ERR_INPUT, fn, "out must not be NULL");
  *out = NULL;
  if (!src) return bd_error_set(err, BD_ERR_INPUT, fn, "source must not be NULL");
  bd_response *r = malloc(sizeof *r);
  if (!r) return bd_error_set(err, BD_ERR_NOMEM, fn, "out of memory");
  *r = *src; /* the shared tables and the sizes */
  r->owns_tables = 0;
  r->phi_buf = r->dq = r->acc = r->il_buf = NULL;
  r->tr_w = r->tr_m = r->tr_r = NULL;
  r->st_wmax = r->st_mmax = r->st_mmin = r->st_rmax = r->st_rmin = r->veh = NULL;
  r->pk.buf = NULL;
  r->pk.state = NULL;
  r->pk.cand = NULL;
  r->veh_n = 0;
  r->veh_valid = 0;
  if (alloc_state(r) != BD_OK ||
      (src->veh_valid && !(r->veh = malloc(2 * src->veh_n * sizeof *r->veh)))) {
    bd_response_free(r);
    return bd_error_set(err, BD_ERR_NOMEM, fn, "out of memory (%zu sections)", src->ns);
  }
  if (src->veh_valid) {
    memcpy(r->veh, src->veh, 2 * src->veh_n * sizeof *r->veh);
    r->veh_n = src->veh_n;
    r->veh_valid = 1;
    memcpy(r->st_wmax, src->st_wmax, r->ns * sizeof *r->st_wmax);
    memcpy(r->st_mmax, src->st_mmax, r->ns * sizeof *r->st_mmax);
    memcpy(r->st_mmin, src->st_mmin, r->ns * sizeof *r->st_mmin);
    memcpy(r->st_rmax, src->st_rmax, r->nsup * sizeof *r->st_rmax);
    memcpy(r->st_rmin, src->st_rmin, r->nsup * sizeof *r->st_rmin);
  }
  bd_response_reset(r);
  *out = r;
  return BD_OK;
}

size_t bd_response_sections(const bd_response *r) { return r ? r->ns : 0; }

double bd_response_section_x(const bd_response *r, size_t s) {
  return (r && s < r->ns) ? r->x[s] : (double)NAN;
}

size_t bd_response_find(const bd_response *r, double x) {
  if (!r || r->ns == 0) return 0;
  size_t lo = 0, hi = r->ns - 1;
  while (hi - lo > 1) { /* invariant: x[lo] <= x <= x[hi] or at the ends */
    size_t mid = lo + (hi - lo) / 2;
    if (r->x[mid] <= x) lo = mid;
    else hi = mid;
  }
  return fabs(x - r->x[lo]) <= fabs(r->x[hi] - x) ? lo : hi;
}

static void track_reset(bd_track *t, size_t n) {
  for (size_t i = 0; i < n; i++) {
    t[i].max = -INFINITY;
    t[i].min = INFINITY;
    t[i].t_max = t[i].t_min = 0.0;
  }
}

void bd_response_reset(bd_response *r) {
  if (!r) return;
  track_reset(r->tr_w, r->np);
  r->n_recorded = 0;
}
