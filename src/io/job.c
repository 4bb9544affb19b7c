/* job.c - one design job (job.h): the units system, the model, the rules
 * and the design axle loaded once, the design run, its JSON.
 *
 * Why here: the io layer is the only one that reads files; the core's
 * bd_design_run takes everything loaded (provisions, the axle vehicle) so
 * that it stays free of files.  The CLI commands and the tests call this
 * instead of repeating the set-up.  The `frequency` and `simulate` runs of
 * the same job: job_frequency.c, job_simulate.c, job_history.c.
 */
#define _POSIX_C_SOURCE 200809L
#include "bridgedyn/job.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#include "bridgedyn/input.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/result_json.h"
#include "bridgedyn/vehicle_io.h"
#include "job_internal.h"

bd_job_options bd_job_options_default(void) {
  bd_job_options o;
  memset(&o, 0, sizeof o);
  return o;
}

bd_status bd_job_open(const char *input, const bd_job_options *o, bd_job **out, bd_error *err) {
  bd_errors_returned(); /* GSL's abort off (error.h) */
  if (!input || !out) return bd_error_set(err, BD_ERR_INTERNAL, "bd_job_open", "NULL argument");
  bd_job_options def = bd_job_options_default();
  if (!o) o = &def;
  bd_job *j = calloc(1, sizeof *j);
  *out = j;
  if (!j) return bd_error_set(err, BD_ERR_NOMEM, "bd_job_open", "out of memory");
  snprintf(j->rules_dir, sizeof j->rules_dir, "%s", o->rules_dir ? o->rules_dir : bd_rules_default_dir());
  j->threads = o->threads;
  j->progress = o->progress;
  j->progress_ctx = o->progress_ctx;
  j->opt = bd_design_options_default();
  j->units = bd_units_alloc(err);
  if (!j->units) return err ? err->code : BD_ERR_IO;
  j->md = malloc(sizeof *j->md);
  if (!j->md) return bd_error_set(err, BD_ERR_NOMEM, "bd_job_open", "out of memory");
  bd_input_options io = bd_input_options_default();
  io.rules_dir = j->rules_dir;
  io.units = j->units;
  io.refuse_forces_on_road = 1; /* the job runs the model (input.h) */
  bd_status st = o->text ? bd_input_parse_opts(o->text, input, &io, j->md, err)
                         : bd_input_load_opts(input, &io, j->md, err);
  if (st == BD_OK) st = bd_rules_load_units(j->rules_dir, j->units, &j->rules, err);
  if (st != BD_OK) return st;
  size_t n = bd_rules_count(j->rules);
  j->prov = calloc(n ? n : 1, sizeof *j->prov);
  if (!j->prov) return bd_error_set(err, BD_ERR_NOMEM, "bd_job_open", "out of memory");
  for (size_t i = 0; i < n; i++) j->prov[i] = bd_rules_get(j->rules, i);
  j->opt.prov = j->prov;
  j->opt.n_prov = n;
  j->opt.threads = o->threads;
  j->opt.progress = o->progress;
  j->opt.progress_ctx = o->progress_ctx;
  return BD_OK;
}

void bd_job_free(bd_job *j) {
  if (!j) return;
  bd_job_frequency_clear(j);
  bd_job_simulate_clear(j);
  bd_design_result_free(j->res);
  bd_modes_free(j->modes);
  bd_deck_modes_free(j->deck_modes);
  free(j->prov);
  bd_rules_free(j->rules);
  free(j->md);
  bd_units_free(j->units);
  free(j);
}

const bd_model *bd_job_model(const bd_job *j) { return j ? j->md : NULL; }
const bd_rules *bd_job_rules(const bd_job *j) { return j ? j->rules : NULL; }
const char *bd_job_rules_dir(const bd_job *j) { return j ? j->rules_dir : NULL; }
const bd_design_result *bd_job_design(const bd_job *j) {
  return j && j->has_result ? j->res : NULL;
}
const bd_design_options *bd_job_design_options(const bd_job *j) { return j ? &j->opt : NULL; }
const char *bd_job_axle_name(const bd_job *j) {
  return j && j->opt.has_axle ? j->opt.axle_name : "";
}

/* The single axle of E3/E4 from the vehicle library (design.axle_vehicle). */
static bd_status load_axle(bd_job *j, bd_error *err) {
  const char *id = j->md->design.axle_vehicle[0] ? j->md->design.axle_vehicle : BD_DESIGN_AXLE_ID;
  char path[2048];
  snprintf(path, sizeof path, "%s/vehicles/%s.json", j->rules_dir, id);
  bd_status st = bd_vehicle_io_load_units(path, j->units, &j->opt.axle, j->opt.axle_name,
                                          sizeof j->opt.axle_name, err);
  if (st != BD_OK) return st;
  if (j->opt.axle.n_bodies != 1)
    return bd_error_set(err, BD_ERR_INPUT, "$.design.axle_vehicle",
                        "the design axle must be one body on one axle, \"%s\" has %zu bodies", id,
                        j->opt.axle.n_bodies);
  j->opt.has_axle = 1;
  j->axle_loaded = 1;
  return BD_OK;
}

