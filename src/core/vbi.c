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
 * (GSL) of the assembled matrix; before the bridge is loaded only the
 * vehicle block is solved and its factorisation is reused.  Events (contact
 * loss/landing, friction stick/slip) are located by cutting the step at the
 * linear-interpolated zero of the event function (vbi.h).
 * Ref: [HumarKashif1993] eq. (5), (6), (10)-(12); [GuptaTraillNash1980]
 *      eq. (1)-(7), Fig. 4-5; [GonzalezSchmidt2017] section 4.3;
 *      Newmark (1959) average acceleration.
 */
#include "bridgedyn/vbi.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>

#define PI 3.14159265358979323846
#define NONE SIZE_MAX

/* ------------------------------------------------------------------ */
/* closed forms                                                        */

double bd_vbi_bump_beta(double speed, double f_v, double H) {
  return speed / (2.0 * f_v * H);
}

double bd_vbi_bump_amplitude(double beta) {
  if (!(beta > 0.0)) return 0.0;
  if (fabs(beta - 1.0) < 1e-6) return PI / 2.0; /* limit of the 0/0 form */
  return fabs(2.0 * beta * cos(PI / (2.0 * beta)) / (1.0 - beta * beta));
}

double bd_vbi_bounce_av(double p, double f_v) {
  double w = 2.0 * PI * f_v;
  return p * w * w / BD_VEHICLE_GRAVITY;
}

double bd_vbi_bounce_p(double av, double f_v) {
  double w = 2.0 * PI * f_v;
  return av * BD_VEHICLE_GRAVITY / (w * w);
}

/* ------------------------------------------------------------------ */
/* parameters                                                          */

bd_vbi_vehicle bd_vbi_vehicle_default(const bd_vehicle *v) {
  bd_vbi_vehicle x;
  memset(&x, 0, sizeof x);
  if (v) x.vehicle = *v;
  x.start_x = NAN;
  x.speed = 20.0;
  x.direction = 1;
  x.brake_ratio = 0.6;
  x.brake_rise_time = 0.5;
  return x;
}

bd_vbi_params bd_vbi_params_default(void) {
  bd_vbi_params p;
  memset(&p, 0, sizeof p);
  p.steps_per_crossing = 500;
  p.bridge_mode_fraction = 0.1;
  p.vehicle_mode_fraction = 0.05;
  p.road_resolution = 0.1;
  p.approach_length = 100.0;
  p.stop_speed = 0.015;
  p.event_tolerance = 1e-6;
  p.max_event_iterations = 50;
  return p;
}

size_t bd_vbi_dof_body(const bd_vehicle *v, size_t b) {
  size_t k = 0;
  for (size_t i = 0; i < b && i < v->n_bodies; i++) k += 1 + (size_t)bd_vehicle_body_has_pitch(v, i);
  return k;
}

size_t bd_vbi_dof_axle(const bd_vehicle *v, size_t j) {
  return bd_vbi_dof_body(v, v->n_bodies) + j;
}

static double vehicle_rule(const bd_vbi_vehicle *veh, size_t n, const bd_vbi_params *p,
                           int with_road) {
  double dt = HUGE_VAL;
  for (size_t k = 0; k < n; k++) {
    double w = bd_vehicle_max_omega(&veh[k].vehicle);
    if (w > 0.0 && p->vehicle_mode_fraction > 0.0)
      dt = fmin(dt, p->vehicle_mode_fraction * 2.0 * PI / w);
    if (with_road && p->road_resolution > 0.0 && veh[k].speed > 0.0)
      dt = fmin(dt, p->road_resolution / veh[k].speed);
  }
  return dt;
}

static double time_step(const bd_modes *m, const bd_vbi_vehicle *veh, size_t n,
                        const bd_vbi_params *p, int with_road) {
  if (p->dt > 0.0) return p->dt;
  double dt = vehicle_rule(veh, n, p, with_road);
  if (m) {
    double L = bd_modes_length(m), vmax = 0.0;
    for (size_t k = 0; k < n; k++) vmax = fmax(vmax, veh[k].speed);
    if (p->steps_per_crossing > 0 && vmax > 0.0)
      dt = fmin(dt, L / vmax / (double)p->steps_per_crossing);
    size_t nm = bd_modes_count(m);
    if (nm > 0 && p->bridge_mode_fraction > 0.0)
      dt = fmin(dt, p->bridge_mode_fraction * 2.0 * PI / bd_modes_omega(m, nm - 1));
  }
  if (!isfinite(dt)) dt = 1e-3; /* nothing limits it: a documented fallback */
  return dt;
}

double bd_vbi_time_step(const bd_modes *m, const bd_vbi_vehicle *veh, size_t n_veh,
                        const bd_vbi_params *p) {
  return time_step(m, veh, n_veh, p, 0);
}

/* ------------------------------------------------------------------ */
/* workspace                                                           */

typedef struct {
  size_t veh, axle, dof; /* dof NONE for a constant force */
  double P;              /* static load [N] */
  double kt, ct;
  int rigid;
  double Ds;            /* static compression [m] */
  int contact;          /* 1 in contact */
  double x, F, D;       /* accepted position, total force, compression incr. */
  double x1, F1, D1, g1;/* trial values */
  double g0;            /* event function at the accepted state */
  int locked;
} contact_t;

typedef struct {
  size_t c;                 /* contact index (its axle) */
  size_t dof_a, dof_z, dof_t;
  double coef_t;            /* pitch coefficient x_cg - x */
  double Flim;
  int state;                /* 0 stick, +1 / -1 slip direction */
  double lock;              /* delta while stuck [m] */
  double force, force1;     /* friction force, accepted / trial [N] */
  double g0, g1;
  int locked;
  double t_prev, d_prev;    /* previous accepted state (NaN: none in this regime) */
} friction_t;

typedef struct {
  size_t dof_a, dof_b;      /* bounce DOFs */
  size_t pit_a, pit_b;      /* pitch DOFs or NONE */
  double ca, cb;            /* pitch coefficients */
} joint_t;

