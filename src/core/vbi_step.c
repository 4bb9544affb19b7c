/* vbi_step.c - the VBI time step: assembly, solution, events.
 *
 * Method: Newmark average acceleration in displacement form on the coupled
 * modal + vehicle system with Lagrange multipliers (see vbi.c and vbi.h for
 * the equations); dense LU with partial pivoting; nonsmooth events (contact
 * loss / landing, friction stick / slip) located by cutting the step at the
 * regula-falsi zero of the event function, then switching the state; rates
 * projected onto a constraint that starts to act.  The vehicles' motion and
 * the contact positions over a trial step: vbi_kinematics.c.
 * Ref: [HumarKashif1993] eq. (5)-(6); [GuptaTraillNash1980] eq. (1)-(7),
 *      Fig. 4-5; Newmark (1959).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vbi_internal.h"
#include "vbi_kinematics.h"

/* ------------------------------------------------------------------ */
/* assembly                                                            */

/* Contact vector B (bridge part -phi when the bridge is active, axle +1)
 * dotted with x (the bridge part skipped while the contact's row is zero:
 * off the bridge, w->phz). */
static double B_dot(const ws_t *w, size_t c, const double *x) {
  const contact_t *C = &w->con[c];
  double s = x[C->dof];
  if (w->active && !w->phz[c]) {
    const double *ph = w->phi + c * w->nm;
    for (size_t i = 0; i < w->nm; i++) s -= ph[i] * x[i];
  }
  return s;
}

static double road_s(const ws_t *w, double x) { return bd_road_slope(w->road, x); }

/* Global index -> local row (bridge rows dropped while inactive). */
static size_t loc(const ws_t *w, size_t g) { return w->active ? g : g - w->nm; }

static void A_add(ws_t *w, size_t gi, size_t gj, double val) {
  w->Ad[loc(w, gi) * w->nloc + loc(w, gj)] += val;
}

/* Add s * (vector over global DOFs given as: axle dof coefficient 1 and
 * bridge -phi) outer (same-or-D) to A. */
static void add_contact_matrix(ws_t *w, size_t c, double kbb, double cbd, double vc) {
  const contact_t *C = &w->con[c];
  size_t nm = w->active ? w->nm : 0, a = C->dof;
  const double *ph = w->phi + c * w->nm, *dph = w->dphi + c * w->nm;
  /* B B^T */
  A_add(w, a, a, kbb);
  for (size_t i = 0; i < nm; i++) {
    A_add(w, a, i, -kbb * ph[i] + cbd * (-vc * dph[i]));
    A_add(w, i, a, -kbb * ph[i]);
    for (size_t j = 0; j < nm; j++)
      A_add(w, i, j, kbb * ph[i] * ph[j] + cbd * ph[i] * vc * dph[j]);
  }
}

/* Constraint row r (local index nrow) with its column. */
static void con_entry(ws_t *w, size_t row, size_t g, double val) {
  size_t r = (w->n - (w->active ? 0 : w->nm)) + row;
  w->Ad[r * w->nloc + loc(w, g)] += val;
  w->Ad[loc(w, g) * w->nloc + r] += val;
}

void bd_vbi_assemble_matrix(ws_t *w, double h) {
  nm_coef k = bd_vbi_newmark(w, h);
  size_t nfree = w->n - (w->active ? 0 : w->nm);
  /* constraint list */
  size_t nc = 0;
  for (size_t j = 0; j < w->njoint; j++) {
    w->con_kind[nc] = CON_JOINT;
    w->con_index[nc++] = j;
  }
  for (size_t c = 0; c < w->ncont; c++)
    if (w->con[c].dof != NONE && w->con[c].rigid && w->con[c].contact) {
      w->con_kind[nc] = CON_TYRE;
      w->con_index[nc++] = c;
    }
  for (size_t f = 0; f < w->nfric; f++)
    if (w->fr[f].state == 0) {
      w->con_kind[nc] = CON_STICK;
      w->con_index[nc++] = f;
    }
  w->ncon = nc;
  w->nloc = nfree + nc;
  memset(w->Ad, 0, w->nloc * w->nloc * sizeof(double));
  if (w->active)
    for (size_t i = 0; i < w->nm; i++)
      A_add(w, i, i, k.a0 + k.a1 * 2.0 * w->zeta[i] * w->omega[i] + w->omega[i] * w->omega[i]);
  for (size_t i = 0; i < w->nv; i++) {
    size_t gi = w->nm + i;
    A_add(w, gi, gi, k.a0 * w->Mv[i]);
    for (size_t j = 0; j < w->nv; j++)
      A_add(w, gi, w->nm + j, k.a1 * w->Cv[i * w->nv + j] + w->Kv[i * w->nv + j]);
  }
  for (size_t c = 0; c < w->ncont; c++) {
    const contact_t *C = &w->con[c];
    if (C->dof == NONE || C->rigid || !C->contact) continue;
    add_contact_matrix(w, c, C->kt + k.a1 * C->ct, C->ct, contact_speed(w, C));
  }
  for (size_t r = 0; r < nc; r++) {
    size_t id = w->con_index[r];
    if (w->con_kind[r] == CON_JOINT) {
      const joint_t *J = &w->jt[id];
      con_entry(w, r, J->dof_a, 1.0);
      if (J->pit_a != NONE) con_entry(w, r, J->pit_a, J->ca);
      con_entry(w, r, J->dof_b, -1.0);
      if (J->pit_b != NONE) con_entry(w, r, J->pit_b, -J->cb);
    } else if (w->con_kind[r] == CON_TYRE) {
      const contact_t *C = &w->con[id];
      con_entry(w, r, C->dof, 1.0);
      if (w->active)
        for (size_t i = 0; i < w->nm; i++) con_entry(w, r, i, -w->phi[id * w->nm + i]);
    } else {
      const friction_t *F = &w->fr[id];
      con_entry(w, r, F->dof_a, 1.0);
      con_entry(w, r, F->dof_z, -1.0);
      if (F->dof_t != NONE) con_entry(w, r, F->dof_t, -F->coef_t);
      if (F->dof_r != NONE) con_entry(w, r, F->dof_r, -F->coef_r);
    }
  }
}

