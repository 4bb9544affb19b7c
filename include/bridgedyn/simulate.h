/* bridgedyn/simulate.h - the sweeps of the `simulate` command that the
 * interaction driver (sim.h, bd_sim_run) does not run: constant moving
 * forces on the beam, and constant wheel forces on a deck with width.
 *
 * Both take everything from the model (bd_model: vehicle, speeds, analysis
 * options; solver parameters through sim.h's bd_sim_*_params) so that the
 * CLI, the job API (job.h) and any program get the same results.
 *
 * Moving forces (bd_simulate_forces): md->vehicle crosses at every speed of
 * md->speeds; one response grid (with the output sections) holds the static
 * extremes, computed once and cloned per thread; speeds run in parallel
 * (OpenMP) and every speed writes its own slot, so the results do not depend
 * on the thread count.
 *
 * Deck with width (bd_simulate_deck): the wheel forces of vehicle 0 at its
 * transverse position (deck_mf.h); response points: the section grid along
 * (analysis.sections_per_span per span, 40 when not given) times the lines
 * across: analysis.response_lines (the girder lines or edges the user names,
 * sorted left (y = +b/2) first) or, when none are given, the deck edges and axis
 * (beam_torsion) or BD_SIMULATE_PLATE_LINES lines evenly across the width
 * (plate), left (y = +b/2) first.
 *
 * Units: SI.  Layer: core.
 */
#ifndef BRIDGEDYN_SIMULATE_H
#define BRIDGEDYN_SIMULATE_H

#include <stddef.h>

#include "bridgedyn/deck_mf.h"
#include "bridgedyn/deck_modes.h"
#include "bridgedyn/error.h"
#include "bridgedyn/model.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/moving_force.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/vbi_deck.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- constant moving forces on the beam ---- */

/* Every speed of md->speeds into out[md->speeds.n], with bd_sim_mf_params(md)
 * and the response grid o->response (o NULL: bd_sim_options_default with
 * bd_sim_response_params(md)); o->threads and o->progress as in bd_sim_run
 * (progress counts speeds).  The first error (lowest speed index) is
 * returned.  Errors: those of bd_response_alloc, bd_moving_force_run;
 * BD_ERR_NOMEM. */
bd_status bd_simulate_forces(const bd_model *md, const bd_modes *m, const bd_sim_options *o,
                             bd_mf_result *out, bd_error *err);

/* The speed indices of the largest deflection and moment DAFs of res[n]
 * (the first of equal ones); the deflection one is the critical speed. */
typedef struct {
  size_t i_deflection, i_moment;
} bd_simulate_forces_max;

bd_simulate_forces_max bd_simulate_forces_max_of(const bd_mf_result *res, size_t n);

/* One crossing of md->vehicle at speed v [m/s] on the response grid r
 * (reset and filled; built on m) with bd_sim_mf_params(md) and the history
 * callback hist (moving_force.h; may be NULL): the one recipe of every
 * moving-force crossing (each speed of bd_simulate_forces, the history
 * below, a vehicle study's DAF and fatigue histories, study.h).  Errors:
 * those of bd_moving_force_run. */
bd_status bd_simulate_forces_crossing(const bd_model *md, const bd_modes *m, bd_response *r,
                                      double v, bd_history_fn hist, void *ctx,
                                      bd_mf_result *out, bd_error *err);

/* bd_simulate_forces_crossing on the sweep's grid (bd_sim_response_params(md)
 * with the output sections): the time history of `simulate --csv`.  Errors:
 * those of bd_response_alloc, bd_moving_force_run. */
bd_status bd_simulate_forces_history(const bd_model *md, const bd_modes *m, double v,
                                     bd_history_fn hist, void *ctx, bd_mf_result *out,
                                     bd_error *err);

/* ---- constant wheel forces on a deck with width ---- */

#define BD_SIMULATE_PLATE_LINES 9 /* response lines across a plate deck */