typedef struct {
  const bd_vbi_vehicle *in;
  size_t dof0, c0, nc;
  double x, v, x1, v1;      /* front axle position [m], speed [m/s] */
  double t_brake;           /* braking start time [s] or NaN */
  double t_brake1;
  int stopped, stopped1;
  double mass;
  double brake_moment[BD_VEHICLE_MAX_BODIES]; /* per unit braking force [m] */
  size_t pitch_dof[BD_VEHICLE_MAX_BODIES];
} vrun_t;

typedef struct {
  const bd_modes *m;
  const bd_road *road;
  const bd_vbi_params *p;
  size_t nm, nv, n;          /* modes, vehicle DOFs, total */
  size_t ncon_max;
  double L;
  int active;                /* bridge DOFs in the system */
  size_t nveh;
  vrun_t veh[BD_VBI_MAX_VEHICLES];
  size_t ncont;
  contact_t con[BD_VBI_MAX_CONTACTS];
  size_t nfric;
  friction_t fr[BD_VBI_MAX_CONTACTS];
  size_t njoint;
  joint_t jt[BD_VBI_MAX_VEHICLES * BD_VEHICLE_MAX_JOINTS];
  /* bridge */
  double *omega, *zeta;
  /* vehicle internal: diag mass, dense C, K (n_v x n_v) */
  double *Mv, *Cv, *Kv;
  /* state */
  double *u, *v, *a, *u1, *v1, *a1;
  double *lam;               /* multipliers of the last solve */
  double *block;             /* the allocation holding u .. lam */
  /* per contact modal values at the trial positions, ncont x nm */
  double *phi, *dphi;
  /* linear system */
  double *Ad, *bd;
  gsl_permutation *perm;
  size_t nloc, ncon;         /* current system size and constraint count */
  size_t con_kind[BD_VBI_MAX_CONTACTS * 2 + BD_VBI_MAX_VEHICLES * BD_VEHICLE_MAX_JOINTS];
  size_t con_index[BD_VBI_MAX_CONTACTS * 2 + BD_VBI_MAX_VEHICLES * BD_VEHICLE_MAX_JOINTS];
  int factor_valid;
  double factor_h;
  double h_trial;            /* step of the current trial [s] */
  double t_trial0;           /* its start [s] */
  /* scratch */
  double *tmp, *tmp2;
  double *scratch;           /* 2 n_modes */
  double x_hist[BD_VBI_MAX_CONTACTS], f_hist[BD_VBI_MAX_CONTACTS], g_hist[BD_VBI_MAX_CONTACTS];
  double speed_hist[BD_VBI_MAX_VEHICLES];
} ws_t;

enum { CON_JOINT = 0, CON_TYRE = 1, CON_STICK = 2 };

