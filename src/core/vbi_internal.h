/* vbi_internal.h - private to the VBI solver (vbi*.c): the VBI workspace.
 *
 * Global DOF numbering: bridge modal coordinates 0..nm-1, then the vehicle
 * DOFs of every vehicle in order (vbi.h); the linear system appends one
 * Lagrange multiplier per active constraint (joints, rigid tyres in contact,
 * locked friction sliders).  While the bridge is not yet loaded its rows are
 * left out (w->active = 0).
 */
#ifndef BD_VBI_INTERNAL_H
#define BD_VBI_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "bridgedyn/constants.h"
#include "bridgedyn/deck_modes.h"
#include "bridgedyn/structure.h"
#include <gsl/gsl_math.h>

#include "bridgedyn/vbi.h"
#include "cols_dot.h"
#include "modal_step.h"

#define PI M_PI /* GSL's pi (bridgedyn/constants.h) */
#define NONE SIZE_MAX

typedef struct {
  size_t veh, axle, dof; /* dof NONE for a constant force */
  double P;              /* static load [N] */
  double kt, ct;
  int rigid;
  double Ds;            /* static compression [m] */
  int contact;          /* 1 in contact */
  double x, F, D;       /* accepted position, total force, compression incr. */
  double x1, F1, D1, g1;/* trial values */
  double r1, s1;        /* road elevation [m] and slope [-] at x1 (once per trial) */
  double r;             /* road elevation at the accepted x [m] */
  double g0;            /* event function at the accepted state */
  int locked;
  double y[2];          /* its wheel lines across a 2-D deck [m] (vbi_deck.c) */
  size_t n_lines;       /* 1 or 2 */
  double ylat;          /* roll model: the wheel's lateral position from the
                           vehicle centre line [m] (left +), else 0 */
  size_t twin;          /* roll model: the other wheel's contact, else NONE */
} contact_t;

typedef struct {
  size_t c;                 /* contact index (its axle) */
  size_t dof_a, dof_z, dof_t;
  double coef_t;            /* pitch coefficient x_cg - x */
  size_t dof_r;             /* roll DOF or NONE (roll model, vbi_deck.c) */
  double coef_r;            /* roll coefficient: the wheel's lateral position [m] */
  size_t twin;              /* roll model: the other wheel's slider, else NONE */
  double Flim;
  int state;                /* 0 stick, +1 / -1 slip direction */
  double lock;              /* delta while stuck [m] */
  double force, force1;     /* friction force, accepted / trial [N] */
  double g0, g1;
  int locked;
  double t_prev, d_prev;    /* previous accepted state (NaN: none in this regime) */
} friction_t;

typedef struct {
  size_t dof_a, dof_b;      /* bounce DOFs */
  size_t pit_a, pit_b;      /* pitch DOFs or NONE */
  double ca, cb;            /* pitch coefficients */
} joint_t;

typedef struct {
  const bd_vbi_vehicle *in;
  size_t dof0, c0, nc;
  double x, v, x1, v1;      /* front axle position [m], speed [m/s] */
  double x_start;           /* front axle position at t = 0 [m] */
  double t_brake;           /* braking start time [s] or NaN */
  double t_brake1;
  int stopped, stopped1;
  double mass;
  double brake_moment[BD_VEHICLE_MAX_BODIES]; /* per unit braking force [m] */
  size_t pitch_dof[BD_VEHICLE_MAX_BODIES];
  int detached;             /* on its own clock (vbi_multirate.c): the common
                               step holds its state, position and events */
  double dir;               /* +1 travelling +x, -1 travelling -x (in->direction) */
  double length;            /* bd_vehicle_length of in->vehicle [m] */
} vrun_t;

typedef struct bd_vbi_approach bd_vbi_approach; /* vbi_approach.c */
typedef struct bd_vbi_multirate bd_vbi_multirate; /* vbi_multirate.c */

