/* provision.c - evaluation of design-code provisions held as data.
 *
 * The numbers live in rules/codes/NAME.json (loaded by src/io/rules.c); this file
 * only evaluates the closed-form pieces listed in provision.h.  Piece ranges
 * are inclusive; where two pieces share an end point the first listed wins,
 * which is how the codes state their branches ("for f <= 1 Hz ...").
 */
#include "bridgedyn/provision.h"

#include <math.h>
#include <string.h>

#define NOT_A_NUMBER ((double)NAN) /* NAN itself is a float constant */

static double table_eval(const bd_piece *p, double x) {
  if (p->n_points == 0) return NOT_A_NUMBER;
  if (x <= p->px[0]) return p->py[0];
  for (size_t k = 1; k < p->n_points; k++) {
    if (x <= p->px[k]) {
      double t = (x - p->px[k - 1]) / (p->px[k] - p->px[k - 1]);
      return p->py[k - 1] + t * (p->py[k] - p->py[k - 1]);
    }
  }
  return p->py[p->n_points - 1];
}

static double piece_eval(const bd_piece *p, double x) {
  switch (p->form) {
    case BD_PIECE_CONSTANT: return p->a;
    case BD_PIECE_LINEAR: return p->a + p->b * x;
    case BD_PIECE_POWER: return x > 0.0 ? p->a * pow(x, p->b) : NOT_A_NUMBER;
    case BD_PIECE_RATIONAL: return p->a / (x + p->b);
    case BD_PIECE_LOG: return x > 0.0 ? p->a * log(x) + p->b : NOT_A_NUMBER;
    case BD_PIECE_RAIL: return x > 0.0 ? p->a / (sqrt(x) - p->b) + p->c : NOT_A_NUMBER;
    case BD_PIECE_TABLE: return table_eval(p, x);
  }
  return NOT_A_NUMBER;
}

/* The piece whose range holds x, or with extrapolation the nearest one. */
static const bd_piece *find_piece(const bd_function *f, double x) {
  for (size_t k = 0; k < f->n_pieces; k++)
    if (x >= f->piece[k].x_min && x <= f->piece[k].x_max) return &f->piece[k];
  if (!f->extrapolate || f->n_pieces == 0) return NULL;
  const bd_piece *best = &f->piece[0];
  double dbest = INFINITY;
  for (size_t k = 0; k < f->n_pieces; k++) {
    double d = x < f->piece[k].x_min ? f->piece[k].x_min - x : x - f->piece[k].x_max;
    if (d < dbest) {
      dbest = d;
      best = &f->piece[k];
    }
  }
  return best;
}

double bd_function_eval(const bd_function *f, double x, int *in_range) {
  if (in_range) *in_range = 1;
  if (!f || !isfinite(x)) {
    if (in_range) *in_range = 0;
    return NOT_A_NUMBER;
  }
  const bd_piece *p = find_piece(f, x);
  if (!p) {
    if (in_range) *in_range = 0;
    return NOT_A_NUMBER;
  }
  if (in_range && (x < p->x_min || x > p->x_max)) *in_range = 0;
  double y = piece_eval(p, x);
  if (f->has_min && y < f->y_min) y = f->y_min;
  if (f->has_max && y > f->y_max) y = f->y_max;
  return y;
}

double bd_function_eval_si(const bd_function *f, double x_si, int *in_range) {
  if (!f) return NOT_A_NUMBER;
  double vs = f->var_scale > 0.0 ? f->var_scale : 1.0;
  double os = f->out_scale > 0.0 ? f->out_scale : 1.0;
  return bd_function_eval(f, x_si / vs, in_range) * os;
}

const bd_function *bd_provision_function(const bd_provision *p, const char *name) {
  if (!p || !name) return NULL;
  for (size_t k = 0; k < p->n_functions; k++)
    if (strcmp(p->function[k].name, name) == 0) return &p->function[k];
  return NULL;
}

int bd_provision_param(const bd_provision *p, const char *name, double *value) {
  if (!p || !name) return 0;
  for (size_t k = 0; k < p->n_params; k++) {
    if (strcmp(p->param_name[k], name) == 0) {
      if (value) *value = p->param_value[k];
      return 1;
    }
  }
  return 0;
}

int bd_provision_is_verified(const bd_provision *p) {
  return p && strcmp(p->status, "verified") == 0;
}