static void ws_free(ws_t *w) {
  free(w->omega);
  free(w->zeta);
  free(w->Mv);
  free(w->Cv);
  free(w->Kv);
  free(w->block);
  free(w->phi);
  free(w->dphi);
  free(w->Ad);
  free(w->bd);
  free(w->tmp);
  free(w->scratch);
  gsl_permutation_free(w->perm);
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

static bd_status setup_vehicle(ws_t *w, size_t k, const bd_vbi_vehicle *in, size_t dof0,
                               size_t c0, bd_error *err) {
  vrun_t *R = &w->veh[k];
  const bd_vehicle *V = &in->vehicle;
  R->in = in;
  R->dof0 = dof0;
  R->c0 = c0;
  R->nc = V->n_axles;
  R->mass = bd_vehicle_mass(V);
  R->t_brake = NAN;
  double load[BD_VEHICLE_MAX_AXLES];
  bd_status st = bd_vehicle_static_loads(V, "vbi.vehicles", load, NULL, err);
  if (st) return st;
  size_t nvd = w->nv, base = w->nm;
  for (size_t b = 0; b < V->n_bodies; b++) {
    size_t d = dof0 + bd_vbi_dof_body(V, b);
    w->Mv[d - base] = V->body[b].mass;
    R->pitch_dof[b] = NONE;
    if (bd_vehicle_body_has_pitch(V, b)) {
      w->Mv[d + 1 - base] = V->body[b].pitch_inertia;
      R->pitch_dof[b] = d + 1;
      R->brake_moment[b] = R->mass > 0.0 ? V->body[b].mass / R->mass * V->body[b].h_cg : 0.0;
    }
  }
  for (size_t j = 0; j < V->n_axles; j++) {
    contact_t *c = &w->con[c0 + j];
    c->veh = k;
    c->axle = j;
    c->P = load[j];
    c->contact = 1;
    c->rigid = V->tyre[j].rigid;
    c->kt = c->rigid ? 0.0 : V->tyre[j].stiffness;
    c->ct = c->rigid ? 0.0 : V->tyre[j].damping;
    c->Ds = c->rigid ? 0.0 : c->P / c->kt;
    if (V->n_bodies == 0) {
      c->dof = NONE;
      continue;
    }
    size_t da = dof0 + bd_vbi_dof_axle(V, j);
    c->dof = da;
    w->Mv[da - base] = V->axle[j].mass;
    size_t dz, dt;
    double ct;
    body_coeffs(V, dof0, V->axle[j].body, V->axle[j].x, &dz, &dt, &ct);
    size_t idx[3] = {da, dz, dt};
    double cf[3] = {1.0, -1.0, -ct};
    size_t ni = dt == NONE ? 2 : 3;
    add_element(w->Kv, nvd, base, idx, cf, ni, V->suspension[j].stiffness);
    add_element(w->Cv, nvd, base, idx, cf, ni, V->suspension[j].damping);
    if (V->suspension[j].friction > 0.0) {
      friction_t *f = &w->fr[w->nfric++];
      memset(f, 0, sizeof *f);
      f->c = c0 + j;
      f->dof_a = da;
      f->dof_z = dz;
      f->dof_t = dt;
      f->coef_t = ct;
      f->Flim = V->suspension[j].friction;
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
  w->Kv = calloc(nv * nv + 1, sizeof(double));
  w->block = calloc(7 * (n + 1) + nmax, sizeof(double));
  w->u = w->block;
  w->phi = calloc(w->ncont * w->nm + 1, sizeof(double));
  w->dphi = calloc(w->ncont * w->nm + 1, sizeof(double));
  w->Ad = calloc(nmax * nmax, sizeof(double));
  w->bd = calloc(nmax, sizeof(double));
  w->tmp = calloc(2 * nmax, sizeof(double));
  w->scratch = calloc(2 * w->nm + 2, sizeof(double));
  w->perm = gsl_permutation_alloc(nmax);
  if (!w->omega || !w->zeta || !w->Mv || !w->Cv || !w->Kv || !w->block || !w->phi ||
      !w->dphi || !w->Ad || !w->bd || !w->tmp || !w->scratch || !w->perm)
    return BD_ERR_NOMEM;
  w->v = w->u + (n + 1);
  w->a = w->v + (n + 1);
  w->u1 = w->a + (n + 1);
  w->v1 = w->u1 + (n + 1);
  w->a1 = w->v1 + (n + 1);
  w->lam = w->a1 + (n + 1);
  w->tmp2 = w->tmp + nmax;
  return BD_OK;
}

/* ------------------------------------------------------------------ */
/* kinematics                                                          */

/* Front-axle position and speed of vehicle k at t0 + h (trial). */
static void kinematics_trial(ws_t *w, double t0, double h) {
  for (size_t k = 0; k < w->nveh; k++) {
    vrun_t *R = &w->veh[k];
    const bd_vbi_vehicle *in = R->in;
    R->t_brake1 = R->t_brake;
    R->stopped1 = R->stopped;
    if (R->stopped) {
      R->x1 = R->x;
      R->v1 = 0.0;
      continue;
    }
    double dir = in->direction < 0 ? -1.0 : 1.0;
    if (in->braking && isnan(R->t_brake) && dir * (R->x - in->brake_x) >= 0.0)
      R->t_brake1 = t0; /* passes brake_x: brakes from this step on */
    if (isnan(R->t_brake1)) {
      R->x1 = R->x + dir * R->v * h;
      R->v1 = R->v;
      continue;
    }
    /* deceleration d(t) = ratio g min(1, (t - tb)/rise): integrate exactly
     * over [t0, t0 + h] in at most two linear pieces */
    double dmax = in->brake_ratio * BD_VEHICLE_GRAVITY, tb = R->t_brake1;
    double rise = in->brake_rise_time > 0.0 ? in->brake_rise_time : 0.0;
    double te = tb + rise, v = R->v, x = R->x, t = t0;
    double cut[2] = {fmin(fmax(te, t0), t0 + h), t0 + h};
    for (int s = 0; s < 2; s++) {
      double dtp = cut[s] - t;
      if (dtp <= 0.0) continue;
      double d0 = rise > 0.0 ? dmax * fmin(1.0, (t - tb) / rise) : dmax;
      double dd = (t < te && rise > 0.0) ? dmax / rise : 0.0; /* d' */
      double vn = v - d0 * dtp - 0.5 * dd * dtp * dtp;
      x += dir * (v * dtp - 0.5 * d0 * dtp * dtp - dd * dtp * dtp * dtp / 6.0);
      v = vn;
      t = cut[s];
    }
    if (v <= w->p->stop_speed) {
      v = 0.0;
      R->stopped1 = 1;
    }
    R->x1 = x;
    R->v1 = v;
  }
}

static double braking_force(const ws_t *w, const vrun_t *R, double t) {
  const bd_vbi_vehicle *in = R->in;
  if (isnan(R->t_brake1)) return 0.0;
  double s = in->brake_rise_time > 0.0 ? fmin(1.0, (t - R->t_brake1) / in->brake_rise_time) : 1.0;
  (void)w;
  return fmax(s, 0.0) * in->brake_ratio * R->mass * BD_VEHICLE_GRAVITY;
}

static int on_bridge(const ws_t *w, double x) { return w->m && x >= 0.0 && x <= w->L; }

/* Contact positions at the trial time and the modal values there. */
static void contacts_trial(ws_t *w) {
  for (size_t c = 0; c < w->ncont; c++) {
    contact_t *C = &w->con[c];
    const vrun_t *R = &w->veh[C->veh];
    double dir = R->in->direction < 0 ? -1.0 : 1.0;
    C->x1 = R->x1 - dir * R->in->vehicle.axle[C->axle].x;
    double *ph = w->phi + c * w->nm, *dph = w->dphi + c * w->nm;
    if (w->nm && on_bridge(w, C->x1)) {
      bd_modes_eval(w->m, C->x1, ph, dph, NULL);
    } else {
      for (size_t i = 0; i < w->nm; i++) ph[i] = dph[i] = 0.0;
    }
  }
}

static int any_contact_on_bridge(const ws_t *w) {
  for (size_t c = 0; c < w->ncont; c++)
    if (on_bridge(w, w->con[c].x1)) return 1;
  return 0;
}

/* ------------------------------------------------------------------ */
/* assembly                                                            */

typedef struct {
  double a0, a1, a2, a3;
} nm_coef;

static nm_coef newmark(double h) {
  nm_coef c = {4.0 / (h * h), 2.0 / h, 4.0 / h, 1.0};
  return c;
}

/* Contact vector B (bridge part -phi when the bridge is active, axle +1)
 * dotted with x. */
static double B_dot(const ws_t *w, size_t c, const double *x) {
  const contact_t *C = &w->con[c];
  double s = x[C->dof];
  if (w->active) {
    const double *ph = w->phi + c * w->nm;
    for (size_t i = 0; i < w->nm; i++) s -= ph[i] * x[i];
  }
  return s;
}

static double D_dot(const ws_t *w, size_t c, double vc, const double *x) {
  double s = 0.0;
  if (w->active) {
    const double *dph = w->dphi + c * w->nm;
    for (size_t i = 0; i < w->nm; i++) s -= vc * dph[i] * x[i];
  }
  return s;
}

static double contact_speed(const ws_t *w, const contact_t *C) {
  const vrun_t *R = &w->veh[C->veh];
  double dir = R->in->direction < 0 ? -1.0 : 1.0;
  return dir * R->v1;
}

static double road_r(const ws_t *w, double x) { return bd_road_elevation(w->road, x); }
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

static void assemble_matrix(ws_t *w, double h) {
  nm_coef k = newmark(h);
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
    }
  }
}

static double fr_delta(const friction_t *F, const double *x) {
  double d = x[F->dof_a] - x[F->dof_z];
  if (F->dof_t != NONE) d -= F->coef_t * x[F->dof_t];
  return d;
}

static void rhs_add(ws_t *w, size_t g, double val) { w->bd[loc(w, g)] += val; }

static void assemble_rhs(ws_t *w, double t1, double h) {
  nm_coef k = newmark(h);
  memset(w->bd, 0, w->nloc * sizeof(double));
  double *y = w->tmp; /* a1 u0 + v0 */
  for (size_t i = 0; i < w->n; i++) y[i] = k.a1 * w->u[i] + w->v[i];
  if (w->active)
    for (size_t i = 0; i < w->nm; i++)
      rhs_add(w, i, k.a0 * w->u[i] + k.a2 * w->v[i] + k.a3 * w->a[i] +
                        2.0 * w->zeta[i] * w->omega[i] * y[i]);
  for (size_t i = 0; i < w->nv; i++) {
    size_t gi = w->nm + i;
    double s = w->Mv[i] * (k.a0 * w->u[gi] + k.a2 * w->v[gi] + k.a3 * w->a[gi]);
    for (size_t j = 0; j < w->nv; j++) s += w->Cv[i * w->nv + j] * y[w->nm + j];
    rhs_add(w, gi, s);
  }
  for (size_t c = 0; c < w->ncont; c++) {
    const contact_t *C = &w->con[c];
    const double *ph = w->phi + c * w->nm;
    double x = C->x1, vc = contact_speed(w, C);
    if (C->contact && w->active) /* static axle load on the bridge */
      for (size_t i = 0; i < w->nm; i++) rhs_add(w, i, ph[i] * C->P);
    if (C->dof == NONE) continue;
    if (!C->contact) {
      rhs_add(w, C->dof, C->P); /* the weight no longer carried by the tyre */
      continue;
    }
    if (C->rigid) continue;
    double r = road_r(w, x), rdot = vc * road_s(w, x);
    double val = C->ct * B_dot(w, c, y) - (C->kt * r + C->ct * rdot);
    rhs_add(w, C->dof, val);
    if (w->active)
      for (size_t i = 0; i < w->nm; i++) rhs_add(w, i, -ph[i] * val);
  }
  for (size_t f = 0; f < w->nfric; f++) {
    const friction_t *F = &w->fr[f];
    if (F->state == 0) continue;
    double s = (double)F->state * F->Flim; /* force on DOFs: -h s Flim */
    rhs_add(w, F->dof_a, -s);
    rhs_add(w, F->dof_z, s);
    if (F->dof_t != NONE) rhs_add(w, F->dof_t, s * F->coef_t);
  }
  for (size_t v = 0; v < w->nveh; v++) {
    const vrun_t *R = &w->veh[v];
    double Fb = braking_force(w, R, t1);
    if (Fb == 0.0) continue;
    for (size_t b = 0; b < R->in->vehicle.n_bodies; b++)
      if (R->pitch_dof[b] != NONE) rhs_add(w, R->pitch_dof[b], Fb * R->brake_moment[b]);
  }
  size_t base = w->n - (w->active ? 0 : w->nm);
  for (size_t r = 0; r < w->ncon; r++) {
    size_t id = w->con_index[r];
    double g = 0.0;
    if (w->con_kind[r] == CON_TYRE) g = -road_r(w, w->con[id].x1);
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
  int reuse = w->factor_valid && w->factor_h == h && !any_contact_on_bridge(w);
  if (!reuse) {
    assemble_matrix(w, h);
    gsl_matrix_view A = gsl_matrix_view_array(w->Ad, w->nloc, w->nloc);
    w->perm->size = w->nloc;
    int sgn;
    if (gsl_linalg_LU_decomp(&A.matrix, w->perm, &sgn))
      return bd_error_set(err, BD_ERR_NUMERIC, "bd_vbi_run",
                          "LU decomposition failed at t = %g s, h = %g s", t1, h);
    w->factor_h = h;
    /* the factorisation only stays valid while the matrix cannot change:
     * no contact on the bridge (phi = 0) and no state switch */
    w->factor_valid = !any_contact_on_bridge(w);
  }
  assemble_rhs(w, t1, h);
  gsl_matrix_view A = gsl_matrix_view_array(w->Ad, w->nloc, w->nloc);
  gsl_vector_view b = gsl_vector_view_array(w->bd, w->nloc);
  gsl_vector_view x = gsl_vector_view_array(w->tmp2, w->nloc);
  if (gsl_linalg_LU_solve(&A.matrix, w->perm, &b.vector, &x.vector))
    return bd_error_set(err, BD_ERR_NUMERIC, "bd_vbi_run",
                        "singular VBI system at t = %g s, h = %g s (a free body or a "
                        "constraint that cannot hold)",
                        t1, h);
  size_t off = w->active ? 0 : w->nm, nfree = w->n - off;
  for (size_t i = 0; i < off; i++) w->u1[i] = 0.0;
  for (size_t i = 0; i < nfree; i++) w->u1[off + i] = w->tmp2[i];
  for (size_t r = 0; r < w->ncon; r++) w->lam[r] = w->tmp2[nfree + r];
  nm_coef k = newmark(h);
  for (size_t i = 0; i < w->n; i++) {
    double du = w->u1[i] - w->u[i];
    w->v1[i] = k.a1 * du - w->v[i];
    w->a1[i] = k.a0 * du - k.a2 * w->v[i] - k.a3 * w->a[i];
    if (!isfinite(w->u1[i])) {
      return bd_error_set(err, BD_ERR_NUMERIC, "bd_vbi_run",
                          "non-finite state at t = %g s, h = %g s", t1, h);
    }
  }
  return BD_OK;
}

/* Trial forces and event functions. */
static void trial_forces(ws_t *w) {
  for (size_t c = 0; c < w->ncont; c++) {
    contact_t *C = &w->con[c];
    if (C->dof == NONE) {
      C->F1 = C->P;
      C->g1 = 1.0;
      continue;
    }
    double x = C->x1, vc = contact_speed(w, C);
    double D = B_dot(w, c, w->u1) + road_r(w, x);
    C->D1 = D;
    if (!C->contact) {
      C->F1 = 0.0;
      C->g1 = -(C->Ds + D); /* stays airborne while the tyre is not compressed */
      continue;
    }
    if (C->rigid) {
      C->F1 = C->P; /* + multiplier, below */
    } else {
      double Dd = B_dot(w, c, w->v1) + D_dot(w, c, vc, w->u1) + vc * road_s(w, x);
      C->F1 = C->P + C->kt * D + C->ct * Dd;
    }
  }
  for (size_t r = 0; r < w->ncon; r++) {
    size_t id = w->con_index[r];
    if (w->con_kind[r] == CON_TYRE) w->con[id].F1 += w->lam[r];
    else if (w->con_kind[r] == CON_STICK) w->fr[id].force1 = w->lam[r];
  }
  for (size_t c = 0; c < w->ncont; c++)
    if (w->con[c].dof != NONE && w->con[c].contact) w->con[c].g1 = w->con[c].F1;
  for (size_t f = 0; f < w->nfric; f++) {
    friction_t *F = &w->fr[f];
    if (F->state == 0) {
      F->g1 = F->Flim - fabs(F->force1);
    } else {
      /* sliding velocity at the trial end from the quadratic through the
       * last three states (variable-step BDF2 derivative): massless axles
       * have no velocity state (their Newmark velocities jump at each kink),
       * and the step-average velocity would place the reversal late */
      double d1 = fr_delta(F, w->u1), d0 = fr_delta(F, w->u), h1 = w->h_trial;
      double vel = (d1 - d0) / h1;
      if (!isnan(F->t_prev)) {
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

/* The constraint vector of a rigid tyre at its accepted position and the
 * rate of its ground, or of a friction slider. */
static void lock_rates_contact(ws_t *w, size_t c) {
  contact_t *C = &w->con[c];
  double *g = w->tmp, *ph = w->scratch, *dp = w->scratch + w->nm, rate = 0.0;
  for (size_t i = 0; i < w->n; i++) g[i] = 0.0;
  g[C->dof] = 1.0;
  if (w->active && on_bridge(w, C->x)) {
    bd_modes_eval(w->m, C->x, ph, dp, NULL);
    double vc = contact_speed(w, C);
    for (size_t i = 0; i < w->nm; i++) {
      g[i] = -ph[i];
      rate += vc * dp[i] * w->u[i]; /* convective ground rate */
    }
  }
  rate -= contact_speed(w, C) * road_s(w, C->x);
  project_rates(w, g, rate);
}

static void lock_rates_friction(ws_t *w, const friction_t *F) {
  double *g = w->tmp;
  for (size_t i = 0; i < w->n; i++) g[i] = 0.0;
  g[F->dof_a] = 1.0;
  g[F->dof_z] = -1.0;
  if (F->dof_t != NONE) g[F->dof_t] = -F->coef_t;
  project_rates(w, g, 0.0);
}

/* Switch the state of event e (contacts first, then frictions) at the
 * accepted state. */
static void switch_event(ws_t *w, size_t e, double t, bd_vbi_result *out) {
  if (e < w->ncont) {
    contact_t *C = &w->con[e];
    if (C->contact) {
      C->contact = 0;
      C->F = 0.0;
      if (out->n_contact_loss < BD_VBI_MAX_EVENTS) {
        bd_vbi_event *ev = &out->contact_loss[out->n_contact_loss];
        ev->t = t;
        ev->x = C->x;
        ev->vehicle = C->veh;
        ev->axle = C->axle;
      }
      out->n_contact_loss++;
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

static size_t n_events(const ws_t *w) { return w->ncont + w->nfric; }

static void event_g(const ws_t *w, size_t e, double *g0, double *g1, int *locked) {
  if (e < w->ncont) {
    *g0 = w->con[e].g0;
    *g1 = w->con[e].g1;
    *locked = w->con[e].locked || w->con[e].dof == NONE;
  } else {
    const friction_t *F = &w->fr[e - w->ncont];
    *g0 = F->g0;
    *g1 = F->g1;
    *locked = F->locked;
  }
}

static void accept(ws_t *w) {
  double *t;
  t = w->u; w->u = w->u1; w->u1 = t;
  t = w->v; w->v = w->v1; w->v1 = t;
  t = w->a; w->a = w->a1; w->a1 = t;
  for (size_t k = 0; k < w->nveh; k++) {
    vrun_t *R = &w->veh[k];
    R->x = R->x1;
    R->v = R->v1;
    R->t_brake = R->t_brake1;
    R->stopped = R->stopped1;
  }
  for (size_t c = 0; c < w->ncont; c++) {
    contact_t *C = &w->con[c];
    C->x = C->x1;
    C->F = C->F1;
    C->D = C->D1;
    C->g0 = C->g1;
  }
  for (size_t f = 0; f < w->nfric; f++) {
    friction_t *F = &w->fr[f];
    F->force = F->force1;
    F->g0 = F->g1;
    F->t_prev = w->t_trial0;
    F->d_prev = fr_delta(F, w->u1); /* u1 now holds the old state */
  }
}

static bd_status trial(ws_t *w, double t, double h, bd_error *err) {
  w->h_trial = h;
  w->t_trial0 = t;
  kinematics_trial(w, t, h);
  contacts_trial(w);
  bd_status st = solve(w, t + h, h, err);
  if (st) return st;
  trial_forces(w);
  return BD_OK;
}

typedef struct sink sink_t;
static void after_accept(ws_t *w, sink_t *s, double t);

/* Advance by h_full with event location; every sub-step is passed to the
 * sink (responses, history).  *t is advanced. */
static bd_status step(ws_t *w, double *t, double h_full, bd_vbi_result *out, sink_t *sink,
                      bd_error *err) {
  double remaining = h_full, tol = w->p->event_tolerance * h_full;
  while (remaining > tol) {
    double h = remaining;
    size_t target = NONE;
    for (size_t e = 0; e < n_events(w); e++) {
      if (e < w->ncont) w->con[e].locked = 0;
      else w->fr[e - w->ncont].locked = 0;
    }
    size_t it = 0;
    for (;;) {
      bd_status st = trial(w, *t, h, err);
      if (st) return st;
      double th_min = 2.0;
      size_t e_min = NONE;
      for (size_t e = 0; e < n_events(w); e++) {
        double g0, g1;
        int locked;
        event_g(w, e, &g0, &g1, &locked);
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
        switch_event(w, e_min, *t, out);
        continue;
      }
      h *= th_min;
      target = e_min;
      w->factor_valid = 0;
    }
    accept(w);
    *t += h;
    remaining -= h;
    out->steps++;
    after_accept(w, sink, *t);
    if (target != NONE) {
      out->event_cuts++;
      switch_event(w, target, *t, out);
    }
    if (h != h_full) w->factor_valid = 0; /* next sub-step has another h */
  }
  return BD_OK;
}

/* ------------------------------------------------------------------ */
/* initial state: static equilibrium on the road, with the prescribed
 * initial bounce of the first bodies                                   */

static bd_status initial_state(ws_t *w, bd_vbi_result *out, bd_error *err) {
  /* a static solve: Newmark matrix with M = C = 0, i.e. K only; achieved by
   * assembling with h -> infinity is not possible (a0 = 0 exactly), so do
   * it by hand: K + constraints + bounce constraints */
  w->active = 0;
  kinematics_trial(w, 0.0, 0.0);
  contacts_trial(w);
  for (size_t f = 0; f < w->nfric; f++) w->fr[f].state = 1; /* free (slider ignored) */
  size_t nfree = w->nv;
  /* constraint list as assemble_matrix would build, plus bounce rows */
  double save_lim[BD_VBI_MAX_CONTACTS];
  for (size_t f = 0; f < w->nfric; f++) {
    save_lim[f] = w->fr[f].Flim;
    w->fr[f].Flim = 0.0; /* no friction force in the static solve */
  }
  assemble_matrix(w, HUGE_VAL); /* a0 = a1 = 0 for h = inf */
  size_t nb = 0, bounce_dof[BD_VBI_MAX_VEHICLES];
  double bounce_val[BD_VBI_MAX_VEHICLES];
  for (size_t k = 0; k < w->nveh; k++) {
    const bd_vbi_vehicle *in = w->veh[k].in;
    if (in->initial_bounce == 0.0 || in->vehicle.n_bodies == 0) continue;
    double wv = bd_vehicle_bounce_omega(&in->vehicle, 0);
    bounce_dof[nb] = w->veh[k].dof0 + bd_vbi_dof_body(&in->vehicle, 0);
    bounce_val[nb++] = in->initial_bounce * BD_VEHICLE_GRAVITY / (wv * wv); /* down + */
  }
  if (nb > 0) { /* grow the system by nb rows/cols */
    size_t n0 = w->nloc, n1 = n0 + nb;
    for (size_t i = n0; i-- > 0;)
      for (size_t j = n0; j-- > 0;) w->Ad[i * n1 + j] = w->Ad[i * n0 + j];
    for (size_t i = 0; i < n1; i++)
      for (size_t j = 0; j < n1; j++)
        if (i >= n0 || j >= n0) w->Ad[i * n1 + j] = 0.0;
    for (size_t r = 0; r < nb; r++) {
      size_t l = bounce_dof[r] - w->nm;
      w->Ad[(n0 + r) * n1 + l] = 1.0;
      w->Ad[l * n1 + n0 + r] = 1.0;
    }
    w->nloc = n1;
  }
  /* right-hand side: road offsets under the tyres */
  memset(w->bd, 0, w->nloc * sizeof(double));
  for (size_t c = 0; c < w->ncont; c++) {
    const contact_t *C = &w->con[c];
    if (C->dof == NONE || C->rigid) continue;
    w->bd[C->dof - w->nm] -= C->kt * road_r(w, C->x1);
  }
  for (size_t r = 0; r < w->ncon; r++)
    if (w->con_kind[r] == CON_TYRE) w->bd[nfree + r] = -road_r(w, w->con[w->con_index[r]].x1);
  for (size_t r = 0; r < nb; r++) w->bd[nfree + w->ncon + r] = bounce_val[r];
  if (w->nloc == 0) { /* constant forces only: nothing to solve */
    w->factor_valid = 0;
    for (size_t c = 0; c < w->ncont; c++) {
      w->con[c].x = w->con[c].x1;
      w->con[c].F = w->con[c].P;
    }
    return BD_OK;
  }
  gsl_matrix_view A = gsl_matrix_view_array(w->Ad, w->nloc, w->nloc);
  gsl_vector_view b = gsl_vector_view_array(w->bd, w->nloc);
  gsl_vector_view x = gsl_vector_view_array(w->tmp2, w->nloc);
  w->perm->size = w->nloc;
  int sgn;
  if (gsl_linalg_LU_decomp(&A.matrix, w->perm, &sgn) ||
      gsl_linalg_LU_solve(&A.matrix, w->perm, &b.vector, &x.vector))
    return bd_error_set(err, BD_ERR_NUMERIC, "bd_vbi_run",
                        "singular static system of the vehicle(s) at t = 0 s (a body "
                        "without support?)");
  for (size_t i = 0; i < w->n; i++) w->u[i] = w->v[i] = w->a[i] = 0.0;
  for (size_t i = 0; i < nfree; i++) w->u[w->nm + i] = w->tmp2[i];
  for (size_t r = 0; r < nb; r++) { /* released: m a = -reaction */
    size_t d = bounce_dof[r];
    double m = w->Mv[d - w->nm];
    if (m > 0.0) w->a[d] = -w->tmp2[nfree + w->ncon + r] / m;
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
  /* accepted contact forces */
  for (size_t c = 0; c < w->ncont; c++) {
    contact_t *C = &w->con[c];
    C->x = C->x1;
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
  /* an initial bounce beyond |A_v| = 1 can leave a tyre in tension at t = 0:
   * that wheel starts airborne (a contact loss at t = 0) */
  for (size_t c = 0; c < w->ncont; c++)
    if (w->con[c].dof != NONE && w->con[c].F < 0.0) switch_event(w, c, 0.0, out);
  w->factor_valid = 0;
  return BD_OK;
}

/* ------------------------------------------------------------------ */
/* the run                                                             */

struct sink {
  bd_response *resp;
  bd_vbi_history_fn hist;
  void *ctx;
  bd_vbi_result *out;
  int recording;
};

static void after_accept(ws_t *w, sink_t *s, double t) {
  for (size_t c = 0; c < w->ncont; c++) {
    const contact_t *C = &w->con[c];
    w->x_hist[c] = C->x;
    w->f_hist[c] = C->F;
    double wc = 0.0;
    if (w->nm && on_bridge(w, C->x)) {
      const double *ph = w->phi + c * w->nm;
      for (size_t i = 0; i < w->nm; i++) wc += ph[i] * w->u[i];
    }
    w->g_hist[c] = wc - road_r(w, C->x);
    if ((!w->m || on_bridge(w, C->x)) && C->F > s->out->max_force[c]) s->out->max_force[c] = C->F;
  }
  for (size_t k = 0; k < w->nveh; k++) {
    w->speed_hist[k] = w->veh[k].v;
    if (w->veh[k].v < s->out->min_speed) s->out->min_speed = w->veh[k].v;
  }
  if (s->recording && s->resp)
    bd_response_record(s->resp, t, w->u, w->ncont, w->x_hist, w->f_hist);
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

/* 1 when every axle of vehicle k is past the bridge (or it stopped). */
static int vehicle_done(const ws_t *w, size_t k) {
  const vrun_t *R = &w->veh[k];
  if (R->stopped) return 1;
  double S = bd_vehicle_length(&R->in->vehicle);
  if (R->in->direction < 0) return R->x + S < 0.0;
  return R->x - S > w->L;
}

/* Distance of the leading axle to the bridge entry [m] (>= 0 before it). */
static double distance_to_entry(const ws_t *w) {
  double d = HUGE_VAL;
  for (size_t k = 0; k < w->nveh; k++) {
    const vrun_t *R = &w->veh[k];
    d = fmin(d, R->in->direction < 0 ? R->x - w->L : -R->x);
  }
  return d;
}

static bd_status check_input(const bd_modes *m, const bd_response *resp,
                             const bd_vbi_vehicle *veh, size_t n, const bd_vbi_params *p,
                             bd_error *err) {
  if (!veh || n == 0 || n > BD_VBI_MAX_VEHICLES)
    return bd_error_set(err, BD_ERR_INPUT, "vbi.vehicles",
                        "must hold 1..%d vehicles, got %zu", BD_VBI_MAX_VEHICLES, n);
  if ((m == NULL) != (resp == NULL))
    return bd_error_set(err, BD_ERR_INPUT, "bd_vbi_run",
                        "modes and response must both be given or both be NULL");
  if (!p || !(p->dt >= 0.0) || !(p->free_vibration_time >= 0.0) || !(p->stop_speed >= 0.0))
    return bd_error_set(err, BD_ERR_INPUT, "vbi.params",
                        "dt, free_vibration_time and stop_speed must be >= 0");
  char where[64];
  for (size_t k = 0; k < n; k++) {
    snprintf(where, sizeof where, "vbi.vehicles[%zu]", k);
    bd_status st = bd_vehicle_check(&veh[k].vehicle, where, err);
    if (st) return st;
    if (!(isfinite(veh[k].speed) && veh[k].speed > 0.0))
      return bd_error_set(err, BD_ERR_INPUT, where, "speed: must be > 0 m/s, got %g m/s",
                          veh[k].speed);
    if (veh[k].direction != 1 && veh[k].direction != -1)
      return bd_error_set(err, BD_ERR_INPUT, where, "direction: must be +1 or -1, got %d",
                          veh[k].direction);
    if (veh[k].direction != veh[0].direction)
      return bd_error_set(err, BD_ERR_INPUT, where,
                          "direction: all vehicles of one crossing must travel the same "
                          "way (the static reference of the DAF), got %d and %d",
                          veh[0].direction, veh[k].direction);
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

static bd_status setup(ws_t *w, const bd_modes *m, const bd_road *road,
                       const bd_vbi_vehicle *veh, size_t n, const bd_vbi_params *p,
                       bd_error *err) {
  memset(w, 0, sizeof *w);
  w->m = m;
  w->road = road;
  w->p = p;
  w->nm = m ? bd_modes_count(m) : 0;
  w->L = m ? bd_modes_length(m) : 0.0;
  w->nveh = n;
  for (size_t k = 0; k < n; k++) {
    w->nv += bd_vehicle_dofs(&veh[k].vehicle);
    w->ncont += veh[k].vehicle.n_axles;
  }
  w->n = w->nm + w->nv;
  size_t nmax = w->n + w->ncont * 2 + n * BD_VEHICLE_MAX_JOINTS + n + 1;
  if (ws_alloc(w, nmax))
    return bd_error_set(err, BD_ERR_NOMEM, "bd_vbi_run", "out of memory (%zu DOFs)", w->n);
  for (size_t i = 0; i < w->nm; i++) {
    w->omega[i] = bd_modes_omega(m, i);
    w->zeta[i] = bd_modes_damping(m, i);
  }
  size_t dof = w->nm, c0 = 0;
  char where[64];
  for (size_t k = 0; k < n; k++) {
    bd_status st = setup_vehicle(w, k, &veh[k], dof, c0, err);
    if (st) return st;
    vrun_t *R = &w->veh[k];
    int dir = veh[k].direction;
    double x0 = veh[k].start_x;
    if (isnan(x0)) x0 = road ? -p->approach_length : 0.0;
    if (dir < 0 && isnan(veh[k].start_x)) x0 = w->L + (road ? p->approach_length : 0.0);
    snprintf(where, sizeof where, "vbi.vehicles[%zu].start_x", k);
    if (w->m && (dir > 0 ? x0 > 0.0 : x0 < w->L))
      return bd_error_set(err, BD_ERR_INPUT, where,
                          "must leave every axle off the bridge at t = 0 (front axle <= 0 m "
                          "travelling +x, >= %g m travelling -x), got %g m",
                          w->L, x0);
    R->x = x0;
    R->v = veh[k].speed;
    dof += bd_vehicle_dofs(&veh[k].vehicle);
    c0 += veh[k].vehicle.n_axles;
  }
  return BD_OK;
}

static bd_status run_once(const bd_modes *m, bd_response *resp, const bd_road *road,
                          const bd_vbi_vehicle *veh, size_t n, const bd_vbi_params *p,
                          bd_vbi_history_fn hist, void *ctx, bd_vbi_result *out,
                          bd_error *err) {
  memset(out, 0, sizeof *out);
  out->min_speed = HUGE_VAL;
  ws_t w;
  bd_status st = setup(&w, m, road, veh, n, p, err);
  if (!st) st = initial_state(&w, out, err);
  if (st) {
    ws_free(&w);
    return st;
  }
  double dt = time_step(m, veh, n, p, road != NULL);
  double dt_app = p->dt > 0.0 ? p->dt : fmax(dt, vehicle_rule(veh, n, p, road != NULL));
  if (!isfinite(dt_app)) dt_app = dt;
  out->dt = dt;
  out->n_contacts = w.ncont;
  for (size_t c = 0; c < w.ncont; c++) {
    out->static_force[c] = w.con[c].P;
    out->max_force[c] = -HUGE_VAL;
  }
  sink_t sink = {resp, hist, ctx, out, 0};
  if (resp) bd_response_reset(resp);
  double t = 0.0, t_done = NAN;
  after_accept(&w, &sink, t);
  /* generous cap: the slowest possible crossing at the lowest speed */
  size_t max_steps = 50000000;
  while (st == BD_OK) {
    int all_done = 1;
    for (size_t k = 0; k < n; k++) all_done &= vehicle_done(&w, k);
    if (all_done && isnan(t_done)) t_done = t;
    if (!isnan(t_done) && t >= t_done + p->free_vibration_time - 1e-12 * (1.0 + t)) break;
    double h = dt;
    if (m && !w.active) {
      double d = distance_to_entry(&w), vmax = 0.0;
      for (size_t k = 0; k < n; k++) vmax = fmax(vmax, w.veh[k].v);
      if (d <= 1e-9 * (1.0 + w.L) || vmax <= 0.0) {
        w.active = 1; /* the leading axle is at the entry: bridge DOFs join */
        w.factor_valid = 0;
        sink.recording = 1;
        continue;
      }
      h = fmin(dt_app, d / vmax);
      if (h < 1e-3 * dt) h = d / vmax; /* land on the entry, not a sliver after */
    } else if (!m) {
      h = dt_app;
    }
    st = step(&w, &t, h, out, &sink, err);
    if (st) break;
    if (out->steps > max_steps) {
      st = bd_error_set(err, BD_ERR_NUMERIC, "bd_vbi_run",
                        "more than %zu steps (t = %g s, dt = %g s): the vehicle never "
                        "leaves the bridge?",
                        max_steps, t, dt);
    }
  }
  out->t_end = t;
  for (size_t k = 0; k < n; k++) out->stopped |= w.veh[k].stopped;
  for (size_t c = 0; c < w.ncont; c++) {
    if (out->max_force[c] == -HUGE_VAL) out->max_force[c] = 0.0;
    out->force_ratio[c] = out->static_force[c] > 0.0 ? out->max_force[c] / out->static_force[c]
                                                    : 0.0;
  }
  if (st == BD_OK && resp && !w.active) {
    /* every vehicle stopped (or the run ended) before the bridge: nothing
     * was recorded, the DAF is reported as 0 */
    memset(&out->daf, 0, sizeof out->daf);
  } else if (st == BD_OK && resp) {
    /* static reference: the platoon as it started (offsets behind the
     * leading front axle; a -x crossing mirrors the offsets) */
    double force[BD_VBI_MAX_CONTACTS], offset[BD_VBI_MAX_CONTACTS];
    int dir = veh[0].direction;
    double lead = dir > 0 ? -HUGE_VAL : HUGE_VAL;
    double xs0[BD_VBI_MAX_CONTACTS], smax = 0.0;
    for (size_t c = 0; c < w.ncont; c++) {
      const contact_t *C = &w.con[c];
      const bd_vbi_vehicle *in = &veh[C->veh];
      double x0 = in->start_x;
      if (isnan(x0)) x0 = 0.0; /* all defaults coincide: same start */
      xs0[c] = x0 - dir * in->vehicle.axle[C->axle].x; /* axle position at t = 0 */
      lead = dir > 0 ? fmax(lead, xs0[c]) : fmin(lead, xs0[c]);
    }
    for (size_t c = 0; c < w.ncont; c++) {
      force[c] = w.con[c].P;
      offset[c] = dir > 0 ? lead - xs0[c] : xs0[c] - lead;
      smax = fmax(smax, offset[c]);
    }
    if (dir < 0)
      for (size_t c = 0; c < w.ncont; c++) offset[c] = smax - offset[c];
    st = bd_response_daf(resp, force, offset, w.ncont, &out->daf, err);
  }
  ws_free(&w);
  return st;
}

bd_status bd_vbi_run(const bd_modes *m, bd_response *resp, const bd_road *road,
                     const bd_vbi_vehicle *veh, size_t n_veh, const bd_vbi_params *p,
                     bd_vbi_history_fn hist, void *hist_ctx, bd_vbi_result *out,
                     bd_error *err) {
  bd_vbi_params def = bd_vbi_params_default();
  if (!p) p = &def;
  bd_status st = check_input(m, resp, veh, n_veh, p, err);
  if (st) return st;
  if (!p->convergence_check || !resp)
    return run_once(m, resp, road, veh, n_veh, p, hist, hist_ctx, out, err);
  /* the dt/2 run first, so that resp ends up holding the main run */
  bd_vbi_params half = *p;
  half.convergence_check = 0;
  half.dt = 0.5 * time_step(m, veh, n_veh, p, road != NULL);
  bd_vbi_result r2;
  st = run_once(m, resp, road, veh, n_veh, &half, NULL, NULL, &r2, err);
  if (st) return st;
  st = run_once(m, resp, road, veh, n_veh, p, hist, hist_ctx, out, err);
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
  return BD_OK;
}
