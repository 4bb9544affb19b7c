/* vbi.c - coupled vehicle-bridge interaction, one crossing.
 *
 * Method: bridge modal coordinates + vehicle DOFs (+ Lagrange multipliers of
 * joints, rigid tyres and locked friction sliders) integrated together by
 * the Newmark average-acceleration rule (beta 1/4, gamma 1/2) in
 * displacement form:
 *   (a0 M + a1 C + K) u1 + G^T lam = F1 + M (a0 u0 + a2 v0 + a3 acc0)
 *                                       + C (a1 u0 + v0),   G u1 = g1,
 *   a0 = 4/h^2, a1 = 2/h, a2 = 4/h, a3 = 1, with C, K, G, F at t1 (the
 * contact points at t1).  The tyre contact of vbi.h adds (k_t + a1 c_t) B B^T
 * + c_t B D^T (B = [-phi(x_c); e_axle], D = [-v phi'(x_c); 0], the
 * convective term) and the static axle load phi P to the bridge.  Dense LU
 * with partial pivoting (written out, see lu_factor) of the assembled matrix; before the bridge is loaded only the
 * vehicle block is solved and its factorisation is reused.  Events (contact
 * loss/landing, friction stick/slip) are located by cutting the step at the
 * linear-interpolated zero of the event function (vbi.h).
 * Ref: [HumarKashif1993] eq. (5), (6), (10)-(12); [GuptaTraillNash1980]
 *      eq. (1)-(7), Fig. 4-5; [GonzalezSchmidt2017] section 4.3;
 *      Newmark (1959) average acceleration.
 */
#include "bridgedyn/vbi.h"

#include "vbi_internal.h"
#include "vbi_kinematics.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------------ */
/* workspace                                                           */

void bd_vbi_ws_free(ws_t *w) {
  free(w->omega);
  free(w->zeta);
  free(w->Mv);
  free(w->Cv);
  free(w->Cvt);
  free(w->Kv);
  free(w->block);
  free(w->phi);
  free(w->dphi);
  free(w->phi0);
  free(w->dphi0);
  free(w->ex_coef);
  free(w->ex_coef2);
  free(w->ex_qf);
  free(w->ex_z);
  free(w->ex_piv);
  free(w->Ad);
  free(w->bd);
  free(w->tmp);
  free(w->scratch);
  free(w->sc_d);
  free(w->sc_cappiv);
  free(w->piv);
  free(w->bk_idx);
  free(w->bk_inv);
  bd_vbi_approach_free(w->app);
  bd_vbi_multirate_free(w->mr);
}

/* ------------------------------------------------------------------ */
/* setup                                                               */

static void body_coeffs(const bd_vehicle *V, size_t dof0, size_t b, double x,
                        size_t *dz, size_t *dt, double *ct) {
  size_t d = dof0 + bd_vbi_dof_body(V, b);
  *dz = d;
  if (bd_vehicle_body_has_pitch(V, b)) {
    *dt = d + 1;
    *ct = V->body[b].x_cg - x;
  } else {
    *dt = NONE;
    *ct = 0.0;
  }
}

/* K += k h h^T (and C) for a suspension between axle dof and a body point */
static void add_element(double *K, size_t nv, size_t base, const size_t *idx,
                        const double *cf, size_t nidx, double k) {
  for (size_t i = 0; i < nidx; i++)
    for (size_t j = 0; j < nidx; j++)
      K[(idx[i] - base) * nv + (idx[j] - base)] += k * cf[i] * cf[j];
}

/* One wheel set of axle j as contact c with hop DOF da: the whole axle
 * (share 1, planar), or one wheel of the roll model (share 1/2 of the
 * axle's load, masses, springs, dampers and slider, at lateral position
 * ylat [m] on the body's roll DOF dr). */
static void setup_wheel(ws_t *w, size_t k, const bd_vbi_vehicle *in, size_t j, size_t c,
                        size_t da, double load, double share, double ylat, size_t dr) {
  const bd_vehicle *V = &in->vehicle;
  const vrun_t *R = &w->veh[k];
  contact_t *C = &w->con[c];
  C->veh = k;
  C->axle = j;
  C->P = share * load;
  C->contact = 1;
  C->rigid = V->tyre[j].rigid;
  C->kt = C->rigid ? 0.0 : share * V->tyre[j].stiffness;
  C->ct = C->rigid ? 0.0 : share * V->tyre[j].damping;
  C->Ds = C->rigid ? 0.0 : C->P / C->kt;
  C->twin = NONE;
  if (share < 1.0) bd_vbi_wheel_line(in, ylat, C);
  else bd_vbi_contact_lines(in, C);
  if (V->n_bodies == 0) {
    C->dof = NONE;
    return;
  }
  size_t base = w->nm;
  C->dof = da;
  w->Mv[da - base] = share * V->axle[j].mass;
  size_t dz, dt;
  double ct;
  body_coeffs(V, R->dof0, V->axle[j].body, V->axle[j].x, &dz, &dt, &ct);
  size_t idx[4] = {da, dz, 0, 0}, ni = 2;
  double cf[4] = {1.0, -1.0, 0.0, 0.0};
  if (dt != NONE) {
    idx[ni] = dt;
    cf[ni++] = -ct;
  }
  if (dr != NONE) {
    idx[ni] = dr;
    cf[ni++] = -ylat;
  }
  add_element(w->Kv, w->nv, base, idx, cf, ni, share * V->suspension[j].stiffness);
  add_element(w->Cv, w->nv, base, idx, cf, ni, share * V->suspension[j].damping);
  if (V->suspension[j].friction > 0.0) {
    friction_t *f = &w->fr[w->nfric++];
    memset(f, 0, sizeof *f);
    f->c = c;
    f->dof_a = da;
    f->dof_z = dz;
    f->dof_t = dt;
    f->coef_t = ct;
    f->dof_r = dr;
    f->coef_r = ylat;
    f->twin = NONE;
    f->Flim = share * V->suspension[j].friction;
  }
}

