/* vbi_exact.c - the exact-modal coupled step of the VBI solver (vbi.h,
 * BD_VBI_EXACT_MODAL).
 *
 * Method.  Over a step of length h every bridge mode obeys
 *   q_i'' + 2 zeta_i w_i q_i' + w_i^2 q_i = f_i(t),  f_i = sum_c phi_i(x_c) F_c,
 * and with f_i linear within the step its exact solution is
 *   q1 = qf + d_i f1,  q1' = vf + d2_i f1          (modal_step.h)
 * where qf, vf collect the start state, the start force f0 and the known
 * forces at the end (constant axle forces), and f1 the unknown tyre forces
 * at the end.  The bridge under contact c then moves by
 *   w_c  = phi_c.qf + sum_d G_cd F_d,               G_cd = sum_i phi_ic d_i phi_id,
 *   w_c' = phi_c.vf + v phi_c'.qf + sum_d K_cd F_d, K_cd = sum_i (phi_ic d2_i + v phi_ic' d_i) phi_id,
 * so the bridge enters the step only through the m x m matrices G, K of the
 * contacts on the bridge: the coupled step is the vehicle's Newmark system
 * (unchanged, vbi_step.c, with the tyres on rigid ground) plus one unknown
 * per contact force,
 *   elastic tyre: F_c = P_c + k_t (u_a - w_c + r_c) + c_t (u_a' - w_c' + v r_c'),
 *                 the axle row gains -k_t w_c - c_t w_c' (the ground moves);
 *   rigid tyre:   u_a - w_c = -r_c (its constraint row), F_c = P_c + lambda_c,
 * all at the step end (implicit, so unconditionally stable; second order:
 * trapezoidal vehicle, linear force interpolation for the modes).  The
 * vehicle block A_vv is eliminated by its Schur complement: with
 * Z = A_vv^-1 E_R (one column per contact, computed when A_vv is factorised)
 * the contact forces solve an m x m system; A_vv is refactorised only when
 * it changes (an event, another h), never because a contact moved.  A_vv
 * is block diagonal by vehicle (joints, tyre and slider constraints stay
 * within one vehicle): each vehicle's block is factorised and inverted on
 * its own, so a step solves it with one small matrix-vector product per
 * vehicle (the same step, per vehicle, off the bridge).
 * Cost per step O(nm m^2 + m^3 + sum_k nloc_k^2), linear in the number of
 * modes and of vehicles (m: contacts on the bridge).
 * Ref: Nigam & Jennings (1969) / Chopra, Dynamics of Structures, 5.2;
 *      Newmark (1959); Golub & Van Loan 3.2 (LU).
 */
#include <math.h>
#include <string.h>

#include "vbi_internal.h"

static const char *const FN = "bd_vbi_run";

/* Coefficients for step h: the main step is cached in ex_coef, the last
 * other step (an event cut) in ex_coef2. */
static bd_status coefs(ws_t *w, double h, const bd_sdof_coef **out, bd_error *err) {
  if (w->ex_h == 0.0 || h == w->ex_h) {
    if (w->ex_h != h) {
      for (size_t i = 0; i < w->nm; i++) {
        bd_status st = bd_sdof_coef_exact(w->omega[i], w->zeta[i], h, FN, &w->ex_coef[i], err);
        if (st) return st;
      }
      w->ex_h = h;
    }
    *out = w->ex_coef;
    return BD_OK;
  }
  if (h != w->ex_h2) {
    w->ex_h2 = 0.0;
    for (size_t i = 0; i < w->nm; i++) {
      bd_status st = bd_sdof_coef_exact(w->omega[i], w->zeta[i], h, FN, &w->ex_coef2[i], err);
      if (st) return st;
    }
    w->ex_h2 = h;
  }
  *out = w->ex_coef2;
  return BD_OK;
}

/* The vehicle owning global vehicle DOF g (a vehicle without DOFs owns
 * none: the next one starts at the same index). */
static size_t dof_vehicle(const ws_t *w, size_t g) {
  size_t k = 0;
  while (k + 1 < w->nveh && g >= w->veh[k + 1].dof0) k++;
  return k;
}

