/* bridgedyn/vbi.h - coupled vehicle-bridge interaction (VBI): one crossing.
 *
 * Degrees of freedom: the bridge modal coordinates q_i (mass-normalised
 * modes: q_i'' + 2 zeta_i w_i q_i' + w_i^2 q_i = sum_c F_c phi_i(x_c)) and the
 * vehicle DOFs of vehicle.h (bounce, pitch, axle hop; positive DOWN, from
 * static equilibrium).  Coupling through the tyre contact points x_c(t):
 * the tyre's lower end follows the ground g = w(x_c, t) - r(x_c) (down
 * positive: w positive down, road r positive UP, road.h), so the tyre
 * compression is  D = u_axle - w(x_c) + r(x_c)  and its rate
 * D' = u_axle' - phi.q' - v phi'.q + v r'  (the convective terms, v = dx_c/dt).
 * The tyre force F_c = P_c + k_t D + c_t D' (P_c the static axle load) pushes
 * the bridge down through phi_i(x_c); a rigid tyre is the constraint D = 0
 * (Lagrange multiplier = tyre force increment).  Pin joints and locked
 * friction suspensions are constraints too (Lagrange multipliers).
 *
 * Integration (bd_vbi_params.integrator):
 *   - BD_VBI_EXACT_MODAL (default): every bridge mode is advanced by its
 *     exact discrete-time solution over the step for a modal force linear
 *     within the step (modal_step.h, the recursion of the moving-force
 *     path), the vehicle by Newmark average acceleration; the two are
 *     coupled implicitly through the contact forces at the step end, so the
 *     coupled step is unconditionally stable and second order (tested), and
 *     the step no longer has to resolve the highest bridge mode: it follows
 *     the vehicle, the road and the response sampling (time step below).
 *     The contact forces are the unknowns of a small system (vehicle block
 *     by Schur complement, its factorisation reused while nothing switches),
 *     so a step costs O(nm m^2 + m^3 + nv^2) for nm modes and m contacts.
 *   - BD_VBI_NEWMARK (the reference): Newmark average acceleration
 *     (beta = 1/4, gamma = 1/2) of the whole coupled system, effective
 *     matrix assembled at the end of each step from the contact positions;
 *     bridge_mode_fraction then bounds the step.
 * Before the first axle enters, the bridge is at rest and only the vehicle
 * block is integrated (its factorisation reused while nothing changes).
 *
 * Nonsmooth events, located inside the step (the step is cut at the
 * linearly interpolated zero of the event function, repeated until no event
 * lies inside, then the state is switched - no smoothing):
 *   - loss of contact: a tyre force that would be tensile (F_c < 0) is set
 *     to 0 and the axle flies; it lands when its compression returns > 0;
 *     each loss is recorded (time, position, vehicle, axle);
 *   - friction slider stick -> slip when |friction force| reaches its limit,
 *     slip -> stick when the sliding velocity changes sign
 *     (Ref: [GuptaTraillNash1980] Fig. 4, bilinear hysteretic axle law).
 *
 * Braking (Ref: [GuptaTraillNash1980] Fig. 5): from the instant the front
 * axle passes brake_x, the braking force rises linearly over brake_rise_time
 * to brake_ratio x weight and stays; speed and position are integrated; the
 * horizontal inertia force of each body (its share m_b/M of the braking
 * force at its mass-centre height) pitches the body nose down (axle-load
 * transfer); no horizontal force is passed through joints (assumption).  The
 * run stops moving when the speed falls to stop_speed (then the free window).
 *
 * Initial bounce (Ref: [HumarKashif1993] eq. (11)-(12)): the first body of a
 * vehicle may start displaced p = A_v g / w_v^2 DOWNWARD from its static
 * position, at rest (w_v = bd_vehicle_bounce_omega of body 0); the other
 * DOFs start in static equilibrium with it.  Sign as [HumarKashif1993] eq. (12), whose
 * moving oscillating force is m g (1 + A_v cos w_v t) downward: A_v > 0 =
 * spring compressed (extra load on entry), A_v < 0 = body above its static
 * position, entering "on its way down" ([HumarKashif1993]'s critical sign).
 *
 * The run: vehicles start at their start positions (default: front axle at
 * -approach_length with a road, at 0 on a flat road), in static equilibrium
 * on the road; the bridge is at rest.  Responses are recorded (bd_response)
 * from the first axle's entry until the last axle leaves, plus
 * free_vibration_time.  modes == NULL: rigid ground (no bridge; the run ends
 * when the last axle passes x = 0 plus the free window; resp must be NULL).
 *
 * Constraints that start to act (a slider locks, a rigid tyre lands) get
 * their rates projected (a massless DOF takes the whole correction, else a
 * mass-weighted, momentum-conserving plastic impact), so that the
 * trapezoidal rule carries no velocity mismatch.
 *
 * Limitations (stated, not hidden): massless DOFs (massless axles, or a
 * body's massless pitch) are integrated by the same trapezoidal rule; with
 * a viscous damper on such a DOF (first-order behaviour) a kink in the
 * input leaves an undamped (-1)^n ripple in its velocity: give such axles a
 * small mass.  Horizontal dynamics: only the braking law above.  The lane
 * index does not move the load across the deck (planar beam).
 *
 * Static reference of the DAF (bd_daf, response.h definitions): one vehicle,
 * or a group travelling the same way at one speed without braking: the
 * exact static extremes of the platoon at its start spacing
 * (bd_response_daf); any other group (meeting traffic, different speeds,
 * braking in a group): the exact static response of the static axle loads
 * along the actual trajectories, tracked at every section (vbi_static.c);
 * for a platoon both are the same.
 *
 * Time step (bd_vbi_params, defaults documented there): the smallest of
 * crossing time / steps_per_crossing, vehicle_mode_fraction x the period of
 * bd_vehicle_max_omega, road_resolution / speed (with a road), and
 *   exact modal: response_mode_fraction x the period of the FIRST mode (the
 *                sampling of the response maxima);
 *   Newmark:     bridge_mode_fraction x the period of the highest mode kept;
 * before the
 * bridge is loaded only the vehicle and road terms apply (the approach is
 * integrated with that larger step, and the last approach step is cut to
 * land on the bridge entry).
 *
 * Ownership: bd_vbi_run allocates its workspace once per call and frees it;
 * no allocation inside the time loop.  Thread-safe for distinct resp (one
 * bd_modes and one bd_road may be shared, read-only).
 */
