/* modes.c - natural frequencies and mass-normalised mode shapes of a bridge.
 *
 * Method:
 *  - closed form for a simply supported uniform span:
 *    phi_i = sqrt(2/(m L)) sin(i pi x/L), w_i = (i pi/L)^2 sqrt(EI/m);
 *  - otherwise Hermite-cubic Euler-Bernoulli finite elements with consistent
 *    mass (fe_beam.c), the constrained generalized symmetric-definite
 *    eigenproblem K v = w^2 M v solved by gsl_eigen_gensymmv on the dense
 *    matrices (banded subspace iteration, Sturm-checked, above a few hundred
 *    DOFs: fe_eigen.c), sorted ascending, mass-normalised (v^T M v = 1; GSL
 *    returns unit Euclidean norm), sign fixed as documented in modes.h.  Shapes between nodes are
 *    the element Hermite interpolants (value, slope, curvature; the third
 *    derivative, used for the modal shear, is constant per element).
 * Ref: beam theory; [Fryba1972] ch. 1 (sine modes of a simple beam).
 */
#include "bridgedyn/modes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "fe_beam.h"
#include "fe_eigen.h"

/* Below this fraction of the largest nodal slope, phi'(0) counts as zero
 * (a clamped left end) and the sign is taken from the first interior
 * maximum of |phi| instead. */
#define BD_MODES_SLOPE_ZERO_RTOL 1e-8
/* A nodal |phi| below this fraction of max |phi| is not a maximum candidate. */
#define BD_MODES_PEAK_RTOL 1e-3

struct bd_modes {
  bd_bridge bridge;
  bd_modes_method method;
  size_t n_modes;
  double L;      /* [m] */
  double *omega; /* [rad/s], n_modes */
  /* closed form */
  double cf_amp; /* sqrt(2/(m L)) [kg^-1/2] */
  double cf_EI;  /* [N m^2] */
  double *cf_k;  /* n_modes wave numbers k_i = i pi / L [1/m] and A k_i [kg^-1/2 m^-1],
                  * one allocation: a mode shape at a moving axle (every step) needs
                  * no division */
  double *cf_ak;
  /* finite elements: nodal values node-major, [node * n_modes + i] */
  size_t n_nodes;
  double *x;  /* node positions [m] */
  double *EI; /* per element [N m^2] */
  double *w;  /* phi at nodes [kg^-1/2] */
  double *th; /* phi' at nodes [kg^-1/2 m^-1] */
};

bd_modes_params bd_modes_params_default(void) {
  bd_modes_params p = {10, 40, BD_MODES_AUTO};
  return p;
}

void bd_modes_free(bd_modes *m) {
  if (!m) return;
  free(m->omega);
  free(m->cf_k);
  free(m->x);
  free(m->EI);
  free(m->w);
  free(m->th);
  free(m);
}

static bd_status solve_closed_form(bd_modes *m, bd_error *err) {
  const bd_segment *s = &m->bridge.segment[0];
  m->cf_amp = sqrt(2.0 / (s->mass * m->L));
  m->cf_EI = s->EI;
  m->cf_k = malloc(2 * m->n_modes * sizeof *m->cf_k);
  if (!m->cf_k) return bd_error_set(err, BD_ERR_NOMEM, "bd_modes_solve", "wave numbers");
  m->cf_ak = m->cf_k + m->n_modes;
  for (size_t i = 0; i < m->n_modes; i++) {
    double k = (double)(i + 1) * M_PI / m->L;
    m->cf_k[i] = k;
    m->cf_ak[i] = m->cf_amp * k;
    m->omega[i] = k * k * sqrt(s->EI / s->mass);
  }
  return BD_OK;
}

/* Make the sign of mode i reproducible (modes.h): phi'(0+) > 0, or, when the
 * left end is clamped, phi > 0 at the first interior maximum of |phi|. */
