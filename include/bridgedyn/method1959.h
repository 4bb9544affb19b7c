/* bridgedyn/method1959.h - the 1959 probabilistic combination method.
 *
 * The HRB 1959 paper ([HRB1959], sections "Significance of the
 * various dynamic effects in design" and the closing design procedure) turns
 * the dynamic effects of ONE axle into a design allowance:
 *
 *   1. single-axle effects E1..E4, each in percent of that axle's static
 *      centreline deflection: E1 forced part of the smoothly rolling load,
 *      E2 its free oscillation, E3 an oscillating (bouncing) axle, E4 the
 *      shock after a deck obstruction.  E1..E3 have closed forms here; E4 has
 *      none and is always an input.  In the design command they come from the
 *      simulation core; every one can be overridden by a given number;
 *   2. r(L), the ratio of the midspan moment of one 32 kip axle to the full
 *      design live-load moment on n lanes (H20-S16 truck or lane loading,
 *      whichever governs), from exact influence lines (influence.h);
 *   3. p_full(L), the probability of full live load on all lanes, from a
 *      stated traffic model (the paper's Table 6 is lost; see
 *      bd_method1959_p_full);
 *   4. every candidate combination of effects with its probability; those
 *      with probability >= the acceptance threshold (rules) count at full
 *      effect; increment = sum over effects of (axles) x (E %) x r(L)
 *      x (1 - absorption) for the vehicle-oscillation effect E3;
 *   5. the allowance = the largest accepted increment, and which candidate
 *      governs.
 *
 * Every number of the method (probabilities, traffic model, absorption
 * table, design loading) is data in rules/codes/hrb1959.json; the provision
 * ids are the BD_METHOD1959_ID_* macros below.  The file is the only source
 * of those numbers: bd_method1959_params_from_rules reads them from the
 * provisions (the io layer loads the file, bridgedyn/rules.h); no copy of
 * them is compiled in.
 *
 * Units: SI in every field (m, m/s, Hz, N, N/m, N m) except the effects and
 * increments, which are in PERCENT, as in the paper (named *_pct).
 * Probabilities are plain numbers in [0, 1].
 * Ownership: all structs are transparent, caller-owned and hold no pointers;
 * no function allocates memory that the caller must free.  Every fallible
 * function returns a bd_status and fills a caller-owned bd_error (may be
 * NULL); out-pointers must not be NULL.
 * Core layer: GSL and libm only (the rules are loaded by the io layer; look
 * the provisions up with bd_rules_find and pass them in).
 */
#ifndef BRIDGEDYN_METHOD1959_H
#define BRIDGEDYN_METHOD1959_H

#include <stddef.h>

#include "bridgedyn/error.h"
#include "bridgedyn/provision.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Provision ids in rules/codes/hrb1959.json. */
#define BD_METHOD1959_ID_PROBABILITIES "method-1959.probabilities"
#define BD_METHOD1959_ID_COMBINATIONS "method-1959.combinations"
#define BD_METHOD1959_ID_TRAFFIC "method-1959.traffic"
#define BD_METHOD1959_ID_ABSORPTION "method-1959.absorption"
#define BD_METHOD1959_ID_LOADING "method-1959.loading"

#define BD_METHOD1959_MAX_AXLES 16          /* axles per effect considered */
#define BD_METHOD1959_MAX_LANES 8
#define BD_METHOD1959_MAX_TRUCKS_PER_LANE 64
#define BD_METHOD1959_MAX_CANDIDATES (3 * BD_METHOD1959_MAX_AXLES + 4)
#define BD_METHOD1959_NONE ((size_t)-1)     /* "no candidate" index */

typedef enum {
  BD_M1959_FORCED = 0,  /* E1 smoothly rolling load, forced part */
  BD_M1959_FREE,        /* E2 smoothly rolling load, free oscillation */
  BD_M1959_OSCILLATING, /* E3 oscillating (bouncing) axle, hammer blow */
  BD_M1959_OBSTRUCTION, /* E4 shock from a deck obstruction */
  BD_M1959_N_EFFECTS
} bd_method1959_effect;