typedef struct {
  const bd_modes *m;         /* the beam, or NULL */
  const bd_deck_modes *deck; /* a 2-D deck (vbi_deck.c), or NULL */
  const bd_road *road;
  const bd_vbi_params *p;
  size_t nm, nv, n;          /* modes, vehicle DOFs, total */
  size_t ncon_max;
  double L;
  int active;                /* bridge DOFs in the system */
  size_t nveh;
  vrun_t veh[BD_VBI_MAX_VEHICLES];
  size_t ncont;
  contact_t con[BD_VBI_MAX_CONTACTS];
  size_t nfric;
  friction_t fr[BD_VBI_MAX_CONTACTS];
  size_t njoint;
  joint_t jt[BD_VBI_MAX_VEHICLES * BD_VEHICLE_MAX_JOINTS];
  /* bridge */
  double *omega, *zeta;
  /* vehicle internal: diag mass, dense C, K (n_v x n_v) */
  double *Mv, *Cv, *Kv;
  double *Cvt;               /* C transposed (by columns, for bd_cols_dot_add) */
  /* state */
  double *u, *v, *a, *u1, *v1, *a1;
  double *lam;               /* multipliers of the last solve */
  double *block;             /* the allocation holding u .. lam */
  /* per contact modal values at the trial positions, ncont x nm, and at the
   * accepted positions (phi0, dphi0; swapped on accept) */
  double *phi, *dphi, *phi0, *dphi0;
  /* per contact: 1 while its rows of phi and dphi (phz) or of phi0 and
   * dphi0 (phz0) hold zeros only (off the bridge); swapped with them.  The
   * rows of a contact off the bridge are then not cleared again, and the
   * products with them skipped (B_dot, bd_vbi_trial_dots: a sum of zeros) */
  unsigned char *phz, *phz0;
  unsigned char phz_buf[2][BD_VBI_MAX_CONTACTS];
  /* linear system */
  double *Ad, *bd;
  size_t *piv;               /* LU row pivots */
  size_t nloc, ncon;         /* current system size and constraint count */
  size_t con_kind[BD_VBI_MAX_CONTACTS * 2 + BD_VBI_MAX_VEHICLES * BD_VEHICLE_MAX_JOINTS];
  size_t con_index[BD_VBI_MAX_CONTACTS * 2 + BD_VBI_MAX_VEHICLES * BD_VEHICLE_MAX_JOINTS];
  int factor_valid;
  double factor_h;
  double h_trial;            /* step of the current trial [s] */
  double t_trial0;           /* its start [s] */
  /* scratch */
  double *tmp, *tmp2;
  double *scratch;           /* 2 n_modes */
  /* structured solve (vbi_step.c): per contact on the bridge */
  double *sc_d;              /* modal diagonal, nm */
  double *sc_phi, *sc_psi, *sc_x, *sc_ud; /* nm x ncont each */
  double *sc_cap;            /* ncont x ncont Woodbury capacitance, LU */
  double *sc_zb;             /* nm */
  size_t *sc_cappiv;
  size_t sc_row[BD_VBI_MAX_CONTACTS]; /* local row in the vehicle block */
  double sc_g[BD_VBI_MAX_CONTACTS];
  size_t sc_m, sc_me;        /* contacts on the bridge, of them elastic */
  double x_hist[BD_VBI_MAX_CONTACTS], f_hist[BD_VBI_MAX_CONTACTS], g_hist[BD_VBI_MAX_CONTACTS];
  double p_hist[BD_VBI_MAX_CONTACTS]; /* static loads [N] */
  double speed_hist[BD_VBI_MAX_VEHICLES];
  /* exact modal integrator (vbi_exact.c) */
  bd_sdof_coef *ex_coef;           /* nm coefficients for ex_h */
  bd_sdof_coef *ex_coef2;          /* nm coefficients for ex_h2 (event cuts) */
  double ex_h, ex_h2;
  double *ex_qf, *ex_vf, *ex_f;    /* nm each: free response, modal force */
  double *ex_z;                    /* ncont x nloc: A_vv^-1 e_R(c) */
  double *ex_W, *ex_S, *ex_y;      /* m x m, m x m, nloc work */
  size_t *ex_piv;                  /* m */
  size_t ex_rc[BD_VBI_MAX_CONTACTS]; /* local row/column R(c) in the vehicle block */
  size_t ex_list[BD_VBI_MAX_CONTACTS]; /* contacts coupled to the bridge */
  double ex_dg[BD_VBI_MAX_CONTACTS], ex_bf[BD_VBI_MAX_CONTACTS], ex_F[BD_VBI_MAX_CONTACTS];
  /* per-vehicle solve of the vehicle block (vbi_exact.c): A_vv is block
   * diagonal by vehicle (no DOF or constraint couples two vehicles), so each
   * vehicle's block is factorised and inverted on its own */
  size_t bk_n;                     /* blocks (0: the dense LU in w->Ad) */
  size_t bk_off[BD_VBI_MAX_VEHICLES + 1];  /* block k: bk_idx[bk_off[k] .. bk_off[k+1]) */
  size_t bk_ioff[BD_VBI_MAX_VEHICLES + 1]; /* its inverse at bk_inv + bk_ioff[k] */
  size_t *bk_idx;                  /* nloc local indices grouped by block */
  unsigned char bk_contig[BD_VBI_MAX_VEHICLES + 1]; /* block k's indices one ascending run */
  size_t *bk_of;                   /* nloc: block of a local index */
  size_t *bk_pos;                  /* nloc: its position within the block */
  size_t *bk_piv;                  /* nloc pivots of one block */
  double *bk_inv;                  /* the block inverses, row-major, packed */
  double *bk_lu;                   /* one block's LU, then columns of its inverse */
  bd_vbi_approach *app;            /* exact propagator off the bridge, or NULL */
  double app_h;                    /* its step [s] */
  bd_vbi_multirate *mr;            /* own clocks of the vehicles off the bridge, or NULL */
  /* the contacts and sliders of the vehicles on the common clock, ascending
   * (all of them but those of detached vehicles, vbi_multirate.c): the
   * per-step loops visit these only */
  size_t n_live, live[BD_VBI_MAX_CONTACTS];
  size_t n_live_fr, live_fr[BD_VBI_MAX_CONTACTS];
  int lean;                  /* the model takes the lean step (vbi_lean.c) */
  int nm_set;                /* nm_h and nm_a hold a step (bd_vbi_newmark) */
  double nm_h;               /* that step [s] */
  double nm_a[4];            /* its Newmark coefficients a0 .. a3 */
  size_t n_lean;             /* steps it took (tests/test_vbi_lean.c) */
} ws_t;