#ifndef BRIDGEDYN_VBI_H
#define BRIDGEDYN_VBI_H

#include <stddef.h>

#include "bridgedyn/error.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/response.h"
#include "bridgedyn/road.h"
#include "bridgedyn/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BD_VBI_MAX_VEHICLES 4
#define BD_VBI_MAX_EVENTS 64
/* A crossing stops with BD_ERR_NUMERIC after more contact losses than this
 * per wheel (contact): wheels that leave the road at almost every step (a
 * rigid tyre following every kink of a rough profile) give no meaningful
 * result and can run for minutes; a real crossing has a handful. */
#define BD_VBI_MAX_LOSSES_PER_CONTACT 1000

/* One vehicle of a crossing. */
typedef struct {
  bd_vehicle vehicle;
  size_t lane;           /* lane index (recorded; the planar beam model puts
                            every lane on the bridge axis) */
  double y;              /* centre line across a 2-D deck [m] (deck.h; the
                            beam: no effect; default 0) */
  double track;          /* wheel-line spacing on a 2-D deck [m]: each axle
                            load shared equally by the lines y +- track/2;
                            0 (default): one line at y (vbi_deck.h) */
  double start_x;        /* front axle position at t = 0 [m]; NaN = default:
                            -approach_length with a road, 0 on a flat road
                            (direction -1: L + approach_length, L); for
                            vehicle k > 0 with headway > 0: headway behind
                            vehicle k-1's front axle */
  double headway;        /* [m] front axle to front axle (used when start_x
                            is NaN, k > 0; default 0) */
  double speed;          /* initial speed [m/s] > 0 */
  int direction;         /* +1: increasing x (default), -1: decreasing x */
  double initial_bounce; /* A_v [-] of the first body (0 = none) */
  int braking;           /* 1: brake (below) */
  double brake_x;        /* front axle position where braking starts [m] */
  double brake_ratio;    /* final braking force / weight [-] ([GuptaTraillNash1980]: 0.6) */
  double brake_rise_time;/* linear rise time [s] ([GuptaTraillNash1980]: C_t x bridge period) */
} bd_vbi_vehicle;

/* Defaults: lane 0, start NaN, speed 20 m/s, direction +1, no bounce, no
 * braking, brake_ratio 0.6, brake_rise_time 0.5 s; vehicle copied in. */
