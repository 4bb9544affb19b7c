/* input_internal.h - private to the input parser (src/io/input*.c, and
 * vehicle_io.c for the vehicle files and the general layout): the parse
 * context, JSON paths, the typed getters and the key tables that the parts of
 * the parser share.  Not installed; the public API is bridgedyn/input.h.
 *
 * Parts (one concern each): input_keys.c (the key tables), input_json.c
 * (context, paths, errors, key checks), input_quantity.c (quantities, ranges,
 * counts, text, choices), input_bridge.c (sections, bridge), input_vehicle.c
 * (one parse function per vehicle model), input_traffic.c (the vehicle list,
 * traffic checks, speeds), input_road.c, input_design.c, input.c (project,
 * lanes, analysis, the document and the entry points). */
#ifndef BRIDGEDYN_INPUT_INTERNAL_H
#define BRIDGEDYN_INPUT_INTERNAL_H

#include <stddef.h>

#include <cjson/cJSON.h>

#include "bridgedyn/constants.h"
#include "bridgedyn/error.h"
#include "bridgedyn/input.h"
#include "bridgedyn/model.h"
#include "bridgedyn/units.h"


/* Parse context (one per parse, on the stack of parse_buffer). */
typedef struct {
  const bd_units *units;
  bd_error *err;
  const char *rules_dir; /* vehicle library root (rules/) */
  const char *base_dir;  /* directory of the input file, for "measured" */
  int vehicle_list;      /* 1: "vehicles" was given (paths $.vehicles[i]) */
  int refuse_forces_on_road; /* bd_input_options */
} bd_in;

typedef char bd_path[BD_ERROR_WHERE_MAX];

/* What a quantity must satisfy (bd_in_range_*); the message names it. */
typedef struct {
  double lo, hi;   /* bounds in SI */
  int lo_open;     /* 1: > lo, 0: >= lo */
  int hi_open;     /* 1: < hi, 0: <= hi */
} bd_range;

/* Key tables (input_keys.c): the one place that says which keys each object
 * accepts (NULL-ended; bd_input_keys lists them for the schema test). */
extern const char *const bd_in_keys_root[];
extern const char *const bd_in_keys_project[];
extern const char *const bd_in_keys_bridge[];
extern const char *const bd_in_keys_plate[];
extern const char *const bd_in_keys_section_direct[];
extern const char *const bd_in_keys_section_slab[];
extern const char *const bd_in_keys_section_composite[];
extern const char *const bd_in_keys_section_properties[];
extern const char *const bd_in_keys_lanes[];
extern const char *const bd_in_keys_vehicle_forces[];
extern const char *const bd_in_keys_vehicle_sprung_mass[];
extern const char *const bd_in_keys_vehicle_quarter_car[];
extern const char *const bd_in_keys_vehicle_two_axle[];
extern const char *const bd_in_keys_vehicle_library[];
extern const char *const bd_in_keys_vehicle_general[];
extern const char *const bd_in_keys_braking[];
extern const char *const bd_in_keys_axle[];
extern const char *const bd_in_keys_sweep[];
extern const char *const bd_in_keys_analysis[];
extern const char *const bd_in_keys_road[];
extern const char *const bd_in_keys_feature_bump[];
extern const char *const bd_in_keys_feature_ramp[];
extern const char *const bd_in_keys_feature_plank[];
extern const char *const bd_in_keys_feature_gap[];
extern const char *const bd_in_keys_design[];
extern const char *const bd_in_design_loading_names[];
extern const char *const bd_in_design_traffic_names[];
extern const char *const bd_in_keys_design_effects[];
extern const char *const bd_in_keys_design_probabilities[];
extern const char *const bd_in_keys_design_feature[];