enum { CON_JOINT = 0, CON_TYRE = 1, CON_STICK = 2 };

/* vbi_approach.c: the exact propagator of the vehicles off the bridge. */
int bd_vbi_approach_applies(const ws_t *w); /* the model is one it can take */
/* *out NULL (and BD_OK) when a vehicle is not an ODE it can take */
bd_status bd_vbi_approach_alloc(const ws_t *w, double h, bd_vbi_approach **out,
                                bd_error *err);
void bd_vbi_approach_free(bd_vbi_approach *a);
/* 1 when the trial step of length h can be taken exactly (bridge not
 * loaded, every tyre on the road, h the propagator's) */
int bd_vbi_approach_ready(const ws_t *w, double h);
/* u1, v1, a1 of the trial (the contacts' r and r1 at the step ends) */
bd_status bd_vbi_approach_step(ws_t *w, double h); /* BD_OK */


/* Where accepted steps go (responses, history, result); vbi.c. */
typedef struct bd_vbi_sink {
  bd_response *resp;
  bd_vbi_history_fn hist;
  void *ctx;
  bd_vbi_result *out;
  int recording;
  struct bd_vbi_static *stat; /* trajectory static reference, or NULL (platoon) */
} bd_vbi_sink;
void bd_vbi_sink_accept(ws_t *w, bd_vbi_sink *s, double t);

/* The distance [m] a vehicle of length S [m] with its front axle at x [m],
 * travelling in direction dir (< 0: -x), still covers until its last axle
 * has left a bridge of length L [m] (the time loop's cap, the initial
 * bounce's step rule). */
static inline double bd_vbi_exit_distance(int dir, double x, double S, double L) {
  return dir < 0 ? x + S : L - x + S;
}

/* vbi_dt.c: the front axle's start position [m] of each vehicle into x0[n]
 * (start_x, else headway behind the vehicle before, else the approach's
 * start; L the bridge length [m]); the vehicle rule [s] (HUGE_VAL: nothing
 * limits it); the step of a run [s] (analysis.dt when given). */
void bd_vbi_start_positions(const bd_vbi_vehicle *veh, size_t n, const bd_vbi_params *p,
                            int with_road, double L, double *x0);
double bd_vbi_vehicle_rule(const bd_structure *br, const bd_vbi_vehicle *veh, size_t n,
                           const bd_vbi_params *p, int with_road);
