/* fatigue_io.c - read the S-N curve families of rules/fatigue/NAME.json into
 * bd_sn_curve records (format: fatigue_io.h, rules/README.md).  Stresses go
 * through bd_units ("71 MPa", "24 ksi"); a detail constant A in
 * stress_unit^m becomes the reference stress (A / N_ref)^(1/m) [Pa]. */
#define _POSIX_C_SOURCE 200809L
#include "bridgedyn/fatigue_io.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/fileio.h"
#include "bridgedyn/sha256.h"
#include "bridgedyn/units.h"

#define SN_MAX_FILES 32
#define SN_MAX_BYTES (1u << 20)

struct bd_sn_set {
  size_t n, cap;
  bd_sn_curve *c;
  size_t n_files;
  char file[SN_MAX_FILES][256];
  char sha[SN_MAX_FILES][65];
};

bd_sn_set *bd_sn_alloc(void) { return calloc(1, sizeof(bd_sn_set)); }

void bd_sn_free(bd_sn_set *s) {
  if (!s) return;
  free(s->c);
  free(s);
}

size_t bd_sn_count(const bd_sn_set *s) { return s ? s->n : 0; }
const bd_sn_curve *bd_sn_get(const bd_sn_set *s, size_t i) {
  return (s && i < s->n) ? &s->c[i] : NULL;
}
const bd_sn_curve *bd_sn_find(const bd_sn_set *s, const char *id) {
  for (size_t i = 0; s && id && i < s->n; i++)
    if (strcmp(s->c[i].id, id) == 0) return &s->c[i];
  return NULL;
}
size_t bd_sn_file_count(const bd_sn_set *s) { return s ? s->n_files : 0; }
const char *bd_sn_file_name(const bd_sn_set *s, size_t i) {
  return (s && i < s->n_files) ? s->file[i] : NULL;
}
const char *bd_sn_file_sha256(const bd_sn_set *s, size_t i) {
  return (s && i < s->n_files) ? s->sha[i] : NULL;
}

typedef struct {
  const bd_units *u;
  bd_error *err;
} sn_ctx;

static bd_status text_member(sn_ctx *c, const cJSON *o, const char *key, int required,
                             char *dst, size_t size, const char *path) {
  const cJSON *it = cJSON_GetObjectItemCaseSensitive(o, key);
  if (!it && !required) return BD_OK;
  if (!cJSON_IsString(it))
    return bd_error_set(c->err, BD_ERR_RULES, path, "\"%s\" must be %sa string", key,
                        it ? "" : "given, as ");
  if (!dst) return BD_OK; /* read for its type only (a note) */
  /* a cut id, unit or status would change the curve without a word (rules.c) */
  size_t len = strlen(it->valuestring);
  if (len >= size)
    return bd_error_set(c->err, BD_ERR_RULES, path,
                        "\"%s\" is longer than %zu characters (got %zu): \"%.40s...\"", key,
                        size - 1, len, it->valuestring);
  snprintf(dst, size, "%s", it->valuestring);
  return BD_OK;
}

/* A positive finite number; *present = 0 when absent and not required. */
static bd_status number_member(sn_ctx *c, const cJSON *o, const char *key, int required,
                               double *dst, int *present, const char *path) {
  const cJSON *it = cJSON_GetObjectItemCaseSensitive(o, key);
  if (present) *present = it != NULL;
  if (!it && !required) return BD_OK;
  if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble) || !(it->valuedouble > 0.0))
    return bd_error_set(c->err, BD_ERR_RULES, path, "\"%s\" must be %sa positive number", key,
                        it ? "" : "given, as ");
  *dst = it->valuedouble;
  return BD_OK;
}

static bd_status stress_member(sn_ctx *c, const cJSON *o, const char *key, double *dst,
                               int *present, const char *path) {
  const cJSON *it = cJSON_GetObjectItemCaseSensitive(o, key);
  *present = it != NULL;
  if (!it) return BD_OK;
  char where[BD_ERROR_WHERE_MAX];
  snprintf(where, sizeof where, "%s.%s", path, key);
  if (!cJSON_IsString(it))
    return bd_error_set(c->err, BD_ERR_RULES, where, "must be a stress \"value unit\" (\"71 MPa\")");
  bd_status st = bd_units_to_si(c->u, it->valuestring, "Pa", dst, where, c->err);
  if (st != BD_OK) c->err->code = BD_ERR_RULES;
  return st == BD_OK ? BD_OK : BD_ERR_RULES;
}

