/* input_keys.c - the key tables of the input file: the one place that says
 * which keys each object accepts (the schema schema/bridgedyn.schema.json
 * lists the same keys; tests/test_input.c keeps them in step through
 * bd_input_keys and bd_input_key_object). */
#include <string.h>

#include "input_internal.h"
#include "vehicle_io_impl.h"

#define BD_NOTE_KEYS "description", "comment"
const char *const bd_in_keys_root[] = {"$schema", "project", "bridge", "lanes",
                                        "vehicle", "vehicles", "speeds", "analysis",
                                        "road", "design", BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_project[] = {"name", "bridge_id", "designer", "checker",
                                           "date", "units", "page", BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_bridge[] = {"spans", "supports", "section", "damping_ratio",
                                          "type", "width", "poisson_ratio", "plate",
                                          BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_plate[] = {"Dx", "Dy", "D1", "Dxy", "mass_per_area", BD_NOTE_KEYS,
                                         NULL};
/* Every section form may give the torsion of a beam_torsion deck (section.h). */
#define BD_TORSION_KEYS "GJ", "polar_inertia", "radius_of_gyration"
const char *const bd_in_keys_section_direct[] = {
    "type", "EI", "mass_per_length", "superimposed_dead_load", BD_TORSION_KEYS, BD_NOTE_KEYS, NULL};
/* Concrete E may be given by its strength instead ("concrete_strength" with
 * "E_rule": "en1992-1-1" (default) or "aci318"). */
#define BD_CONCRETE_KEYS "concrete_strength", "E_rule"
const char *const bd_in_keys_section_slab[] = {"type", "width", "depth", "E", "density",
                                                "superimposed_dead_load", BD_CONCRETE_KEYS,
                                                BD_TORSION_KEYS, BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_section_composite[] = {
    "type", "deck_width", "slab_thickness", "E_concrete", "concrete_density", "E_steel",
    "steel_density", "n_girders", "girder_area", "girder_I", "girder_depth", "haunch",
    "superimposed_dead_load", BD_CONCRETE_KEYS, BD_TORSION_KEYS, BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_section_properties[] = {"type", "E", "I", "area", "density",
                                                      "superimposed_dead_load", BD_CONCRETE_KEYS,
                                                      BD_TORSION_KEYS, BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_lanes[] = {"count", "width", "positions", BD_NOTE_KEYS, NULL};
/* Every vehicle model accepts the common keys (parse_vehicle_common). */
#define BD_VEHICLE_KEYS                                                                    \
  "model", "name", "lane", "start", "headway", "speed", "direction", "initial_bounce",     \
      "braking", "lateral_offset", "track_width", BD_NOTE_KEYS
const char *const bd_in_keys_vehicle_forces[] = {BD_VEHICLE_KEYS, "axles", NULL};
/* and every model with a body the roll inertia (parse_roll) */
const char *const bd_in_keys_vehicle_sprung_mass[] = {BD_VEHICLE_KEYS, "mass", "frequency",
                                                       "damping_ratio", "roll_inertia", NULL};
const char *const bd_in_keys_vehicle_quarter_car[] = {
    BD_VEHICLE_KEYS,      "sprung_mass",    "unsprung_mass", "suspension_stiffness",
    "suspension_damping", "tyre_stiffness", "tyre_damping",  "roll_inertia", NULL};
const char *const bd_in_keys_vehicle_two_axle[] = {
    BD_VEHICLE_KEYS, "mass", "frequency", "damping_ratio", "axle_spacing", "a1", "pitch_index",
    "roll_inertia", NULL};
const char *const bd_in_keys_vehicle_library[] = {BD_VEHICLE_KEYS, "id", "roll_inertia", NULL};
const char *const bd_in_keys_vehicle_general[] = {BD_VEHICLE_KEYS, "bodies", "axles", "joints",
                                                   "roll_inertia", NULL};
const char *const bd_in_keys_braking[] = {"start", "ratio", "rise_time", BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_axle[] = {"load", "offset", BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_sweep[] = {"from", "to", "step", BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_analysis[] = {
    "modes", "elements_per_span", "method", "dt", "steps_per_crossing", "mode_fraction",
    "free_vibration_time", "sections_per_span", "output_sections", "response_lines",
    "vehicle_mode_fraction", "convergence_check", "characteristic_k", "confidence", "integrator", BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_road[] = {
    "class",    "gd_n0", "waviness", "n_min", "n_max", "harmonics", "profiles",
    "seed",     "tyre_patch", "approach", "exit", "dx", "features", "measured",
    BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_feature_bump[] = {"type", "position", "height", "length",
                                                BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_feature_ramp[] = {"type", "height", "position", BD_NOTE_KEYS,
                                                NULL};
const char *const bd_in_keys_feature_plank[] = {"type", "position", "wheel_radius",
                                                 BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_feature_gap[] = {"type", "position", "depth", "width",
                                               BD_NOTE_KEYS, NULL};

const char *const bd_in_keys_design[] = {
    "speeds", "n_axles", "effects", "p_full", "r", "absorption", "probabilities",
    "features", "material", "pedestrians", "peak_acceleration", "joint_distance",
    "axle_vehicle", "vehicle_frequency", "wheel_radius", "loading", "traffic_model", BD_NOTE_KEYS,
    NULL};
/* Design live loads of r(L) and p_full(L): provision method-1959.loading[-NAME]. */
const char *const bd_in_design_loading_names[] = {"h20-s16", "hl93", NULL};
/* Traffic models of p_full(L) (bd_method1959_traffic_model, same order). */
const char *const bd_in_design_traffic_names[] = {"positions", "binomial", NULL};
/* E1..E4 in the order of bd_method1959_effect. */
const char *const bd_in_keys_design_effects[] = {"E1", "E2", "E3", "E4", BD_NOTE_KEYS, NULL};
/* The order of bd_design_spec.probability[] (design.h, bd_design_probability_name). */
const char *const bd_in_keys_design_probabilities[] = {
    "p_free_in_phase", "p_oscillating", "p_oscillating_in_phase", "p_obstruction_both_lanes",
    "p_obstruction_middle_fifth", "acceptance_threshold", "pulsating_fraction",
    "p_combination_in_phase", BD_NOTE_KEYS, NULL};
const char *const bd_in_keys_design_feature[] = {"name", "spacing", BD_NOTE_KEYS, NULL};

static const struct {
  const char *object;
  const char *const *keys;
} key_tables[] = {
    {"$", bd_in_keys_root},
    {"$.project", bd_in_keys_project},
    {"$.bridge", bd_in_keys_bridge},
    {"section.direct", bd_in_keys_section_direct},
    {"section.slab", bd_in_keys_section_slab},
    {"section.composite", bd_in_keys_section_composite},
    {"section.properties", bd_in_keys_section_properties},
    {"$.lanes", bd_in_keys_lanes},
    {"vehicle.forces", bd_in_keys_vehicle_forces},
    {"vehicle.sprung_mass", bd_in_keys_vehicle_sprung_mass},
    {"vehicle.quarter_car", bd_in_keys_vehicle_quarter_car},
    {"vehicle.two_axle", bd_in_keys_vehicle_two_axle},
    {"vehicle.library", bd_in_keys_vehicle_library},
    {"vehicle.general", bd_in_keys_vehicle_general},
    {"vehicle.braking", bd_in_keys_braking},
    {"$.vehicle.axles[]", bd_in_keys_axle},
    {"vehicle.general.bodies[]", bd_vio_keys_body},
    {"vehicle.general.axles[]", bd_vio_keys_axle},
    {"vehicle.general.axles[].suspension", bd_vio_keys_suspension},
    {"vehicle.general.axles[].tyre", bd_vio_keys_tyre},
    {"vehicle.general.joints[]", bd_vio_keys_joint},
    {"$.speeds (sweep)", bd_in_keys_sweep},
    {"$.analysis", bd_in_keys_analysis},
    {"$.road", bd_in_keys_road},
    {"road.feature.bump", bd_in_keys_feature_bump},
    {"road.feature.ramp", bd_in_keys_feature_ramp},
    {"road.feature.plank", bd_in_keys_feature_plank},
    {"road.feature.gap", bd_in_keys_feature_gap},
    {"$.design", bd_in_keys_design},
    {"$.design.effects", bd_in_keys_design_effects},
    {"$.design.probabilities", bd_in_keys_design_probabilities},
    {"$.design.features[]", bd_in_keys_design_feature},
};
#define BD_N_KEY_TABLES (sizeof key_tables / sizeof key_tables[0])

const char *const *bd_input_keys(const char *object) {
  if (!object) return NULL;
  for (size_t i = 0; i < BD_N_KEY_TABLES; ++i) {
    if (strcmp(key_tables[i].object, object) == 0) return key_tables[i].keys;
  }
  return NULL;
}

const char *bd_input_key_object(size_t i) {
  return i < BD_N_KEY_TABLES ? key_tables[i].object : NULL;
}
