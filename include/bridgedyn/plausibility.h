/* bridgedyn/plausibility.h - plausibility warnings of a result, as data.
 *
 * A result that computes without error can still be implausible (a tyre
 * force many times its static value, wheels that leave the road in most
 * crossings, a time step that has not converged, a DAF beyond the range any
 * code or study reports, a vehicle whose frequencies no real vehicle has).
 * Each finding is one bd_warning: a stable code, a severity, the subject it
 * concerns, a sentence with the numbers, and the numbers themselves as named
 * parameters with their SI unit, so that every writer (JSON, sheet, CLI)
 * emits the same facts.  The checks never stop a run: exit status 0 stays.
 *
 * Thresholds (one place, the macros below) and why:
 *  - BD_PLAUS_FORCE_RATIO 2: a dynamic tyre force above twice the static one
 *    is beyond what weigh-in-motion and road-friendliness tests report for
 *    heavy vehicles (dynamic load coefficients of about 0.1-0.3) and usually
 *    means a mode of the vehicle model rings in resonance; 5 is severe;
 *  - BD_PLAUS_LOSS_FRACTION 0.05: contact-loss events per axle and crossing;
 *    an occasional loss over a plank or a bump is physical, losses in more
 *    than 5% of the axle crossings are not on a normal road (0.5: severe);
 *  - convergence: BD_SIM_CONVERGENCE_LIMIT (sim.h), the moment DAF changing
 *    more than 0.5% with dt/2;
 *  - DAF: above the largest factor of the code comparison (caller passes it)
 *    and above BD_PLAUS_DAF_MAX 2.0, the top of the range of the studies
 *    ([HRB1959] tests up to about +100% on short spans, [HumarKashif1993]
 *    envelopes below 2);
 *  - vehicle: every bounce and axle-hop frequency in BD_PLAUS_VEHICLE_F_MIN
 *    .. BD_PLAUS_VEHICLE_F_MAX (0.5-30 Hz: body bounce of road vehicles
 *    about 1-5 Hz, axle hop 8-15 Hz); static loads > 0 on every axle and a
 *    static tyre deflection below BD_PLAUS_TYRE_DEFLECTION (0.1 m: a heavy
 *    tyre deflects a few cm under its load).
 * Units: SI in every parameter (the unit is named with it).
 * Ownership: bd_warnings is a transparent fixed-size value; no allocation.
 * Core layer: libm only.
 */
#ifndef BRIDGEDYN_PLAUSIBILITY_H
#define BRIDGEDYN_PLAUSIBILITY_H

#include <stddef.h>

#include "bridgedyn/model.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BD_WARN_MAX 32
#define BD_WARN_PARAMS 4
#define BD_WARN_TEXT 320

#define BD_PLAUS_FORCE_RATIO 2.0
#define BD_PLAUS_FORCE_RATIO_SEVERE 5.0
#define BD_PLAUS_LOSS_FRACTION 0.05
#define BD_PLAUS_LOSS_FRACTION_SEVERE 0.5
#define BD_PLAUS_DAF_MAX 2.0
#define BD_PLAUS_VEHICLE_F_MIN 0.5
#define BD_PLAUS_VEHICLE_F_MAX 30.0
#define BD_PLAUS_TYRE_DEFLECTION 0.1

typedef enum {
  BD_WARN_NOTE = 0, /* worth reading, the result stands */
  BD_WARN_WARNING,  /* the result is doubtful: check the input */
  BD_WARN_SEVERE    /* the result is not credible as it stands */
} bd_warn_severity;

typedef struct {
  char name[32];
  double value;
  char unit[16];    /* SI unit, "1" for a plain number */
} bd_warn_param;

typedef struct {
  char code[40];            /* "axle_force_ratio", "contact_loss", "convergence_dt",
                               "convergence_modes", "convergence_dt_reaction",
                               "convergence_modes_reaction", "daf_range",
                               "vehicle_frequency", "vehicle_static" */
  bd_warn_severity severity;
  char subject[64];         /* what it concerns: "simulation", "vehicle 1 axle 2" ... */
  char message[BD_WARN_TEXT]; /* dimensional numbers as SI quantity marks (quantity.h):
                                render with display_units.h bd_display_text */
  size_t n_params;
  bd_warn_param param[BD_WARN_PARAMS];
} bd_warning;

typedef struct {
  size_t n;
  size_t dropped;           /* findings beyond BD_WARN_MAX (counted, not kept) */
  bd_warning w[BD_WARN_MAX];
} bd_warnings;

void bd_warnings_init(bd_warnings *ws);
/* "note", "warning", "severe". */
const char *bd_warn_severity_name(bd_warn_severity s);
/* Number of findings of at least this severity. */
size_t bd_warnings_count(const bd_warnings *ws, bd_warn_severity at_least);

/* Vehicle `index` (0-based) before any run: frequencies of body bounce and
 * axle hop (rigid ground) outside 0.5-30 Hz, static loads <= 0, static
 * tyre deflection above 0.1 m.  A vehicle of constant forces has nothing to
 * check. */
void bd_plausibility_vehicle(const bd_vehicle *v, size_t index, bd_warnings *ws);

/* bd_plausibility_vehicle of every vehicle of the model (md->vehicles), in
 * order: the vehicle check that `frequency`, `simulate` and `design` report. */
void bd_plausibility_vehicles(const bd_model *md, bd_warnings *ws);

/* A sweep of n speeds (sim.h): the largest tyre force ratio, the contact
 * losses per axle crossing (n_profiles crossings of n_contacts axles per
 * speed), the dt/2 and the n/2n modes convergence checks of the summary
 * (NULL: none). */
void bd_plausibility_sweep(const bd_sim_speed *res, size_t n, const bd_sim_summary *sum,
                           bd_warnings *ws);
/* The convergence findings of a sweep's summary alone (part of
 * bd_plausibility_sweep; the deck sweeps record their checks in the same
 * summary, simulate.h): a dt/2 or 2n-modes rerun changing the moment DAF by
 * more than BD_SIM_CONVERGENCE_LIMIT.  sum NULL: nothing. */
void bd_plausibility_convergence(const bd_sim_summary *sum, bd_warnings *ws);
/* What to change when the dt/2 check fails: the setting that sets the run's
 * step, "raise analysis.steps_per_crossing" (sum->convergence_per_crossing)
 * or "reduce analysis.dt" (a static string; the warning and the CLI line). */
const char *bd_plausibility_dt_advice(const bd_sim_summary *sum);
/* ... and when the 2n-modes check fails (the warning and the CLI line). */
#define BD_PLAUS_MODES_ADVICE "raise analysis.modes"

/* A DAF beyond the largest code factor `code_max` (0: none known) and beyond
 * BD_PLAUS_DAF_MAX; `what` names it ("characteristic moment DAF"). */
void bd_plausibility_daf(double daf, double code_max, const char *what, bd_warnings *ws);

#ifdef __cplusplus
}
#endif

#endif