typedef struct {
  bd_deck_vehicle vehicle;     /* vehicle 0: axles, centre line y [m], track [m] */
  const bd_deck_modes *modes;  /* the sweep's: the caller's, or modes_own */
  bd_deck_modes *modes_own;    /* solved by the sweep when none was given, owned */
  bd_load_point *point;        /* [n_points] response points, owned */
  size_t n_points;
  bd_deck_mf_result *result;   /* [n_speeds], owned */
  size_t n_speeds;
  size_t i_max;                /* speed index of the largest DAmF (the first of equal ones) */
  size_t i_moment;             /* of the largest moment DAmF (the first of equal ones) */
  size_t i_reaction;           /* of the largest reaction DAF (the first of equal ones) */
  bd_sim_summary summary;      /* i_critical = i_max and the checks there (below) */
} bd_simulate_deck_result;

/* The response points of simulate.h for md's deck into *out (malloc'd, the
 * caller frees); returns their number, 0 when out of memory. */
size_t bd_simulate_deck_points(const bd_model *md, bd_load_point **out);

/* The sweep over md->speeds for a deck (bridge.type beam_torsion, plate);
 * *out allocated (also on error, when allocation worked: free it with
 * bd_simulate_deck_free, NULL-safe).  Errors: BD_ERR_INPUT (with the JSON
 * path) for what the deck cannot run yet (a backward vehicle; a sprung
 * vehicle, a road or braking: bd_simulate_deck_vbi runs those), those of bd_deck_modes_solve, bd_deck_static_alloc,
 * bd_deck_mf_alloc, bd_deck_mf_run; BD_ERR_NOMEM. */
bd_status bd_simulate_deck(const bd_model *md, bd_simulate_deck_result **out, bd_error *err);
/* The same on the deck's modes solved by the caller (bd_deck_modes_solve of
 * md->bridge with bd_sim_modes_params(md); they must outlive *out); NULL:
 * solved here.  The design job passes the modes of its step 1. */
bd_status bd_simulate_deck_with(const bd_model *md, const bd_deck_modes *modes,
                                bd_simulate_deck_result **out, bd_error *err);
void bd_simulate_deck_free(bd_simulate_deck_result *r);

/* The time history of one crossing of the deck sweep at speed v [m/s] (the
 * sweep's set-up, bd_deck_mf_history): hist is called at every step. modes
 * as bd_simulate_deck_with (NULL: solved here).  Errors: those of
 * bd_simulate_deck. */
bd_status bd_simulate_deck_history(const bd_model *md, const bd_deck_modes *modes, double v,
                                   bd_deck_history_fn hist, void *ctx, bd_error *err);

/* ---- a sprung vehicle on a deck with width (interaction) ---- */

/* One speed: profile 0's crossing in full (its DAFs, points, time step),
 * the statistics of the DAmF over the road profiles (bd_sim_stats: mean,
 * sd, min, max, characteristic = mean + k sd, as the beam's sweep). */
typedef struct {
  double speed;                  /* [m/s] */
  bd_vbi_deck_result first;      /* road profile 0 (vbi_deck.h) */
  bd_stats daf_deflection, daf_moment; /* DAmF over the profiles [-] */
  size_t n_reactions;            /* profile 0's support reactions (deck_resp.h) */
  bd_deck_reaction reaction[BD_DECK_MAX_SUPPORTS];
  size_t reaction_governing;     /* the support of the reaction DAF (bd_deck_reaction_governing) */
  size_t contact_losses;         /* over every profile */
} bd_simulate_deck_vbi_speed;

typedef struct {
  const bd_deck_modes *modes;    /* the sweep's: the caller's, or modes_own */
  bd_deck_modes *modes_own;      /* solved by the sweep when none was given, owned */
  bd_load_point *point;          /* [n_points] response points (bd_simulate_deck_points), owned */
  size_t n_points;
  size_t n_roads;                /* road profiles per speed (1: smooth or one profile) */
  double y, track;               /* vehicle 0's centre line and track [m] */
  bd_simulate_deck_vbi_speed *result; /* [n_speeds], owned */
  size_t n_speeds;
  size_t i_max;                  /* speed index of the largest mean moment DAmF (the first) */
  size_t i_characteristic;       /* of the largest characteristic moment DAmF (the first) */
  size_t i_reaction;             /* of the largest reaction DAF, profile 0 (the first) */
  bd_sim_summary summary;        /* i_critical (largest mean deflection DAmF) and the
                                    checks there (below); the other indices unused */
} bd_simulate_deck_vbi_result;