static bd_status setup_vehicle(ws_t *w, size_t k, const bd_vbi_vehicle *in, size_t dof0,
                               size_t c0, int roll, bd_error *err) {
  vrun_t *R = &w->veh[k];
  const bd_vehicle *V = &in->vehicle;
  R->in = in;
  R->dof0 = dof0;
  R->c0 = c0;
  R->nc = V->n_axles * (roll ? 2u : 1u);
  R->mass = bd_vehicle_mass(V);
  R->t_brake = NAN;
  double load[BD_VEHICLE_MAX_AXLES];
  bd_status st = bd_vehicle_static_loads(V, "vbi.vehicles", load, NULL, err);
  if (st) return st;
  size_t base = w->nm, roll_dof[BD_VEHICLE_MAX_BODIES];
  for (size_t b = 0; b < BD_VEHICLE_MAX_BODIES; b++) roll_dof[b] = NONE;
  /* the roll model's DOFs after the planar ones: the bodies' rolls, then
   * the right wheels' hops (vbi_internal.h) */
  size_t extra = dof0 + bd_vehicle_dofs(V);
  for (size_t b = 0; b < V->n_bodies; b++) {
    size_t d = dof0 + bd_vbi_dof_body(V, b);
    w->Mv[d - base] = V->body[b].mass;
    R->pitch_dof[b] = NONE;
    if (bd_vehicle_body_has_pitch(V, b)) {
      w->Mv[d + 1 - base] = V->body[b].pitch_inertia;
      R->pitch_dof[b] = d + 1;
      R->brake_moment[b] = R->mass > 0.0 ? V->body[b].mass / R->mass * V->body[b].h_cg : 0.0;
    }
    roll_dof[b] = NONE;
    if (roll && V->body[b].roll_inertia > 0.0) {
      roll_dof[b] = extra++;
      w->Mv[roll_dof[b] - base] = V->body[b].roll_inertia;
    }
  }
  for (size_t j = 0; j < V->n_axles; j++) {
    size_t da = dof0 + bd_vbi_dof_axle(V, j), dr = roll_dof[V->n_bodies ? V->axle[j].body : 0];
    if (!roll) {
      setup_wheel(w, k, in, j, c0 + j, da, load[j], 1.0, 0.0, NONE);
      continue;
    }
    double half = 0.5 * in->track;
    size_t cl = c0 + j, cr = c0 + V->n_axles + j, nf = w->nfric;
    setup_wheel(w, k, in, j, cl, da, load[j], 0.5, half, dr);
    setup_wheel(w, k, in, j, cr, extra + j, load[j], 0.5, -half, dr);
    w->con[cl].twin = cr;
    w->con[cr].twin = cl;
    if (w->nfric == nf + 2) { /* the wheels' sliders */
      w->fr[nf].twin = nf + 1;
      w->fr[nf + 1].twin = nf;
    }
  }
  for (size_t j = 0; j < V->n_joints; j++) {
    joint_t *J = &w->jt[w->njoint++];
    body_coeffs(V, dof0, V->joint[j].body_a, V->joint[j].x, &J->dof_a, &J->pit_a, &J->ca);
    body_coeffs(V, dof0, V->joint[j].body_b, V->joint[j].x, &J->dof_b, &J->pit_b, &J->cb);
  }
  return BD_OK;
}