static double fr_delta(const friction_t *F, const double *x) {
  double d = x[F->dof_a] - x[F->dof_z];
  if (F->dof_t != NONE) d -= F->coef_t * x[F->dof_t];
  if (F->dof_r != NONE) d -= F->coef_r * x[F->dof_r];
  return d;
}

static void rhs_add(ws_t *w, size_t g, double val) { w->bd[loc(w, g)] += val; }

/* DOF i of a vehicle block: y = a1 u + v and M (a0 u + a2 v + a3 a) into m
 * (the arrays from the block's first DOF). */
static inline void rhs_dof(nm_coef k, const double *restrict u, const double *restrict v,
                           const double *restrict a, const double *restrict M,
                           double *restrict y, double *restrict m, size_t i) {
  y[i] = k.a1 * u[i] + v[i];
  m[i] = M[i] * (k.a0 * u[i] + k.a2 * v[i] + k.a3 * a[i]);
}

void bd_vbi_rhs_vehicles(ws_t *w, nm_coef k, double *y) {
  size_t off = w->active ? 0 : w->nm; /* local row of global DOF g: g - off (loc) */
  for (size_t q = 0; q < w->nveh; q++) { /* C is block diagonal by vehicle */
    if (w->veh[q].detached) continue; /* on its own clock: held */
    size_t j0 = w->veh[q].dof0, n = vehicle_dof_end(w, q) - j0, i = 0;
    const double *u = w->u + j0, *v = w->v + j0, *a = w->a + j0, *M = w->Mv + (j0 - w->nm);
    double *yq = y + j0, *mv = w->tmp2 + (j0 - w->nm); /* M (a0 u + a2 v + a3 a) + C y */
    for (; i + 2 <= n; i += 2) { /* two DOFs per iteration: one SIMD pair */
      rhs_dof(k, u, v, a, M, yq, mv, i);
      rhs_dof(k, u, v, a, M, yq, mv, i + 1);
    }
    if (i < n) rhs_dof(k, u, v, a, M, yq, mv, i);
    bd_cols_dot_add(w->Cvt + (j0 - w->nm) * (w->nv + 1), w->nv, yq, n, n, mv);
    for (size_t gi = 0; gi < n; gi++) w->bd[j0 + gi - off] += mv[gi];
  }
}

