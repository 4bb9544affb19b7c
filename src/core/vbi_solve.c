/* vbi_solve.c - the linear solves of the VBI step.
 *
 * Method: dense LU with partial pivoting (written out for the small
 * systems here), and the structured solve that exploits the modal block:
 * Schur complement on the vehicle block with the bridge block inverted by
 * the Woodbury identity (diagonal modal matrix + one rank-one term per
 * elastic tyre on the bridge).  See the comment above bd_vbi_schur_factor.
 * Ref: Golub & Van Loan, Matrix Computations, 3.2 (LU with partial
 *      pivoting), 2.1.4 (Sherman-Morrison-Woodbury).
 */
#include <math.h>
#include <string.h>

#include "vbi_internal.h"

/* Dense LU with partial pivoting, row-major n x n, in place.  Written out
 * rather than gsl_linalg_LU_decomp: for the 10-40 unknowns here GSL's
 * column-by-column BLAS calls cost about twice the arithmetic (profiled in
 * bench/bench_vbi.c).  Returns 1 on an exactly zero pivot (as GSL); the
 * rows mix modal, mass, stiffness and constraint scales, so a relative
 * threshold would be wrong, and near-singularity shows as a non-finite
 * solution, which the caller checks. */
int bd_vbi_lu_factor(double *A, size_t n, size_t *piv) {
  for (size_t k = 0; k < n; k++) {
    size_t p = k;
    double best = fabs(A[k * n + k]);
    for (size_t i = k + 1; i < n; i++)
      if (fabs(A[i * n + k]) > best) {
        best = fabs(A[i * n + k]);
        p = i;
      }
    piv[k] = p;
    if (!(best > 0.0)) return 1;
    if (p != k)
      for (size_t j = 0; j < n; j++) {
        double t = A[k * n + j];
        A[k * n + j] = A[p * n + j];
        A[p * n + j] = t;
      }
    double inv = 1.0 / A[k * n + k];
    for (size_t i = k + 1; i < n; i++) {
      double l = A[i * n + k] * inv;
      if (l == 0.0) continue; /* the matrix is sparse: skip empty rows */
      A[i * n + k] = l;
      const double *rk = A + k * n;
      double *ri = A + i * n;
      for (size_t j = k + 1; j < n; j++) ri[j] -= l * rk[j];
    }
  }
  return 0;
}

void bd_vbi_lu_solve(const double *A, size_t n, const size_t *piv, const double *b,
                     double *x) {
  for (size_t i = 0; i < n; i++) x[i] = b[i];
  for (size_t k = 0; k < n; k++) {
    size_t p = piv[k];
    if (p != k) {
      double t = x[k];
      x[k] = x[p];
      x[p] = t;
    }
  }
  for (size_t i = 0; i < n; i++) {
    double s = x[i];
    for (size_t j = 0; j < i; j++) s -= A[i * n + j] * x[j];
    x[i] = s;
  }
  for (size_t i = n; i-- > 0;) {
    double s = x[i];
    for (size_t j = i + 1; j < n; j++) s -= A[i * n + j] * x[j];
    x[i] = s / A[i * n + i];
  }
}

/* ---- structured solve: Schur complement on the vehicle block --------
 * Unknowns [q (bridge); y (vehicle DOFs + multipliers)].  The bridge block
 * is A_bb = D + U V^T (D the modal diagonal, one rank-one term phi_c v_c^T
 * per elastic tyre on the bridge, v_c = (k_t + a1 c_t) phi_c + c_t v phi'_c);
 * the couplings are A_bv = Phi G^T, A_vb = H Psi^T with one column per
 * contact on the bridge (elastic: g = -(k_t + a1 c_t) e_axle, h = -e_axle,
 * psi = v_c; rigid: g = h = -e_row, psi = phi_c).  A_bb^-1 by Woodbury,
 *   S = A_vv - H (Psi^T A_bb^-1 Phi) G^T,
 * LU of S (vehicle size), q = A_bb^-1 (b_b - Phi G^T y).  Cost O(nm m^2 +
 * nr^3) instead of O((nm + nr)^3). */

static void wb_apply(const ws_t *w, const double *x, double *out) {
  size_t nm = w->nm, me = w->sc_me;
  double s[BD_VBI_MAX_CONTACTS], s2[BD_VBI_MAX_CONTACTS];
  for (size_t i = 0; i < nm; i++) out[i] = x[i] / w->sc_d[i];
  for (size_t c = 0; c < me; c++) {
    const double *v = w->sc_psi + c * nm;
    double t = 0.0;
    for (size_t i = 0; i < nm; i++) t += v[i] * out[i];
    s[c] = t;
  }
  if (me == 0) return;
  bd_vbi_lu_solve(w->sc_cap, me, w->sc_cappiv, s, s2);
  for (size_t c = 0; c < me; c++) {
    const double *ud = w->sc_ud + c * nm;
    for (size_t i = 0; i < nm; i++) out[i] -= ud[i] * s2[c];
  }
}

