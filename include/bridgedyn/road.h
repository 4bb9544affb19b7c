/* bridgedyn/road.h - the road surface under the wheels.
 *
 * A bd_road is the vertical profile r(x) [m] (positive UP, i.e. a bump raises
 * the wheel) along the travel coordinate x [m], with x = 0 at the bridge's left
 * end support (the approach is x < 0).  It is the sum of
 *   - an optional random ISO 8608 profile (random-phase harmonic
 *     superposition, seeded explicitly from (seed, profile_index)),
 *   - an optional measured profile (x[], r[] given by the caller, linearly
 *     interpolated),
 * both tabulated at spacing dx and then smoothed by a moving-average
 * tyre-patch filter (0 = off), plus
 *   - discrete features (half-sine bump or dip, ramp/step, plank obstruction,
 *     expansion-joint gap), any number, evaluated in closed form and NOT
 *     filtered: they describe the path the wheel follows ([HumarKashif1993] eq. 9: the
 *     wheel follows h sin(pi v t / H); [GuptaTraillNash1980]: the tyre rides the ramp;
 *     [HRB1959]: the hub path over the board).
 *
 * The table covers x_min = -approach_length to x_max >= bridge_length +
 * exit_length.  Outside [x_min, x_max] the whole road (features included) is
 * 0 with slope 0: callers start and end every contact point inside it.
 *
 * Evaluation in the time loop is O(1) in the table size (index arithmetic and
 * linear interpolation, plus O(n_features) closed forms), allocates nothing,
 * and is read-only, so one bd_road may be shared by threads.
 * Ownership: bd_road_build allocates *out and copies everything it needs from
 * the parameters (feature and measured arrays stay the caller's); free with
 * bd_road_free (NULL-safe).
 *
 * Random profile (Ref: [ISO8608]; [GonzalezSchmidt2017] section 4.3.2.1):
 *   G_d(n) = G_d(n0) (n / n0)^-w,  n0 = 0.1 cycle/m   (one-sided, [m^3])
 *   r(x)   = sum_k sqrt(2 G_d(n_k) dn) cos(2 pi n_k x + theta_k),
 *   n_k = n_min + (k + 1/2) dn, dn = (n_max - n_min) / N, k = 0..N-1,
 *   theta_k = 2 pi u_k, u_k the k-th gsl_rng_uniform draw of a gsl_rng_mt19937
 *   seeded with bd_road_rng_seed(seed, profile_index) (see there).
 * So profile k is the same whatever order or thread builds it.
 */
#ifndef BRIDGEDYN_ROAD_H
#define BRIDGEDYN_ROAD_H

#include <stddef.h>
#include <stdint.h>

#include "bridgedyn/error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct bd_road bd_road;

/* ISO 8608 reference spatial frequency n0 [cycle/m]. */
#define BD_ROAD_N0 0.1

/* ---- discrete features ------------------------------------------------ */

typedef enum {
  /* Half-sine bump (height > 0) or dip (height < 0), Ref: [HumarKashif1993]
   * eq. (9) and Fig. 5:  r = height sin(pi (x - position) / length)
   * for 0 <= x - position <= length, else 0. */
  BD_ROAD_BUMP = 0,
  /* Ramp / step, Ref: [GuptaTraillNash1980]: r = 0 for
   * x <= position - length, rising linearly to `height` at x = position, and
   * staying at `height` for x >= position (the step persists, e.g. along the
   * deck).  45 degrees: length = |height|.  A deck standing proud at both ends
   * is two ramps: +g ending at x = 0 and -g starting at the bridge end. */
  BD_ROAD_RAMP = 1,
  /* Plank obstruction, Ref: [HRB1959] ("1-by-2-inch board"):
   * rectangle r = height for position <= x < position + length.  The board is
   * taken laid flat: 1 in (0.0254 m) high, 2 in (0.0508 m) long in the
   * direction of travel (bd_road_feature_plank). */
  BD_ROAD_PLANK = 2,
  /* Expansion-joint gap: rectangular dip r = -height (height = depth > 0)
   * for position <= x < position + length.  Give the depth the wheel path
   * actually drops (a tyre bridges most of a narrow gap). */
  BD_ROAD_GAP = 3
} bd_road_feature_kind;