/* Paths, errors, key checks (input_json.c). */
void bd_in_path_key(bd_path out, const char *path, const char *key);
void bd_in_path_index(bd_path out, const char *path, size_t i);
bd_status bd_in_error(bd_in *in, const char *where, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
bd_status bd_in_type_error(bd_in *in, const char *where, const char *expected, const cJSON *got);
void bd_in_name_list(const char *const *names, char *buf, size_t size);
/* "did you mean 'x'?" or "expected one of a, b, c". */
void bd_in_suggestion(const char *word, const char *const *names, char *buf, size_t size);
/* Every member of obj is a known key, none repeated. */
bd_status bd_in_check_keys(bd_in *in, const cJSON *obj, const char *path, const char *const *keys);
const cJSON *bd_in_member(const cJSON *obj, const char *key);
bd_status bd_in_missing(bd_in *in, const char *path, const char *key, const char *expected);
bd_status bd_in_expect_object(bd_in *in, const cJSON *j, const char *path, const char *const *keys);
/* Every key and string of the document is valid UTF-8 (the text reaches the
 * JSON results and the PDF; cJSON copies raw bytes as they are). */
bd_status bd_in_check_utf8(bd_in *in, const cJSON *j, const char *path);

/* Quantities, ranges, counts, text and choices (input_quantity.c). */
extern const bd_range bd_in_range_positive;
extern const bd_range bd_in_range_nonneg;
extern const bd_range bd_in_range_damping;
extern const bd_range bd_in_range_fraction;
extern const bd_range bd_in_range_any;
/* A quantity in SI from a JSON number (SI) or a "value unit" string. */
bd_status bd_in_quantity(bd_in *in, const cJSON *j, const char *path, const char *si, bd_range r,
                         double *out);
/* Optional member quantity: absent leaves *out (the default). */
bd_status bd_in_opt_quantity(bd_in *in, const cJSON *obj, const char *path, const char *key,
                             const char *si, bd_range r, double *out);
bd_status bd_in_req_quantity(bd_in *in, const cJSON *obj, const char *path, const char *key,
                             const char *si, bd_range r, double *out);
/* Optional integer member in [lo, hi]. */
bd_status bd_in_opt_count(bd_in *in, const cJSON *obj, const char *path, const char *key, size_t lo,
                          size_t hi, size_t *out);
bd_status bd_in_req_count(bd_in *in, const cJSON *obj, const char *path, const char *key, size_t lo,
                          size_t hi, size_t *out);
/* Optional text member copied into buf (refused when it does not fit). */
bd_status bd_in_opt_text(bd_in *in, const cJSON *obj, const char *path, const char *key, char *buf,
                         size_t size);
/* The index of a JSON string j in names. */
bd_status bd_in_choice(bd_in *in, const cJSON *j, const char *path, const char *const *names,
                       int *out);
bd_status bd_in_opt_choice(bd_in *in, const cJSON *obj, const char *path, const char *key,
                           const char *const *names, int *out);
/* An array member of n in [lo, hi] elements. */
bd_status bd_in_array_of(bd_in *in, const cJSON *j, const char *path, const char *what, size_t lo,
                         size_t hi, size_t *n);
bd_status bd_in_opt_bool(bd_in *in, const cJSON *obj, const char *path, const char *key, int *out);

/* The bridge (input_bridge.c). */
bd_status bd_in_parse_bridge(bd_in *in, const cJSON *j, bd_model *m);

/* Vehicles (input_vehicle.c). */
/* A library id is a file name: letters, digits, '-', '_', '.', not leading '.'
 * (no path separators, so it cannot leave the library directory). */
int bd_in_library_id_ok(const char *id);
bd_status bd_in_parse_vehicle(bd_in *in, const cJSON *j, const char *path, size_t index,
                              bd_model *m);

/* The vehicles and speeds of the document (input_traffic.c). */
/* "vehicle": {...} or "vehicles": [{...}, ...], not both. */
bd_status bd_in_parse_traffic(bd_in *in, const cJSON *root, bd_model *m);
bd_status bd_in_check_traffic(bd_in *in, const bd_model *m);
void bd_in_sort_ascending(double *v, size_t n);
bd_status bd_in_parse_speeds(bd_in *in, const cJSON *j, bd_speeds *s);

/* The road (input_road.c). */
bd_status bd_in_parse_road(bd_in *in, const cJSON *j, bd_model *m);

/* Design options (input_design.c). */
bd_status bd_in_parse_design(bd_in *in, const cJSON *j, bd_model *m);

#endif