/* Build the bridge data and the Schur complement into w->Ad (nr x nr,
 * holding A_vv on entry). */
int bd_vbi_schur_factor(ws_t *w, double h) {
  nm_coef k = bd_vbi_newmark(w, h);
  size_t nm = w->nm, m = 0, me = 0;
  for (size_t i = 0; i < nm; i++)
    w->sc_d[i] = k.a0 + k.a1 * 2.0 * w->zeta[i] * w->omega[i] + w->omega[i] * w->omega[i];
  /* elastic contacts first (they carry the Woodbury terms), then rigid */
  for (int pass = 0; pass < 2; pass++)
    for (size_t c = 0; c < w->ncont; c++) {
      const contact_t *C = &w->con[c];
      if (C->dof == NONE || !C->contact || !on_bridge(w, C->x1) || (C->rigid != (pass == 1)))
        continue;
      const double *ph = w->phi + c * nm, *dph = w->dphi + c * nm;
      double *phi = w->sc_phi + m * nm, *psi = w->sc_psi + m * nm;
      memcpy(phi, ph, nm * sizeof(double));
      if (!C->rigid) {
        double kbb = C->kt + k.a1 * C->ct, vc = contact_speed(w, C);
        for (size_t i = 0; i < nm; i++) psi[i] = kbb * ph[i] + C->ct * vc * dph[i];
        w->sc_row[m] = C->dof - nm;
        w->sc_g[m] = -kbb;
        me++;
      } else {
        memcpy(psi, ph, nm * sizeof(double));
        size_t r = 0;
        while (r < w->ncon && !(w->con_kind[r] == CON_TYRE && w->con_index[r] == c)) r++;
        w->sc_row[m] = w->nv + r;
        w->sc_g[m] = -1.0;
      }
      m++;
    }
  w->sc_m = m;
  w->sc_me = me;
  /* Woodbury capacitance I + V^T D^-1 U over the elastic contacts */
  for (size_t c = 0; c < me; c++)
    for (size_t i = 0; i < nm; i++) w->sc_ud[c * nm + i] = w->sc_phi[c * nm + i] / w->sc_d[i];
  for (size_t a = 0; a < me; a++)
    for (size_t b = 0; b < me; b++) {
      double t = a == b ? 1.0 : 0.0;
      for (size_t i = 0; i < nm; i++) t += w->sc_psi[a * nm + i] * w->sc_ud[b * nm + i];
      w->sc_cap[a * me + b] = t;
    }
  if (me > 0 && bd_vbi_lu_factor(w->sc_cap, me, w->sc_cappiv)) return 1;
  /* X = A_bb^-1 Phi, Z = Psi^T X, S -= H Z G^T (h = -1) */
  for (size_t c = 0; c < m; c++) wb_apply(w, w->sc_phi + c * nm, w->sc_x + c * nm);
  size_t nr = w->nloc;
  for (size_t a = 0; a < m; a++)
    for (size_t b = 0; b < m; b++) {
      double z = 0.0;
      for (size_t i = 0; i < nm; i++) z += w->sc_psi[a * nm + i] * w->sc_x[b * nm + i];
      w->Ad[w->sc_row[a] * nr + w->sc_row[b]] += z * w->sc_g[b]; /* -(h z g), h = -1 */
    }
  return 0;
}

/* Solve with the factorised Schur complement; bd holds [b_b; b_v]. */
void bd_vbi_schur_solve(ws_t *w) {
  size_t nm = w->nm, nr = w->nloc - nm, m = w->sc_m;
  double *zb = w->sc_zb, *bv = w->bd + nm, *y = w->tmp2 + nm;
  wb_apply(w, w->bd, zb);
  for (size_t c = 0; c < m; c++) { /* b_v -= H Psi^T z_b, h = -1 */
    double t = 0.0;
    for (size_t i = 0; i < nm; i++) t += w->sc_psi[c * nm + i] * zb[i];
    bv[w->sc_row[c]] += t;
  }
  bd_vbi_lu_solve(w->Ad, nr, w->piv, bv, y);
  for (size_t i = 0; i < nm; i++) w->tmp2[i] = zb[i];
  for (size_t c = 0; c < m; c++) { /* q = z_b - X G^T y */
    double gy = w->sc_g[c] * y[w->sc_row[c]];
    for (size_t i = 0; i < nm; i++) w->tmp2[i] -= w->sc_x[c * nm + i] * gy;
  }
}

