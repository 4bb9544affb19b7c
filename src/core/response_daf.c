/* response_daf.c - the static extremes of a vehicle (exact, from the
 * influence lines, cached per vehicle), the dynamic amplification factors
 * (DAmF, FDAmF; definitions in response.h) and the static envelope. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/influence.h"
#include "bridgedyn/response.h"
#include "response_internal.h"

bd_status bd_response_check_vehicle(const char *fn, const double *force, const double *offset,
                               size_t n_axles, bd_error *err) {
  if (n_axles == 0 || !force || !offset)
    return bd_error_set(err, BD_ERR_INPUT, fn, "need at least 1 axle, got %zu", n_axles);
  double total = 0.0;
  for (size_t j = 0; j < n_axles; j++) {
    if (!isfinite(force[j]))
      return bd_error_set(err, BD_ERR_INPUT, fn, "axle %zu: load must be finite, got %g N",
                          j + 1, force[j]);
    if (!(offset[j] >= 0.0 && isfinite(offset[j])))
      return bd_error_set(err, BD_ERR_INPUT, fn,
                          "axle %zu: offset must be finite and >= 0 m, got %g m", j + 1,
                          offset[j]);
    total += fabs(force[j]);
  }
  if (!(total > 0.0))
    return bd_error_set(err, BD_ERR_INPUT, fn,
                        "total axle load must be > 0 N, got %g N", total);
  return BD_OK;
}

/* Sections per task of compute_static: bd_influence_extremes shares the
 * element search of each axle position among a block's sections. */
#define BD_RESPONSE_STATIC_BLOCK 16

/* Exact static extremes of the vehicle at every section and support
 * (bd_influence_extremes: all positions), kept in r->st_* with the vehicle as
 * the cache key: they do not depend on the speed, so a sweep pays for them
 * once (and its threads once, through bd_response_prepare_static and
 * bd_response_clone).  The sections are independent: OpenMP shares out the
 * blocks of sections (deflections, then moments) when the caller is not
 * already in a parallel region. */
static void compute_static(bd_response *r, const double *force, const double *offset,
                           size_t n) {
  long nb = (long)((r->ns + BD_RESPONSE_STATIC_BLOCK - 1) / BD_RESPONSE_STATIC_BLOCK);
#pragma omp parallel for schedule(dynamic, 1)
  for (long task = 0; task < 2 * nb; task++) {
    size_t s0 = (size_t)(task % nb) * BD_RESPONSE_STATIC_BLOCK;
    size_t cnt = r->ns - s0 < BD_RESPONSE_STATIC_BLOCK ? r->ns - s0 : BD_RESPONSE_STATIC_BLOCK;
    bd_extreme e[BD_RESPONSE_STATIC_BLOCK];
    bd_influence_extremes(task < nb ? r->il_w : r->il_m, s0, cnt, force, offset, n, 0.0, e);
    for (size_t s = 0; s < cnt; s++) {
      if (task < nb) {
        r->st_wmax[s0 + s] = e[s].max;
      } else {
        r->st_mmax[s0 + s] = e[s].max;
        r->st_mmin[s0 + s] = e[s].min;
      }
    }
  }
  for (size_t k = 0; k < r->nsup; k++) r->st_rmax[k] = r->st_rmin[k] = 0.0;
  bd_extreme e[BD_MAX_SPANS + 1];
  bd_influence_extremes(r->il_r, 0, r->n_rs, force, offset, n, 0.0, e);
  for (size_t k = 0; k < r->n_rs; k++) {
    r->st_rmax[r->rs_idx[k]] = e[k].max;
    r->st_rmin[r->rs_idx[k]] = e[k].min;
  }
}

static int cache_hit(const bd_response *r, const double *force, const double *offset,
                     size_t n) {
  return r->veh_valid && r->veh_n == n && memcmp(r->veh, force, n * sizeof *force) == 0 &&
         memcmp(r->veh + n, offset, n * sizeof *offset) == 0;
}

/* The static extremes of the vehicle (forward offsets), from the cache when
 * it is the last one asked for.  The cache is the only state bd_response_daf
 * writes: logically const, and the object is documented as not thread-safe. */
static bd_status static_extremes(const bd_response *rc, const double *force,
                                 const double *offset, size_t n, bd_error *err) {
  bd_response *r = (bd_response *)rc; /* allocated non-const by bd_response_alloc */
  if (cache_hit(r, force, offset, n)) return BD_OK;
  r->veh_valid = 0;
  if (r->veh_n != n) {
    free(r->veh);
    r->veh = malloc(2 * n * sizeof *r->veh);
    r->veh_n = r->veh ? n : 0;
    if (!r->veh)
      return bd_error_set(err, BD_ERR_NOMEM, "bd_response_daf", "out of memory (%zu axles)", n);
  }
  compute_static(r, force, offset, n);
  memcpy(r->veh, force, n * sizeof *force);
  memcpy(r->veh + n, offset, n * sizeof *offset);
  r->veh_valid = 1;
  return BD_OK;
}

