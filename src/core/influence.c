/* influence.c - exact static influence lines and static extremes.
 *
 * Method: Hermite-cubic FE stiffness of the bridge (fe_beam.c) with a node at
 * every support and segment boundary, factorised once (Cholesky).  Every
 * response R at section s is a linear functional of the unit downward force
 * at a.  The nodal displacements under the consistent load vector N(a) are
 * exact for Euler-Bernoulli beams with constant EI per element, and so is
 * the response at x_s built from them (Hermite interpolation inside the
 * element E that holds x_s: w, -EI w'' or -EI w''') plus, when the force
 * stands in E itself, E's clamped-clamped particular solution (closed form,
 * clamped_response).  With the functional g of the first part, one adjoint
 * solve z = K^-1 g per section gives, for every element e and local DOF k,
 * the coefficient c_ek = z[dof(e,k)], and
 *   R(s; a) = sum_k c_ek N_k(a) + [a in E] G_E(x_s, a),
 * exact everywhere (by Maxwell-Betti a cubic in a between the nodes and the
 * section).  Reactions are functionals of the support nodes: c_ek then also
 * holds the direct part (the load standing on the support).
 * Sections are deliberately NOT mesh nodes: a node a micrometre from another
 * makes an element so short that its stiffness (EI/h^3) swamps the matrix and
 * the Cholesky factor loses every digit (an output section typed in feet next
 * to a grid point did exactly that: 358 kN m instead of 1229 kN m).  The mesh
 * is the same whatever the sections, so adding a section changes no other
 * section's influence line.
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
  /* Per section (not reactions): the element that holds it, its local
   * position [m] from the element's left node, the element's EI [N m^2]. */
  size_t *sec_el;
  double *sec_local, *sec_EI;
};