bd_vbi_vehicle bd_vbi_vehicle_default(const bd_vehicle *v);

/* Linear solver of each step. */
typedef enum {
  /* Newmark: Schur complement on the vehicle block, the modal diagonal plus
   * one rank-one term per elastic tyre on the bridge inverted by Woodbury,
   * dense LU of the vehicle block (O(nm m^2 + nr^3)).  Exact modal: the
   * vehicle block (block diagonal by vehicle) factorised and inverted per
   * vehicle, so a step costs O(sum of the vehicles' sizes squared), linear
   * in the number of vehicles (default) */
  BD_VBI_SOLVER_SCHUR = 0,
  /* dense LU with partial pivoting of the whole system (Newmark) or of the
   * whole vehicle block (exact modal): the reference */
  BD_VBI_SOLVER_DENSE = 1
} bd_vbi_solver;

/* Time integrator of the coupled step (see the file comment). */
typedef enum {
  BD_VBI_EXACT_MODAL = 0, /* exact modal propagator + Newmark vehicle (default) */
  BD_VBI_NEWMARK = 1      /* Newmark average acceleration of everything (reference) */
} bd_vbi_integrator;

typedef struct {
  double dt;                  /* time step [s]; 0 = the rule below */
  bd_vbi_integrator integrator; /* default BD_VBI_EXACT_MODAL */
  size_t steps_per_crossing;  /* dt <= bridge crossing time / this (default 500:
                                 the sampling of the response maxima) */
  double bridge_mode_fraction;/* Newmark only: dt <= this * period of the
                                 highest mode kept (default 0.1, [GuptaTraillNash1980]'s
                                 h/T_min) */
  double response_mode_fraction;/* exact modal only: dt <= this * period of
                                   the first mode (default 0.05) */
  double vehicle_mode_fraction;/* dt <= this * period of the highest vehicle
                                  mode, bd_vehicle_max_omega (default 0.05) */
  double road_resolution;     /* dt <= this / speed [m] when a road is given,
                                 to resolve its features (default 0.1; 0 = off) */
  double approach_length;     /* default start distance with a road [m] (100) */
  double free_vibration_time; /* recorded after the last axle leaves [s] (0) */
  double stop_speed;          /* braking stops the vehicle below this [m/s]
                                 (default 0.015, [GuptaTraillNash1980]) */
  double event_tolerance;     /* sub-steps shorter than this * dt switch the
                                 state at the step start (default 1e-6) */
  size_t max_event_iterations;/* cuts per step before giving up (default 50) */
  int convergence_check;      /* 1: rerun with dt/2, report the DAF change */
  bd_vbi_solver solver;       /* default BD_VBI_SOLVER_SCHUR */
  int approach_exact;         /* exact modal only.  1: before the bridge is
                                 loaded, vehicles with elastic tyres on the
                                 road, no friction and no braking are advanced
                                 by their exact propagator (vbi_approach.c),
                                 the road linear between step ends, at
                                 road_resolution per step; 0 (default): the
                                 Newmark vehicle step at the vehicle rule.  Off
                                 by default: measured, it saves no time
                                 (bench_vbi: its step costs about the 2.5 x
                                 arithmetic of the Newmark step it halves) and
                                 0.1 m of road per step misses narrow road
                                 features (joint gap) */
  int multirate;              /* exact modal, per-vehicle solver, two or more
                                 vehicles and no history callback only.  1
                                 (default): while the bridge is loaded, a
                                 vehicle wholly off it (not braking, no
                                 rigid tyre: its landings are impacts whose
                                 bounces follow the step) is
                                 advanced on its own clock at the approach
                                 step (the vehicle rule) instead of the
                                 bridge step, and rejoins the common time at
                                 a step end before its front axle enters; a
                                 vehicle that has left is advanced for
                                 free_vibration_time more on its own clock,
                                 then no longer (as in a crossing of its
                                 own).  0: every vehicle on the common
                                 clock to the end (the single-clock
                                 reference) */
} bd_vbi_params;

bd_vbi_params bd_vbi_params_default(void);

/* A contact-loss event. */
typedef struct {
  double t;       /* [s] */
  double x;       /* contact position [m] */
  size_t vehicle; /* index in the crossing */
  size_t axle;    /* axle index in its vehicle */
} bd_vbi_event;

/* Passed to the history callback after every accepted step (all pointers
 * valid only during the call). */
