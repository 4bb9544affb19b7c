/* bridgedyn/deck_mf.h - constant wheel forces crossing a deck with width
 * (deck_modes.h, deck_static.h): the moving-force solution at load points.
 *
 * A vehicle drives along x (forward, entering at x = 0) with its centre line
 * at the transverse position y; each axle load is shared equally by two
 * wheels on the lines y +- track / 2 (one line when track = 0).  Modal
 * equations of deck_modes.h, each advanced exactly for a force linear within
 * the step (modal_step.h); deflection at the response points in the
 * "static + dynamic correction" form
 *   w(r, t) = w_static(r, t) + sum_i phi_i(r) (q_i - f_i / omega_i^2),
 * with w_static from the exact influence surfaces of deck_static.h, so the
 * static part is exact whatever the number of modes; the moment (with
 * bd_deck_mf_params.moments) the same way from its exact static surfaces and
 * the modal moments: M(r, t) = M_static(r, t) + sum_i M_i(r) (q_i - f_i / omega_i^2).
 * DAmF: max over time of w at the point of the largest static deflection,
 * divided by that static maximum; FDAmF: max over time and points / the
 * static maximum anywhere (README "DAF definitions", with (x, y) points).
 * Support reactions: deck_reaction.h, recorded the same way; their DAF is
 * the largest dynamic over the largest static reaction of each support.
 * Static maxima, tables and shapes at the points: deck_resp.h.
 */
#ifndef BRIDGEDYN_DECK_MF_H
#define BRIDGEDYN_DECK_MF_H

#include <stddef.h>

#include "bridgedyn/deck_modes.h"
#include "bridgedyn/deck_resp.h"
#include "bridgedyn/deck_static.h"
#include "bridgedyn/error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  size_t steps_per_crossing; /* dt = crossing time / this (default 1000) */
  double static_step;        /* front-axle step of the static scan [m]; 0: length / 2000 */
  size_t table_points;       /* static influence samples per point and line for the time
                                loop (linear interpolation; default 4001) */
  int moments;               /* 1: the moment too (deck_resp.h: the section's bending
                                moment of beam_torsion, Mx per unit width of the plate),
                                with s built with moments (deck_static.h); default 0 */
} bd_deck_mf_params;

bd_deck_mf_params bd_deck_mf_params_default(void);

typedef struct {
  double speed;        /* [m/s] */
  double dt;           /* [s] */
  size_t point_static; /* point of the largest static deflection */
  double static_max;   /* [m] */
  double dynamic_at;   /* max over time of w at point_static [m] */
  double daf;          /* DAmF [-] */
  size_t point_dynamic;/* point of the largest dynamic deflection */
  double dynamic_max;  /* [m] */
  double fdaf;         /* FDAmF [-] */
  bd_deck_daf moment;  /* the moment's DAmF and FDAmF against its exact static maxima
                          (deck_resp.h) with p.moments, else zero */
  size_t n_reactions;  /* supports with a reaction (deck_reaction.h) */
  bd_deck_reaction reaction[BD_DECK_MAX_SUPPORTS]; /* each support's, left to right */
  size_t reaction_governing; /* the support of the reaction DAF (bd_deck_reaction_governing) */
} bd_deck_mf_result;

/* The reaction DAF of a result: its governing support's (0 without supports). */
double bd_deck_mf_reaction_daf(const bd_deck_mf_result *r);

/* The crossing set-up shared by every speed: the modes, the influence
 * surfaces tabulated for the time loop, the static maximum of every point.
 * d and s must outlive it (s built on the points and
 * bd_deck_vehicle_lines(v)); points and v are copied. */
typedef struct bd_deck_mf bd_deck_mf;

bd_status bd_deck_mf_alloc(const bd_deck_modes *d, const bd_deck_static *s,
                           const bd_load_point *points, size_t n_points,
                           const bd_deck_vehicle *v, const bd_deck_mf_params *p,
                           bd_deck_mf **out, bd_error *err);
void bd_deck_mf_free(bd_deck_mf *mf);

/* Static maximum of point i over the crossing [m]. */
double bd_deck_mf_static_max(const bd_deck_mf *mf, size_t i);

/* One crossing at speed [m/s] > 0 from rest.  Thread-safe (its workspace is
 * its own). */
bd_status bd_deck_mf_run(const bd_deck_mf *mf, double speed, bd_deck_mf_result *out,
                         bd_error *err);
/* The same crossing with hist (NULL: none, bd_deck_mf_run) called at every step, the initial
 * instant included, with the governing points' deflection and moment (the
 * moment 0 without p.moments), the reactions and the axle forces. */
bd_status bd_deck_mf_history(const bd_deck_mf *mf, double speed, bd_deck_history_fn hist,
                             void *ctx, bd_deck_mf_result *out, bd_error *err);

#ifdef __cplusplus
}
#endif

#endif