void bd_vbi_assemble_rhs(ws_t *w, double t1, double h) {
  nm_coef k = bd_vbi_newmark(w, h);
  memset(w->bd, 0, w->nloc * sizeof(double));
  double *y = w->tmp; /* a1 u0 + v0 (the bridge part only while it is active) */
  for (size_t i = 0; w->active && i < w->nm; i++) y[i] = k.a1 * w->u[i] + w->v[i];
  if (w->active)
    for (size_t i = 0; i < w->nm; i++)
      rhs_add(w, i, k.a0 * w->u[i] + k.a2 * w->v[i] + k.a3 * w->a[i] +
                        2.0 * w->zeta[i] * w->omega[i] * y[i]);
  bd_vbi_rhs_vehicles(w, k, y);
  for (size_t l = 0; l < w->n_live; l++) { /* not the detached vehicles: held */
    size_t c = w->live[l];
    const contact_t *C = &w->con[c];
    const double *ph = w->phi + c * w->nm;
    double vc = contact_speed(w, C);
    if (C->contact && w->active) /* static axle load on the bridge */
      for (size_t i = 0; i < w->nm; i++) rhs_add(w, i, ph[i] * C->P);
    if (C->dof == NONE) continue;
    if (!C->contact) {
      rhs_add(w, C->dof, C->P); /* the weight no longer carried by the tyre */
      continue;
    }
    if (C->rigid) continue;
    double val = tyre_rhs(C, vc, B_dot(w, c, y));
    rhs_add(w, C->dof, val);
    if (w->active)
      for (size_t i = 0; i < w->nm; i++) rhs_add(w, i, -ph[i] * val);
  }
  for (size_t l = 0; l < w->n_live_fr; l++) {
    const friction_t *F = &w->fr[w->live_fr[l]];
    if (F->state == 0) continue;
    double s = (double)F->state * F->Flim; /* force on DOFs: -h s Flim */
    rhs_add(w, F->dof_a, -s);
    rhs_add(w, F->dof_z, s);
    if (F->dof_t != NONE) rhs_add(w, F->dof_t, s * F->coef_t);
    if (F->dof_r != NONE) rhs_add(w, F->dof_r, s * F->coef_r);
  }
  for (size_t v = 0; v < w->nveh; v++) {
    const vrun_t *R = &w->veh[v];
    if (isnan(R->t_brake1)) continue; /* not braking (bd_vbi_braking_force 0) */
    double Fb = bd_vbi_braking_force(w, R, t1);
    if (Fb == 0.0) continue;
    for (size_t b = 0; b < R->in->vehicle.n_bodies; b++)
      if (R->pitch_dof[b] != NONE) rhs_add(w, R->pitch_dof[b], Fb * R->brake_moment[b]);
  }
  size_t base = w->n - (w->active ? 0 : w->nm);
  for (size_t r = 0; r < w->ncon; r++) {
    size_t id = w->con_index[r];
    double g = 0.0;
    if (w->con_kind[r] == CON_TYRE) g = -w->con[id].r1;
    else if (w->con_kind[r] == CON_STICK) g = w->fr[id].lock;
    w->bd[base + r] = g;
  }
}

/* ------------------------------------------------------------------ */
/* one trial step                                                      */

static bd_status solve(ws_t *w, double t1, double h, bd_error *err) {
  if (w->n == 0 || (!w->active && w->nv == 0)) { /* constant forces off the bridge */
    w->nloc = 0;
    w->ncon = 0;
    for (size_t i = 0; i < w->n; i++) w->u1[i] = w->v1[i] = w->a1[i] = 0.0;
    return BD_OK;
  }
  if (bd_vbi_approach_ready(w, h)) return bd_vbi_approach_step(w, h); /* exact, off the bridge */
  /* exact modal on and off the bridge (off it the vehicle block alone, per vehicle) */
  if (w->p->integrator == BD_VBI_EXACT_MODAL) return bd_vbi_exact_solve(w, t1, h, err);
  int schur = w->active && w->p->solver == BD_VBI_SOLVER_SCHUR;
  int reuse = w->factor_valid && w->factor_h == h && !bd_vbi_any_contact_on_bridge(w);
  if (!reuse) {
    int act = w->active;
    if (schur) w->active = 0; /* A_vv only: the vehicle block with the multipliers */
    bd_vbi_assemble_matrix(w, h);
    w->active = act;
    int bad = schur ? bd_vbi_schur_factor(w, h) : 0;
    if (bad || bd_vbi_lu_factor(w->Ad, w->nloc, w->piv))
      return bd_error_set(err, BD_ERR_NUMERIC, "bd_vbi_run",
                          "singular VBI system at t = %g s, h = %g s (a free body or a "
                          "constraint that cannot hold)",
                          t1, h);
    w->factor_h = h;
    /* the factorisation only stays valid while the matrix cannot change:
     * no contact on the bridge (phi = 0) and no state switch */
    w->factor_valid = !bd_vbi_any_contact_on_bridge(w);
    if (schur) w->nloc += w->nm; /* the rhs layout [b_b; b_v] */
  }
  bd_vbi_assemble_rhs(w, t1, h);
  if (schur) bd_vbi_schur_solve(w);
  else bd_vbi_lu_solve(w->Ad, w->nloc, w->piv, w->bd, w->tmp2);
  size_t off = w->active ? 0 : w->nm, nfree = w->n - off;
  for (size_t i = 0; i < off; i++) w->u1[i] = 0.0;
  for (size_t i = 0; i < nfree; i++) w->u1[off + i] = w->tmp2[i];
  for (size_t r = 0; r < w->ncon; r++) w->lam[r] = w->tmp2[nfree + r];
  if (bd_vbi_newmark_rates(w, h, 0, w->n))
    return bd_error_set(err, BD_ERR_NUMERIC, "bd_vbi_run", "non-finite state at t = %g s, h = %g s",
                        t1, h);
  return BD_OK;
}

