/* influence.c - exact static influence lines and static extremes.
 *
 * Method: Hermite-cubic FE stiffness of the bridge (fe_beam.c) with a node at
 * every section, support and segment boundary, factorised once (Cholesky).
 * Every response R at section s is a linear functional of the consistent
 * load vector f(a) = N(a) of a unit downward force at a: R = g^T K^-1 f + d^T f,
 * where g collects the stiffness rows that give the response from nodal
 * displacements and d the direct part (the element's own load for end forces
 * of a loaded element, the load sitting on a support for reactions).  One
 * adjoint solve z = K^-1 g per section then gives, for every element e and
 * local DOF k, the coefficient c_ek = z[dof(e,k)] + d_ek, and
 * R(s; a) = sum_k c_ek N_k(a) for a in element e.  Nodal displacements and
 * element end forces k_e u_e - N(a) are exact for Euler-Bernoulli beams with
 * constant EI per element, so this Hermite interpolation in a is exact
 * everywhere (by Maxwell-Betti the influence line is a cubic between nodes).
 *
 * Conventions (bridge.h): w and loads positive downward, M sagging positive,
 * V = dM/dx, reactions positive upward.  The section "point" is x_s+ (just to
 * the right of x_s: at an interior support the shear includes that support's
 * reaction, V(x_s+)), except at x_s = L where it is L- (the beam side).  A
 * force exactly at the section counts as just to the RIGHT of the section
 * point (so R(s; x_s) is the right limit a -> x_s+), except at x_s = L, where
 * the only side inside the beam is the left: R(s; L) is the left limit.  This
 * matters only for the shear, whose influence line jumps by 1 at a = x_s.
 * Ref: Przemieniecki (1968) ch. 5 (exact beam element); Mueller-Breslau /
 * Maxwell-Betti reciprocity; [GonzalezSchmidt2017] section on static extremes.
 */
#include "bridgedyn/influence.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "fe_beam.h"

#define BD_INFLUENCE_DEFAULT_EPS 40
/* Default scan step of bd_influence_extreme as a fraction of L. */
#define BD_INFLUENCE_STEP_DIVISOR 2000.0
/* Golden-section refinement iterations around the best scanned position
 * (the bracket shrinks by 0.618 per iteration: 60 reach double precision). */
#define BD_INFLUENCE_REFINE_ITER 60

struct bd_influence {
  bd_response_kind kind;
  size_t n_sec;
  double *sec_x;  /* section positions [m] (support positions for reactions) */
  double L;       /* [m] */
  size_t n_nodes;
  double *x;      /* node positions [m] */
  double *coef;   /* [(s * n_el + e) * 4 + k] */
};

void bd_influence_free(bd_influence *il) {
  if (!il) return;
  free(il->sec_x);
  free(il->x);
  free(il->coef);
  free(il);
}

size_t bd_influence_count(const bd_influence *il) { return il ? il->n_sec : 0; }
double bd_influence_section(const bd_influence *il, size_t s) {
  return (il && s < il->n_sec) ? il->sec_x[s] : 0.0;
}
bd_response_kind bd_influence_kind(const bd_influence *il) {
  return il ? il->kind : BD_RESP_DEFLECTION;
}

