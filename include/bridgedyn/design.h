/* bridgedyn/design.h - the design job: the five steps of the 1959 procedure.
 *
 * bd_design_run() follows the [HRB1959] design procedure (its closing design
 * procedure) for any valid bd_model and fills ONE result struct, which the
 * CLI writes as JSON and a report renders:
 *
 *  1. frequency: the modes (closed form or FE) and the section working
 *     (bd_model.section[]), the cross-checks of bd_freqcheck (EN 1991-2 band,
 *     n0 = 17.75/sqrt(delta0)) with a flag when f1 lies outside the band, and
 *     the loaded frequency with the design vehicle (Rayleigh, mass-normalised
 *     modes): f_loaded = f1 / sqrt(1 + sum_j M_j phi_1(x_j)^2),
 *     M_j = static axle load / g, axles at the front-axle position of the
 *     largest static midspan moment of the reference span;
 *  2-3. the 1959 method (method1959.h): the single-axle effects E1..E4 in
 *     percent of the axle's static deflection at the section of the largest
 *     static deflection ("centreline"), computed by the simulation core at
 *     every design speed, the largest over the speeds taken:
 *       E1 + E2 = 100 (DAF_w - 1) of one axle_load moving force
 *                 (bd_moving_force_run), split with the E1 closed form;
 *       E3      = 100 (DAF_w(A_v = +-0.25) - DAF_w(A_v = 0)) of the single
 *                 axle (library vehicle or sprung mass) with the initial
 *                 bounce A_v = pulsating fraction ([HumarKashif1993] eq. (12): A_v is
 *                 the pulsating force over the spring load), the larger sign;
 *       E4      = 100 (DAF_w(plank) - DAF_w(flat)) of the same axle over the
 *                 idealised plank hub path (bd_road_feature_plank_hub) at
 *                 BD_DESIGN_PLANK_POSITIONS places in the middle fifth of the
 *                 reference span, loss of contact included, the largest;
 *     the closed forms beside them (bd_method1959_effects_closed_form);
 *     overrides from the input win.  Then r(L), p_full(L), the candidates,
 *     accepted / rejected, the allowance (bd_method1959_evaluate);
 *  4. the member-stress note, with the simulated reaction (end shear) DAF;
 *  codes: bd_codes_compare over every provision with three method rows: the
 *     1959 allowance, the Humar-Kashif envelope (max over phi in [0, 2.5] of
 *     the sprung-mass DAF at kappa = vehicle mass / reference-span mass and
 *     alpha of the highest design speed; BD_DESIGN_HK_POINTS values of phi,
 *     the best refined; the same at every alpha of the envelope curve)
 *     and the simulated characteristic DAF (bd_sim_run: the user's vehicles,
 *     speeds and road; mean + k sigma);
 *  5. resonance: bd_resonance_check with the frequencies, spans, speed range
 *     (the input's speeds and the design speeds), deck features, axle
 *     spacings, the critical speed of the sweep, pedestrians.
 * Whatever the file does not give takes a documented default and is listed
 * in result.assumption[] (one sentence each; dimensional numbers as SI
 * quantity marks, quantity.h, that display_units.h bd_display_text renders in
 * the project's units).
 *
 * Core layer: no rules loading, no printing.  The caller passes the loaded
 * provisions (an array of pointers, see codes.h) and the single design axle
 * (the library vehicle rules/vehicles/<id>.json read by the io layer, or
 * none: then a sprung mass).
 * Units: SI in every field except the *_pct fields (percent).
 * Ownership: bd_design_result is transparent and large (~1 MB): allocate it
 * with bd_design_result_alloc, free with bd_design_result_free (NULL-safe).
 * bd_design_run allocates its workspaces and frees them before returning.
 */
#ifndef BRIDGEDYN_DESIGN_H
#define BRIDGEDYN_DESIGN_H

#include <stddef.h>

