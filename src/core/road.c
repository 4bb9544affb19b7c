/* road.c - the road surface: ISO 8608 random profile, measured profile,
 * tyre-patch moving average and discrete features (see bridgedyn/road.h).
 *
 * Method.  The smooth part (random + measured) is tabulated once on a
 * uniform grid x_j = x_min + j dx and smoothed there; lookups interpolate
 * linearly.  Discrete features are evaluated in closed form at lookup, so a
 * 7.6 mm ramp or a 2 in board keeps its exact shape whatever dx is.
 *
 * The random profile is the random-phase harmonic superposition
 *   r(x) = sum_k A_k cos(2 pi n_k x + theta_k),  A_k = sqrt(2 G_d(n_k) dn)
 * Ref: [GonzalezSchmidt2017] section 4.3.2.1; [ISO8608] for G_d and classes.
 * Its cost is n_samples * N harmonic evaluations (e.g. 3000 samples x 2000
 * harmonics = 6e6 per profile).  Each harmonic is advanced along the grid by
 * a rotating phasor z <- z e^{i 2 pi n_k dx} (one complex multiply per sample
 * instead of a cos), restarted from an exact cos/sin every BD_ROAD_RESTART
 * samples so that the rounding drift of |z| and arg z stays ~1e-13.  Eight
 * harmonics advance together so that the multiplies are independent.
 * Measured (2-core dev machine, -O2): 9 ms for the default 150 m road,
 * 130 ms for 2000 m (4e4 samples x 2000 harmonics), ~1.6 ns per term.
 *
 * Tyre patch: the centred moving average is the exact integral of the
 * table's linear interpolant over the window (cumulative trapezoid
 * antiderivative, quadratic inside a cell), so the window need not be a
 * whole number of samples (0.24 m at dx = 0.05 m).
 *
 * Default band 0.01..4 cycle/m (wavelengths 100 m .. 0.25 m): it contains the
 * ISO 8608 classification band 0.011..2.83 cycle/m; 100 m equals the default
 * approach (longer waves are a quasi-static tilt of the whole run); above
 * 4 cycle/m the 0.24 m tyre patch (first zero at 4.17 cycle/m) leaves little,
 * and 4 cycle/m still excites a 12 Hz axle hop at speeds down to 3 m/s.
 * The default dx = 0.05 m gives >= 5 samples per shortest wave.
 *
 * Classes: the class value is the geometric mean G_d(n0) = 16e-6 * 4^k m^3,
 * the class limits the geometric means of adjacent class values (rules/codes
 * "Test vectors": A < 32, B 32-128, ... in 1e-6 m^3), not the upper limits
 * or arithmetic midpoints some public generators use.
 */
#include "bridgedyn/road.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>
#include <gsl/gsl_rng.h>

#include "bridgedyn/constants.h"

#define BD_ROAD_RESTART 1024 /* samples between exact phasor restarts */
#define BD_ROAD_GROUP 8      /* harmonics advanced together */

struct bd_road {
  double x_min;            /* [m] */
  double dx;               /* [m] */
  size_t n;                /* table size */
  double *r;               /* [m] tabulated smooth part */
  double *slope;           /* [-] its slope per cell, (r[j+1] - r[j]) / dx (n - 1):
                              tabulated once, as the solvers ask for it at every
                              axle and step (a division each) */
  double u_last;            /* (double)(n - 1), the last point in cells; -1 when
                              n < 2 (no cell): kept for locate, which runs at
                              every axle and step */
  size_t n_features;
  bd_road_feature *features; /* copies */
  size_t n_kinks;
  double *kinks;             /* the features' slope kinks [m], ascending (bd_road_kinks):
                                sorted once here, as a rigid tyre's step asks for the
                                next one at every step */
};

/* ---- ISO 8608 helpers ---------------------------------------------------- */