double bd_vbi_time_step(const bd_structure *br, const bd_vbi_vehicle *veh, size_t n,
                        const bd_vbi_params *p, int with_road);

/* vbi.c: the workspace of n vehicles veh on bridge br (allocated, the
 * vehicles at their start positions; BD_ERR_INPUT / BD_ERR_NOMEM), and its
 * release (of a zeroed or set-up workspace). */
bd_status bd_vbi_ws_setup(ws_t *w, const bd_structure *br, const bd_road *road,
                          const bd_vbi_vehicle *veh, size_t n, const bd_vbi_params *p,
                          bd_error *err);
void bd_vbi_ws_free(ws_t *w);
/* Distance of vehicle k's front axle to its bridge end at the accepted
 * state [m] (<= 0: at or past the entry), and 1 when every axle of it is
 * past the bridge (or it stopped). */
double bd_vbi_entry_distance(const ws_t *w, size_t k);
int bd_vbi_vehicle_done(const ws_t *w, size_t k);

/* vbi_multirate.c: own clocks for the vehicles wholly off the loaded
 * bridge (bd_vbi_params.multirate).  alloc leaves *out NULL where it does
 * not apply (one vehicle, the Newmark integrator, the dense solver, a
 * history callback); dt_app is the own step [s]. */
bd_status bd_vbi_multirate_alloc(const ws_t *w, const bd_structure *br, const bd_road *road,
                                 const bd_vbi_vehicle *veh, int has_hist, double dt_app,
                                 bd_vbi_multirate **out, bd_error *err);
void bd_vbi_multirate_free(bd_vbi_multirate *mr);
/* Before the common step [t, t + h] of the loaded bridge: rejoins at t the
 * vehicles on their own clock that would come within two steps of the
 * entry, detaches the vehicles far from it and those that have left (the
 * latter advanced by free_vibration_time at once).  Their steps and events
 * go to out. */
bd_status bd_vbi_multirate_schedule(ws_t *w, double t, double h, bd_vbi_result *out,
                                    bd_error *err);
/* Contact-loss event ev into out's list in time order (own clocks report
 * theirs late); counts it in out->n_contact_loss. */
void bd_vbi_event_add(bd_vbi_result *out, const bd_vbi_event *ev);
/* The live lists of w from the vehicles' detached flags. */
void bd_vbi_live_update(ws_t *w);
/* The first vehicle DOF of vehicle k and the one past its last (global). */
static inline size_t vehicle_dof_end(const ws_t *w, size_t k) {
  return k + 1 < w->nveh ? w->veh[k + 1].dof0 : w->n;
}

/* vbi_step.c: static equilibrium at t = 0 (with the initial bounce), and one
 * step of h_full with event location (every sub-step goes to the sink). */
bd_status bd_vbi_step_initial(ws_t *w, bd_vbi_result *out, bd_error *err);
bd_status bd_vbi_step_advance(ws_t *w, double *t, double h_full, bd_vbi_result *out,
                              bd_vbi_sink *sink, bd_error *err);

/* vbi_static.c: the static reference along the actual trajectories. */
typedef struct bd_vbi_static bd_vbi_static;
bd_status bd_vbi_static_alloc(const bd_modes *m, const bd_response *resp, bd_vbi_static **out,
                              bd_error *err);
void bd_vbi_static_free(bd_vbi_static *s);
/* after bd_response_record of the same instant: n static loads P[j] at x[j] */
void bd_vbi_static_record(bd_vbi_static *s, const bd_response *resp, double t, size_t n,
                          const double *x, const double *P);
bd_status bd_vbi_static_daf(const bd_vbi_static *s, const bd_response *resp, bd_daf *d,
                            bd_error *err);

/* vbi_solve.c: dense LU (partial pivoting, row-major, in place; returns 1
 * on a zero pivot) and the structured Schur/Woodbury solve: factor builds
 * the Schur complement into w->Ad (holding A_vv, w->nloc = its size) and
 * factorises the Woodbury capacitance (returns 1 if singular); solve takes
 * w->bd = [b_b; b_v] and writes [q; y] into w->tmp2. */
int bd_vbi_lu_factor(double *A, size_t n, size_t *piv);
void bd_vbi_lu_solve(const double *A, size_t n, const size_t *piv, const double *b, double *x);
int bd_vbi_schur_factor(ws_t *w, double h);
void bd_vbi_schur_solve(ws_t *w);

