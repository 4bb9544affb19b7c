/* resonance.c - the resonance check after design.
 *
 * Purpose: flag, for the designer, bridge frequencies that fall in or near the
 * vehicle excitation bands and speeds in the legal range at which periodic
 * excitation (deck features, axle spacings) or the moving-force DAF peak
 * coincide with a bridge frequency.
 * Method: interval tests with a relative margin (see resonance.h); the bands,
 * span bands, margin and the footbridge rule are data (rules/codes/
 * resonance-bands.json, en1990-a2.json); this file holds no band numbers.
 * The moving-force peak speed follows from alpha = v / (2 L f1).
 * Ref: [HRB1959], [HumarKashif1993], [GonzalezSchmidt2017] (alpha
 * of the moving-force peak, V-M1).
 * Ref: [HRB1959] pulsating contact force at deck features (rule resonance.pulsating-force)
 * Ref: [HumarKashif1993] speed parameter alpha = v / (2 L f_b);
 *      vehicle bounce 2.75-5 Hz
 * Ref: [GonzalezSchmidt2017] section 4.2, DIVINE span bands (rules resonance.divine-*)
 * Clause: research findings, rules resonance.vehicle-bands and resonance.near-margin
 * Clause: EN 1990:2002/A1:2005 A2.4.3.2, rule en1990-a2.footbridge
 */
#include "bridgedyn/resonance.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/quantity.h"
#include "text_util.h"

#if defined(__GNUC__)
#define BD_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define BD_PRINTF(a, b)
#endif


static const bd_provision *find(const bd_provision *const *prov, size_t n, const char *id) {
  for (size_t i = 0; i < n; i++)
    if (prov[i] && strcmp(prov[i]->id, id) == 0) return prov[i];
  return NULL;
}

/* ---- interval test ---- */

typedef struct {
  bd_resonance_flag flag;
  double margin_percent;
} interval_test;

/* x against [lo, hi] with relative margin m (see resonance.h). */
static interval_test test_interval(double x, double lo, double hi, double m) {
  interval_test t = {BD_RES_INSIDE, 0.0};
  if (x < lo) t.margin_percent = 100.0 * (lo - x) / lo;
  else if (x > hi) t.margin_percent = hi > 0.0 ? 100.0 * (x - hi) / hi : 0.0;
  else return t;
  t.flag = t.margin_percent <= 100.0 * m ? BD_RES_NEAR : BD_RES_CLEAR;
  return t;
}

/* ---- the vehicle bands from rule resonance.vehicle-bands ---- */

typedef struct {
  char name[48];
  double lo, hi; /* [Hz] */
} band;

static int ends_with(const char *s, const char *suffix) {
  size_t n = strlen(s), k = strlen(suffix);
  return n > k && strcmp(s + n - k, suffix) == 0;
}

/* "axle_hop" -> "axle hop" */
static void band_label(char *dst, size_t size, const char *param, size_t prefix_len) {
  size_t n = prefix_len < size - 1 ? prefix_len : size - 1;
  for (size_t i = 0; i < n; i++) dst[i] = param[i] == '_' ? ' ' : param[i];
  dst[n] = '\0';
}

/* Parameters NAME_min_hz + NAME_max_hz form a band, NAME_hz a single
 * frequency. */
