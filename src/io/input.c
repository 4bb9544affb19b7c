/* input.c - the JSON input file to a bd_model.
 *
 * Method: parse with cJSON, then walk the tree object by object.  Each
 * object's accepted keys are in ONE table (key_tables below; the schema
 * schema/bridgedyn.schema.json lists the same keys and a test keeps them in
 * step); an unknown key is an error with a did-you-mean suggestion from the
 * Levenshtein distance to the known keys.  Dimensional values are JSON
 * numbers (SI) or "value unit" strings converted by units.c.  Every error
 * carries the JSON path, the value as written and the expected form.
 *
 * Extension points: a vehicle model is one entry of vehicle_models (name,
 * key table, parse function; entries with a NULL parser are known names that
 * are refused as "not supported yet"), a section form one entry of
 * section_forms.
 *
 * SHA-256 is implemented here (FIPS 180-4) because none of the project's
 * libraries (GSL, cJSON, UDUNITS-2, libharu) provides a hash, and a crypto
 * library would be a new dependency for 80 lines of code.
 * Ref: FIPS PUB 180-4, Secure Hash Standard, sections 4.2.2, 5.3.3, 6.2.
 */
#include "bridgedyn/input.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/section.h"
#include "bridgedyn/units.h"

#define BD_INPUT_MAX_BYTES (16L * 1024 * 1024)
#define BD_STANDARD_GRAVITY 9.80665 /* [m/s^2], CGPM 1901; kgf, lbf use it */
#define BD_MAX_MODES 50
/* Relative tolerance on (to - from) / step for including `to` in a sweep:
 * far above the rounding of unit conversion (1e-15), far below one step. */
#define BD_SWEEP_REL_TOL 1e-9

/* ------------------------------------------------------------------------ */
/* Key tables: the one place that says which keys each object accepts.      */

#define BD_NOTE_KEYS "description", "comment"
static const char *const keys_root[] = {"$schema", "project", "bridge", "lanes",
                                        "vehicle", "vehicles", "speeds", "analysis",
                                        "road", BD_NOTE_KEYS, NULL};
static const char *const keys_project[] = {"name", "bridge_id", "designer", "checker",
                                           "date", "units", BD_NOTE_KEYS, NULL};
static const char *const keys_bridge[] = {"spans", "supports", "section", "damping_ratio",
                                          BD_NOTE_KEYS, NULL};
static const char *const keys_section_direct[] = {
    "type", "EI", "mass_per_length", "superimposed_dead_load", BD_NOTE_KEYS, NULL};
static const char *const keys_section_slab[] = {
    "type", "width", "depth", "E", "density", "superimposed_dead_load", BD_NOTE_KEYS, NULL};
static const char *const keys_section_composite[] = {
    "type", "deck_width", "slab_thickness", "E_concrete", "concrete_density", "E_steel",
    "steel_density", "n_girders", "girder_area", "girder_I", "girder_depth", "haunch",
    "superimposed_dead_load", BD_NOTE_KEYS, NULL};
static const char *const keys_section_properties[] = {
    "type", "E", "I", "area", "density", "superimposed_dead_load", BD_NOTE_KEYS, NULL};
static const char *const keys_lanes[] = {"count", "width", BD_NOTE_KEYS, NULL};
static const char *const keys_vehicle_forces[] = {"model", "name", "axles", BD_NOTE_KEYS,
                                                  NULL};
static const char *const keys_axle[] = {"load", "offset", BD_NOTE_KEYS, NULL};
static const char *const keys_sweep[] = {"from", "to", "step", BD_NOTE_KEYS, NULL};
static const char *const keys_analysis[] = {
    "modes", "elements_per_span", "method", "dt", "steps_per_crossing", "mode_fraction",
    "free_vibration_time", "sections_per_span", "output_sections", BD_NOTE_KEYS, NULL};
/* Accepted, not yet acted upon (a later version reads road profiles). */
static const char *const keys_road[] = {"class", "profiles", "seed", "features",
                                        BD_NOTE_KEYS, NULL};

static const struct {
  const char *object;
  const char *const *keys;
} key_tables[] = {
    {"$", keys_root},
    {"$.project", keys_project},
    {"$.bridge", keys_bridge},
    {"section.direct", keys_section_direct},
    {"section.slab", keys_section_slab},
    {"section.composite", keys_section_composite},
    {"section.properties", keys_section_properties},
    {"$.lanes", keys_lanes},
    {"vehicle.forces", keys_vehicle_forces},
    {"$.vehicle.axles[]", keys_axle},
    {"$.speeds (sweep)", keys_sweep},
    {"$.analysis", keys_analysis},
    {"$.road", keys_road},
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

static const char *const support_names[] = {"pinned", "fixed", "free", NULL};
static const char *const method_names[] = {"auto", "closed_form", "fe", NULL};
static const char *const units_names[] = {"SI", "US", NULL};

/* ------------------------------------------------------------------------ */
/* Parse context and small helpers.                                          */

typedef struct {
  const bd_units *units;
  bd_error *err;
} bd_in;

typedef char bd_path[BD_ERROR_WHERE_MAX];

/* A path too long for the buffer ends in "..." (a message, not a key). */
static void path_check(bd_path out, int written) {
  if (written < 0 || (size_t)written >= sizeof(bd_path)) {
    memcpy(out + sizeof(bd_path) - 4, "...", 4);
  }
}

static void path_key(bd_path out, const char *path, const char *key) {
  path_check(out, snprintf(out, sizeof(bd_path), "%s.%s", path, key));
}

static void path_index(bd_path out, const char *path, size_t i) {
  path_check(out, snprintf(out, sizeof(bd_path), "%s[%zu]", path, i));
}

static bd_status input_error(bd_in *in, const char *where, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static bd_status input_error(bd_in *in, const char *where, const char *fmt, ...) {
  char msg[BD_ERROR_MESSAGE_MAX];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  return bd_error_set(in->err, BD_ERR_INPUT, where, "%s", msg);
}

/* "the string \"20 m\"", "the number 3", "an object", ... for messages. */
static void describe(const cJSON *j, char *buf, size_t size) {
  if (cJSON_IsString(j)) snprintf(buf, size, "the string \"%.80s\"", j->valuestring);
  else if (cJSON_IsNumber(j)) snprintf(buf, size, "the number %.17g", j->valuedouble);
  else if (cJSON_IsObject(j)) snprintf(buf, size, "an object");
  else if (cJSON_IsArray(j)) snprintf(buf, size, "an array of %d", cJSON_GetArraySize(j));
  else if (cJSON_IsBool(j)) snprintf(buf, size, "%s", cJSON_IsTrue(j) ? "true" : "false");
  else snprintf(buf, size, "null");
}

static bd_status type_error(bd_in *in, const char *where, const char *expected,
                            const cJSON *got) {
  char d[128];
  describe(got, d, sizeof d);
  return input_error(in, where, "expected %s, got %s", expected, d);
}

/* Levenshtein distance (insert, delete, substitute), words cut at 63. */
static size_t edit_distance(const char *a, const char *b) {
  size_t na = strlen(a), nb = strlen(b);
  if (na > 63) na = 63;
  if (nb > 63) nb = 63;
  size_t row[64];
  for (size_t j = 0; j <= nb; ++j) row[j] = j;
  for (size_t i = 1; i <= na; ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= nb; ++j) {
      size_t up = row[j];
      size_t sub = diag + (tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]));
      size_t best = sub;
      if (up + 1 < best) best = up + 1;
      if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
      row[j] = best;
      diag = up;
    }
  }
  return row[nb];
}

