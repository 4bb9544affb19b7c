/* fe_beam.c - private: Hermite-cubic Euler-Bernoulli beam element, mesh
 * generation and assembly, shared by modes.c and influence.c.
 *
 * Method: classical two-node beam element with cubic Hermite interpolation
 * of the deflection; stiffness (EI/h^3)[12 6h -12 6h; ...] and consistent
 * mass (m h/420)[156 22h 54 -13h; ...].  With constant EI per element the
 * nodal displacements are exact for Euler-Bernoulli beams under nodal or
 * consistently lumped loads.
 * Ref: any FE text, e.g. Przemieniecki, Theory of Matrix Structural Analysis
 * (1968) ch. 5 and 11; beam theory.
 */
#include "fe_beam.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Breakpoints closer than this fraction of the total length are one node. */
#define BD_FE_MERGE_RTOL 1e-9

void bd_fe_beam_stiffness(double EI, double h, double k[16]) {
  double c = EI / (h * h * h), h2 = h * h;
  const double v[16] = {12.0,     6.0 * h,  -12.0,    6.0 * h,
                        6.0 * h,  4.0 * h2, -6.0 * h, 2.0 * h2,
                        -12.0,    -6.0 * h, 12.0,     -6.0 * h,
                        6.0 * h,  2.0 * h2, -6.0 * h, 4.0 * h2};
  for (int i = 0; i < 16; i++) k[i] = c * v[i];
}

void bd_fe_beam_mass(double m, double h, double mm[16]) {
  double c = m * h / 420.0, h2 = h * h;
  const double v[16] = {156.0,     22.0 * h, 54.0,      -13.0 * h,
                        22.0 * h,  4.0 * h2, 13.0 * h,  -3.0 * h2,
                        54.0,      13.0 * h, 156.0,     -22.0 * h,
                        -13.0 * h, -3.0 * h2, -22.0 * h, 4.0 * h2};
  for (int i = 0; i < 16; i++) mm[i] = c * v[i];
}

void bd_fe_hermite(double xi, double h, double N[4], double dN[4],
                   double ddN[4], double dddN[4]) {
  double x2 = xi * xi, x3 = x2 * xi;
  if (N) {
    N[0] = 1.0 - 3.0 * x2 + 2.0 * x3;
    N[1] = h * (xi - 2.0 * x2 + x3);
    N[2] = 3.0 * x2 - 2.0 * x3;
    N[3] = h * (x3 - x2);
  }
  if (dN) {
    dN[0] = (-6.0 * xi + 6.0 * x2) / h;
    dN[1] = 1.0 - 4.0 * xi + 3.0 * x2;
    dN[2] = (6.0 * xi - 6.0 * x2) / h;
    dN[3] = 3.0 * x2 - 2.0 * xi;
  }
  if (ddN) {
    ddN[0] = (-6.0 + 12.0 * xi) / (h * h);
    ddN[1] = (-4.0 + 6.0 * xi) / h;
    ddN[2] = (6.0 - 12.0 * xi) / (h * h);
    ddN[3] = (6.0 * xi - 2.0) / h;
  }
  if (dddN) {
    dddN[0] = 12.0 / (h * h * h);
    dddN[1] = 6.0 / (h * h);
    dddN[2] = -12.0 / (h * h * h);
    dddN[3] = 6.0 / (h * h);
  }
}

size_t bd_fe_find_element(const double *x, size_t n_nodes, double a) {
  if (n_nodes < 2) return 0;
  if (a < x[0]) return 0;
  if (a >= x[n_nodes - 1]) return n_nodes - 2;
  /* bisection without branches (a select the compiler turns into a
   * conditional move: the moving loads of a crossing make the comparisons
   * unpredictable); invariant x[base] <= a < x[base + len] */
  const double *base = x;
  size_t len = n_nodes - 1;
  while (len > 1) {
    size_t half = len / 2;
    base = base[half] <= a ? base + half : base;
    len -= half;
  }
  return (size_t)(base - x);
}

