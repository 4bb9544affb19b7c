/* input.c - the JSON input file to a bd_model: the document, its small
 * top-level objects (project, lanes, analysis) and the entry points.
 *
 * Method: parse with cJSON, then walk the tree object by object.  Each
 * object's accepted keys are in ONE table (input_keys.c; the schema
 * schema/bridgedyn.schema.json lists the same keys and a test keeps them in
 * step); an unknown key is an error with a did-you-mean suggestion from the
 * Levenshtein distance to the known keys.  Dimensional values are JSON
 * numbers (SI) or "value unit" strings converted by units.c.  Every error
 * carries the JSON path, the value as written and the expected form.
 *
 * Parts (input_internal.h): input_json.c, input_quantity.c, input_bridge.c,
 * input_vehicle.c, input_traffic.c, input_road.c, input_design.c.
 * Extension points: a vehicle model is one entry of vehicle_models
 * (input_vehicle.c), a road feature one entry of feature_types
 * (input_road.c), a section form one entry of section_forms
 * (input_bridge.c).  The general vehicle layout (library files and "model":
 * "general") is vehicle_io.c's.
 */
#include "bridgedyn/input.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/budget.h"
#include "bridgedyn/fileio.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/result_json.h"
#include "bridgedyn/rules.h"
#include "bridgedyn/sha256.h"
#include "input_internal.h"

/* ------------------------------------------------------------------------ */
/* project, lanes                                                            */

static const char *const units_names[] = {"SI", "US", NULL};
static const char *const page_names[] = {"A4", "Letter", NULL};

static bd_status parse_project(bd_in *in, const cJSON *j, bd_project *p) {
  const char *path = "$.project";
  bd_status st = bd_in_expect_object(in, j, path, bd_in_keys_project);
  if (st == BD_OK) st = bd_in_opt_text(in, j, path, "name", p->name, sizeof p->name);
  if (st == BD_OK) st = bd_in_opt_text(in, j, path, "bridge_id", p->bridge_id, sizeof p->bridge_id);
  if (st == BD_OK) st = bd_in_opt_text(in, j, path, "designer", p->designer, sizeof p->designer);
  if (st == BD_OK) st = bd_in_opt_text(in, j, path, "checker", p->checker, sizeof p->checker);
  if (st == BD_OK) st = bd_in_opt_text(in, j, path, "date", p->date, sizeof p->date);
  if (st == BD_OK) st = bd_in_opt_choice(in, j, path, "units", units_names, &p->us_units);
  int page = -1; /* absent: the report template's default */
  if (st == BD_OK) st = bd_in_opt_choice(in, j, path, "page", page_names, &page);
  p->page = page + 1;
  return st;
}

static bd_status parse_lanes(bd_in *in, const cJSON *j, bd_lanes *l) {
  const char *path = "$.lanes";
  bd_status st = bd_in_expect_object(in, j, path, bd_in_keys_lanes);
  l->given = 1;
  /* 8 lanes: a generous bound for one beam-model deck; guards typos like 40. */
  if (st == BD_OK) st = bd_in_opt_count(in, j, path, "count", 1, BD_MAX_LANES, &l->n_lanes);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "width", "m", bd_in_range_positive, &l->lane_width);
  const cJSON *pj = bd_in_member(j, "positions");
  if (st == BD_OK && pj) {
    bd_path pp;
    bd_in_path_key(pp, path, "positions");
    size_t n = 0;
    st =
        bd_in_array_of(in, pj, pp, "an array of lane centre positions", l->n_lanes, l->n_lanes, &n);
    for (size_t i = 0; st == BD_OK && i < n; i++) {
      bd_path p;
      bd_in_path_index(p, pp, i);
      st = bd_in_quantity(in, cJSON_GetArrayItem(pj, (int)i), p, "m", bd_in_range_any,
                          &l->position[i]);
    }
    l->n_positions = n;
  }
  return st;
}

/* ------------------------------------------------------------------------ */
/* analysis                                                                  */
/* in bd_vbi_integrator order (vbi.h) */
static const char *const integrator_names[] = {"exact", "newmark", NULL};

/* An optional array of lengths analysis.KEY (1..hi or 0..hi items), each in
 * r, into out[]; *n = their number (left as it was when the key is absent). */