static bd_status ws_alloc(ws_t *w, size_t nmax) {
  size_t n = w->n, nv = w->nv;
  w->omega = calloc(w->nm + 1, sizeof(double));
  w->zeta = calloc(w->nm + 1, sizeof(double));
  w->Mv = calloc(nv + 1, sizeof(double));
  w->Cv = calloc(nv * nv + 1, sizeof(double));
  w->Cvt = calloc(nv * nv + 1, sizeof(double));
  w->Kv = calloc(nv * nv + 1, sizeof(double));
  w->block = calloc(7 * (n + 1) + nmax, sizeof(double));
  w->u = w->block;
  w->phi = calloc(w->ncont * w->nm + 1, sizeof(double));
  w->phz = w->phz_buf[0]; /* phi and phi0 start zero */
  w->phz0 = w->phz_buf[1];
  memset(w->phz_buf, 1, sizeof w->phz_buf);
  w->dphi = calloc(w->ncont * w->nm + 1, sizeof(double));
  w->Ad = calloc(nmax * nmax, sizeof(double));
  w->bd = calloc(nmax, sizeof(double));
  w->tmp = calloc(2 * nmax, sizeof(double));
  w->scratch = calloc(2 * w->nm + 2, sizeof(double));
  size_t nmc = w->nm * w->ncont;
  w->sc_d = calloc(2 * w->nm + 4 * nmc + w->ncont * w->ncont + 1, sizeof(double));
  w->sc_cappiv = calloc(w->ncont + 1, sizeof(size_t));
  if (w->sc_d) {
    w->sc_zb = w->sc_d + w->nm;
    w->sc_phi = w->sc_zb + w->nm;
    w->sc_psi = w->sc_phi + nmc;
    w->sc_x = w->sc_psi + nmc;
    w->sc_ud = w->sc_x + nmc;
    w->sc_cap = w->sc_ud + nmc;
  }
  w->piv = calloc(nmax, sizeof(size_t));
  w->phi0 = calloc(w->ncont * w->nm + 1, sizeof(double));
  w->dphi0 = calloc(w->ncont * w->nm + 1, sizeof(double));
  w->ex_coef = calloc(w->nm + 1, sizeof(bd_sdof_coef));
  w->ex_coef2 = calloc(w->nm + 1, sizeof(bd_sdof_coef));
  size_t nc2 = w->ncont * w->ncont;
  w->ex_qf = calloc(4 * w->nm + 2 * nc2 + nmax + 1, sizeof(double));
  w->ex_z = calloc(w->ncont * nmax + 1, sizeof(double));
  w->ex_piv = calloc(w->ncont + 1, sizeof(size_t));
  w->bk_idx = calloc(4 * nmax + 1, sizeof(size_t));
  w->bk_inv = calloc(2 * nmax * nmax + 1, sizeof(double));
  if (!w->omega || !w->zeta || !w->Mv || !w->Cv || !w->Cvt || !w->Kv || !w->block || !w->phi ||
      !w->dphi || !w->Ad || !w->bd || !w->tmp || !w->scratch || !w->piv || !w->sc_d ||
      !w->sc_cappiv || !w->phi0 || !w->dphi0 || !w->ex_coef || !w->ex_coef2 || !w->ex_qf ||
      !w->ex_z || !w->ex_piv || !w->bk_idx || !w->bk_inv)
    return BD_ERR_NOMEM;
  w->bk_of = w->bk_idx + nmax;
  w->bk_pos = w->bk_of + nmax;
  w->bk_piv = w->bk_pos + nmax;
  w->bk_lu = w->bk_inv + nmax * nmax;
  w->ex_vf = w->ex_qf + w->nm;
  w->ex_f = w->ex_vf + w->nm; /* 2 nm */
  w->ex_W = w->ex_f + 2 * w->nm;
  w->ex_S = w->ex_W + nc2;
  w->ex_y = w->ex_S + nc2;
  w->v = w->u + (n + 1);
  w->a = w->v + (n + 1);
  w->u1 = w->a + (n + 1);
  w->v1 = w->u1 + (n + 1);
  w->a1 = w->v1 + (n + 1);
  w->lam = w->a1 + (n + 1);
  w->tmp2 = w->tmp + nmax;
  return BD_OK;
}

/* The maximum force of contact c: on the bridge (anywhere on rigid ground). */
static void record_force(const ws_t *w, size_t c, bd_vbi_result *out) {
  const contact_t *C = &w->con[c];
  if ((!has_bridge(w) || on_bridge(w, C->x)) && C->F > out->max_force[c]) out->max_force[c] = C->F;
}

