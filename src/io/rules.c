/* rules.c - load and validate design-code provisions (rules/codes/NAME.json).
 *
 * Each file: {"code", "short_name" (optional), "edition", "provisions": [{id, clause, status,
 * quantity, applies_to, note, functions: {NAME: {variable, unit,
 * result_unit, min, max, extrapolate, pieces: [{form, range, a, b, c,
 * points}]}}, parameters: {NAME: number}}]}.  See rules/README.md.
 * Units of the variable and result are converted to SI scale factors here
 * (through bd_units), so that the core evaluates in the code's own units.
 */
#define _POSIX_C_SOURCE 200809L
#include "bridgedyn/datadir.h"
#include "bridgedyn/rules.h"

#include "bridgedyn/fileio.h"
#include "bridgedyn/limits.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/sha256.h"
#include "bridgedyn/units.h"

#define RULES_MAX_FILES 64

struct bd_rules {
  size_t n, cap;
  bd_provision *prov;
  size_t n_files;
  char file[RULES_MAX_FILES][256];
  char sha[RULES_MAX_FILES][65];
  char edition[RULES_MAX_FILES][BD_PROV_TEXT];
};

bd_rules *bd_rules_alloc(void) { return calloc(1, sizeof(bd_rules)); }

void bd_rules_free(bd_rules *r) {
  if (!r) return;
  free(r->prov);
  free(r);
}

/* datadir.h: $BRIDGEDYN_RULES, else found relative to the library or the program;
 * when nothing is found, the first place looked in (the loader's message names it). */
const char *bd_rules_default_dir(void) {
  static _Thread_local char dir[BD_DATA_DIR_MAX];
  bd_data_dir("rules", "BRIDGEDYN_RULES", dir, sizeof dir, NULL, 0);
  return dir;
}

size_t bd_rules_count(const bd_rules *r) { return r ? r->n : 0; }
const bd_provision *bd_rules_get(const bd_rules *r, size_t i) {
  return (r && i < r->n) ? &r->prov[i] : NULL;
}
const bd_provision *bd_rules_find(const bd_rules *r, const char *id) {
  if (!r || !id) return NULL;
  for (size_t i = 0; i < r->n; i++)
    if (strcmp(r->prov[i].id, id) == 0) return &r->prov[i];
  return NULL;
}
size_t bd_rules_file_count(const bd_rules *r) { return r ? r->n_files : 0; }
const char *bd_rules_file_name(const bd_rules *r, size_t i) {
  return (r && i < r->n_files) ? r->file[i] : NULL;
}
const char *bd_rules_file_sha256(const bd_rules *r, size_t i) {
  return (r && i < r->n_files) ? r->sha[i] : NULL;
}
const char *bd_rules_file_edition(const bd_rules *r, size_t i) {
  return (r && i < r->n_files) ? r->edition[i] : NULL;
}

/* Child JSON path "base" + suffix into dst (truncated silently: paths are
 * for messages only). */
static void path_join(char *dst, size_t size, const char *base, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void path_join(char *dst, size_t size, const char *base, const char *fmt, ...) {
  int n = snprintf(dst, size, "%s", base);
  if (n < 0 || (size_t)n >= size) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(dst + n, size - (size_t)n, fmt, ap);
  va_end(ap);
}

/* ---- small typed getters that report the JSON path ---- */

static bd_status get_string(const cJSON *obj, const char *key, int required,
                            char *dst, size_t size, const char *path,
                            bd_error *err) {
  const cJSON *it = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (!it) {
    if (!required) return BD_OK;
    return bd_error_set(err, BD_ERR_RULES, path, "missing required key \"%s\" (a string)", key);
  }
  if (!cJSON_IsString(it))
    return bd_error_set(err, BD_ERR_RULES, path, "\"%s\" must be a string", key);
  /* the provision's fields are fixed buffers (provision.h): cut text would
   * change an id, a unit or a citation without a word */
  size_t len = strlen(it->valuestring);
  if (len >= size)
    return bd_error_set(err, BD_ERR_RULES, path,
                        "\"%s\" is longer than %zu characters (got %zu): \"%.40s...\"", key,
                        size - 1, len, it->valuestring);
  snprintf(dst, size, "%s", it->valuestring);
  return BD_OK;
}

/* A member name that becomes a function or parameter name (fixed buffers). */
static bd_status check_name(const char *name, size_t size, const char *what, const char *path,
                            bd_error *err) {
  if (strlen(name) < size) return BD_OK;
  return bd_error_set(err, BD_ERR_RULES, path,
                      "%s name longer than %zu characters (got %zu): \"%.40s...\"", what,
                      size - 1, strlen(name), name);
}

static bd_status get_number(const cJSON *obj, const char *key, double *dst,
                            int *present, const char *path, bd_error *err) {
  const cJSON *it = cJSON_GetObjectItemCaseSensitive(obj, key);
  if (present) *present = it != NULL;
  if (!it) return BD_OK;
  if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble))
    return bd_error_set(err, BD_ERR_RULES, path, "\"%s\" must be a finite number", key);
  *dst = it->valuedouble;
  return BD_OK;
}

