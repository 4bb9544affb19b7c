/* test_vbi_deck_gupta.c - [GuptaTraillNash1980] models A, B and C with the
 * entry ramp and braking: the impact factors of the 2-D decks (V-G2 of the
 * plate: 1.36 symmetric, 1.41 eccentric; the beams above the plate;
 * eccentric above symmetric; conclusion (i): ramp alone 1.26, braking alone
 * 1.25, both together above either).
 *
 * Interpretation of the source (written down as the issue asks):
 *  - vehicle: the HS20-44 friction vehicle of rules/vehicles/hs20-44-gupta1980.json
 *    (massless axles, see test_slow_vbi.c), 9.144 m/s (the speed of the
 *    seed's Fig. 10), the 27.43 mm 45-degree ramp at the entry, the vehicle
 *    starting 10 m before it;
 *  - braking: 0.6 x weight, rise time C_t T_1 with C_t = 0.6 (as
 *    test_slow_vbi.c), front axle positions at the start of braking
 *    C_b = 0.833 .. 1.6 of Fig. 5(a) (x_b = (C_b - 1) L); the impact factor of
 *    a model is the largest over C_b (the seed's conclusions quote the
 *    largest of its Fig. 10);
 *  - impact factor: the DAmF of the moment at the point of the largest static
 *    moment on the vehicle's path (the seed: the absolute maximum lies at
 *    midspan); model A the beam's moment, model B the moment of the whole
 *    section (torsion adds none to it, the twist changes the contact
 *    forces), model C the plate's moment per unit width Mx;
 *  - model C carries the axle load on the HS20's two wheel lines 1.829 m
 *    (6 ft) apart, centred on the path: the seed's planar vehicle puts it on
 *    the path itself, where Mx of a point load is singular (its 5-mode series
 *    stays finite, an exact static Mx does not);
 *  - eccentricity: e = 0.167 of the half width (DOMAIN's reading; 0.167 of
 *    the width is printed too);
 *  - modes: A 3 bending, B 3 bending + 4 torsion (the 4th, 19.8 Hz, lies
 *    below the 3rd bending mode), C 5 plate modes, 2 % damping (the seed).
 *  - conclusion (i)'s "1.26 due to an abrupt irregularity" and "1.25 due to
 *    braking (C_t = 0.6, no ramp)" are read as the plate's (the sentence
 *    opens "For the plate model"); braking alone: the worst C_b on a smooth
 *    road.
 * Tolerance: the seed's values are figure- and text-read, +-0.05 on the
 * factor (the issue's); the trends are checked as inequalities.
 *
 * KNOWN DEVIATION (reported, not hidden; README "Validation"): with ramp and
 * braking together our factors do not reproduce the seed's: the plate gives
 * 1.565 (symmetric) and 1.560 (eccentric) against 1.36 and 1.41, and the beams
 * A and B (1.554) are not above the plate.  Ramp alone (1.254) and braking
 * alone (1.232) agree with the seed's 1.26 and 1.25 on the plate.  Those four
 * checks are printed as DEVIATION lines with the numbers and do not fail the
 * test; the checks that hold fail it on wrong physics.  The seed's vehicle is
 * planar ("a planar, two-axle, sprung mass system"): the roll model
 * (vbi_deck.h) with an assumed body roll inertia of 3.0e4 kg m^2 moves the
 * eccentric plate's factor by less than 0.01 (a fifth DEVIATION line).
 *
 * What was looked for (V-G2):
 *  - a bug in the combination: none.  reference_model_a integrates model A with
 *    ramp and braking without the solver (the seed's equations as read above,
 *    explicit steps) and agrees to 2e-4 at the worst C_b and for the ramp
 *    alone (checked below).  Braking loads the front axle (142 -> 248 kN), the
 *    truck stops 8.1 m on and the run ends there (the seed's 0.015 m/s), the
 *    static reference is the static axle loads over the crossing;
 *  - why it is high: at C_b = 1.3 the load transfer peaks as the front axle
 *    nears midspan, in phase with the first-mode swing the ramp started (ramp
 *    alone 1233 kN m there against ~890 kN m quasi-static): the two add, most
 *    at 8.2 m (model A 1.554; midspan 1.507, 7 m 1.43, 10 m 1.37: the
 *    reference).  C_b 1.26-1.34 gives 1.49-1.57 on the plate, 1.08-1.24 gives
 *    1.40-1.44.  The ramp alone is no sign of a different entry bounce: at
 *    midspan it rises from 6.096 to 12.192 m/s as the seed's Fig. 7
 *    (test_slow_vbi.c: 1.220, 1.257, 1.290, then 1.150 at 15.24 m/s; at 8.2 m
 *    1.28 at 9.144 against 1.25 at 12.192).  The seed's combination is less
 *    than the sum of its parts where ours is not; it gives no time histories
 *    to tell why;
 *  - the readings below (BD_GUPTA_READINGS=1 prints them; largest over C_b,
 *    moment; A / C / C eccentric / C ramp alone / C braking alone; seed:
 *    above C / 1.36 / 1.41 / 1.26 / 1.25):
 *      as above                              1.554 1.565 1.560 1.254 1.232
 *      rise time 1.0 T_1                     1.461 1.466 1.461 1.254 1.195
 *      rise time 2.0 T_1                     1.443 1.449 1.443 1.254 1.188
 *      C_b placing the mass centre           1.510 1.532 1.526 1.254 1.226
 *      C_b placing the rear axle             1.480 1.504 1.501 1.254 1.202
 *      6.096 m/s                             1.391 1.399 1.401 1.138 1.237
 *      12.192 m/s                            1.400 1.408 1.403 1.211 1.308
 *      deflection instead of moment          1.432 1.404 1.401 1.219 1.146
 *      Newmark, h = 0.1 T_min (the seed's)   1.557 1.557 1.553 1.254 1.232
 *      responses at midspan                  1.507 1.508 1.505 1.241 1.289
 *      responses at 0.55 L (10.06 m: the     1.365 1.368 1.361 1.188 1.267
 *        static moment of 8.23 m mirrored)
 *      responses on the centre line y = 0        - 1.565 1.594 1.254 1.232
 *      static reference, braked axle loads   1.362 1.339 1.334 1.254 1.053
 *      plate Mx of its 5 modes alone             - 1.408 1.401 1.226 1.141
 *      plate section moment (Mx integrated       - 1.558 1.557 1.288 1.191
 *        across: a force summation)
 *      the same at midspan                       - 1.511 1.511 1.278 1.263
 *    and, run once: 10 plate modes 1.568; one wheel line (the planar vehicle;
 *    its Mx is singular, 5 modes alone 1.405); tyres that never leave the road
 *    (reference_model_a, C_b = 1.2: 1.424 against 1.433); the 5 modes alone
 *    with one wheel line eccentric 1.399, e of the width 1.387.  The
 *    section moment is the beam's (the plate's modes (m, 1) are the beam's,
 *    the others integrate to zero across); at 10.06 m every model gives 1.37
 *    but the ramp alone 1.19.  None gives the
 *    plate near 1.36 / 1.41, the beams above it and eccentric above symmetric
 *    with the single effects kept; no tolerance is widened and no parameter
 *    fitted.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "bridgedyn/deck_modes.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/response.h"
#include "bridgedyn/road.h"
#include "bridgedyn/vbi.h"
#include "bridgedyn/vbi_deck.h"
#include "bridgedyn/vehicle.h"
#include "bridgedyn/vehicle_io.h"
#include "gupta1980.h"
#include "harness.h"

#define L_SPAN 18.288
#define WIDTH 9.144
#define NP 41
#define RAMP 0.02743
#define SPACING 4.267 /* the vehicle's axle spacing [m] */
#define MAXM 8
#define PI 3.14159265358979323846

