/* vehicle_io.c - the general planar vehicle layout (vehicle.h) from JSON.
 *
 * Purpose: one reader for the library files rules/vehicles/<id>.json and for
 * the inline "model": "general" vehicle of an input file.  Method: walk the
 * cJSON tree ("bodies", "axles", "joints") with the input file's reader
 * (input_internal.h: keys, quantities in SI through units.c, their ranges,
 * the messages with JSON path, value and unit), and leave the checks across
 * members (indices, a body's supports, equilibrium of given static loads) to
 * bd_vehicle_check, which the callers run with the JSON path as its `where`.
 * Ref: [GuptaTraillNash1980] Fig. 3-4 (friction suspension, the library's
 * hs20-44-gupta1980); [GonzalezSchmidt2017] Table 4 (truck5-*).
 */
#include "bridgedyn/vehicle_io.h"

#include "bridgedyn/fileio.h"
#include "bridgedyn/limits.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input_internal.h"
#include "vehicle_io_impl.h"

#define BD_VIO_NOTES "description", "comment"

const char *const bd_vio_keys_body[] = {"name", "mass", "pitch_inertia", "x_cg", "h_cg",
                                        BD_VIO_NOTES, NULL};
const char *const bd_vio_keys_axle[] = {"name", "x", "mass", "body", "suspension", "tyre",
                                        "static_load", BD_VIO_NOTES, NULL};
const char *const bd_vio_keys_suspension[] = {"stiffness", "damping", "friction",
                                              BD_VIO_NOTES, NULL};
const char *const bd_vio_keys_tyre[] = {"stiffness", "damping", "rigid", BD_VIO_NOTES, NULL};
const char *const bd_vio_keys_joint[] = {"name", "body_a", "body_b", "x", BD_VIO_NOTES, NULL};
const char *const bd_vio_keys_library[] = {"id", "name", "source", "notes", "bodies", "axles",
                                           "joints", BD_VIO_NOTES, NULL};

/* The input file's reader (input_internal.h) reads these files too, so that
 * a key, a type or a value is refused with the same message, JSON path,
 * value and unit in a vehicle file as in an input file.  Only units and err
 * of the context are used here. */
typedef bd_in vio;

/* Quantity member in SI in range r; absent: required -> error, else *out
 * unchanged.  The ranges are bd_vehicle_check's signs, refused here with the
 * member's own path (the check repeats them for vehicles built in C). */
static bd_status vio_quantity(vio *c, const cJSON *obj, const char *path, const char *key,
                              const char *si, bd_range r, int required, double *out) {
  return required ? bd_in_req_quantity(c, obj, path, key, si, r, out)
                  : bd_in_opt_quantity(c, obj, path, key, si, r, out);
}

/* Integer member in [0, hi); absent: *out unchanged (or error if required). */
static bd_status vio_index_member(vio *c, const cJSON *obj, const char *path, const char *key,
                                  size_t hi, int required, size_t *out) {
  const cJSON *j = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (!j) {
    if (!required) return BD_OK;
    return bd_error_set(c->err, BD_ERR_INPUT, path,
                        "missing required key '%s' (a 0-based body index)", key);
  }
  bd_path p;
  bd_in_path_key(p, path, key);
  double v = cJSON_IsNumber(j) ? j->valuedouble : -1.0;
  if (!cJSON_IsNumber(j) || v != floor(v) || v < 0.0 || v >= (double)hi)
    return bd_error_set(c->err, BD_ERR_INPUT, p,
                        "must be a body index, an integer in [0, %zu), got %s%.17g", hi,
                        cJSON_IsNumber(j) ? "" : "a non-number ", cJSON_IsNumber(j) ? v : 0.0);
  *out = (size_t)v;
  return BD_OK;
}

static bd_status vio_text(vio *c, const cJSON *obj, const char *path, const char *key) {
  const cJSON *j = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (!j || cJSON_IsString(j)) return BD_OK;
  bd_path p;
  bd_in_path_key(p, path, key);
  return bd_error_set(c->err, BD_ERR_INPUT, p, "expected a string");
}