/* The vehicle of local row i of the vehicle block: a DOF or a constraint. */
static size_t row_vehicle(const ws_t *w, size_t i) {
  if (i < w->nv) return dof_vehicle(w, w->nm + i);
  size_t r = i - w->nv, id = w->con_index[r];
  if (w->con_kind[r] == CON_JOINT) return dof_vehicle(w, w->jt[id].dof_a);
  if (w->con_kind[r] == CON_TYRE) return w->con[id].veh;
  return dof_vehicle(w, w->fr[id].dof_a);
}

/* Group the rows of A_vv (in w->Ad) by vehicle.  Should an entry couple two
 * vehicles (nothing does today) the whole matrix is one block, so the solve
 * stays exact whatever the model. */
static void blocks_build(ws_t *w) {
  size_t nloc = w->nloc, nb = w->nveh, cnt[BD_VBI_MAX_VEHICLES + 1] = {0};
  for (size_t i = 0; i < nloc; i++) w->bk_of[i] = row_vehicle(w, i);
  for (size_t i = 0; i < nloc && nb > 1; i++)
    for (size_t j = 0; j < nloc; j++)
      if (w->Ad[i * nloc + j] != 0.0 && w->bk_of[i] != w->bk_of[j]) nb = 1;
  for (size_t i = 0; i < nloc; i++) {
    if (nb == 1) w->bk_of[i] = 0;
    cnt[w->bk_of[i] + 1]++;
  }
  w->bk_off[0] = w->bk_ioff[0] = 0;
  for (size_t k = 0; k < nb; k++) {
    w->bk_off[k + 1] = w->bk_off[k] + cnt[k + 1];
    w->bk_ioff[k + 1] = w->bk_ioff[k] + cnt[k + 1] * cnt[k + 1];
    cnt[k + 1] = 0; /* now the fill count */
  }
  for (size_t i = 0; i < nloc; i++) {
    size_t k = w->bk_of[i];
    w->bk_pos[i] = cnt[k + 1]++;
    w->bk_idx[w->bk_off[k] + w->bk_pos[i]] = i;
  }
  for (size_t k = 0; k < nb; k++) {
    const size_t *idx = w->bk_idx + w->bk_off[k];
    size_t n = w->bk_off[k + 1] - w->bk_off[k], q = 0;
    while (q < n && idx[q] == idx[0] + q) q++;
    w->bk_contig[k] = q == n;
  }
  w->bk_n = nb;
}

/* LU of each block and its explicit inverse, stored by columns (a step then
 * costs one small matrix-vector product per vehicle instead of the
 * triangular solves of the whole block, bd_cols_dot_add).  Returns 1 on
 * a zero pivot. */
static int blocks_factor(ws_t *w) {
  size_t nloc = w->nloc;
  double *e = w->tmp, *col = w->tmp + nloc;
  for (size_t k = 0; k < w->bk_n; k++) {
    size_t n = w->bk_off[k + 1] - w->bk_off[k];
    const size_t *idx = w->bk_idx + w->bk_off[k];
    double *lu = w->bk_lu, *inv = w->bk_inv + w->bk_ioff[k];
    for (size_t p = 0; p < n; p++)
      for (size_t q = 0; q < n; q++) lu[p * n + q] = w->Ad[idx[p] * nloc + idx[q]];
    if (n > 0 && bd_vbi_lu_factor(lu, n, w->bk_piv)) return 1;
    for (size_t q = 0; q < n; q++) {
      memset(e, 0, n * sizeof *e);
      e[q] = 1.0;
      bd_vbi_lu_solve(lu, n, w->bk_piv, e, col);
      memcpy(inv + q * n, col, n * sizeof *col); /* by columns (bd_vbi_vehicle_solve) */
    }
  }
  return 0;
}