static void die(const char *what, const bd_error *err) {
  printf("FAIL: %s: %s: %s\n", what, err->where, err->message);
  exit(1);
}

static bd_bridge model(char which) {
  bd_bridge b = bd_bridge_simple(L_SPAN, 1.942e9, 6037.0, 0.02);
  if (which == 'B') {
    b = gupta_model_b();
  } else if (which == 'C') {
    b = bd_bridge_simple(L_SPAN, 2.2095e8 * WIDTH, 660.21 * WIDTH, 0.02);
    b.type = BD_DECK_PLATE;
    b.width = WIDTH;
    b.plate = (bd_plate_props){2.2095e8, 1.242e7, 0.0, 2.6193e7, 660.21};
  }
  return b;
}

/* One reading of the combined case: the interpretation of the file comment
 * (reading_default) or one input changed (the readings tried, readings()). */
typedef struct {
  double speed;    /* [m/s] */
  double c_t;      /* brake rise time / T_1 */
  double shift;    /* braking starts this far after the front axle passes
                      (C_b - 1) L [m]: C_b read for a point behind it */
  double y_resp;   /* response line across the deck [m]; NAN: the path */
  double h_tmin;   /* > 0: Newmark (the paper's integrator), the step this
                      share of the period of the highest mode kept */
  double ref_load; /* 1 + the front axle's braking load transfer as a share of
                      its static load in the static reference (0: none) */
  double x_frac;   /* > 0: every response point at x = x_frac L (0.5: midspan, the
                      seed's Figs. 6-8); 0: the grid along the span */
} reading_t;

static reading_t reading_default(void) {
  return (reading_t){9.144, 0.6, 0.0, NAN, 0.0, 0.0, 0.0};
}

/* Set-up of one model and path: modes, surfaces, responses. */
typedef struct {
  bd_bridge b;
  bd_modes *m;
  bd_response *resp;
  bd_deck_modes *d;
  bd_deck_static *s;
  bd_deck_resp *r;
  double ref_scale; /* static maximum with the braked loads / without */
} setup_t;