static const char *const piece_forms[] = {"constant", "linear", "power", "rational",
                                          "log", "rail", "table"};

static bd_status parse_points(const cJSON *pts, bd_piece *p, const char *path,
                              bd_error *err) {
  int n = cJSON_GetArraySize(pts);
  if (!cJSON_IsArray(pts) || n < 2 || n > BD_PROV_MAX_POINTS)
    return bd_error_set(err, BD_ERR_RULES, path,
                        "\"points\" must be an array of 2 to %d [x, y] pairs",
                        BD_PROV_MAX_POINTS);
  for (int k = 0; k < n; k++) {
    const cJSON *pt = cJSON_GetArrayItem(pts, k);
    const cJSON *x = cJSON_GetArrayItem(pt, 0), *y = cJSON_GetArrayItem(pt, 1);
    if (!cJSON_IsArray(pt) || cJSON_GetArraySize(pt) != 2 || !cJSON_IsNumber(x) ||
        !cJSON_IsNumber(y))
      return bd_error_set(err, BD_ERR_RULES, path, "points[%d] must be [x, y] numbers", k);
    p->px[k] = x->valuedouble;
    p->py[k] = y->valuedouble;
    if (k > 0 && !(p->px[k] > p->px[k - 1]))
      return bd_error_set(err, BD_ERR_RULES, path,
                          "points[%d]: x must increase, got %g after %g", k, p->px[k],
                          p->px[k - 1]);
  }
  p->n_points = (size_t)n;
  return BD_OK;
}

static bd_status parse_piece(const cJSON *js, bd_piece *p, const char *path,
                             bd_error *err) {
  char form[32] = "";
  if (!cJSON_IsObject(js)) return bd_error_set(err, BD_ERR_RULES, path, "a piece must be an object");
  if (get_string(js, "form", 1, form, sizeof form, path, err)) return err->code;
  size_t k = 0;
  while (k < sizeof piece_forms / sizeof piece_forms[0] && strcmp(form, piece_forms[k]) != 0) k++;
  if (k == sizeof piece_forms / sizeof piece_forms[0])
    return bd_error_set(err, BD_ERR_RULES, path,
                        "unknown form \"%s\" (expected constant, linear, power, rational, log, rail or table)",
                        form);
  p->form = (bd_piece_form)k;
  const cJSON *range = cJSON_GetObjectItemCaseSensitive(js, "range");
  if (!cJSON_IsArray(range) || cJSON_GetArraySize(range) != 2 ||
      !cJSON_IsNumber(cJSON_GetArrayItem(range, 0)) || !cJSON_IsNumber(cJSON_GetArrayItem(range, 1)))
    return bd_error_set(err, BD_ERR_RULES, path, "\"range\" must be [x_min, x_max]");
  p->x_min = cJSON_GetArrayItem(range, 0)->valuedouble;
  p->x_max = cJSON_GetArrayItem(range, 1)->valuedouble;
  if (!(p->x_max >= p->x_min))
    return bd_error_set(err, BD_ERR_RULES, path, "range: x_max %g < x_min %g", p->x_max, p->x_min);
  if (get_number(js, "a", &p->a, NULL, path, err) || get_number(js, "b", &p->b, NULL, path, err) ||
      get_number(js, "c", &p->c, NULL, path, err))
    return err->code;
  if (p->form == BD_PIECE_TABLE) {
    char pp[BD_ERROR_WHERE_MAX];
    path_join(pp, sizeof pp, path, ".points");
    return parse_points(cJSON_GetObjectItemCaseSensitive(js, "points"), p, pp, err);
  }
  return BD_OK;
}

