/* bridgedyn/sim.h - the simulation driver: every speed x every road profile.
 *
 * For the analysis described by a bd_model (vehicles, speeds, road, options),
 * runs one coupled crossing (bd_vbi_run) per (speed, profile) and summarises
 * the DAFs over the profiles of each speed with bd_stats (mean, standard
 * deviation, confidence interval of the mean, characteristic mean + k sigma).
 *
 * Determinism: profile k is built from (road.seed, k) (road.h), the same for
 * every speed, and every task writes only its own slot, so results are
 * identical for any number of threads.  Parallel with OpenMP over the
 * flattened (speed, profile) tasks; each thread owns its bd_response.
 * The roads are built once, before the sweep, and shared read-only.
 *
 * Vehicles: an entry's own speed (has_speed) overrides the sweep speed; start
 * positions are the entry's start, else `headway` behind the previous
 * vehicle's start, else the solver default (bd_vbi: on the approach with a
 * road, at the bridge entry without).
 */
#ifndef BRIDGEDYN_SIM_H
#define BRIDGEDYN_SIM_H

#include <stddef.h>

#include "bridgedyn/error.h"
#include "bridgedyn/model.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/moving_force.h"
#include "bridgedyn/stats.h"
#include "bridgedyn/vbi.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Results of one speed. */
typedef struct {
  double speed;               /* sweep speed [m/s] */
  size_t n_profiles;
  bd_stats daf_deflection;    /* over the profiles */
  bd_stats daf_moment;        /* DAmF */
  bd_stats fdaf_deflection;
  bd_stats fdaf_moment;       /* FDAmF */
  bd_daf first;               /* profile 0 in full (sections, times, statics) */
  double dt;                  /* step used (profile 0) [s] */
  size_t steps;
  size_t n_contacts;          /* all axles of all vehicles, in order */
  double static_force[BD_VBI_MAX_CONTACTS]; /* static tyre force per axle [N] */
  double max_force[BD_VBI_MAX_CONTACTS];    /* largest dynamic tyre force per axle over
                                               the profiles, while on the bridge [N] */
  double max_force_ratio;     /* largest tyre force / static, any axle, any profile */
  size_t max_force_axle;      /* contact index of it */
  size_t contact_losses;      /* all profiles together */
  int has_loss;
  bd_vbi_event first_loss;    /* first loss of the first profile that had one */
  size_t profile_first_loss;
  int stopped;                /* a braking vehicle stopped (profile 0) */
  double min_speed;           /* [m/s] (profile 0) */
} bd_sim_speed;

/* A dt/2 rerun changing the moment DAF by more than this (relative) is
 * flagged: not converged in the time step. */
#define BD_SIM_CONVERGENCE_LIMIT 0.005

typedef struct {
  size_t i_critical;          /* index of the largest mean deflection DAF */
  size_t i_moment;            /* index of the largest mean moment DAF */
  size_t i_characteristic;    /* index of the largest characteristic moment DAF */
  /* convergence check at the critical speed, profile 0 (dt vs dt/2) */
  int convergence_checked;
  int convergence_per_crossing; /* 1: the step is the crossing time / analysis.steps_per_crossing
                                   alone (constant forces on a deck: analysis.dt does not apply) */
  double convergence_dt;      /* [s] */
  double convergence_daf;     /* moment DAF with dt/2 */
  double convergence_change;  /* relative change of the moment DAF [-] */
  double convergence_change_deflection;
  double convergence_change_reaction; /* largest over the supports' reaction DAFs [-]; -1:
                                         not checked (no reaction, or a deck) */
  /* modes check at the critical speed, profile 0: n against 2n modes
   * (capped at BD_MAX_MODES), same solver parameters otherwise */
  int modes_checked;
  size_t modes_n, modes_n_check;
  double modes_daf;                /* moment DAF with modes_n_check modes */
  double modes_change;             /* relative change of the moment DAF [-] */
  double modes_change_deflection;
  double modes_change_reaction;    /* as convergence_change_reaction */
} bd_sim_summary;

typedef void (*bd_sim_progress_fn)(void *ctx, size_t done, size_t total);

typedef struct {
  int threads;                  /* 0: OpenMP default */
  bd_sim_progress_fn progress;  /* called from one thread; may be NULL */
  void *progress_ctx;
  bd_response_params response;  /* response grid */
} bd_sim_options;

bd_sim_options bd_sim_options_default(void);