/* One DOF's Newmark rates from du = u1 - u0; returns u1 - u1 (0, or NaN when
 * u1 is not finite: the check without a branch). */
static inline double rates_one(nm_coef k, const double *restrict u1, const double *restrict u,
                               const double *restrict v, const double *restrict a,
                               double *restrict v1, double *restrict a1, size_t i) {
  double du = u1[i] - u[i];
  v1[i] = k.a1 * du - v[i];
  a1[i] = k.a0 * du - k.a2 * v[i] - k.a3 * a[i];
  return u1[i] - u1[i];
}

/* Two DOFs per iteration on arrays that do not alias (the state's six are
 * distinct): the compiler packs each pair into one SIMD register, whose
 * lanes do the scalar operations (the same values); the finite check of
 * every u1 is one sum tested after the loop. */
int bd_vbi_newmark_rates(ws_t *w, double h, size_t i0, size_t i1) {
  nm_coef k = bd_vbi_newmark(w, h);
  const double *restrict u1 = w->u1, *restrict u = w->u, *restrict v = w->v, *restrict a = w->a;
  double *restrict v1 = w->v1, *restrict a1 = w->a1;
  double chk0 = 0.0, chk1 = 0.0;
  size_t i = i0;
  for (; i + 2 <= i1; i += 2) {
    chk0 += rates_one(k, u1, u, v, a, v1, a1, i);
    chk1 += rates_one(k, u1, u, v, a, v1, a1, i + 1);
  }
  if (i < i1) chk0 += rates_one(k, u1, u, v, a, v1, a1, i);
  return !(chk0 + chk1 == 0.0);
}

/* Trial forces and event functions. */
static void trial_forces(ws_t *w) {
  for (size_t l = 0; l < w->n_live; l++) { /* a detached vehicle's are held */
    size_t c = w->live[l];
    contact_t *C = &w->con[c];
    if (C->dof == NONE) {
      C->F1 = C->P;
      C->g1 = 1.0;
      continue;
    }
    double vc = contact_speed(w, C);
    int elastic = C->contact && !C->rigid;
    double bu, bv = 0.0, du = 0.0;
    if (elastic) bd_vbi_trial_dots(w, c, vc, &bu, &bv, &du);
    else bu = B_dot(w, c, w->u1);
    double D = bu + C->r1;
    C->D1 = D;
    if (!C->contact) {
      C->F1 = 0.0;
      C->g1 = -(C->Ds + D); /* stays airborne while the tyre is not compressed */
      continue;
    }
    if (C->rigid) C->F1 = C->P; /* + multiplier, below */
    else C->F1 = tyre_force(C, D, bv + du + vc * C->s1);
  }
  for (size_t r = 0; r < w->ncon; r++) {
    size_t id = w->con_index[r];
    if (w->con_kind[r] == CON_TYRE) w->con[id].F1 += w->lam[r];
    else if (w->con_kind[r] == CON_STICK) w->fr[id].force1 = w->lam[r];
  }
  for (size_t l = 0; l < w->n_live; l++) {
    contact_t *C = &w->con[w->live[l]];
    if (C->dof != NONE && C->contact) C->g1 = C->F1;
  }
  for (size_t l = 0; l < w->n_live_fr; l++) {
    friction_t *F = &w->fr[w->live_fr[l]];
    if (F->state == 0) {
      F->g1 = F->Flim - fabs(F->force1);
    } else {
      /* sliding velocity at the trial end: the Newmark relative velocity
       * for a massive axle; for a massless one (no velocity state: its
       * Newmark velocity jumps at each kink) the derivative of the quadratic
       * through the last three states (variable-step BDF2), because the
       * step-average velocity would place the reversal late */
      double d1 = fr_delta(F, w->u1), d0 = fr_delta(F, w->u), h1 = w->h_trial;
      double vel = (d1 - d0) / h1;
      if (w->Mv[F->dof_a - w->nm] > 0.0) {
        vel = fr_delta(F, w->v1); /* a massive axle: its velocity is state */
      } else if (!isnan(F->t_prev)) {
        double h0 = w->t_trial0 - F->t_prev;
        if (h0 > 0.0)
          vel = d1 * (2.0 * h1 + h0) / (h1 * (h1 + h0)) - d0 * (h1 + h0) / (h1 * h0) +
                F->d_prev * h1 / (h0 * (h1 + h0));
      }
      F->force1 = (double)F->state * F->Flim;
      F->g1 = (double)F->state * vel;
    }
  }
}