/* "forced", "free", "oscillating", "obstruction"; "?" when out of range. */
const char *bd_method1959_effect_name(bd_method1959_effect e);

/* 0 for pairs the paper calls physically incompatible (oscillating loads
 * with obstruction effects: only two axles can be near midspan at once), 1
 * otherwise.  Every compound candidate of bd_method1959_evaluate passes it. */
int bd_method1959_compatible(bd_method1959_effect a, bd_method1959_effect b);

/* ------------------------------------------------------------------------ */
/* Parameters (filled from the provisions, or the paper's defaults). */

/* Traffic models of p_full(L) (see bd_method1959_p_full). */
typedef enum {
  BD_M1959_TRAFFIC_POSITIONS = 0, /* heavy trucks at the critical positions (default) */
  BD_M1959_TRAFFIC_BINOMIAL = 1   /* k heavy of the N trucks of lane trains (earlier model) */
} bd_method1959_traffic_model;

/* "positions", "binomial"; NULL when out of range. */
const char *bd_method1959_traffic_model_name(int model);

typedef struct {
  /* method-1959.probabilities (the paper's stated assumptions) [-] */
  double p_free_in_phase;          /* free oscillations of two successive axles in phase */
  double p_oscillating;            /* an axle oscillates with the pulsating force */
  double p_oscillating_in_phase;   /* two successive oscillating axles in phase */
  double p_obstruction_both_lanes; /* loaded axles strike an obstruction in two lanes at once */
  double p_obstruction_middle_fifth; /* the lane's one obstruction lies in the middle fifth */
  double acceptance_threshold;     /* accept a combination when p >= this */
  double pulsating_fraction;       /* pulsating force / axle static load */
  /* method-1959.combinations (this project's reading, see the rules note) */
  double p_combination_in_phase;   /* two DIFFERENT effects in phase */
  size_t max_axles;                /* axles per effect enumerated */
  /* method-1959.traffic (the p_full model) */
  int traffic_model;               /* bd_method1959_traffic_model */
  double truck_spacing;            /* headway of trucks in a lane, front to front [m] */
  double heavy_fraction;           /* share of heavy (design) trucks [-] */
  double light_load_fraction;      /* positions model: the other trucks as a uniform load,
                                      this x design truck weight / truck_spacing [-] */
  double light_weight_fraction;    /* binomial model: light truck weight / heavy [-] */
  int count_at_least;              /* binomial model: 0 P(exactly k heavy), 1 P(at least k) */
  /* method-1959.absorption: function "reduction" [-] of the
   * vehicle-oscillation effect vs span (in the function's unit, ft; its
   * var_scale is the SI value of that unit; evaluate with
   * bd_method1959_absorption) */
  bd_function absorption;
  /* method-1959.loading (H20-S16 = HS20-44) */
  double axle_load;                /* the single axle of r(L) [N] */
  double truck_axle[3];            /* front, drive, trailer axle loads [N] */
  double truck_axle_offset[3];     /* behind the front axle [m], the first 0 */
  double lane_load;                /* uniform lane load [N/m] */
  double lane_moment_load;         /* concentrated load for moment [N] */
  size_t n_lanes;                  /* loaded lanes */
  /* Other code loadings (a provision "method-1959.loading-NAME"): */
  int combine_truck_and_lane;      /* 0: truck or lane, whichever governs (AASHO);
                                      1: truck (or tandem) + lane (AASHTO HL-93) */
  double tandem_axle;              /* each axle of a tandem alternative [N] (0: none) */
  double tandem_spacing;           /* [m] */
} bd_method1959_params;

/* Fill *out from the five provisions (any order of lookup; each must be the
 * provision with the matching BD_METHOD1959_ID_*).  A missing provision,
 * parameter or function, or a value out of range (probabilities outside
 * [0, 1], non-positive loads, ...) is BD_ERR_RULES with err->where =
 * "PROVISION-ID.parameters.NAME" (or ".functions.NAME") and err->file the
 * rules file.  *out is written only on success. */