static bd_status ratio(double num, double den, const char *what, double *out,
                       bd_error *err) {
  double q = num / den;
  if (!(isfinite(num) && isfinite(den) && den != 0.0 && isfinite(q))) {
    *out = 0.0;
    return bd_error_set(err, BD_ERR_NUMERIC, "bd_response_daf",
                        "%s: dynamic %g over static %g is not a finite ratio", what, num,
                        den);
  }
  *out = q;
  return BD_OK;
}

/* Index of the largest (sign +1) or smallest (-1) v[i], i in [lo, hi]. */
static size_t arg_extreme(const double *v, size_t lo, size_t hi, double sign) {
  size_t best = lo;
  for (size_t i = lo + 1; i <= hi; i++)
    if (sign * v[i] > sign * v[best]) best = i;
  return best;
}

static size_t arg_track_max(const bd_track *tr, size_t n) {
  size_t best = 0;
  for (size_t i = 1; i < n; i++)
    if (tr[i].max > tr[best].max) best = i;
  return best;
}

static bd_status daf_deflection(const bd_response *r, bd_daf *out, bd_error *err) {
  size_t s = arg_extreme(r->st_wmax, 0, r->ns - 1, 1.0), sd = arg_track_max(r->tr_w, r->ns);
  bd_status worst = BD_OK, st;
  out->static_max_deflection = r->st_wmax[s];
  out->x_static_deflection = r->x[s];
  out->dynamic_max_deflection = r->tr_w[s].max;
  out->t_dynamic_deflection = r->tr_w[s].t_max;
  out->x_fdaf_deflection = r->x[sd];
  if ((st = ratio(out->dynamic_max_deflection, out->static_max_deflection, "deflection DAF",
                  &out->daf_deflection, err)) != BD_OK) worst = st;
  if ((st = ratio(r->tr_w[sd].max, out->static_max_deflection, "deflection FDAF",
                  &out->fdaf_deflection, err)) != BD_OK) worst = st;
  return worst;
}

static bd_status daf_moment(const bd_response *r, bd_daf *out, bd_error *err) {
  size_t s = arg_extreme(r->st_mmax, 0, r->ns - 1, 1.0), sd = arg_track_max(r->tr_m, r->ns);
  bd_status worst = BD_OK, st;
  out->static_max_moment = r->st_mmax[s];
  out->x_static_moment = r->x[s];
  out->dynamic_max_moment = r->tr_m[s].max;
  out->t_dynamic_moment = r->tr_m[s].t_max;
  out->x_fdaf_moment = r->x[sd];
  if ((st = ratio(out->dynamic_max_moment, out->static_max_moment, "moment DAmF",
                  &out->daf_moment, err)) != BD_OK) worst = st;
  if ((st = ratio(r->tr_m[sd].max, out->static_max_moment, "moment FDAmF", &out->fdaf_moment,
                  err)) != BD_OK) worst = st;
  size_t h = arg_extreme(r->st_mmin, 0, r->ns - 1, -1.0);
  if (r->st_mmin[h] < -BD_RESPONSE_HOGGING_REL * fabs(out->static_max_moment)) {
    out->static_min_moment = r->st_mmin[h];
    out->x_static_min_moment = r->x[h];
    out->dynamic_min_moment = r->tr_m[h].min;
    if ((st = ratio(out->dynamic_min_moment, out->static_min_moment, "hogging DAF",
                    &out->daf_hogging, err)) != BD_OK) worst = st;
  }
  return worst;
}

static bd_status daf_reaction(const bd_response *r, bd_daf *out, bd_error *err) {
  size_t k = r->rs_idx[0];
  for (size_t i = 1; i < r->n_rs; i++)
    if (r->st_rmax[r->rs_idx[i]] > r->st_rmax[k]) k = r->rs_idx[i];
  out->static_max_reaction = r->st_rmax[k];
  out->support_static_reaction = k;
  out->dynamic_max_reaction = r->tr_r[k].max;
  return ratio(out->dynamic_max_reaction, out->static_max_reaction, "reaction DAF",
               &out->daf_reaction, err);
}

/* Static extremes of span k (its sections from the left to the right
 * support): the sections of the largest sagging moment and deflection, and
 * whether they are positive beyond round-off relative to the whole bridge's
 * maxima mref, wref. */