static bd_status read_bands(const bd_provision *p, band *b, size_t *nb, bd_error *err) {
  const char *w = "resonance.vehicle-bands";
  *nb = 0;
  for (size_t k = 0; k < p->n_params; k++) {
    const char *name = p->param_name[k];
    if (ends_with(name, "_max_hz") || !ends_with(name, "_hz")) continue;
    if (*nb == BD_RES_MAX_BANDS)
      return bd_error_set(err, BD_ERR_RULES, w, "more than %d bands", BD_RES_MAX_BANDS);
    band *x = &b[*nb];
    if (ends_with(name, "_min_hz")) {
      size_t len = strlen(name) - strlen("_min_hz");
      char hi_name[64];
      bd_text_put(hi_name, sizeof hi_name, "%.*s_max_hz", (int)len, name);
      x->lo = p->param_value[k];
      if (!bd_provision_param(p, hi_name, &x->hi))
        return bd_error_set(err, BD_ERR_RULES, w, "parameter %s has no %s", name, hi_name);
      band_label(x->name, sizeof x->name, name, len);
    } else {
      x->lo = x->hi = p->param_value[k];
      band_label(x->name, sizeof x->name, name, strlen(name) - strlen("_hz"));
    }
    if (!(x->lo > 0.0) || !(x->hi >= x->lo))
      return bd_error_set(err, BD_ERR_RULES, w, "band %s: need 0 < min <= max, got %g-%g Hz",
                          x->name, x->lo, x->hi);
    (*nb)++;
  }
  if (*nb == 0) return bd_error_set(err, BD_ERR_RULES, w, "no bands (parameters NAME_min_hz/NAME_max_hz)");
  return BD_OK;
}

/* ---- the checks ---- */

static void check_bands(const bd_resonance_input *in, const band *b, size_t nb, double m,
                        bd_resonance_result *out) {
  for (size_t i = 0; i < in->n_freq; i++)
    for (size_t k = 0; k < nb; k++) {
      bd_resonance_band_row *r = &out->band[out->n_bands++];
      interval_test t = test_interval(in->freq[i], b[k].lo, b[k].hi, m);
      r->mode = i;
      r->f = in->freq[i];
      bd_text_put(r->band, sizeof r->band, "%s", b[k].name);
      r->f_lo = b[k].lo;
      r->f_hi = b[k].hi;
      r->flag = t.flag;
      r->margin_percent = t.margin_percent;
    }
}

/* One excitation source at spacing s against every bridge frequency:
 * resonance at v = f s. */
static void check_source(const bd_resonance_input *in, const char *name, int is_axle, double s,
                         double m, bd_resonance_result *out) {
  for (size_t i = 0; i < in->n_freq; i++) {
    bd_resonance_speed_row *r = &out->speed[out->n_speed++];
    bd_text_put(r->source, sizeof r->source, "%s", name);
    r->is_axle = is_axle;
    r->spacing = s;
    r->mode = i;
    r->f = in->freq[i];
    r->f_exc_min = in->v_min / s;
    r->f_exc_max = in->v_max / s;
    r->v_res = in->freq[i] * s;
    interval_test t = test_interval(r->v_res, in->v_min, in->v_max, m);
    r->in_range = t.flag == BD_RES_INSIDE;
    r->flag = t.flag;
    r->margin_percent = t.margin_percent;
  }
}

static void check_speeds(const bd_resonance_input *in, double m, bd_resonance_result *out) {
  for (size_t k = 0; k < in->n_features; k++)
    check_source(in, in->feature[k].name, 0, in->feature[k].spacing, m, out);
  for (size_t k = 0; k < in->n_axle_spacings; k++) {
    char name[32];
    bd_text_put(name, sizeof name, "axle spacing %zu", k + 1);
    check_source(in, name, 1, in->axle_spacing[k], m, out);
  }
}

/* alpha = v / (2 L f1) (Ref: [HumarKashif1993]); the
 * moving-force peak at alpha_peak. */
static void check_alpha(const bd_resonance_input *in, double m, bd_resonance_result *out) {
  double f1 = in->freq[0];
  for (size_t k = 0; k < in->n_spans; k++) {
    bd_resonance_alpha_row *r = &out->alpha[out->n_alpha++];
    double L = in->span[k];
    r->span = k;
    r->L = L;
    r->f1 = f1;
    r->v_alpha = bd_span_alpha_speed(in->alpha_peak, L, f1);
    interval_test t = test_interval(r->v_alpha, in->v_min, in->v_max, m);
    r->in_range = t.flag == BD_RES_INSIDE;
    r->flag = t.flag;
    r->margin_percent = t.margin_percent;
    r->alpha_min = bd_span_alpha(in->v_min, L, f1);
    r->alpha_max = bd_span_alpha(in->v_max, L, f1);
  }
}