void bd_vbi_sink_accept(ws_t *w, bd_vbi_sink *s, double t) {
  for (size_t l = 0; l < w->n_live; l++) { /* a detached vehicle's entries stay, off the bridge */
    size_t c = w->live[l];
    const contact_t *C = &w->con[c];
    w->x_hist[c] = C->x;
    w->f_hist[c] = C->F;
    if (s->hist) { /* the ground under the tyre: for the history only */
      double wc = 0.0;
      if (w->nm && on_bridge(w, C->x)) {
        const double *ph = w->phi0 + c * w->nm; /* accepted positions */
        for (size_t i = 0; i < w->nm; i++) wc += ph[i] * w->u[i];
      }
      w->g_hist[c] = wc - C->r;
    }
    record_force(w, c, s->out);
  }
  for (size_t k = 0; k < w->nveh; k++) {
    w->speed_hist[k] = w->veh[k].v;
    if (w->veh[k].v < s->out->min_speed) s->out->min_speed = w->veh[k].v;
  }
  if (s->recording && s->resp) {
    bd_response_record_phi(s->resp, t, w->u, w->ncont, w->x_hist, w->f_hist, w->phi0);
    if (s->stat) bd_vbi_static_record(s->stat, s->resp, t, w->ncont, w->x_hist, w->p_hist);
  }
  if (s->hist) {
    bd_vbi_state st;
    st.t = t;
    st.recording = s->recording;
    st.n_modes = w->nm;
    st.q = w->u;
    st.dq = w->v;
    st.n_contacts = w->ncont;
    st.x_contact = w->x_hist;
    st.force = w->f_hist;
    st.ground = w->g_hist;
    st.n_vehicle_dofs = w->nv;
    st.u = w->u + w->nm;
    st.du = w->v + w->nm;
    st.speed = w->speed_hist;
    st.resp = s->resp;
    s->hist(s->ctx, &st);
  }
}

int bd_vbi_vehicle_done(const ws_t *w, size_t k) {
  const vrun_t *R = &w->veh[k];
  if (R->stopped) return 1;
  double S = R->length;
  if (R->in->direction < 0) return R->x + S < 0.0;
  return R->x - S > w->L;
}

double bd_vbi_entry_distance(const ws_t *w, size_t k) {
  const vrun_t *R = &w->veh[k];
  return R->in->direction < 0 ? R->x - w->L : -R->x;
}

/* Time until the first front axle reaches its bridge end at the current
 * speeds [s] (0: one is there; HUGE_VAL: none moves). */
static double time_to_entry(const ws_t *w) {
  double tmin = HUGE_VAL;
  for (size_t k = 0; k < w->nveh; k++) {
    const vrun_t *R = &w->veh[k];
    double d = bd_vbi_entry_distance(w, k);
    if (d <= 1e-9 * (1.0 + w->L)) return 0.0;
    if (R->v > 0.0 && !R->stopped) tmin = fmin(tmin, d / R->v);
  }
  return tmin;
}

static bd_status check_input(const bd_vbi_bridge *br, const bd_response *resp,
                             const bd_vbi_vehicle *veh, size_t n, const bd_vbi_params *p,
                             bd_error *err) {
  if (!veh || n == 0 || n > BD_VBI_MAX_VEHICLES)
    return bd_error_set(err, BD_ERR_INPUT, "vbi.vehicles",
                        "must hold 1..%d vehicles, got %zu", BD_VBI_MAX_VEHICLES, n);
  if ((br->beam == NULL) != (resp == NULL) || (br->beam && br->deck))
    return bd_error_set(err, BD_ERR_INPUT, "bd_vbi_run",
                        "modes and response must both be given or both be NULL (a 2-D deck: "
                        "no response)");
  if (!p || !(p->dt >= 0.0) || !(p->free_vibration_time >= 0.0) || !(p->stop_speed >= 0.0))
    return bd_error_set(err, BD_ERR_INPUT, "vbi.params",
                        "dt, free_vibration_time and stop_speed must be >= 0");
  char where[64];
  size_t wheels = 0;
  for (size_t k = 0; k < n; k++) {
    snprintf(where, sizeof where, "vbi.vehicles[%zu]", k);
    bd_status st = bd_vehicle_check(&veh[k].vehicle, where, err);
    if (st) return st;
    st = bd_vbi_deck_roll_check(br->deck != NULL, &veh[k], where, err);
    if (st) return st;
    wheels += veh[k].vehicle.n_axles * (bd_vbi_vehicle_rolls(br, &veh[k]) ? 2u : 1u);
    if (wheels > BD_VBI_MAX_CONTACTS)
      return bd_error_set(err, BD_ERR_INPUT, "vbi.vehicles",
                          "more than %d wheel contacts (the roll model puts two per axle)",
                          (int)BD_VBI_MAX_CONTACTS);
    if (!(isfinite(veh[k].speed) && veh[k].speed > 0.0))
      return bd_error_set(err, BD_ERR_INPUT, where, "speed: must be > 0 m/s, got %g m/s",
                          veh[k].speed);
    if (veh[k].direction != 1 && veh[k].direction != -1)
      return bd_error_set(err, BD_ERR_INPUT, where, "direction: must be +1 or -1, got %d",
                          veh[k].direction);
    if (veh[k].braking && !(veh[k].brake_ratio >= 0.0 && veh[k].brake_rise_time >= 0.0 &&
                            isfinite(veh[k].brake_x)))
      return bd_error_set(err, BD_ERR_INPUT, where,
                          "braking: brake_ratio and brake_rise_time must be >= 0 and "
                          "brake_x finite, got %g, %g s, %g m",
                          veh[k].brake_ratio, veh[k].brake_rise_time, veh[k].brake_x);
    if (!isfinite(veh[k].initial_bounce) ||
        (veh[k].initial_bounce != 0.0 &&
         bd_vehicle_bounce_omega(&veh[k].vehicle, 0) <= 0.0))
      return bd_error_set(err, BD_ERR_INPUT, where,
                          "initial_bounce: needs a first body with a bounce frequency, got "
                          "A_v = %g",
                          veh[k].initial_bounce);
  }
  return BD_OK;
}