static bd_status check_sections(const bd_bridge *b, bd_response_kind kind,
                                const double *x, size_t n, bd_error *err) {
  const char *fn = "bd_influence_alloc";
  if (kind != BD_RESP_DEFLECTION && kind != BD_RESP_MOMENT &&
      kind != BD_RESP_SHEAR && kind != BD_RESP_REACTION)
    return bd_error_set(err, BD_ERR_INPUT, fn, "unknown response kind %d", (int)kind);
  if (!x || n == 0) return bd_error_set(err, BD_ERR_INPUT, fn, "no sections given");
  double L = bd_bridge_length(b);
  for (size_t s = 0; s < n; s++) {
    if (kind == BD_RESP_REACTION) {
      double k = x[s];
      if (!(k >= 0.0 && k <= (double)b->n_spans && k == floor(k)))
        return bd_error_set(err, BD_ERR_INPUT, fn,
                            "section %zu: reaction needs a support index 0..%zu, got %g",
                            s, b->n_spans, k);
      if (b->support[(size_t)k] == BD_SUPPORT_FREE)
        return bd_error_set(err, BD_ERR_INPUT, fn,
                            "section %zu: support %zu is free (no reaction)", s, (size_t)k);
    } else if (!(x[s] >= 0.0 && x[s] <= L)) {
      return bd_error_set(err, BD_ERR_INPUT, fn,
                          "section %zu at %g m is outside the bridge [0, %g] m",
                          s, x[s], L);
    }
  }
  return BD_OK;
}

/* Functional g (on free DOFs) and direct terms d[e*4+k] of one section. */
static void section_functional(const bd_fe_mesh *mesh, bd_response_kind kind,
                               size_t ns, double *g, double *d) {
  double ke[16];
  memset(g, 0, mesh->n_free * sizeof *g);
  memset(d, 0, mesh->n_el * 4 * sizeof *d);
  const long *map = mesh->dof_map;
  if (kind == BD_RESP_DEFLECTION) {
    if (map[2 * ns] >= 0) g[map[2 * ns]] = 1.0;
    return;
  }
  if (kind == BD_RESP_REACTION) {
    /* R (up) = f_c - sum_e (k_e u_e)_c over the elements at the node. */
    for (size_t side = 0; side < 2; side++) {
      if ((side == 0 && ns == 0) || (side == 1 && ns == mesh->n_el)) continue;
      size_t e = side == 0 ? ns - 1 : ns, row = side == 0 ? 2 : 0;
      bd_fe_beam_stiffness(mesh->EI[e], mesh->x[e + 1] - mesh->x[e], ke);
      for (size_t j = 0; j < 4; j++)
        if (map[2 * e + j] >= 0) g[map[2 * e + j]] -= ke[4 * row + j];
      d[e * 4 + row] = 1.0;
    }
    return;
  }
  /* Moment or shear from the end forces F = k_E u_E - [load in E] e_k of the
   * element E right of the section (left of it at x = L):
   * left end: M = F1, V = -F0; right end: M = -F3, V = F2. */
  int at_right_end = ns == mesh->n_el;
  size_t E = at_right_end ? ns - 1 : ns;
  size_t row;
  double sign;
  if (kind == BD_RESP_MOMENT) {
    row = at_right_end ? 3 : 1;
    sign = at_right_end ? -1.0 : 1.0;
  } else {
    row = at_right_end ? 2 : 0;
    sign = at_right_end ? 1.0 : -1.0;
  }
  bd_fe_beam_stiffness(mesh->EI[E], mesh->x[E + 1] - mesh->x[E], ke);
  for (size_t j = 0; j < 4; j++)
    if (map[2 * E + j] >= 0) g[map[2 * E + j]] += sign * ke[4 * row + j];
  d[E * 4 + row] = -sign;
}