typedef struct {
  double t;                 /* [s] */
  int recording;            /* 1 while responses are recorded */
  size_t n_modes;
  const double *q, *dq;     /* modal coordinates [m kg^1/2] and rates */
  size_t n_contacts;        /* all axles of all vehicles, in order */
  const double *x_contact;  /* [m] */
  const double *force;      /* total tyre force, 0 when airborne [N] */
  const double *ground;     /* ground displacement w - r under each axle
                               (down positive) [m] */
  size_t n_vehicle_dofs;    /* all vehicles, in order (see bd_vbi_dof_*) */
  const double *u, *du;     /* vehicle DOFs [m or rad] and rates */
  const double *speed;      /* per vehicle [m/s] */
  const bd_response *resp;  /* current responses (NULL on rigid ground) */
} bd_vbi_state;

typedef void (*bd_vbi_history_fn)(void *ctx, const bd_vbi_state *s);

#define BD_VBI_MAX_CONTACTS (BD_VBI_MAX_VEHICLES * BD_VEHICLE_MAX_AXLES)

typedef struct {
  bd_daf daf;              /* zero on rigid ground */
  double dt;               /* step used [s] */
  size_t steps;            /* accepted steps incl. event cuts */
  size_t event_cuts;       /* steps cut at an event */
  size_t n_contacts;
  double static_force[BD_VBI_MAX_CONTACTS];  /* [N] */
  double max_force[BD_VBI_MAX_CONTACTS];     /* max tyre force while on the
                                                bridge (whole run on rigid
                                                ground) [N] */
  double force_ratio[BD_VBI_MAX_CONTACTS];   /* max / static [-] */
  size_t n_contact_loss;                     /* all events */
  bd_vbi_event contact_loss[BD_VBI_MAX_EVENTS]; /* the first ones */
  size_t n_slip_changes;                     /* friction state changes */
  size_t n_chatter;                          /* steps accepted with an
                                                unresolved event */
  double t_end;                              /* [s] */
  double min_speed;                          /* lowest speed reached [m/s] */
  int stopped;                               /* 1: a braking vehicle stopped */
  /* convergence check (params.convergence_check) */
  int convergence_checked;
  double daf_half_dt;       /* moment DAF with dt/2 */
  double daf_change;        /* |DAF(dt) - DAF(dt/2)| / DAF(dt/2), moment */
  double daf_change_deflection;
  double daf_change_reaction; /* the largest over the supports' reaction DAFs
                                 (bd_daf_reaction_change); -1: no reaction */
} bd_vbi_result;

/* Index of the first DOF of vehicle k in bd_vbi_state.u, and the layout of
 * one vehicle: bounce of body b at dof_body(b), its pitch next when it has
 * one; axle j hop at dof_axle(j). */
size_t bd_vbi_dof_body(const bd_vehicle *v, size_t b);
size_t bd_vbi_dof_axle(const bd_vehicle *v, size_t j);

/* One crossing.  modes/resp: the bridge (resp is reset and filled); both
 * NULL = rigid ground.  road NULL = flat.  hist may be NULL.
 * Errors: BD_ERR_INPUT (where "vbi.vehicles[k]..."): bad vehicle, speed,
 * direction, a start position with an axle already on the bridge;
 * BD_ERR_NUMERIC: singular system or non-finite state (message
 * with t and dt); BD_ERR_NOMEM. */
bd_status bd_vbi_run(const bd_modes *m, bd_response *resp, const bd_road *road,
                     const bd_vbi_vehicle *veh, size_t n_veh,
                     const bd_vbi_params *p, bd_vbi_history_fn hist, void *hist_ctx,
                     bd_vbi_result *out, bd_error *err);

/* Approach-bump closed form (Ref: [HumarKashif1993] eq. (10), Fig. 6):
 * free amplitude over bump height after a half-sine bump, vehicle in contact,
 *   p/h = |2 beta cos(pi/(2 beta)) / (1 - beta^2)|   (pi/2 at beta = 1),
 * beta = v / (2 f_v H). */
double bd_vbi_bump_amplitude(double beta);
double bd_vbi_bump_beta(double speed, double f_v, double H);
/* A_v = p w_v^2 / g  and its inverse p = A_v g / w_v^2 [m] (f_v in Hz). */
double bd_vbi_bounce_av(double p, double f_v);
double bd_vbi_bounce_p(double av, double f_v);

#ifdef __cplusplus
}
#endif

#endif