/* Scale factor of a code unit: the SI value of "1 <unit>".  "1" and
 * "percent" are handled here (UDUNITS-2 calls the fraction "1"). */
static bd_status unit_scale(const bd_units *u, const char *unit, double *scale,
                            const char *path, bd_error *err) {
  static const char *const dims[] = {"m", "Hz", "s", "N", "Pa", "m/s^2", "1"};
  if (strcmp(unit, "1") == 0 || unit[0] == '\0') { *scale = 1.0; return BD_OK; }
  if (strcmp(unit, "percent") == 0) { *scale = 0.01; return BD_OK; }
  char text[64];
  snprintf(text, sizeof text, "1 %s", unit);
  for (size_t k = 0; k < sizeof dims / sizeof dims[0]; k++) {
    bd_error tmp;
    bd_error_init(&tmp);
    if (bd_units_to_si(u, text, dims[k], scale, path, &tmp) == BD_OK) return BD_OK;
  }
  return bd_error_set(err, BD_ERR_RULES, path, "unit \"%s\" is not known", unit);
}

static bd_status parse_function(const cJSON *js, bd_function *f, const bd_units *u,
                                const char *path, bd_error *err) {
  char unit[32] = "1", out[32] = "1";
  if (!cJSON_IsObject(js)) return bd_error_set(err, BD_ERR_RULES, path, "a function must be an object");
  if (get_string(js, "variable", 1, f->var_name, sizeof f->var_name, path, err) ||
      get_string(js, "unit", 1, unit, sizeof unit, path, err) ||
      get_string(js, "result_unit", 1, out, sizeof out, path, err))
    return err->code;
  snprintf(f->var_unit, sizeof f->var_unit, "%s", unit);
  snprintf(f->out_unit, sizeof f->out_unit, "%s", out);
  if (unit_scale(u, unit, &f->var_scale, path, err) || unit_scale(u, out, &f->out_scale, path, err))
    return err->code;
  if (get_number(js, "min", &f->y_min, &f->has_min, path, err) ||
      get_number(js, "max", &f->y_max, &f->has_max, path, err))
    return err->code;
  const cJSON *ex = cJSON_GetObjectItemCaseSensitive(js, "extrapolate");
  f->extrapolate = cJSON_IsTrue(ex);
  const cJSON *pieces = cJSON_GetObjectItemCaseSensitive(js, "pieces");
  int n = cJSON_GetArraySize(pieces);
  if (!cJSON_IsArray(pieces) || n < 1 || n > BD_PROV_MAX_PIECES)
    return bd_error_set(err, BD_ERR_RULES, path, "\"pieces\" must be an array of 1 to %d pieces",
                        BD_PROV_MAX_PIECES);
  for (int k = 0; k < n; k++) {
    char pp[BD_ERROR_WHERE_MAX];
    path_join(pp, sizeof pp, path, ".pieces[%d]", k);
    if (parse_piece(cJSON_GetArrayItem(pieces, k), &f->piece[k], pp, err)) return err->code;
  }
  f->n_pieces = (size_t)n;
  return BD_OK;
}

