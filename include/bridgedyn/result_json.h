/* bridgedyn/result_json.h - the JSON writers of the results, one per result
 * type, used by every command and by programs linking the library.
 *
 * Each writer adds its blocks to the top level of a bd_jdoc (jdoc.h); the
 * caller writes the document (bd_jdoc_write_file: atomic) and frees it.  The
 * keys are those of README ("Commands", "Design result"); the output schemas
 * under schema/ describe them.  Units: SI throughout, percentages in *_pct.
 * Layer: io (cJSON stays behind jdoc.h).
 */
#ifndef BRIDGEDYN_RESULT_JSON_H
#define BRIDGEDYN_RESULT_JSON_H

#ifdef BD_LAYER_CORE /* CMakeLists.txt, "Layers": the core includes core headers only */
#error "layering: the numerical core includes the io-layer header bridgedyn/result_json.h"
#endif

#include "bridgedyn/design.h"
#include "bridgedyn/freqcheck.h"
#include "bridgedyn/jdoc.h"
#include "bridgedyn/model.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/moving_force.h"
#include "bridgedyn/response.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/simulate.h"
#include "bridgedyn/rules.h"

#ifdef __cplusplus
extern "C" {
#endif

/* "program" {name, version, command} and "input" {file, sha256, project,
 * bridge_id}. */
void bd_json_program(bd_jdoc *d, const bd_model *m, const char *command);

/* "modes"[]: index (1-based), frequency [Hz], omega [rad/s], period [s],
 * damping_ratio, shape {x_max [m], interior_nodes, span_amplitude[]}
 * (mode_shape.h). */
void bd_json_modes(bd_jdoc *d, const bd_modes *m);

/* The frequency cross-checks (freqcheck.h) as object "cross_checks" of
 * parent (NULL: the top level); the same keys wherever they appear. */
void bd_json_freqcheck(bd_jdoc *d, bd_jnode *parent, const bd_freqcheck *c);

/* A bd_stats (stats.h) as object `key` of parent: n, mean, sd, min, max,
 * confidence, ci_defined, ci_low, ci_high, k, characteristic. */
void bd_json_stats(bd_jdoc *d, bd_jnode *parent, const char *key, const bd_stats *s);

/* The dt/2 convergence check as object "convergence" of parent: speed, dt,
 * dt_half, daf_moment_half_dt, relative_change_moment,
 * relative_change_deflection, relative_change_reaction (the largest over the
 * supports, when checked), converged (the moment's change <=
 * BD_SIM_CONVERGENCE_LIMIT); the same in "modes". */
void bd_json_convergence(bd_jdoc *d, bd_jnode *parent, const bd_design_convergence *c);

/* Plausibility findings (plausibility.h) as array "warnings" of parent
 * (always written, [] when none): code, severity ("note", "warning",
 * "severe"), subject, message (its quantities in the display units of
 * us_units: 0 SI, 1 US), params {NAME: value}, units {NAME: SI unit}. */
void bd_json_warnings(bd_jdoc *d, bd_jnode *parent, const bd_warnings *ws, int us_units);

/* The names of the modes methods, in bd_modes_method order (modes.h),
 * NULL-terminated: the input's analysis.method and every output's
 * "modes_method".  bd_json_modes_method_name: the name of one ("fe" for a
 * value out of the list). */
extern const char *const bd_json_modes_method_names[];
const char *bd_json_modes_method_name(bd_modes_method m);

/* The name of a direction of travel in every output: "forward" (+1, towards
 * +x) or "backward" (-1), the words of the input's vehicle "direction". */
const char *bd_json_direction_name(int direction);

/* Per-span extremes as array "spans" of parent: x_left, x_right [m]; where
 * the span has them, static_max_moment [N m], x_static_moment [m],
 * dynamic_max_moment, daf_moment, static_max_deflection [m],
 * x_static_deflection, dynamic_max_deflection, daf_deflection (the dynamic
 * and DAF keys only when `dynamic`).  moment_dir / deflection_dir (may be
 * NULL): the governing direction per span, written as
 * "direction_moment" / "direction_deflection" ("forward" or "backward"). */
void bd_json_spans(bd_jdoc *d, bd_jnode *parent, const bd_daf_span *span, size_t n,
                   int dynamic, const int *moment_dir, const int *deflection_dir);

/* Per-support extremes as array "supports": x [m]; at a support with
 * hogging static_min_moment [N m] (dynamic_min_moment, daf_hogging); at a
 * restrained support static_max_reaction and static_min_reaction [N]
 * (dynamic_max_reaction, daf_reaction, dynamic_min_reaction).  hogging_dir /
 * reaction_dir as in bd_json_spans. */
void bd_json_supports(bd_jdoc *d, bd_jnode *parent, const bd_daf_support *sup, size_t n,
                      int dynamic, const int *hogging_dir, const int *reaction_dir);

/* The DAF definitions, written as analysis.daf_definition. */
extern const char *const bd_json_daf_definition;

/* One crossing's DAF record (response.h, bd_daf) into object o: static and
 * dynamic maxima with their sections and times, daf_* and fdaf_*, hogging
 * (when there is a negative static moment) and reaction. */
void bd_json_daf(bd_jdoc *d, bd_jnode *o, const bd_daf *x);

/* `simulate` with moving forces: "analysis", "results"[] (one per speed),
 * "max", "critical_speed"; i_defl, i_moment: indices of the largest
 * deflection and moment DAFs. */
void bd_json_mf_sweep(bd_jdoc *d, const bd_model *md, const bd_modes *m, const bd_mf_result *res,
                      size_t i_defl, size_t i_moment);

/* `simulate` with interaction (sim.h): "analysis", "results"[] with the
 * statistics over the road profiles, "max", "critical_speed",
 * "convergence" (when checked), "warnings" (ws, plausibility.h). */
void bd_json_sim_sweep(bd_jdoc *d, const bd_model *md, const bd_modes *m, const bd_sim_speed *res,
                       const bd_sim_summary *sum, const bd_warnings *ws);

/* `simulate` on a deck with width (simulate.h): "deck", "analysis" (solver,
 * daf_definition, vehicle_y [m], track_width [m], response_points), "modes"
 * (deck_json.h), "results"[] (speed, dt, daf_deflection, fdaf_deflection,
 * static_max_deflection, dynamic_max_deflection, point_daf {x, y},
 * point_fdaf {x, y}) and "max" {daf_deflection, speed}. */
void bd_json_deck_sweep(bd_jdoc *d, const bd_model *md, const bd_simulate_deck_result *r,
                        const bd_warnings *ws);

/* `simulate` on a deck with width with interaction (simulate.h,
 * bd_simulate_deck_vbi): the head of bd_json_deck_sweep_head with
 * analysis.road_profiles, "results"[] (speed, dt, daf_deflection and
 * daf_moment (means over the profiles), max_daf_deflection, max_daf_moment,
 * fdaf_*, static_max_*, dynamic_max_* of profile 0 for deflection and
 * moment, point_daf / point_fdaf {x, y} (deflection), point_daf_moment /
 * point_fdaf_moment {x, y}, contact_losses, stopped) and "max"
 * {daf_moment, speed}. */
void bd_json_deck_vbi_sweep(bd_jdoc *d, const bd_model *md, const bd_simulate_deck_vbi_result *r,
                            const bd_warnings *ws);

/* The head of every deck simulate result (moving forces and interaction):
 * "program", "deck", "analysis" {solver, daf_definition, vehicle_y [m],
 * track_width [m] (vehicle 0's), response_points} and the deck's "modes";
 * returns the analysis object for more keys. */
bd_jnode *bd_json_deck_sweep_head(bd_jdoc *d, const bd_model *md, const char *solver,
                                  const char *daf_definition, size_t n_points,
                                  const bd_deck_modes *m);

/* The design result: "rules" {dir, files[], axle_vehicle}, "seed",
 * "display_units", "assumptions", "frequency", "method1959", "members",
 * "humar_kashif", "simulation", "codes", "resonance".  axle_name: the
 * library axle's name ("" or NULL: none). */
void bd_json_design(bd_jdoc *d, const bd_model *md, const bd_rules *rules, const char *rules_dir,
                    const char *axle_name, const bd_design_result *r);

#ifdef __cplusplus
}
#endif

#endif