/* An array member of lo..hi elements. */
static bd_status vio_array(vio *c, const cJSON *obj, const char *path, const char *key,
                           size_t lo, size_t hi, const cJSON **arr, size_t *n) {
  const cJSON *j = cJSON_GetObjectItemCaseSensitive(obj, key);
  *arr = j;
  *n = 0;
  if (!j) {
    if (lo == 0) return BD_OK;
    return bd_error_set(c->err, BD_ERR_INPUT, path,
                        "missing required key '%s' (an array of %zu to %zu objects)", key, lo,
                        hi);
  }
  bd_path p;
  bd_in_path_key(p, path, key);
  size_t count = cJSON_IsArray(j) ? (size_t)cJSON_GetArraySize(j) : 0;
  if (!cJSON_IsArray(j) || count < lo || count > hi)
    return bd_error_set(c->err, BD_ERR_INPUT, p,
                        "expected an array of %zu to %zu objects, got %s%zu", lo, hi,
                        cJSON_IsArray(j) ? "" : "a non-array, ", count);
  *n = count;
  return BD_OK;
}

static bd_status parse_body(vio *c, const cJSON *j, const char *path, bd_vehicle_body *b) {
  bd_status st = bd_in_expect_object(c, j, path, bd_vio_keys_body);
  if (st == BD_OK) st = vio_text(c, j, path, "name");
  if (st == BD_OK) st = vio_quantity(c, j, path, "mass", "kg", bd_in_range_nonneg, 1, &b->mass);
  if (st == BD_OK) st = vio_quantity(c, j, path, "pitch_inertia", "kg.m2", bd_in_range_nonneg, 0,
                                     &b->pitch_inertia);
  if (st == BD_OK) st = vio_quantity(c, j, path, "x_cg", "m", bd_in_range_any, 1, &b->x_cg);
  if (st == BD_OK) st = vio_quantity(c, j, path, "h_cg", "m", bd_in_range_any, 0, &b->h_cg);
  return st;
}

static bd_status parse_suspension(vio *c, const cJSON *axle, const char *path,
                                  bd_vehicle_suspension *s) {
  const cJSON *j = cJSON_GetObjectItemCaseSensitive(axle, "suspension");
  if (!j)
    return bd_error_set(c->err, BD_ERR_INPUT, path,
                        "missing required key 'suspension' ({\"stiffness\", \"damping\"})");
  bd_path p;
  bd_in_path_key(p, path, "suspension");
  bd_status st = bd_in_expect_object(c, j, p, bd_vio_keys_suspension);
  if (st == BD_OK) st = vio_quantity(c, j, p, "stiffness", "N/m", bd_in_range_positive, 1, &s->stiffness);
  if (st == BD_OK) st = vio_quantity(c, j, p, "damping", "N.s/m", bd_in_range_nonneg, 0, &s->damping);
  if (st == BD_OK) st = vio_quantity(c, j, p, "friction", "N", bd_in_range_nonneg, 0, &s->friction);
  return st;
}

static bd_status parse_tyre(vio *c, const cJSON *axle, const char *path, bd_vehicle_tyre *t) {
  const cJSON *j = cJSON_GetObjectItemCaseSensitive(axle, "tyre");
  if (!j)
    return bd_error_set(c->err, BD_ERR_INPUT, path,
                        "missing required key 'tyre' ({\"stiffness\", \"damping\"} or "
                        "{\"rigid\": true})");
  bd_path p;
  bd_in_path_key(p, path, "tyre");
  bd_status st = bd_in_expect_object(c, j, p, bd_vio_keys_tyre);
  if (st != BD_OK) return st;
  const cJSON *r = cJSON_GetObjectItemCaseSensitive(j, "rigid");
  if (r && !cJSON_IsBool(r)) {
    bd_path q;
    bd_in_path_key(q, p, "rigid");
    return bd_error_set(c->err, BD_ERR_INPUT, q, "expected true or false");
  }
  t->rigid = r && cJSON_IsTrue(r);
  st = vio_quantity(c, j, p, "stiffness", "N/m", bd_in_range_positive, !t->rigid,
                    &t->stiffness);
  if (st == BD_OK) st = vio_quantity(c, j, p, "damping", "N.s/m", bd_in_range_nonneg, 0, &t->damping);
  return st;
}