#include "bridgedyn/codes.h"
#include "bridgedyn/deck_modes.h"
#include "bridgedyn/error.h"
#include "bridgedyn/freqcheck.h"
#include "bridgedyn/method1959.h"
#include "bridgedyn/model.h"
#include "bridgedyn/plausibility.h"
#include "bridgedyn/provision.h"
#include "bridgedyn/resonance.h"
#include "bridgedyn/response.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/stats.h"
#include "bridgedyn/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BD_DESIGN_MAX_MODES 8
#define BD_DESIGN_MAX_ASSUMPTIONS 40
#define BD_DESIGN_TEXT 320
#define BD_DESIGN_HK_POINTS 101      /* phi = 0, 0.025, ..., 2.5: D(phi) oscillates (HumarKashif1993 Fig. 4), a 0.1 step misses peaks */
/* Below this S/L the envelope uses one sprung mass ([HumarKashif1993]: S/L <= 0.05
 * gives about the single-mass value), above it a two-axle body. */
#define BD_DESIGN_HK_MIN_S_OVER_L 0.05
#define BD_DESIGN_HK_PHI_MAX 2.5     /* [HumarKashif1993] practical range of phi */
/* The envelope curve D_max(alpha) ([HumarKashif1993] Fig. 14/16): at each of
 * BD_DESIGN_HK_ALPHAS speed parameters the maximum over a phi grid in
 * [0, BD_DESIGN_HK_PHI_MAX], its BD_DESIGN_HK_PEAKS highest interior peaks
 * refined by Brent's method (gsl_min) between their grid neighbours to a
 * bracket of BD_DESIGN_HK_PHI_TOL.  The design row's grid is the
 * BD_DESIGN_HK_POINTS of the drawn D(phi); the other rows need the maximum
 * only: a step of BD_DESIGN_HK_ROW_STEP x alpha (D(phi) oscillates with a
 * period of 2 alpha or more: the number of vehicle cycles on the span is
 * phi / (2 alpha)), between the design row's step and BD_DESIGN_HK_ROW_STEP_MAX.
 * The alpha grid is even: row BD_DESIGN_HK_ALPHA_DESIGN is the highest design
 * speed, row 0 BD_DESIGN_HK_ALPHA_LOW x the lower of the lowest design
 * speed's alpha and half the highest one's (never below
 * BD_DESIGN_HK_ALPHA_FLOOR x the highest), the last row one step beyond. */
#define BD_DESIGN_HK_ALPHAS 8
#define BD_DESIGN_HK_ALPHA_DESIGN 6
#define BD_DESIGN_HK_ALPHA_LOW 0.8
#define BD_DESIGN_HK_ALPHA_FLOOR 0.2
#define BD_DESIGN_HK_ROW_STEP 0.5
#define BD_DESIGN_HK_ROW_STEP_MAX 0.1
#define BD_DESIGN_HK_PEAKS 2
#define BD_DESIGN_HK_PHI_TOL 1e-3
#define BD_DESIGN_PLANK_POSITIONS 3  /* start, middle, end of the middle fifth */
#define BD_DESIGN_DEFAULT_SPEEDS 5   /* design speeds taken from $.speeds */
#define BD_DESIGN_SPEED_FRACTION 0.5 /* ... those >= this x the highest */
#define BD_DESIGN_WHEEL_RADIUS 0.5   /* default wheel radius of the hub path [m] */
#define BD_DESIGN_AXLE_ID "h20-s16-axle-hrb1959"
/* The p_full(L) curve of the sheet: spans [m] (20 ft to about 500 ft). */
#define BD_DESIGN_PFULL_POINTS 33
#define BD_DESIGN_PFULL_MIN 6.0
#define BD_DESIGN_PFULL_MAX 150.0
/* Plank runs: road_resolution [m] of the time step (resolves the ~0.37 m hub
 * path with ~40 steps) and the approach length [m]. */
#define BD_DESIGN_PLANK_RESOLUTION 0.01
#define BD_DESIGN_APPROACH 20.0