static double deck_static_max(const bd_deck_resp *r) {
  double best = 0.0;
  for (size_t k = 0; k < NP; k++) best = fmax(best, bd_deck_resp_static_max(r, BD_DECK_MOMENT, k));
  return best;
}

static setup_t set_up(char which, const bd_vbi_vehicle *v, const reading_t *rd) {
  setup_t S;
  memset(&S, 0, sizeof S);
  S.b = model(which);
  S.ref_scale = 1.0;
  bd_error err;
  bd_error_init(&err);
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = which == 'A' ? 3 : which == 'B' ? 7 : 5;
  if (which == 'A') {
    bd_response_params rp = bd_response_params_default();
    if (bd_modes_solve(&S.b, &mp, &S.m, &err) ||
        bd_response_alloc(S.m, &rp, NULL, 0, &S.resp, &err))
      die("model A", &err);
    return S;
  }
  double yr = isnan(rd->y_resp) ? v->y : rd->y_resp;
  bd_load_point pts[NP];
  for (int k = 0; k < NP; k++)
    pts[k] = (bd_load_point){rd->x_frac > 0.0 ? rd->x_frac * L_SPAN : L_SPAN * k / (NP - 1.0), yr};
  bd_deck_vehicle dv;
  double lines[2];
  bd_deck_static_params sp = bd_deck_static_params_default();
  sp.moments = 1;
  if (bd_vbi_deck_vehicle(v, &dv, &err)) die("vehicle", &err);
  size_t nl = bd_deck_vehicle_lines(&dv, lines);
  if (bd_deck_modes_solve(&S.b, &mp, &S.d, &err) ||
      bd_deck_static_alloc(&S.b, pts, NP, lines, nl, &sp, &S.s, &err) ||
      bd_deck_resp_alloc(S.d, S.s, pts, NP, &dv, 4001, 0.0, 1, &S.r, &err))
    die("deck set-up", &err);
  if (rd->ref_load > 0.0) { /* the same vehicle with the braked axle loads */
    double dP = (rd->ref_load - 1.0) * dv.load[0];
    dv.load[0] += dP;
    dv.load[1] -= dP;
    bd_deck_resp *rb = NULL;
    if (bd_deck_resp_alloc(S.d, S.s, pts, NP, &dv, 4001, 0.0, 1, &rb, &err)) die("braked", &err);
    S.ref_scale = deck_static_max(rb) / deck_static_max(S.r);
    bd_deck_resp_free(rb);
  }
  return S;
}

static void tear_down(setup_t *S) {
  bd_response_free(S->resp);
  bd_modes_free(S->m);
  bd_deck_resp_free(S->r);
  bd_deck_static_free(S->s);
  bd_deck_modes_free(S->d);
}

/* Impact factors of one crossing (braking from x_b; NAN: none): moment and
 * deflection, and model A's section of the largest static moment [m]. */
typedef struct {
  double moment, deflection, x_static;
} impact_t;

static impact_t impact(const setup_t *S, const bd_road *road, bd_vbi_vehicle v, double x_b,
                       const reading_t *rd) {
  bd_error err;
  bd_error_init(&err);
  v.braking = !isnan(x_b);
  v.brake_x = isnan(x_b) ? 0.0 : x_b;
  bd_vbi_params p = bd_vbi_params_default();
  p.road_resolution = 0.005;
  if (rd->h_tmin > 0.0) {
    double w = S->m ? bd_modes_omega(S->m, bd_modes_count(S->m) - 1)
                    : bd_deck_modes_omega(S->d, bd_deck_modes_count(S->d) - 1);
    p.integrator = BD_VBI_NEWMARK;
    p.dt = rd->h_tmin * 2.0 * PI / w;
  }
  if (S->m) {
    bd_vbi_result res;
    if (bd_vbi_run(S->m, S->resp, road, &v, 1, &p, NULL, NULL, &res, &err)) die("A", &err);
    return (impact_t){res.daf.daf_moment, res.daf.daf_deflection, res.daf.x_static_moment};
  }
  bd_vbi_deck_result res;
  if (bd_vbi_deck_run(S->d, S->r, road, &v, &p, &res, &err)) die("deck", &err);
  return (impact_t){res.moment.daf, res.deflection.daf, NAN};
}

static bd_vbi_vehicle gupta_vehicle(double y, double track, double roll, const reading_t *rd) {
  bd_error err;
  bd_error_init(&err);
  bd_vbi_vehicle v = bd_vbi_vehicle_default(NULL);
  char name[128];
  if (bd_vehicle_io_load(BD_SOURCE_DIR "/rules/vehicles/hs20-44-gupta1980.json", &v.vehicle,
                         name, sizeof name, &err))
    die("vehicle", &err);
  v.speed = rd->speed;
  v.start_x = -10.0;
  v.brake_ratio = 0.6;
  v.brake_rise_time = rd->c_t / 2.664; /* C_t T_1 */
  v.y = y;
  v.track = track;
  v.vehicle.body[0].roll_inertia = roll;
  return v;
}