typedef struct {
  bd_road_feature_kind kind;
  double position; /* [m] start (bump, plank, gap) or top end (ramp) */
  double height;   /* [m] signed for bump/ramp; > 0 for plank and gap depth */
  double length;   /* [m] > 0: bump length H, ramp run, plank/gap width */
} bd_road_feature;

bd_road_feature bd_road_feature_bump(double start, double height, double length);
/* 45-degree ramp of height g [m] whose top is at x_top [m] (run = |g|). */
bd_road_feature bd_road_feature_ramp45(double x_top, double g);
/* Nominal 1 x 2 in board laid flat (0.0254 m high, 0.0508 m long) at start. */
bd_road_feature bd_road_feature_plank(double start);
/* The idealised hub path of [HRB1959] over that board: a half-sine bump
 * (BD_ROAD_BUMP) of height 1 in spanning the board plus the run-in and
 * run-out of a rigid wheel of radius wheel_radius [m] > 1 in, each
 * d = sqrt(2 R h - h^2); it starts at start - d, length 2 in + 2 d.
 * Ref: [HRB1959] Fig. 9 ("the sinusoidal bump represents an idealized path of
 * the hub of the wheel in passing slowly over a 1-by-2-inch board"). */
bd_road_feature bd_road_feature_plank_hub(double start, double wheel_radius);
bd_road_feature bd_road_feature_gap(double start, double depth, double width);

/* Closed-form value and slope of one feature at x (no table). */
double bd_road_feature_elevation(const bd_road_feature *f, double x);
double bd_road_feature_slope(const bd_road_feature *f, double x);

/* ---- parameters -------------------------------------------------------- */

typedef struct {
  /* extent */
  double approach_length; /* [m] approach before the bridge (default 100) */
  double bridge_length;   /* [m] bridge length (default 0: set it) */
  double exit_length;     /* [m] road after the bridge (default 20); make it
                             >= the vehicle length */
  double dx;              /* [m] table spacing (default 0.05 <= patch / 4) */

  /* random ISO 8608 profile: iso_class 'A'..'H' selects G_d(n0); '\0' uses
   * gd_n0.  iso_class '\0' and gd_n0 = 0 (the default): no random profile. */
  char iso_class;
  double gd_n0;       /* [m^3] G_d(n0) when iso_class == '\0' (default 0) */
  double waviness;    /* w [-] (default 2, the ISO 8608 value) */
  double n_min;       /* [cycle/m] lower band limit (default 0.01) */
  double n_max;       /* [cycle/m] upper band limit (default 4) */
  size_t n_harmonics; /* N (default 2000) */
  uint64_t seed;      /* RNG seed (default 1) */

  /* tyre-patch moving average over the tabulated (random + measured) part */
  double tyre_patch; /* [m] window length (default 0.24; 0 = off) */

  /* measured profile, linearly interpolated; outside [x[0], x[n-1]] it holds
   * its end values (no artificial step).  Give r relative to the grade line,
   * and dx <= the measurement spacing to keep its detail.  NULL/0 = none. */
  const double *measured_x; /* [m] strictly increasing */
  const double *measured_r; /* [m] */
  size_t n_measured;

  const bd_road_feature *features; /* NULL/0 = none */
  size_t n_features;
} bd_road_params;

bd_road_params bd_road_params_default(void);

/* Build profile number profile_index.  Errors (BD_ERR_INPUT, `where` =
 * "road.<field>", e.g. "road.features[2].length"): non-finite or
 * out-of-range values, n_max <= n_min, dx > tyre_patch / 4 when the filter is
 * on, n_max > 1 / (4 dx) (under 4 samples per shortest wave), measured x not
 * strictly increasing.  BD_ERR_NOMEM on allocation failure. */
bd_status bd_road_build(const bd_road_params *p, size_t profile_index,
                        bd_road **out, bd_error *err);

void bd_road_free(bd_road *road);