/* Name of bd_design_spec.probability[k] ("p_free_in_phase", ...), NULL
 * beyond BD_DESIGN_N_PROBABILITIES. */
const char *bd_design_probability_name(size_t k);

/* The parts of the job (flags of bd_design_options.parts).  Each command
 * runs only what it shows: `resonance` steps 1 and 5 (without the sweep's
 * critical speed), `codes` steps 1-3, the envelope and the sweep (its rows
 * are compared with the simulated DAF), `design` all. */
typedef enum {
  BD_DESIGN_PART_FREQUENCY = 1u << 0,  /* step 1: modes, cross-checks, loaded frequency */
  BD_DESIGN_PART_METHOD = 1u << 1,     /* steps 2-3 and the Humar-Kashif envelope
                                          (the single-axle runs) */
  BD_DESIGN_PART_SIMULATION = 1u << 2, /* the sweep: per-speed statistics, the
                                          critical crossing's history, convergence */
  BD_DESIGN_PART_CODES = 1u << 3,      /* the code comparison (needs METHOD; compared with
                                          the simulated DAF when SIMULATION runs too) */
  BD_DESIGN_PART_RESONANCE = 1u << 4,  /* step 5 (the sweep's critical speed row only
                                          with SIMULATION) */
  BD_DESIGN_PART_ALL = 0x1fu
} bd_design_part;

/* parts with every part they need added (0: all); step 4 (the member note)
 * runs when METHOD and SIMULATION both do. */
unsigned bd_design_parts_needed(unsigned parts);

/* What the caller passes besides the model. */
typedef struct {
  const bd_provision *const *prov; /* loaded provisions (codes.h) */
  size_t n_prov;
  int has_axle;                    /* 1: axle below is the library vehicle */
  bd_vehicle axle;                 /* single design axle (one body) */
  char axle_name[BD_TEXT_MAX];     /* its name, for the report */
  int threads;                     /* OpenMP threads, 0 default */
  /* Progress (may be NULL): called with the stage in words, the work done
   * and its total (0 when the stage has no count), from one thread at a
   * time; done == total closes a counted stage.  For a terminal display. */
  void (*progress)(void *ctx, const char *stage, size_t done, size_t total);
  void *progress_ctx;
  unsigned parts;                  /* bd_design_part flags; 0: all */
  const bd_modes *modes;           /* the model's modes (bd_sim_modes_params), solved by the
                                      caller; NULL: solved here */
  const bd_deck_modes *deck_modes; /* a deck with width (bridge.type beam_torsion, plate):
                                      its modes (bd_sim_modes_params), solved by the caller;
                                      NULL: solved here; ignored for the beam */
} bd_design_options;

bd_design_options bd_design_options_default(void);

/* Step 1. */
typedef struct {
  int modes_method;                 /* bd_modes_method used */
  size_t n_modes;
  double frequency[BD_DESIGN_MAX_MODES]; /* first modes [Hz] */
  double f1;                        /* [Hz] */
  size_t ref_span;                  /* reference span: the longest (0-based) */
  double ref_L;                     /* [m] */
  double ref_mass;                  /* mass of the reference span [kg] */
  double ref_EI;                    /* EI at its midspan [N m^2] */
  double ref_m;                     /* mass per length at its midspan [kg/m] */
  double f1_formula;                /* pi / (2 L^2) sqrt(EI / m) of the reference span as a
                                       simple span [Hz] (beam theory; = f1 for one
                                       uniform simply supported span) */
  bd_freqcheck check;
  int outside_band;                 /* band applicable and f1 outside it */
  /* loaded frequency (Rayleigh) */
  double x_midspan;                 /* midspan of the reference span [m] */
  double front_position;            /* front axle at the largest static moment [m] */
  size_t n_axles_on;                /* design-vehicle axles on the bridge there */
  double axle_x[BD_MAX_AXLES];      /* [m] */
  double axle_mass[BD_MAX_AXLES];   /* static load / g [kg] */
  double axle_phi1[BD_MAX_AXLES];   /* phi_1 at the axle [kg^-1/2] */
  double added;                     /* sum M_j phi_1(x_j)^2 [-] */
  double f_loaded;                  /* [Hz] */
  int direction;                    /* +1 / -1: travel of the design vehicle at that
                                       position (the larger of the directions enveloped) */
} bd_design_frequency;