static bd_status build_coefficients(bd_influence *il, const bd_fe_mesh *mesh,
                                    const bd_bridge *b, const double *x,
                                    bd_error *err) {
  size_t n = mesh->n_free, ne = mesh->n_el;
  gsl_matrix *K = gsl_matrix_alloc(n, n);
  gsl_vector *g = gsl_vector_alloc(n), *z = gsl_vector_alloc(n);
  double *d = malloc(ne * 4 * sizeof *d);
  bd_status st = BD_OK;
  if (!K || !g || !z || !d) {
    st = bd_error_set(err, BD_ERR_NOMEM, "bd_influence_alloc", "%zu DOFs", n);
    goto done;
  }
  bd_fe_assemble(mesh, K, NULL);
  int gs = gsl_linalg_cholesky_decomp1(K);
  if (gs != GSL_SUCCESS) {
    st = bd_error_set(err, BD_ERR_NUMERIC, "bd_influence_alloc",
                      "Cholesky of the %zu x %zu stiffness failed: %s", n, n,
                      gsl_strerror(gs));
    goto done;
  }
  for (size_t s = 0; s < il->n_sec; s++) {
    size_t ns = il->kind == BD_RESP_REACTION
                    ? mesh->support_node[(size_t)x[s]]
                    : bd_fe_mesh_nearest_node(mesh, x[s]);
    il->sec_x[s] = il->kind == BD_RESP_REACTION ? bd_bridge_support_x(b, (size_t)x[s]) : x[s];
    section_functional(mesh, il->kind, ns, g->data, d);
    gs = gsl_linalg_cholesky_solve(K, g, z);
    if (gs != GSL_SUCCESS) {
      st = bd_error_set(err, BD_ERR_NUMERIC, "bd_influence_alloc",
                        "solve for section %zu failed: %s", s, gsl_strerror(gs));
      goto done;
    }
    double *c = il->coef + s * ne * 4;
    for (size_t e = 0; e < ne; e++)
      for (size_t k = 0; k < 4; k++) {
        long dof = mesh->dof_map[2 * e + k];
        c[e * 4 + k] = (dof >= 0 ? gsl_vector_get(z, (size_t)dof) : 0.0) + d[e * 4 + k];
      }
  }
done:
  free(d);
  gsl_vector_free(z);
  gsl_vector_free(g);
  gsl_matrix_free(K);
  return st;
}

bd_status bd_influence_alloc(const bd_bridge *b, bd_response_kind kind,
                             const double *x, size_t n,
                             size_t elements_per_span, bd_influence **out,
                             bd_error *err) {
  if (!out) return bd_error_set(err, BD_ERR_INTERNAL, "bd_influence_alloc", "out is NULL");
  *out = NULL;
  bd_status st = bd_bridge_check(b, "$.bridge", err);
  if (st == BD_OK) st = check_sections(b, kind, x, n, err);
  if (st != BD_OK) return st;
  if (elements_per_span == 0) elements_per_span = BD_INFLUENCE_DEFAULT_EPS;
  bd_fe_mesh mesh;
  st = bd_fe_mesh_build(b, elements_per_span, kind == BD_RESP_REACTION ? NULL : x,
                        kind == BD_RESP_REACTION ? 0 : n, &mesh, err);
  if (st != BD_OK) return st;
  bd_influence *il = calloc(1, sizeof *il);
  if (il) {
    il->kind = kind;
    il->n_sec = n;
    il->L = bd_bridge_length(b);
    il->n_nodes = mesh.n_nodes;
    il->sec_x = malloc(n * sizeof *il->sec_x);
    il->x = malloc(mesh.n_nodes * sizeof *il->x);
    il->coef = malloc(n * mesh.n_el * 4 * sizeof *il->coef);
  }
  if (!il || !il->sec_x || !il->x || !il->coef) {
    bd_influence_free(il);
    bd_fe_mesh_clear(&mesh);
    return bd_error_set(err, BD_ERR_NOMEM, "bd_influence_alloc", "%zu sections", n);
  }
  memcpy(il->x, mesh.x, mesh.n_nodes * sizeof *il->x);
  st = build_coefficients(il, &mesh, b, x, err);
  bd_fe_mesh_clear(&mesh);
  if (st != BD_OK) {
    bd_influence_free(il);
    return st;
  }
  *out = il;
  return BD_OK;
}

double bd_influence_eval(const bd_influence *il, size_t s, double a) {
  if (!il || s >= il->n_sec || !(a >= 0.0 && a <= il->L)) return 0.0;
  size_t e = bd_fe_find_element(il->x, il->n_nodes, a);
  double h = il->x[e + 1] - il->x[e], N[4];
  bd_fe_hermite((a - il->x[e]) / h, h, N, NULL, NULL, NULL);
  const double *c = il->coef + (s * (il->n_nodes - 1) + e) * 4;
  return c[0] * N[0] + c[1] * N[1] + c[2] * N[2] + c[3] * N[3];
}

