/* bridgedyn/deck_resp.h - responses of a deck with width at load points
 * (x, y) under one vehicle's wheel forces and the deck's modal coordinates:
 * deflection and moment, their static maxima and the DAFs (the 2-D
 * counterpart of response.h, used by deck_mf.h and vbi_deck.h).
 *
 * Method ("static + dynamic correction", as response.h, Ref:
 * [GonzalezSchmidt2017] eq. (14)-(15)):
 *   R(r, t) = R_static(r; wheel forces at t) + sum_i R_i(r) (q_i - f_i / omega_i^2),
 * f_i = sum_w F_w phi_i(x_w, y_w) the modal forces, R_i the modal shape of
 * the effect (deck_modes.h: phi_i, or the modal moment), R_static from the
 * exact static surfaces of deck_static.h, tabulated at table_points positions
 * per wheel line for the time loop (linear interpolation).
 * Effects: deflection w [m] (down positive); moment (beam types: the bending
 * moment of the whole section [N m]; plate: Mx per unit width [N m/m]).
 * The vehicle's axle loads are shared equally by its wheel lines
 * (bd_deck_vehicle_lines), the lines of the static surfaces in that order.
 * Static maxima (exact): the vehicle's static loads at every front-axle
 * position of a step of static_step over the crossing, the best refined by
 * golden-section search on the exact surfaces, and every position that puts
 * an axle over the point's x.
 * DAF definitions (README "DAF definitions", with (x, y) points): DAmF = max
 * over time of R at the point of the largest static R / that static maximum;
 * FDAmF = max over time and points / the static maximum anywhere.
 *
 * Support reactions: the total reaction of every support line
 * (deck_reaction.h), static + dynamic correction as the effects, recorded
 * at every instant with its extremes over time; DAF = the largest dynamic
 * reaction / the largest static reaction of the same support.
 *
 * Ownership: bd_deck_resp_alloc allocates; bd_deck_resp_free (NULL-safe); d
 * and s must outlive it.  Recording is not thread-safe (one object per
 * thread); the rest is read-only.  No allocation after alloc.
 */
#ifndef BRIDGEDYN_DECK_RESP_H
#define BRIDGEDYN_DECK_RESP_H

#include <stddef.h>

#include "bridgedyn/deck_modes.h"
#include "bridgedyn/deck_reaction.h"
#include "bridgedyn/deck_static.h"
#include "bridgedyn/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BD_DECK_MAX_AXLES 32
#define BD_DECK_DEFAULT_TRACK 1.8 /* wheel-line spacing of a truck [m] (the default) */

/* One vehicle across the deck: its static axle loads and layout. */
typedef struct {
  size_t n_axles;
  double load[BD_DECK_MAX_AXLES];   /* axle load [N] (both wheels) */
  double offset[BD_DECK_MAX_AXLES]; /* behind the front axle [m] */
  double y;                         /* vehicle centre line [m] (deck.h) */
  double track;                     /* wheel-line spacing [m], 0: one line */
} bd_deck_vehicle;

/* The wheel lines of v into lines[2] (left y + track/2 first); returns 1 or 2. */
size_t bd_deck_vehicle_lines(const bd_deck_vehicle *v, double lines[2]);
/* Front to last axle [m]. */
double bd_deck_vehicle_length(const bd_deck_vehicle *v);

typedef enum {
  BD_DECK_DEFLECTION = 0,
  BD_DECK_MOMENT = 1
} bd_deck_effect;

typedef struct {
  size_t point_static;  /* point of the largest static effect */
  double static_max;    /* [m] or [N m] or [N m/m] */
  double dynamic_at;    /* max over time at point_static */
  double daf;           /* DAmF [-] */
  size_t point_dynamic; /* point of the largest dynamic effect */
  double dynamic_max;
  double fdaf;          /* FDAmF [-] */
} bd_deck_daf;

/* The reaction of one support line over a crossing [N], positive upward. */
typedef struct {
  size_t support;      /* support index (0: the left end) */
  double x;            /* its position [m] */
  double static_max;   /* largest static reaction */
  double static_min;   /* smallest static reaction (< 0: uplift) */
  double dynamic_max;  /* largest over time */
  double dynamic_min;  /* smallest over time */
  double daf;          /* dynamic_max / static_max [-]; 0 when static_max <= 0 */
} bd_deck_reaction;

#define BD_DECK_MAX_SUPPORTS (BD_MAX_SPANS + 1)

/* The support whose largest static reaction is the largest (the first of
 * equal ones, within 1e-9 relative: the two ends of a span under a vehicle
 * differ by rounding): the reaction DAF of a crossing (the beam's rule). */
size_t bd_deck_reaction_governing(const bd_deck_reaction *r, size_t n);

typedef struct bd_deck_resp bd_deck_resp;