bd_status bd_vbi_ws_setup(ws_t *w, const bd_vbi_bridge *br, const bd_road *road,
                          const bd_vbi_vehicle *veh, size_t n, const bd_vbi_params *p,
                          bd_error *err) {
  memset(w, 0, sizeof *w);
  w->m = br->beam;
  w->deck = br->deck;
  w->road = road;
  w->p = p;
  bd_vbi_bridge_info(br, &w->L, &w->nm, NULL, NULL);
  w->nveh = n;
  int roll[BD_VBI_MAX_VEHICLES];
  for (size_t k = 0; k < n; k++) {
    roll[k] = bd_vbi_vehicle_rolls(br, &veh[k]);
    w->nv += bd_vehicle_dofs(&veh[k].vehicle) + (roll[k] ? bd_vehicle_roll_dofs(&veh[k].vehicle) : 0);
    w->ncont += veh[k].vehicle.n_axles * (roll[k] ? 2u : 1u);
  }
  w->n = w->nm + w->nv;
  size_t nmax = w->n + w->ncont * 3 + n * BD_VEHICLE_MAX_JOINTS + n + 1;
  if (ws_alloc(w, nmax))
    return bd_error_set(err, BD_ERR_NOMEM, "bd_vbi_run", "out of memory (%zu DOFs)", w->n);
  for (size_t i = 0; i < w->nm; i++) bd_vbi_bridge_mode(br, i, &w->omega[i], &w->zeta[i]);
  size_t dof = w->nm, c0 = 0;
  char where[64];
  double xs[BD_VBI_MAX_VEHICLES];
  bd_vbi_start_positions(veh, n, p, road != NULL, w->L, xs);
  for (size_t k = 0; k < n; k++) {
    bd_status st = setup_vehicle(w, k, &veh[k], dof, c0, roll[k], err);
    if (st) return st;
    vrun_t *R = &w->veh[k];
    int dir = veh[k].direction;
    double x0 = xs[k];
    snprintf(where, sizeof where, "vbi.vehicles[%zu].start_x", k);
    if (has_bridge(w) && (dir > 0 ? x0 > 0.0 : x0 < w->L))
      return bd_error_set(err, BD_ERR_INPUT, where,
                          "must leave every axle off the bridge at t = 0 (front axle <= 0 m "
                          "travelling +x, >= %g m travelling -x), got %g m",
                          w->L, x0);
    R->x = x0;
    R->dir = dir < 0 ? -1.0 : 1.0; /* once: the step reads these per contact */
    R->length = bd_vehicle_length(&veh[k].vehicle);
    R->x_start = x0;
    R->v = veh[k].speed;
    dof += bd_vehicle_dofs(&veh[k].vehicle) + (roll[k] ? bd_vehicle_roll_dofs(&veh[k].vehicle) : 0);
    c0 += R->nc;
  }
  for (size_t i = 0; i < w->nv; i++) /* C by columns (assemble_rhs) */
    for (size_t j = 0; j < w->nv; j++) w->Cvt[j * w->nv + i] = w->Cv[i * w->nv + j];
  bd_vbi_live_update(w);
  w->lean = bd_vbi_lean_applies(w);
  return BD_OK;
}

/* A group that does not move as one platoon (directions or speeds differ,
 * or someone brakes) gets its static reference along the actual
 * trajectories (vbi_static.c). */
static int is_platoon(const bd_vbi_vehicle *veh, size_t n) {
  int platoon = 1;
  for (size_t k = 1; k < n; k++)
    platoon &= veh[k].direction == veh[0].direction && veh[k].speed == veh[0].speed;
  for (size_t k = 0; k < n && n > 1; k++) platoon &= !veh[k].braking;
  return platoon;
}

static void result_start(const ws_t *w, double dt, bd_vbi_result *out) {
  out->dt = dt;
  out->n_contacts = w->ncont;
  for (size_t c = 0; c < w->ncont; c++) {
    out->static_force[c] = w->con[c].P;
    out->max_force[c] = -HUGE_VAL;
  }
}

static void result_finish(const ws_t *w, double t, bd_vbi_result *out) {
  out->t_end = t;
  for (size_t k = 0; k < w->nveh; k++) out->stopped |= w->veh[k].stopped;
  for (size_t c = 0; c < w->ncont; c++) {
    if (out->max_force[c] == -HUGE_VAL) out->max_force[c] = 0.0;
    out->force_ratio[c] = out->static_force[c] > 0.0 ? out->max_force[c] / out->static_force[c]
                                                    : 0.0;
  }
}

