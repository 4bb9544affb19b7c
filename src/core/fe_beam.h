/* fe_beam.h - private: the Hermite-cubic Euler-Bernoulli beam element and the
 * mesh shared by modes.c and influence.c (not part of the public API).
 *
 * DOFs: node i carries w_i (deflection, positive downward) at 2i and
 * theta_i = dw/dx at 2i + 1.  Local element DOF order (w1, theta1, w2, theta2).
 */
#ifndef BRIDGEDYN_FE_BEAM_H
#define BRIDGEDYN_FE_BEAM_H

#include <stddef.h>

#include <gsl/gsl_matrix.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/error.h"

typedef struct {
  size_t n_nodes;
  size_t n_el;                              /* n_nodes - 1 */
  double *x;                                /* node positions [m], ascending */
  double *EI;                               /* per element [N m^2] */
  double *mass;                             /* per element [kg/m] */
  size_t support_node[BD_MAX_SPANS + 1];    /* node index of support k */
  long *dof_map;                            /* 2 n_nodes: free index or -1 */
  size_t n_free;                            /* unconstrained DOFs */
} bd_fe_mesh;

/* Build the mesh of a checked bridge: nodes at every support and every
 * segment boundary (merged within 1e-9 L), each interval cut into elements
 * no longer than span/elements_per_span of its span.  Response sections are
 * deliberately not nodes (influence.c says why).  Constraints from the
 * support kinds.  Clear with bd_fe_mesh_clear. */
bd_status bd_fe_mesh_build(const bd_bridge *b, size_t elements_per_span,
                           bd_fe_mesh *mesh, bd_error *err);
void bd_fe_mesh_clear(bd_fe_mesh *mesh);

/* Index of the node nearest x. */
size_t bd_fe_mesh_nearest_node(const bd_fe_mesh *mesh, double x);

/* Element e with x[e] <= a < x[e+1] (binary search; a at the last node or
 * beyond gives the last element, a below x[0] the first). */
size_t bd_fe_find_element(const double *x, size_t n_nodes, double a);
/* The same element, walked to from the element `hint` (any value): a few
 * comparisons for a load that moved little since the hint was found. */
size_t bd_fe_find_element_from(const double *x, size_t n_nodes, double a, size_t hint);

/* Element stiffness and consistent mass, row-major 4x4. */
void bd_fe_beam_stiffness(double EI, double h, double k[16]);
void bd_fe_beam_mass(double m, double h, double mm[16]);

/* Hermite shape functions at xi = (x - x1)/h in [0, 1] and their first,
 * second and third x-derivatives; any output may be NULL. */
void bd_fe_hermite(double xi, double h, double N[4], double dN[4],
                   double ddN[4], double dddN[4]);

/* Assemble K (and M when not NULL) on the free DOFs; both n_free x n_free,
 * zeroed here. */
void bd_fe_assemble(const bd_fe_mesh *mesh, gsl_matrix *K, gsl_matrix *M);

#endif
