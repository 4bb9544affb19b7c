/* model.c - defaults of every optional field of a bd_model.
 *
 * The values are those documented for the input file (README.md, schema):
 * the solver defaults repeat bd_modes_params_default, bd_mf_params_default
 * and bd_response_params_default (modes.h, moving_force.h, response.h) so that
 * an input file that leaves a key out gets exactly the solver's default.
 */
#include "bridgedyn/model.h"

#include <string.h>

#include "bridgedyn/modes.h"

void bd_model_default(bd_model *m) {
  if (!m) return;
  memset(m, 0, sizeof *m);
  m->project.us_units = 0;
  /* Damping: the lower end of the usual 0.02-0.03 of DOMAIN.md section 5
   * (lower damping gives the larger, i.e. safer, dynamic response). */
  m->bridge.damping_ratio = 0.02;
  m->lanes.n_lanes = 1;
  m->lanes.lane_width = 3.6576; /* 12 ft traffic lane of AASHO (CODES.md) [m] */
  m->analysis.n_modes = 10;
  m->analysis.elements_per_span = 40;
  m->analysis.modes_method = BD_MODES_AUTO;
  m->analysis.dt = 0.0; /* 0: the step rule below */
  m->analysis.steps_per_crossing = 1000;
  m->analysis.mode_fraction = 0.05;
  m->analysis.free_vibration_time = 0.0;
  m->analysis.sections_per_span = 40;
  m->analysis.n_output_sections = 0;
}
