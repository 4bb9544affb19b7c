/* model.c - defaults of every optional field of a bd_model, and the two
 * questions the CLI asks of a model (moving force or interaction; the road).
 *
 * The values are those documented for the input file (README.md, schema):
 * the solver defaults repeat bd_modes_params_default, bd_mf_params_default,
 * bd_response_params_default, bd_vbi_params_default and
 * bd_road_params_default (modes.h, moving_force.h, response.h, vbi.h,
 * road.h) so that an input file that leaves a key out gets exactly the
 * solver's default.
 */
#include "bridgedyn/model.h"

#include <string.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/modes.h"

/* The defaults of one vehicle entry (bd_vbi_vehicle_default, vbi.h). */
static void vehicle_entry_default(bd_vehicle_entry *e) {
  memset(e, 0, sizeof *e);
  e->model = BD_VMODEL_FORCES;
  e->vehicle = bd_vehicle_empty();
  e->lane = 0;
  e->direction = +1;
  e->initial_bounce = 0.0;
  e->brake_ratio = 0.6;     /* seed 003 Fig. 5: final braking force 0.6 W */
  e->brake_rise_time = 0.5; /* [s] vbi.h default */
}

void bd_model_default(bd_model *m) {
  if (!m) return;
  memset(m, 0, sizeof *m);
  m->project.us_units = 0;
  /* Damping: the lower end of the usual 0.02-0.03 of DOMAIN.md section 5
   * (lower damping gives the larger, i.e. safer, dynamic response). */
  m->bridge.damping_ratio = 0.02;
  m->lanes.n_lanes = 1;
  m->lanes.lane_width = 3.6576; /* 12 ft traffic lane of AASHO (CODES.md) [m] */
  m->n_vehicles = 0; /* the input must give one */
  for (size_t k = 0; k < BD_MAX_VEHICLES; ++k) vehicle_entry_default(&m->vehicles[k]);
  m->road.given = 0;
  m->road.params = bd_road_params_default();
  m->road.n_profiles = 1; /* 10 when a random class is given (input.c) */
  m->analysis.n_modes = 10;
  m->analysis.elements_per_span = 40;
  m->analysis.modes_method = BD_MODES_AUTO;
  m->analysis.dt = 0.0; /* 0: the step rule below */
  m->analysis.steps_per_crossing = 1000;
  m->analysis.mode_fraction = 0.05;
  m->analysis.free_vibration_time = 0.0;
  m->analysis.sections_per_span = 40;
  m->analysis.n_output_sections = 0;
  m->analysis.vehicle_mode_fraction = 0.05; /* as bd_vbi_params_default */
  m->analysis.convergence_check = 1;
  m->analysis.characteristic_k = 2.0; /* mean + 2 sigma, DOMAIN.md */
  m->analysis.confidence = 0.95;
}

/* A road that changes nothing under the wheels: no random profile, no
 * measured profile, no feature (the extent and filter do not matter). */
static int road_is_smooth(const bd_road_spec *r) {
  if (!r->given) return 1;
  return r->params.iso_class == '\0' && !(r->params.gd_n0 > 0.0) && r->n_features == 0 &&
         r->n_measured == 0;
}

int bd_model_is_moving_force(const bd_model *m) {
  if (!m || m->n_vehicles != 1) return 0;
  const bd_vehicle_entry *e = &m->vehicles[0];
  return e->model == BD_VMODEL_FORCES && !e->braking && road_is_smooth(&m->road);
}

bd_road_params bd_model_road_params(const bd_model *m) {
  if (!m) return bd_road_params_default();
  bd_road_params p = m->road.params;
  p.bridge_length = bd_bridge_length(&m->bridge);
  p.features = m->road.n_features ? m->road.feature : NULL;
  p.n_features = m->road.n_features;
  p.measured_x = m->road.n_measured ? m->road.measured_x : NULL;
  p.measured_r = m->road.n_measured ? m->road.measured_r : NULL;
  p.n_measured = m->road.n_measured;
  return p;
}