/* y = A_vv^-1 b: one product per vehicle block, or the dense LU. */
void bd_vbi_vehicle_solve(ws_t *w, const double *b, double *y) {
  if (w->bk_n == 0) {
    if (w->nloc > 0) bd_vbi_lu_solve(w->Ad, w->nloc, w->piv, b, y);
    return;
  }
  double *g = w->bk_lu, *s = w->bk_lu + w->nloc; /* scratch between factorisations */
  for (size_t k = 0; k < w->bk_n; k++) {
    if (w->bk_n == w->nveh && w->veh[k].detached) continue; /* held (vbi_multirate.c) */
    size_t n = w->bk_off[k + 1] - w->bk_off[k];
    const size_t *idx = w->bk_idx + w->bk_off[k];
    if (w->bk_contig[k] && n > 0) { /* its rows in one run: no gather, no scatter */
      memset(y + idx[0], 0, n * sizeof *y);
      bd_cols_dot_add(w->bk_inv + w->bk_ioff[k], n, b + idx[0], n, n, y + idx[0]);
      continue;
    }
    for (size_t q = 0; q < n; q++) {
      g[q] = b[idx[q]];
      s[q] = 0.0;
    }
    bd_cols_dot_add(w->bk_inv + w->bk_ioff[k], n, g, n, n, s);
    for (size_t p = 0; p < n; p++) y[idx[p]] = s[p];
  }
}

/* Column Z_c = A_vv^-1 e_R of local row R into z (nloc). */
static void vehicle_column(ws_t *w, size_t R, double *z) {
  size_t nloc = w->nloc;
  if (w->bk_n == 0) {
    double *e = w->ex_y;
    memset(e, 0, nloc * sizeof *e);
    e[R] = 1.0;
    bd_vbi_lu_solve(w->Ad, nloc, w->piv, e, z);
    return;
  }
  size_t k = w->bk_of[R], n = w->bk_off[k + 1] - w->bk_off[k], pR = w->bk_pos[R];
  const size_t *idx = w->bk_idx + w->bk_off[k];
  const double *inv = w->bk_inv + w->bk_ioff[k];
  memset(z, 0, nloc * sizeof *z);
  for (size_t p = 0; p < n; p++) z[idx[p]] = inv[pR * n + p]; /* column pR */
}

/* Factorise the vehicle block (tyres on rigid ground), per vehicle unless
 * the dense solver is asked for, and the columns Z_c = A_vv^-1 e_R(c) of
 * every contact in contact. */
static bd_status factor_vehicle(ws_t *w, double t1, double h, bd_error *err) {
  int act = w->active;
  w->active = 0;
  bd_vbi_assemble_matrix(w, h);
  w->active = act;
  size_t nloc = w->nloc;
  w->bk_n = 0;
  int bad = 0;
  if (w->p->solver == BD_VBI_SOLVER_DENSE) {
    bad = nloc > 0 && bd_vbi_lu_factor(w->Ad, nloc, w->piv);
  } else {
    blocks_build(w);
    bad = blocks_factor(w);
  }
  if (bad)
    return bd_error_set(err, BD_ERR_NUMERIC, FN,
                        "singular VBI system at t = %g s, h = %g s (a free body or a "
                        "constraint that cannot hold)",
                        t1, h);
  for (size_t c = 0; c < w->ncont; c++) {
    const contact_t *C = &w->con[c];
    if (C->dof == NONE || !C->contact) continue;
    size_t R = C->dof - w->nm;
    if (C->rigid) {
      size_t r = 0;
      while (r < w->ncon && !(w->con_kind[r] == CON_TYRE && w->con_index[r] == c)) r++;
      R = w->nv + r;
    }
    w->ex_rc[c] = R;
    vehicle_column(w, R, w->ex_z + c * nloc);
  }
  w->factor_h = h;
  w->factor_valid = 1;
  return BD_OK;
}

/* One pass of modal_force: f[i] = f0 + F0 p0[i] + F1 p1[i] in that order,
 * f0 = 0.0 on the first pass (as added into a zeroed array: 0.0 + -0.0 is
 * +0.0), else f[i]; only the F0 term when p1 is NULL.  Two modes per
 * iteration on pointers that do not alias: the compiler packs each pair
 * into one SIMD register, whose lanes do the scalar operations. */