static void check_critical(const bd_resonance_input *in, double m, bd_resonance_result *out) {
  double Lmax = in->n_spans ? in->span[bd_span_longest(in->span, in->n_spans)] : 0.0;
  for (size_t k = 0; k < in->n_critical; k++) {
    bd_resonance_critical_row *r = &out->critical[out->n_critical++];
    r->v = in->critical_speed[k];
    interval_test t = test_interval(r->v, in->v_min, in->v_max, m);
    r->in_range = t.flag == BD_RES_INSIDE;
    r->flag = t.flag;
    r->margin_percent = t.margin_percent;
    r->alpha = bd_span_alpha(r->v, Lmax, in->freq[0]);
  }
}

/* DIVINE bands: every rule resonance.divine-* with L_min_m (and L_max_m;
 * none: no upper end).  The first listed band holding L wins ([GonzalezSchmidt2017]
 * states strict inequalities, so a span of exactly 15 m is a boundary case). */
static void check_divine(const bd_resonance_input *in, const bd_provision *const *prov,
                         size_t n_prov, bd_resonance_result *out) {
  static const char prefix[] = "resonance.divine-";
  for (size_t k = 0; k < in->n_spans; k++) {
    bd_resonance_divine_row *r = &out->divine[out->n_divine++];
    r->span = k;
    r->L = in->span[k];
    for (size_t i = 0; i < n_prov && !r->has_band; i++) {
      const bd_provision *p = prov[i];
      double lo = 0.0, hi = (double)INFINITY;
      if (!p || strncmp(p->id, prefix, sizeof prefix - 1) != 0) continue;
      if (!bd_provision_param(p, "L_min_m", &lo)) continue;
      bd_provision_param(p, "L_max_m", &hi);
      if (r->L < lo || r->L > hi) continue;
      r->has_band = 1;
      r->L_lo = lo;
      r->L_hi = hi;
      bd_text_put(r->rule_id, sizeof r->rule_id, "%s", p->id);
      bd_text_put(r->status, sizeof r->status, "%s", p->status);
      bd_text_put(r->text, sizeof r->text, "%s", p->note);
      if (bd_provision_param(p, "f_min_hz", &r->f_lo) && bd_provision_param(p, "f_max_hz", &r->f_hi)) {
        r->has_f_range = 1;
        r->f1_within = in->freq[0] >= r->f_lo && in->freq[0] <= r->f_hi;
      }
    }
    if (!r->has_band) {
      char mark[BD_QUANTITY_MARK_SIZE];
      bd_text_put(r->text, sizeof r->text, "span %s lies outside the DIVINE span bands",
                  bd_quantity_mark(mark, sizeof mark, BD_Q_LENGTH, r->L, 4, NULL, 0.0));
    }
  }
}

/* Clause: EN 1990 A2.4.3.2, rule en1990-a2.footbridge */
static void check_footbridge(const bd_resonance_input *in, const bd_provision *p,
                             bd_resonance_footbridge *fb) {
  if (!in->pedestrians) {
    bd_text_put(fb->text, sizeof fb->text, "not applicable: no pedestrians carried");
    return;
  }
  if (!p || !bd_provision_param(p, "a_vertical_m_s2", &fb->a_limit) ||
      !bd_provision_param(p, "check_below_hz", &fb->check_below_hz)) {
    bd_text_put(fb->text, sizeof fb->text, "rule en1990-a2.footbridge not found in rules/");
    return;
  }
  fb->applicable = 1;
  bd_text_put(fb->status, sizeof fb->status, "%s", p->status);
  fb->required = in->freq[0] < fb->check_below_hz;
  if (!fb->required) {
    bd_text_put(fb->text, sizeof fb->text, "not required: f1 = %.3g Hz >= %.3g Hz", in->freq[0],
             fb->check_below_hz);
    return;
  }
  if (!in->has_accel) {
    bd_text_put(fb->text, sizeof fb->text,
             "required (f1 = %.3g Hz < %.3g Hz): peak vertical acceleration to be computed, "
             "limit %.3g m/s^2", in->freq[0], fb->check_below_hz, fb->a_limit);
    return;
  }
  fb->has_accel = 1;
  fb->accel = in->accel_peak;
  fb->passed = fb->accel <= fb->a_limit;
  bd_text_put(fb->text, sizeof fb->text, "%s: peak vertical acceleration %.3g m/s^2 %s limit %.3g m/s^2",
           fb->passed ? "passed" : "failed", fb->accel, fb->passed ? "<=" : ">", fb->a_limit);
}