/* The design vehicle's exact static extremes (influence lines, every
 * position; step 1, no simulation), enveloped over the directions it may
 * travel: both, unless the input fixes the first vehicle's "direction".  A
 * design vehicle is not symmetric in general, and on unequal spans the
 * reversed vehicle governs some effects. */
typedef struct {
  int forward, backward;            /* 1: that direction is in the envelope */
  int direction_given;              /* 1: the input fixed the direction */
  bd_static_envelope env;           /* per span and support [N m, m, N] */
  int span_moment_dir[BD_MAX_SPANS];          /* +1 / -1: direction that governs */
  int span_deflection_dir[BD_MAX_SPANS];
  int support_hogging_dir[BD_MAX_SPANS + 1];
  int support_reaction_dir[BD_MAX_SPANS + 1];
} bd_design_statics;

/* Single-axle effects at one design speed [%]. */
typedef struct {
  double speed;                     /* [m/s] */
  double n;                         /* load-passage frequency v / (2 L) [Hz] */
  int e1_closed_ok;                 /* closed forms defined (n < n0) */
  double daf_rolling;               /* moving single axle, deflection DAF [-] */
  double rolling_pct;               /* E1 + E2 simulated [%] */
  double e1_pct, e2_pct;            /* the split [%] */
  double daf_still, daf_bounce_pos, daf_bounce_neg; /* sprung axle, A_v 0, +A, -A */
  double e3_pct;                    /* [%] */
  double daf_plank[BD_DESIGN_PLANK_POSITIONS];
  size_t plank_losses;              /* contact losses over the plank runs */
  double e4_pct;                    /* [%] */
  bd_method1959_effects closed;     /* closed forms (E4 0: none) */
} bd_design_effect_speed;

/* Steps 2-3. */
typedef struct {
  size_t n_speeds;
  bd_design_effect_speed at[BD_DESIGN_MAX_SPEEDS];
  double axle_load;                 /* single axle [N] (rules loading) */
  double pulsating_fraction;        /* A_v [-] */
  double vehicle_frequency;         /* N, bounce of the design axle [Hz] */
  double axle_mass;                 /* total mass of the design axle [kg] */
  double wheel_radius;              /* [m] */
  double plank_position[BD_DESIGN_PLANK_POSITIONS]; /* board start [m] */
  bd_method1959_effects computed;   /* max over the speeds [%] */
  size_t computed_speed[BD_M1959_N_EFFECTS]; /* index of the speed of each max */
  bd_method1959_effects closed_max; /* closed forms, max over the speeds (E4 0) */
  int overridden[BD_M1959_N_EFFECTS];
  bd_method1959_effects used;       /* what went into the enumeration [%] */
  bd_method1959_params params;      /* rules + overrides */
  bd_method1959_result method;
  double allowance_factor;          /* 1 + allowance / 100 [-]; 1 when not applicable */
  /* p_full(L) of the traffic model used, and of the binomial model beside it,
   * over BD_DESIGN_PFULL_POINTS spans from BD_DESIGN_PFULL_MIN to
   * max(BD_DESIGN_PFULL_MAX, 1.5 reference span) [m] (p_full not computed: 0) */
  size_t n_curve;
  double curve_span[BD_DESIGN_PFULL_POINTS];
  double curve_p[BD_DESIGN_PFULL_POINTS];
  double curve_p_binomial[BD_DESIGN_PFULL_POINTS];
} bd_design_method;