/* Mass of global DOF i [kg or kg m^2]; bridge modes have unit modal mass. */
static double dof_mass(const ws_t *w, size_t i) { return i < w->nm ? 1.0 : w->Mv[i - w->nm]; }

/* A constraint g.u = c(t) that starts to act (a slider locks, a rigid tyre
 * lands) must also hold for the rates: project the Newmark velocity and
 * acceleration onto g.v = rate, g.a = 0.  If g touches a massless DOF only
 * that DOF is corrected (it carries no momentum); otherwise the correction is
 * mass-weighted, M^-1 g (g^T M^-1 g)^-1 (the momentum-conserving plastic
 * impact).  Without it the trapezoidal rule carries the velocity mismatch as
 * an undamped +-v oscillation, which the next event amplifies. */
static void project_rates(ws_t *w, const double *g, double rate) {
  size_t jm = NONE;
  for (size_t i = 0; i < w->n; i++)
    if (g[i] != 0.0 && dof_mass(w, i) <= 0.0) {
      jm = i;
      break;
    }
  double gv = -rate, ga = 0.0, gwg = 0.0;
  for (size_t i = 0; i < w->n; i++) {
    gv += g[i] * w->v[i];
    ga += g[i] * w->a[i];
    if (jm == NONE && g[i] != 0.0) gwg += g[i] * g[i] / dof_mass(w, i);
  }
  if (jm != NONE) {
    w->v[jm] -= gv / g[jm];
    w->a[jm] -= ga / g[jm];
    return;
  }
  if (!(gwg > 0.0)) return;
  for (size_t i = 0; i < w->n; i++)
    if (g[i] != 0.0) {
      double c = g[i] / dof_mass(w, i) / gwg;
      w->v[i] -= c * gv;
      w->a[i] -= c * ga;
    }
}

/* The constraint vector g (into w->tmp) of rigid tyre c at its accepted
 * position and the rate of its ground there, the road's slope under it
 * being slope [-]. */
static double tyre_constraint(ws_t *w, size_t c, double slope) {
  contact_t *C = &w->con[c];
  double *g = w->tmp, *ph = w->scratch, *dp = w->scratch + w->nm, rate = 0.0;
  for (size_t i = 0; i < w->n; i++) g[i] = 0.0;
  g[C->dof] = 1.0;
  if (w->active && on_bridge(w, C->x)) {
    bd_vbi_contact_modes(w, C, C->x, ph, dp);
    double vc = contact_speed(w, C);
    for (size_t i = 0; i < w->nm; i++) {
      g[i] = -ph[i];
      rate += vc * dp[i] * w->u[i]; /* convective ground rate */
    }
  }
  return rate - contact_speed(w, C) * slope;
}

/* The rates of a rigid tyre that lands, or of a friction slider that locks,
 * projected onto its constraint. */
static void lock_rates_contact(ws_t *w, size_t c) {
  double rate = tyre_constraint(w, c, road_s(w, w->con[c].x));
  project_rates(w, w->tmp, rate);
}

/* The tyre force change dF [N] of rigid tyre cc (in contact, its axle DOF
 * massless) passed on to the bridge: the massless axle stays in equilibrium,
 * so a change of the suspension's force on it goes through the tyre. */
static void tyre_passes(ws_t *w, size_t cc, double dF) {
  contact_t *C = &w->con[cc];
  C->F += dF;
  C->g0 = C->F;
  if (!w->active || !on_bridge(w, C->x)) return;
  double *ph = w->scratch, *dp = w->scratch + w->nm;
  bd_vbi_contact_modes(w, C, C->x, ph, dp);
  for (size_t i = 0; i < w->nm; i++) w->a[i] += ph[i] * dF; /* unit modal masses */
}

void bd_vbi_kink_rates(ws_t *w, size_t c, double slope) {
  contact_t *C = &w->con[c];
  size_t j = C->dof, k = C->veh;
  for (size_t l = 0; l < w->n_live_fr; l++) { /* a stuck slider ties the body to the axle */
    const friction_t *F = &w->fr[w->live_fr[l]];
    if (F->state == 0 && (F->dof_a == j || F->dof_z == j)) return;
  }
  double rate = tyre_constraint(w, c, slope), gv = -rate;
  for (size_t i = 0; i < w->n; i++) gv += w->tmp[i] * w->v[i];
  const double dv = -gv; /* the axle's velocity change (g[j] = 1) */
  size_t i0 = w->veh[k].dof0, i1 = vehicle_dof_end(w, k);
  /* the damper force change -C dv: a massive DOF takes it (M da), a massless
   * axle held by its tyre passes it on.  A joint needs nothing: the part of
   * da along its constraint rows is what the next step's multiplier takes
   * (the step's u1 is the same with or without it) */
  for (size_t i = i0; i < i1; i++) {
    double df = -w->Cv[(i - w->nm) * w->nv + (j - w->nm)] * dv, m = w->Mv[i - w->nm];
    if (m > 0.0) {
      w->a[i] += df / m;
      continue;
    }
    for (size_t cc = w->veh[k].c0; df != 0.0 && cc < w->veh[k].c0 + w->veh[k].nc; cc++)
      if (w->con[cc].dof == i && w->con[cc].rigid && w->con[cc].contact) tyre_passes(w, cc, df);
  }
  project_rates(w, w->tmp, rate); /* g (w->tmp) is intact; the axle's a after the bridge's */
}

