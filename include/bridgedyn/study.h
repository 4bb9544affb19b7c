/* bridgedyn/study.h - vehicle studies over a bridge stock.
 *
 * The question of [GonzalezSchmidt2017] sections 2-4: for every bridge of a
 * stock and every vehicle configuration, (1) the extreme static load effects
 * and their ratio to a reference vehicle's, (2) the fatigue damage of one
 * crossing and the fatigue life relative to the reference vehicle's, (3) the
 * dynamic amplification versus speed.
 *
 * A study is bridges x vehicles x effects.  One TASK is one (bridge, vehicle)
 * pair, index task = bridge * n_vehicles + vehicle; bd_study_task_run
 * computes it alone, from the study only (no state shared between tasks), so
 * the results do not depend on the order, the threads or the MPI ranks that
 * ran the tasks: they are bit-identical.  bd_study_finish then fills what
 * compares a vehicle with the reference vehicle on the same bridge.
 *
 * Effects (bridge-relative, so that one list applies to a whole stock):
 *   moment    at a fraction `at` of span `span` (sagging positive), governing: max;
 *   hogging   the moment over support `support` (an interior support), governing: min;
 *   shear     just to the right of support `support` (< n_spans: the core's
 *             shear influence line at the support, a force on the support counted
 *             on the span side), governing: the larger in magnitude of max and min;
 *   reaction  at support `support` (positive upward), governing: max;
 *   deflection at a fraction `at` of span `span` (downward positive), governing: max.
 * An effect that does not exist on a bridge (span or support index beyond it,
 * hogging at an end support) is "not applicable" there, not an error.
 *
 * Static extremes: exact influence lines (influence.h) with the static axle
 * loads, every front-axle position, both directions of travel (a vehicle
 * going backward is the forward vehicle with mirrored offsets).
 *
 * Fatigue: the effect history of one forward crossing: with fatigue_speed > 0
 * the moving-force response (static + dynamic, study->dyn's analysis options)
 * at every time step at that speed (moment, hogging, reaction, deflection);
 * otherwise the static history, sampled at the
 * front-axle positions of a grid of step `position_step` (0: rule
 * bd_study_position_step) merged with every position that puts an axle on
 * the effect's section (the kinks of the influence line), times
 * `amplification` (1: static; a DAF otherwise); rainflow (fatigue.h); stress
 * range = effect range x scale, scale = the effect's stress per unit effect
 * [Pa per N m or Pa per N], or, with reference_stress_range > 0, the scale
 * that makes the reference vehicle's largest range on that bridge equal to
 * it (a detail sized for the reference traffic); Miner's damage per crossing
 * on the effect's S-N curve.  Relative fatigue life (bd_study_finish):
 *   same number of vehicles:  L / L_ref = D_ref / D;
 *   same payload carried:     L / L_ref = (D_ref / D) (payload / payload_ref)
 * (a vehicle carrying more needs fewer crossings for the same tonnage).
 *
 * Dynamic amplification per vehicle and bridge, at every speed of the
 * study: BD_STUDY_DYN_FORCES runs the moving-force sweep of `simulate`
 * (bd_simulate_forces, simulate.h: forward, the static axle loads);
 * BD_STUDY_DYN_INTERACTION runs bd_sim_run (the vehicle's own model on the
 * road of the study, every profile, statistics over them) with the analysis
 * options of study->dyn; the fatigue history's crossing is
 * bd_simulate_forces_crossing.  The bridge's modes are solved once per
 * bridge and thread (bd_study_modes_params), one set for every vehicle's
 * crossings on it.  analysis.output_sections is not used (one bridge's
 * positions; the DAF takes the section of the largest static effect).  DAF
 * definitions are those of response.h (DAmF of moment and deflection, FDAmF
 * of moment).
 *
 * Ownership: a bd_study is filled by the io layer (study_io.h) and freed with
 * bd_study_free; results are caller arrays of bd_study_task_count() entries,
 * each speed block n_speeds bd_study_speed entries.
 */
#ifndef BRIDGEDYN_STUDY_H
#define BRIDGEDYN_STUDY_H

#include <stddef.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/error.h"
#include "bridgedyn/fatigue.h"
#include "bridgedyn/model.h"
#include "bridgedyn/modes.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BD_STUDY_MAX_EFFECTS 16
#define BD_STUDY_NAME 128
#define BD_STUDY_PATH 96

typedef enum {
  BD_STUDY_MOMENT = 0,
  BD_STUDY_HOGGING = 1,
  BD_STUDY_SHEAR = 2,
  BD_STUDY_REACTION = 3,
  BD_STUDY_DEFLECTION = 4,
  BD_STUDY_N_KINDS = 5
} bd_study_effect_kind;

/* The kind's name in the study file and outputs ("moment", "hogging",
 * "shear", "reaction", "deflection") and its SI unit ("N m", "N", "m");
 * NULL for an unknown kind.  bd_study_effect_kind_of: the kind of a name,
 * -1 when unknown. */