/* Step 4. */
typedef struct {
  char note[BD_DESIGN_TEXT * 2];
  double daf_reaction;              /* simulated end-shear (reaction) DAF, max over speeds [-] */
  double speed_reaction;            /* [m/s] */
  double daf_moment;                /* simulated mean moment DAF, max over speeds [-] */
} bd_design_members;

/* Humar-Kashif envelope. */
typedef struct {
  double speed;                     /* highest design speed [m/s] */
  double alpha;                     /* v / (2 L f1) [-] */
  double kappa;                     /* vehicle mass / bridge mass [-] */
  double s_over_l;                  /* first to last axle over the reference span [-] */
  int two_axle;                     /* 1: a two-axle body (S/L >= BD_DESIGN_HK_MIN_S_OVER_L),
                                       0: one sprung mass */
  double vehicle_mass;              /* [kg] */
  double phi[BD_DESIGN_HK_POINTS];
  double daf[BD_DESIGN_HK_POINTS];  /* deflection DAF (phi = 0: moving force) */
  double envelope;                  /* max over phi at alpha (refined; = curve_d_max of the
                                       design row) [-] */
  double phi_at;                    /* phi of the max */
  /* D_max(alpha): per row of the alpha grid (design.h BD_DESIGN_HK_ALPHAS) */
  double curve_alpha[BD_DESIGN_HK_ALPHAS];
  double curve_speed[BD_DESIGN_HK_ALPHAS]; /* v = alpha 2 L f1 [m/s] */
  double curve_d_max[BD_DESIGN_HK_ALPHAS]; /* max over phi in [0, BD_DESIGN_HK_PHI_MAX] [-] */
  double curve_phi[BD_DESIGN_HK_ALPHAS];   /* phi of that max [-] */
} bd_design_envelope;

#define BD_DESIGN_HIST_MAX 4000 /* points of the sampled time history */

/* One speed of the sweep: the statistics over the road profiles of every
 * DAF measure (stats.h; n = 1 profile without a random road). */
typedef struct {
  double speed;                     /* [m/s] */
  bd_stats daf_deflection, daf_moment, fdaf_deflection, fdaf_moment;
} bd_design_speed_stats;

/* The midspan deflection history of one crossing (profile 0), sampled for
 * plotting (history.h). */
typedef struct {
  double history_speed;             /* [m/s] */
  double x_section;                 /* section of the history [m] */
  size_t n_hist;
  double t[BD_DESIGN_HIST_MAX];       /* [s] */
  double w_static[BD_DESIGN_HIST_MAX];/* static axle loads at the same positions [m, down +] */
  double w_total[BD_DESIGN_HIST_MAX]; /* total deflection [m, down +] */
} bd_design_history;

/* The dt/2 rerun at the critical speed (sim.h, bd_sim_summary). */
typedef struct {
  int checked;                      /* 0: analysis.convergence_check off, or moving forces */
  double speed;                     /* the critical speed [m/s] */
  double dt;                        /* step of the sweep there [s] */
  double dt_half;                   /* [s] */
  double daf_moment_half_dt;        /* [-] */
  double change_moment;             /* relative change of the moment DAF [-] */
  double change_deflection;         /* [-] */
  double change_reaction;           /* largest over the supports' reaction DAFs [-]; -1: not
                                       checked (sim.h) */
  /* the modes check (n against 2n modes at the same speed, sim.h) */
  int modes_checked;
  size_t n_modes, n_modes_check;
  double daf_moment_modes;          /* moment DAF with n_modes_check modes [-] */
  double change_moment_modes;       /* relative change of the moment DAF [-] */
  double change_deflection_modes;   /* [-] */
  double change_reaction_modes;     /* [-]; -1: not checked */
} bd_design_convergence;

/* The check of a sweep's summary; critical = the sweep's result at
 * summary->i_critical. */
bd_design_convergence bd_design_convergence_of(const bd_sim_summary *summary,
                                               const bd_sim_speed *critical);