/* Elevation r(x) [m] (positive up) and slope dr/dx [-] at x [m].  Outside the
 * tabulated range: 0 and 0.  The slope of the tabulated part is the table
 * difference of the cell holding x (consistent with the linear
 * interpolation); rectangular features contribute steps, i.e. slope 0.
 * road == NULL gives 0. */
double bd_road_elevation(const bd_road *road, double x);
double bd_road_slope(const bd_road *road, double x);
/* Both at once (the same values; one cell look-up): *elevation [m] and
 * *slope [-] at x [m]. */
void bd_road_eval(const bd_road *road, double x, double *elevation, double *slope);

/* The slope kinks of the discrete features: both ends of every half-sine
 * bump and of every ramp, where the slope of the road jumps (a rigid tyre's
 * ground rate jumps there, vbi.c).  Sorted ascending, duplicates merged,
 * built once by bd_road_build (the road owns the array; *n receives the
 * count, NULL when there is none or road is NULL).  The rectangular features
 * are steps of the elevation, not kinks, and the tabulated part (random,
 * measured) has a kink at every cell and is not listed. */
const double *bd_road_kinks(const bd_road *road, size_t *n);

/* The first kink of bd_road_kinks strictly ahead of x [m] in direction dir
 * (> 0: x increasing, < 0: decreasing) into *xk [m]: 1, or 0 (and *xk
 * untouched) when there is none.  O(log n), allocates nothing. */
int bd_road_next_kink(const bd_road *road, double x, int dir, double *xk);

/* The one-sided slope dr/dx [-] just ahead of x [m] in direction dir: the
 * limit of bd_road_slope from that side (at a kink, the slope after it).
 * Outside the tabulated range and road == NULL: 0. */
double bd_road_slope_ahead(const bd_road *road, double x, int dir);

/* Table access (for plots and tests): x_min, x_max [m], and the n tabulated
 * values (random + measured, filtered; features NOT included). */
double bd_road_x_min(const bd_road *road);
double bd_road_x_max(const bd_road *road);
const double *bd_road_table(const bd_road *road, size_t *n);

/* ---- ISO 8608 helpers ---------------------------------------------------- */

/* Geometric-mean G_d(n0) [m^3] of class 'A'..'H' (case-insensitive):
 * 16e-6 * 4^(class - 'A'), i.e. A 16e-6, B 64e-6, ... H 262144e-6.
 * Unknown class: 0. */
double bd_road_psd_class_value(char cls);

/* Class of a given G_d(n0) [m^3]: limits at the geometric half-steps
 * 32e-6 * 4^k, each class half-open [lower, upper): A < 32e-6,
 * B [32e-6, 128e-6), ..., H >= 131072e-6.  Non-positive or non-finite: '\0'. */
char bd_road_psd_classify(double gd_n0);

/* G_d(n) = gd_n0 (n / n0)^-w [m^3] at n [cycle/m] > 0. */
double bd_road_psd(double gd_n0, double w, double n);

/* Integral of G_d over [n_min, n_max] [m^2]: the variance of the unfiltered
 * profile.  w = 2: gd_n0 n0^2 (1/n_min - 1/n_max). */
double bd_road_psd_band_variance(double gd_n0, double w, double n_min, double n_max);

/* The seed of the gsl_rng_mt19937 of profile `index`: the splitmix64
 * finaliser of (seed + 0x9E3779B97F4A7C15 * (index + 1)), folded to 32 bits
 * (high word XOR low word), because mt19937 uses 32 bits of its seed.  GSL
 * maps a seed of 0 to 4357. */
unsigned long bd_road_rng_seed(uint64_t seed, size_t index);

/* Moving average of a sampled profile r[0..n-1] (spacing dx [m]) over a
 * centred window of length patch [m]: out_i = (1/patch) * integral of the
 * linear interpolant of r over [x_i - patch/2, x_i + patch/2], the profile
 * held at its end values beyond the ends.  out may not alias r.  Exact for
 * piecewise-linear r; removes a sinusoid of wavelength patch up to the
 * aliasing of its sampling. */
bd_status bd_road_moving_average(const double *r, size_t n, double dx, double patch,
                                 double *out, bd_error *err);

#ifdef __cplusplus
}
#endif

#endif