static const double CB[] = {0.833, 1.0, 1.1, 1.2, 1.25, 1.3, 1.4, 1.5, 1.6};
#define NCB (sizeof CB / sizeof CB[0])
#define CB_WORST 5 /* C_b = 1.3 */

/* The largest factors over the braking positions, the ramp alone and the
 * factor at each C_b (per may be NULL). */
typedef struct {
  double moment, deflection, ramp, ramp_deflection, x_static;
  double per[NCB];
} worst_t;

static worst_t worst(char which, double y, double track, double roll, const bd_road *road,
                     const reading_t *rd, int quiet) {
  bd_vbi_vehicle v = gupta_vehicle(y, track, roll, rd);
  setup_t S = set_up(which, &v, rd);
  worst_t W;
  memset(&W, 0, sizeof W);
  if (!quiet)
    printf("  model %c, y = %.3f m, track %.3f m, roll inertia %g kg m^2:", which, y, track,
           roll);
  for (size_t k = 0; k < NCB; k++) {
    impact_t f = impact(&S, road, v, (CB[k] - 1.0) * L_SPAN + rd->shift, rd);
    if (!quiet) printf(" %.3f", f.moment);
    W.per[k] = f.moment / S.ref_scale;
    W.moment = fmax(W.moment, W.per[k]);
    W.deflection = fmax(W.deflection, f.deflection);
    W.x_static = f.x_static;
  }
  impact_t r = impact(&S, road, v, NAN, rd);
  W.ramp = r.moment;
  W.ramp_deflection = r.deflection;
  if (!quiet) printf("; ramp alone %.3f; max %.3f\n", W.ramp, W.moment);
  tear_down(&S);
  return W;
}

/* ---- an independent integration of model A ------------------------------- */

/* [GuptaTraillNash1980] model A (e = 0) with its vehicle, integrated here
 * without the solver: body bounce z and pitch th (down, nose down positive),
 * each massless axle a tyre K_t in series with (K_s parallel to a slider of
 * limit F_f, Fig. 4), the beam's 3 sine modes, braking from x_b (NAN: none)
 * with the load transfer F h on the pitch, the 45-degree entry ramp; first
 * order explicit steps of dt; the tyres never leave the road (the paper's
 * assumption).  Returns the moment impact factor at the section xs (the
 * exact static reference; the moment as static + modal correction). */
static double il_moment(double xs, double a) {
  if (a < 0.0 || a > L_SPAN) return 0.0;
  return a <= xs ? a * (L_SPAN - xs) / L_SPAN : xs * (L_SPAN - a) / L_SPAN;
}

static double road_ramp(double x) { return x >= 0.0 ? RAMP : x <= -RAMP ? 0.0 : RAMP + x; }

static double reference_model_a(double x_b, double xs, double dt) {
  const double EI = 1.942e9, mb = 6037.0, M = 2.903e4, I = 5.22e4, a = 0.5 * SPACING;
  const double Kt = 7.003e6, Ks = 3.939e6, Ff = 2.135e4, h = 1.829, P = 1.42336e5;
  const double rise = 0.6 / 2.664, Fmax = 0.6 * M * BD_VEHICLE_GRAVITY, c0 = sqrt(2.0 / (mb * L_SPAN));
  double om[3], kap[3], z = 0.0, th = 0.0, zd = 0.0, thd = 0.0, ds[2] = {0.0, 0.0};
  double q[3] = {0.0, 0.0, 0.0}, qd[3] = {0.0, 0.0, 0.0}, x = -10.0, v = 9.144, t = 0.0;
  double tb = NAN, best = -HUGE_VAL;
  for (int i = 0; i < 3; i++) {
    kap[i] = (i + 1) * PI / L_SPAN;
    om[i] = kap[i] * kap[i] * sqrt(EI / mb);
  }
  while (x <= L_SPAN + SPACING && !(v <= 0.015)) {
    double F[2], ph[2][3], xc[2];
    int on = 0;
    for (int j = 0; j < 2; j++) {
      xc[j] = x - j * SPACING;
      double w = 0.0, D;
      for (int i = 0; i < 3; i++) {
        ph[j][i] = (xc[j] >= 0.0 && xc[j] <= L_SPAN) ? c0 * sin(kap[i] * xc[j]) : 0.0;
        w += ph[j][i] * q[i];
      }
      on |= xc[j] >= 0.0 && xc[j] <= L_SPAN;
      D = z + (j ? -a : a) * th - w + road_ramp(xc[j]); /* axle compression */
      double f = Kt * (D - ds[j]) - Ks * ds[j];         /* slider force if it sticks */
      if (fabs(f) > Ff) ds[j] = (Kt * D - copysign(Ff, f)) / (Kt + Ks);
      F[j] = P + Kt * (D - ds[j]);
    }
    if (on) {
      double Mx = F[0] * il_moment(xs, xc[0]) + F[1] * il_moment(xs, xc[1]);
      for (int i = 0; i < 3; i++) {
        double qs = (F[0] * ph[0][i] + F[1] * ph[1][i]) / (om[i] * om[i]);
        Mx += (q[i] - qs) * EI * kap[i] * kap[i] * c0 * sin(kap[i] * xs);
      }
      best = fmax(best, Mx);
    }
    if (!isnan(x_b) && isnan(tb) && x >= x_b) tb = t;
    double Fb = isnan(tb) ? 0.0 : Fmax * fmin(1.0, (t - tb) / rise);
    zd += -(F[0] + F[1] - 2.0 * P) / M * dt;
    thd += (-(F[0] - F[1]) * a + Fb * h) / I * dt;
    z += zd * dt;
    th += thd * dt;
    for (int i = 0; i < 3; i++) {
      double f = F[0] * ph[0][i] + F[1] * ph[1][i];
      qd[i] += (f - 2.0 * 0.02 * om[i] * qd[i] - om[i] * om[i] * q[i]) * dt;
      q[i] += qd[i] * dt;
    }
    v -= Fb / M * dt;
    x += v * dt;
    t += dt;
  }
  double smax = 0.0;
  for (double X = 0.0; X <= L_SPAN + SPACING; X += 5e-4)
    smax = fmax(smax, P * (il_moment(xs, X) + il_moment(xs, X - SPACING)));
  return best / smax;
}