/* Simulated DAF statistics (bd_sim_run). */
typedef struct {
  size_t n_speeds;
  size_t n_profiles;
  double k;                         /* characteristic = mean + k sd */
  double daf_mean;                  /* largest mean moment DAF [-] */
  double speed_mean;                /* [m/s] */
  double daf_char;                  /* largest characteristic moment DAF [-] */
  double speed_char;                /* [m/s] */
  double sd_char;                   /* sd at that speed */
  double critical_speed;            /* largest mean deflection DAF [m/s] */
  double daf_deflection;            /* that DAF [-] */
  size_t contact_losses;
  double confidence;                /* level of the intervals of per_speed[] */
  bd_design_speed_stats per_speed[BD_MAX_SPEEDS]; /* [n_speeds] */
  bd_design_convergence convergence;
  bd_design_history history;        /* at critical_speed, midspan of the reference span */
} bd_design_simulation;

/* ---- a deck with width (bridge.type beam_torsion, plate; deck.h) ----
 *
 * Step 1 lists the deck's modes (deck_modes.h, every kind) in
 * bd_design_frequency.frequency[] and takes f1 = the first bending mode
 * (bd_deck_modes_first_bending: bending, or the plate mode (1, 1)) for the
 * 1959 method, the frequency cross-checks, the codes and the alpha rows of
 * the resonance check; the resonance bands and speed rows cover every mode
 * listed (torsion and transverse ones included).  The single-axle runs of
 * the 1959 method, the Humar-Kashif envelope, the loaded frequency and the
 * static envelope use the deck's bending beam (the section's EI and mass:
 * [GuptaTraillNash1980] model A; an axle on the centre line excites no
 * torsion mode).  The simulation is the deck sweep of simulate.h: constant
 * wheel forces (bd_simulate_deck) or, for a sprung vehicle, a road or
 * braking, the interaction (bd_simulate_deck_vbi); the DAFs are the DAmF at
 * the governing point (x, y), the point of the largest static effect. */
#define BD_DESIGN_DECK_NY 21     /* points across the width of the shape plot */
#define BD_DESIGN_DECK_SHAPES 4  /* first modes whose shape across the width is kept */

/* One speed of the deck sweep. */
typedef struct {
  double speed;                         /* [m/s] */
  /* DAmF over the road profiles (bd_sim_stats: mean, sd, max, characteristic
   * = mean + k sd, the beam's rule; one profile with constant forces) [-] */
  bd_stats daf_deflection, daf_moment;
  double fdaf_deflection, fdaf_moment;  /* FDAmF of road profile 0 [-] */
  bd_load_point point_deflection;       /* governing point: largest static deflection [m] */
  bd_load_point point_moment;           /* largest static moment [m] */
  double static_deflection;             /* its static maximum [m] */
  double static_moment;                 /* [N m] (beam_torsion) or [N m/m] (plate Mx) */
  size_t contact_losses;                /* over every profile */
} bd_design_deck_speed;

typedef struct {
  bd_deck_type type;                /* BD_DECK_BEAM: nothing below is set */
  double width;                     /* [m] */
  double vehicle_y;                 /* centre line of vehicle 0 [m] (deck.h) */
  double track;                     /* its wheel-line spacing [m] */
  size_t n_lanes;
  double lane_y[BD_MAX_LANES];      /* lane centre lines (bd_model_lane_y) [m] */
  /* the modes listed in bd_design_frequency.frequency[] (same count) */
  bd_mode_kind kind[BD_DESIGN_MAX_MODES];
  size_t order_m[BD_DESIGN_MAX_MODES]; /* order within the kind / half-waves along */
  size_t order_n[BD_DESIGN_MAX_MODES]; /* plate: transverse order */
  double damping[BD_DESIGN_MAX_MODES]; /* ratio [-] */
  bd_deck_mode_shape shape[BD_DESIGN_MAX_MODES];
  size_t n_modes_total;             /* modes of the deck solution (may exceed the list) */
  size_t i_bending;                 /* index of f1 in the list */
  double f1_beam;                   /* first mode of the bending beam [Hz] (the single-axle runs) */
  /* shapes across the width of the first n_shapes modes at their x_max,
   * each scaled to +1 at its largest |phi| */
  size_t n_shapes;
  double y[BD_DESIGN_DECK_NY];      /* [m], +width/2 (left) first */
  double across[BD_DESIGN_DECK_SHAPES][BD_DESIGN_DECK_NY]; /* [-] */
  /* the sweep (BD_DESIGN_PART_SIMULATION) */
  int interaction;                  /* 1: bd_simulate_deck_vbi, 0: constant wheel forces */
  size_t n_points;                  /* response points (bd_simulate_deck_points) */
  size_t n_profiles;                /* road profiles per speed */
  size_t n_speeds;
  bd_design_deck_speed per_speed[BD_MAX_SPEEDS];
  size_t i_governing;               /* speed of the largest mean moment DAmF (both sweeps
                                       give the moment; the first of equal) */
  size_t i_characteristic;          /* speed of the largest characteristic moment DAmF */
} bd_design_deck;