/* The wheels leave the road at almost every step: stop (see
 * BD_VBI_MAX_LOSSES_PER_CONTACT), naming the first wheel and what to change. */
static bd_status chatter_error(const ws_t *w, const bd_vbi_result *out, double t,
                               bd_error *err) {
  const bd_vbi_event *e = &out->contact_loss[0];
  int rigid = 0;
  for (size_t c = 0; c < w->ncont; c++) rigid |= w->con[c].rigid;
  return bd_error_set(err, BD_ERR_NUMERIC, "$.vehicle",
                      "%zu contact losses of %zu wheel(s) by t = %.4g s (the first at x = %.4g "
                      "m, vehicle %zu axle %zu): the wheels leave the road at almost every step, which "
                      "gives no meaningful DAF; %s",
                      out->n_contact_loss, w->ncont, t, e->x, e->vehicle, e->axle,
                      rigid ? "a rigid tyre follows every kink of a rough road profile: give "
                              "the tyres their stiffness (vehicle.axles[].tyre)"
                            : "check the road (class, features) and the vehicle's tyres and "
                              "suspensions");
}

/* ---- rigid tyres over the road's slope kinks (vbi_kinematics.h) ---- */

typedef struct {
  int on;                            /* a contact stops at kinks (else nothing is done) */
  double done[BD_VBI_MAX_CONTACTS];  /* per contact: the last kink treated [m] */
} kinks_t;

static void kinks_setup(const ws_t *w, kinks_t *K) {
  K->on = 0;
  for (size_t c = 0; c < w->ncont; c++) {
    K->done[c] = -w->veh[w->con[c].veh].dir * HUGE_VAL;
    K->on |= bd_vbi_kink_contact(w, c);
  }
}

/* The time [s] from t until the first rigid tyre in contact is on its next
 * kink (HUGE_VAL: none). */
static double kinks_next(ws_t *w, const kinks_t *K, double t) {
  double tk = HUGE_VAL, xk;
  for (size_t l = 0; l < w->n_live; l++) {
    size_t c = w->live[l];
    if (!w->con[c].contact || !bd_vbi_kink_contact(w, c)) continue;
    if (bd_vbi_kink_pending(w, c, K->done[c], &xk)) tk = fmin(tk, bd_vbi_kink_time(w, c, t, xk));
  }
  return tk;
}

/* After a step of h [s] that ends on a kink: every rigid tyre on its next
 * kink (to the step's event tolerance) has its rates projected there with
 * the slope ahead, and the kink is done (also for a wheel in the air).
 * Returns how many were done. */
static size_t kinks_treat(ws_t *w, kinks_t *K, double h, bd_vbi_result *out) {
  double xk;
  size_t n = 0;
  for (size_t l = 0; l < w->n_live; l++) {
    size_t c = w->live[l];
    contact_t *C = &w->con[c];
    if (!bd_vbi_kink_contact(w, c) || !bd_vbi_kink_pending(w, c, K->done[c], &xk)) continue;
    const vrun_t *R = &w->veh[C->veh];
    double short_of = R->dir * (xk - C->x); /* > 0: still before it */
    if (short_of > 1e-9 * (1.0 + fabs(xk)) + R->v * w->p->event_tolerance * h) continue;
    K->done[c] = xk;
    n++;
    if (!C->contact) continue;
    int dir = R->dir > 0.0 ? 1 : -1;
    bd_vbi_kink_rates(w, c, bd_road_slope_ahead(w->road, short_of > 0.0 ? xk : C->x, dir));
    for (size_t q = R->c0; q < R->c0 + R->nc; q++) record_force(w, q, out); /* the force after it */
  }
  return n;
}

/* The time loop: the approach with the vehicle step (landing on the bridge
 * entry), then the bridge step until every vehicle has left plus the free
 * vibration window.  *t_end receives the last time. */