static inline void force_pass(double *restrict f, size_t nm, int first, double F0,
                              const double *restrict p0, double F1,
                              const double *restrict p1) {
  size_t i = 0;
  if (first && p1) {
    for (; i + 2 <= nm; i += 2) {
      f[i] = 0.0 + F0 * p0[i] + F1 * p1[i];
      f[i + 1] = 0.0 + F0 * p0[i + 1] + F1 * p1[i + 1];
    }
    if (i < nm) f[i] = 0.0 + F0 * p0[i] + F1 * p1[i];
  } else if (first) {
    for (; i + 2 <= nm; i += 2) {
      f[i] = 0.0 + F0 * p0[i];
      f[i + 1] = 0.0 + F0 * p0[i + 1];
    }
    if (i < nm) f[i] = 0.0 + F0 * p0[i];
  } else if (p1) {
    for (; i + 2 <= nm; i += 2) {
      f[i] = f[i] + F0 * p0[i] + F1 * p1[i];
      f[i + 1] = f[i + 1] + F0 * p0[i + 1] + F1 * p1[i + 1];
    }
    if (i < nm) f[i] = f[i] + F0 * p0[i] + F1 * p1[i];
  } else {
    for (; i + 2 <= nm; i += 2) {
      f[i] += F0 * p0[i];
      f[i + 1] += F0 * p0[i + 1];
    }
    if (i < nm) f[i] += F0 * p0[i];
  }
}

/* The modal force f[i] = sum_j F_j p_j[i] of n contact forces F_j with
 * modal values p_j[nm], each sum from 0.0 in ascending j; two forces per
 * pass over the modes. */
static void modal_force(double *f, size_t nm, const double *F, const double *const *p,
                        size_t n) {
  if (n == 0) {
    memset(f, 0, nm * sizeof *f);
    return;
  }
  size_t j = 0;
  for (; j + 2 <= n; j += 2) force_pass(f, nm, j == 0, F[j], p[j], F[j + 1], p[j + 1]);
  if (j < n) force_pass(f, nm, j == 0, F[j], p[j], 0.0, NULL);
}

/* Free response of the modes over the step: start state and start force
 * (accepted contact forces at the accepted positions), plus the constant
 * axle forces at the end. */
static void free_response(ws_t *w, const bd_sdof_coef *cf) {
  size_t nm = w->nm, n0 = 0, nk = 0;
  double *f0 = w->ex_f, *fk = w->ex_f + nm;
  double F0[BD_VBI_MAX_CONTACTS], Fk[BD_VBI_MAX_CONTACTS];
  const double *p0[BD_VBI_MAX_CONTACTS], *pk[BD_VBI_MAX_CONTACTS];
  for (size_t l = 0; l < w->n_live; l++) {
    size_t c = w->live[l];
    const contact_t *C = &w->con[c];
    if (C->F != 0.0 && on_bridge(w, C->x)) F0[n0] = C->F, p0[n0++] = w->phi0 + c * nm;
    if (C->dof == NONE && on_bridge(w, C->x1)) Fk[nk] = C->P, pk[nk++] = w->phi + c * nm;
  }
  modal_force(f0, nm, F0, p0, n0);
  modal_force(fk, nm, Fk, pk, nk);
  for (size_t i = 0; i < nm; i++) {
    const bd_sdof_coef *k = &cf[i];
    double q0 = w->u[i], v0 = w->v[i];
    w->ex_qf[i] = k->a * q0 + k->b * v0 + k->c * f0[i] + k->d * fk[i];
    w->ex_vf[i] = k->a2 * q0 + k->b2 * v0 + k->c2 * f0[i] + k->d2 * fk[i];
  }
}

/* Entry W_ab of A_vF from G_ab and K_ab (rigid tyre: its constraint row);
 * the tyre's values as locals (a store to W could alias them). */
typedef struct {
  int rigid;
  double kt, ct;
} tyre_t;
static inline double coupling(tyre_t T, double g, double k) {
  return T.rigid ? -g : -(T.kt * g + T.ct * k);
}

/* Row a of the couplings: W_ab = coupling(G_ab, K_ab) with G_ab = x.rows_b
 * and K_ab = y.rows_b (rows_b = rows + list[b] n), each dot product in
 * ascending order.  Two contacts b per pass over the modes: four
 * independent sums that share the loads of x and y. */