/* The closest name within a third of the word's length (at least 2 edits),
 * or NULL: far-off suggestions mislead more than they help. */
static const char *closest(const char *word, const char *const *names) {
  const char *best = NULL;
  size_t best_d = (size_t)-1;
  for (size_t i = 0; names[i]; ++i) {
    size_t d = edit_distance(word, names[i]);
    if (d < best_d) best_d = d, best = names[i];
  }
  size_t limit = strlen(word) / 3;
  if (limit < 2) limit = 2;
  return best_d <= limit ? best : NULL;
}

static void name_list(const char *const *names, char *buf, size_t size) {
  size_t o = 0;
  buf[0] = '\0';
  for (size_t i = 0; names[i] && o + 1 < size; ++i) {
    int w = snprintf(buf + o, size - o, "%s%s", i ? ", " : "", names[i]);
    if (w < 0) break;
    o += (size_t)w;
  }
}

/* "did you mean 'x'?" or "expected one of a, b, c". */
static void suggestion(const char *word, const char *const *names, char *buf,
                       size_t size) {
  const char *c = closest(word, names);
  if (c) {
    snprintf(buf, size, "did you mean '%s'?", c);
  } else {
    char list[400];
    name_list(names, list, sizeof list);
    snprintf(buf, size, "expected one of: %s", list);
  }
}

static int in_list(const char *word, const char *const *names) {
  for (size_t i = 0; names[i]; ++i) {
    if (strcmp(word, names[i]) == 0) return 1;
  }
  return 0;
}

/* Every member of obj is a known key, none repeated. */
static bd_status check_keys(bd_in *in, const cJSON *obj, const char *path,
                            const char *const *keys) {
  for (const cJSON *c = obj->child; c; c = c->next) {
    bd_path p;
    path_key(p, path, c->string);
    for (const cJSON *e = obj->child; e != c; e = e->next) {
      if (strcmp(e->string, c->string) == 0) {
        return input_error(in, p, "key '%s' appears twice", c->string);
      }
    }
    if (!in_list(c->string, keys)) {
      char hint[480];
      suggestion(c->string, keys, hint, sizeof hint);
      return input_error(in, p, "unknown key '%s' (%s)", c->string, hint);
    }
  }
  return BD_OK;
}

static const cJSON *member(const cJSON *obj, const char *key) {
  return cJSON_GetObjectItemCaseSensitive(obj, key);
}

static bd_status missing(bd_in *in, const char *path, const char *key,
                         const char *expected) {
  return input_error(in, path, "missing required key '%s' (%s)", key, expected);
}

static bd_status expect_object(bd_in *in, const cJSON *j, const char *path,
                               const char *const *keys) {
  if (!cJSON_IsObject(j)) return type_error(in, path, "an object", j);
  return check_keys(in, j, path, keys);
}

/* ------------------------------------------------------------------------ */
/* Quantities and ranges.                                                    */

typedef struct {
  double lo, hi;   /* bounds in SI */
  int lo_open;     /* 1: > lo, 0: >= lo */
  int hi_open;     /* 1: < hi, 0: <= hi */
} bd_range;

static const bd_range range_positive = {0.0, HUGE_VAL, 1, 0};
static const bd_range range_nonneg = {0.0, HUGE_VAL, 0, 0};
static const bd_range range_damping = {0.0, 1.0, 0, 1};
static const bd_range range_fraction = {0.0, 1.0, 1, 0};

static int in_range(double v, bd_range r) {
  if (r.lo_open ? !(v > r.lo) : !(v >= r.lo)) return 0;
  if (r.hi_open ? !(v < r.hi) : !(v <= r.hi)) return 0;
  return 1;
}

/* " m" for messages, "" for dimensionless. */
static const char *unit_suffix(const char *si, char *buf, size_t size) {
  if (strcmp(si, "1") == 0) buf[0] = '\0';
  else snprintf(buf, size, " %s", si);
  return buf;
}