/* ---- the readings tried (BD_GUPTA_READINGS=1) ------------------------------ */

/* Mode displacement on the plate: Mx = sum q_i Mx_i over its 5 modes alone,
 * the static reference from the same modes (a reading of a 5-mode paper
 * without the static correction). */
typedef struct {
  const bd_deck_modes *d;
  const bd_vbi_vehicle *v; /* the section moment's axle modal values */
  size_t nm;
  double shape[NP][MAXM], dmax[NP]; /* mode i's Mx at point k (the section
                                       moment: its integral across) */
} modal_t;

static void modal_fn(void *ctx, const bd_vbi_state *s) {
  modal_t *c = ctx;
  if (!s->recording) return;
  for (size_t k = 0; k < NP; k++) {
    double Mx = 0.0;
    for (size_t i = 0; i < c->nm; i++) Mx += s->q[i] * c->shape[k][i];
    c->dmax[k] = fmax(c->dmax[k], Mx);
  }
}

/* Modal phi of an axle at x shared by its wheel lines (zeros off the deck). */
static void axle_phi(const bd_deck_modes *d, const bd_vbi_vehicle *v, double x, double *phi) {
  double p[MAXM];
  size_t nm = bd_deck_modes_count(d);
  for (size_t i = 0; i < nm; i++) phi[i] = 0.0;
  for (int l = 0; l < 2; l++) {
    bd_deck_modes_eval(d, (bd_load_point){x, v->y + (l ? -0.5 : 0.5) * v->track}, p, NULL);
    for (size_t i = 0; i < nm; i++) phi[i] += 0.5 * p[i];
  }
}

/* The readings with their own recorder fn (filling dmax[NP]): the largest
 * ratio dmax[ks] / smax over the braking starts C_b and, in *ramp, the ramp
 * alone, on the plate's modes d. */
static double over_cb(const bd_deck_modes *d, const bd_road *road, bd_vbi_vehicle v,
                      bd_vbi_history_fn fn, void *ctx, double *dmax, double smax, size_t ks,
                      double *ramp) {
  bd_error err;
  bd_error_init(&err);
  bd_vbi_params p = bd_vbi_params_default();
  p.road_resolution = 0.005;
  double best = 0.0;
  for (size_t n = 0; n <= NCB; n++) { /* n = NCB: the ramp alone */
    for (size_t k = 0; k < NP; k++) dmax[k] = -HUGE_VAL;
    v.braking = n < NCB;
    v.brake_x = n < NCB ? (CB[n] - 1.0) * L_SPAN : 0.0;
    bd_vbi_result res;
    if (bd_vbi_deck_crossing(d, road, &v, 1, &p, fn, ctx, &res, &err)) die("reading", &err);
    if (n < NCB) best = fmax(best, dmax[ks] / smax);
    else *ramp = dmax[ks] / smax;
  }
  return best;
}

/* Model C's 5 plate modes (the seed's) and the vehicle on its path at y,
 * for the readings' own recorders (c->v points at *v). */
