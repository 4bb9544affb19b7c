/* fe_eigen.c - private: the lowest eigenpairs of the constrained FE beam
 * problem K v = lambda M v.
 *
 * Method: two solvers.
 *  - dense: gsl_eigen_gensymmv on the full matrices, sorted ascending
 *    (gsl_eigen_gensymmv_sort); O(n^3), used up to BD_FE_EIGEN_DENSE_MAX DOFs;
 *  - subspace iteration (Bathe & Wilson) on the banded matrices: the free DOFs
 *    of a Hermite beam mesh are numbered node by node, so K and M have
 *    half-bandwidth 3; K = L D L^T is factorised once, p = max(2q, q + 8)
 *    vectors are iterated X <- K^-1 M X with a Rayleigh-Ritz step (GSL
 *    gensymmv on p x p) each time.  Eigenvalues converge like
 *    (lambda_i/lambda_p+1)^2k and vectors like (lambda_i/lambda_p+1)^k, so the
 *    iteration continues, once the eigenvalues have settled, for as many
 *    iterations again.  A Sturm sequence check (the number of negative pivots
 *    of K - sigma M equals the number of eigenvalues below sigma) proves that
 *    no mode was missed; otherwise, or without convergence, the dense solver
 *    is used.
 * Both return mass-normalised vectors (GSL's have unit Euclidean norm).
 * Ref: Bathe, Finite Element Procedures (1996) sections 11.6 (subspace
 * iteration) and 11.4.3 (Sturm sequence check).
 */
#include "fe_eigen.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>

#define BW 3      /* half-bandwidth of the Hermite beam matrices */
#define BWS (BW + 1)
/* Relative change of the q kept Ritz values that counts as settled. */
#define BD_SUBSPACE_RTOL 1e-12
#define BD_SUBSPACE_MAXIT 300
/* Sturm shift just above the q-th eigenvalue (relative). */
#define BD_STURM_SHIFT_RTOL 1e-7
/* A pivot below this fraction of its diagonal entry is a failure. */
#define BD_PIVOT_RTOL 1e-14

/* ---------------------------------------------------------------- dense */

static double m_norm2_dense(const gsl_matrix *M, const gsl_vector *v) {
  double s = 0.0;
  for (size_t r = 0; r < M->size1; r++) {
    double row = 0.0;
    for (size_t c = 0; c < M->size2; c++) row += gsl_matrix_get(M, r, c) * gsl_vector_get(v, c);
    s += gsl_vector_get(v, r) * row;
  }
  return s;
}

static bd_status eigen_dense(const bd_fe_mesh *mesh, size_t q, double *lambda,
                             gsl_matrix *V, bd_error *err) {
  size_t n = mesh->n_free;
  gsl_matrix *K = gsl_matrix_alloc(n, n), *M = gsl_matrix_alloc(n, n);
  gsl_matrix *Mc = gsl_matrix_alloc(n, n), *evec = gsl_matrix_alloc(n, n);
  gsl_vector *eval = gsl_vector_alloc(n);
  gsl_eigen_gensymmv_workspace *ws = gsl_eigen_gensymmv_alloc(n);
  bd_status st = BD_OK;
  if (!K || !M || !Mc || !evec || !eval || !ws) {
    st = bd_error_set(err, BD_ERR_NOMEM, "bd_modes_solve", "eigenproblem of %zu DOFs", n);
    goto done;
  }
  bd_fe_assemble(mesh, K, M);
  gsl_matrix_memcpy(Mc, M);
  int gs = gsl_eigen_gensymmv(K, M, eval, evec, ws);
  if (gs == GSL_SUCCESS) gs = gsl_eigen_gensymmv_sort(eval, evec, GSL_EIGEN_SORT_VAL_ASC);
  if (gs != GSL_SUCCESS) {
    st = bd_error_set(err, BD_ERR_NUMERIC, "bd_modes_solve",
                      "gsl_eigen_gensymmv failed on %zu DOFs: %s", n, gsl_strerror(gs));
    goto done;
  }
  for (size_t i = 0; i < q; i++) {
    gsl_vector_view v = gsl_matrix_column(evec, i);
    double n2 = m_norm2_dense(Mc, &v.vector);
    if (!(isfinite(n2) && n2 > 0.0)) {
      st = bd_error_set(err, BD_ERR_NUMERIC, "bd_modes_solve",
                        "mode %zu has modal mass %g (must be > 0)", i + 1, n2);
      goto done;
    }
    gsl_vector_scale(&v.vector, 1.0 / sqrt(n2));
    gsl_matrix_set_col(V, i, &v.vector);
    lambda[i] = gsl_vector_get(eval, i);
  }
done:
  gsl_eigen_gensymmv_free(ws);
  gsl_vector_free(eval);
  gsl_matrix_free(evec);
  gsl_matrix_free(Mc);
  gsl_matrix_free(M);
  gsl_matrix_free(K);
  return st;
}