/* The sweep over md->speeds of md's one sprung vehicle (forward) on a deck
 * (bridge.type beam_torsion, plate) with the model's roads and braking
 * (vbi_deck.h; solver parameters bd_sim_vbi_params).  *out allocated (also
 * on error, when allocation worked: free it with bd_simulate_deck_vbi_free,
 * NULL-safe).  Errors: BD_ERR_INPUT at $.vehicles for more than one vehicle,
 * those of bd_vbi_deck_vehicle, bd_deck_modes_solve, bd_deck_static_alloc,
 * bd_deck_resp_alloc, bd_sim_roads, bd_vbi_deck_run; BD_ERR_NOMEM. */
bd_status bd_simulate_deck_vbi(const bd_model *md, bd_simulate_deck_vbi_result **out,
                               bd_error *err);
/* The same on the caller's modes (as bd_simulate_deck_with; NULL: solved here). */
bd_status bd_simulate_deck_vbi_with(const bd_model *md, const bd_deck_modes *modes,
                                    bd_simulate_deck_vbi_result **out, bd_error *err);
void bd_simulate_deck_vbi_free(bd_simulate_deck_vbi_result *r);

/* One row of an interaction history on a deck: the solver's state (vbi.h:
 * contacts, tyre forces, vehicle DOFs) and the deck's responses. */
typedef void (*bd_deck_vbi_history_fn)(void *ctx, const bd_vbi_state *s,
                                       const bd_deck_history_row *row);
/* The time history of one crossing of the interaction sweep at speed v
 * [m/s] on road profile 0 (the sweep's set-up and solver parameters): hist
 * is called at every step while the vehicle is on the deck (the recording
 * window of vbi.h).  Errors: those of bd_simulate_deck_vbi. */
bd_status bd_simulate_deck_vbi_history(const bd_model *md, const bd_deck_modes *modes, double v,
                                       bd_deck_vbi_history_fn hist, void *ctx, bd_error *err);

/* ---- the checks of a deck sweep (simulate_deck_checks.c) ----
 * With analysis.convergence_check (default on) both deck sweeps run their
 * critical speed (summary.i_critical: the largest (mean) deflection DAmF)
 * again on road profile 0 with half the time step and with twice the modes
 * (bd_simulate_deck_check_modes) and record the relative changes of the
 * moment and deflection DAmF in their summary as bd_sim_run does for the
 * beam (sim.h: convergence_*, modes_*), so that the JSON `convergence`, the
 * sheet and the plausibility warnings are the beam's. */

/* The records: the sweep's DAmF at the critical speed (moment, deflection)
 * against the rerun's. */
void bd_simulate_deck_record_dt(bd_sim_summary *s, double dt_half, double moment, double deflection,
                                double moment_half, double deflection_half);
void bd_simulate_deck_record_modes(bd_sim_summary *s, size_t n, size_t n_check, double moment,
                                   double deflection, double moment_check,
                                   double deflection_check);
/* The modes of the check for a sweep on n: 2 n, at most BD_MAX_MODES. */
size_t bd_simulate_deck_check_modes(size_t n);
/* The checks of the constant wheel forces (deck_mf.h) at crit, on the sweep's
 * modes d, static surfaces s, points, vehicle and parameters p.  Errors
 * those of bd_deck_mf_alloc, bd_deck_mf_run, bd_deck_modes_solve. */
bd_status bd_simulate_deck_mf_checks(const bd_model *md, const bd_deck_modes *d,
                                     const bd_deck_static *s, const bd_load_point *pts, size_t np,
                                     const bd_deck_vehicle *v, const bd_deck_mf_params *p,
                                     const bd_deck_mf_result *crit, bd_sim_summary *sum,
                                     bd_error *err);

#ifdef __cplusplus
}
#endif

#endif