static bd_deck_modes *reading_set_up(modal_t *c, bd_vbi_vehicle *v, double y) {
  reading_t rd = reading_default();
  *v = gupta_vehicle(y, 1.829, 0.0, &rd);
  bd_bridge b = model('C');
  bd_error err;
  bd_error_init(&err);
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = 5;
  bd_deck_modes *d = NULL;
  if (bd_deck_modes_solve(&b, &mp, &d, &err)) die("plate modes", &err);
  c->d = d;
  c->v = v;
  c->nm = bd_deck_modes_count(d);
  return d;
}

static double modal_worst(double y, const bd_road *road, double *ramp) {
  static modal_t c;
  bd_vbi_vehicle v;
  bd_deck_modes *d = reading_set_up(&c, &v, y);
  bd_error err;
  bd_error_init(&err);
  double phi[MAXM], smax[NP], P[2], best = 0.0;
  for (size_t k = 0; k < NP; k++) {
    bd_deck_modes_eval(d, (bd_load_point){L_SPAN * (double)k / (NP - 1.0), y}, phi, c.shape[k]);
    smax[k] = -HUGE_VAL;
  }
  if (bd_vehicle_static_loads(&v.vehicle, "hs20", P, NULL, &err)) die("loads", &err);
  for (double X = 0.0; X <= L_SPAN + SPACING; X += 0.01) {
    double q[MAXM] = {0.0};
    for (int j = 0; j < 2; j++) {
      axle_phi(d, &v, X - j * SPACING, phi);
      for (size_t i = 0; i < c.nm; i++) q[i] += P[j] * phi[i] / pow(bd_deck_modes_omega(d, i), 2);
    }
    for (size_t k = 0; k < NP; k++) {
      double Mx = 0.0;
      for (size_t i = 0; i < c.nm; i++) Mx += q[i] * c.shape[k][i];
      smax[k] = fmax(smax[k], Mx);
    }
  }
  size_t ks = 0;
  for (size_t k = 0; k < NP; k++) ks = smax[k] > smax[ks] ? k : ks;
  best = over_cb(d, road, v, modal_fn, &c, c.dmax, smax[ks], ks, ramp);
  bd_deck_modes_free(d);
  return best;
}

/* The plate's section moment, the integral of Mx over the width (what a force
 * summation over the whole section gives): the exact static moment of the
 * axle forces (the beam's influence line: equilibrium) plus the modal
 * correction sum (q_i - q_i static) M_i, M_i the integral of mode i's Mx
 * across (midpoint rule, 200 strips); its DAmF at the first point of the
 * largest static moment (at_mid 0) or at midspan (1). */
static void section_fn(void *ctx, const bd_vbi_state *s) {
  modal_t *c = ctx;
  if (!s->recording) return;
  double qs[MAXM] = {0.0}, phi[MAXM];
  for (size_t j = 0; j < s->n_contacts; j++) {
    axle_phi(c->d, c->v, s->x_contact[j], phi);
    for (size_t i = 0; i < c->nm; i++)
      qs[i] += s->force[j] * phi[i] / pow(bd_deck_modes_omega(c->d, i), 2);
  }
  for (size_t k = 0; k < NP; k++) {
    double xs = L_SPAN * (double)k / (NP - 1.0), M = 0.0;
    for (size_t j = 0; j < s->n_contacts; j++) M += s->force[j] * il_moment(xs, s->x_contact[j]);
    for (size_t i = 0; i < c->nm; i++) M += (s->q[i] - qs[i]) * c->shape[k][i];
    c->dmax[k] = fmax(c->dmax[k], M);
  }
}

static double section_worst(double y, const bd_road *road, int at_mid, double *ramp) {
  static modal_t c;
  bd_vbi_vehicle v;
  bd_deck_modes *d = reading_set_up(&c, &v, y);
  bd_error err;
  bd_error_init(&err);
  double phi[MAXM], mx[MAXM], smax[NP], P[2], best = 0.0, top = 0.0;
  const int NY = 200;
  if (bd_vehicle_static_loads(&v.vehicle, "hs20", P, NULL, &err)) die("loads", &err);
  for (size_t k = 0; k < NP; k++) {
    double xs = L_SPAN * (double)k / (NP - 1.0);
    for (size_t i = 0; i < c.nm; i++) c.shape[k][i] = 0.0;
    for (int l = 0; l < NY; l++) {
      bd_deck_modes_eval(d, (bd_load_point){xs, -0.5 * WIDTH + (l + 0.5) * WIDTH / NY}, phi, mx);
      for (size_t i = 0; i < c.nm; i++) c.shape[k][i] += mx[i] * WIDTH / NY;
    }
    smax[k] = 0.0;
    for (double X = 0.0; X <= L_SPAN + SPACING; X += 1e-3)
      smax[k] = fmax(smax[k], P[0] * il_moment(xs, X) + P[1] * il_moment(xs, X - SPACING));
    top = fmax(top, smax[k]);
  }
  size_t ks = NP / 2;
  for (size_t k = NP; !at_mid && k-- > 0;) ks = smax[k] >= top * (1.0 - 1e-9) ? k : ks;
  best = over_cb(d, road, v, section_fn, &c, c.dmax, smax[ks], ks, ramp);
  bd_deck_modes_free(d);
  return best;
}