bd_status bd_job_modes(bd_job *j, const bd_modes **out, bd_error *err) {
  *out = NULL;
  if (!j || !j->md) return bd_error_set(err, BD_ERR_INTERNAL, "bd_job_modes", "the job is not open");
  if (!j->modes) {
    bd_modes_params mp = bd_sim_modes_params(j->md);
    bd_status st = bd_modes_solve(&j->md->bridge, &mp, &j->modes, err);
    if (st != BD_OK) return st;
  }
  *out = j->modes;
  return BD_OK;
}

bd_status bd_job_deck_modes(bd_job *j, const bd_deck_modes **out, bd_error *err) {
  *out = NULL;
  if (!j || !j->md)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_job_deck_modes", "the job is not open");
  if (j->md->bridge.type == BD_DECK_BEAM)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_job_deck_modes", "the bridge is a beam");
  if (!j->deck_modes) {
    bd_modes_params mp = bd_sim_modes_params(j->md);
    bd_status st = bd_deck_modes_solve(&j->md->bridge, &mp, &j->deck_modes, err);
    if (st != BD_OK) return st;
  }
  *out = j->deck_modes;
  return BD_OK;
}

bd_status bd_job_freqcheck(const bd_job *j, double f1, bd_freqcheck *out, bd_error *err) {
  if (!j || !j->md) return bd_error_set(err, BD_ERR_INTERNAL, "bd_job_freqcheck", "the job is not open");
  return bd_design_freqcheck(&j->md->bridge, f1, j->prov, bd_rules_count(j->rules), out, err);
}

bd_status bd_job_run_design(bd_job *j, unsigned parts, bd_error *err) {
  if (!j || !j->md || !j->rules)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_job_run_design", "the job is not open");
  j->has_result = 0;
  if (!j->res) j->res = bd_design_result_alloc();
  if (!j->res) return bd_error_set(err, BD_ERR_NOMEM, "bd_job_run_design", "out of memory");
  parts = bd_design_parts_needed(parts);
  /* the design axle only for the single-axle runs */
  bd_status st = (j->axle_loaded || !(parts & BD_DESIGN_PART_METHOD)) ? BD_OK : load_axle(j, err);
  const bd_modes *m = NULL;
  if (st == BD_OK) st = bd_job_modes(j, &m, err);
  const bd_deck_modes *dm = NULL;
  if (st == BD_OK && j->md->bridge.type != BD_DECK_BEAM) st = bd_job_deck_modes(j, &dm, err);
  if (st != BD_OK) return st;
  j->opt.parts = parts;
  j->opt.modes = m;
  j->opt.deck_modes = dm;
  st = bd_design_run(j->md, &j->opt, j->res, err);
  j->has_result = st == BD_OK;
  return st;
}

bd_status bd_job_design_json(const bd_job *j, const char *command, bd_jdoc **out, bd_error *err) {
  *out = NULL;
  if (!bd_job_design(j))
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_job_design_json", "no design result yet");
  bd_jdoc *d = bd_jdoc_alloc();
  if (!d) return bd_error_set(err, BD_ERR_NOMEM, "bd_job_design_json", "out of memory");
  bd_json_program(d, j->md, command ? command : "design");
  bd_json_design(d, j->md, j->rules, j->rules_dir, bd_job_axle_name(j), j->res);
  return bd_job_doc_finish(d, out, err);
}

bd_status bd_job_doc_finish(bd_jdoc *d, bd_jdoc **out, bd_error *err) {
  bd_status st = bd_jdoc_status(d, err);
  if (st != BD_OK) {
    bd_jdoc_free(d);
    return st;
  }
  *out = d;
  return BD_OK;
}

bd_status bd_job_write_design_json(const bd_job *j, const char *command, const char *path,
                                   bd_error *err) {
  bd_jdoc *d = NULL;
  bd_status st = bd_job_design_json(j, command, &d, err);
  if (st == BD_OK) st = bd_jdoc_write_file(d, path, err);
  bd_jdoc_free(d);
  return st;
}

char *bd_job_design_json_text(const bd_job *j, const char *command, bd_error *err) {
  bd_jdoc *d = NULL;
  if (bd_job_design_json(j, command, &d, err) != BD_OK) return NULL;
  char *text = bd_jdoc_print(d, 1);
  if (!text) bd_error_set(err, BD_ERR_NOMEM, "bd_job_design_json_text", "out of memory");
  bd_jdoc_free(d);
  return text;
}