/* One instant of a crossing's time history (`simulate --csv` on a deck). */
typedef struct {
  double t;                 /* [s] from the front axle's entry */
  double x_front;           /* front-axle position [m] */
  bd_load_point point_deflection; /* the governing points (bd_deck_resp_governing) [m] */
  bd_load_point point_moment;
  double deflection;        /* at the deflection's governing point [m] */
  double moment;            /* at the moment's governing point [N m] (plate: [N m/m]) */
  const bd_deck_reactions *supports; /* the supports of the reactions (deck_reaction.h) */
  size_t n_reactions;       /* bd_deck_reactions_count */
  const double *reaction;   /* [n_reactions] support reactions [N], positive upward */
  size_t n_axles;
  const double *axle_force; /* [n_axles] [N] (constant forces; NULL with interaction) */
} bd_deck_history_row;
typedef void (*bd_deck_history_fn)(void *ctx, const bd_deck_history_row *row);

/* s built on the same points and bd_deck_vehicle_lines(v), with moments
 * (deck_static_params.moments) when `moments`; table_points >= 2;
 * static_step [m], 0: length / 2000. */
bd_status bd_deck_resp_alloc(const bd_deck_modes *d, const bd_deck_static *s,
                             const bd_load_point *points, size_t n_points,
                             const bd_deck_vehicle *v, size_t table_points, double static_step,
                             int moments, bd_deck_resp **out, bd_error *err);
void bd_deck_resp_free(bd_deck_resp *r);

size_t bd_deck_resp_points(const bd_deck_resp *r);
const bd_load_point *bd_deck_resp_point(const bd_deck_resp *r, size_t i);
int bd_deck_resp_has_moments(const bd_deck_resp *r);
/* Static maximum of effect e at point i over the crossing. */
double bd_deck_resp_static_max(const bd_deck_resp *r, bd_deck_effect e, size_t i);
/* The governing point of effect e: the point of the largest static maximum
 * (into *static_max; 0 and point 0 when none is positive).  The tie rule
 * (bd_deck_governing_rule): of equal values the first in the points' order,
 * x ascending then y from +width/2 down (bd_simulate_deck_points).  It
 * matters for beam_torsion, whose section moment is the same at every y of
 * a section: its governing y is the left edge, +width/2. */
size_t bd_deck_resp_governing(const bd_deck_resp *r, bd_deck_effect e, double *static_max);
/* The tie rule in words, for the JSON and the sheet. */
const char *bd_deck_governing_rule(void);
/* Modal shapes of effect e at point i (bd_deck_modes_count entries). */
const double *bd_deck_resp_shape(const bd_deck_resp *r, bd_deck_effect e, size_t i);
/* Static effect e at point i of the forces F[j] [N] of the vehicle's axles
 * at x[j] [m] (each shared by the wheel lines), from the tables. */
double bd_deck_resp_static(const bd_deck_resp *r, bd_deck_effect e, size_t i, size_t n,
                           const double *x, const double *F);
/* Modal forces f[nm] of the forces F[j] at x[j] (phi: scratch of nm). */
void bd_deck_resp_modal_forces(const bd_deck_resp *r, size_t n, const double *x,
                               const double *F, double *phi, double *f);

/* The same with a force per wheel line: F[l n + j] on line l
 * (bd_deck_vehicle_lines order) of axle j at x[j] (the roll model of
 * vbi_deck.h, whose wheels carry different loads). */
void bd_deck_resp_modal_forces_lines(const bd_deck_resp *r, size_t n, const double *x,
                                     const double *F, double *phi, double *f);

/* The reactions' set-up (supports, influence lines, modal reactions). */
const bd_deck_reactions *bd_deck_resp_reactions(const bd_deck_resp *r);
/* The reactions over the recording into out[bd_deck_reactions_count]
 * (at most BD_DECK_MAX_SUPPORTS); returns their number. */
size_t bd_deck_resp_reaction_extremes(const bd_deck_resp *r, bd_deck_reaction *out);
/* The last recorded instant: effect e at its governing point
 * (bd_deck_resp_governing), and the reactions [N] (count entries). */
double bd_deck_resp_current(const bd_deck_resp *r, bd_deck_effect e);
const double *bd_deck_resp_current_reactions(const bd_deck_resp *r);

/* Start a recording (maxima cleared). */
void bd_deck_resp_reset(bd_deck_resp *r);
/* One instant: the modal coordinates q, the modal forces f of the current
 * axle forces F[j] at x[j] (bd_deck_resp_modal_forces); every effect at
 * every point, the maxima over time updated. */
void bd_deck_resp_record(bd_deck_resp *r, const double *q, const double *f, size_t n,
                         const double *x, const double *F);
/* The same with a force per wheel line (F[l n + j], as
 * bd_deck_resp_modal_forces_lines). */
void bd_deck_resp_record_lines(bd_deck_resp *r, const double *q, const double *f, size_t n,
                               const double *x, const double *F);
/* The DAFs of effect e over the recording (BD_ERR_NUMERIC when the static
 * maximum is not positive at any point). */
bd_status bd_deck_resp_daf(const bd_deck_resp *r, bd_deck_effect e, bd_deck_daf *out,
                           bd_error *err);

#ifdef __cplusplus
}
#endif

#endif