static void lock_rates_friction(ws_t *w, const friction_t *F) {
  double *g = w->tmp;
  for (size_t i = 0; i < w->n; i++) g[i] = 0.0;
  g[F->dof_a] = 1.0;
  g[F->dof_z] = -1.0;
  if (F->dof_t != NONE) g[F->dof_t] = -F->coef_t;
  if (F->dof_r != NONE) g[F->dof_r] = -F->coef_r;
  project_rates(w, g, 0.0);
}

/* The events of the vehicles on the common clock: their contacts, then
 * their sliders (event e: contact e, or slider e - ncont). */
static size_t n_live_events(const ws_t *w) { return w->n_live + w->n_live_fr; }
static size_t live_event(const ws_t *w, size_t l) {
  return l < w->n_live ? w->live[l] : w->ncont + w->live_fr[l - w->n_live];
}

/* Switch the state of event e (contacts first, then frictions) at the
 * accepted state. */
static void switch_event(ws_t *w, size_t e, double t, bd_vbi_result *out) {
  if (e < w->ncont) {
    contact_t *C = &w->con[e];
    if (C->contact) {
      C->contact = 0;
      C->F = 0.0;
      bd_vbi_event ev = {t, C->x, C->veh, C->axle};
      bd_vbi_event_add(out, &ev);
    } else {
      C->contact = 1;
      if (C->rigid) lock_rates_contact(w, e);
    }
    C->g0 = 0.0;
    C->locked = 1;
  } else {
    friction_t *F = &w->fr[e - w->ncont];
    if (F->state == 0) {
      F->state = F->force >= 0.0 ? 1 : -1;
      F->t_prev = NAN; /* the kink: no smooth history in the new regime */
    } else {
      F->force = (double)F->state * F->Flim;
      F->state = 0;
      F->lock = fr_delta(F, w->u);
      lock_rates_friction(w, F);
    }
    F->g0 = 0.0;
    F->locked = 1;
    out->n_slip_changes++;
  }
  w->factor_valid = 0;
}

void bd_vbi_accept(ws_t *w) {
  double *t;
  t = w->u; w->u = w->u1; w->u1 = t;
  t = w->v; w->v = w->v1; w->v1 = t;
  t = w->a; w->a = w->a1; w->a1 = t;
  t = w->phi0; w->phi0 = w->phi; w->phi = t; /* modal values at the accepted positions */
  t = w->dphi0; w->dphi0 = w->dphi; w->dphi = t;
  unsigned char *z = w->phz0; w->phz0 = w->phz; w->phz = z;
  for (size_t k = 0; k < w->nveh; k++) {
    vrun_t *R = &w->veh[k];
    R->x = R->x1;
    R->v = R->v1;
    R->t_brake = R->t_brake1;
    R->stopped = R->stopped1;
  }
  for (size_t l = 0; l < w->n_live; l++) { /* a detached vehicle's are held */
    contact_t *C = &w->con[w->live[l]];
    C->x = C->x1;
    C->r = C->r1;
    C->F = C->F1;
    C->D = C->D1;
    C->g0 = C->g1;
  }
  for (size_t l = 0; l < w->n_live_fr; l++) {
    friction_t *F = &w->fr[w->live_fr[l]];
    F->force = F->force1;
    F->g0 = F->g1;
    F->t_prev = w->t_trial0;
    F->d_prev = fr_delta(F, w->u1); /* u1 now holds the old state */
  }
}

static bd_status trial(ws_t *w, double t, double h, bd_error *err) {
  w->h_trial = h;
  w->t_trial0 = t;
  bd_vbi_kinematics_trial(w, t, h);
  bd_vbi_contacts_trial(w);
  bd_status st = solve(w, t + h, h, err);
  if (st) return st;
  trial_forces(w);
  return BD_OK;
}

/* Advance by h_full with event location; every sub-step is passed to the
 * sink (responses, history).  *t is advanced. */