static void pulsating_note(const bd_provision *p, bd_resonance_result *out) {
  double live = 0.0, axle = 0.0;
  if (!p || !bd_provision_param(p, "live_load_fraction", &live) ||
      !bd_provision_param(p, "axle_load_fraction_at_resonance", &axle))
    return;
  bd_text_put(out->pulsating_note, sizeof out->pulsating_note,
           "periodic deck features excite at f = v / s: pulsating contact force about %.0f%% of "
           "the live load, dynamic increment about %.0f%% of the axle load at resonance with the "
           "vehicle springing (rule %s, %s)",
           100.0 * live, 100.0 * axle, p->id, p->status);
}

static size_t count_flags(const bd_resonance_result *o) {
  size_t n = 0;
  for (size_t i = 0; i < o->n_bands; i++) n += o->band[i].flag != BD_RES_CLEAR;
  for (size_t i = 0; i < o->n_speed; i++) n += o->speed[i].flag != BD_RES_CLEAR;
  for (size_t i = 0; i < o->n_alpha; i++) n += o->alpha[i].flag != BD_RES_CLEAR;
  for (size_t i = 0; i < o->n_critical; i++) n += o->critical[i].flag != BD_RES_CLEAR;
  return n;
}

/* ---- input ---- */

static int positive(double x) { return isfinite(x) && x > 0.0; }

static bd_status check_list(const double *x, size_t n, size_t max, const char *where,
                            const char *unit, int required, bd_error *err) {
  if (n > max || (required && n == 0))
    return bd_error_set(err, BD_ERR_INPUT, where, "need %s%zu values, got %zu", required ? "1 to " : "at most ", max, n);
  for (size_t i = 0; i < n; i++)
    if (!positive(x[i]))
      return bd_error_set(err, BD_ERR_INPUT, where, "[%zu] must be > 0 %s, got %g %s", i, unit, x[i],
                          unit);
  return BD_OK;
}