static void fix_sign(bd_modes *m, size_t i) {
  size_t nm = m->n_modes, nn = m->n_nodes;
  double wmax = 0.0, tmax = 0.0;
  for (size_t j = 0; j < nn; j++) {
    wmax = fmax(wmax, fabs(m->w[j * nm + i]));
    tmax = fmax(tmax, fabs(m->th[j * nm + i]));
  }
  double ref = m->th[i];
  if (fabs(ref) <= BD_MODES_SLOPE_ZERO_RTOL * tmax) {
    ref = 0.0;
    for (size_t j = 1; j + 1 < nn; j++) {
      double a = fabs(m->w[j * nm + i]);
      if (a > BD_MODES_PEAK_RTOL * wmax && a >= fabs(m->w[(j - 1) * nm + i]) &&
          a >= fabs(m->w[(j + 1) * nm + i])) {
        ref = m->w[j * nm + i];
        break;
      }
    }
  }
  if (ref >= 0.0) return;
  for (size_t j = 0; j < nn; j++) {
    m->w[j * nm + i] = -m->w[j * nm + i];
    m->th[j * nm + i] = -m->th[j * nm + i];
  }
}

/* Copy the kept mass-normalised eigenvectors into nodal arrays. */
static bd_status store_fe_modes(bd_modes *m, const bd_fe_mesh *mesh,
                                const double *lambda, const gsl_matrix *V,
                                bd_error *err) {
  size_t nm = m->n_modes;
  for (size_t i = 0; i < nm; i++) {
    double lam = lambda[i];
    if (!(isfinite(lam) && lam > 0.0))
      return bd_error_set(err, BD_ERR_NUMERIC, "bd_modes_solve",
                          "eigenvalue %zu is %g rad^2/s^2 (must be > 0: the "
                          "structure is unstable or ill-conditioned)",
                          i + 1, lam);
    m->omega[i] = sqrt(lam);
    for (size_t j = 0; j < m->n_nodes; j++) {
      long dw = mesh->dof_map[2 * j], dt = mesh->dof_map[2 * j + 1];
      m->w[j * nm + i] = dw < 0 ? 0.0 : gsl_matrix_get(V, (size_t)dw, i);
      m->th[j * nm + i] = dt < 0 ? 0.0 : gsl_matrix_get(V, (size_t)dt, i);
    }
    fix_sign(m, i);
  }
  return BD_OK;
}

static bd_status eigen_solve(bd_modes *m, const bd_fe_mesh *mesh, bd_error *err) {
  gsl_matrix *V = gsl_matrix_alloc(mesh->n_free, m->n_modes);
  double *lambda = malloc(m->n_modes * sizeof *lambda);
  bd_status st;
  if (!V || !lambda)
    st = bd_error_set(err, BD_ERR_NOMEM, "bd_modes_solve", "%zu modes", m->n_modes);
  else
    st = bd_fe_eigen_lowest(mesh, m->n_modes, BD_FE_EIGEN_AUTO, lambda, V, NULL, err);
  if (st == BD_OK) st = store_fe_modes(m, mesh, lambda, V, err);
  free(lambda);
  gsl_matrix_free(V);
  return st;
}

static bd_status solve_fe(bd_modes *m, size_t elements_per_span, bd_error *err) {
  bd_fe_mesh mesh;
  bd_status st = bd_fe_mesh_build(&m->bridge, elements_per_span, &mesh, err);
  if (st != BD_OK) return st;
  if (m->n_modes > mesh.n_free) {
    st = bd_error_set(err, BD_ERR_INPUT, "bd_modes_solve",
                      "%zu modes requested but the mesh has only %zu free "
                      "DOFs (raise elements_per_span)",
                      m->n_modes, mesh.n_free);
    bd_fe_mesh_clear(&mesh);
    return st;
  }
  size_t nn = mesh.n_nodes, nm = m->n_modes;
  m->n_nodes = nn;
  m->x = malloc(nn * sizeof *m->x);
  m->EI = malloc(mesh.n_el * sizeof *m->EI);
  m->w = malloc(nn * nm * sizeof *m->w);
  m->th = malloc(nn * nm * sizeof *m->th);
  if (!m->x || !m->EI || !m->w || !m->th) {
    bd_fe_mesh_clear(&mesh);
    return bd_error_set(err, BD_ERR_NOMEM, "bd_modes_solve", "mode tables");
  }
  memcpy(m->x, mesh.x, nn * sizeof *m->x);
  memcpy(m->EI, mesh.EI, mesh.n_el * sizeof *m->EI);
  st = eigen_solve(m, &mesh, err);
  bd_fe_mesh_clear(&mesh);
  return st;
}