size_t bd_fe_find_element_from(const double *x, size_t n_nodes, double a, size_t hint) {
  if (n_nodes < 2 || !(a >= x[0])) return 0; /* below x[0] (or NaN): as the bisection */
  if (a >= x[n_nodes - 1]) return n_nodes - 2;
  size_t e = hint < n_nodes - 2 ? hint : n_nodes - 2;
  while (x[e] > a) e--;        /* stops at 0: x[0] <= a */
  while (x[e + 1] <= a) e++;   /* stops below n_nodes - 1: a < x[n_nodes - 1] */
  return e;
}

size_t bd_fe_mesh_nearest_node(const bd_fe_mesh *mesh, double x) {
  size_t e = bd_fe_find_element(mesh->x, mesh->n_nodes, x);
  if (e + 1 < mesh->n_nodes && fabs(mesh->x[e + 1] - x) < fabs(x - mesh->x[e]))
    return e + 1;
  return e;
}

static int cmp_double(const void *a, const void *b) {
  double u = *(const double *)a, v = *(const double *)b;
  return (u > v) - (u < v);
}

/* Sorted, merged breakpoints: supports and segment boundaries.  Supports
 * win a merge (they are written first and kept exact). */
static size_t collect_breakpoints(const bd_bridge *b, double *pts) {
  double L = bd_bridge_length(b);
  size_t n = 0;
  for (size_t k = 0; k <= b->n_spans; k++) pts[n++] = bd_bridge_support_x(b, k);
  double s = 0.0;
  for (size_t i = 0; i + 1 < b->n_segments; i++) {
    s += b->segment[i].length;
    pts[n++] = s;
  }
  qsort(pts, n, sizeof *pts, cmp_double);
  double tol = BD_FE_MERGE_RTOL * L;
  size_t m = 0;
  for (size_t i = 0; i < n; i++) {
    if (m > 0 && pts[i] - pts[m - 1] <= tol) {
      /* keep a support position if the merged point is one */
      for (size_t k = 0; k <= b->n_spans; k++)
        if (pts[i] == bd_bridge_support_x(b, k)) pts[m - 1] = pts[i];
      continue;
    }
    pts[m++] = pts[i];
  }
  return m;
}

static size_t span_of(const bd_bridge *b, double x) {
  double end = 0.0;
  for (size_t k = 0; k + 1 < b->n_spans; k++) {
    end += b->span[k];
    if (x < end) return k;
  }
  return b->n_spans - 1;
}

/* Elements in the interval [x0, x1]: the fewest with h <= span/eps of the
 * span that holds it (the 1e-6 absorbs round-off in len/h). */
static size_t interval_elements(const bd_bridge *b, size_t eps, double x0,
                                double x1) {
  double h = b->span[span_of(b, 0.5 * (x0 + x1))] / (double)eps;
  double r = ceil((x1 - x0) / h - 1e-6);
  return r < 1.0 ? 1 : (size_t)r;
}

static void set_constraints(const bd_bridge *b, bd_fe_mesh *mesh) {
  size_t nd = 2 * mesh->n_nodes;
  for (size_t i = 0; i < nd; i++) mesh->dof_map[i] = 0;
  for (size_t k = 0; k <= b->n_spans; k++) {
    size_t node = bd_fe_mesh_nearest_node(mesh, bd_bridge_support_x(b, k));
    mesh->support_node[k] = node;
    if (b->support[k] != BD_SUPPORT_FREE) mesh->dof_map[2 * node] = -1;
    if (b->support[k] == BD_SUPPORT_FIXED) mesh->dof_map[2 * node + 1] = -1;
  }
  long next = 0;
  for (size_t i = 0; i < nd; i++)
    if (mesh->dof_map[i] == 0) mesh->dof_map[i] = next++;
  mesh->n_free = (size_t)next;
}