/* vbi_exact.c: one trial solve of the exact modal integrator (bridge
 * active): writes u1, v1, a1 and the multipliers like the Newmark solve;
 * the vehicle block factorisation is reused while w->factor_valid. */
bd_status bd_vbi_exact_solve(ws_t *w, double t1, double h, bd_error *err);
/* The assembly of vbi_step.c that it uses (vehicle block, w->active = 0). */
void bd_vbi_assemble_matrix(ws_t *w, double h);
void bd_vbi_assemble_rhs(ws_t *w, double t1, double h);
/* Newmark update of the vehicle DOFs' rates from u1 (vbi_step.c); returns 1
 * on a non-finite state. */
int bd_vbi_newmark_rates(ws_t *w, double h, size_t i0, size_t i1);
/* y = A_vv^-1 b with the factorisation of the vehicle block (vbi_exact.c). */
void bd_vbi_vehicle_solve(ws_t *w, const double *b, double *y);

/* Newmark average-acceleration coefficients for step h. */
typedef struct {
  double a0, a1, a2, a3;
} nm_coef;

static inline nm_coef newmark(double h) {
  nm_coef c = {4.0 / (h * h), 2.0 / h, 4.0 / h, 1.0};
  return c;
}

/* The same for the step h of workspace w, kept for the last h (a step asks
 * for them three times or more: three divisions each). */
static inline nm_coef bd_vbi_newmark(ws_t *w, double h) {
  if (!(w->nm_set && h == w->nm_h)) {
    nm_coef c = newmark(h);
    w->nm_a[0] = c.a0, w->nm_a[1] = c.a1, w->nm_a[2] = c.a2, w->nm_a[3] = c.a3;
    w->nm_h = h;
    w->nm_set = 1;
  }
  nm_coef c = {w->nm_a[0], w->nm_a[1], w->nm_a[2], w->nm_a[3]};
  return c;
}

/* The bridge-free part of the right-hand side: each vehicle's M (a0 u + a2 v
 * + a3 a) + C y into w->bd, y = a1 u + v into y (its vehicle rows; vbi_step.c),
 * and the acceptance of a trial step (the trial state becomes the state). */
void bd_vbi_rhs_vehicles(ws_t *w, nm_coef k, double *y);
void bd_vbi_accept(ws_t *w);

/* B_dot(u1), B_dot(v1) and the bridge slope term -sum vc phi'_i u1_i of
 * contact c in one pass over its modal rows (each sum in its own order, as
 * three separate passes would give; vbi_step.c, vbi_lean.c). */
static inline void bd_vbi_trial_dots(const ws_t *w, size_t c, double vc, double *bu, double *bv,
                                     double *du) {
  const contact_t *C = &w->con[c];
  double su = w->u1[C->dof], sv = w->v1[C->dof], sd = 0.0;
  if (w->active && !w->phz[c]) {
    const double *ph = w->phi + c * w->nm, *dph = w->dphi + c * w->nm;
    for (size_t i = 0; i < w->nm; i++) {
      su -= ph[i] * w->u1[i];
      sv -= ph[i] * w->v1[i];
      sd -= vc * dph[i] * w->u1[i];
    }
  }
  *bu = su;
  *bv = sv;
  *du = sd;
}

/* vbi_lean.c: the lean step.  applies: the model is one the lean step can
 * take (set once, at set-up); step: takes the step t -> t + h as
 * bd_vbi_step_advance would, bit for bit, and returns 1, or returns 0 with
 * nothing changed but trial values when the general step must take it (an
 * event in the step, a vehicle detached, the factorisation for another h). */
int bd_vbi_lean_applies(const ws_t *w);
int bd_vbi_lean_step(ws_t *w, double *t, double h, bd_vbi_result *out, bd_vbi_sink *sink);

/* Speed of a contact point along x (signed by the direction) [m/s]. */
static inline double contact_speed(const ws_t *w, const contact_t *C) {
  const vrun_t *R = &w->veh[C->veh];
  return R->dir * R->v1;
}

/* An elastic tyre in contact (vbi_step.c, vbi_lean.c: one formula each).
 * Its term of the Newmark right-hand side on its axle row: c_t B.y minus
 * k_t r + c_t r' at the trial end (r, r' of the road under it; By = B.y, y =
 * a1 u0 + v0), and its trial force from the compression increment D and its
 * rate Dd. */