/* --------------------------------------------------------------- banded */

/* Lower band: A(i, j), 0 <= i - j <= BW, at a[i * BWS + (i - j)]. */
static void assemble_band(const bd_fe_mesh *mesh, double *Kb, double *Mb) {
  double ke[16], me[16];
  size_t n = mesh->n_free;
  memset(Kb, 0, n * BWS * sizeof *Kb);
  memset(Mb, 0, n * BWS * sizeof *Mb);
  for (size_t e = 0; e < mesh->n_el; e++) {
    double h = mesh->x[e + 1] - mesh->x[e];
    bd_fe_beam_stiffness(mesh->EI[e], h, ke);
    bd_fe_beam_mass(mesh->mass[e], h, me);
    for (size_t i = 0; i < 4; i++) {
      long gi = mesh->dof_map[2 * e + i];
      for (size_t j = 0; j < 4 && gi >= 0; j++) {
        long gj = mesh->dof_map[2 * e + j];
        if (gj < 0 || gj > gi) continue;
        size_t idx = (size_t)gi * BWS + (size_t)(gi - gj);
        Kb[idx] += ke[4 * i + j];
        Mb[idx] += me[4 * i + j];
      }
    }
  }
}

/* y = A x for a symmetric band matrix. */
static void band_matvec(const double *A, size_t n, const double *x, size_t xs,
                        double *y, size_t ys) {
  for (size_t i = 0; i < n; i++) y[i * ys] = 0.0;
  for (size_t i = 0; i < n; i++)
    for (size_t d = 0; d <= BW && d <= i; d++) {
      double a = A[i * BWS + d];
      y[i * ys] += a * x[(i - d) * xs];
      if (d > 0) y[(i - d) * ys] += a * x[i * xs];
    }
}

/* In-place L D L^T (no pivoting): L(i,j) over A(i,j), D(i) over A(i,i).
 * Returns the number of negative pivots, or -1 on a vanishing pivot. */
static long band_ldlt(double *A, size_t n) {
  long neg = 0;
  for (size_t i = 0; i < n; i++) {
    size_t j0 = i > BW ? i - BW : 0;
    double *ri = A + i * BWS;
    for (size_t j = j0; j < i; j++) {
      const double *rj = A + j * BWS;
      double s = ri[i - j];
      for (size_t k = j0; k < j; k++) s -= ri[i - k] * rj[j - k] * A[k * BWS];
      ri[i - j] = s / rj[0];
    }
    double d = ri[0], a0 = fabs(ri[0]);
    for (size_t k = j0; k < i; k++) d -= ri[i - k] * ri[i - k] * A[k * BWS];
    if (!(fabs(d) > BD_PIVOT_RTOL * a0)) return -1;
    ri[0] = d;
    if (d < 0.0) neg++;
  }
  return neg;
}

/* Solve (L D L^T) x = b in place (x strided by xs). */
static void band_solve(const double *LD, size_t n, double *x, size_t xs) {
  for (size_t i = 0; i < n; i++) {
    size_t j0 = i > BW ? i - BW : 0;
    for (size_t k = j0; k < i; k++) x[i * xs] -= LD[i * BWS + (i - k)] * x[k * xs];
  }
  for (size_t i = 0; i < n; i++) x[i * xs] /= LD[i * BWS];
  for (size_t i = n; i-- > 0;)
    for (size_t r = i + 1; r < n && r <= i + BW; r++)
      x[i * xs] -= LD[r * BWS + (r - i)] * x[r * xs];
}