bd_status bd_fe_mesh_build(const bd_bridge *b, size_t elements_per_span,
                           bd_fe_mesh *mesh, bd_error *err) {
  memset(mesh, 0, sizeof *mesh);
  if (elements_per_span < 1)
    return bd_error_set(err, BD_ERR_INPUT, "bd_fe_mesh_build",
                        "elements_per_span must be >= 1, got %zu",
                        elements_per_span);
  size_t n_pts_max = b->n_spans + b->n_segments + 1;
  double *pts = malloc(n_pts_max * sizeof *pts);
  if (!pts) return bd_error_set(err, BD_ERR_NOMEM, "bd_fe_mesh_build", "breakpoints");
  size_t n_pts = collect_breakpoints(b, pts);

  /* Count elements per interval: h <= span / elements_per_span. */
  size_t n_el = 0;
  for (size_t i = 0; i + 1 < n_pts; i++)
    n_el += interval_elements(b, elements_per_span, pts[i], pts[i + 1]);
  mesh->n_el = n_el;
  mesh->n_nodes = n_el + 1;
  mesh->x = malloc(mesh->n_nodes * sizeof *mesh->x);
  mesh->EI = malloc(n_el * sizeof *mesh->EI);
  mesh->mass = malloc(n_el * sizeof *mesh->mass);
  mesh->dof_map = malloc(2 * mesh->n_nodes * sizeof *mesh->dof_map);
  if (!mesh->x || !mesh->EI || !mesh->mass || !mesh->dof_map) {
    free(pts);
    bd_fe_mesh_clear(mesh);
    return bd_error_set(err, BD_ERR_NOMEM, "bd_fe_mesh_build", "mesh of %zu elements", n_el);
  }
  size_t node = 0;
  for (size_t i = 0; i + 1 < n_pts; i++) {
    double len = pts[i + 1] - pts[i];
    size_t n = interval_elements(b, elements_per_span, pts[i], pts[i + 1]);
    for (size_t j = 0; j < n; j++)
      mesh->x[node++] = pts[i] + len * (double)j / (double)n;
  }
  mesh->x[node] = pts[n_pts - 1];
  free(pts);
  for (size_t e = 0; e < n_el; e++) {
    const bd_segment *s = bd_bridge_segment_at(b, 0.5 * (mesh->x[e] + mesh->x[e + 1]));
    mesh->EI[e] = s->EI;
    mesh->mass[e] = s->mass;
  }
  set_constraints(b, mesh);
  return BD_OK;
}

void bd_fe_mesh_clear(bd_fe_mesh *mesh) {
  if (!mesh) return;
  free(mesh->x);
  free(mesh->EI);
  free(mesh->mass);
  free(mesh->dof_map);
  memset(mesh, 0, sizeof *mesh);
}

static void add_element(gsl_matrix *A, const long *map, size_t e,
                        const double ke[16]) {
  for (size_t i = 0; i < 4; i++) {
    long gi = map[2 * e + i];
    if (gi < 0) continue;
    for (size_t j = 0; j < 4; j++) {
      long gj = map[2 * e + j];
      if (gj < 0) continue;
      double *p = gsl_matrix_ptr(A, (size_t)gi, (size_t)gj);
      *p += ke[4 * i + j];
    }
  }
}

void bd_fe_assemble(const bd_fe_mesh *mesh, gsl_matrix *K, gsl_matrix *M) {
  double ke[16], me[16];
  gsl_matrix_set_zero(K);
  if (M) gsl_matrix_set_zero(M);
  for (size_t e = 0; e < mesh->n_el; e++) {
    double h = mesh->x[e + 1] - mesh->x[e];
    bd_fe_beam_stiffness(mesh->EI[e], h, ke);
    add_element(K, mesh->dof_map, e, ke);
    if (M) {
      bd_fe_beam_mass(mesh->mass[e], h, me);
      add_element(M, mesh->dof_map, e, me);
    }
  }
}