static void coupling_row(const contact_t *C, const double *x, const double *y,
                         const double *rows, const size_t *list, size_t m, size_t n,
                         double *Wa) {
  tyre_t T = {C->rigid, C->kt, C->ct};
  size_t b = 0;
  for (; b + 2 <= m; b += 2) {
    const double *p0 = rows + list[b] * n, *p1 = rows + list[b + 1] * n;
    double g0 = 0.0, k0 = 0.0, g1 = 0.0, k1 = 0.0;
    for (size_t i = 0; i < n; i++) {
      g0 += x[i] * p0[i];
      k0 += y[i] * p0[i];
      g1 += x[i] * p1[i];
      k1 += y[i] * p1[i];
    }
    Wa[b] = coupling(T, g0, k0);
    Wa[b + 1] = coupling(T, g1, k1);
  }
  if (b < m) {
    const double *pb = rows + list[b] * n;
    double g = 0.0, k = 0.0;
    for (size_t i = 0; i < n; i++) {
      g += x[i] * pb[i];
      k += y[i] * pb[i];
    }
    Wa[b] = coupling(T, g, k);
  }
}

/* The contacts coupled to the bridge, their G/K couplings W (the rows of
 * A_vF), the bridge terms of the vehicle rhs and the rhs of the force rows. */
static size_t couple(ws_t *w, const bd_sdof_coef *cf, double h) {
  size_t nm = w->nm, m = 0;
  nm_coef k = bd_vbi_newmark(w, h);
  for (size_t l = 0; l < w->n_live; l++) {
    size_t c = w->live[l];
    const contact_t *C = &w->con[c];
    if (C->dof != NONE && C->contact && on_bridge(w, C->x1)) w->ex_list[m++] = c;
  }
  double *dk = w->scratch, *d2k = w->scratch + nm; /* d_i phi_a, work */
  const double *qf = w->ex_qf, *vf = w->ex_vf;
  for (size_t a = 0; a < m; a++) {
    const contact_t *C = &w->con[w->ex_list[a]];
    const double *pa = w->phi + w->ex_list[a] * nm, *dpa = w->dphi + w->ex_list[a] * nm;
    double va = contact_speed(w, C);
    /* one pass over the modes: the factors of G, K and the three dot
     * products of the bridge motion under a (phi.qf, phi.vf, phi'.qf) */
    double wq = 0.0, wv = 0.0, wd = 0.0;
    for (size_t i = 0; i < nm; i++) {
      dk[i] = cf[i].d * pa[i];
      d2k[i] = cf[i].d2 * pa[i] + va * cf[i].d * dpa[i];
      wq += pa[i] * qf[i];
      wv += pa[i] * vf[i];
      wd += dpa[i] * qf[i];
    }
    coupling_row(C, dk, d2k, w->phi, w->ex_list, m, nm, w->ex_W + a * m);
    wv += va * wd;
    size_t R = w->ex_rc[w->ex_list[a]];
    if (C->rigid) {
      w->bd[R] += wq;
      w->ex_dg[a] = -1.0;
      w->ex_bf[a] = C->P;
    } else {
      double ya = k.a1 * w->u[C->dof] + w->v[C->dof];
      w->bd[R] += C->kt * wq + C->ct * wv;
      w->ex_dg[a] = -(C->kt + k.a1 * C->ct);
      w->ex_bf[a] = C->P + C->kt * (C->r1 - wq) + C->ct * (va * C->s1 - ya - wv);
    }
  }
  return m;
}

/* z[i] -= Z_e[i] s_e for e = 0..q-1 in ascending order, at the rows
 * i = idx[0..n) (idx NULL: rows 0..n-1).  Two columns per pass over the
 * rows: ((z - Z_0 s_0) - Z_1 s_1) are the two subtractions in order; over
 * rows 0..n-1 two rows per iteration on pointers that do not alias: the
 * compiler packs each pair of rows into one SIMD register, whose lanes do
 * the scalar operations. */