/* 1 when the deck sweep of md is the interaction (bd_simulate_deck_vbi): a
 * vehicle that is not a set of constant forces, driving forward; 0 for
 * constant wheel forces (bd_simulate_deck, which refuses a backward one).
 * The one rule for `simulate` and the design. */
int bd_design_deck_interaction(const bd_model *md);

typedef struct {
  unsigned parts;                   /* the parts computed (bd_design_part flags) */
  double design_speed_min, design_speed_max; /* [m/s] */
  bd_design_frequency frequency;
  bd_design_statics statics;        /* step 1: static extremes, both directions */
  bd_design_method method;
  bd_design_members members;
  bd_design_envelope envelope;
  bd_design_simulation simulation;
  bd_codes_input codes_input;
  bd_codes_table codes;
  bd_resonance_input resonance_input;
  bd_resonance_result resonance;
  bd_design_deck deck;              /* a deck with width (type BD_DECK_BEAM: the beam) */
  bd_warnings warnings;             /* plausibility findings (plausibility.h): the vehicles
                                       before the run, the sweep, the DAF against the codes */
  unsigned long seed;               /* road seed used by the simulation */
  size_t n_assumptions;
  char assumption[BD_DESIGN_MAX_ASSUMPTIONS][BD_DESIGN_TEXT];
} bd_design_result;

bd_design_result *bd_design_result_alloc(void);
void bd_design_result_free(bd_design_result *r);

/* Rayleigh estimate of the loaded first frequency [Hz]:
 * f1 / sqrt(1 + sum_j mass[j] phi1[j]^2), phi1 mass-normalised [kg^-1/2]. */
double bd_design_loaded_frequency(double f1, const double *mass, const double *phi1, size_t n);

/* The design speeds of the model: $.design.speeds, else up to
 * BD_DESIGN_DEFAULT_SPEEDS of the speeds of $.speeds that are at least
 * BD_DESIGN_SPEED_FRACTION of the highest (first, last, evenly between);
 * returns the count (into v[BD_DESIGN_MAX_SPEEDS]), *defaulted = 1 when the
 * default was used. */
size_t bd_design_speeds(const bd_model *md, double *v, int *defaulted);

/* The frequency cross-checks of step 1 (bd_freqcheck_compute with the
 * provisions en1991-2.freq-limits, en1991-2.n0-deflection, en1991-1-4.f2
 * found among prov[0..n_prov-1]; those absent are not evaluated). */
bd_status bd_design_freqcheck(const bd_bridge *b, double f1, const bd_provision *const *prov,
                              size_t n_prov, bd_freqcheck *out, bd_error *err);

/* The five steps (see above).  Errors: those of the modules called (input,
 * numerical, BD_ERR_RULES for missing hrb1959 or resonance provisions). */
bd_status bd_design_run(const bd_model *md, const bd_design_options *o, bd_design_result *out,
                        bd_error *err);

#ifdef __cplusplus
}
#endif

#endif