static bd_status parse_axle(vio *c, const cJSON *j, const char *path, bd_vehicle *v,
                            size_t i) {
  bd_vehicle_axle *a = &v->axle[i];
  bd_status st = bd_in_expect_object(c, j, path, bd_vio_keys_axle);
  if (st == BD_OK) st = vio_text(c, j, path, "name");
  if (st == BD_OK) st = vio_quantity(c, j, path, "x", "m", bd_in_range_nonneg, 1, &a->x);
  if (st == BD_OK) st = vio_quantity(c, j, path, "mass", "kg", bd_in_range_nonneg, 0, &a->mass);
  if (st == BD_OK) st = vio_index_member(c, j, path, "body", v->n_bodies, 0, &a->body);
  /* no bodies ("bodies": []): constant forces, no suspension or tyre */
  if (st == BD_OK && v->n_bodies > 0) st = parse_suspension(c, j, path, &v->suspension[i]);
  if (st == BD_OK && v->n_bodies > 0) st = parse_tyre(c, j, path, &v->tyre[i]);
  if (st == BD_OK) st = vio_quantity(c, j, path, "static_load", "N", bd_in_range_nonneg, 0,
                                     &v->static_load[i]);
  return st;
}

static bd_status parse_joint(vio *c, const cJSON *j, const char *path, bd_vehicle *v,
                             bd_vehicle_joint *J) {
  bd_status st = bd_in_expect_object(c, j, path, bd_vio_keys_joint);
  if (st == BD_OK) st = vio_text(c, j, path, "name");
  if (st == BD_OK) st = vio_index_member(c, j, path, "body_a", v->n_bodies, 1, &J->body_a);
  if (st == BD_OK) st = vio_index_member(c, j, path, "body_b", v->n_bodies, 1, &J->body_b);
  if (st == BD_OK) st = vio_quantity(c, j, path, "x", "m", bd_in_range_any, 1, &J->x);
  return st;
}

/* "static_load" on every axle or on none (vehicle.h). */
static bd_status static_loads_all_or_none(vio *c, const cJSON *axles, const char *path,
                                          bd_vehicle *v) {
  size_t given = 0;
  for (size_t i = 0; i < v->n_axles; ++i)
    given += cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(axles, (int)i),
                                              "static_load") != NULL;
  if (given != 0 && given != v->n_axles)
    return bd_error_set(c->err, BD_ERR_INPUT, path,
                        "\"static_load\" must be given on every axle or on none, got %zu of "
                        "%zu axles",
                        given, v->n_axles);
  v->loads_given = given == v->n_axles;
  return BD_OK;
}

bd_status bd_vio_parse_layout(const cJSON *j, const char *path, const bd_units *u,
                              bd_vehicle *out, bd_error *err) {
  vio c = {.units = u, .err = err};
  char name[BD_VEHICLE_NAME_MAX];
  memcpy(name, out->name, sizeof name);
  *out = bd_vehicle_empty();
  memcpy(out->name, name, sizeof name);
  const cJSON *arr = NULL;
  size_t n = 0;
  /* "bodies": [] (given, empty) is a set of constant forces (vehicle.h) */
  size_t lo = cJSON_GetObjectItemCaseSensitive(j, "bodies") ? 0 : 1;
  bd_status st = vio_array(&c, j, path, "bodies", lo, BD_VEHICLE_MAX_BODIES, &arr, &n);
  out->n_bodies = n;
  bd_path ap, p;
  bd_in_path_key(ap, path, "bodies");
  for (size_t i = 0; st == BD_OK && i < n; ++i) {
    bd_in_path_index(p, ap, i);
    st = parse_body(&c, cJSON_GetArrayItem(arr, (int)i), p, &out->body[i]);
  }
  if (st == BD_OK) st = vio_array(&c, j, path, "axles", 1, BD_VEHICLE_MAX_AXLES, &arr, &n);
  if (st != BD_OK) return st;
  out->n_axles = n;
  bd_in_path_key(ap, path, "axles");
  for (size_t i = 0; st == BD_OK && i < n; ++i) {
    bd_in_path_index(p, ap, i);
    st = parse_axle(&c, cJSON_GetArrayItem(arr, (int)i), p, out, i);
  }
  if (st == BD_OK) st = static_loads_all_or_none(&c, arr, ap, out);
  if (st == BD_OK) st = vio_array(&c, j, path, "joints", 0, BD_VEHICLE_MAX_JOINTS, &arr, &n);
  if (st != BD_OK) return st;
  out->n_joints = n;
  bd_in_path_key(ap, path, "joints");
  for (size_t i = 0; st == BD_OK && i < n; ++i) {
    bd_in_path_index(p, ap, i);
    st = parse_joint(&c, cJSON_GetArrayItem(arr, (int)i), p, out, &out->joint[i]);
  }
  return st;
}