/* Static response of the vehicle with its front axle at p. */
static double vehicle_response(const bd_influence *il, size_t s, const double *force,
                               const double *offset, size_t n_axles, double p) {
  double r = 0.0;
  for (size_t j = 0; j < n_axles; j++)
    r += force[j] * bd_influence_eval(il, s, p - offset[j]);
  return r;
}

typedef struct {
  const bd_influence *il;
  size_t s;
  const double *force, *offset;
  size_t n_axles;
  double p_lo, p_hi; /* front-axle range [m] */
} vehicle_scan;

static void consider(const vehicle_scan *v, double p, bd_extreme *ex) {
  if (p < v->p_lo || p > v->p_hi) return;
  double r = vehicle_response(v->il, v->s, v->force, v->offset, v->n_axles, p);
  if (r > ex->max) {
    ex->max = r;
    ex->front_max = p;
  }
  if (r < ex->min) {
    ex->min = r;
    ex->front_min = p;
  }
}

/* Golden-section search for a local extremum of sign `dir` (+1 max, -1 min)
 * in [p - h, p + h]; between nodes the response is smooth (cubics). */
static void refine(const vehicle_scan *v, double p, double h, double dir,
                   bd_extreme *ex) {
  const double gr = 0.5 * (sqrt(5.0) - 1.0);
  double a = fmax(p - h, v->p_lo), b = fmin(p + h, v->p_hi);
  double c = b - gr * (b - a), d = a + gr * (b - a);
  double fc = dir * vehicle_response(v->il, v->s, v->force, v->offset, v->n_axles, c);
  double fd = dir * vehicle_response(v->il, v->s, v->force, v->offset, v->n_axles, d);
  for (int it = 0; it < BD_INFLUENCE_REFINE_ITER; it++) {
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - gr * (b - a);
      fc = dir * vehicle_response(v->il, v->s, v->force, v->offset, v->n_axles, c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + gr * (b - a);
      fd = dir * vehicle_response(v->il, v->s, v->force, v->offset, v->n_axles, d);
    }
  }
  consider(v, c, ex);
  consider(v, d, ex);
}

bd_extreme bd_influence_extreme(const bd_influence *il, size_t s,
                                const double *force, const double *offset,
                                size_t n_axles, double step) {
  bd_extreme ex = {0.0, 0.0, 0.0, 0.0};
  if (!il || s >= il->n_sec || !force || !offset || n_axles == 0) return ex;
  double max_off = 0.0;
  for (size_t j = 0; j < n_axles; j++) max_off = fmax(max_off, offset[j]);
  vehicle_scan v = {il, s, force, offset, n_axles, 0.0, il->L + max_off};
  if (!(step > 0.0)) step = il->L / BD_INFLUENCE_STEP_DIVISOR;
  double range = v.p_hi - v.p_lo;
  size_t n_steps = (size_t)ceil(range / step);
  double h = range / (double)n_steps;
  ex.max = ex.min = vehicle_response(il, s, force, offset, n_axles, 0.0);
  for (size_t i = 0; i <= n_steps; i++) consider(&v, (double)i * h, &ex);
  /* Exactly: every axle on every node, and just left of it (the one-sided
   * limit where an influence line jumps, e.g. the shear at the section). */
  double delta = 1e-9 * il->L;
  for (size_t j = 0; j < n_axles; j++)
    for (size_t k = 0; k < il->n_nodes; k++) {
      consider(&v, il->x[k] + offset[j], &ex);
      consider(&v, il->x[k] + offset[j] - delta, &ex);
    }
  bd_extreme scan = ex;
  refine(&v, scan.front_max, h, 1.0, &ex);
  refine(&v, scan.front_min, h, -1.0, &ex);
  return ex;
}