/* Deterministic start vectors: diag(M), then xorshift64 noise in [-1, 1). */
static void start_vectors(const double *Mb, gsl_matrix *X) {
  uint64_t s = 0x9E3779B97F4A7C15u;
  for (size_t i = 0; i < X->size1; i++)
    for (size_t j = 0; j < X->size2; j++) {
      s ^= s << 13;
      s ^= s >> 7;
      s ^= s << 17;
      double r = (double)(s >> 11) / 9007199254740992.0 * 2.0 - 1.0;
      gsl_matrix_set(X, i, j, j == 0 ? Mb[i * BWS] : r);
    }
}

typedef struct {
  size_t n, p;
  double *Kb, *Mb, *LD;
  gsl_matrix *X, *Y, *Xb, *Kr, *Mr, *Q;
  gsl_vector *ev;
  gsl_eigen_gensymmv_workspace *ws;
} subspace_ws;

static void subspace_free(subspace_ws *w) {
  free(w->Kb);
  free(w->Mb);
  free(w->LD);
  gsl_matrix_free(w->X);
  gsl_matrix_free(w->Y);
  gsl_matrix_free(w->Xb);
  gsl_matrix_free(w->Kr);
  gsl_matrix_free(w->Mr);
  gsl_matrix_free(w->Q);
  gsl_vector_free(w->ev);
  gsl_eigen_gensymmv_free(w->ws);
}

static int subspace_alloc(subspace_ws *w, size_t n, size_t p) {
  memset(w, 0, sizeof *w);
  w->n = n;
  w->p = p;
  w->Kb = malloc(n * BWS * sizeof *w->Kb);
  w->Mb = malloc(n * BWS * sizeof *w->Mb);
  w->LD = malloc(n * BWS * sizeof *w->LD);
  w->X = gsl_matrix_alloc(n, p);
  w->Y = gsl_matrix_alloc(n, p);
  w->Xb = gsl_matrix_alloc(n, p);
  w->Kr = gsl_matrix_alloc(p, p);
  w->Mr = gsl_matrix_alloc(p, p);
  w->Q = gsl_matrix_alloc(p, p);
  w->ev = gsl_vector_alloc(p);
  w->ws = gsl_eigen_gensymmv_alloc(p);
  return w->Kb && w->Mb && w->LD && w->X && w->Y && w->Xb && w->Kr && w->Mr &&
         w->Q && w->ev && w->ws;
}

static void band_apply_cols(const double *A, const gsl_matrix *X, gsl_matrix *Y) {
  for (size_t j = 0; j < X->size2; j++)
    band_matvec(A, X->size1, X->data + j, X->tda, Y->data + j, Y->tda);
}

/* One iteration: X <- K^-1 M X, Rayleigh-Ritz.  0 on success. */
static int subspace_step(subspace_ws *w) {
  band_apply_cols(w->Mb, w->X, w->Y);              /* Y = M X */
  gsl_matrix_memcpy(w->Xb, w->Y);
  for (size_t j = 0; j < w->p; j++) band_solve(w->LD, w->n, w->Xb->data + j, w->Xb->tda);
  int gs = gsl_blas_dgemm(CblasTrans, CblasNoTrans, 1.0, w->Xb, w->Y, 0.0, w->Kr);
  band_apply_cols(w->Mb, w->Xb, w->Y);             /* Y = M Xb */
  if (gs == GSL_SUCCESS) gs = gsl_blas_dgemm(CblasTrans, CblasNoTrans, 1.0, w->Xb, w->Y, 0.0, w->Mr);
  if (gs != GSL_SUCCESS) return gs;
  for (size_t i = 0; i < w->p; i++)                 /* symmetric to round-off */
    for (size_t j = 0; j < i; j++) {
      double k = 0.5 * (gsl_matrix_get(w->Kr, i, j) + gsl_matrix_get(w->Kr, j, i));
      double m = 0.5 * (gsl_matrix_get(w->Mr, i, j) + gsl_matrix_get(w->Mr, j, i));
      gsl_matrix_set(w->Kr, i, j, k);
      gsl_matrix_set(w->Kr, j, i, k);
      gsl_matrix_set(w->Mr, i, j, m);
      gsl_matrix_set(w->Mr, j, i, m);
    }
  gs = gsl_eigen_gensymmv(w->Kr, w->Mr, w->ev, w->Q, w->ws);
  if (gs == GSL_SUCCESS) gs = gsl_eigen_gensymmv_sort(w->ev, w->Q, GSL_EIGEN_SORT_VAL_ASC);
  if (gs == GSL_SUCCESS) gs = gsl_blas_dgemm(CblasNoTrans, CblasNoTrans, 1.0, w->Xb, w->Q, 0.0, w->X);
  return gs;
}