/* The default number of modes (analysis.modes not given) covers the
 * excitation band of the crossings with a margin:
 *   f_band = max(f_vehicle, f_road, f_crossing),
 *   f_vehicle  the highest natural frequency of the sprung vehicles [Hz],
 *   f_road     v_max n_max, the shortest road wave (road.n_max) at the
 *              highest speed [Hz] (0 on a smooth road),
 *   f_crossing v_max / (2 L_min), the half wave of a force crossing the
 *              shortest span [Hz],
 * and every mode up to f_limit = BD_SIM_MODES_MARGIN f_band is kept, at
 * least BD_SIM_MODES_PER_SPAN per span, at most BD_MAX_MODES.  Why the
 * margin of 2: a mode at twice the forcing frequency responds almost
 * quasi-statically (dynamic part 1/(2^2 - 1) = 1/3 of its static one), and
 * the static part of every mode is exact in the responses (response.h).  Why
 * three per span: the first symmetric, antisymmetric and second symmetric
 * mode of a span carry the load's passage (a rigid-tyre vehicle's contact
 * force is not band-limited by its suspension); with fewer, the examples'
 * DAF moved by up to 1e-2 against 20 modes, with three by at most 1e-3.  The
 * modes check (n versus 2n at the critical speed) reports what the kept
 * modes miss.  The 2-D decks (bridge.type other than the beam) keep
 * bd_modes_params_default's count. */
#define BD_SIM_MODES_MARGIN 2.0
#define BD_SIM_MODES_PER_SPAN 3

typedef struct {
  double f_vehicle, f_road, f_crossing; /* [Hz], see above */
  double f_band;   /* the largest of the three [Hz] */
  double margin;   /* BD_SIM_MODES_MARGIN */
  double f_limit;  /* margin f_band [Hz] */
  size_t n_modes;  /* the modes kept */
  int from_rule;   /* 1: by the rule; 0: analysis.modes given (the band still described) */
} bd_sim_modes_choice;

/* The rule above for the model on bridge b (NULL: the model's own; a study
 * puts its bridges under one model).  Solves the bridge's modes to count
 * them (the documented default count first, BD_MAX_MODES if that does not
 * reach f_limit); no error: a bridge whose modes fail gives the default
 * count, and the caller's own solve reports the error. */
bd_sim_modes_choice bd_sim_modes_choose(const bd_model *md, const bd_bridge *b);
/* The band alone, without solving (n_modes: analysis.modes, 0 under the
 * rule): for estimates made before any solve (io/budget). */
bd_sim_modes_choice bd_sim_modes_band(const bd_model *md, const bd_bridge *b);

/* The solver parameters of the model's analysis options (defaults where the
 * file gives none): modes (the count of bd_sim_modes_choose), response grid,
 * moving forces, interaction.  _for: the modes of bridge b under the model. */
bd_modes_params bd_sim_modes_params(const bd_model *md);
bd_modes_params bd_sim_modes_params_for(const bd_model *md, const bd_bridge *b);
bd_response_params bd_sim_response_params(const bd_model *md);
bd_mf_params bd_sim_mf_params(const bd_model *md);

/* The statistics over the road profiles of one DAF measure x[0..n-1] at one
 * speed with the model's analysis.confidence (0.95 when not set) and
 * analysis.characteristic_k: the characteristic value mean + k sd of the
 * beam's sweep and of the deck's (stats.h; n = 1: the value itself).
 * Errors as bd_stats_compute. */
bd_status bd_sim_stats(const bd_model *md, const double *x, size_t n, bd_stats *out,
                       bd_error *err);

/* The bd_vbi_params of the model's analysis options. */
bd_vbi_params bd_sim_vbi_params(const bd_model *md);

/* The vehicles of the crossing at sweep speed v [m/s] into veh[BD_MAX_VEHICLES]. */
size_t bd_sim_vehicles(const bd_model *md, double v, bd_vbi_vehicle *veh);

/* Build road profile k of the model into *out (NULL for a smooth road). */
bd_status bd_sim_road(const bd_model *md, size_t k, bd_road **out, bd_error *err);

/* Build the model's road profiles (n = md->road.n_profiles, or 1); roads[k]
 * NULL for a smooth road.  Free with bd_sim_roads_free. */
bd_status bd_sim_roads(const bd_model *md, bd_road **roads, size_t *n, bd_error *err);
void bd_sim_roads_free(bd_road **roads, size_t n);

/* The whole sweep: out[md->speeds.n], summary.  modes from bd_modes_solve. */
bd_status bd_sim_run(const bd_model *md, const bd_modes *m, const bd_sim_options *o,
                     bd_sim_speed *out, bd_sim_summary *summary, bd_error *err);

#ifdef __cplusplus
}
#endif

#endif