double bd_road_psd_class_value(char cls) {
  int k;
  if (cls >= 'A' && cls <= 'H') k = cls - 'A';
  else if (cls >= 'a' && cls <= 'h') k = cls - 'a';
  else return 0.0;
  /* 16e-6 * 4^k exactly: powers of two are exact in binary. */
  return 16e-6 * ldexp(1.0, 2 * k);
}

char bd_road_psd_classify(double gd_n0) {
  if (!(gd_n0 > 0.0) || !isfinite(gd_n0)) return '\0';
  /* upper limit of class k is 32e-6 * 4^k */
  for (int k = 0; k < 7; k++)
    if (gd_n0 < 32e-6 * ldexp(1.0, 2 * k)) return (char)('A' + k);
  return 'H';
}

double bd_road_psd(double gd_n0, double w, double n) {
  return gd_n0 * pow(n / BD_ROAD_N0, -w);
}

double bd_road_psd_band_variance(double gd_n0, double w, double n_min, double n_max) {
  const double n0 = BD_ROAD_N0;
  if (fabs(w - 1.0) < 1e-12) return gd_n0 * n0 * log(n_max / n_min);
  /* integral of n^-w = n^(1-w) / (1-w) */
  return gd_n0 * pow(n0, w) * (pow(n_max, 1.0 - w) - pow(n_min, 1.0 - w)) / (1.0 - w);
}

unsigned long bd_road_rng_seed(uint64_t seed, size_t index) {
  /* splitmix64 finaliser (Steele, Lea, Flood 2014): a bijection that spreads
   * neighbouring (seed, index) pairs over the whole 64-bit range. */
  uint64_t z = seed + UINT64_C(0x9E3779B97F4A7C15) * ((uint64_t)index + 1u);
  z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
  z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
  z ^= z >> 31;
  return (unsigned long)((z >> 32) ^ (z & UINT64_C(0xFFFFFFFF)));
}

/* ---- features ------------------------------------------------------------ */

bd_road_feature bd_road_feature_bump(double start, double height, double length) {
  bd_road_feature f = {BD_ROAD_BUMP, start, height, length};
  return f;
}

bd_road_feature bd_road_feature_ramp45(double x_top, double g) {
  bd_road_feature f = {BD_ROAD_RAMP, x_top, g, fabs(g)};
  return f;
}

bd_road_feature bd_road_feature_plank(double start) {
  bd_road_feature f = {BD_ROAD_PLANK, start, 1.0 * BD_INCH, 2.0 * BD_INCH};
  return f;
}

bd_road_feature bd_road_feature_plank_hub(double start, double wheel_radius) {
  const double h = 1.0 * BD_INCH, w = 2.0 * BD_INCH;
  /* horizontal distance from the wheel centre to the board's corner when the
   * tyre first touches it: R^2 = d^2 + (R - h)^2 */
  const double d = sqrt(GSL_MAX(0.0, 2.0 * wheel_radius * h - h * h));
  bd_road_feature f = {BD_ROAD_BUMP, start - d, h, w + 2.0 * d};
  return f;
}

bd_road_feature bd_road_feature_gap(double start, double depth, double width) {
  bd_road_feature f = {BD_ROAD_GAP, start, depth, width};
  return f;
}

double bd_road_feature_elevation(const bd_road_feature *f, double x) {
  const double u = x - f->position;
  switch (f->kind) {
  case BD_ROAD_BUMP:
    return (u >= 0.0 && u <= f->length) ? f->height * sin(M_PI * u / f->length) : 0.0;
  case BD_ROAD_RAMP:
    if (u >= 0.0) return f->height;
    if (u <= -f->length) return 0.0;
    return f->height * (1.0 + u / f->length);
  case BD_ROAD_PLANK:
    return (u >= 0.0 && u < f->length) ? f->height : 0.0;
  case BD_ROAD_GAP:
    return (u >= 0.0 && u < f->length) ? -f->height : 0.0;
  }
  return 0.0;
}

/* The slope on a bump at u = x - position in [0, length], and on a ramp's
 * run: one formula each for the two-sided and the one-sided slope. */