bd_status bd_method1959_params_from_rules(const bd_provision *probabilities,
                                          const bd_provision *combinations,
                                          const bd_provision *traffic,
                                          const bd_provision *absorption,
                                          const bd_provision *loading,
                                          bd_method1959_params *out,
                                          bd_error *err);

/* Validate a filled struct (ranges as above; where = "params.FIELD"). */
bd_status bd_method1959_params_check(const bd_method1959_params *p,
                                     bd_error *err);

/* ------------------------------------------------------------------------ */
/* r(L): one axle against the full design live load, simply supported span. */

typedef struct {
  double span;          /* [m] */
  double axle_moment;   /* midspan moment of one axle_load [N m] */
  double truck_moment;  /* largest midspan moment of one design truck [N m] */
  double lane_moment;   /* midspan moment of the lane loading, one lane [N m] */
  double design_moment; /* n_lanes x max(truck, lane) [N m] */
  int lane_governs;     /* 1 when the lane loading governs (truck-or-lane rule) */
  double tandem_moment; /* midspan moment of the tandem alternative, one lane [N m] */
  double r;             /* axle_moment / design_moment [-] */
} bd_method1959_ratio;

/* Midspan moments by exact influence lines (bd_influence); the lane load is
 * integrated over the influence line (Simpson, exact for its pieces), the
 * concentrated load stands at the largest ordinate; the truck moment is the
 * maximum over all truck positions.  Errors: span not > 0 (BD_ERR_INPUT),
 * influence failures. */
bd_status bd_method1959_axle_ratio(double span, const bd_method1959_params *p,
                                   bd_method1959_ratio *out, bd_error *err);

/* ------------------------------------------------------------------------ */
/* p_full(L): probability of full live load on all lanes.  Two traffic
 * models (rules note of method-1959.traffic); both take all-truck traffic,
 * trucks truck_spacing apart front to front in every lane, each one
 * independently heavy (the full design truck) with probability
 * heavy_fraction.
 *
 * BD_M1959_TRAFFIC_POSITIONS (default): the other trucks act as a uniform
 * light load q = light_load_fraction x W / truck_spacing (W the design
 * truck's weight) over the span; c heavy trucks (real c >= 0: the last one
 * weighted by the fraction of c), truck_spacing apart, stand where they give
 * the largest midspan moment, on top of the light load (which stands for the
 * traffic between and around them).  k_lane = max(1, the c whose lane moment
 * reaches the design moment of one lane) is the number of heavy trucks the
 * lane's full load needs, at least the design truck itself; every one of
 * those critical positions must hold a heavy truck, independently in every
 * lane: p_full = heavy_fraction^(n_lanes k_lane).  k_lane does not decrease
 * with the span (the light load grows like L^2, the heavy trucks' moment
 * like L), so neither does 1 / p_full: the probability "decreases rapidly as
 * the span length increases" [HRB1959].  With the rules' values it is
 * 0.05^2 = 0.0025 while one heavy truck per lane makes the design moment and
 * 0.0021 at 300 ft (the paper's value; light_load_fraction is chosen for
 * that).  When even a lane full of heavy trucks (max(1, floor(L / spacing))
 * of them) falls short, reachable = 0 and p_full = 0.
 *
 * BD_M1959_TRAFFIC_BINOMIAL: each lane holds m = max(1, floor(L /
 * truck_spacing)) trucks of the design truck axle layout; the light ones
 * weigh light_weight_fraction of the heavy.  k = the fewest heavy trucks (N =
 * n_lanes m in all) whose largest midspan moment, placed in the middle of the
 * lane trains and shared among the lanes as best they can, together with the
 * light rest, reaches the design moment (relative tolerance 1e-9).  p_full =
 * P(exactly k of N heavy) (binomial: 0.00205 at 300 ft, 12 trucks, k = 4)
 * or, with count_at_least, P(at least k) (0.00224).  It is not monotonic in
 * the span (0.0135 at 100 ft, 0.0305 at 150 ft).  When even N heavy trucks
 * fall short, reachable = 0, k_heavy = N + 1 and p_full = 0. */
