/* bridge.c - the structural description of a beam bridge: constructors,
 * geometry queries and input validation.
 *
 * Method: the bridge is a straight Euler-Bernoulli beam over n_spans spans
 * with piecewise-constant section (bridge.h).  Validation checks counts,
 * positivity and finiteness of every dimensional value, that the segment
 * lengths sum to the span total, and that the support layout is not a
 * mechanism.  The beam is one continuous rigid body when unsupported (no
 * internal hinges), so it is stable exactly when at least one support is
 * FIXED or at least two supports restrain deflection.
 * Ref: Euler-Bernoulli beam theory.
 */
#include "bridgedyn/bridge.h"

#include <math.h>
#include <stdio.h>

#include <gsl/gsl_math.h>

/* Relative tolerance on the sum of segment lengths (bridge.h contract). */
#define BD_BRIDGE_LENGTH_RTOL 1e-9

bd_bridge bd_bridge_simple(double L, double EI, double mass, double zeta) {
  return bd_bridge_continuous(1, &L, EI, mass, zeta);
}

bd_bridge bd_bridge_continuous(size_t n_spans, const double *spans, double EI,
                               double mass, double zeta) {
  bd_bridge b = {0};
  /* More spans than fit are recorded as a count only: bd_bridge_check
   * rejects them, and every query clamps to BD_MAX_SPANS. */
  b.n_spans = n_spans;
  size_t n = n_spans < BD_MAX_SPANS ? n_spans : BD_MAX_SPANS;
  double total = 0.0;
  for (size_t i = 0; i < n; i++) {
    b.span[i] = spans ? spans[i] : 0.0;
    total += b.span[i];
  }
  for (size_t k = 0; k <= n; k++) b.support[k] = BD_SUPPORT_PINNED;
  b.n_segments = 1;
  b.segment[0].length = total;
  b.segment[0].EI = EI;
  b.segment[0].mass = mass;
  b.damping_ratio = zeta;
  return b;
}

static size_t span_count(const bd_bridge *b) {
  return b->n_spans < BD_MAX_SPANS ? b->n_spans : BD_MAX_SPANS;
}

static size_t segment_count(const bd_bridge *b) {
  return b->n_segments < BD_MAX_SEGMENTS ? b->n_segments : BD_MAX_SEGMENTS;
}

double bd_bridge_length(const bd_bridge *b) {
  if (!b) return 0.0;
  double total = 0.0;
  for (size_t i = 0; i < span_count(b); i++) total += b->span[i];
  return total;
}

size_t bd_span_longest(const double *span, size_t n) {
  size_t k = 0;
  for (size_t i = 1; i < n; i++)
    if (span[i] > span[k] * (1.0 + 1e-12)) k = i;
  return k;
}

size_t bd_bridge_longest_span(const bd_bridge *b) {
  return b ? bd_span_longest(b->span, span_count(b)) : 0;
}

double bd_span_f1_simple(double L, double EI, double mass) {
  return M_PI / (2.0 * L * L) * sqrt(EI / mass);
}

double bd_span_alpha(double v, double L, double f1) {
  return v / (2.0 * L * f1);
}

double bd_span_alpha_speed(double alpha, double L, double f1) { return 2.0 * alpha * L * f1; }

double bd_bridge_support_x(const bd_bridge *b, size_t k) {
  if (!b) return 0.0;
  size_t n = span_count(b);
  if (k > n) k = n;
  double x = 0.0;
  for (size_t i = 0; i < k; i++) x += b->span[i];
  return x;
}

const bd_segment *bd_bridge_segment_at(const bd_bridge *b, double x) {
  if (!b) return NULL;
  size_t n = segment_count(b);
  if (n == 0) return NULL;
  double end = 0.0;
  for (size_t i = 0; i + 1 < n; i++) {
    end += b->segment[i].length;
    if (x < end) return &b->segment[i]; /* at a boundary: the right one */
  }
  return &b->segment[n - 1];
}

double bd_bridge_mass(const bd_bridge *b) {
  if (!b) return 0.0;
  double total = 0.0;
  for (size_t i = 0; i < segment_count(b); i++)
    total += b->segment[i].mass * b->segment[i].length;
  return total;
}