static double bump_slope(const bd_road_feature *f, double u) {
  return f->height * M_PI / f->length * cos(M_PI * u / f->length);
}
static double ramp_slope(const bd_road_feature *f) { return f->height / f->length; }

double bd_road_feature_slope(const bd_road_feature *f, double x) {
  const double u = x - f->position;
  switch (f->kind) {
  case BD_ROAD_BUMP:
    return (u >= 0.0 && u <= f->length) ? bump_slope(f, u) : 0.0;
  case BD_ROAD_RAMP:
    return (u < 0.0 && u > -f->length) ? ramp_slope(f) : 0.0;
  case BD_ROAD_PLANK:
  case BD_ROAD_GAP:
    return 0.0; /* rectangles: steps at the edges, flat elsewhere */
  }
  return 0.0;
}

/* The one-sided slope of feature f just ahead of x in direction dir: the
 * closed form of bd_road_feature_slope on the half-open piece that starts at
 * x in that direction. */
static double feature_slope_ahead(const bd_road_feature *f, double x, int dir) {
  const double u = x - f->position;
  switch (f->kind) {
  case BD_ROAD_BUMP:
    if (dir > 0 ? (u >= 0.0 && u < f->length) : (u > 0.0 && u <= f->length))
      return bump_slope(f, u);
    return 0.0;
  case BD_ROAD_RAMP:
    if (dir > 0 ? (u >= -f->length && u < 0.0) : (u > -f->length && u <= 0.0))
      return ramp_slope(f);
    return 0.0;
  case BD_ROAD_PLANK:
  case BD_ROAD_GAP:
    return 0.0;
  }
  return 0.0;
}

/* ---- validation ------------------------------------------------------------ */

static bd_status check_nonneg(double v, const char *where, bd_error *err) {
  if (!isfinite(v) || v < 0.0)
    return bd_error_set(err, BD_ERR_INPUT, where, "must be >= 0 m, got %g m", v);
  return BD_OK;
}

static bd_status check_features(const bd_road_params *p, bd_error *err) {
  if (p->n_features > 0 && !p->features)
    return bd_error_set(err, BD_ERR_INPUT, "road.features",
                        "%zu features announced but the array is NULL", p->n_features);
  for (size_t i = 0; i < p->n_features; i++) {
    const bd_road_feature *f = &p->features[i];
    char where[64];
    if (f->kind < BD_ROAD_BUMP || f->kind > BD_ROAD_GAP) {
      snprintf(where, sizeof where, "road.features[%zu].kind", i);
      return bd_error_set(err, BD_ERR_INPUT, where, "unknown feature kind %d", (int)f->kind);
    }
    snprintf(where, sizeof where, "road.features[%zu].length", i);
    if (!isfinite(f->length) || !(f->length > 0.0))
      return bd_error_set(err, BD_ERR_INPUT, where, "must be > 0 m, got %g m", f->length);
    snprintf(where, sizeof where, "road.features[%zu].height", i);
    if (!isfinite(f->height))
      return bd_error_set(err, BD_ERR_INPUT, where, "must be finite, got %g m", f->height);
    if ((f->kind == BD_ROAD_PLANK || f->kind == BD_ROAD_GAP) && !(f->height > 0.0))
      return bd_error_set(err, BD_ERR_INPUT, where,
                          "plank height / gap depth must be > 0 m, got %g m", f->height);
    snprintf(where, sizeof where, "road.features[%zu].position", i);
    if (!isfinite(f->position))
      return bd_error_set(err, BD_ERR_INPUT, where, "must be finite, got %g m", f->position);
  }
  return BD_OK;
}