static bd_status parse_lengths(bd_in *in, const cJSON *analysis, const char *key,
                               const char *what, size_t lo, size_t hi, bd_range r, double *out,
                               size_t *n) {
  const cJSON *j = bd_in_member(analysis, key);
  if (!j) return BD_OK;
  bd_path path;
  bd_in_path_key(path, "$.analysis", key);
  size_t count = 0;
  bd_status st = bd_in_array_of(in, j, path, what, lo, hi, &count);
  for (size_t i = 0; st == BD_OK && i < count; ++i) {
    bd_path p;
    bd_in_path_index(p, path, i);
    st = bd_in_quantity(in, cJSON_GetArrayItem(j, (int)i), p, "m", r, &out[i]);
  }
  *n = count;
  return st;
}

static bd_status parse_output_sections(bd_in *in, const cJSON *analysis, bd_model *m) {
  bd_range r = {0.0, bd_bridge_length(&m->bridge), 0, 0};
  return parse_lengths(in, analysis, "output_sections", "an array of positions along the bridge",
                       0, BD_MAX_OUTPUT_SECTIONS, r, m->analysis.output_section,
                       &m->analysis.n_output_sections);
}

static int descending(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x < y) - (x > y);
}

/* analysis.response_lines: the transverse positions of the response points
 * on a deck with width (a beam has one line, its axis: refused there). */
static bd_status parse_response_lines(bd_in *in, const cJSON *analysis, bd_model *m) {
  if (!bd_in_member(analysis, "response_lines")) return BD_OK;
  if (m->bridge.type == BD_DECK_BEAM)
    return bd_in_error(in, "$.analysis.response_lines",
                       "needs a deck with width ($.bridge.type \"beam_torsion\" or \"plate\"): "
                       "a beam responds on its axis only");
  double h = 0.5 * m->bridge.width;
  bd_range r = {-h, h, 0, 0};
  size_t n = 0;
  bd_status st = parse_lengths(in, analysis, "response_lines",
                               "an array of transverse positions y across the deck", 1,
                               BD_MAX_RESPONSE_LINES, r, m->analysis.response_line, &n);
  m->analysis.n_response_lines = n;
  /* left (+b/2) first, the order of the default lines, on which the tie rule
     of the governing point rests (bd_deck_resp_governing) */
  if (st == BD_OK) qsort(m->analysis.response_line, n, sizeof(double), descending);
  return st;
}

static bd_status parse_analysis(bd_in *in, const cJSON *j, bd_model *m) {
  const char *path = "$.analysis";
  bd_analysis *a = &m->analysis;
  bd_status st = bd_in_expect_object(in, j, path, bd_in_keys_analysis);
  if (st == BD_OK) st = bd_in_opt_count(in, j, path, "modes", 1, BD_MAX_MODES, &a->n_modes);
  /* mesh and grid bounds: enough for any span, small enough to catch typos */
  if (st == BD_OK)
    st = bd_in_opt_count(in, j, path, "elements_per_span", 1, 1000, &a->elements_per_span);
  int method = a->modes_method;
  if (st == BD_OK)
    st = bd_in_opt_choice(in, j, path, "method", bd_json_modes_method_names, &method);
  a->modes_method = method; /* the names are in bd_modes_method order */
  if (st == BD_OK) st = bd_in_opt_quantity(in, j, path, "dt", "s", bd_in_range_nonneg, &a->dt);
  if (st == BD_OK)
    st = bd_in_opt_count(in, j, path, "steps_per_crossing", 10, 1000000, &a->steps_per_crossing);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "mode_fraction", "1", bd_in_range_fraction,
                            &a->mode_fraction);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "free_vibration_time", "s", bd_in_range_nonneg,
                            &a->free_vibration_time);
  if (st == BD_OK)
    st = bd_in_opt_count(in, j, path, "sections_per_span", 2, 1000, &a->sections_per_span);
  if (st == BD_OK) st = parse_output_sections(in, j, m);
  if (st == BD_OK) st = parse_response_lines(in, j, m);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "vehicle_mode_fraction", "1", bd_in_range_fraction,
                            &a->vehicle_mode_fraction);
  if (st == BD_OK) st = bd_in_opt_bool(in, j, path, "convergence_check", &a->convergence_check);
  if (st == BD_OK)
    st = bd_in_opt_choice(in, j, path, "integrator", integrator_names, &a->integrator);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "characteristic_k", "1", bd_in_range_nonneg,
                            &a->characteristic_k);
  static const bd_range range_confidence = {0.0, 1.0, 1, 1};
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "confidence", "1", range_confidence, &a->confidence);
  return st;
}