int bd_bridge_is_simple_uniform(const bd_bridge *b) {
  if (!b || b->n_spans != 1 || b->n_segments < 1 ||
      b->n_segments > BD_MAX_SEGMENTS)
    return 0;
  if (b->support[0] != BD_SUPPORT_PINNED || b->support[1] != BD_SUPPORT_PINNED)
    return 0;
  for (size_t i = 1; i < b->n_segments; i++) {
    if (b->segment[i].EI != b->segment[0].EI ||
        b->segment[i].mass != b->segment[0].mass)
      return 0;
  }
  return 1;
}

/* A positive finite value, or an error naming path `where.name[i].field`. */
static bd_status check_positive(double v, const char *path, const char *unit,
                                bd_error *err) {
  if (isfinite(v) && v > 0.0) return BD_OK;
  return bd_error_set(err, BD_ERR_INPUT, path, "must be > 0 %s, got %g %s",
                      unit, v, unit);
}

static bd_status check_spans(const bd_bridge *b, const char *where,
                             bd_error *err) {
  char path[BD_ERROR_WHERE_MAX];
  if (b->n_spans < 1 || b->n_spans > BD_MAX_SPANS) {
    snprintf(path, sizeof path, "%s.spans", where);
    return bd_error_set(err, BD_ERR_INPUT, path,
                        "must hold 1 to %d spans, got %zu", BD_MAX_SPANS,
                        b->n_spans);
  }
  for (size_t i = 0; i < b->n_spans; i++) {
    snprintf(path, sizeof path, "%s.spans[%zu]", where, i);
    if (check_positive(b->span[i], path, "m", err) != BD_OK) return BD_ERR_INPUT;
    if (b->span[i] > BD_BRIDGE_MAX_SPAN)
      return bd_error_set(err, BD_ERR_INPUT, path, "must be <= %g m, got %g m",
                          BD_BRIDGE_MAX_SPAN, b->span[i]);
  }
  return BD_OK;
}

static bd_status check_supports(const bd_bridge *b, const char *where,
                                bd_error *err) {
  char path[BD_ERROR_WHERE_MAX];
  size_t n_w = 0, n_fixed = 0;
  for (size_t k = 0; k <= b->n_spans; k++) {
    bd_support_kind s = b->support[k];
    snprintf(path, sizeof path, "%s.supports[%zu]", where, k);
    if (s != BD_SUPPORT_PINNED && s != BD_SUPPORT_FIXED && s != BD_SUPPORT_FREE)
      return bd_error_set(err, BD_ERR_INPUT, path,
                          "unknown support kind %d (pinned, fixed or free)",
                          (int)s);
    if (s == BD_SUPPORT_FREE && k != 0 && k != b->n_spans)
      return bd_error_set(err, BD_ERR_INPUT, path,
                          "an interior support cannot be free (it would join "
                          "two spans into one; give the span as one length)");
    if (s != BD_SUPPORT_FREE) n_w++;
    if (s == BD_SUPPORT_FIXED) n_fixed++;
  }
  if (n_fixed == 0 && n_w < 2) {
    snprintf(path, sizeof path, "%s.supports", where);
    return bd_error_set(err, BD_ERR_INPUT, path,
                        "the supports form a mechanism (%zu support(s) "
                        "restrain deflection, none is fixed): need two "
                        "restrained supports or one fixed",
                        n_w);
  }
  return BD_OK;
}

static bd_status check_segments(const bd_bridge *b, const char *where,
                                bd_error *err) {
  char path[BD_ERROR_WHERE_MAX];
  if (b->n_segments < 1 || b->n_segments > BD_MAX_SEGMENTS) {
    snprintf(path, sizeof path, "%s.section", where);
    return bd_error_set(err, BD_ERR_INPUT, path,
                        "must hold 1 to %d segments, got %zu", BD_MAX_SEGMENTS,
                        b->n_segments);
  }
  double sum = 0.0;
  for (size_t i = 0; i < b->n_segments; i++) {
    const bd_segment *s = &b->segment[i];
    snprintf(path, sizeof path, "%s.section[%zu].length", where, i);
    if (check_positive(s->length, path, "m", err) != BD_OK) return BD_ERR_INPUT;
    snprintf(path, sizeof path, "%s.section[%zu].EI", where, i);
    if (check_positive(s->EI, path, "N m^2", err) != BD_OK) return BD_ERR_INPUT;
    snprintf(path, sizeof path, "%s.section[%zu].mass", where, i);
    if (check_positive(s->mass, path, "kg/m", err) != BD_OK) return BD_ERR_INPUT;
    sum += s->length;
  }
  double total = bd_bridge_length(b);
  if (fabs(sum - total) > BD_BRIDGE_LENGTH_RTOL * total) {
    snprintf(path, sizeof path, "%s.section", where);
    return bd_error_set(err, BD_ERR_INPUT, path,
                        "segment lengths sum to %.9g m, the spans to %.9g m "
                        "(must agree to %g relative)",
                        sum, total, BD_BRIDGE_LENGTH_RTOL);
  }
  return BD_OK;
}