static void span_static(const bd_response *r, size_t k, double mref, double wref,
                        bd_daf_span *p, size_t *s_m, size_t *s_w) {
  size_t lo = bd_response_find(r, r->x_sup[k]), hi = bd_response_find(r, r->x_sup[k + 1]);
  p->x_left = r->x_sup[k];
  p->x_right = r->x_sup[k + 1];
  *s_m = arg_extreme(r->st_mmax, lo, hi, 1.0);
  *s_w = arg_extreme(r->st_wmax, lo, hi, 1.0);
  p->has_sagging = r->st_mmax[*s_m] > BD_RESPONSE_HOGGING_REL * fabs(mref);
  p->has_deflection = r->st_wmax[*s_w] > BD_RESPONSE_HOGGING_REL * fabs(wref);
  if (p->has_sagging) {
    p->static_max_moment = r->st_mmax[*s_m];
    p->x_static_moment = r->x[*s_m];
  }
  if (p->has_deflection) {
    p->static_max_deflection = r->st_wmax[*s_w];
    p->x_static_deflection = r->x[*s_w];
  }
}

/* Static extremes at support k; returns its section index. */
static size_t support_static(const bd_response *r, size_t k, double mref, bd_daf_support *p) {
  size_t s = bd_response_find(r, r->x_sup[k]);
  p->x = r->x_sup[k];
  p->has_hogging = r->st_mmin[s] < -BD_RESPONSE_HOGGING_REL * fabs(mref);
  if (p->has_hogging) p->static_min_moment = r->st_mmin[s];
  p->has_reaction = r->b->support[k] != BD_SUPPORT_FREE && r->st_rmax[k] > 0.0;
  if (p->has_reaction) {
    p->static_max_reaction = r->st_rmax[k];
    p->static_min_reaction = r->st_rmin[k];
  }
  return s;
}

/* Per span: the dynamic values at the sections of the static extremes. */
static bd_status daf_spans(const bd_response *r, bd_daf *out, bd_error *err) {
  bd_status worst = BD_OK, st;
  out->n_spans = r->b->n_spans;
  for (size_t k = 0; k < r->b->n_spans; k++) {
    bd_daf_span *p = &out->span[k];
    size_t sm, sw;
    span_static(r, k, out->static_max_moment, out->static_max_deflection, p, &sm, &sw);
    if (p->has_sagging) {
      p->dynamic_max_moment = r->tr_m[sm].max;
      if ((st = ratio(p->dynamic_max_moment, p->static_max_moment, "span moment DAF",
                      &p->daf_moment, err)) != BD_OK) worst = st;
    }
    if (p->has_deflection) {
      p->dynamic_max_deflection = r->tr_w[sw].max;
      if ((st = ratio(p->dynamic_max_deflection, p->static_max_deflection,
                      "span deflection DAF", &p->daf_deflection, err)) != BD_OK) worst = st;
    }
  }
  return worst;
}

/* Per support: the hogging moment at its section and its reaction. */
static bd_status daf_supports(const bd_response *r, bd_daf *out, bd_error *err) {
  bd_status worst = BD_OK, st;
  out->n_supports = r->nsup;
  for (size_t k = 0; k < r->nsup; k++) {
    bd_daf_support *p = &out->support[k];
    size_t s = support_static(r, k, out->static_max_moment, p);
    if (p->has_hogging) {
      p->dynamic_min_moment = r->tr_m[s].min;
      if ((st = ratio(p->dynamic_min_moment, p->static_min_moment, "support hogging DAF",
                      &p->daf_hogging, err)) != BD_OK) worst = st;
    }
    if (p->has_reaction) {
      p->dynamic_max_reaction = r->tr_r[k].max;
      p->dynamic_min_reaction = r->tr_r[k].min;
      if ((st = ratio(p->dynamic_max_reaction, p->static_max_reaction, "support reaction DAF",
                      &p->daf_reaction, err)) != BD_OK) worst = st;
    }
  }
  return worst;
}

double bd_daf_reaction_change(const bd_daf *a, const bd_daf *ref) {
  double worst = -1.0;
  size_t n = a->n_supports < ref->n_supports ? a->n_supports : ref->n_supports;
  for (size_t k = 0; k < n; k++) {
    const bd_daf_support *p = &a->support[k], *q = &ref->support[k];
    if (!p->has_reaction || !q->has_reaction || !(q->daf_reaction > 0.0)) continue;
    double c = fabs(p->daf_reaction - q->daf_reaction) / q->daf_reaction;
    if (c > worst) worst = c;
  }
  return worst;
}