static bd_status time_loop(ws_t *w, bd_vbi_sink *sink, double dt, double dt_app,
                           bd_vbi_result *out, double *t_end, bd_error *err) {
  const bd_vbi_params *p = w->p;
  double t = 0.0, t_done = NAN;
  /* generous cap: the slowest possible crossing at the lowest speed.  It is
   * checked before stepping with the time every vehicle needs to clear the
   * bridge at its initial speed (the approach is stepped with dt_app >= dt,
   * so this overestimates), and again while stepping (braking). */
  const size_t max_steps = 50000000;
  bd_status st = BD_OK;
  double t_need = 0.0;
  for (size_t k = 0; k < w->nveh; k++) {
    double S = w->veh[k].length, x = w->veh[k].x;
    double dist = bd_vbi_exit_distance(w->veh[k].in->direction, x, S, w->L);
    if (dist > 0.0 && w->veh[k].in->speed > 0.0) t_need = fmax(t_need, dist / w->veh[k].in->speed);
  }
  t_need += p->free_vibration_time;
  if (t_need / dt > (double)max_steps)
    return bd_error_set(err, BD_ERR_INPUT, "$.analysis",
                        "the crossing needs about %.3g steps of %.3g s (%.4g s until the last "
                        "axle leaves), more than the solver's cap of %zu: raise the speed or "
                        "analysis.dt, or lower the vehicle frequencies",
                        t_need / dt, dt, t_need, max_steps);
  kinks_t K;
  kinks_setup(w, &K);
  bd_vbi_sink_accept(w, sink, t);
  while (st == BD_OK) {
    int all_done = 1;
    for (size_t k = 0; k < w->nveh; k++) all_done &= bd_vbi_vehicle_done(w, k);
    if (all_done && isnan(t_done)) t_done = t;
    if (!isnan(t_done) && t >= t_done + p->free_vibration_time - 1e-12 * (1.0 + t)) break;
    double h = dt;
    if (has_bridge(w) && !w->active) {
      double te = time_to_entry(w);
      if (te <= 0.0) {
        w->active = 1; /* the leading axle is at the entry: bridge DOFs join */
        w->factor_valid = 0;
        sink->recording = 1;
        continue;
      }
      /* land the approach on the entry (braking makes it approximate; the
       * bridge joins at the first step end within 1e-9 L of it, or the
       * next step starts on the bridge at rest - exact either way, since
       * the bridge is unloaded until then).  The exact propagator's step
       * divides the approach (approach_step), so its last step lands up
       * to rounding. */
      h = fmin(dt_app, te);
      if (bd_vbi_approach_ready(w, w->app_h)) h = te < w->app_h * (1.0 - 1e-9) ? te : w->app_h;
    } else if (!has_bridge(w)) {
      h = dt_app;
    } else if (w->mr) {
      st = bd_vbi_multirate_schedule(w, t, h, out, err);
      if (st) break;
    }
    int kink = 0; /* the step ends on a kink under a rigid tyre */
    if (K.on) {
      double tk = kinks_next(w, &K, t);
      if (tk <= w->p->event_tolerance * h && kinks_treat(w, &K, h, out) > 0)
        continue; /* it was on one now */
      if (tk <= h * (1.0 + 1e-9)) { /* within rounding of the step's end: that end */
        h = fmin(h, tk);
        kink = 1;
      }
    }
    st = bd_vbi_step_advance(w, &t, h, out, sink, err);
    if (st == BD_OK && kink) kinks_treat(w, &K, h, out);
    if (st == BD_OK && out->n_contact_loss > BD_VBI_MAX_LOSSES_PER_CONTACT * w->ncont)
      st = chatter_error(w, out, t, err);
    if (st == BD_OK && out->steps > max_steps)
      st = bd_error_set(err, BD_ERR_NUMERIC, "bd_vbi_run",
                        "more than %zu steps (t = %g s, dt = %g s): the vehicle never "
                        "leaves the bridge?",
                        max_steps, t, dt);
  }
  *t_end = t;
  return st;
}

/* The step of the exact propagator off the bridge: road_resolution at the
 * fastest vehicle (never below the Newmark approach step dt_app; analysis.dt
 * when given), shortened so that a whole number of steps reaches the entry. */
static double approach_step(const ws_t *w, const bd_vbi_vehicle *veh, size_t n, double dt_app) {
  const bd_vbi_params *p = w->p;
  double h = dt_app;
  if (p->dt > 0.0) {
    h = p->dt;
  } else if (p->road_resolution > 0.0) {
    double vmax = 0.0;
    for (size_t k = 0; k < n; k++) vmax = fmax(vmax, veh[k].speed);
    if (vmax > 0.0) h = fmax(dt_app, p->road_resolution / vmax);
  }
  double te = time_to_entry(w);
  if (isfinite(te) && te > 0.0) h = te / ceil(te / h * (1.0 - 1e-12));
  return h;
}

/* Static reference of a platoon: the group as it started (offsets behind
 * the leading front axle in the direction of travel). */
static bd_status platoon_daf(const ws_t *w, const bd_response *resp, bd_daf *daf,
                             bd_error *err) {
  double force[BD_VBI_MAX_CONTACTS], offset[BD_VBI_MAX_CONTACTS];
  double xs0[BD_VBI_MAX_CONTACTS];
  int dir = w->veh[0].in->direction;
  double lead = dir > 0 ? -HUGE_VAL : HUGE_VAL;
  for (size_t c = 0; c < w->ncont; c++) {
    const contact_t *C = &w->con[c];
    const bd_vbi_vehicle *in = w->veh[C->veh].in;
    xs0[c] = w->veh[C->veh].x_start - dir * in->vehicle.axle[C->axle].x; /* at t = 0 */
    lead = dir > 0 ? fmax(lead, xs0[c]) : fmin(lead, xs0[c]);
  }
  for (size_t c = 0; c < w->ncont; c++) {
    force[c] = w->con[c].P;
    offset[c] = dir > 0 ? lead - xs0[c] : xs0[c] - lead;
  }
  return bd_response_daf_dir(resp, force, offset, w->ncont, dir, daf, err);
}