/* The deck types of deck.h: what each needs beyond the beam. */
static bd_status check_deck(const bd_bridge *b, const char *where, bd_error *err) {
  char path[BD_ERROR_WHERE_MAX];
  if (b->type == BD_DECK_BEAM) return BD_OK;
  snprintf(path, sizeof path, "%s.type", where);
  if (b->type != BD_DECK_BEAM_TORSION && b->type != BD_DECK_PLATE)
    return bd_error_set(err, BD_ERR_INPUT, path, "unknown bridge type %d", (int)b->type);
  snprintf(path, sizeof path, "%s.width", where);
  if (check_positive(b->width, path, "m", err) != BD_OK) return BD_ERR_INPUT;
  if (b->type == BD_DECK_BEAM_TORSION) {
    for (size_t i = 0; i < b->n_segments; i++) {
      snprintf(path, sizeof path, "%s.section[%zu].GJ", where, i);
      if (check_positive(b->GJ[i], path, "N m^2", err) != BD_OK) return BD_ERR_INPUT;
      snprintf(path, sizeof path, "%s.section[%zu].polar_inertia", where, i);
      if (check_positive(b->polar_inertia[i], path, "kg m^2/m", err) != BD_OK)
        return BD_ERR_INPUT;
    }
    return BD_OK;
  }
  /* plate: the Levy solution needs one span simply supported on both end lines */
  snprintf(path, sizeof path, "%s.type", where);
  if (b->n_spans != 1 || b->support[0] != BD_SUPPORT_PINNED ||
      b->support[1] != BD_SUPPORT_PINNED)
    return bd_error_set(err, BD_ERR_INPUT, path,
                        "a plate deck must be one span pinned at both ends, got %zu "
                        "span(s) (use beam_torsion for continuous or clamped decks)",
                        b->n_spans);
  const bd_plate_props *p = &b->plate;
  const struct {
    const char *key;
    double v;
    const char *unit;
  } pos[] = {{"Dx", p->Dx, "N m"}, {"Dy", p->Dy, "N m"}, {"Dxy", p->Dxy, "N m"},
             {"mass_per_area", p->mass_per_area, "kg/m^2"}};
  for (size_t i = 0; i < sizeof pos / sizeof pos[0]; i++) {
    snprintf(path, sizeof path, "%s.plate.%s", where, pos[i].key);
    if (check_positive(pos[i].v, path, pos[i].unit, err) != BD_OK) return BD_ERR_INPUT;
  }
  snprintf(path, sizeof path, "%s.plate.D1", where);
  if (!(isfinite(p->D1) && p->D1 >= 0.0))
    return bd_error_set(err, BD_ERR_INPUT, path, "must be >= 0 N m, got %g N m", p->D1);
  /* positive definite strain energy: D1^2 < Dx Dy */
  if (p->D1 * p->D1 >= p->Dx * p->Dy)
    return bd_error_set(err, BD_ERR_INPUT, path,
                        "must be below sqrt(Dx Dy) = %g N m (positive strain energy), "
                        "got %g N m",
                        sqrt(p->Dx * p->Dy), p->D1);
  return BD_OK;
}

bd_status bd_bridge_check(const bd_bridge *b, const char *where, bd_error *err) {
  if (!where) where = "$";
  if (!b)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_bridge_check", "bridge is NULL");
  bd_status st = check_spans(b, where, err);
  if (st == BD_OK) st = check_supports(b, where, err);
  if (st == BD_OK) st = check_segments(b, where, err);
  if (st != BD_OK) return st;
  if (!(isfinite(b->damping_ratio) && b->damping_ratio >= 0.0 &&
        b->damping_ratio < 1.0)) {
    char path[BD_ERROR_WHERE_MAX];
    snprintf(path, sizeof path, "%s.damping_ratio", where);
    return bd_error_set(err, BD_ERR_INPUT, path,
                        "must be in [0, 1), got %g", b->damping_ratio);
  }
  return check_deck(b, where, err);
}