bd_status bd_vbi_step_advance(ws_t *w, double *t, double h_full, bd_vbi_result *out,
                              bd_vbi_sink *sink, bd_error *err) {
  if (w->lean && bd_vbi_lean_step(w, t, h_full, out, sink)) return BD_OK; /* vbi_lean.c */
  double remaining = h_full, tol = w->p->event_tolerance * h_full;
  while (remaining > tol) {
    double h = remaining;
    size_t target = NONE;
    for (size_t l = 0; l < n_live_events(w); l++) {
      size_t e = live_event(w, l);
      if (e < w->ncont) w->con[e].locked = 0;
      else w->fr[e - w->ncont].locked = 0;
    }
    size_t it = 0;
    for (;;) {
      bd_status st = trial(w, *t, h, err);
      if (st) return st;
      double th_min = 2.0;
      size_t e_min = NONE;
      for (size_t l = 0; l < n_live_events(w); l++) {
        size_t e = live_event(w, l);
        double g0, g1;
        int locked;
        bd_vbi_event_g(w, e, &g0, &g1, &locked);
        if (locked || !(g1 < 0.0)) continue;
        /* the cut lands on the interpolated zero; refine (regula falsi)
         * until the residual is below 1e-6 of the event function's start
         * value */
        if (e == target && -g1 <= 1e-6 * g0) continue;
        double th = g0 > 0.0 ? g0 / (g0 - g1) : 0.0;
        if (th < th_min) {
          th_min = th;
          e_min = e;
        }
      }
      if (e_min == NONE || ++it > w->p->max_event_iterations) {
        if (e_min != NONE) out->n_chatter++;
        break;
      }
      if (th_min * h <= tol) { /* at the start of the step: switch now */
        size_t tw = bd_vbi_event_twin(w, e_min, 1, h, tol);
        switch_event(w, e_min, *t, out);
        if (tw != NONE) switch_event(w, tw, *t, out);
        continue;
      }
      h *= th_min;
      target = e_min;
      w->factor_valid = 0;
    }
    size_t tw = target != NONE ? bd_vbi_event_twin(w, target, 0, h, tol) : NONE;
    bd_vbi_accept(w);
    *t += h;
    remaining -= h;
    out->steps++;
    bd_vbi_sink_accept(w, sink, *t);
    if (target != NONE) {
      out->event_cuts++;
      switch_event(w, target, *t, out);
      if (tw != NONE) switch_event(w, tw, *t, out);
    }
    if (h != h_full) w->factor_valid = 0; /* next sub-step has another h */
  }
  return BD_OK;
}

/* ------------------------------------------------------------------ */
/* initial state: static equilibrium on the road, with the prescribed
 * initial bounce of the first bodies                                   */

/* The prescribed initial bounce of each vehicle's first body: its DOF and
 * displacement p = A_v g / w_v^2 (down +).  Returns the count. */
static size_t initial_bounces(const ws_t *w, size_t *dof, double *val) {
  size_t nb = 0;
  for (size_t k = 0; k < w->nveh; k++) {
    const bd_vbi_vehicle *in = w->veh[k].in;
    if (in->initial_bounce == 0.0 || in->vehicle.n_bodies == 0) continue;
    double wv = bd_vehicle_bounce_omega(&in->vehicle, 0);
    dof[nb] = w->veh[k].dof0 + bd_vbi_dof_body(&in->vehicle, 0);
    val[nb++] = in->initial_bounce * BD_STANDARD_GRAVITY / (wv * wv);
  }
  return nb;
}

/* Grow the assembled static system (w->Ad, w->nloc) by one constraint row
 * and column per prescribed bounce DOF. */
static void add_bounce_rows(ws_t *w, size_t nb, const size_t *dof) {
  if (nb == 0) return;
  size_t n0 = w->nloc, n1 = n0 + nb;
  for (size_t i = n0; i-- > 0;)
    for (size_t j = n0; j-- > 0;) w->Ad[i * n1 + j] = w->Ad[i * n0 + j];
  for (size_t i = 0; i < n1; i++)
    for (size_t j = 0; j < n1; j++)
      if (i >= n0 || j >= n0) w->Ad[i * n1 + j] = 0.0;
  for (size_t r = 0; r < nb; r++) {
    size_t l = dof[r] - w->nm;
    w->Ad[(n0 + r) * n1 + l] = 1.0;
    w->Ad[l * n1 + n0 + r] = 1.0;
  }
  w->nloc = n1;
}

/* Right-hand side of the static system: road offsets under the tyres and
 * the prescribed bounces. */
static void static_rhs(ws_t *w, size_t nb, const double *bounce_val) {
  size_t nfree = w->nv;
  memset(w->bd, 0, w->nloc * sizeof(double));
  for (size_t c = 0; c < w->ncont; c++) {
    const contact_t *C = &w->con[c];
    if (C->dof == NONE || C->rigid) continue;
    w->bd[C->dof - w->nm] -= C->kt * road_r(w, C->x1);
  }
  for (size_t r = 0; r < w->ncon; r++)
    if (w->con_kind[r] == CON_TYRE) w->bd[nfree + r] = -road_r(w, w->con[w->con_index[r]].x1);
  for (size_t r = 0; r < nb; r++) w->bd[nfree + w->ncon + r] = bounce_val[r];
}