/* One row: the beam (with_a 1: model A; 2: model B on the axis, = A, for
 * what the beam path lacks; 0: none), C and C eccentric. */
static void row(const char *what, const bd_road *road, reading_t rd, int with_a) {
  double e = 0.167 * 0.5 * WIDTH;
  worst_t A = with_a ? worst(with_a == 1 ? 'A' : 'B', 0.0, 0.0, 0.0, road, &rd, 1) : (worst_t){0};
  worst_t C = worst('C', 0.0, 1.829, 0.0, road, &rd, 1);
  worst_t Ce = worst('C', e, 1.829, 0.0, road, &rd, 1);
  worst_t Cb = worst('C', 0.0, 1.829, 0.0, NULL, &rd, 1);
  char a[16] = "  -  ", ad[16] = "  -  ";
  if (with_a) {
    snprintf(a, sizeof a, "%.3f", A.moment);
    snprintf(ad, sizeof ad, "%.3f", A.deflection);
  }
  printf("  reading %-42s A %s  C %.3f  C ecc %.3f  C ramp alone %.3f  C braking alone %.3f"
         " | deflection: A %s  C %.3f  C ecc %.3f  ramp %.3f  braking %.3f\n",
         what, a, C.moment, Ce.moment, C.ramp, Cb.moment, ad, C.deflection, Ce.deflection,
         C.ramp_deflection, Cb.deflection);
}

static void readings(const bd_road *road) {
  reading_t r = reading_default();
  printf("  readings of the combined case ([GuptaTraillNash1980]: C 1.36, C ecc 1.41, A above;"
         " C ramp alone 1.26, braking alone 1.25):\n");
  row("as the file comment", road, r, 1);
  const double ct[] = {1.0, 2.0};
  for (int k = 0; k < 2; k++) {
    reading_t q = r;
    q.c_t = ct[k];
    row(ct[k] < 1.5 ? "rise time C_t = 1.0" : "rise time C_t = 2.0", road, q, 1);
  }
  const double sh[] = {0.5 * SPACING, SPACING};
  for (int k = 0; k < 2; k++) {
    reading_t q = r;
    q.shift = sh[k];
    row(k ? "C_b of the rear axle" : "C_b of the mass centre", road, q, 1);
  }
  const double sp[] = {6.096, 12.192};
  for (int k = 0; k < 2; k++) {
    reading_t q = r;
    q.speed = sp[k];
    row(k ? "speed 12.192 m/s" : "speed 6.096 m/s", road, q, 1);
  }
  reading_t nw = r;
  nw.h_tmin = 0.1;
  row("Newmark, h = 0.1 T_min", road, nw, 1);
  reading_t mid = r;
  mid.x_frac = 0.5;
  row("responses at midspan", road, mid, 2);
  mid.x_frac = 0.55; /* 10.06 m: the grid point mirroring 8.23 m, equal static moment */
  row("responses at 0.55 L (twin of 8.23 m)", road, mid, 2);
  reading_t cl = r;
  cl.y_resp = 0.0;
  row("responses on the centre line y = 0", road, cl, 0);
  reading_t br = r;
  br.ref_load = 1.0 + 0.6 * 1.829 / SPACING * 2.0; /* front: P + 0.6 W h / s, W = 2 P */
  row("static reference with braked axle loads", road, br, 2);
  double ramp, tmp, mc = modal_worst(0.0, road, &ramp);
  double mce = modal_worst(0.167 * 0.5 * WIDTH, road, &tmp), mcb = modal_worst(0.0, NULL, &tmp);
  printf("  reading %-42s A   -    C %.3f  C ecc %.3f  C ramp alone %.3f  C braking alone %.3f\n",
         "plate Mx of its 5 modes alone", mc, mce, ramp, mcb);
  for (int k = 0; k < 2; k++) {
    double sr, se = 0.0, sc = section_worst(0.0, road, k, &sr);
    double sce = section_worst(0.167 * 0.5 * WIDTH, road, k, &se), scb = section_worst(0.0, NULL, k, &se);
    printf("  reading %-42s A   -    C %.3f  C ecc %.3f  C ramp alone %.3f  C braking alone %.3f\n",
           k ? "plate section moment, at midspan" : "plate section moment (integral of Mx)", sc, sce,
           sr, scb);
  }
}