static bd_status run_once(const bd_vbi_bridge *br, bd_response *resp, const bd_road *road,
                          const bd_vbi_vehicle *veh, size_t n, const bd_vbi_params *p,
                          bd_vbi_history_fn hist, void *ctx, bd_vbi_result *out,
                          bd_error *err) {
  memset(out, 0, sizeof *out);
  out->min_speed = HUGE_VAL;
  ws_t w;
  bd_status st = bd_vbi_ws_setup(&w, br, road, veh, n, p, err);
  if (!st) st = bd_vbi_step_initial(&w, out, err);
  bd_vbi_sink sink = {resp, hist, ctx, out, 0, NULL};
  if (!st && resp && !is_platoon(veh, n)) st = bd_vbi_static_alloc(br->beam, resp, &sink.stat, err);
  double dt = bd_vbi_time_step(br, veh, n, p, road != NULL);
  double dt_app = p->dt > 0.0 ? p->dt : fmax(dt, bd_vbi_vehicle_rule(br, veh, n, p, road != NULL));
  if (!isfinite(dt_app)) dt_app = dt;
  double t = 0.0;
  if (!st && bd_vbi_approach_applies(&w) && time_to_entry(&w) > 0.0)
    st = bd_vbi_approach_alloc(&w, w.app_h = approach_step(&w, veh, n, dt_app), &w.app, err);
  if (!st) st = bd_vbi_multirate_alloc(&w, br, road, veh, hist != NULL, dt_app, &w.mr, err);
  if (!st) {
    result_start(&w, dt, out);
    for (size_t c = 0; c < w.ncont; c++) w.p_hist[c] = w.con[c].P;
    if (resp) bd_response_reset(resp);
    st = time_loop(&w, &sink, dt, dt_app, out, &t, err);
    result_finish(&w, t, out);
  }
  if (st == BD_OK && resp && !w.active) {
    /* every vehicle stopped (or the run ended) before the bridge: nothing
     * was recorded, the DAF is reported as 0 */
    memset(&out->daf, 0, sizeof out->daf);
  } else if (st == BD_OK && resp && sink.stat) {
    st = bd_vbi_static_daf(sink.stat, resp, &out->daf, err);
  } else if (st == BD_OK && resp) {
    st = platoon_daf(&w, resp, &out->daf, err);
  }
  bd_vbi_static_free(sink.stat);
  bd_vbi_ws_free(&w);
  return st;
}

bd_status bd_vbi_run_on(const bd_vbi_bridge *br, bd_response *resp, const bd_road *road,
                        const bd_vbi_vehicle *veh, size_t n_veh, const bd_vbi_params *p,
                        bd_vbi_history_fn hist, void *hist_ctx, bd_vbi_result *out,
                        bd_error *err) {
  bd_vbi_params def = bd_vbi_params_default();
  if (!p) p = &def;
  bd_status st = check_input(br, resp, veh, n_veh, p, err);
  if (st) return st;
  if (!p->convergence_check || !resp)
    return run_once(br, resp, road, veh, n_veh, p, hist, hist_ctx, out, err);
  /* the dt/2 run first, so that resp ends up holding the main run */
  bd_vbi_params half = *p;
  half.convergence_check = 0;
  half.dt = 0.5 * bd_vbi_time_step(br, veh, n_veh, p, road != NULL);
  bd_vbi_result r2;
  st = run_once(br, resp, road, veh, n_veh, &half, NULL, NULL, &r2, err);
  if (st) return st;
  st = run_once(br, resp, road, veh, n_veh, p, hist, hist_ctx, out, err);
  if (st) return st;
  out->convergence_checked = 1;
  out->daf_half_dt = r2.daf.daf_moment;
  out->daf_change = r2.daf.daf_moment > 0.0
                        ? fabs(out->daf.daf_moment - r2.daf.daf_moment) / r2.daf.daf_moment
                        : 0.0;
  out->daf_change_deflection =
      r2.daf.daf_deflection > 0.0
          ? fabs(out->daf.daf_deflection - r2.daf.daf_deflection) / r2.daf.daf_deflection
          : 0.0;
  out->daf_change_reaction = bd_daf_reaction_change(&out->daf, &r2.daf);
  return BD_OK;
}

bd_status bd_vbi_run(const bd_modes *m, bd_response *resp, const bd_road *road,
                     const bd_vbi_vehicle *veh, size_t n_veh, const bd_vbi_params *p,
                     bd_vbi_history_fn hist, void *hist_ctx, bd_vbi_result *out,
                     bd_error *err) {
  bd_vbi_bridge br = {m, NULL};
  return bd_vbi_run_on(&br, resp, road, veh, n_veh, p, hist, hist_ctx, out, err);
}
