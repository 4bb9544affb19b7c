/* bridgedyn/job.h - one design job: load everything once, run, write, free.
 *
 * A bd_job owns what every command of the CLI (and any program linking the
 * library) needs for one input file:
 *   - ONE units system (units.h: the UDUNITS-2 database is read once), used
 *     to read the input, the rules and the vehicle files;
 *   - the model (input.h), with its library vehicles;
 *   - the rules (rules.h) and their directory;
 *   - after bd_job_run_design: the design axle (DIR/vehicles/<id>.json,
 *     design.h) and the design result;
 *   - after bd_job_run_frequency / bd_job_run_simulate: the results of the
 *     `frequency` and `simulate` commands (below).
 * Nothing is loaded twice and no error is dropped: each call returns the
 * first error with its file and JSON path (error.h).
 *
 *   bd_job *j = NULL;
 *   bd_job_options o = bd_job_options_default();
 *   if (bd_job_open("bridge.json", &o, &j, &err) == BD_OK &&
 *       bd_job_run_design(j, BD_DESIGN_PART_ALL, &err) == BD_OK)
 *     bd_job_write_design_json(j, "design", "result.json", &err);
 *   bd_job_free(j);
 *
 * Ownership: bd_job_open allocates *out (also on error, when allocation
 * worked: free it with bd_job_free, NULL-safe); the pointers returned by the
 * accessors are owned by the job and live until bd_job_free.
 * Threads: a job is used from one thread; its runs are parallel inside
 * (OpenMP, bd_job_options.threads) and deterministic for any thread count.
 * GSL errors: the library checks the status of every GSL call and returns
 * BD_ERR_NUMERIC (error.h), but GSL's default error handler aborts the
 * process before the call returns.  bd_job_open therefore turns that
 * default off with bd_errors_returned (error.h) when the program has
 * installed no handler of its own; a program's own handler is kept (it is
 * process-global state: the library replaces only GSL's abort, which no
 * program calling a library that returns errors can want).  A program that
 * calls the core API without a job (bridge.h, modes.h, sim.h, study.h, ...)
 * calls bd_errors_returned() itself once, before its threads start, as the
 * CLI and examples/c/bridge_modes.c do.
 * Layer: io (the only layer that reads files).
 */
#ifndef BRIDGEDYN_JOB_H
#define BRIDGEDYN_JOB_H

#ifdef BD_LAYER_CORE /* CMakeLists.txt, "Layers": the core includes core headers only */
#error "layering: the numerical core includes the io-layer header bridgedyn/job.h"
#endif

#include <stdio.h>

#include "bridgedyn/deck_modes.h"
#include "bridgedyn/design.h"
#include "bridgedyn/error.h"
#include "bridgedyn/freqcheck.h"
#include "bridgedyn/jdoc.h"
#include "bridgedyn/model.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/plausibility.h"
#include "bridgedyn/rules.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/simulate.h"
#include "bridgedyn/units.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct bd_job bd_job;

typedef struct {
  const char *rules_dir; /* rules and vehicle library; NULL: bd_rules_default_dir() */
  int threads;           /* OpenMP threads of the runs; 0: OpenMP default */
  /* progress of bd_job_run_design (bd_design_options.progress); NULL: none */
  void (*progress)(void *ctx, const char *stage, size_t done, size_t total);
  void *progress_ctx;
  const char *text;      /* the input as NUL-terminated JSON text (e.g. read from standard
                            input); NULL: read the file named by bd_job_open's `input`, which
                            otherwise only names the text in messages and results */
} bd_job_options;

bd_job_options bd_job_options_default(void);

/* Read the units database, the input file and the rules; turns GSL's
 * aborting default error handler off (see the top).  Errors: those of
 * bd_units_alloc, bd_input_load_opts (BD_ERR_INPUT, BD_ERR_IO) and
 * bd_rules_load_units (BD_ERR_RULES); BD_ERR_NOMEM. */
bd_status bd_job_open(const char *input, const bd_job_options *o, bd_job **out, bd_error *err);
void bd_job_free(bd_job *j);