static bd_status parse_functions_and_params(const cJSON *js, bd_provision *p,
                                            const bd_units *u, const char *path,
                                            bd_error *err) {
  const cJSON *fns = cJSON_GetObjectItemCaseSensitive(js, "functions");
  const cJSON *it;
  if (fns) {
    if (!cJSON_IsObject(fns)) return bd_error_set(err, BD_ERR_RULES, path, "\"functions\" must be an object");
    cJSON_ArrayForEach(it, fns) {
      char fp[BD_ERROR_WHERE_MAX];
      path_join(fp, sizeof fp, path, ".functions.%s", it->string);
      if (p->n_functions == BD_PROV_MAX_FUNCTIONS)
        return bd_error_set(err, BD_ERR_RULES, fp, "more than %d functions", BD_PROV_MAX_FUNCTIONS);
      bd_function *f = &p->function[p->n_functions++];
      if (check_name(it->string, sizeof f->name, "a function", fp, err)) return err->code;
      snprintf(f->name, sizeof f->name, "%s", it->string);
      if (parse_function(it, f, u, fp, err)) return err->code;
    }
  }
  const cJSON *par = cJSON_GetObjectItemCaseSensitive(js, "parameters");
  if (!par) return BD_OK;
  if (!cJSON_IsObject(par)) return bd_error_set(err, BD_ERR_RULES, path, "\"parameters\" must be an object");
  cJSON_ArrayForEach(it, par) {
    char pp[BD_ERROR_WHERE_MAX];
    path_join(pp, sizeof pp, path, ".parameters.%s", it->string);
    if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble))
      return bd_error_set(err, BD_ERR_RULES, pp, "a parameter must be a finite number");
    if (p->n_params == BD_PROV_MAX_PARAMS)
      return bd_error_set(err, BD_ERR_RULES, pp, "more than %d parameters", BD_PROV_MAX_PARAMS);
    if (check_name(it->string, sizeof p->param_name[0], "a parameter", pp, err)) return err->code;
    snprintf(p->param_name[p->n_params], sizeof p->param_name[0], "%s", it->string);
    p->param_value[p->n_params++] = it->valuedouble;
  }
  return BD_OK;
}

static bd_status parse_provision(const cJSON *js, bd_provision *p, const char *code,
                                 const char *short_name, const char *edition, const bd_units *u,
                                 const char *path, bd_error *err) {
  memset(p, 0, sizeof *p);
  snprintf(p->code, sizeof p->code, "%s", code);
  snprintf(p->short_name, sizeof p->short_name, "%s", short_name);
  snprintf(p->edition, sizeof p->edition, "%s", edition);
  if (!cJSON_IsObject(js)) return bd_error_set(err, BD_ERR_RULES, path, "a provision must be an object");
  if (get_string(js, "id", 1, p->id, sizeof p->id, path, err) ||
      get_string(js, "clause", 1, p->clause, sizeof p->clause, path, err) ||
      get_string(js, "status", 1, p->status, sizeof p->status, path, err) ||
      get_string(js, "quantity", 1, p->quantity, sizeof p->quantity, path, err) ||
      get_string(js, "applies_to", 1, p->applies_to, sizeof p->applies_to, path, err) ||
      get_string(js, "note", 1, p->note, sizeof p->note, path, err))
    return err->code;
  if (strcmp(p->status, "verified") != 0 && strcmp(p->status, "reported") != 0 &&
      strcmp(p->status, "to-verify") != 0)
    return bd_error_set(err, BD_ERR_RULES, path,
                        "status must be \"verified\", \"reported\" or \"to-verify\", got \"%s\"",
                        p->status);
  return parse_functions_and_params(js, p, u, path, err);
}

static bd_status append(bd_rules *r, const bd_provision *p, const char *path, bd_error *err) {
  if (bd_rules_find(r, p->id))
    return bd_error_set(err, BD_ERR_RULES, path, "duplicate provision id \"%s\"", p->id);
  if (r->n == r->cap) {
    size_t cap = r->cap ? 2 * r->cap : 32;
    bd_provision *np = realloc(r->prov, cap * sizeof *np);
    if (!np) return bd_error_set(err, BD_ERR_NOMEM, path, "out of memory");
    r->prov = np;
    r->cap = cap;
  }
  r->prov[r->n++] = *p;
  return BD_OK;
}