static inline double tyre_rhs(const contact_t *C, double vc, double By) {
  double r = C->r1, rdot = vc * C->s1;
  return C->ct * By - (C->kt * r + C->ct * rdot);
}
static inline double tyre_force(const contact_t *C, double D, double Dd) {
  return C->P + C->kt * D + C->ct * Dd;
}

static inline int has_bridge(const ws_t *w) { return w->m || w->deck; }
static inline int on_bridge(const ws_t *w, double x) {
  return has_bridge(w) && x >= 0.0 && x <= w->L;
}
static inline double road_r(const ws_t *w, double x) { return bd_road_elevation(w->road, x); }

/* vbi_deck.c: the interaction solver's side of the seam to the bridge types
 * (structure.h).  The bridge of a run: the beam's modes, or a 2-D deck's
 * (both NULL: rigid ground). */
typedef bd_structure bd_vbi_bridge;
/* Its length [m], mode count and first / last circular frequency [rad/s]
 * (all 0 on rigid ground). */
void bd_vbi_bridge_info(const bd_vbi_bridge *br, double *L, size_t *nm, double *w_first,
                        double *w_last);
/* Natural circular frequency [rad/s] and damping ratio of mode i. */
void bd_vbi_bridge_mode(const bd_vbi_bridge *br, size_t i, double *omega, double *zeta);
/* The wheel lines of contact C of vehicle in (its centre line and track). */
void bd_vbi_contact_lines(const bd_vbi_vehicle *in, contact_t *C);
/* 1 when vehicle in runs the roll model on this bridge (a deck with width,
 * bd_vbi_deck_rolls): each axle two wheels (contacts c0 + j left, c0 +
 * n_axles + j right), each its own hop DOF after the planar DOFs, then the
 * bodies' roll DOFs (vbi_deck.h). */
int bd_vbi_vehicle_rolls(const bd_vbi_bridge *br, const bd_vbi_vehicle *in);
/* The roll model's wheel of contact C at lateral position ylat [m] from the
 * vehicle centre line: one wheel line at in->y + ylat. */
void bd_vbi_wheel_line(const bd_vbi_vehicle *in, double ylat, contact_t *C);
/* Event e (contacts first, then sliders): its event function at the step
 * start g0 and the trial end g1, and whether it is locked in this step
 * (switched already, or a constant force).  Inline: the step's event loop
 * asks every live event after every trial. */
static inline void bd_vbi_event_g(const ws_t *w, size_t e, double *g0, double *g1,
                                  int *locked) {
  if (e < w->ncont) {
    *g0 = w->con[e].g0;
    *g1 = w->con[e].g1;
    *locked = w->con[e].locked || w->con[e].dof == NONE;
  } else {
    const friction_t *F = &w->fr[e - w->ncont];
    *g0 = F->g0;
    *g1 = F->g1;
    *locked = F->locked;
  }
}
/* The roll model's twin of event e (the other wheel of its axle, vbi_deck.c)
 * that switches with it, or NONE: at_start, e switches at the step start of
 * the trial of step h [s] (event tolerance tol [s]); else at its end. */
size_t bd_vbi_event_twin(const ws_t *w, size_t e, int at_start, double h, double tol);
/* A vehicle with roll inertia on a deck with width (on_deck) needs a track
 * > 0 (BD_ERR_INPUT at where.track otherwise). */
bd_status bd_vbi_deck_roll_check(int on_deck, const bd_vbi_vehicle *in, const char *where,
                                 bd_error *err);
/* Modal values phi[nm] and slopes dphi[nm] of contact C's load at x on its
 * wheel lines (bd_structure_eval_axle: the beam's modes at x; on a 2-D deck
 * the mean over the lines). */
void bd_vbi_contact_modes(const ws_t *w, const contact_t *C, double x, double *phi,
                          double *dphi);
/* One crossing on any bridge (vbi.c; bd_vbi_run is it on the beam): resp
 * only with the beam. */
bd_status bd_vbi_run_on(const bd_vbi_bridge *br, bd_response *resp, const bd_road *road,
                        const bd_vbi_vehicle *veh, size_t n_veh, const bd_vbi_params *p,
                        bd_vbi_history_fn hist, void *hist_ctx, bd_vbi_result *out,
                        bd_error *err);

#endif