const bd_model *bd_job_model(const bd_job *j);
const bd_rules *bd_job_rules(const bd_job *j);
const char *bd_job_rules_dir(const bd_job *j);

/* The model's modes (bd_sim_modes_params), solved once on first use and
 * shared by the design run; owned by the job.  Errors: bd_modes_solve's. */
bd_status bd_job_modes(bd_job *j, const bd_modes **out, bd_error *err);

/* A deck's modes (bridge.type beam_torsion, plate; bd_sim_modes_params),
 * solved once on first use and shared by `frequency` and the design run;
 * owned by the job.  Errors: BD_ERR_INTERNAL for a beam, those of
 * bd_deck_modes_solve. */
bd_status bd_job_deck_modes(bd_job *j, const bd_deck_modes **out, bd_error *err);

/* The frequency cross-checks of the first bending frequency f1 [Hz] (of
 * bd_job_modes, or of a deck's modes) with the job's provisions: the same
 * call as step 1 of the design (bd_design_freqcheck). */
bd_status bd_job_freqcheck(const bd_job *j, double f1, bd_freqcheck *out, bd_error *err);

/* Run the design job (design.h), only the parts asked for (bd_design_part
 * flags; those a part needs are added, see bd_design_parts_needed).  The
 * design axle is read from the vehicle library the first time.  Errors:
 * those of bd_vehicle_io_load_units and bd_design_run. */
bd_status bd_job_run_design(bd_job *j, unsigned parts, bd_error *err);

/* The options the job passes to bd_design_run: the loaded provisions and,
 * after a run that needed it, the design axle and the modes; owned by the job. */
const bd_design_options *bd_job_design_options(const bd_job *j);

/* The result of the last bd_job_run_design (NULL before). */
const bd_design_result *bd_job_design(const bd_job *j);
/* The name of the library design axle ("" when none was read). */
const char *bd_job_axle_name(const bd_job *j);

/* The design result as a JSON document (result_json.h: "program" with the
 * command name, then the design blocks); *out owned by the caller
 * (bd_jdoc_free).  Errors: BD_ERR_INTERNAL before a run, BD_ERR_NOMEM. */
bd_status bd_job_design_json(const bd_job *j, const char *command, bd_jdoc **out, bd_error *err);

/* bd_job_design_json written to path atomically (no partial file; jdoc.h).
 * Errors: those of bd_job_design_json and bd_jdoc_write_file (BD_ERR_IO). */
bd_status bd_job_write_design_json(const bd_job *j, const char *command, const char *path,
                                   bd_error *err);

/* bd_job_design_json as text (pretty-printed, NUL-terminated), for bindings;
 * free with free().  NULL with err set on failure. */
char *bd_job_design_json_text(const bd_job *j, const char *command, bd_error *err);

/* ---- `frequency`: the modes and the cross-checks, no simulation ---- */

typedef struct {
  const bd_modes *modes;           /* the beam's (bd_job_modes); NULL for a deck */
  const bd_deck_modes *deck_modes; /* a deck with width (bridge.type beam_torsion,
                                      plate); NULL for the beam */
  bd_freqcheck check;              /* of the first bending frequency (bd_job_freqcheck) */
  bd_warnings warnings;            /* the vehicle check (bd_plausibility_vehicles) */
} bd_job_frequency_result;

/* Solve the modes (once) and run the cross-checks.  Errors: those of
 * bd_job_modes, bd_deck_modes_solve and bd_job_freqcheck. */
bd_status bd_job_run_frequency(bd_job *j, bd_error *err);
/* The result of the last bd_job_run_frequency (NULL before); owned by the job. */
const bd_job_frequency_result *bd_job_frequency(const bd_job *j);
/* The JSON of `frequency --json` (README, "Commands"; schema/): "program",
 * "input", "modes" (and "deck" for a deck), "cross_checks", "warnings";
 * *out owned by the caller (bd_jdoc_free).  Errors: BD_ERR_INTERNAL before
 * a run, BD_ERR_NOMEM. */
bd_status bd_job_frequency_json(const bd_job *j, bd_jdoc **out, bd_error *err);

/* ---- `simulate`: every speed of the input ---- */