/* The accepted state from the static solution in w->tmp2: displacements,
 * the released bodies' accelerations, the sliders locked where they are,
 * the contact forces. */
static void static_accept(ws_t *w, size_t nb, const size_t *bounce_dof, const double *save_lim) {
  size_t nfree = w->nv;
  for (size_t i = 0; i < w->n; i++) w->u[i] = w->v[i] = w->a[i] = 0.0;
  for (size_t i = 0; i < nfree; i++) w->u[w->nm + i] = w->tmp2[i];
  for (size_t r = 0; r < nb; r++) { /* released: m a = reaction (the multiplier) */
    size_t d = bounce_dof[r];
    double m = w->Mv[d - w->nm];
    if (m > 0.0) w->a[d] = w->tmp2[nfree + w->ncon + r] / m;
  }
  for (size_t f = 0; f < w->nfric; f++) {
    friction_t *F = &w->fr[f];
    F->Flim = save_lim[f];
    F->state = 0;
    F->lock = fr_delta(F, w->u);
    F->force = 0.0;
    F->g0 = F->Flim;
    F->t_prev = NAN;
  }
  for (size_t c = 0; c < w->ncont; c++) {
    contact_t *C = &w->con[c];
    C->x = C->x1;
    C->r = C->r1;
    if (C->dof == NONE) {
      C->F = C->P;
      continue;
    }
    C->D = B_dot(w, c, w->u) + road_r(w, C->x);
    C->F = C->P + (C->rigid ? 0.0 : C->kt * C->D);
    C->g0 = C->F;
  }
  for (size_t r = 0; r < w->ncon; r++)
    if (w->con_kind[r] == CON_TYRE) {
      contact_t *C = &w->con[w->con_index[r]];
      C->F += w->tmp2[nfree + r];
      C->g0 = C->F;
    }
}

bd_status bd_vbi_step_initial(ws_t *w, bd_vbi_result *out, bd_error *err) {
  /* a static solve: K + constraints + bounce constraints, assembled as the
   * Newmark matrix with h = inf (a0 = a1 = 0), sliders free and without
   * friction force */
  w->active = 0;
  bd_vbi_kinematics_trial(w, 0.0, 0.0);
  bd_vbi_contacts_trial(w);
  double save_lim[BD_VBI_MAX_CONTACTS];
  for (size_t f = 0; f < w->nfric; f++) {
    w->fr[f].state = 1;
    save_lim[f] = w->fr[f].Flim;
    w->fr[f].Flim = 0.0;
  }
  bd_vbi_assemble_matrix(w, HUGE_VAL);
  /* the accepted positions are the start positions */
  memcpy(w->phi0, w->phi, w->ncont * w->nm * sizeof(double));
  memcpy(w->dphi0, w->dphi, w->ncont * w->nm * sizeof(double));
  memcpy(w->phz0, w->phz, w->ncont);
  size_t bounce_dof[BD_VBI_MAX_VEHICLES];
  double bounce_val[BD_VBI_MAX_VEHICLES];
  size_t nb = initial_bounces(w, bounce_dof, bounce_val);
  add_bounce_rows(w, nb, bounce_dof);
  static_rhs(w, nb, bounce_val);
  if (w->nloc == 0) { /* constant forces only: nothing to solve */
    w->factor_valid = 0;
    for (size_t c = 0; c < w->ncont; c++) {
      w->con[c].x = w->con[c].x1;
      w->con[c].F = w->con[c].P;
    }
    return BD_OK;
  }
  if (bd_vbi_lu_factor(w->Ad, w->nloc, w->piv))
    return bd_error_set(err, BD_ERR_NUMERIC, "bd_vbi_run",
                        "singular static system of the vehicle(s) at t = 0 s (a body "
                        "without support?)");
  bd_vbi_lu_solve(w->Ad, w->nloc, w->piv, w->bd, w->tmp2);
  static_accept(w, nb, bounce_dof, save_lim);
  /* an initial bounce beyond |A_v| = 1 can leave a tyre in tension at t = 0:
   * that wheel starts airborne (a contact loss at t = 0) */
  for (size_t c = 0; c < w->ncont; c++)
    if (w->con[c].dof != NONE && w->con[c].F < 0.0) switch_event(w, c, 0.0, out);
  w->factor_valid = 0;
  return BD_OK;
}

/* ------------------------------------------------------------------ */
/* the run                                                             */