typedef struct {
  int model;               /* bd_method1959_traffic_model used */
  double span;             /* [m] */
  size_t trucks_per_lane;  /* m: trucks that fit in one lane */
  size_t n_trucks;         /* N = n_lanes m */
  size_t k_heavy;          /* binomial: fewest heavy trucks giving the design moment;
                              positions: ceil(n_lanes k_lane) */
  double k_lane;           /* positions: heavy trucks one lane needs (>= 1, real) */
  double light_load;       /* positions: the uniform light load q [N/m] */
  int reachable;
  double moment_k;         /* all-lane moment with the heavy trucks needed [N m] */
  double design_moment;    /* [N m] */
  double p_exactly;        /* binomial: P(X = k), X ~ Binomial(N, heavy_fraction) */
  double p_at_least;       /* binomial: P(X >= k) */
  double p_full;           /* the model's p_full */
} bd_method1959_traffic;

bd_status bd_method1959_p_full(double span, const bd_method1959_params *p,
                               bd_method1959_traffic *out, bd_error *err);

/* Absorption reduction [-] of the vehicle-oscillation effect at a span [m]
 * (the provision's function; NaN outside its range). */
double bd_method1959_absorption(double span, const bd_method1959_params *p);

/* ------------------------------------------------------------------------ */
/* Closed forms of the single-axle effects, [HRB1959] "Analysis for smoothly
 * rolling loads" and "Effects of vehicle springing" (Inglis' hammer blow),
 * in percent of the axle's static centreline deflection.  No argument
 * checks: invalid input gives NaN or inf (use bd_method1959_effects_closed_form
 * for checked input). */

/* Load-passage frequency n = v / (2 L) [Hz] (v [m/s], L [m]): the one place
 * of this formula (also the crossing frequency of the modes rule, sim.h). */
double bd_method1959_load_frequency(double speed, double span);
/* Damping frequency n_b [Hz] of the paper's damping term 4 pi n_b m dy/dt:
 * exactly n_b = zeta n0 (zeta the modal damping ratio). */
double bd_method1959_nb_from_zeta(double zeta, double n0);
/* n_b from the logarithmic decrement delta = ln(ratio of successive
 * amplitudes): zeta = delta / sqrt(4 pi^2 + delta^2), n_b = zeta n0.  (The
 * paper's log decrement = 2 pi n_b / n0 is the small-damping form.) */
double bd_method1959_nb_from_log_decrement(double delta, double n0);
/* E1 = 100 [1 / (1 - (n/n0)^2) - 1], valid for n < n0. */
double bd_method1959_e1_forced(double n, double n0);
/* E2 = 100 (n/n0) exp(-2 pi n_b / (4 n)) (free oscillation envelope when the
 * load reaches midspan, t = 1 / (4 n)). */
double bd_method1959_e2_free(double n, double n0, double nb);
/* E3 = 100 fraction (1/2)(A1 + A2), A_i = 1 / sqrt((1 - (f_i/n0)^2)^2 +
 * (2 n_b f_i / n0^2)^2), f_1 = N - n, f_2 = N + n: the amplitude of the
 * developed beating pattern of the two steady-state components of a
 * pulsating force fraction x axle load at vehicle frequency N [Hz] moving at
 * load frequency n, with damping kept (finite at resonance).  n_b = 0 gives
 * the paper's (1/2)(|C1| + |C2|). */
double bd_method1959_e3_oscillating(double N, double n, double n0, double nb,
                                    double fraction);

/* Single-axle effects [%], indexed by bd_method1959_effect. */
typedef struct {
  double pct[BD_M1959_N_EFFECTS];
} bd_method1959_effects;

typedef struct {
  double span;              /* [m] */
  double speed;             /* [m/s] */
  double n0;                /* bridge fundamental frequency [Hz] */
  double zeta;              /* bridge damping ratio [-] */
  double vehicle_frequency; /* N, axle bounce frequency [Hz] */
} bd_method1959_dynamics;

/* E1..E3 from the closed forms (pulsating fraction from p); E4 is set to NaN
 * (it has no closed form: the caller supplies it).  Errors (BD_ERR_INPUT,
 * where "dynamics.FIELD"): span, speed, n0, N not > 0, zeta not in [0, 1),
 * n >= n0 (the forced-part formula needs a load slower than the bridge). */