static bd_status check_random(const bd_road_params *p, bd_error *err) {
  if (!isfinite(p->waviness) || p->waviness <= 0.0)
    return bd_error_set(err, BD_ERR_INPUT, "road.waviness", "must be > 0, got %g", p->waviness);
  if (!isfinite(p->n_min) || p->n_min <= 0.0)
    return bd_error_set(err, BD_ERR_INPUT, "road.n_min", "must be > 0 cycle/m, got %g cycle/m",
                        p->n_min);
  if (!isfinite(p->n_max) || p->n_max <= p->n_min)
    return bd_error_set(err, BD_ERR_INPUT, "road.n_max",
                        "must be > n_min = %g cycle/m, got %g cycle/m", p->n_min, p->n_max);
  if (p->n_max > 0.25 / p->dx)
    return bd_error_set(err, BD_ERR_INPUT, "road.n_max",
                        "must be <= 1/(4 dx) = %g cycle/m (4 samples per wave), got %g cycle/m",
                        0.25 / p->dx, p->n_max);
  if (p->n_harmonics == 0)
    return bd_error_set(err, BD_ERR_INPUT, "road.n_harmonics", "must be >= 1, got 0");
  return BD_OK;
}

static bd_status check_measured(const bd_road_params *p, bd_error *err) {
  if (p->n_measured == 0) return BD_OK;
  if (!p->measured_x || !p->measured_r)
    return bd_error_set(err, BD_ERR_INPUT, "road.measured",
                        "%zu points announced but x or r is NULL", p->n_measured);
  for (size_t i = 0; i < p->n_measured; i++) {
    char where[64];
    snprintf(where, sizeof where, "road.measured[%zu]", i);
    if (!isfinite(p->measured_x[i]) || !isfinite(p->measured_r[i]))
      return bd_error_set(err, BD_ERR_INPUT, where, "x and r must be finite, got %g m, %g m",
                          p->measured_x[i], p->measured_r[i]);
    if (i > 0 && !(p->measured_x[i] > p->measured_x[i - 1]))
      return bd_error_set(err, BD_ERR_INPUT, where,
                          "x must be strictly increasing, got %g m after %g m",
                          p->measured_x[i], p->measured_x[i - 1]);
  }
  return BD_OK;
}

/* G_d(n0) [m^3] selected by the parameters (0: no random profile). */
static bd_status random_level(const bd_road_params *p, double *gd, bd_error *err) {
  *gd = 0.0;
  if (p->iso_class != '\0') {
    *gd = bd_road_psd_class_value(p->iso_class);
    if (*gd == 0.0)
      return bd_error_set(err, BD_ERR_INPUT, "road.iso_class",
                          "must be one of A..H, got '%c'", p->iso_class);
    return BD_OK;
  }
  if (!isfinite(p->gd_n0) || p->gd_n0 < 0.0)
    return bd_error_set(err, BD_ERR_INPUT, "road.gd_n0", "must be >= 0 m^3, got %g m^3",
                        p->gd_n0);
  *gd = p->gd_n0;
  return BD_OK;
}

static bd_status check_params(const bd_road_params *p, double *gd, bd_error *err) {
  bd_status s;
  if ((s = check_nonneg(p->approach_length, "road.approach_length", err))) return s;
  if ((s = check_nonneg(p->bridge_length, "road.bridge_length", err))) return s;
  if ((s = check_nonneg(p->exit_length, "road.exit_length", err))) return s;
  if ((s = check_nonneg(p->tyre_patch, "road.tyre_patch", err))) return s;
  if (!isfinite(p->dx) || p->dx <= 0.0)
    return bd_error_set(err, BD_ERR_INPUT, "road.dx", "must be > 0 m, got %g m", p->dx);
  if (p->tyre_patch > 0.0 && p->dx > 0.25 * p->tyre_patch)
    return bd_error_set(err, BD_ERR_INPUT, "road.dx",
                        "must be <= tyre_patch/4 = %g m, got %g m", 0.25 * p->tyre_patch, p->dx);
  const double span = p->approach_length + p->bridge_length + p->exit_length;
  if (!(span > 0.0) || span / p->dx > 1e8)
    return bd_error_set(err, BD_ERR_INPUT, "road.dx",
                        "road of %g m at dx = %g m needs %g samples (allowed 1 .. 1e8)", span,
                        p->dx, span / p->dx);
  if ((s = random_level(p, gd, err))) return s;
  if (*gd > 0.0 && (s = check_random(p, err))) return s;
  if ((s = check_measured(p, err))) return s;
  return check_features(p, err);
}

