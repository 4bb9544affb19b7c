/* bridgedyn/provision.h - design-code provisions as data.
 *
 * C holds the algorithms, rules/ holds the numbers.  A provision
 * (one entry of a rules/codes/NAME.json file, loaded by the io layer with
 * bd_rules_load) carries its metadata (stable id, code, edition, clause,
 * status, what it applies to) and any number of NAMED one-variable functions,
 * each a list of pieces over ranges of the variable, plus named scalar
 * parameters.  Pieces are simple closed forms:
 *
 *   constant  y = a
 *   linear    y = a + b x
 *   power     y = a x^b
 *   rational  y = a / (x + b)
 *   log       y = a ln(x) + b
 *   rail      y = a / (sqrt(x) - b) + c           (EN 1991-2 6.4.5.2 form)
 *   table     y linearly interpolated in points (x_k, y_k)
 *
 * then clamped to [y_min, y_max] when those are given.  The variable and the
 * result are in the code's own units (ft, m, Hz, mm, percent ...): the caller
 * converts SI values with var_scale (SI value of one code unit: 0.3048 for ft)
 * and out_scale (0.01 for percent), see bd_function_eval_si().
 */
#ifndef BRIDGEDYN_PROVISION_H
#define BRIDGEDYN_PROVISION_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Text sizes with the NUL; the rules reader refuses a longer text (rules.h)
 * instead of cutting it (method-1959.traffic's note has 1715 characters). */
#define BD_PROV_TEXT 160
#define BD_PROV_NOTE 4096
#define BD_PROV_MAX_PIECES 8
#define BD_PROV_MAX_POINTS 16
#define BD_PROV_MAX_FUNCTIONS 6
#define BD_PROV_MAX_PARAMS 16

typedef enum {
  BD_PIECE_CONSTANT = 0,
  BD_PIECE_LINEAR,
  BD_PIECE_POWER,
  BD_PIECE_RATIONAL,
  BD_PIECE_LOG,
  BD_PIECE_RAIL,
  BD_PIECE_TABLE
} bd_piece_form;

typedef struct {
  bd_piece_form form;
  double x_min, x_max; /* range of the variable, code units (inclusive) */
  double a, b, c;
  size_t n_points;
  double px[BD_PROV_MAX_POINTS], py[BD_PROV_MAX_POINTS];
} bd_piece;

typedef struct {
  char name[48];              /* "I", "upper", "lower", "dla" ... */
  char var_name[32];          /* "L", "f", "D" ... */
  char var_unit[32];          /* as in the code: "ft", "m", "Hz", "mm" */
  double var_scale;           /* SI value of one var_unit */
  char out_unit[32];          /* "1", "percent", "Hz" */
  double out_scale;           /* SI (or fraction) value of one out_unit */
  size_t n_pieces;
  bd_piece piece[BD_PROV_MAX_PIECES];
  int has_min, has_max;
  double y_min, y_max;        /* clamp, out units */
  int extrapolate;            /* 1: nearest piece outside all ranges; 0: out of range */
} bd_function;

typedef struct {
  char id[64];                /* stable id, e.g. "aasho.impact" */
  char code[BD_PROV_TEXT];    /* "AASHO Standard Specifications" */
  char short_name[32];        /* the code's short name for chart labels ("AASHTO LRFD");
                                 the rules file's optional "short_name", else "" */
  char edition[BD_PROV_TEXT];
  char clause[BD_PROV_TEXT];
  char status[16];            /* "verified" (code text read) | "reported" (a published
                                 implementation, textbook or paper states it) | "to-verify" */
  char quantity[32];          /* the code's own quantity: "I", "IM", "DLA", "mu", "phi" */
  char applies_to[BD_PROV_TEXT];
  char note[BD_PROV_NOTE];
  size_t n_functions;
  bd_function function[BD_PROV_MAX_FUNCTIONS];
  size_t n_params;
  char param_name[BD_PROV_MAX_PARAMS][48];
  double param_value[BD_PROV_MAX_PARAMS];
  char file[256];             /* rules file it came from */
} bd_provision;

/* Evaluate in code units.  *in_range (may be NULL) is set to 0 when x lies
 * outside every piece and the function does not extrapolate (result NaN). */
double bd_function_eval(const bd_function *f, double x, int *in_range);

/* Evaluate with x in SI, result as a plain fraction/SI (x / var_scale in,
 * y * out_scale out). */
double bd_function_eval_si(const bd_function *f, double x_si, int *in_range);

const bd_function *bd_provision_function(const bd_provision *p, const char *name);
/* Named parameter; returns 0 and leaves *value unchanged when absent. */
int bd_provision_param(const bd_provision *p, const char *name, double *value);
int bd_provision_is_verified(const bd_provision *p);

#ifdef __cplusplus
}
#endif

#endif