const char *bd_study_effect_kind_name(bd_study_effect_kind k);
const char *bd_study_effect_kind_unit(bd_study_effect_kind k);
int bd_study_effect_kind_of(const char *name);

typedef enum {
  BD_STUDY_DYN_NONE = 0,
  BD_STUDY_DYN_FORCES = 1,     /* moving constant forces */
  BD_STUDY_DYN_INTERACTION = 2 /* vehicle-bridge interaction (sim.h) */
} bd_study_dynamic;

typedef struct {
  char name[64];               /* label ("M mid-span 1") */
  bd_study_effect_kind kind;
  size_t span;                 /* moment, deflection: span index */
  double at;                   /* moment, deflection: position in the span as a fraction [0, 1] */
  size_t support;              /* hogging, shear, reaction: support index */
  int fatigue;                 /* 1: fatigue computed for this effect */
  double stress_per_effect;    /* [Pa / (N m)] for moments, [Pa / N] for shear and
                                  reaction, [Pa / m] for deflection; used when the study's
                                  reference_stress_range is 0 */
  bd_sn_curve curve;           /* S-N curve of the detail (a copy) */
} bd_study_effect;

typedef struct {
  char name[BD_STUDY_NAME];
  char path[BD_STUDY_PATH];    /* JSON path of the entry in the study file */
  int failed;                  /* 1: the entry could not be read: error says why */
  bd_error error;
  bd_bridge bridge;
} bd_study_bridge;

typedef struct {
  char name[BD_STUDY_NAME];
  char id[64];                 /* library id, "" for an inline vehicle */
  char path[BD_STUDY_PATH];
  int failed;
  bd_error error;
  bd_vehicle_entry entry;      /* the vehicle model (interaction) */
  bd_force_vehicle forces;     /* static axle loads and offsets */
  double gvw;                  /* gross weight as a mass: sum of axle loads / g [kg] */
  double payload;              /* [kg]; 0: not given */
} bd_study_vehicle;

typedef struct {
  char name[BD_STUDY_NAME];
  size_t n_bridges;
  bd_study_bridge *bridges;    /* owned */
  size_t n_vehicles;
  bd_study_vehicle *vehicles;  /* owned */
  size_t n_effects;
  bd_study_effect effect[BD_STUDY_MAX_EFFECTS];
  size_t reference;            /* index of the reference vehicle */
  int do_static;               /* static extremes and ratios */
  int do_fatigue;              /* fatigue damage and relative lives */
  bd_study_dynamic dynamic;
  double position_step;        /* [m]; 0: bd_study_position_step */
  size_t elements_per_span;    /* influence-line mesh (0: influence.h default) */
  double amplification;        /* on the fatigue history (1: static) [-] */
  double fatigue_speed;        /* > 0: the fatigue history is the moving-force (dynamic)
                                  response of one crossing at this speed [m/s], for
                                  every effect but shear; 0: static */
  double reference_stress_range; /* [Pa]; > 0: scale each (bridge, effect) so that the
                                    reference vehicle's largest range equals it */
  double reference_life;       /* life under the reference traffic [years]; 0: not given */
  bd_model *dyn;               /* owned: speeds, road and analysis options of the dynamic
                                  part (its bridge and vehicle are placeholders: not used,
                                  but for the modes when no vehicle was read) */
} bd_study;

void bd_study_free(bd_study *s);

size_t bd_study_task_count(const bd_study *s);
size_t bd_study_n_speeds(const bd_study *s);  /* 0 without dynamics */
/* Number of failed bridge and vehicle entries. */
size_t bd_study_failed_entries(const bd_study *s);

/* Front-axle step of the static scans on a bridge of total length L [m]:
 * position_step when > 0, else L / 500 (the influence lines are cubics
 * between nodes, the extremes are refined and the kinks are sampled
 * exactly, so the grid only has to resolve the smooth parts). */
double bd_study_position_step(const bd_study *s, double L);

/* 1 when effect e exists on bridge b (see the top), else 0; *section gets
 * its section [m] (moment, hogging, shear) or support index (reaction) and
 * *kind the influence line it needs (may be NULL). */
int bd_study_effect_applies(const bd_study_effect *e, const bd_bridge *b, double *section,
                            int *kind);

typedef struct {
  int applicable;        /* the effect exists on this bridge */
  double max;            /* largest static effect, all positions, both directions
                            [N m for moments, N for shear and reactions] */
  double front_max;      /* front-axle position [m] */
  int dir_max;           /* +1 forward, -1 backward */
  double min;            /* most negative */
  double front_min;
  int dir_min;
  double governing;      /* the design value of the effect kind (see the top) */
  int has_ratio;         /* ratio filled (the reference succeeded, non-zero) */
  double ratio;          /* governing / reference governing [-] */
  /* fatigue (one forward crossing) */
  int has_fatigue;
  double scale;          /* stress per unit effect used [Pa per unit] */
  double cycles;         /* counted cycles per crossing */
  double max_range;      /* largest stress range [Pa] */
  double damage;         /* Miner damage per crossing [-] */
  int has_life;          /* relative lives filled (reference damage > 0) */
  int life_infinite;     /* damage 0: no fatigue damage at all */
  double life_count;     /* L / L_ref, same number of vehicles [-] */
  int has_life_payload;  /* both payloads given */
  double life_payload;   /* L / L_ref, same payload carried [-] */
} bd_study_effect_result;

