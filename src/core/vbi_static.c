/* vbi_static.c - the static reference of a crossing whose vehicles do not
 * move as one platoon (meeting traffic, different speeds, braking in a
 * group).
 *
 * Method: at every recorded instant the exact static response of the static
 * axle loads at their actual positions (influence lines, influence.h) is
 * tracked at every section of the bd_response grid, next to the recorded
 * dynamic response (bd_response_current_*).  The DAF definitions are those
 * of response.h (DAmF at the section of the largest static value, FDAmF
 * anywhere), with "max over positions" read as "max over the crossing's
 * trajectories": for a single platoon at one speed both are the same thing.
 * Ref: [GonzalezSchmidt2017] eq. (14)-(15) and section 4.5 (DAmF, FDAmF).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/influence.h"
#include "vbi_internal.h"

struct bd_vbi_static {
  size_t ns, nsup;
  bd_influence *ilw, *ilm, *ilr;
  /* per section: static max/min and dynamic max/min with times */
  double *sw, *dw, *tw, *sm, *dm, *tm, *smin, *dmin;
  double *sr, *dr;
};

void bd_vbi_static_free(bd_vbi_static *s) {
  if (!s) return;
  bd_influence_free(s->ilw);
  bd_influence_free(s->ilm);
  bd_influence_free(s->ilr);
  free(s->sw);
  free(s);
}

bd_status bd_vbi_static_alloc(const bd_modes *m, const bd_response *resp, bd_vbi_static **out,
                              bd_error *err) {
  *out = NULL;
  bd_vbi_static *s = calloc(1, sizeof *s);
  if (!s) return bd_error_set(err, BD_ERR_NOMEM, "bd_vbi_run", "out of memory");
  const bd_bridge *b = bd_modes_bridge(m);
  s->ns = bd_response_sections(resp);
  s->nsup = b->n_spans + 1;
  size_t nmax = s->ns > s->nsup ? s->ns : s->nsup;
  s->sw = calloc(8 * s->ns + 2 * s->nsup + nmax, sizeof(double));
  if (!s->sw) {
    bd_vbi_static_free(s);
    return bd_error_set(err, BD_ERR_NOMEM, "bd_vbi_run", "out of memory");
  }
  s->dw = s->sw + s->ns;
  s->tw = s->dw + s->ns;
  s->sm = s->tw + s->ns;
  s->dm = s->sm + s->ns;
  s->tm = s->dm + s->ns;
  s->smin = s->tm + s->ns;
  s->dmin = s->smin + s->ns;
  s->sr = s->dmin + s->ns;
  s->dr = s->sr + s->nsup;
  double *x = s->dr + s->nsup;
  for (size_t i = 0; i < s->ns; i++) x[i] = bd_response_section_x(resp, i);
  bd_status st = bd_influence_alloc(b, BD_RESP_DEFLECTION, x, s->ns, 0, &s->ilw, err);
  if (!st) st = bd_influence_alloc(b, BD_RESP_MOMENT, x, s->ns, 0, &s->ilm, err);
  for (size_t k = 0; k < s->nsup; k++) x[k] = (double)k;
  if (!st) st = bd_influence_alloc(b, BD_RESP_REACTION, x, s->nsup, 0, &s->ilr, err);
  if (st) {
    bd_vbi_static_free(s);
    return st;
  }
  for (size_t i = 0; i < s->ns; i++) {
    s->sw[i] = s->dw[i] = s->sm[i] = s->dm[i] = -HUGE_VAL;
    s->smin[i] = s->dmin[i] = HUGE_VAL;
  }
  for (size_t k = 0; k < s->nsup; k++) s->sr[k] = s->dr[k] = -HUGE_VAL;
  *out = s;
  return BD_OK;
}