/* ---- the tabulated part ---------------------------------------------------- */

/* Add harmonics [k0, k0 + m) (m <= BD_ROAD_GROUP) to the table. */
static void add_harmonic_group(bd_road *road, const double *amp, const double *freq,
                               const double *theta, size_t m) {
  double zr[BD_ROAD_GROUP], zi[BD_ROAD_GROUP], cr[BD_ROAD_GROUP], ci[BD_ROAD_GROUP];
  for (size_t k = 0; k < m; k++) {
    const double w = 2.0 * M_PI * freq[k] * road->dx;
    cr[k] = cos(w);
    ci[k] = sin(w);
  }
  for (size_t j0 = 0; j0 < road->n; j0 += BD_ROAD_RESTART) {
    const size_t j1 = GSL_MIN(road->n, j0 + BD_ROAD_RESTART);
    const double x0 = road->x_min + (double)j0 * road->dx;
    for (size_t k = 0; k < m; k++) {
      const double ph = 2.0 * M_PI * freq[k] * x0 + theta[k];
      zr[k] = amp[k] * cos(ph);
      zi[k] = amp[k] * sin(ph);
    }
    for (size_t j = j0; j < j1; j++) {
      double s = 0.0;
      for (size_t k = 0; k < m; k++) {
        s += zr[k];
        const double t = zr[k] * cr[k] - zi[k] * ci[k];
        zi[k] = zr[k] * ci[k] + zi[k] * cr[k];
        zr[k] = t;
      }
      road->r[j] += s;
    }
  }
}

static bd_status add_random(bd_road *road, const bd_road_params *p, double gd, size_t index,
                            bd_error *err) {
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  if (!rng) return bd_error_set(err, BD_ERR_NOMEM, "bd_road_build", "cannot allocate the RNG");
  gsl_rng_set(rng, bd_road_rng_seed(p->seed, index));
  const double dn = (p->n_max - p->n_min) / (double)p->n_harmonics;
  double amp[BD_ROAD_GROUP], freq[BD_ROAD_GROUP], theta[BD_ROAD_GROUP];
  for (size_t k0 = 0; k0 < p->n_harmonics; k0 += BD_ROAD_GROUP) {
    const size_t m = GSL_MIN((size_t)BD_ROAD_GROUP, p->n_harmonics - k0);
    for (size_t k = 0; k < m; k++) {
      freq[k] = p->n_min + ((double)(k0 + k) + 0.5) * dn;
      amp[k] = sqrt(2.0 * bd_road_psd(gd, p->waviness, freq[k]) * dn);
      theta[k] = 2.0 * M_PI * gsl_rng_uniform(rng); /* drawn in order k */
    }
    add_harmonic_group(road, amp, freq, theta, m);
  }
  gsl_rng_free(rng);
  return BD_OK;
}

/* Linear interpolation of the measured profile, held at its end values. */
static void add_measured(bd_road *road, const bd_road_params *p) {
  const double *xm = p->measured_x, *rm = p->measured_r;
  const size_t nm = p->n_measured;
  size_t i = 0;
  for (size_t j = 0; j < road->n; j++) {
    const double x = road->x_min + (double)j * road->dx;
    if (x <= xm[0] || nm == 1) {
      road->r[j] += rm[0];
      continue;
    }
    if (x >= xm[nm - 1]) {
      road->r[j] += rm[nm - 1];
      continue;
    }
    while (xm[i + 1] < x) i++; /* grid is increasing: the cursor only advances */
    const double t = (x - xm[i]) / (xm[i + 1] - xm[i]);
    road->r[j] += rm[i] + t * (rm[i + 1] - rm[i]);
  }
}

/* Antiderivative at x of the linear interpolant of r (C(x_0) = 0), with the
 * profile held at its end values outside the grid.  cum[j] = C(x_j). */