static bd_status parse_segments(sn_ctx *c, const cJSON *fam, const char *path, bd_sn_curve *t) {
  const cJSON *segs = cJSON_GetObjectItemCaseSensitive(fam, "segments");
  int n = cJSON_IsArray(segs) ? cJSON_GetArraySize(segs) : -1;
  if (n < 1 || n > BD_SN_MAX_SEGMENTS)
    return bd_error_set(c->err, BD_ERR_RULES, path,
                        "\"segments\" must be an array of 1 to %d objects", BD_SN_MAX_SEGMENTS);
  t->n_segments = (size_t)n;
  for (int k = 0; k < n; k++) {
    char p[BD_ERROR_WHERE_MAX];
    snprintf(p, sizeof p, "%s.segments[%d]", path, k);
    const cJSON *s = cJSON_GetArrayItem(segs, k);
    int has_end = 0;
    t->n_end[k] = INFINITY;
    if (number_member(c, s, "slope", 1, &t->slope[k], NULL, p) ||
        number_member(c, s, "to_cycles", 0, &t->n_end[k], &has_end, p))
      return BD_ERR_RULES;
    if (!has_end && k + 1 < n)
      return bd_error_set(c->err, BD_ERR_RULES, p, "only the last segment may omit \"to_cycles\"");
  }
  char beyond[16] = "";
  if (text_member(c, fam, "beyond_last", 1, beyond, sizeof beyond, path)) return BD_ERR_RULES;
  if (strcmp(beyond, "cutoff") != 0 && strcmp(beyond, "continue") != 0)
    return bd_error_set(c->err, BD_ERR_RULES, path,
                        "\"beyond_last\" must be \"cutoff\" or \"continue\", got \"%s\"", beyond);
  t->cutoff = strcmp(beyond, "cutoff") == 0;
  return BD_OK;
}

static bd_status append(bd_sn_set *s, const bd_sn_curve *t, bd_error *err) {
  if (s->n == s->cap) {
    size_t cap = s->cap ? 2 * s->cap : 32;
    bd_sn_curve *c = realloc(s->c, cap * sizeof *c);
    if (!c) return bd_error_set(err, BD_ERR_NOMEM, "bd_sn_parse", "out of memory");
    s->c = c;
    s->cap = cap;
  }
  s->c[s->n++] = *t;
  return BD_OK;
}

static bd_status parse_category(sn_ctx *c, const cJSON *cat, const char *path,
                                const char *stress_unit, bd_sn_curve *t, double threshold_cycles) {
  char name[32] = "";
  if (text_member(c, cat, "name", 1, name, sizeof name, path)) return BD_ERR_RULES;
  snprintf(t->category, sizeof t->category, "%s", name);
  size_t nf = strlen(t->family), nn = strlen(name);
  if (nf + 1 + nn >= sizeof t->id)
    return bd_error_set(c->err, BD_ERR_RULES, path,
                        "the curve id \"%.40s.%s\" is longer than %zu characters", t->family,
                        name, sizeof t->id - 1);
  memcpy(t->id, t->family, nf); /* FAMILY.CATEGORY, whole (checked above) */
  t->id[nf] = '.';
  memcpy(t->id + nf + 1, name, nn + 1);
  int has_range = 0, has_const = 0, has_thr = 0;
  double A = 0.0;
  if (stress_member(c, cat, "stress_range", &t->delta_ref, &has_range, path) ||
      number_member(c, cat, "detail_constant", 0, &A, &has_const, path) ||
      stress_member(c, cat, "threshold", &t->threshold, &has_thr, path))
    return BD_ERR_RULES;
  if (has_range == has_const)
    return bd_error_set(c->err, BD_ERR_RULES, path,
                        "give one of \"stress_range\" and \"detail_constant\"");
  if (has_const) {
    if (!stress_unit[0])
      return bd_error_set(c->err, BD_ERR_RULES, path,
                          "\"detail_constant\" needs the family's \"stress_unit\"");
    char one[48];
    double unit_pa = 0.0;
    snprintf(one, sizeof one, "1 %s", stress_unit);
    if (bd_units_to_si(c->u, one, "Pa", &unit_pa, path, c->err) != BD_OK) {
      c->err->code = BD_ERR_RULES;
      return BD_ERR_RULES;
    }
    /* N = A / S^m on the first segment: S at N_ref in stress_unit, then Pa */
    t->delta_ref = pow(A / t->n_ref, 1.0 / t->slope[0]) * unit_pa;
  }
  if (!has_thr) t->threshold = threshold_cycles > 0.0 ? bd_sn_stress(t, threshold_cycles) : 0.0;
  return bd_sn_check(t, path, c->err);
}