static bd_status parse_document(bd_rules *r, const cJSON *root, const char *name,
                                const bd_units *u, bd_error *err) {
  char code[BD_PROV_TEXT] = "", edition[BD_PROV_TEXT] = "", short_name[32] = "";
  if (!cJSON_IsObject(root)) return bd_error_set(err, BD_ERR_RULES, "$", "a rules file must be a JSON object");
  if (strlen(name) >= sizeof r->file[0]) /* the results name each provision's file */
    return bd_error_set(err, BD_ERR_RULES, "$", "the rules file name is longer than %zu characters",
                        sizeof r->file[0] - 1);
  if (get_string(root, "code", 1, code, sizeof code, "$", err) ||
      get_string(root, "edition", 1, edition, sizeof edition, "$", err) ||
      get_string(root, "short_name", 0, short_name, sizeof short_name, "$", err))
    return err->code;
  if (r->n_files < RULES_MAX_FILES) {
    snprintf(r->file[r->n_files], sizeof r->file[0], "%s", name);
    snprintf(r->edition[r->n_files], sizeof r->edition[0], "%s", edition);
  }
  const cJSON *provs = cJSON_GetObjectItemCaseSensitive(root, "provisions");
  if (!cJSON_IsArray(provs)) return bd_error_set(err, BD_ERR_RULES, "$", "\"provisions\" must be an array");
  for (int k = 0; k < cJSON_GetArraySize(provs); k++) {
    char path[64];
    snprintf(path, sizeof path, "$.provisions[%d]", k);
    bd_provision p;
    if (parse_provision(cJSON_GetArrayItem(provs, k), &p, code, short_name, edition, u, path, err) ||
        append(r, &p, path, err))
      return err->code;
    snprintf(r->prov[r->n - 1].file, sizeof p.file, "%s", name);
  }
  return BD_OK;
}

static bd_status rules_parse(bd_rules *r, const char *text, const char *name,
                             const bd_units *units, bd_error *err) {
  cJSON *root = cJSON_Parse(text);
  if (!root) {
    bd_error_set_file(err, name);
    return bd_error_set(err, BD_ERR_RULES, "$", "not valid JSON near \"%.30s\"",
                        cJSON_GetErrorPtr() ? cJSON_GetErrorPtr() : "");
  }
  bd_units *own = units ? NULL : bd_units_alloc(err);
  const bd_units *u = units ? units : own;
  bd_status st = u ? parse_document(r, root, name, u, err) : err->code;
  if (st == BD_OK && r->n_files < RULES_MAX_FILES)
    bd_sha256_hex(text, strlen(text), r->sha[r->n_files]);
  if (st == BD_OK) r->n_files++;
  else bd_error_set_file(err, name);
  bd_units_free(own);
  cJSON_Delete(root);
  return st;
}

bd_status bd_rules_parse(bd_rules *r, const char *text, const char *name, bd_error *err) {
  return rules_parse(r, text, name, NULL, err);
}

bd_status bd_rules_parse_units(bd_rules *r, const char *text, const char *name,
                               const bd_units *units, bd_error *err) {
  return rules_parse(r, text, name, units, err);
}

typedef struct {
  bd_rules *r;
  const bd_units *units;
} rules_load_ctx;

/* One rules file of bd_rules_load_units (bd_file_each_json, whose reads are
 * bounded, non-blocking, regular files only: a directory or FIFO named
 * *.json, or a huge file, is refused with the reason before any
 * allocation): valid UTF-8, then parsed. */
static bd_status rules_file(void *ctx, const char *text, size_t n, const char *rel,
                            const char *path, bd_error *err) {
  rules_load_ctx *c = ctx;
  bd_status st = bd_utf8_check_file(text, n, path, BD_ERR_RULES, err);
  return st == BD_OK ? rules_parse(c->r, text, rel, c->units, err) : st;
}

bd_status bd_rules_load(const char *dir, bd_rules **out, bd_error *err) {
  bd_units *u = bd_units_alloc(err);
  if (!u) return err ? err->code : BD_ERR_IO;
  bd_status st = bd_rules_load_units(dir, u, out, err);
  bd_units_free(u);
  return st;
}

bd_status bd_rules_load_units(const char *dir, const bd_units *units, bd_rules **out,
                              bd_error *err) {
  bd_rules *r = bd_rules_alloc();
  if (!r) return bd_error_set(err, BD_ERR_NOMEM, "bd_rules_load", "out of memory");
  rules_load_ctx c = {r, units};
  bd_status st = bd_file_each_json(dir, "codes", "rules", RULES_MAX_FILES, BD_RULES_MAX_BYTES,
                                   "rules file", BD_ERR_RULES, rules_file, &c, err);
  if (st != BD_OK) {
    bd_rules_free(r);
    return st;
  }
  *out = r;
  return BD_OK;
}