static double cum_at(const double *r, const double *cum, size_t n, double dx, double u) {
  /* u = (x - x_0) / dx, in samples */
  if (u <= 0.0) return r[0] * u * dx;
  const double last = (double)(n - 1);
  if (u >= last) return cum[n - 1] + r[n - 1] * (u - last) * dx;
  size_t j = (size_t)u;
  if (j >= n - 1) j = n - 2;
  const double t = u - (double)j;
  return cum[j] + dx * t * (r[j] + 0.5 * t * (r[j + 1] - r[j]));
}

bd_status bd_road_moving_average(const double *r, size_t n, double dx, double patch,
                                 double *out, bd_error *err) {
  if (!r || !out || n == 0)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_road_moving_average", "empty or NULL profile");
  if (!(dx > 0.0) || !(patch >= 0.0) || !isfinite(patch))
    return bd_error_set(err, BD_ERR_INPUT, "bd_road_moving_average",
                        "need dx > 0 m and patch >= 0 m, got dx = %g m, patch = %g m", dx,
                        patch);
  if (patch == 0.0 || n == 1) {
    memmove(out, r, n * sizeof *out);
    return BD_OK;
  }
  double *cum = malloc(n * sizeof *cum);
  if (!cum)
    return bd_error_set(err, BD_ERR_NOMEM, "bd_road_moving_average", "cannot allocate %zu doubles",
                        n);
  cum[0] = 0.0;
  for (size_t j = 1; j < n; j++) cum[j] = cum[j - 1] + 0.5 * dx * (r[j - 1] + r[j]);
  const double h = 0.5 * patch / dx; /* half window in samples */
  for (size_t j = 0; j < n; j++) {
    const double u = (double)j;
    out[j] = (cum_at(r, cum, n, dx, u + h) - cum_at(r, cum, n, dx, u - h)) / patch;
  }
  free(cum);
  return BD_OK;
}

static bd_status apply_filter(bd_road *road, double patch, bd_error *err) {
  if (patch == 0.0) return BD_OK;
  double *out = malloc(road->n * sizeof *out);
  if (!out)
    return bd_error_set(err, BD_ERR_NOMEM, "bd_road_build", "cannot allocate %zu doubles",
                        road->n);
  bd_status s = bd_road_moving_average(road->r, road->n, road->dx, patch, out, err);
  if (s == BD_OK) {
    free(road->r);
    road->r = out;
  } else {
    free(out);
  }
  return s;
}

/* ---- build / free / lookup -------------------------------------------------- */

bd_road_params bd_road_params_default(void) {
  bd_road_params p;
  memset(&p, 0, sizeof p);
  p.approach_length = 100.0;
  p.bridge_length = 0.0;
  p.exit_length = 20.0;
  p.dx = 0.05;
  p.iso_class = '\0';
  p.gd_n0 = 0.0;
  p.waviness = 2.0;
  p.n_min = 0.01;
  p.n_max = 4.0;
  p.n_harmonics = 2000;
  p.seed = 1;
  p.tyre_patch = 0.24;
  return p;
}

static bd_status alloc_road(const bd_road_params *p, bd_road **out, bd_error *err) {
  bd_road *road = calloc(1, sizeof *road);
  if (!road) return bd_error_set(err, BD_ERR_NOMEM, "bd_road_build", "cannot allocate the road");
  road->x_min = -p->approach_length;
  road->dx = p->dx;
  const double span = p->approach_length + p->bridge_length + p->exit_length;
  road->n = (size_t)ceil(span / p->dx - 1e-9) + 1; /* x_max >= x_min + span */
  road->u_last = road->n >= 2 ? (double)(road->n - 1) : -1.0;
  road->r = calloc(road->n, sizeof *road->r);
  road->n_features = p->n_features;
  if (p->n_features > 0) road->features = malloc(p->n_features * sizeof *road->features);
  if (!road->r || (p->n_features > 0 && !road->features)) {
    bd_road_free(road);
    return bd_error_set(err, BD_ERR_NOMEM, "bd_road_build", "cannot allocate a %zu-point table",
                        (size_t)(span / p->dx) + 1);
  }
  if (p->n_features > 0)
    memcpy(road->features, p->features, p->n_features * sizeof *road->features);
  *out = road;
  return BD_OK;
}

