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
  w->bk_n = nb;
}

/* LU of each block and its explicit inverse, stored by columns (a step then
 * costs one small matrix-vector product per vehicle instead of the
 * triangular solves of the whole block, bd_vbi_cols_dot_add).  Returns 1 on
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
      memcpy(inv + q * n, col, n * sizeof *col); /* by columns (vehicle_solve) */
    }
  }
  return 0;
}

/* y = A_vv^-1 b: one product per vehicle block, or the dense LU. */
static void vehicle_solve(ws_t *w, const double *b, double *y) {
  if (w->bk_n == 0) {
    if (w->nloc > 0) bd_vbi_lu_solve(w->Ad, w->nloc, w->piv, b, y);
    return;
  }
  double *g = w->bk_lu, *s = w->bk_lu + w->nloc; /* scratch between factorisations */
  for (size_t k = 0; k < w->bk_n; k++) {
    if (w->bk_n == w->nveh && w->veh[k].detached) continue; /* held (vbi_multirate.c) */
    size_t n = w->bk_off[k + 1] - w->bk_off[k];
    const size_t *idx = w->bk_idx + w->bk_off[k];
    for (size_t q = 0; q < n; q++) {
      g[q] = b[idx[q]];
      s[q] = 0.0;
    }
    bd_vbi_cols_dot_add(w->bk_inv + w->bk_ioff[k], n, g, n, n, s);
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

/* Free response of the modes over the step: start state and start force
 * (accepted contact forces at the accepted positions), plus the constant
 * axle forces at the end. */
static void free_response(ws_t *w, const bd_sdof_coef *cf) {
  size_t nm = w->nm;
  double *f0 = w->ex_f, *fk = w->ex_f + nm;
  memset(f0, 0, 2 * nm * sizeof *f0);
  for (size_t l = 0; l < w->n_live; l++) {
    size_t c = w->live[l];
    const contact_t *C = &w->con[c];
    const double *p0 = w->phi0 + c * nm, *p1 = w->phi + c * nm;
    if (C->F != 0.0 && on_bridge(w, C->x))
      for (size_t i = 0; i < nm; i++) f0[i] += C->F * p0[i];
    if (C->dof == NONE && on_bridge(w, C->x1))
      for (size_t i = 0; i < nm; i++) fk[i] += C->P * p1[i];
  }
  for (size_t i = 0; i < nm; i++) {
    const bd_sdof_coef *k = &cf[i];
    double q0 = w->u[i], v0 = w->v[i];
    w->ex_qf[i] = k->a * q0 + k->b * v0 + k->c * f0[i] + k->d * fk[i];
    w->ex_vf[i] = k->a2 * q0 + k->b2 * v0 + k->c2 * f0[i] + k->d2 * fk[i];
  }
}

/* G[b] = x.rows_b and K[b] = y.rows_b (rows_b = rows + list[b] n), each a
 * dot product in ascending order, both in one pass over the row. */
static void dots2(const double *x, const double *y, const double *rows, const size_t *list,
                  size_t m, size_t n, double *G, double *K) {
  for (size_t b = 0; b < m; b++) {
    const double *pb = rows + list[b] * n;
    double g = 0.0, k = 0.0;
    for (size_t i = 0; i < n; i++) {
      g += x[i] * pb[i];
      k += y[i] * pb[i];
    }
    G[b] = g;
    K[b] = k;
  }
}

/* a.b, a.c and d.b, each in ascending order, in one pass. */
static void dot3(const double *a, const double *b, const double *c, const double *d, size_t n,
                 double *ab, double *ac, double *db) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  for (size_t i = 0; i < n; i++) {
    s0 += a[i] * b[i];
    s1 += a[i] * c[i];
    s2 += d[i] * b[i];
  }
  *ab = s0;
  *ac = s1;
  *db = s2;
}

/* The contacts coupled to the bridge, their G/K couplings W (the rows of
 * A_vF), the bridge terms of the vehicle rhs and the rhs of the force rows. */
static size_t couple(ws_t *w, const bd_sdof_coef *cf, double h) {
  size_t nm = w->nm, m = 0;
  nm_coef k = newmark(h);
  for (size_t l = 0; l < w->n_live; l++) {
    size_t c = w->live[l];
    const contact_t *C = &w->con[c];
    if (C->dof != NONE && C->contact && on_bridge(w, C->x1)) w->ex_list[m++] = c;
  }
  double *dk = w->scratch, *d2k = w->scratch + nm; /* d_i phi_a, work */
  for (size_t a = 0; a < m; a++) {
    const contact_t *C = &w->con[w->ex_list[a]];
    const double *pa = w->phi + w->ex_list[a] * nm, *dpa = w->dphi + w->ex_list[a] * nm;
    double va = contact_speed(w, C);
    for (size_t i = 0; i < nm; i++) {
      dk[i] = cf[i].d * pa[i];
      d2k[i] = cf[i].d2 * pa[i] + va * cf[i].d * dpa[i];
    }
    double G[BD_VBI_MAX_CONTACTS], K[BD_VBI_MAX_CONTACTS];
    dots2(dk, d2k, w->phi, w->ex_list, m, nm, G, K);
    for (size_t b = 0; b < m; b++) w->ex_W[a * m + b] = C->rigid ? -G[b] : -(C->kt * G[b] + C->ct * K[b]);
    double wq, wv, wd;
    dot3(pa, w->ex_qf, w->ex_vf, dpa, nm, &wq, &wv, &wd);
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

/* Contact forces from the m x m Schur system, then the vehicle unknowns. */
static int solve_forces(ws_t *w, size_t m) {
  size_t nloc = w->nloc;
  double *z = w->ex_y, *S = w->ex_S, t[BD_VBI_MAX_CONTACTS];
  if (m == 0) return 0;
  for (size_t a = 0; a < m; a++) {
    const contact_t *C = &w->con[w->ex_list[a]];
    size_t Ra = w->ex_rc[w->ex_list[a]];
    double zw[BD_VBI_MAX_CONTACTS]; /* (Z^T W) row a, e ascending per entry */
    for (size_t b = 0; b < m; b++) zw[b] = 0.0;
    for (size_t e = 0; e < m; e++) {
      double ze = w->ex_z[w->ex_list[e] * nloc + Ra];
      const double *We = w->ex_W + e * m;
      for (size_t b = 0; b < m; b++) zw[b] += ze * We[b];
    }
    for (size_t b = 0; b < m; b++) {
      double aff = (a == b ? 1.0 : 0.0) - (C->rigid ? 0.0 : w->ex_W[a * m + b]);
      S[a * m + b] = aff - w->ex_dg[a] * zw[b];
    }
    t[a] = w->ex_bf[a] - w->ex_dg[a] * z[Ra];
  }
  if (bd_vbi_lu_factor(S, m, w->ex_piv)) return 1;
  bd_vbi_lu_solve(S, m, w->ex_piv, t, w->ex_F);
  double s[BD_VBI_MAX_CONTACTS];
  for (size_t e = 0; e < m; e++) { /* y = z - Z W F */
    s[e] = 0.0;
    for (size_t b = 0; b < m; b++) s[e] += w->ex_W[e * m + b] * w->ex_F[b];
  }
  if (w->bk_n == 0) {
    for (size_t e = 0; e < m; e++) {
      const double *Ze = w->ex_z + w->ex_list[e] * nloc;
      for (size_t i = 0; i < nloc; i++) z[i] -= Ze[i] * s[e];
    }
    return 0;
  }
  /* Z_e lives in its vehicle's block: per unknown of a block, the terms of
   * that block's contacts in ascending e (the order of a sweep over e) */
  for (size_t k = 0; k < w->bk_n; k++) {
    size_t list[BD_VBI_MAX_CONTACTS], nk = 0;
    for (size_t e = 0; e < m; e++)
      if (w->bk_of[w->ex_rc[w->ex_list[e]]] == k) list[nk++] = e;
    for (size_t p = w->bk_off[k]; p < w->bk_off[k + 1] && nk > 0; p++) {
      size_t i = w->bk_idx[p];
      double zi = z[i];
      for (size_t a = 0; a < nk; a++) zi -= w->ex_z[w->ex_list[list[a]] * nloc + i] * s[list[a]];
      z[i] = zi;
    }
  }
  return 0;
}

/* The modes at the step end: the free response plus the coupled contact
 * forces F (ex_F) through d_i, d2_i. */
static bd_status modal_update(ws_t *w, const bd_sdof_coef *cf, size_t m, double t1, double h,
                              bd_error *err) {
  size_t nm = w->nm;
  double *df = w->ex_f; /* f1 - (known part): the coupled contact forces */
  memset(df, 0, nm * sizeof *df);
  for (size_t a = 0; a < m; a++) {
    const double *pa = w->phi + w->ex_list[a] * nm;
    for (size_t i = 0; i < nm; i++) df[i] += w->ex_F[a] * pa[i];
  }
  const double *fk = w->ex_f + nm;
  for (size_t i = 0; i < nm; i++) {
    w->u1[i] = w->ex_qf[i] + cf[i].d * df[i];
    w->v1[i] = w->ex_vf[i] + cf[i].d2 * df[i];
    w->a1[i] = df[i] + fk[i] - 2.0 * w->zeta[i] * w->omega[i] * w->v1[i] -
               w->omega[i] * w->omega[i] * w->u1[i];
    if (!isfinite(w->u1[i]) || !isfinite(w->v1[i]))
      return bd_error_set(err, BD_ERR_NUMERIC, FN, "non-finite state at t = %g s, h = %g s",
                          t1, h);
  }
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
  vehicle_solve(w, w->bd, w->ex_y);
  if (solve_forces(w, m))
    return bd_error_set(err, BD_ERR_NUMERIC, FN,
                        "singular contact-force system at t = %g s, h = %g s", t1, h);
  for (size_t r = 0; r < w->ncon; r++) w->lam[r] = w->ex_y[w->nv + r];
  if (act) {
    st = modal_update(w, cf, m, t1, h, err);
    if (st) return st;
  } else {
    for (size_t i = 0; i < nm; i++) w->u1[i] = w->v1[i] = w->a1[i] = 0.0;
  }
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