bd_status bd_response_daf(const bd_response *r, const double *force, const double *offset,
                          size_t n_axles, bd_daf *out, bd_error *err) {
  const char *fn = "bd_response_daf";
  if (!out) return bd_error_set(err, BD_ERR_INPUT, fn, "out must not be NULL");
  memset(out, 0, sizeof *out);
  if (!r) return bd_error_set(err, BD_ERR_INPUT, fn, "response must not be NULL");
  bd_status st = bd_response_check_vehicle(fn, force, offset, n_axles, err);
  if (st != BD_OK) return st;
  if (r->n_recorded == 0)
    return bd_error_set(err, BD_ERR_INPUT, fn, "no instant recorded (0 time steps)");
  if ((st = static_extremes(r, force, offset, n_axles, err)) != BD_OK) return st;
  bd_status worst = BD_OK;
  if ((st = daf_deflection(r, out, err)) != BD_OK) worst = st;
  if ((st = daf_moment(r, out, err)) != BD_OK) worst = st;
  if ((st = daf_reaction(r, out, err)) != BD_OK) worst = st;
  if ((st = daf_spans(r, out, err)) != BD_OK) worst = st;
  if ((st = daf_supports(r, out, err)) != BD_OK) worst = st;
  return worst;
}

void bd_response_mirror_offsets(const double *offset, size_t n_axles, double *out) {
  double spread = 0.0;
  for (size_t j = 0; j < n_axles; j++) spread = fmax(spread, offset[j]);
  for (size_t j = 0; j < n_axles; j++) out[j] = spread - offset[j];
}

/* Runs fn with the offsets as seen travelling towards +x. */
static bd_status with_forward_offsets(const double *offset, size_t n, int direction,
                                      const char *fn, bd_error *err, double **fwd) {
  *fwd = NULL;
  if (direction != 1 && direction != -1)
    return bd_error_set(err, BD_ERR_INPUT, fn, "direction must be +1 or -1, got %d", direction);
  if (direction > 0 || !offset || n == 0) return BD_OK;
  *fwd = malloc(n * sizeof **fwd);
  if (!*fwd) return bd_error_set(err, BD_ERR_NOMEM, fn, "out of memory (%zu axles)", n);
  bd_response_mirror_offsets(offset, n, *fwd);
  return BD_OK;
}

bd_status bd_response_daf_dir(const bd_response *r, const double *force, const double *offset,
                              size_t n_axles, int direction, bd_daf *out, bd_error *err) {
  double *fwd;
  bd_status st = with_forward_offsets(offset, n_axles, direction, "bd_response_daf", err, &fwd);
  if (st != BD_OK) return st;
  st = bd_response_daf(r, force, fwd ? fwd : offset, n_axles, out, err);
  free(fwd);
  return st;
}

bd_status bd_response_prepare_static(bd_response *r, const double *force, const double *offset,
                                     size_t n_axles, int direction, bd_error *err) {
  const char *fn = "bd_response_prepare_static";
  if (!r) return bd_error_set(err, BD_ERR_INPUT, fn, "response must not be NULL");
  bd_status st = bd_response_check_vehicle(fn, force, offset, n_axles, err);
  if (st != BD_OK) return st;
  double *fwd;
  if ((st = with_forward_offsets(offset, n_axles, direction, fn, err, &fwd)) != BD_OK) return st;
  st = static_extremes(r, force, fwd ? fwd : offset, n_axles, err);
  free(fwd);
  return st;
}

bd_status bd_response_static_envelope(bd_response *r, const double *force, const double *offset,
                                      size_t n_axles, int direction, bd_static_envelope *out,
                                      bd_error *err) {
  if (!out)
    return bd_error_set(err, BD_ERR_INPUT, "bd_response_static_envelope", "out must not be NULL");
  memset(out, 0, sizeof *out);
  bd_status st = bd_response_prepare_static(r, force, offset, n_axles, direction, err);
  if (st != BD_OK) return st;
  double mref = r->st_mmax[arg_extreme(r->st_mmax, 0, r->ns - 1, 1.0)];
  double wref = r->st_wmax[arg_extreme(r->st_wmax, 0, r->ns - 1, 1.0)];
  out->n_spans = r->b->n_spans;
  for (size_t k = 0; k < r->b->n_spans; k++) {
    size_t sm, sw;
    span_static(r, k, mref, wref, &out->span[k], &sm, &sw);
  }
  out->n_supports = r->nsup;
  for (size_t k = 0; k < r->nsup; k++) support_static(r, k, mref, &out->support[k]);
  return BD_OK;
}
