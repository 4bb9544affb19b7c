/* bridgedyn/influence.h - exact static influence lines and static extremes.
 *
 * For a set of sections x_s, the static response R(x_s; a) to a unit downward
 * force at position a, for any support layout (continuous spans included).
 * Method: the Hermite-cubic FE stiffness of bd_bridge with a node at every
 * section and support; nodal displacements of a Hermite mesh are exact for
 * Euler-Bernoulli beams, element end forces give exact moments and shears, and
 * by Maxwell-Betti reciprocity each influence line is a cubic in a between
 * nodes, so Hermite interpolation in a (values from unit forces, slopes from
 * unit couples) is exact everywhere, not only at nodes.
 *
 * Units per unit force: deflection [m/N], moment [N m/N], shear [N/N],
 * reaction [N/N] (reaction at support index k, positive upward).
 * Sign conventions as in bridge.h.  For shear at a section the force exactly at
 * the section is taken as just to its RIGHT (V(x+) convention is a choice:
 * it is documented in the output).
 */
#ifndef BRIDGEDYN_INFLUENCE_H
#define BRIDGEDYN_INFLUENCE_H

#include <stddef.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  BD_RESP_DEFLECTION = 0,
  BD_RESP_MOMENT = 1,
  BD_RESP_SHEAR = 2,
  BD_RESP_REACTION = 3 /* "section" is a support index, not a position */
} bd_response_kind;

typedef struct bd_influence bd_influence;

/* Influence lines of `kind` at the n sections x[] (for BD_RESP_REACTION, x[]
 * holds support indices as doubles).  elements_per_span: mesh density between
 * the forced nodes (default 40 when 0).  *out owned by caller. */
bd_status bd_influence_alloc(const bd_bridge *b, bd_response_kind kind,
                             const double *x, size_t n,
                             size_t elements_per_span, bd_influence **out,
                             bd_error *err);
void bd_influence_free(bd_influence *il);

size_t bd_influence_count(const bd_influence *il);
double bd_influence_section(const bd_influence *il, size_t s); /* x_s [m] */
bd_response_kind bd_influence_kind(const bd_influence *il);

/* R(x_s; a): response at section s to a unit downward force at a [m];
 * 0 for a outside [0, length]. */
double bd_influence_eval(const bd_influence *il, size_t s, double a);
/* R(x_s; a) for every section s into out[bd_influence_count(il)] (the same
 * values as bd_influence_eval, one element search for all); no allocation. */
void bd_influence_eval_all(const bd_influence *il, double a, double *out);
/* The same values; *hint (any value on entry) is the mesh element where the
 * search starts and gets the element of a: a position that moved little
 * since the last call is found in a few comparisons.  No allocation. */
void bd_influence_eval_all_from(const bd_influence *il, double a, double *out, size_t *hint);

/* A vehicle as point forces: force[j] [N] downward at offset[j] [m] behind the
 * front axle (offset[0] usually 0, offsets >= 0). */
typedef struct {
  double max;       /* largest response over all positions [unit of R * N] */
  double front_max; /* front-axle position at the max [m] (may be < 0 or > L) */
  double min;       /* most negative response (hogging, negative shear) */
  double front_min;
} bd_extreme;

/* Extreme static response at section s as the vehicle travels over the whole
 * bridge, from front axle at 0 until the last axle leaves.  Scans positions at
 * a step of at most `step` [m] (default L/2000 when 0) and, exactly, every
 * position where an axle stands on an influence-line node. */
bd_extreme bd_influence_extreme(const bd_influence *il, size_t s,
                                const double *force, const double *offset,
                                size_t n_axles, double step);
/* bd_influence_extreme at the n sections s0 .. s0 + n - 1 into out[n]: the
 * same results bit for bit, the positions common to all sections evaluated
 * once for all of them (one element search per axle); no allocation.
 * Sections out of range: every out[] is zero. */
void bd_influence_extremes(const bd_influence *il, size_t s0, size_t n, const double *force,
                           const double *offset, size_t n_axles, double step,
                           bd_extreme *out);

#ifdef __cplusplus
}
#endif

#endif