bd_status bd_modes_solve(const bd_bridge *b, const bd_modes_params *p,
                         bd_modes **out, bd_error *err) {
  if (!out) return bd_error_set(err, BD_ERR_INTERNAL, "bd_modes_solve", "out is NULL");
  *out = NULL;
  bd_status st = bd_bridge_check(b, "$.bridge", err);
  if (st != BD_OK) return st;
  bd_modes_params par = p ? *p : bd_modes_params_default();
  if (par.n_modes < 1)
    return bd_error_set(err, BD_ERR_INPUT, "bd_modes_solve", "n_modes must be >= 1, got 0");
  if (par.elements_per_span < 1)
    return bd_error_set(err, BD_ERR_INPUT, "bd_modes_solve",
                        "elements_per_span must be >= 1, got 0");
  int simple = bd_bridge_is_simple_uniform(b);
  if (par.method == BD_MODES_CLOSED_FORM && !simple)
    return bd_error_set(err, BD_ERR_INPUT, "bd_modes_solve",
                        "closed-form modes need one pinned-pinned uniform span "
                        "(got %zu span(s), %zu segment(s)); use FE",
                        b->n_spans, b->n_segments);
  if (par.method != BD_MODES_AUTO && par.method != BD_MODES_CLOSED_FORM &&
      par.method != BD_MODES_FE)
    return bd_error_set(err, BD_ERR_INPUT, "bd_modes_solve", "unknown method %d",
                        (int)par.method);
  bd_modes *m = calloc(1, sizeof *m);
  if (!m) return bd_error_set(err, BD_ERR_NOMEM, "bd_modes_solve", "modes");
  m->bridge = *b;
  m->L = bd_bridge_length(b);
  m->n_modes = par.n_modes;
  m->method = (par.method == BD_MODES_FE || (par.method == BD_MODES_AUTO && !simple))
                  ? BD_MODES_FE
                  : BD_MODES_CLOSED_FORM;
  m->omega = malloc(m->n_modes * sizeof *m->omega);
  if (!m->omega) {
    bd_modes_free(m);
    return bd_error_set(err, BD_ERR_NOMEM, "bd_modes_solve", "frequencies");
  }
  st = m->method == BD_MODES_FE ? solve_fe(m, par.elements_per_span, err)
                                : solve_closed_form(m, err);
  if (st != BD_OK) {
    bd_modes_free(m);
    return st;
  }
  *out = m;
  return BD_OK;
}

size_t bd_modes_count(const bd_modes *m) { return m ? m->n_modes : 0; }
bd_modes_method bd_modes_method_used(const bd_modes *m) {
  return m ? m->method : BD_MODES_AUTO;
}
double bd_modes_omega(const bd_modes *m, size_t i) {
  return (m && i < m->n_modes) ? m->omega[i] : 0.0;
}
double bd_modes_frequency(const bd_modes *m, size_t i) {
  return bd_modes_omega(m, i) / (2.0 * M_PI);
}
double bd_modes_damping(const bd_modes *m, size_t i) {
  return (m && i < m->n_modes) ? m->bridge.damping_ratio : 0.0;
}
double bd_modes_length(const bd_modes *m) { return m ? m->L : 0.0; }
const bd_bridge *bd_modes_bridge(const bd_modes *m) { return m ? &m->bridge : NULL; }

static void zero(double *a, size_t n) {
  if (a)
    for (size_t i = 0; i < n; i++) a[i] = 0.0;
}

/* Closed form: sin(k t), cos(k t) by rotation recurrence (one sin/cos per
 * call instead of one per mode; error grows like k * eps, harmless for the
 * few tens of modes kept).  The wave numbers come from the table (cf_k,
 * cf_ak: the same products as computed here before, so the same bits). */
static void eval_closed(const bd_modes *m, double x, double *phi, double *dphi,
                        double *ddphi, double *mom, double *shear) {
  double t = M_PI * x / m->L, c1 = cos(t), s1 = sin(t);
  double c = c1, s = s1, A = m->cf_amp;
  for (size_t i = 0; i < m->n_modes; i++) {
    double k = m->cf_k[i];
    if (phi) phi[i] = A * s;
    if (dphi) dphi[i] = A * k * c;
    if (ddphi) ddphi[i] = -A * k * k * s;
    if (mom) mom[i] = m->cf_EI * A * k * k * s;
    if (shear) shear[i] = m->cf_EI * A * k * k * k * c;
    double cn = c * c1 - s * s1;
    s = s * c1 + c * s1;
    c = cn;
  }
}