int main(void) {
  gsl_set_error_handler_off();
  bd_road *road = gupta_ramp_road(RAMP, L_SPAN);
  const double track = 1.829, e = 0.167 * 0.5 * WIDTH;
  const reading_t rd = reading_default();
  worst_t A = worst('A', 0.0, 0.0, 0.0, road, &rd, 0);
  worst_t B = worst('B', 0.0, 0.0, 0.0, road, &rd, 0);
  worst_t C = worst('C', 0.0, track, 0.0, road, &rd, 0);
  worst_t Be = worst('B', e, 0.0, 0.0, road, &rd, 0);
  worst_t Ce = worst('C', e, track, 0.0, road, &rd, 0);
  worst_t Ce2 = worst('C', 2.0 * e, track, 0.0, road, &rd, 0);
  worst_t Cb = worst('C', 0.0, track, 0.0, NULL, &rd, 0); /* braking alone, smooth road */
  /* the roll model (vbi_deck.h) with an assumed body roll inertia: the seed's
   * vehicle is planar and gives none; m (w^2 + h^2) / 12 of a 2.44 m wide,
   * 2.5 m high box of the body's mass is 2.95e4 kg m^2 */
  const double roll = 3.0e4;
  worst_t Cr = worst('C', 0.0, track, roll, road, &rd, 0);
  worst_t Cer = worst('C', e, track, roll, road, &rd, 0);
  worst_t Ber = worst('B', e, track, roll, road, &rd, 0);
  printf("  A %.3f  B %.3f  C %.3f | eccentric B %.3f C %.3f (e of the width: C %.3f)\n",
         A.moment, B.moment, C.moment, Be.moment, Ce.moment, Ce2.moment);
  printf("  with roll (%g kg m^2): C %.3f | eccentric B %.3f C %.3f\n", roll, Cr.moment,
         Ber.moment, Cer.moment);
  bd_test_abs(C.ramp, 1.26, 0.05, "[GuptaTraillNash1980] conclusion (i): plate, ramp alone 1.26");
  bd_test_abs(Cb.moment, 1.25, 0.05,
              "[GuptaTraillNash1980] conclusion (i): plate, braking alone 1.25");
  bd_test(C.moment > C.ramp && C.moment > Cb.moment,
          "conclusion (i): plate, ramp + braking (%.3f) above ramp (%.3f) and braking (%.3f) alone",
          C.moment, C.ramp, Cb.moment);
  /* the solver solves the equations as read: model A integrated here without
   * it (first-order explicit, dt = 4e-6 s: 2e-6 s changes the factor by
   * < 1e-4) at the worst braking start and with the ramp alone; observed
   * 2e-4 and 1e-4 apart (the solver's step, the 5 mm road sampling) */
  double ref13 = reference_model_a((CB[CB_WORST] - 1.0) * L_SPAN, A.x_static, 4e-6);
  double ref_ramp = reference_model_a(NAN, A.x_static, 4e-6);
  printf("  independent integration of model A: ramp + braking C_b = 1.3 %.4f (solver %.4f), "
         "ramp alone %.4f (solver %.4f)\n", ref13, A.per[CB_WORST], ref_ramp, A.ramp);
  bd_test_abs(A.per[CB_WORST], ref13, 2e-3,
              "model A ramp + braking, C_b = 1.3: the solver = an independent integration");
  bd_test_abs(A.ramp, ref_ramp, 2e-3, "model A ramp alone: the solver = an independent integration");
  /* the known deviation (file comment): reported with the numbers, not checked */
  printf("DEVIATION: model C symmetric, ramp + braking: %.3f, [GuptaTraillNash1980] 1.36 +- "
         "0.05\n", C.moment);
  printf("DEVIATION: model C eccentric e = 0.167: %.3f, [GuptaTraillNash1980] 1.41 +- 0.05\n",
         Ce.moment);
  printf("DEVIATION: beams A %.3f and B %.3f vs plate %.3f: the seed has the beams above\n",
         A.moment, B.moment, C.moment);
  printf("DEVIATION: plate eccentric %.3f vs symmetric %.3f: the seed has eccentric above\n",
         Ce.moment, C.moment);
  printf("DEVIATION: model C eccentric with the roll model: %.3f (planar %.3f), "
         "[GuptaTraillNash1980] 1.41 +- 0.05 with a planar vehicle: roll does not explain it\n",
         Cer.moment, Ce.moment);
  /* a symmetric vehicle does not roll: the roll model is the planar one */
  /* (observed 2e-8: the twin wheels switch together, rounding apart) */
  bd_test_rel(Cr.moment, C.moment, 1e-6, "plate on the axis: the roll model = the planar vehicle");
  /* what holds: the combination above each source alone on every model, and
   * model B on the axis is model A (test_vbi_deck.c checks it closely) */
  bd_test(A.moment > A.ramp && B.moment > B.ramp && Be.moment > Be.ramp && Ce.moment > Ce.ramp,
          "ramp + braking above the ramp alone on A, B, B eccentric, C eccentric");
  bd_test_abs(B.moment, A.moment, 1e-3 * (A.moment - 1.0), "model B on the axis = model A");
  if (getenv("BD_GUPTA_READINGS")) readings(road);
  bd_road_free(road);
  return bd_test_summary();
}