static void sub_columns(double *restrict z, const size_t *idx, size_t n,
                        const double *const *Z, const double *s, size_t q) {
  size_t e = 0;
  for (; e + 2 <= q; e += 2) {
    const double *restrict Z0 = Z[e], *restrict Z1 = Z[e + 1];
    double s0 = s[e], s1 = s[e + 1];
    size_t i = 0;
    if (!idx) {
      for (; i + 2 <= n; i += 2) {
        z[i] = z[i] - Z0[i] * s0 - Z1[i] * s1;
        z[i + 1] = z[i + 1] - Z0[i + 1] * s0 - Z1[i + 1] * s1;
      }
      if (i < n) z[i] = z[i] - Z0[i] * s0 - Z1[i] * s1;
    } else {
      for (size_t p = 0; p < n; p++) {
        i = idx[p];
        z[i] = z[i] - Z0[i] * s0 - Z1[i] * s1;
      }
    }
  }
  if (e == q) return;
  const double *restrict Ze = Z[e];
  double se = s[e];
  if (idx) {
    for (size_t p = 0; p < n; p++) z[idx[p]] -= Ze[idx[p]] * se;
    return;
  }
  size_t i = 0;
  for (; i + 2 <= n; i += 2) {
    z[i] -= Ze[i] * se;
    z[i + 1] -= Ze[i + 1] * se;
  }
  if (i < n) z[i] -= Ze[i] * se;
}

/* Contact forces from the m x m Schur system, then the vehicle unknowns. */
static int solve_forces(ws_t *w, size_t m) {
  size_t nloc = w->nloc;
  double *z = w->ex_y, *S = w->ex_S, t[BD_VBI_MAX_CONTACTS];
  if (m == 0) return 0;
  const double *Z[BD_VBI_MAX_CONTACTS]; /* the columns Z_e of the coupled contacts */
  for (size_t e = 0; e < m; e++) Z[e] = w->ex_z + w->ex_list[e] * nloc;
  const double *W = w->ex_W;
  for (size_t a = 0; a < m; a++) {
    const contact_t *C = &w->con[w->ex_list[a]];
    size_t Ra = w->ex_rc[w->ex_list[a]];
    double za[BD_VBI_MAX_CONTACTS], dg = w->ex_dg[a];
    for (size_t e = 0; e < m; e++) za[e] = Z[e][Ra];
    double zw[BD_VBI_MAX_CONTACTS]; /* (Z^T W)_ab, each sum e ascending, two b per pass */
    size_t b = 0;
    for (; b + 2 <= m; b += 2) {
      double z0 = 0.0, z1 = 0.0;
      for (size_t e = 0; e < m; e++) {
        z0 += za[e] * W[e * m + b];
        z1 += za[e] * W[e * m + b + 1];
      }
      zw[b] = z0, zw[b + 1] = z1;
    }
    if (b < m) {
      double z0 = 0.0;
      for (size_t e = 0; e < m; e++) z0 += za[e] * W[e * m + b];
      zw[b] = z0;
    }
    for (b = 0; b < m; b++) {
      double aff = (a == b ? 1.0 : 0.0) - (C->rigid ? 0.0 : W[a * m + b]);
      S[a * m + b] = aff - dg * zw[b];
    }
    t[a] = w->ex_bf[a] - dg * z[Ra];
  }
  if (bd_vbi_lu_factor(S, m, w->ex_piv)) return 1;
  bd_vbi_lu_solve(S, m, w->ex_piv, t, w->ex_F);
  double s[BD_VBI_MAX_CONTACTS];
  for (size_t e = 0; e < m; e++) { /* y = z - Z W F */
    double se = 0.0;
    for (size_t b = 0; b < m; b++) se += W[e * m + b] * w->ex_F[b];
    s[e] = se;
  }
  if (w->bk_n <= 1) { /* one block (or the dense LU): every row, all contacts */
    sub_columns(z, NULL, nloc, Z, s, m);
    return 0;
  }
  /* Z_e lives in its vehicle's block: the unknowns of a block take the
   * terms of that block's contacts only */
  for (size_t k = 0; k < w->bk_n; k++) {
    const double *Zk[BD_VBI_MAX_CONTACTS];
    double sk[BD_VBI_MAX_CONTACTS];
    size_t nk = 0;
    for (size_t e = 0; e < m; e++)
      if (w->bk_of[w->ex_rc[w->ex_list[e]]] == k) Zk[nk] = Z[e], sk[nk++] = s[e];
    sub_columns(z, w->bk_idx + w->bk_off[k], w->bk_off[k + 1] - w->bk_off[k], Zk, sk, nk);
  }
  return 0;
}