static double cell_slope_of(const double *r, size_t j, double dx) {
  return (r[j + 1] - r[j]) / dx;
}

static bd_status tabulate_slope(bd_road *road, bd_error *err) {
  road->slope = malloc(road->n * sizeof *road->slope);
  if (!road->slope)
    return bd_error_set(err, BD_ERR_NOMEM, "bd_road_build", "cannot allocate a %zu-point table",
                        road->n);
  for (size_t j = 0; j + 1 < road->n; j++) road->slope[j] = cell_slope_of(road->r, j, road->dx);
  road->slope[road->n - 1] = 0.0; /* no cell starts at the last point */
  return BD_OK;
}

static int cmp_double(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The features' slope kinks, sorted, equal positions merged. */
static bd_status list_kinks(bd_road *road, bd_error *err) {
  size_t n = 0;
  for (size_t i = 0; i < road->n_features; i++)
    n += road->features[i].kind == BD_ROAD_BUMP || road->features[i].kind == BD_ROAD_RAMP ? 2 : 0;
  if (n == 0) return BD_OK;
  road->kinks = malloc(n * sizeof *road->kinks);
  if (!road->kinks)
    return bd_error_set(err, BD_ERR_NOMEM, "bd_road_build", "cannot allocate %zu kinks", n);
  n = 0;
  for (size_t i = 0; i < road->n_features; i++) {
    const bd_road_feature *f = &road->features[i];
    if (f->kind == BD_ROAD_BUMP) {
      road->kinks[n++] = f->position;
      road->kinks[n++] = f->position + f->length;
    } else if (f->kind == BD_ROAD_RAMP) {
      road->kinks[n++] = f->position - f->length;
      road->kinks[n++] = f->position;
    }
  }
  qsort(road->kinks, n, sizeof *road->kinks, cmp_double);
  size_t m = 1;
  for (size_t i = 1; i < n; i++)
    if (road->kinks[i] != road->kinks[m - 1]) road->kinks[m++] = road->kinks[i];
  road->n_kinks = m;
  return BD_OK;
}

bd_status bd_road_build(const bd_road_params *p, size_t profile_index, bd_road **out,
                        bd_error *err) {
  if (!p || !out)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_road_build", "NULL parameters or output");
  *out = NULL;
  double gd = 0.0;
  bd_status s = check_params(p, &gd, err);
  if (s) return s;
  bd_road *road = NULL;
  if ((s = alloc_road(p, &road, err))) return s;
  if (gd > 0.0) s = add_random(road, p, gd, profile_index, err);
  if (s == BD_OK && p->n_measured > 0) add_measured(road, p);
  if (s == BD_OK) s = apply_filter(road, p->tyre_patch, err);
  if (s == BD_OK) s = tabulate_slope(road, err);
  if (s == BD_OK) s = list_kinks(road, err);
  if (s) {
    bd_road_free(road);
    return s;
  }
  *out = road;
  return BD_OK;
}

void bd_road_free(bd_road *road) {
  if (!road) return;
  free(road->slope);
  free(road->r);
  free(road->features);
  free(road->kinks);
  free(road);
}

double bd_road_x_min(const bd_road *road) { return road ? road->x_min : 0.0; }

double bd_road_x_max(const bd_road *road) {
  return road ? road->x_min + (double)(road->n - 1) * road->dx : 0.0;
}

const double *bd_road_table(const bd_road *road, size_t *n) {
  if (n) *n = road ? road->n : 0;
  return road ? road->r : NULL;
}

/* Cell index j and fraction t in [0, 1] of x; 0 when x is outside.  The
 * conversions go through int64_t: u is in [0, n - 1] here, where they give
 * the values of size_t's, in one instruction each instead of the branches an
 * unsigned conversion takes (this runs at every axle and step). */
static int locate(const bd_road *road, double x, size_t *j, double *t) {
  const double u = (x - road->x_min) / road->dx;
  if (!(u >= 0.0) || u > road->u_last) return 0;
  size_t i = (size_t)(int64_t)u;
  if (i >= road->n - 1) i = road->n - 2; /* x == x_max: last cell, t = 1 */
  *j = i;
  *t = u - (double)(int64_t)i;
  return 1;
}

/* The table's interpolated elevation and slope in cell j at fraction t. */
static double cell_elevation(const bd_road *road, size_t j, double t) {
  return road->r[j] + t * (road->r[j + 1] - road->r[j]);
}
static double cell_slope(const bd_road *road, size_t j) { return road->slope[j]; }

double bd_road_elevation(const bd_road *road, double x) {
  size_t j;
  double t;
  if (!road || !locate(road, x, &j, &t)) return 0.0;
  double r = cell_elevation(road, j, t);
  for (size_t i = 0; i < road->n_features; i++)
    r += bd_road_feature_elevation(&road->features[i], x);
  return r;
}

double bd_road_slope(const bd_road *road, double x) {
  size_t j;
  double t;
  if (!road || !locate(road, x, &j, &t)) return 0.0;
  double s = cell_slope(road, j);
  for (size_t i = 0; i < road->n_features; i++)
    s += bd_road_feature_slope(&road->features[i], x);
  return s;
}

/* The features' elevation and slope at x added to *r and *s.  Not inlined:
 * bd_road_eval without features (the common road) then needs no saved
 * registers or stack frame. */
static __attribute__((noinline)) void add_features(const bd_road *road, double x, double *r,
                                                   double *s) {
  double re = *r, sl = *s;
  for (size_t i = 0; i < road->n_features; i++) {
    re += bd_road_feature_elevation(&road->features[i], x);
    sl += bd_road_feature_slope(&road->features[i], x);
  }
  *r = re;
  *s = sl;
}

void bd_road_eval(const bd_road *road, double x, double *elevation, double *slope) {
  size_t j;
  double t;
  if (!road || !locate(road, x, &j, &t)) {
    *elevation = *slope = 0.0;
    return;
  }
  double r = cell_elevation(road, j, t), s = cell_slope(road, j);
  if (road->n_features) add_features(road, x, &r, &s);
  *elevation = r;
  *slope = s;
}

const double *bd_road_kinks(const bd_road *road, size_t *n) {
  if (n) *n = road ? road->n_kinks : 0;
  return road && road->n_kinks ? road->kinks : NULL;
}

int bd_road_next_kink(const bd_road *road, double x, int dir, double *xk) {
  if (!road || road->n_kinks == 0 || dir == 0) return 0;
  /* lo: the first kink > x (dir > 0), or one past the last kink < x */
  size_t lo = 0, hi = road->n_kinks;
  while (lo < hi) {
    const size_t mid = lo + (hi - lo) / 2;
    if (dir > 0 ? road->kinks[mid] <= x : road->kinks[mid] < x) lo = mid + 1;
    else hi = mid;
  }
  if (dir > 0) {
    if (lo == road->n_kinks) return 0;
    *xk = road->kinks[lo];
  } else {
    if (lo == 0) return 0;
    *xk = road->kinks[lo - 1];
  }
  return 1;
}

double bd_road_slope_ahead(const bd_road *road, double x, int dir) {
  size_t j;
  double t;
  if (!road || !locate(road, x, &j, &t)) return 0.0;
  if (dir < 0 && t == 0.0 && j > 0) j--; /* on a node, travelling -x: the cell before it */
  double s = cell_slope(road, j);
  for (size_t i = 0; i < road->n_features; i++)
    s += feature_slope_ahead(&road->features[i], x, dir);
  return s;
}