static bd_status check_input(const bd_resonance_input *in, bd_error *err) {
  bd_status st = check_list(in->freq, in->n_freq, BD_RES_MAX_FREQ, "bd_resonance_input.freq", "Hz",
                            1, err);
  if (st == BD_OK)
    st = check_list(in->span, in->n_spans, BD_RES_MAX_SPANS, "bd_resonance_input.span", "m", 1, err);
  if (st == BD_OK)
    st = check_list(in->axle_spacing, in->n_axle_spacings, BD_RES_MAX_AXLES,
                    "bd_resonance_input.axle_spacing", "m", 0, err);
  if (st == BD_OK)
    st = check_list(in->critical_speed, in->n_critical, BD_RES_MAX_CRITICAL,
                    "bd_resonance_input.critical_speed", "m/s", 0, err);
  if (st != BD_OK) return st;
  if (!isfinite(in->v_min) || !isfinite(in->v_max) || in->v_min < 0.0 || !(in->v_max > 0.0) ||
      in->v_max < in->v_min)
    return bd_error_set(err, BD_ERR_INPUT, "bd_resonance_input.v_min",
                        "speed range must satisfy 0 <= v_min <= v_max, v_max > 0, got %g-%g m/s",
                        in->v_min, in->v_max);
  if (in->n_features > BD_RES_MAX_FEATURES)
    return bd_error_set(err, BD_ERR_INPUT, "bd_resonance_input.feature", "at most %d features, got %zu",
                        BD_RES_MAX_FEATURES, in->n_features);
  for (size_t i = 0; i < in->n_features; i++)
    if (!positive(in->feature[i].spacing))
      return bd_error_set(err, BD_ERR_INPUT, "bd_resonance_input.feature",
                          "[%zu] (%s): spacing must be > 0 m, got %g m", i, in->feature[i].name,
                          in->feature[i].spacing);
  if (in->has_accel && (!isfinite(in->accel_peak) || in->accel_peak < 0.0))
    return bd_error_set(err, BD_ERR_INPUT, "bd_resonance_input.accel_peak",
                        "must be >= 0 m/s^2, got %g m/s^2", in->accel_peak);
  if (!positive(in->alpha_peak))
    return bd_error_set(err, BD_ERR_INPUT, "bd_resonance_input.alpha_peak", "must be > 0, got %g",
                        in->alpha_peak);
  if (!isfinite(in->margin) || in->margin < 0.0)
    return bd_error_set(err, BD_ERR_INPUT, "bd_resonance_input.margin",
                        "must be >= 0 (0: from the rules), got %g", in->margin);
  return BD_OK;
}

static bd_status get_margin(const bd_resonance_input *in, const bd_provision *const *prov,
                            size_t n_prov, double *m, bd_error *err) {
  if (in->margin > 0.0) {
    *m = in->margin;
    return BD_OK;
  }
  const bd_provision *p = find(prov, n_prov, "resonance.near-margin");
  if (!p || !bd_provision_param(p, "margin", m) || !(*m >= 0.0))
    return bd_error_set(err, BD_ERR_RULES, "resonance.near-margin",
                        "rule (parameter \"margin\" >= 0) not found and no margin given");
  return BD_OK;
}

/* ---- public ---- */

void bd_resonance_input_default(bd_resonance_input *in) {
  if (!in) return;
  memset(in, 0, sizeof *in);
  in->alpha_peak = 0.6;
}

bd_status bd_resonance_check(const bd_resonance_input *in, const bd_provision *const *prov,
                             size_t n_prov, bd_resonance_result *out, bd_error *err) {
  if (!in || !out || (!prov && n_prov > 0))
    return bd_error_set(err, BD_ERR_INPUT, "bd_resonance_check", "NULL argument");
  memset(out, 0, sizeof *out);
  bd_status st = check_input(in, err);
  if (st != BD_OK) return st;
  const bd_provision *vb = find(prov, n_prov, "resonance.vehicle-bands");
  if (!vb)
    return bd_error_set(err, BD_ERR_RULES, "resonance.vehicle-bands", "rule not found in rules/");
  band b[BD_RES_MAX_BANDS];
  size_t nb = 0;
  double m = 0.0;
  if ((st = read_bands(vb, b, &nb, err)) != BD_OK) return st;
  if ((st = get_margin(in, prov, n_prov, &m, err)) != BD_OK) return st;
  out->margin = m;
  check_bands(in, b, nb, m, out);
  check_speeds(in, m, out);
  check_alpha(in, m, out);
  check_critical(in, m, out);
  check_divine(in, prov, n_prov, out);
  check_footbridge(in, find(prov, n_prov, "en1990-a2.footbridge"), &out->footbridge);
  pulsating_note(find(prov, n_prov, "resonance.pulsating-force"), out);
  out->n_flags = count_flags(out);
  return BD_OK;
}

const char *bd_resonance_flag_name(bd_resonance_flag f) {
  switch (f) {
    case BD_RES_CLEAR: return "clear";
    case BD_RES_NEAR: return "near";
    case BD_RES_INSIDE: return "inside";
  }
  return "clear";
}