/* Number of eigenvalues below sigma (Sturm), or -1 on failure. */
static long sturm_count(subspace_ws *w, double sigma) {
  for (size_t i = 0; i < w->n * BWS; i++) w->LD[i] = w->Kb[i] - sigma * w->Mb[i];
  return band_ldlt(w->LD, w->n);
}

/* 1 when q converged modes were found, Sturm-checked, into lambda and V. */
static int eigen_subspace(const bd_fe_mesh *mesh, size_t q, double *lambda,
                          gsl_matrix *V) {
  size_t n = mesh->n_free, p = 2 * q > q + 8 ? 2 * q : q + 8;
  if (p > n) return 0;
  subspace_ws w;
  int ok = subspace_alloc(&w, n, p);
  if (ok) {
    assemble_band(mesh, w.Kb, w.Mb);
    memcpy(w.LD, w.Kb, n * BWS * sizeof *w.LD);
    ok = band_ldlt(w.LD, n) == 0; /* K is positive definite */
  }
  if (ok) {
    start_vectors(w.Mb, w.X);
    size_t settled = 0, it = 0;
    double *old = lambda; /* previous Ritz values, reused as scratch */
    for (size_t i = 0; i < q; i++) old[i] = HUGE_VAL;
    for (it = 1; it <= BD_SUBSPACE_MAXIT && ok; it++) {
      ok = subspace_step(&w) == GSL_SUCCESS;
      double worst = 0.0;
      for (size_t i = 0; i < q && ok; i++) {
        double l = gsl_vector_get(w.ev, i);
        worst = fmax(worst, fabs(l - old[i]) / fabs(l));
        old[i] = l;
      }
      if (!settled && worst <= BD_SUBSPACE_RTOL) settled = it;
      if (settled && it >= 2 * settled) break;
    }
    ok = ok && settled && it <= BD_SUBSPACE_MAXIT;
  }
  if (ok) {
    double lq = gsl_vector_get(w.ev, q - 1);
    ok = lq > 0.0 && sturm_count(&w, lq * (1.0 + BD_STURM_SHIFT_RTOL)) == (long)q;
  }
  for (size_t i = 0; i < q && ok; i++) {
    gsl_vector_view x = gsl_matrix_column(w.X, i);
    gsl_vector_view y = gsl_matrix_column(w.Y, i);
    band_matvec(w.Mb, n, x.vector.data, x.vector.stride, y.vector.data, y.vector.stride);
    double n2;
    gsl_blas_ddot(&x.vector, &y.vector, &n2);
    ok = isfinite(n2) && n2 > 0.0;
    if (!ok) break;
    gsl_vector_scale(&x.vector, 1.0 / sqrt(n2));
    gsl_matrix_set_col(V, i, &x.vector);
    lambda[i] = gsl_vector_get(w.ev, i);
  }
  subspace_free(&w);
  return ok;
}

bd_status bd_fe_eigen_lowest(const bd_fe_mesh *mesh, size_t q,
                             bd_fe_eigen_method method, double *lambda,
                             gsl_matrix *V, bd_fe_eigen_method *used,
                             bd_error *err) {
  if (method == BD_FE_EIGEN_AUTO)
    method = mesh->n_free > BD_FE_EIGEN_DENSE_MAX ? BD_FE_EIGEN_SUBSPACE : BD_FE_EIGEN_DENSE;
  if (method == BD_FE_EIGEN_SUBSPACE && eigen_subspace(mesh, q, lambda, V)) {
    if (used) *used = BD_FE_EIGEN_SUBSPACE;
    return BD_OK;
  }
  if (used) *used = BD_FE_EIGEN_DENSE;
  return eigen_dense(mesh, q, lambda, V, err);
}