static bd_status parse_family(sn_ctx *c, bd_sn_set *s, const cJSON *fam, const char *path,
                              const char *code, const char *edition) {
  bd_sn_curve t;
  memset(&t, 0, sizeof t);
  snprintf(t.code, sizeof t.code, "%s", code);
  snprintf(t.edition, sizeof t.edition, "%s", edition);
  char stress_unit[32] = "";
  double thr_cycles = 0.0;
  if (text_member(c, fam, "id", 1, t.family, sizeof t.family, path) ||
      text_member(c, fam, "clause", 1, t.clause, sizeof t.clause, path) ||
      text_member(c, fam, "status", 1, t.status, sizeof t.status, path) ||
      text_member(c, fam, "status_note", 0, NULL, 0, path) ||
      text_member(c, fam, "note", 1, NULL, 0, path) ||
      text_member(c, fam, "stress_unit", 0, stress_unit, sizeof stress_unit, path) ||
      number_member(c, fam, "reference_cycles", 1, &t.n_ref, NULL, path) ||
      number_member(c, fam, "threshold_cycles", 0, &thr_cycles, NULL, path) ||
      parse_segments(c, fam, path, &t))
    return BD_ERR_RULES;
  if (strcmp(t.status, "verified") != 0 && strcmp(t.status, "reported") != 0 &&
      strcmp(t.status, "to-verify") != 0)
    return bd_error_set(c->err, BD_ERR_RULES, path,
                        "\"status\" must be \"verified\", \"reported\" or \"to-verify\", got \"%s\"",
                        t.status);
  const cJSON *cats = cJSON_GetObjectItemCaseSensitive(fam, "categories");
  if (!cJSON_IsArray(cats) || cJSON_GetArraySize(cats) < 1)
    return bd_error_set(c->err, BD_ERR_RULES, path, "\"categories\" must be a non-empty array");
  for (int k = 0; k < cJSON_GetArraySize(cats); k++) {
    char p[BD_ERROR_WHERE_MAX];
    snprintf(p, sizeof p, "%s.categories[%d]", path, k);
    bd_sn_curve cv = t;
    if (parse_category(c, cJSON_GetArrayItem(cats, k), p, stress_unit, &cv, thr_cycles))
      return c->err->code;
    if (bd_sn_find(s, cv.id))
      return bd_error_set(c->err, BD_ERR_RULES, p, "duplicate curve id \"%s\"", cv.id);
    if (append(s, &cv, c->err)) return c->err->code;
  }
  return BD_OK;
}

bd_status bd_sn_parse(bd_sn_set *s, const char *text, const char *name, bd_error *err) {
  cJSON *root = cJSON_Parse(text);
  bd_units *u = root ? bd_units_alloc(err) : NULL;
  sn_ctx c = {u, err};
  bd_status st = BD_OK;
  char code[BD_SN_TEXT] = "", edition[32] = "";
  if (!root) {
    st = bd_error_set(err, BD_ERR_RULES, "$", "not valid JSON near \"%.30s\"",
                      cJSON_GetErrorPtr() ? cJSON_GetErrorPtr() : "");
  } else if (!u) {
    st = err->code;
  } else if (text_member(&c, root, "code", 1, code, sizeof code, "$") ||
             text_member(&c, root, "edition", 1, edition, sizeof edition, "$")) {
    st = BD_ERR_RULES;
  }
  const cJSON *fams = root ? cJSON_GetObjectItemCaseSensitive(root, "families") : NULL;
  if (st == BD_OK && !cJSON_IsArray(fams))
    st = bd_error_set(err, BD_ERR_RULES, "$", "\"families\" must be an array");
  for (int k = 0; st == BD_OK && k < cJSON_GetArraySize(fams); k++) {
    char p[64];
    snprintf(p, sizeof p, "$.families[%d]", k);
    st = parse_family(&c, s, cJSON_GetArrayItem(fams, k), p, code, edition);
  }
  if (st == BD_OK && s->n_files < SN_MAX_FILES) {
    snprintf(s->file[s->n_files], sizeof s->file[0], "%s", name ? name : "");
    bd_sha256_hex(text, strlen(text), s->sha[s->n_files]);
    s->n_files++;
  }
  if (st != BD_OK) bd_error_set_file(err, name);
  bd_units_free(u);
  cJSON_Delete(root);
  return st;
}

/* One S-N file of bd_sn_load (bd_file_each_json). */
static bd_status sn_file(void *ctx, const char *text, size_t n, const char *rel,
                         const char *path, bd_error *err) {
  (void)n;
  (void)path;
  return bd_sn_parse(ctx, text, rel, err);
}

bd_status bd_sn_load(const char *dir, bd_sn_set **out, bd_error *err) {
  bd_sn_set *s = bd_sn_alloc();
  if (!s) return bd_error_set(err, BD_ERR_NOMEM, "bd_sn_load", "out of memory");
  bd_status st = bd_file_each_json(dir, "fatigue", "S-N curve", SN_MAX_FILES, SN_MAX_BYTES,
                                   "S-N curve file", BD_ERR_RULES, sn_file, s, err);
  if (st == BD_ERR_IO && err) err->code = st = BD_ERR_RULES; /* an unreadable rules file */
  if (st != BD_OK) {
    bd_sn_free(s);
    return st;
  }
  *out = s;
  return BD_OK;
}