void bd_influence_free(bd_influence *il) {
  if (!il) return;
  free(il->sec_x);
  free(il->x);
  free(il->coef);
  free(il->sec_el);
  free(il->sec_local);
  free(il->sec_EI);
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

/* Where a section sits in the mesh: element E and local coordinate xi in
 * [0, 1].  A section on a node belongs to the element on its right (the x_s+
 * convention of the shear), at x = L to the last element (xi = 1). */
static void locate_section(const bd_fe_mesh *mesh, double x, size_t *E, double *xi) {
  size_t e = bd_fe_find_element(mesh->x, mesh->n_nodes, x);
  double h = mesh->x[e + 1] - mesh->x[e];
  double t = (x - mesh->x[e]) / h;
  *E = e;
  *xi = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
}

/* Functional g of a section response on the free DOFs: the response at x_s
 * from the nodal displacements of its element E (Hermite interpolation, or
 * -EI w'' for the moment, -EI w''' for the shear).  The part of the load that
 * stands inside E itself is the element's clamped-clamped particular solution
 * (clamped_response), added at evaluation: the stiffness matrix then never
 * holds an element shorter than the mesh size, wherever the sections are. */
static void section_functional(const bd_fe_mesh *mesh, bd_response_kind kind,
                               size_t E, double xi, double *g) {
  double N[4], d1[4], d2[4], d3[4];
  double h = mesh->x[E + 1] - mesh->x[E], EI = mesh->EI[E];
  memset(g, 0, mesh->n_free * sizeof *g);
  bd_fe_hermite(xi, h, N, d1, d2, d3);
  for (size_t k = 0; k < 4; k++) {
    long dof = mesh->dof_map[2 * E + k];
    if (dof < 0) continue;
    g[dof] += kind == BD_RESP_DEFLECTION ? N[k]
              : kind == BD_RESP_MOMENT   ? -EI * d2[k]
                                         : -EI * d3[k];
  }
}

/* Reaction functional of support node ns: R (up) = f_c - sum_e (k_e u_e)_c
 * over the elements at the node; d holds the direct term (the load standing
 * on the support) per element DOF. */
static void reaction_functional(const bd_fe_mesh *mesh, size_t ns, double *g, double *d) {
  double ke[16];
  memset(g, 0, mesh->n_free * sizeof *g);
  memset(d, 0, mesh->n_el * 4 * sizeof *d);
  const long *map = mesh->dof_map;
  for (size_t side = 0; side < 2; side++) {
    if ((side == 0 && ns == 0) || (side == 1 && ns == mesh->n_el)) continue;
    size_t e = side == 0 ? ns - 1 : ns, row = side == 0 ? 2 : 0;
    bd_fe_beam_stiffness(mesh->EI[e], mesh->x[e + 1] - mesh->x[e], ke);
    for (size_t j = 0; j < 4; j++)
      if (map[2 * e + j] >= 0) g[map[2 * e + j]] -= ke[4 * row + j];
    d[e * 4 + row] = 1.0;
  }
}

/* Response at local x (0..h) of a clamped-clamped element of length h and
 * rigidity EI to a unit downward force at local a (0..h): the closed forms of
 * elementary beam statics, with b = h - a,
 *   R_A = b^2 (3a + b) / h^3 (left end reaction, up), M_A = -a b^2 / h^2,
 *   M(x) = M_A + R_A x - <x - a>,  V(x) = R_A - [force left of x],
 *   w(x) = b^2 x^2 (3 a h - (3a + b) x) / (6 EI h^3)  for x <= a
 *          (the mirror image for x > a).
 * The shear follows the section-point convention of the file comment: a force
 * at the section counts as right of it, except at x = L (at_L), where it
 * counts as left. */
static double clamped_response(bd_response_kind kind, double h, double EI, double x,
                               double a, int at_L) {
  double b = h - a;
  if (kind == BD_RESP_DEFLECTION) {
    if (x <= a) return b * b * x * x * (3.0 * a * h - (3.0 * a + b) * x) / (6.0 * EI * h * h * h);
    double xr = h - x;
    return a * a * xr * xr * (3.0 * b * h - (3.0 * b + a) * xr) / (6.0 * EI * h * h * h);
  }
  double RA = b * b * (3.0 * a + b) / (h * h * h);
  if (kind == BD_RESP_MOMENT) return -a * b * b / (h * h) + RA * x - (x > a ? x - a : 0.0);
  int left_of_section = at_L ? a <= x : a < x;
  return RA - (left_of_section ? 1.0 : 0.0);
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
    if (il->kind == BD_RESP_REACTION) {
      il->sec_x[s] = bd_bridge_support_x(b, (size_t)x[s]);
      reaction_functional(mesh, mesh->support_node[(size_t)x[s]], g->data, d);
    } else {
      size_t E;
      double xi;
      locate_section(mesh, x[s], &E, &xi);
      il->sec_x[s] = x[s];
      il->sec_el[s] = E;
      il->sec_local[s] = xi * (mesh->x[E + 1] - mesh->x[E]);
      il->sec_EI[s] = mesh->EI[E];
      section_functional(mesh, il->kind, E, xi, g->data);
      memset(d, 0, ne * 4 * sizeof *d);
    }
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
  /* The mesh does not depend on the sections (see section_functional). */
  st = bd_fe_mesh_build(b, elements_per_span, &mesh, err);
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
    il->sec_el = calloc(n, sizeof *il->sec_el);
    il->sec_local = calloc(n, sizeof *il->sec_local);
    il->sec_EI = calloc(n, sizeof *il->sec_EI);
  }
  if (!il || !il->sec_x || !il->x || !il->coef || !il->sec_el || !il->sec_local || !il->sec_EI) {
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

/* Section s's line at a in element e of length h with shape values N
 * (inline: the static extremes' scan runs it for every section of a batch
 * at every position, a call costs as much as its arithmetic). */
static inline double eval_in(const bd_influence *il, size_t s, size_t e, double h,
                             const double *N, double a) {
  const double *c = il->coef + (s * (il->n_nodes - 1) + e) * 4;
  double r = c[0] * N[0] + c[1] * N[1] + c[2] * N[2] + c[3] * N[3];
  if (il->kind != BD_RESP_REACTION && e == il->sec_el[s])
    r += clamped_response(il->kind, h, il->sec_EI[s], il->sec_local[s], a - il->x[e],
                          il->sec_x[s] == il->L);
  return r;
}

double bd_influence_eval(const bd_influence *il, size_t s, double a) {
  if (!il || s >= il->n_sec || !(a >= 0.0 && a <= il->L)) return 0.0;
  size_t e = bd_fe_find_element(il->x, il->n_nodes, a);
  double h = il->x[e + 1] - il->x[e], N[4];
  bd_fe_hermite((a - il->x[e]) / h, h, N, NULL, NULL, NULL);
  return eval_in(il, s, e, h, N, a);
}

/* One position, every section, in element e: its shape functions once for
 * all sections, the same arithmetic as bd_influence_eval per section. */
static void eval_all_in(const bd_influence *il, size_t e, double a, double *out) {
  double h = il->x[e + 1] - il->x[e], N[4];
  bd_fe_hermite((a - il->x[e]) / h, h, N, NULL, NULL, NULL);
  for (size_t s = 0; s < il->n_sec; s++) out[s] = eval_in(il, s, e, h, N, a);
}

/* The record of a time step asks every support's reaction line at each
 * axle: one element search for all of them. */
void bd_influence_eval_all(const bd_influence *il, double a, double *out) {
  if (!il || !out) return;
  if (!(a >= 0.0 && a <= il->L)) {
    for (size_t s = 0; s < il->n_sec; s++) out[s] = 0.0;
    return;
  }
  eval_all_in(il, bd_fe_find_element(il->x, il->n_nodes, a), a, out);
}

void bd_influence_eval_all_from(const bd_influence *il, double a, double *out, size_t *hint) {
  if (!il || !out || !hint) return;
  if (!(a >= 0.0 && a <= il->L)) {
    for (size_t s = 0; s < il->n_sec; s++) out[s] = 0.0;
    return;
  }
  *hint = bd_fe_find_element_from(il->x, il->n_nodes, a, *hint);
  eval_all_in(il, *hint, a, out);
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

/* Sections per batch of the scan in bd_influence_extremes (a stack array). */
#define BD_INFLUENCE_BATCH 64

/* The vehicle with its front axle at p, at the n sections s0.. at once: per
 * axle one element search and one set of shape functions for all of them,
 * then per section the same sum as vehicle_response (axles ascending, the
 * same eval_in).  An axle off the bridge adds force * 0 there: a no-op (a
 * sum that starts at +0 is never -0) unless the force is not finite, when
 * it makes the NaN that vehicle_response makes. */
static void vehicle_response_batch(const bd_influence *il, size_t s0, size_t n,
                                   const double *force, const double *offset, size_t n_axles,
                                   double p, double *r) {
  for (size_t s = 0; s < n; s++) r[s] = 0.0;
  for (size_t j = 0; j < n_axles; j++) {
    double a = p - offset[j];
    if (!(a >= 0.0 && a <= il->L)) {
      double z = force[j] * 0.0;
      if (!(z == 0.0))
        for (size_t s = 0; s < n; s++) r[s] += z;
      continue;
    }
    size_t e = bd_fe_find_element(il->x, il->n_nodes, a);
    double h = il->x[e + 1] - il->x[e], N[4];
    bd_fe_hermite((a - il->x[e]) / h, h, N, NULL, NULL, NULL);
    for (size_t s = 0; s < n; s++) r[s] += force[j] * eval_in(il, s0 + s, e, h, N, a);
  }
}

/* consider at the n sections s0.. at once (one position for all; v->s is
 * not used). */
static void consider_batch(const vehicle_scan *v, size_t s0, size_t n, double p, double *r,
                           bd_extreme *ex) {
  if (p < v->p_lo || p > v->p_hi) return;
  vehicle_response_batch(v->il, s0, n, v->force, v->offset, v->n_axles, p, r);
  for (size_t s = 0; s < n; s++) {
    if (r[s] > ex[s].max) {
      ex[s].max = r[s];
      ex[s].front_max = p;
    }
    if (r[s] < ex[s].min) {
      ex[s].min = r[s];
      ex[s].front_min = p;
    }
  }
}

/* bd_influence_extremes for at most BD_INFLUENCE_BATCH sections: every
 * section sees the positions of bd_influence_extreme in its order (the scan,
 * then per axle the nodes and the section's own pair, then the refinement),
 * so each result is the one section's alone, bit for bit; the positions
 * common to all sections are evaluated for all at once. */
static void extremes_batch(const bd_influence *il, size_t s0, size_t n, const double *force,
                           const double *offset, size_t n_axles, double step,
                           bd_extreme *out) {
  double max_off = 0.0, r[BD_INFLUENCE_BATCH];
  for (size_t j = 0; j < n_axles; j++) max_off = fmax(max_off, offset[j]);
  vehicle_scan v = {il, s0, force, offset, n_axles, 0.0, il->L + max_off};
  if (!(step > 0.0)) step = il->L / BD_INFLUENCE_STEP_DIVISOR;
  double range = v.p_hi - v.p_lo;
  size_t n_steps = (size_t)ceil(range / step);
  double h = range / (double)n_steps;
  vehicle_response_batch(il, s0, n, force, offset, n_axles, 0.0, r);
  for (size_t s = 0; s < n; s++) out[s] = (bd_extreme){r[s], 0.0, r[s], 0.0};
  for (size_t i = 0; i <= n_steps; i++) consider_batch(&v, s0, n, (double)i * h, r, out);
  /* Exactly: every axle on every node, and just left of it (the one-sided
   * limit where an influence line jumps, e.g. the shear at the section). */
  double delta = 1e-9 * il->L;
  for (size_t j = 0; j < n_axles; j++) {
    for (size_t k = 0; k < il->n_nodes; k++) {
      consider_batch(&v, s0, n, il->x[k] + offset[j], r, out);
      consider_batch(&v, s0, n, il->x[k] + offset[j] - delta, r, out);
    }
    /* the section itself: the kink of a moment line, the jump of a shear
     * line (a section is not a mesh node, see section_functional) */
    if (il->kind == BD_RESP_REACTION) continue;
    for (size_t s = 0; s < n; s++) {
      v.s = s0 + s;
      consider(&v, il->sec_x[s0 + s] + offset[j], &out[s]);
      consider(&v, il->sec_x[s0 + s] + offset[j] - delta, &out[s]);
    }
  }
  for (size_t s = 0; s < n; s++) {
    v.s = s0 + s;
    bd_extreme scan = out[s];
    refine(&v, scan.front_max, h, 1.0, &out[s]);
    refine(&v, scan.front_min, h, -1.0, &out[s]);
  }
}

void bd_influence_extremes(const bd_influence *il, size_t s0, size_t n, const double *force,
                           const double *offset, size_t n_axles, double step,
                           bd_extreme *out) {
  if (!out) return;
  for (size_t s = 0; s < n; s++) out[s] = (bd_extreme){0.0, 0.0, 0.0, 0.0};
  if (!il || s0 >= il->n_sec || n > il->n_sec - s0 || !force || !offset || n_axles == 0)
    return;
  for (size_t b = 0; b < n; b += BD_INFLUENCE_BATCH) {
    size_t nb = n - b < BD_INFLUENCE_BATCH ? n - b : BD_INFLUENCE_BATCH;
    extremes_batch(il, s0 + b, nb, force, offset, n_axles, step, out + b);
  }
}

bd_extreme bd_influence_extreme(const bd_influence *il, size_t s,
                                const double *force, const double *offset,
                                size_t n_axles, double step) {
  bd_extreme ex;
  bd_influence_extremes(il, s, 1, force, offset, n_axles, step, &ex);
  return ex;
}