typedef struct {
  double speed;            /* [m/s] */
  double daf_moment;       /* DAmF of moment (mean over profiles) [-] */
  double daf_moment_char;  /* characteristic (mean + k sd; = mean for one profile) */
  double fdaf_moment;      /* FDAmF of moment (mean) */
  double daf_deflection;   /* DAmF of deflection (mean) */
} bd_study_speed;

typedef struct {
  bd_status status;        /* BD_OK, or why the task failed */
  char message[BD_ERROR_MESSAGE_MAX]; /* formatted error ("" when ok) */
  bd_study_effect_result e[BD_STUDY_MAX_EFFECTS];
  /* dynamic summary over the speeds */
  int has_dynamic;
  double f1;               /* first natural frequency [Hz] */
  double daf_max;          /* largest DAmF of moment (mean) [-] */
  double speed_daf_max;    /* [m/s] */
  double daf_char_max;     /* largest characteristic DAmF of moment */
  double speed_char_max;
} bd_study_result;

/* One task (see the top); speeds: bd_study_n_speeds entries.  Failed entries
 * give status = the entry's error without computing.  Returns the status
 * (also in r->status); the task's error text is in r->message. */
bd_status bd_study_task_run(const bd_study *s, size_t task, bd_study_result *r,
                            bd_study_speed *speeds);

/* The model of one crossing that the study's tasks run (bd_study_task_run),
 * into *md (caller's; a bd_model is large, allocate it): s->dyn (the study's
 * speeds, road and analysis options) with bridge b and the single vehicle sv
 * (its entry, its static axle loads as md->vehicle), no output sections;
 * forces = 1: the vehicle forward, as the moving-force runs drive it
 * (forces = 0: as its entry says). */
void bd_study_crossing_model(const bd_study *s, const bd_bridge *b, const bd_study_vehicle *sv,
                             int forces, bd_model *md);

/* The modes solver's parameters on bridge b (one of s's) for every dynamic
 * crossing and moving-force fatigue history of the study on it:
 * analysis.modes when given, else the largest count that the rule of
 * `simulate` (sim.h, bd_sim_modes_choose) gives over the crossings the study
 * runs on b: each vehicle's interaction at the study's speeds (its natural
 * frequencies count), its moving forces (BD_STUDY_DYN_FORCES at the study's
 * speeds, the fatigue history at fatigue_speed alone) without a vehicle
 * frequency, as constant forces in `simulate`.  A vehicle thus keeps at
 * least the modes `simulate` would keep for it alone, more when another
 * vehicle of the study needs more.  With no vehicle read, the count of the
 * study's own model (constant forces at its speeds).  Errors: BD_ERR_NOMEM. */
bd_status bd_study_modes_params(const bd_study *s, const bd_bridge *b, bd_modes_params *out,
                                bd_error *err);

typedef void (*bd_study_progress_fn)(void *ctx, size_t done, size_t total);
/* Called, serialised, after each task finishes (a journal); may be NULL. */
typedef void (*bd_study_done_fn)(void *ctx, size_t task, const bd_study_result *r,
                                 const bd_study_speed *speeds);

typedef struct {
  int threads;                   /* 0: OpenMP default */
  const unsigned char *skip;     /* skip[task] = 1: already done (results given); may be NULL */
  bd_study_progress_fn progress; /* may be NULL */
  void *progress_ctx;
  bd_study_done_fn done;         /* may be NULL */
  void *done_ctx;
} bd_study_options;

bd_study_options bd_study_options_default(void);

/* Every task not skipped, in parallel (OpenMP, dynamic schedule), into
 * results[task] and speeds[task * n_speeds ...]. */
void bd_study_run(const bd_study *s, const bd_study_options *o, bd_study_result *results,
                  bd_study_speed *speeds);

/* Ratios and relative lives against the reference vehicle (serial). */
void bd_study_finish(const bd_study *s, bd_study_result *results);

/* Bytes of one task's packed record, and pack/unpack (the journal and MPI
 * carry these; the layout is that of this build). */
size_t bd_study_record_size(const bd_study *s);
void bd_study_pack(const bd_study *s, const bd_study_result *r, const bd_study_speed *speeds,
                   unsigned char *out);
void bd_study_unpack(const bd_study *s, const unsigned char *in, bd_study_result *r,
                     bd_study_speed *speeds);

#ifdef __cplusplus
}
#endif

#endif