/* The closed form's shapes and slopes alone (an axle's contact, every step
 * of a crossing): the recurrence of eval_closed, the same operations in the
 * same order, in loops without the tests of the other outputs. */
static void closed_shapes(const bd_modes *m, double x, double *phi, double *dphi) {
  double t = M_PI * x / m->L, c1 = cos(t), s1 = sin(t);
  double c = c1, s = s1, A = m->cf_amp;
  const double *ak = m->cf_ak;
  size_t n = m->n_modes;
  if (!dphi) {
    for (size_t i = 0; i < n; i++) {
      phi[i] = A * s;
      double cn = c * c1 - s * s1;
      s = s * c1 + c * s1;
      c = cn;
    }
    return;
  }
  for (size_t i = 0; i < n; i++) {
    phi[i] = A * s;
    dphi[i] = ak[i] * c;
    double cn = c * c1 - s * s1;
    s = s * c1 + c * s1;
    c = cn;
  }
}

static void eval_fe(const bd_modes *m, double x, double *phi, double *dphi,
                    double *ddphi, double *mom, double *shear) {
  size_t e = bd_fe_find_element(m->x, m->n_nodes, x), nm = m->n_modes;
  double h = m->x[e + 1] - m->x[e], xi = (x - m->x[e]) / h;
  double N[4], dN[4], ddN[4], dddN[4];
  bd_fe_hermite(xi, h, N, dN, ddN, dddN);
  const double *w1 = m->w + e * nm, *t1 = m->th + e * nm;
  const double *w2 = w1 + nm, *t2 = t1 + nm;
  double EI = m->EI[e];
  for (size_t i = 0; i < nm; i++) {
    if (phi) phi[i] = N[0] * w1[i] + N[1] * t1[i] + N[2] * w2[i] + N[3] * t2[i];
    if (dphi) dphi[i] = dN[0] * w1[i] + dN[1] * t1[i] + dN[2] * w2[i] + dN[3] * t2[i];
    double dd = ddN[0] * w1[i] + ddN[1] * t1[i] + ddN[2] * w2[i] + ddN[3] * t2[i];
    if (ddphi) ddphi[i] = dd;
    if (mom) mom[i] = -EI * dd;
    if (shear)
      shear[i] = -EI * (dddN[0] * w1[i] + dddN[1] * t1[i] + dddN[2] * w2[i] +
                        dddN[3] * t2[i]);
  }
}

static void eval_any(const bd_modes *m, double x, double *phi, double *dphi,
                     double *ddphi, double *mom, double *shear) {
  if (!m) return;
  if (!(x >= 0.0 && x <= m->L)) {
    zero(phi, m->n_modes);
    zero(dphi, m->n_modes);
    zero(ddphi, m->n_modes);
    zero(mom, m->n_modes);
    zero(shear, m->n_modes);
    return;
  }
  if (m->method == BD_MODES_CLOSED_FORM && phi && !ddphi && !mom && !shear)
    closed_shapes(m, x, phi, dphi);
  else if (m->method == BD_MODES_CLOSED_FORM)
    eval_closed(m, x, phi, dphi, ddphi, mom, shear);
  else
    eval_fe(m, x, phi, dphi, ddphi, mom, shear);
}

void bd_modes_eval(const bd_modes *m, double x, double *phi, double *dphi,
                   double *ddphi) {
  eval_any(m, x, phi, dphi, ddphi, NULL, NULL);
}

void bd_modes_eval_at(const bd_modes *m, bd_load_point p, double *phi, double *dphi,
                      double *ddphi) {
  eval_any(m, p.x, phi, dphi, ddphi, NULL, NULL); /* the beam: y changes nothing */
}

void bd_modes_moment(const bd_modes *m, double x, double *out) {
  eval_any(m, x, NULL, NULL, NULL, out, NULL);
}

void bd_modes_shear(const bd_modes *m, double x, double *out) {
  eval_any(m, x, NULL, NULL, NULL, NULL, out);
}