static bd_status range_error(bd_in *in, const char *where, double v, bd_range r,
                             const char *si, const cJSON *given) {
  char u[48], bound[128], orig[128] = "";
  unit_suffix(si, u, sizeof u);
  if (isinf(r.hi)) {
    snprintf(bound, sizeof bound, "must be %s %g%s", r.lo_open ? ">" : ">=", r.lo, u);
  } else {
    snprintf(bound, sizeof bound, "must be in %s%g, %g%s%s", r.lo_open ? "(" : "[", r.lo,
             r.hi, r.hi_open ? ")" : "]", u);
  }
  if (cJSON_IsString(given)) {
    /* the text as written, unless it reads the same as the SI value */
    char si_text[128], as_written[128];
    snprintf(si_text, sizeof si_text, "%.10g%s", v, u);
    snprintf(as_written, sizeof as_written, "%.100s", given->valuestring);
    if (strcmp(si_text, as_written) != 0) {
      snprintf(orig, sizeof orig, " (\"%.80s\")", given->valuestring);
    }
  }
  return input_error(in, where, "%s, got %.10g%s%s", bound, v, u, orig);
}

/* A quantity in SI from a JSON number (SI) or a "value unit" string. */
static bd_status quantity(bd_in *in, const cJSON *j, const char *path, const char *si,
                          bd_range r, double *out) {
  double v = 0.0;
  if (cJSON_IsNumber(j)) {
    v = j->valuedouble;
    if (!isfinite(v)) return input_error(in, path, "value is not a finite number, got %g", v);
  } else if (cJSON_IsString(j)) {
    bd_status st = bd_units_to_si(in->units, j->valuestring, si, &v, path, in->err);
    if (st != BD_OK) return st;
  } else {
    char expected[96];
    snprintf(expected, sizeof expected, "a number (in %s) or a string \"value unit\"", si);
    return type_error(in, path, expected, j);
  }
  if (!in_range(v, r)) return range_error(in, path, v, r, si, j);
  *out = v;
  return BD_OK;
}

/* Optional member quantity: absent leaves *out (the default). */
static bd_status opt_quantity(bd_in *in, const cJSON *obj, const char *path,
                              const char *key, const char *si, bd_range r, double *out) {
  const cJSON *j = member(obj, key);
  if (!j) return BD_OK;
  bd_path p;
  path_key(p, path, key);
  return quantity(in, j, p, si, r, out);
}

static bd_status req_quantity(bd_in *in, const cJSON *obj, const char *path,
                              const char *key, const char *si, bd_range r, double *out) {
  if (!member(obj, key)) {
    char expected[64];
    snprintf(expected, sizeof expected, "a quantity in %s", si);
    return missing(in, path, key, expected);
  }
  return opt_quantity(in, obj, path, key, si, r, out);
}

/* Optional integer member in [lo, hi]. */
static bd_status opt_count(bd_in *in, const cJSON *obj, const char *path, const char *key,
                           size_t lo, size_t hi, size_t *out) {
  const cJSON *j = member(obj, key);
  if (!j) return BD_OK;
  bd_path p;
  path_key(p, path, key);
  if (!cJSON_IsNumber(j)) return type_error(in, p, "an integer", j);
  double v = j->valuedouble;
  if (!isfinite(v) || v != floor(v)) return type_error(in, p, "an integer", j);
  if (v < (double)lo || v > (double)hi) {
    return input_error(in, p, "must be an integer in [%zu, %zu], got %.17g", lo, hi, v);
  }
  *out = (size_t)v;
  return BD_OK;
}

static bd_status req_count(bd_in *in, const cJSON *obj, const char *path, const char *key,
                           size_t lo, size_t hi, size_t *out) {
  if (!member(obj, key)) return missing(in, path, key, "an integer");
  return opt_count(in, obj, path, key, lo, hi, out);
}

/* Optional text member copied into buf (refused when it does not fit). */
static bd_status opt_text(bd_in *in, const cJSON *obj, const char *path, const char *key,
                          char *buf, size_t size) {
  const cJSON *j = member(obj, key);
  if (!j) return BD_OK;
  bd_path p;
  path_key(p, path, key);
  if (!cJSON_IsString(j)) return type_error(in, p, "a string", j);
  if (strlen(j->valuestring) >= size) {
    return input_error(in, p, "text longer than %zu characters: \"%.40s...\"", size - 1,
                       j->valuestring);
  }
  snprintf(buf, size, "%s", j->valuestring);
  return BD_OK;
}

/* The index of a JSON string j in names. */
static bd_status choice(bd_in *in, const cJSON *j, const char *path,
                        const char *const *names, int *out) {
  char list[256];
  name_list(names, list, sizeof list);
  if (!cJSON_IsString(j)) {
    char expected[300];
    snprintf(expected, sizeof expected, "one of the strings %s", list);
    return type_error(in, path, expected, j);
  }
  for (int i = 0; names[i]; ++i) {
    if (strcmp(j->valuestring, names[i]) == 0) {
      *out = i;
      return BD_OK;
    }
  }
  char hint[300];
  suggestion(j->valuestring, names, hint, sizeof hint);
  return input_error(in, path, "unknown value \"%.80s\" (%s; expected one of: %s)",
                     j->valuestring, hint, list);
}

static bd_status opt_choice(bd_in *in, const cJSON *obj, const char *path, const char *key,
                            const char *const *names, int *out) {
  const cJSON *j = member(obj, key);
  if (!j) return BD_OK;
  bd_path p;
  path_key(p, path, key);
  return choice(in, j, p, names, out);
}

/* An array member of n in [lo, hi] elements. */
static bd_status array_of(bd_in *in, const cJSON *j, const char *path, const char *what,
                          size_t lo, size_t hi, size_t *n) {
  if (!cJSON_IsArray(j)) return type_error(in, path, what, j);
  size_t count = (size_t)cJSON_GetArraySize(j);
  if (count < lo || count > hi) {
    return input_error(in, path, "expected %s with %zu to %zu elements, got %zu", what, lo,
                       hi, count);
  }
  *n = count;
  return BD_OK;
}

/* ------------------------------------------------------------------------ */
/* project, lanes                                                            */