void bd_vbi_static_record(bd_vbi_static *s, const bd_response *resp, double t, size_t n,
                          const double *x, const double *P) {
  for (size_t i = 0; i < s->ns; i++) {
    double w = 0.0, mo = 0.0;
    for (size_t j = 0; j < n; j++) {
      w += P[j] * bd_influence_eval(s->ilw, i, x[j]);
      mo += P[j] * bd_influence_eval(s->ilm, i, x[j]);
    }
    double dw = bd_response_current_deflection(resp, i);
    double dm = bd_response_current_moment(resp, i);
    s->sw[i] = fmax(s->sw[i], w);
    s->sm[i] = fmax(s->sm[i], mo);
    s->smin[i] = fmin(s->smin[i], mo);
    if (dw > s->dw[i]) {
      s->dw[i] = dw;
      s->tw[i] = t;
    }
    if (dm > s->dm[i]) {
      s->dm[i] = dm;
      s->tm[i] = t;
    }
    s->dmin[i] = fmin(s->dmin[i], dm);
  }
  for (size_t k = 0; k < s->nsup; k++) {
    double r = 0.0;
    for (size_t j = 0; j < n; j++) r += P[j] * bd_influence_eval(s->ilr, k, x[j]);
    s->sr[k] = fmax(s->sr[k], r);
    s->dr[k] = fmax(s->dr[k], bd_response_current_reaction(resp, k));
  }
}

/* Index of the largest value; values within BD_VBI_STATIC_TIE (relative) of
 * it count as ties and the leftmost wins: the static maxima here are
 * sampled at the time steps (a peak with a kink, error ~ v dt / L), so
 * mirror sections differ by that sampling error only and the DAmF section
 * should not flip on it (response.h's exact extremes pick the leftmost). */
#define BD_VBI_STATIC_TIE 1e-3

static size_t argmax(const double *v, size_t n) {
  size_t k = 0;
  for (size_t i = 1; i < n; i++)
    if (v[i] > v[k]) k = i;
  for (size_t i = 0; i < k; i++)
    if (v[i] >= v[k] - BD_VBI_STATIC_TIE * fabs(v[k])) return i;
  return k;
}

bd_status bd_vbi_static_daf(const bd_vbi_static *s, const bd_response *resp, bd_daf *d,
                            bd_error *err) {
  memset(d, 0, sizeof *d);
  size_t iw = argmax(s->sw, s->ns), im = argmax(s->sm, s->ns);
  size_t jw = argmax(s->dw, s->ns), jm = argmax(s->dm, s->ns);
  if (!(s->sw[iw] > 0.0) || !(s->sm[im] > 0.0) || !isfinite(s->dw[iw]))
    return bd_error_set(err, BD_ERR_NUMERIC, "bd_vbi_run",
                        "static reference of the crossing is not positive (max static "
                        "deflection %g m, moment %g N m)",
                        s->sw[iw], s->sm[im]);
  d->static_max_deflection = s->sw[iw];
  d->x_static_deflection = bd_response_section_x(resp, iw);
  d->dynamic_max_deflection = s->dw[iw];
  d->t_dynamic_deflection = s->tw[iw];
  d->daf_deflection = s->dw[iw] / s->sw[iw];
  d->fdaf_deflection = s->dw[jw] / s->sw[iw];
  d->x_fdaf_deflection = bd_response_section_x(resp, jw);
  d->static_max_moment = s->sm[im];
  d->x_static_moment = bd_response_section_x(resp, im);
  d->dynamic_max_moment = s->dm[im];
  d->t_dynamic_moment = s->tm[im];
  d->daf_moment = s->dm[im] / s->sm[im];
  d->fdaf_moment = s->dm[jm] / s->sm[im];
  d->x_fdaf_moment = bd_response_section_x(resp, jm);
  size_t ih = 0;
  for (size_t i = 1; i < s->ns; i++)
    if (s->smin[i] < s->smin[ih]) ih = i;
  if (s->smin[ih] < 0.0) {
    d->static_min_moment = s->smin[ih];
    d->x_static_min_moment = bd_response_section_x(resp, ih);
    d->dynamic_min_moment = s->dmin[ih];
    d->daf_hogging = s->dmin[ih] / s->smin[ih];
  }
  size_t kr = argmax(s->sr, s->nsup);
  d->static_max_reaction = s->sr[kr];
  d->support_static_reaction = kr;
  d->dynamic_max_reaction = s->dr[kr];
  d->daf_reaction = s->sr[kr] > 0.0 ? s->dr[kr] / s->sr[kr] : 0.0;
  return BD_OK;
}