bd_status bd_method1959_effects_closed_form(const bd_method1959_dynamics *d,
                                            const bd_method1959_params *p,
                                            bd_method1959_effects *out,
                                            bd_error *err);

/* ------------------------------------------------------------------------ */
/* The combination enumeration. */

typedef struct {
  double span;                   /* [m] */
  bd_method1959_effects effects; /* single-axle effects [%], all four finite */
  int has_r;                     /* 1: use r instead of bd_method1959_axle_ratio */
  double r;                      /* [-] */
  int has_p_full;                /* 1: use p_full instead of the traffic model */
  double p_full;                 /* [-] */
  int has_absorption;            /* 1: use absorption instead of the table */
  double absorption;             /* [-] in [0, 1] */
  size_t n_axles;                /* axles per effect; 0: params max_axles */
} bd_method1959_input;

typedef struct {
  char name[40];                 /* "free-3", "free-1+obstruction-1" ... */
  char description[120];         /* in words */
  char formula[200];             /* the probability as a product, with numbers */
  size_t axles[BD_M1959_N_EFFECTS]; /* axles taken per effect */
  double probability;            /* [-] */
  int accepted;                  /* probability >= threshold */
  double increment_pct;          /* [%] of the full design live load */
} bd_method1959_candidate;

typedef struct {
  double span;                   /* [m] */
  double r;                      /* used [-] */
  double p_full;                 /* used [-] */
  double absorption;             /* used reduction of E3 [-] */
  double threshold;              /* acceptance threshold used [-] */
  int r_computed, p_full_computed, absorption_computed; /* 0: given as input */
  bd_method1959_ratio ratio;     /* valid when r_computed or p_full_computed */
  bd_method1959_traffic traffic; /* valid when p_full_computed */
  size_t n_axles;
  size_t n_candidates;
  bd_method1959_candidate candidate[BD_METHOD1959_MAX_CANDIDATES];
  double allowance_pct;          /* largest accepted increment [%] (0 if none) */
  size_t governing;              /* its index, BD_METHOD1959_NONE if none */
  /* 0 when no combination is accepted: then the method gives no allowance
   * (never read allowance_pct as "no dynamic increment") and
   * not_applicable says why, in words with the numbers. */
  int applicable;
  char not_applicable[240];
  int axle_limit_reached;        /* 1: free or oscillating with n_axles axles was
                                    accepted, so more axles might be too */
} bd_method1959_result;

/* Enumerate, in this order: forced-1..n, free-1..n, oscillating-1..n
 * (n = n_axles), obstruction-1, obstruction-2-lanes (n_lanes >= 2),
 * free-1+obstruction-1, free-1+oscillating-2.  Probabilities (the products
 * of [HRB1959], p = p_full):
 *   forced-k            p                       (locked to the load: no phase factor)
 *   free-k              p pf^(k-1)              (pf = p_free_in_phase)
 *   oscillating-k       p po po_ph^(k-1)        (po = p_oscillating, po_ph its in-phase)
 *   obstruction-1       p pm                    (pm = p_obstruction_middle_fifth)
 *   obstruction-2-lanes p pb pm pf              (pb = p_obstruction_both_lanes)
 *   free-1+obstruction-1  p pm pc               (pc = p_combination_in_phase)
 *   free-1+oscillating-2  p po po_ph pc
 * accepted when p >= threshold (a relative allowance of 64 machine epsilons
 * absorbs the rounding of the products, so a probability equal to the
 * threshold on paper is accepted).  Increment = sum_e axles_e E_e r, E3 times
 * (1 - absorption).  Errors: invalid params, span not > 0, non-finite effect,
 * r not > 0, p_full or absorption outside [0, 1], n_axles > MAX_AXLES
 * (BD_ERR_INPUT, where "input.FIELD"). */
bd_status bd_method1959_evaluate(const bd_method1959_input *in,
                                 const bd_method1959_params *p,
                                 bd_method1959_result *out, bd_error *err);

#ifdef __cplusplus
}
#endif

#endif