static bd_status parse_project(bd_in *in, const cJSON *j, bd_project *p) {
  const char *path = "$.project";
  bd_status st = expect_object(in, j, path, keys_project);
  if (st == BD_OK) st = opt_text(in, j, path, "name", p->name, sizeof p->name);
  if (st == BD_OK) st = opt_text(in, j, path, "bridge_id", p->bridge_id, sizeof p->bridge_id);
  if (st == BD_OK) st = opt_text(in, j, path, "designer", p->designer, sizeof p->designer);
  if (st == BD_OK) st = opt_text(in, j, path, "checker", p->checker, sizeof p->checker);
  if (st == BD_OK) st = opt_text(in, j, path, "date", p->date, sizeof p->date);
  if (st == BD_OK) st = opt_choice(in, j, path, "units", units_names, &p->us_units);
  return st;
}

static bd_status parse_lanes(bd_in *in, const cJSON *j, bd_lanes *l) {
  const char *path = "$.lanes";
  bd_status st = expect_object(in, j, path, keys_lanes);
  /* 8 lanes: a generous bound for one beam-model deck; guards typos like 40. */
  if (st == BD_OK) st = opt_count(in, j, path, "count", 1, 8, &l->n_lanes);
  if (st == BD_OK) st = opt_quantity(in, j, path, "width", "m", range_positive, &l->lane_width);
  return st;
}

/* ------------------------------------------------------------------------ */
/* sections: one parse function per form                                     */

/* Superimposed dead load: a mass per length, or a weight per length divided
 * by standard gravity (a load of 2 kN/m is a mass of 2000 / 9.80665 kg/m). */
static bd_status parse_sdl(bd_in *in, const cJSON *obj, const char *path, double *out) {
  const cJSON *j = member(obj, "superimposed_dead_load");
  if (!j) return BD_OK;
  bd_path p;
  path_key(p, path, "superimposed_dead_load");
  if (cJSON_IsString(j) && !bd_units_is(in->units, j->valuestring, "kg/m") &&
      bd_units_is(in->units, j->valuestring, "N/m")) {
    double w = 0.0;
    bd_status st = quantity(in, j, p, "N/m", range_nonneg, &w);
    if (st == BD_OK) *out = w / BD_STANDARD_GRAVITY;
    return st;
  }
  if (cJSON_IsString(j) && !bd_units_is(in->units, j->valuestring, "kg/m")) {
    /* neither: let units.c say what is wrong with the text, but name both
     * accepted kinds when it is only the kind of unit */
    bd_error why;
    bd_error_init(&why);
    double dummy = 0.0;
    bd_units_to_si(in->units, j->valuestring, "kg/m", &dummy, p, &why);
    if (strncmp(why.message, "unit '", 6) == 0) {
      return input_error(in, p,
                         "expected a mass per length (kg/m, lb/ft) or a force per length "
                         "(kN/m, kip/ft), got \"%.80s\"",
                         j->valuestring);
    }
    return input_error(in, p, "%s", why.code != BD_OK ? why.message : "invalid quantity");
  }
  return quantity(in, j, p, "kg/m", range_nonneg, out);
}

static bd_status parse_section_direct(bd_in *in, const cJSON *j, const char *path,
                                      bd_section *s) {
  bd_status st = req_quantity(in, j, path, "EI", "N.m2", range_positive, &s->EI);
  if (st == BD_OK)
    st = req_quantity(in, j, path, "mass_per_length", "kg/m", range_positive,
                      &s->mass_per_length);
  if (st == BD_OK) st = parse_sdl(in, j, path, &s->superimposed_dead_load);
  /* direct form: mass_per_length holds the total (see section.c) */
  if (st == BD_OK) s->mass_per_length += s->superimposed_dead_load;
  return st;
}

static bd_status parse_section_slab(bd_in *in, const cJSON *j, const char *path,
                                    bd_section *s) {
  bd_status st = req_quantity(in, j, path, "width", "m", range_positive, &s->width);
  if (st == BD_OK) st = req_quantity(in, j, path, "depth", "m", range_positive, &s->depth);
  if (st == BD_OK) st = req_quantity(in, j, path, "E", "Pa", range_positive, &s->E);
  if (st == BD_OK)
    st = req_quantity(in, j, path, "density", "kg/m^3", range_positive, &s->density);
  if (st == BD_OK) st = parse_sdl(in, j, path, &s->superimposed_dead_load);
  return st;
}

static bd_status parse_section_composite(bd_in *in, const cJSON *j, const char *path,
                                         bd_section *s) {
  s->E_steel = 200e9;       /* structural steel [Pa], default per the input docs */
  s->steel_density = 7850.0; /* [kg/m^3] */
  s->haunch = 0.0;
  bd_status st = req_quantity(in, j, path, "deck_width", "m", range_positive, &s->width);
  if (st == BD_OK)
    st = req_quantity(in, j, path, "slab_thickness", "m", range_positive, &s->depth);
  if (st == BD_OK) st = req_quantity(in, j, path, "E_concrete", "Pa", range_positive, &s->E);
  if (st == BD_OK)
    st = req_quantity(in, j, path, "concrete_density", "kg/m^3", range_positive,
                      &s->density);
  if (st == BD_OK) st = opt_quantity(in, j, path, "E_steel", "Pa", range_positive, &s->E_steel);
  if (st == BD_OK)
    st = opt_quantity(in, j, path, "steel_density", "kg/m^3", range_positive,
                      &s->steel_density);
  if (st == BD_OK) st = req_count(in, j, path, "n_girders", 1, 100, &s->n_girders);
  if (st == BD_OK)
    st = req_quantity(in, j, path, "girder_area", "m^2", range_positive, &s->girder_area);
  if (st == BD_OK)
    st = req_quantity(in, j, path, "girder_I", "m^4", range_positive, &s->girder_I);
  if (st == BD_OK)
    st = req_quantity(in, j, path, "girder_depth", "m", range_positive, &s->girder_depth);
  if (st == BD_OK) st = opt_quantity(in, j, path, "haunch", "m", range_nonneg, &s->haunch);
  if (st == BD_OK) st = parse_sdl(in, j, path, &s->superimposed_dead_load);
  return st;
}