/* ------------------------------------------------------------------------ */
/* the document                                                              */

/* A constant axle force cannot feel the road: a "forces" vehicle on a road
 * surface (random profile, measured profile or features) would run as if the
 * road were smooth, so the combination is refused, naming both keys. */
static bd_status check_forces_on_road(bd_in *in, const bd_model *m) {
  const bd_road_spec *r = &m->road;
  const char *surface = r->params.iso_class ? "class"
                        : r->params.gd_n0 > 0.0 ? "gd_n0"
                        : r->n_measured ? "measured"
                        : r->n_features ? "features"
                                        : NULL;
  if (!r->given || !surface) return BD_OK;
  for (size_t i = 0; i < m->n_vehicles; i++) {
    if (m->vehicles[i].model != BD_VMODEL_FORCES) continue;
    bd_path p;
    if (!in->vehicle_list) snprintf(p, sizeof p, "$.vehicle.model");
    else snprintf(p, sizeof p, "$.vehicles[%zu].model", i);
    return bd_in_error(in, p,
                       "a \"forces\" vehicle (constant axle loads) cannot feel the road surface of "
                       "$.road.%s; give a vehicle with suspension (sprung_mass, quarter_car, "
                       "two_axle, library, general) or remove the road surface",
                       surface);
  }
  return BD_OK;
}

static bd_status parse_root(bd_in *in, const cJSON *root, bd_model *m) {
  if (!cJSON_IsObject(root)) return bd_in_type_error(in, "$", "an object at the top level", root);
  bd_status st = bd_in_check_keys(in, root, "$", bd_in_keys_root);
  if (st != BD_OK) return st;
  const cJSON *j = bd_in_member(root, "$schema");
  if (j && !cJSON_IsString(j)) return bd_in_type_error(in, "$.$schema", "a string", j);
  if ((j = bd_in_member(root, "project"))) st = parse_project(in, j, &m->project);
  if (st != BD_OK) return st;
  if (!(j = bd_in_member(root, "bridge"))) return bd_in_missing(in, "$", "bridge", "an object");
  if ((st = bd_in_parse_bridge(in, j, m)) != BD_OK) return st;
  if ((j = bd_in_member(root, "lanes")) && (st = parse_lanes(in, j, &m->lanes)) != BD_OK) return st;
  if ((st = bd_in_parse_traffic(in, root, m)) != BD_OK) return st;
  if (!(j = bd_in_member(root, "speeds"))) {
    return bd_in_missing(in, "$", "speeds", "a list of speeds or {\"from\", \"to\", \"step\"}");
  }
  if ((st = bd_in_parse_speeds(in, j, &m->speeds)) != BD_OK) return st;
  if ((j = bd_in_member(root, "analysis")) && (st = parse_analysis(in, j, m)) != BD_OK) return st;
  if ((j = bd_in_member(root, "road")) && (st = bd_in_parse_road(in, j, m)) != BD_OK) return st;
  if ((j = bd_in_member(root, "design")) && (st = bd_in_parse_design(in, j, m)) != BD_OK) return st;
  if (in->refuse_forces_on_road && (st = check_forces_on_road(in, m)) != BD_OK) return st;
  return bd_in_check_traffic(in, m);
}

/* Line and column (1-based, columns in bytes) of pos in text. */
static void line_col(const char *text, const char *pos, size_t *line, size_t *col) {
  *line = 1;
  *col = 1;
  for (const char *p = text; p < pos && *p; ++p) {
    if (*p == '\n') ++*line, *col = 1;
    else ++*col;
  }
}

static bd_status syntax_error(bd_in *in, const char *text, const char *pos) {
  size_t line = 1, col = 1;
  if (!pos) pos = text;
  line_col(text, pos, &line, &col);
  char where[64], near[32];
  snprintf(where, sizeof where, "line %zu, column %zu", line, col);
  size_t n = 0;
  while (pos[n] && pos[n] != '\n' && pos[n] != '\r' && n + 1 < sizeof near) ++n;
  memcpy(near, pos, n);
  near[n] = '\0';
  if (n == 0) return bd_in_error(in, where, "JSON syntax error at the end of the text");
  return bd_in_error(in, where, "JSON syntax error near '%s'", near);
}

/* The directory part of name ("." when none) into dir[size]. */
static void dir_of(const char *name, char *dir, size_t size) {
  const char *slash = name ? strrchr(name, '/') : NULL;
  if (!slash) snprintf(dir, size, ".");
  else if (slash == name) snprintf(dir, size, "/");
  else snprintf(dir, size, "%.*s", (int)(slash - name), name);
}