/* The whole file, NUL-terminated (caller frees); NULL with err set. */
static char *slurp(const char *path, bd_error *err) {
  char *buf = NULL;
  size_t n = 0;
  if (bd_file_read(path, BD_VEHICLE_MAX_BYTES, "vehicle file", BD_ERR_INPUT, &buf, &n, err) ==
          BD_OK &&
      bd_utf8_check_file(buf, n, path, BD_ERR_INPUT, err) != BD_OK) {
    free(buf);
    buf = NULL;
  }
  return buf;
}

/* The file name without directory and ".json". */
static void file_stem(const char *path, char *stem, size_t size) {
  const char *base = strrchr(path, '/');
  base = base ? base + 1 : path;
  snprintf(stem, size, "%s", base);
  size_t len = strlen(stem);
  if (len > 5 && strcmp(stem + len - 5, ".json") == 0) stem[len - 5] = '\0';
}

static bd_status parse_library(vio *c, const cJSON *root, const char *path, bd_vehicle *out,
                               char *name, size_t name_size) {
  bd_status st = bd_in_expect_object(c, root, "$", bd_vio_keys_library);
  if (st == BD_OK) st = vio_text(c, root, "$", "id");
  if (st == BD_OK) st = vio_text(c, root, "$", "name");
  if (st == BD_OK) st = vio_text(c, root, "$", "source");
  if (st != BD_OK) return st;
  const cJSON *id = cJSON_GetObjectItemCaseSensitive(root, "id");
  char stem[256];
  file_stem(path, stem, sizeof stem);
  if (id && strcmp(id->valuestring, stem) != 0)
    return bd_error_set(c->err, BD_ERR_INPUT, "$.id",
                        "must equal the file name \"%s\", got \"%.80s\"", stem,
                        id->valuestring);
  const cJSON *nm = cJSON_GetObjectItemCaseSensitive(root, "name");
  const char *label = nm ? nm->valuestring : stem;
  *out = bd_vehicle_empty();
  snprintf(out->name, sizeof out->name, "%.*s", (int)(sizeof out->name - 1), label);
  if (name && name_size) snprintf(name, name_size, "%s", label);
  st = bd_vio_parse_layout(root, "$", c->units, out, c->err);
  if (st == BD_OK) st = bd_vehicle_check(out, "$", c->err);
  return st;
}

bd_status bd_vio_load_file(const char *path, const bd_units *u, bd_vehicle *out, char *name,
                           size_t name_size, bd_error *err) {
  bd_error local;
  bd_error_init(&local);
  if (!err) err = &local;
  if (!path || !out)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_vehicle_io_load", "NULL argument");
  char *text = slurp(path, err);
  bd_status st = text ? BD_OK : err->code;
  cJSON *root = NULL;
  if (st == BD_OK) {
    const char *end = NULL;
    root = cJSON_ParseWithOpts(text, &end, 1);
    if (!root) {
      size_t line = 1;
      for (const char *q = text; end && q < end; ++q) line += *q == '\n';
      st = bd_error_set(err, BD_ERR_INPUT, "", "JSON syntax error on line %zu", line);
    }
  }
  vio c = {.units = u, .err = err};
  if (st == BD_OK) st = parse_library(&c, root, path, out, name, name_size);
  cJSON_Delete(root);
  free(text);
  if (st != BD_OK) bd_error_set_file(err, path);
  return st;
}

bd_status bd_vehicle_io_load_units(const char *path, const bd_units *units, bd_vehicle *out,
                                   char *name, size_t name_size, bd_error *err) {
  if (units) return bd_vio_load_file(path, units, out, name, name_size, err);
  return bd_vehicle_io_load(path, out, name, name_size, err);
}

bd_status bd_vehicle_io_load(const char *path, bd_vehicle *out, char *name, size_t name_size,
                             bd_error *err) {
  bd_units *u = bd_units_alloc(err);
  if (!u) return err ? err->code : BD_ERR_IO;
  bd_status st = bd_vio_load_file(path, u, out, name, name_size, err);
  bd_units_free(u);
  return st;
}