static bd_status parse_section_properties(bd_in *in, const cJSON *j, const char *path,
                                          bd_section *s) {
  bd_status st = req_quantity(in, j, path, "E", "Pa", range_positive, &s->E);
  if (st == BD_OK) st = req_quantity(in, j, path, "I", "m^4", range_positive, &s->I);
  if (st == BD_OK) st = req_quantity(in, j, path, "area", "m^2", range_positive, &s->area);
  if (st == BD_OK)
    st = req_quantity(in, j, path, "density", "kg/m^3", range_positive, &s->density);
  if (st == BD_OK) st = parse_sdl(in, j, path, &s->superimposed_dead_load);
  return st;
}

typedef bd_status (*bd_section_parser)(bd_in *, const cJSON *, const char *, bd_section *);

static const struct {
  const char *type;
  bd_section_kind kind;
  const char *const *keys;
  bd_section_parser parse;
} section_forms[] = {
    {"direct", BD_SECTION_DIRECT, keys_section_direct, parse_section_direct},
    {"slab", BD_SECTION_SLAB, keys_section_slab, parse_section_slab},
    {"composite", BD_SECTION_COMPOSITE, keys_section_composite, parse_section_composite},
    {"properties", BD_SECTION_PROPERTIES, keys_section_properties, parse_section_properties},
};
static const char *const section_type_names[] = {"direct", "slab", "composite", "properties",
                                                 NULL};
/* the names list (for messages and choice()) follows section_forms' order */
_Static_assert(sizeof section_type_names / sizeof section_type_names[0] ==
                   sizeof section_forms / sizeof section_forms[0] + 1,
               "section_type_names must list section_forms in order");

static bd_status parse_section(bd_in *in, const cJSON *j, const char *path, bd_section *s) {
  if (!cJSON_IsObject(j)) return type_error(in, path, "a section object", j);
  int form = 0; /* "type" absent: direct EI and mass */
  bd_status st = opt_choice(in, j, path, "type", section_type_names, &form);
  if (st != BD_OK) return st;
  memset(s, 0, sizeof *s);
  s->kind = section_forms[form].kind;
  st = check_keys(in, j, path, section_forms[form].keys);
  if (st == BD_OK) st = section_forms[form].parse(in, j, path, s);
  if (st == BD_OK) st = bd_section_derive(s, path, in->err);
  return st;
}

/* ------------------------------------------------------------------------ */
/* bridge                                                                    */

static bd_status parse_spans(bd_in *in, const cJSON *bridge, bd_bridge *b) {
  const char *path = "$.bridge.spans";
  const cJSON *j = member(bridge, "spans");
  if (!j) return missing(in, "$.bridge", "spans", "a list of span lengths, e.g. [\"20 m\"]");
  size_t n = 0;
  bd_status st = array_of(in, j, path, "an array of span lengths", 1, BD_MAX_SPANS, &n);
  for (size_t i = 0; st == BD_OK && i < n; ++i) {
    bd_path p;
    path_index(p, path, i);
    st = quantity(in, cJSON_GetArrayItem(j, (int)i), p, "m", range_positive, &b->span[i]);
  }
  b->n_spans = n;
  return st;
}

static bd_status parse_supports(bd_in *in, const cJSON *bridge, bd_bridge *b) {
  const char *path = "$.bridge.supports";
  for (size_t k = 0; k <= b->n_spans; ++k) b->support[k] = BD_SUPPORT_PINNED;
  const cJSON *j = member(bridge, "supports");
  if (!j) return BD_OK;
  if (!cJSON_IsArray(j)) return type_error(in, path, "an array of support kinds", j);
  size_t n = (size_t)cJSON_GetArraySize(j);
  if (n != b->n_spans + 1) {
    return input_error(in, path,
                       "expected %zu supports (number of spans + 1) for %zu spans, got %zu",
                       b->n_spans + 1, b->n_spans, n);
  }
  for (size_t k = 0; k < n; ++k) {
    bd_path p;
    path_index(p, path, k);
    int kind = 0;
    bd_status st = choice(in, cJSON_GetArrayItem(j, (int)k), p, support_names, &kind);
    if (st != BD_OK) return st;
    b->support[k] = (bd_support_kind)kind;
  }
  return BD_OK;
}

static bd_status parse_sections(bd_in *in, const cJSON *bridge, bd_model *m) {
  const char *path = "$.bridge.section";
  const cJSON *j = member(bridge, "section");
  if (!j) return missing(in, "$.bridge", "section", "a section object or one per span");
  if (cJSON_IsObject(j)) {
    m->n_sections = 1;
    return parse_section(in, j, path, &m->section[0]);
  }
  if (!cJSON_IsArray(j)) {
    return type_error(in, path, "a section object or an array of one per span", j);
  }
  size_t n = (size_t)cJSON_GetArraySize(j);
  if (n != m->bridge.n_spans) {
    return input_error(in, path, "expected one section per span (%zu), got %zu",
                       m->bridge.n_spans, n);
  }
  m->n_sections = n;
  for (size_t i = 0; i < n; ++i) {
    bd_path p;
    path_index(p, path, i);
    bd_status st = parse_section(in, cJSON_GetArrayItem(j, (int)i), p, &m->section[i]);
    if (st != BD_OK) return st;
  }
  return BD_OK;
}

/* One segment per span with that span's section. */
static void fill_segments(bd_model *m) {
  bd_bridge *b = &m->bridge;
  b->n_segments = b->n_spans;
  for (size_t k = 0; k < b->n_spans; ++k) {
    const bd_section *s = &m->section[m->n_sections == 1 ? 0 : k];
    b->segment[k].length = b->span[k];
    b->segment[k].EI = s->EI;
    b->segment[k].mass = s->mass_per_length;
  }
}