/* The modes at the step end: the free response plus the coupled contact
 * forces F (ex_F) through d_i, d2_i. */
static bd_status modal_update(ws_t *w, const bd_sdof_coef *cf, size_t m, double t1, double h,
                              bd_error *err) {
  size_t nm = w->nm;
  double *df = w->ex_f; /* f1 - (known part): the coupled contact forces */
  const double *pa[BD_VBI_MAX_CONTACTS];
  for (size_t a = 0; a < m; a++) pa[a] = w->phi + w->ex_list[a] * nm;
  modal_force(df, nm, w->ex_F, pa, m);
  const double *fk = w->ex_f + nm;
  double bad = 0.0; /* x - x: 0 for a finite x, NaN for an infinite or NaN one */
  for (size_t i = 0; i < nm; i++) {
    double u1 = w->ex_qf[i] + cf[i].d * df[i], v1 = w->ex_vf[i] + cf[i].d2 * df[i];
    w->u1[i] = u1;
    w->v1[i] = v1;
    w->a1[i] = df[i] + fk[i] - 2.0 * w->zeta[i] * w->omega[i] * v1 - w->omega[i] * w->omega[i] * u1;
    bad += (u1 - u1) + (v1 - v1);
  }
  if (bad != 0.0)
    return bd_error_set(err, BD_ERR_NUMERIC, FN, "non-finite state at t = %g s, h = %g s", t1,
                        h);
  return BD_OK;
}

bd_status bd_vbi_exact_solve(ws_t *w, double t1, double h, bd_error *err) {
  const bd_sdof_coef *cf = NULL;
  bd_status st = w->active ? coefs(w, h, &cf, err) : BD_OK;
  if (st) return st;
  if (!(w->factor_valid && w->factor_h == h) && (st = factor_vehicle(w, t1, h, err)))
    return st;
  size_t nm = w->nm;
  if (w->active) free_response(w, cf);
  int act = w->active;
  w->active = 0;
  bd_vbi_assemble_rhs(w, t1, h); /* the vehicle on rigid ground */
  w->active = act;
  size_t m = act ? couple(w, cf, h) : 0;
  bd_vbi_vehicle_solve(w, w->bd, w->ex_y);
  if (solve_forces(w, m))
    return bd_error_set(err, BD_ERR_NUMERIC, FN,
                        "singular contact-force system at t = %g s, h = %g s", t1, h);
  for (size_t r = 0; r < w->ncon; r++) w->lam[r] = w->ex_y[w->nv + r];
  if (act) {
    st = modal_update(w, cf, m, t1, h, err);
    if (st) return st;
  }
  /* off the bridge the modal parts of u1, v1, a1 stay zero as allocated (and
   * those of u, v, a as the initial state sets them): nothing writes them
   * before the bridge joins, and it never leaves the system again, so they
   * are not cleared every approach step */
  for (size_t k = 0; k < w->nveh; k++) {
    size_t g0 = w->veh[k].dof0, n = vehicle_dof_end(w, k) - g0;
    if (w->veh[k].detached) { /* on its own clock (vbi_multirate.c): held */
      memcpy(w->u1 + g0, w->u + g0, n * sizeof(double));
      memcpy(w->v1 + g0, w->v + g0, n * sizeof(double));
      memcpy(w->a1 + g0, w->a + g0, n * sizeof(double));
      continue;
    }
    memcpy(w->u1 + g0, w->ex_y + (g0 - nm), n * sizeof(double));
    if (bd_vbi_newmark_rates(w, h, g0, g0 + n))
      return bd_error_set(err, BD_ERR_NUMERIC, FN, "non-finite state at t = %g s, h = %g s", t1,
                          h);
  }
  return BD_OK;
}