/* Parse n bytes of text (NUL-terminated at text[n]) for the entry point
 * `entry` (bd_input_parse or bd_input_load: named in the errors it sets). */
static bd_status parse_buffer(const char *entry, const char *text, size_t n, const char *name,
                              const bd_input_options *opt, bd_model *out, bd_error *err) {
  bd_model_default(out);
  bd_sha256_hex(text, n, out->sha256);
  /* the model keeps the name (model.h source_file) and reads "measured" next to it */
  if (name && strlen(name) >= sizeof out->source_file)
    return bd_error_set(err, BD_ERR_IO, entry,
                        "the input file name is %zu characters long (at most %zu)", strlen(name),
                        sizeof out->source_file - 1);
  if (name) snprintf(out->source_file, sizeof out->source_file, "%s", name);
  const char *body = text;
  if ((unsigned char)body[0] == 0xEF && (unsigned char)body[1] == 0xBB &&
      (unsigned char)body[2] == 0xBF) {
    body += 3; /* UTF-8 byte order mark, written by some editors */
  }
  bd_error local;
  bd_error_init(&local);
  char base_dir[sizeof out->source_file]; /* a directory part of name, which fits */
  dir_of(out->source_file, base_dir, sizeof base_dir);
  bd_in in = {NULL, err ? err : &local,
              (opt && opt->rules_dir) ? opt->rules_dir : bd_rules_default_dir(), base_dir, 0,
              opt ? opt->refuse_forces_on_road : 0};
  bd_status st = BD_OK;
  if (strlen(text) != n) {
    size_t line, col;
    line_col(text, text + strlen(text), &line, &col);
    char where[64];
    snprintf(where, sizeof where, "line %zu, column %zu", line, col);
    st = bd_in_error(&in, where, "the file contains a NUL byte (not a JSON text file?)");
  }
  const char *end = NULL;
  cJSON *root = NULL;
  if (st == BD_OK) {
    /* return_parse_end, not cJSON_GetErrorPtr(): the latter is global state */
    root = cJSON_ParseWithOpts(body, &end, 1);
    if (!root) st = syntax_error(&in, text, end);
  }
  bd_units *units = NULL; /* own, when the caller gives none */
  if (st == BD_OK && !(opt && opt->units)) {
    units = bd_units_alloc(in.err);
    st = units ? BD_OK : in.err->code;
  }
  if (st == BD_OK) st = bd_in_check_utf8(&in, root, "$");
  if (st == BD_OK) {
    in.units = units ? units : opt->units;
    st = parse_root(&in, root, out);
    /* refused before anything is allocated or run (bridgedyn/budget.h) */
    if (st == BD_OK) st = bd_budget_check(out, in.err);
  }
  bd_units_free(units);
  cJSON_Delete(root);
  if (st != BD_OK) bd_error_set_file(err, name);
  return st;
}

bd_input_options bd_input_options_default(void) {
  bd_input_options o = {NULL, NULL, 0};
  return o;
}

bd_status bd_input_parse_opts(const char *text, const char *name, const bd_input_options *opt,
                              bd_model *out, bd_error *err) {
  if (!text || !out) return bd_error_set(err, BD_ERR_INTERNAL, "bd_input_parse", "NULL argument");
  return parse_buffer("bd_input_parse", text, strlen(text), name, opt, out, err);
}

bd_status bd_input_parse(const char *text, const char *name, bd_model *out, bd_error *err) {
  return bd_input_parse_opts(text, name, NULL, out, err);
}

bd_status bd_input_load(const char *path, bd_model *out, bd_error *err) {
  return bd_input_load_opts(path, NULL, out, err);
}

bd_status bd_input_load_opts(const char *path, const bd_input_options *opt, bd_model *out,
                             bd_error *err) {
  if (!path || !out) return bd_error_set(err, BD_ERR_INTERNAL, "bd_input_load", "NULL argument");
  /* bounded, non-blocking, regular files only (the CLI reads "-" itself) */
  char *buf = NULL;
  size_t n = 0;
  bd_status st = bd_file_read(path, (size_t)BD_INPUT_MAX_BYTES, "input file", BD_ERR_INPUT, &buf,
                              &n, err);
  if (st == BD_OK) st = parse_buffer("bd_input_load", buf, n, path, opt, out, err);
  free(buf);
  return st;
}