static bd_status parse_bridge(bd_in *in, const cJSON *j, bd_model *m) {
  const char *path = "$.bridge";
  bd_status st = expect_object(in, j, path, keys_bridge);
  if (st == BD_OK) st = parse_spans(in, j, &m->bridge);
  if (st == BD_OK) st = parse_supports(in, j, &m->bridge);
  if (st == BD_OK) st = parse_sections(in, j, m);
  if (st == BD_OK)
    st = opt_quantity(in, j, path, "damping_ratio", "1", range_damping,
                      &m->bridge.damping_ratio);
  if (st != BD_OK) return st;
  fill_segments(m);
  return bd_bridge_check(&m->bridge, path, in->err);
}

/* ------------------------------------------------------------------------ */
/* vehicle: one parse function per model                                     */

/* Axle i; the offset of the first axle defaults to 0 (it is usually the
 * front axle), every other axle must give its offset. */
static bd_status parse_axle(bd_in *in, const cJSON *j, const char *path, size_t i,
                            double *load, double *offset) {
  bd_status st = expect_object(in, j, path, keys_axle);
  if (st == BD_OK) st = req_quantity(in, j, path, "load", "N", range_positive, load);
  *offset = 0.0;
  if (st == BD_OK && i > 0 && !member(j, "offset")) {
    return missing(in, path, "offset", "distance behind the front axle, e.g. \"4.3 m\"");
  }
  if (st == BD_OK) st = opt_quantity(in, j, path, "offset", "m", range_nonneg, offset);
  return st;
}

static bd_status parse_vehicle_forces(bd_in *in, const cJSON *j, const char *path,
                                      bd_model *m) {
  bd_force_vehicle *v = &m->vehicle;
  bd_status st = check_keys(in, j, path, keys_vehicle_forces);
  if (st == BD_OK) st = opt_text(in, j, path, "name", v->name, sizeof v->name);
  if (st != BD_OK) return st;
  const cJSON *axles = member(j, "axles");
  if (!axles) return missing(in, path, "axles", "a list of {\"load\", \"offset\"}");
  bd_path ap;
  path_key(ap, path, "axles");
  size_t n = 0;
  st = array_of(in, axles, ap, "an array of axles", 1, BD_MAX_AXLES, &n);
  for (size_t i = 0; st == BD_OK && i < n; ++i) {
    bd_path p;
    path_index(p, ap, i);
    st = parse_axle(in, cJSON_GetArrayItem(axles, (int)i), p, i, &v->load[i], &v->offset[i]);
  }
  v->n_axles = n;
  return st;
}

typedef bd_status (*bd_vehicle_parser)(bd_in *, const cJSON *, const char *, bd_model *);

/* Known vehicle models; NULL parser: planned, refused for now. */
static const struct {
  const char *model;
  bd_vehicle_parser parse;
} vehicle_models[] = {
    {"forces", parse_vehicle_forces},
    {"sprung_mass", NULL},
    {"quarter_car", NULL},
    {"two_axle", NULL},
    {"library", NULL},
};
static const char *const vehicle_model_names[] = {"forces", "sprung_mass", "quarter_car",
                                                  "two_axle", "library", NULL};
_Static_assert(sizeof vehicle_model_names / sizeof vehicle_model_names[0] ==
                   sizeof vehicle_models / sizeof vehicle_models[0] + 1,
               "vehicle_model_names must list vehicle_models in order");

static bd_status parse_vehicle(bd_in *in, const cJSON *j, bd_model *m) {
  const char *path = "$.vehicle";
  if (!cJSON_IsObject(j)) return type_error(in, path, "an object", j);
  int model = 0; /* "model" absent: static axle forces */
  bd_status st = opt_choice(in, j, path, "model", vehicle_model_names, &model);
  if (st != BD_OK) return st;
  if (!vehicle_models[model].parse) {
    return input_error(in, "$.vehicle.model",
                       "vehicle model \"%s\" is not supported yet by this version "
                       "(supported: \"forces\")",
                       vehicle_models[model].model);
  }
  return vehicle_models[model].parse(in, j, path, m);
}

/* ------------------------------------------------------------------------ */
/* speeds                                                                    */

static void sort_ascending(double *v, size_t n) {
  for (size_t i = 1; i < n; ++i) {
    double x = v[i];
    size_t k = i;
    for (; k > 0 && v[k - 1] > x; --k) v[k] = v[k - 1];
    v[k] = x;
  }
}

static bd_status parse_sweep(bd_in *in, const cJSON *j, bd_speeds *s) {
  const char *path = "$.speeds";
  double from = 0.0, to = 0.0, step = 0.0;
  bd_status st = check_keys(in, j, path, keys_sweep);
  if (st == BD_OK) st = req_quantity(in, j, path, "from", "m/s", range_positive, &from);
  if (st == BD_OK) st = req_quantity(in, j, path, "to", "m/s", range_positive, &to);
  if (st == BD_OK) st = req_quantity(in, j, path, "step", "m/s", range_positive, &step);
  if (st != BD_OK) return st;
  if (!(to > from)) {
    return input_error(in, "$.speeds.to", "must be > from (%.10g m/s), got %.10g m/s", from,
                       to);
  }
  double ratio = (to - from) / step;
  if (!(ratio + 1.0 <= (double)BD_MAX_SPEEDS * (1.0 + BD_SWEEP_REL_TOL))) {
    return input_error(in, "$.speeds.step",
                       "the sweep gives %.0f speeds, at most %d are allowed (step %.10g m/s)",
                       floor(ratio * (1.0 + BD_SWEEP_REL_TOL)) + 1.0, BD_MAX_SPEEDS, step);
  }
  size_t last = (size_t)floor(ratio * (1.0 + BD_SWEEP_REL_TOL));
  for (size_t k = 0; k <= last; ++k) s->v[k] = from + (double)k * step;
  /* `to` reached within rounding: use it exactly */
  if (fabs(s->v[last] - to) <= BD_SWEEP_REL_TOL * (to - from)) s->v[last] = to;
  s->n = last + 1;
  return BD_OK;
}