typedef enum {
  BD_JOB_SIM_FORCES,      /* constant moving forces on the beam (simulate.h) */
  BD_JOB_SIM_INTERACTION, /* vehicle-bridge interaction on the beam (sim.h) */
  BD_JOB_SIM_DECK,        /* constant wheel forces on a deck with width (simulate.h) */
  BD_JOB_SIM_DECK_VBI     /* a sprung vehicle (or a road, braking) on a deck with width */
} bd_job_sim_kind;

/* Which sweep the model runs: interaction unless bd_model_is_moving_force,
 * a deck when bridge.type is not the beam (with interaction when the
 * vehicle is not a set of constant forces and drives forward; a backward
 * one gets the constant-force sweep's refusal at its direction). */
bd_job_sim_kind bd_job_sim_kind_of(const bd_model *md);

typedef struct {
  bd_job_sim_kind kind;
  size_t n_speeds;                 /* md->speeds.n */
  const bd_modes *modes;           /* the beam's (NULL for a deck) */
  /* BD_JOB_SIM_FORCES */
  const bd_mf_result *forces;      /* [n_speeds] */
  bd_simulate_forces_max forces_max;
  /* BD_JOB_SIM_INTERACTION */
  const bd_sim_speed *sim;         /* [n_speeds] */
  bd_sim_summary summary;
  /* BD_JOB_SIM_DECK */
  const bd_simulate_deck_result *deck;
  /* BD_JOB_SIM_DECK_VBI */
  const bd_simulate_deck_vbi_result *deck_vbi;
  /* the findings: the vehicle check (the first n_vehicle_warnings), then,
   * with interaction, those of the sweep (bd_plausibility_sweep) and of the
   * characteristic moment DAF */
  bd_warnings warnings;
  size_t n_vehicle_warnings;
  double critical_speed;           /* the largest (mean) deflection DAF's speed [m/s];
                                      the deck: the largest DAmF's */
} bd_job_simulate_result;

/* Run the sweep of the model's kind over every speed (threads and progress
 * of the job's options; progress stages "speeds" or "crossings").  Errors:
 * those of bd_job_modes, bd_simulate_forces, bd_sim_run, bd_simulate_deck;
 * BD_ERR_NOMEM. */
bd_status bd_job_run_simulate(bd_job *j, bd_error *err);
/* The result of the last bd_job_run_simulate (NULL before); owned by the job. */
const bd_job_simulate_result *bd_job_simulate(const bd_job *j);
/* The JSON of `simulate --json` (README, "Commands"; schema/); *out owned
 * by the caller.  Errors: BD_ERR_INTERNAL before a run, BD_ERR_NOMEM. */
bd_status bd_job_simulate_json(const bd_job *j, bd_jdoc **out, bd_error *err);

/* The time history of one crossing at speed v [m/s] (v <= 0: the critical
 * speed of the last bd_job_run_simulate) as CSV text into f, the format of
 * `simulate --csv` (README): a comment line with the units, a header, one
 * row per step; columns t_s, x_front_m, (recording with interaction), the
 * deflection and moment at each section of bd_history_sections, the axle
 * forces (with interaction: contact positions and forces, vehicle DOFs).
 * A deck with width (bridge.type beam_torsion, plate): t_s, x_front_m, the
 * deflection and the moment at their governing points (w_gov_m, M_gov_Nm or
 * the plate's Mx_gov_Nm_per_m), the support reactions R_at_<x>m_N, then the
 * axle forces (with interaction: contacts and vehicle DOFs, the rows while
 * the vehicle is on the deck); the header line names the points.  Errors:
 * those of bd_job_check_history, BD_ERR_INTERNAL before a run, those of the
 * crossing (bd_moving_force_run, bd_history_run, bd_simulate_deck_history,
 * bd_simulate_deck_vbi_history). */
bd_status bd_job_write_history_csv(const bd_job *j, double v, FILE *f, bd_error *err);

/* BD_OK when the job's model has a time history (every bridge type does;
 * callable before the run, so that a command fails before computing);
 * BD_ERR_INTERNAL when the job is not open. */
bd_status bd_job_check_history(const bd_job *j, bd_error *err);

#ifdef __cplusplus
}
#endif

#endif