static bd_status parse_speeds(bd_in *in, const cJSON *j, bd_speeds *s) {
  const char *path = "$.speeds";
  if (cJSON_IsObject(j)) return parse_sweep(in, j, s);
  if (cJSON_IsNumber(j) || cJSON_IsString(j)) {
    s->n = 1;
    return quantity(in, j, path, "m/s", range_positive, &s->v[0]);
  }
  size_t n = 0;
  bd_status st = array_of(in, j, path,
                          "an array of speeds or a sweep {\"from\", \"to\", \"step\"}", 1,
                          BD_MAX_SPEEDS, &n);
  for (size_t i = 0; st == BD_OK && i < n; ++i) {
    bd_path p;
    path_index(p, path, i);
    st = quantity(in, cJSON_GetArrayItem(j, (int)i), p, "m/s", range_positive, &s->v[i]);
  }
  if (st != BD_OK) return st;
  s->n = n;
  sort_ascending(s->v, n);
  return BD_OK;
}

/* ------------------------------------------------------------------------ */
/* analysis                                                                  */

static bd_status parse_output_sections(bd_in *in, const cJSON *analysis, bd_model *m) {
  const char *path = "$.analysis.output_sections";
  const cJSON *j = member(analysis, "output_sections");
  if (!j) return BD_OK;
  size_t n = 0;
  bd_status st = array_of(in, j, path, "an array of positions along the bridge", 0,
                          BD_MAX_OUTPUT_SECTIONS, &n);
  bd_range r = {0.0, bd_bridge_length(&m->bridge), 0, 0};
  for (size_t i = 0; st == BD_OK && i < n; ++i) {
    bd_path p;
    path_index(p, path, i);
    st = quantity(in, cJSON_GetArrayItem(j, (int)i), p, "m", r, &m->analysis.output_section[i]);
  }
  m->analysis.n_output_sections = n;
  return st;
}

static bd_status parse_analysis(bd_in *in, const cJSON *j, bd_model *m) {
  const char *path = "$.analysis";
  bd_analysis *a = &m->analysis;
  bd_status st = expect_object(in, j, path, keys_analysis);
  if (st == BD_OK) st = opt_count(in, j, path, "modes", 1, BD_MAX_MODES, &a->n_modes);
  /* mesh and grid bounds: enough for any span, small enough to catch typos */
  if (st == BD_OK)
    st = opt_count(in, j, path, "elements_per_span", 1, 1000, &a->elements_per_span);
  int method = a->modes_method;
  if (st == BD_OK) st = opt_choice(in, j, path, "method", method_names, &method);
  a->modes_method = method; /* method_names is in bd_modes_method order */
  if (st == BD_OK) st = opt_quantity(in, j, path, "dt", "s", range_nonneg, &a->dt);
  if (st == BD_OK)
    st = opt_count(in, j, path, "steps_per_crossing", 10, 100000000, &a->steps_per_crossing);
  if (st == BD_OK)
    st = opt_quantity(in, j, path, "mode_fraction", "1", range_fraction, &a->mode_fraction);
  if (st == BD_OK)
    st = opt_quantity(in, j, path, "free_vibration_time", "s", range_nonneg,
                      &a->free_vibration_time);
  if (st == BD_OK)
    st = opt_count(in, j, path, "sections_per_span", 2, 1000, &a->sections_per_span);
  if (st == BD_OK) st = parse_output_sections(in, j, m);
  return st;
}

/* ------------------------------------------------------------------------ */
/* the document                                                              */

static bd_status parse_root(bd_in *in, const cJSON *root, bd_model *m) {
  if (!cJSON_IsObject(root)) return type_error(in, "$", "an object at the top level", root);
  bd_status st = check_keys(in, root, "$", keys_root);
  if (st != BD_OK) return st;
  const cJSON *j = member(root, "$schema");
  if (j && !cJSON_IsString(j)) return type_error(in, "$.$schema", "a string", j);
  if ((j = member(root, "project"))) st = parse_project(in, j, &m->project);
  if (st != BD_OK) return st;
  if (!(j = member(root, "bridge"))) return missing(in, "$", "bridge", "an object");
  if ((st = parse_bridge(in, j, m)) != BD_OK) return st;
  if ((j = member(root, "lanes")) && (st = parse_lanes(in, j, &m->lanes)) != BD_OK) return st;
  if (member(root, "vehicles")) {
    return input_error(in, "$.vehicles",
                       "several vehicles are not supported yet by this version "
                       "(give one \"vehicle\")");
  }
  if (!(j = member(root, "vehicle"))) return missing(in, "$", "vehicle", "an object");
  if ((st = parse_vehicle(in, j, m)) != BD_OK) return st;
  if (!(j = member(root, "speeds"))) {
    return missing(in, "$", "speeds", "a list of speeds or {\"from\", \"to\", \"step\"}");
  }
  if ((st = parse_speeds(in, j, &m->speeds)) != BD_OK) return st;
  if ((j = member(root, "analysis")) && (st = parse_analysis(in, j, m)) != BD_OK) return st;
  /* road: checked for known keys, not acted upon yet (smooth road) */
  if ((j = member(root, "road"))) st = expect_object(in, j, "$.road", keys_road);
  return st;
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
  if (n == 0) return input_error(in, where, "JSON syntax error at the end of the text");
  return input_error(in, where, "JSON syntax error near '%s'", near);
}

/* Parse n bytes of text (NUL-terminated at text[n]). */
static bd_status parse_buffer(const char *text, size_t n, const char *name, bd_model *out,
                              bd_error *err) {
  bd_model_default(out);
  bd_input_sha256_hex(text, n, out->sha256);
  if (name) snprintf(out->source_file, sizeof out->source_file, "%s", name);
  const char *body = text;
  if ((unsigned char)body[0] == 0xEF && (unsigned char)body[1] == 0xBB &&
      (unsigned char)body[2] == 0xBF) {
    body += 3; /* UTF-8 byte order mark, written by some editors */
  }
  bd_error local;
  bd_error_init(&local);
  bd_in in = {NULL, err ? err : &local};
  bd_status st = BD_OK;
  if (strlen(text) != n) {
    size_t line, col;
    line_col(text, text + strlen(text), &line, &col);
    char where[64];
    snprintf(where, sizeof where, "line %zu, column %zu", line, col);
    st = input_error(&in, where, "the file contains a NUL byte (not a JSON text file?)");
  }
  const char *end = NULL;
  cJSON *root = NULL;
  if (st == BD_OK) {
    /* return_parse_end, not cJSON_GetErrorPtr(): the latter is global state */
    root = cJSON_ParseWithOpts(body, &end, 1);
    if (!root) st = syntax_error(&in, text, end);
  }
  bd_units *units = NULL;
  if (st == BD_OK) {
    units = bd_units_alloc(in.err);
    st = units ? BD_OK : in.err->code;
  }
  if (st == BD_OK) {
    in.units = units;
    st = parse_root(&in, root, out);
  }
  bd_units_free(units);
  cJSON_Delete(root);
  if (st != BD_OK) bd_error_set_file(err, name);
  return st;
}

bd_status bd_input_parse(const char *text, const char *name, bd_model *out, bd_error *err) {
  if (!text || !out) return bd_error_set(err, BD_ERR_INTERNAL, "bd_input_parse", "NULL argument");
  return parse_buffer(text, strlen(text), name, out, err);
}

bd_status bd_input_load(const char *path, bd_model *out, bd_error *err) {
  if (!path || !out) return bd_error_set(err, BD_ERR_INTERNAL, "bd_input_load", "NULL argument");
  FILE *f = fopen(path, "rb");
  if (!f) {
    bd_error_set_file(err, path);
    return bd_error_set(err, BD_ERR_IO, "", "cannot open the input file: %s", strerror(errno));
  }
  char *buf = malloc((size_t)BD_INPUT_MAX_BYTES + 1);
  if (!buf) {
    fclose(f);
    return bd_error_set(err, BD_ERR_NOMEM, "bd_input_load", "out of memory");
  }
  size_t n = fread(buf, 1, (size_t)BD_INPUT_MAX_BYTES + 1, f);
  int failed = ferror(f);
  fclose(f);
  bd_status st = BD_OK;
  if (failed) {
    bd_error_set_file(err, path);
    st = bd_error_set(err, BD_ERR_IO, "", "cannot read the input file");
  } else if (n > (size_t)BD_INPUT_MAX_BYTES) {
    bd_error_set_file(err, path);
    st = bd_error_set(err, BD_ERR_INPUT, "", "the input file is larger than %ld bytes",
                      BD_INPUT_MAX_BYTES);
  } else {
    buf[n] = '\0';
    st = parse_buffer(buf, n, path, out, err);
  }
  free(buf);
  return st;
}

/* ------------------------------------------------------------------------ */
/* SHA-256, FIPS 180-4                                                       */

static const uint32_t sha_k[64] = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
    0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
    0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
    0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
    0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
    0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
    0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
    0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
    0xc67178f2};

static uint32_t rotr(uint32_t x, unsigned n) { return (x >> n) | (x << (32u - n)); }

/* One 64-byte block into the state h (FIPS 180-4 section 6.2.2). */
static void sha_block(uint32_t h[8], const unsigned char *p) {
  uint32_t w[64];
  for (unsigned t = 0; t < 16; ++t) {
    w[t] = (uint32_t)p[4 * t] << 24 | (uint32_t)p[4 * t + 1] << 16 |
           (uint32_t)p[4 * t + 2] << 8 | (uint32_t)p[4 * t + 3];
  }
  for (unsigned t = 16; t < 64; ++t) {
    uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
    uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
    w[t] = w[t - 16] + s0 + w[t - 7] + s1;
  }
  uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], k = h[7];
  for (unsigned t = 0; t < 64; ++t) {
    uint32_t t1 = k + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) +
                  sha_k[t] + w[t];
    uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
    k = g, g = f, f = e, e = d + t1, d = c, c = b, b = a, a = t1 + t2;
  }
  h[0] += a, h[1] += b, h[2] += c, h[3] += d, h[4] += e, h[5] += f, h[6] += g, h[7] += k;
}

void bd_input_sha256_hex(const void *data, size_t n, char hex[65]) {
  uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                   0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  const unsigned char *p = data;
  size_t full = n / 64;
  for (size_t i = 0; i < full; ++i) sha_block(h, p + 64 * i);
  /* padding: 0x80, zeros, 64-bit big-endian bit length (section 5.1.1) */
  unsigned char tail[128] = {0};
  size_t rest = n - 64 * full;
  if (rest) memcpy(tail, p + 64 * full, rest);
  tail[rest] = 0x80;
  size_t tail_len = rest + 1 + 8 <= 64 ? 64 : 128;
  uint64_t bits = (uint64_t)n * 8u;
  for (unsigned i = 0; i < 8; ++i) tail[tail_len - 1 - i] = (unsigned char)(bits >> (8 * i));
  for (size_t off = 0; off < tail_len; off += 64) sha_block(h, tail + off);
  static const char digits[] = "0123456789abcdef";
  for (unsigned i = 0; i < 32; ++i) {
    unsigned byte = (h[i / 4] >> (24 - 8 * (i % 4))) & 0xffu;
    hex[2 * i] = digits[byte >> 4];
    hex[2 * i + 1] = digits[byte & 0xf];
  }
  hex[64] = '\0';
}
