/* sheet_sim.c - the simulation data the calculation sheet plots but the
 * design result does not keep: DAF statistics per speed and the midspan
 * deflection history at the critical speed.
 *
 * Method: bd_sim_run over the model's speeds and road profiles (the same
 * call as the design job, so the same numbers: deterministic for any thread
 * count, sim.h), then one bd_vbi_run on profile 0 at the critical speed with
 * a history callback.  The callback stores the total deflection at the
 * section and the contact positions into buffers allocated before the run
 * (no allocation in the time loop); when the buffer is full every second
 * point is dropped and the stride doubled, so any crossing fits.  The static
 * curve is sum_j P_j IL_w(x; x_j(t)) with the static axle loads P_j and the
 * exact deflection influence line (influence.h), evaluated after the run.
 * Ref: [GonzalezSchmidt2017] eq. (14)-(15) (static + dynamic split).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/influence.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/report.h"
#include "bridgedyn/response.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/vbi.h"

bd_report_simulation *bd_report_simulation_alloc(void) {
  return calloc(1, sizeof(bd_report_simulation));
}

void bd_report_simulation_free(bd_report_simulation *s) { free(s); }



typedef struct {
  bd_report_simulation *out;
  size_t section;
  size_t stride, skip;
  size_t n_contacts;
  double *xc; /* [BD_REPORT_HIST_MAX x BD_VBI_MAX_CONTACTS] contact positions [m] */
} hist_ctx;

static void halve(hist_ctx *c) {
  bd_report_simulation *o = c->out;
  size_t m = 0;
  for (size_t i = 0; i < o->n_hist; i += 2, m++) {
    o->t[m] = o->t[i];
    o->w_total[m] = o->w_total[i];
    memcpy(c->xc + m * BD_VBI_MAX_CONTACTS, c->xc + i * BD_VBI_MAX_CONTACTS,
           BD_VBI_MAX_CONTACTS * sizeof *c->xc);
  }
  o->n_hist = m;
  c->stride *= 2;
}

static void on_step(void *ctx, const bd_vbi_state *s) {
  hist_ctx *c = ctx;
  if (!s->recording || !s->resp) return;
  if (c->skip++ % c->stride != 0) return;
  bd_report_simulation *o = c->out;
  if (o->n_hist == BD_REPORT_HIST_MAX) halve(c);
  size_t i = o->n_hist++;
  o->t[i] = s->t;
  o->w_total[i] = bd_response_current_deflection(s->resp, c->section);
  c->n_contacts = s->n_contacts < BD_VBI_MAX_CONTACTS ? s->n_contacts : BD_VBI_MAX_CONTACTS;
  for (size_t j = 0; j < c->n_contacts; j++) c->xc[i * BD_VBI_MAX_CONTACTS + j] = s->x_contact[j];
}

static void sweep_stats(const bd_model *md, const bd_sim_speed *r, bd_report_simulation *o) {
  o->n_speeds = md->speeds.n;
  o->k = md->analysis.characteristic_k;
  o->confidence = md->analysis.confidence;
  o->n_profiles = r[0].n_profiles;
  o->ci_defined = r[0].daf_moment.ci_defined;
  for (size_t k = 0; k < md->speeds.n; k++) {
    o->speed[k] = r[k].speed;
    o->moment_mean[k] = r[k].daf_moment.mean;
    o->moment_sd[k] = r[k].daf_moment.sd;
    o->moment_char[k] = r[k].daf_moment.characteristic;
    o->moment_ci_low[k] = r[k].daf_moment.ci_low;
    o->moment_ci_high[k] = r[k].daf_moment.ci_high;
    o->deflection_mean[k] = r[k].daf_deflection.mean;
  }
}

/* The crossing at speed v, profile 0, recorded at x. */
static bd_status history(const bd_model *md, const bd_modes *m, double v, double x,
                         bd_report_simulation *o, bd_error *err) {
  hist_ctx c = {o, 0, 1, 0, 0, calloc(BD_REPORT_HIST_MAX * BD_VBI_MAX_CONTACTS, sizeof(double))};
  bd_status st = c.xc ? BD_OK : bd_error_set(err, BD_ERR_NOMEM, "bd_report_simulate", "out of memory");
  bd_road *road = NULL;
  bd_response *resp = NULL;
  bd_influence *il = NULL;
  bd_vbi_result res;
  memset(&res, 0, sizeof res);
  if (st == BD_OK) st = bd_sim_road(md, 0, &road, err); /* the history is of profile 0 */
  bd_response_params rp = bd_sim_response_params(md);
  if (st == BD_OK) st = bd_response_alloc(m, &rp, &x, 1, &resp, err);
  if (st == BD_OK) {
    c.section = bd_response_find(resp, x);
    o->x_section = bd_response_section_x(resp, c.section);
    bd_vbi_vehicle veh[BD_MAX_VEHICLES];
    size_t nv = bd_sim_vehicles(md, v, veh);
    bd_vbi_params vp = bd_sim_vbi_params(md);
    vp.convergence_check = 0;
    o->n_hist = 0;
    st = bd_vbi_run(m, resp, road, veh, nv, &vp, on_step, &c, &res, err);
  }
  if (st == BD_OK)
    st = bd_influence_alloc(&md->bridge, BD_RESP_DEFLECTION, &o->x_section, 1,
                            md->analysis.elements_per_span, &il, err);
  if (st == BD_OK) {
    o->history_speed = v;
    for (size_t i = 0; i < o->n_hist; i++) {
      double w = 0.0;
      for (size_t j = 0; j < c.n_contacts && j < res.n_contacts; j++)
        w += res.static_force[j] * bd_influence_eval(il, 0, c.xc[i * BD_VBI_MAX_CONTACTS + j]);
      o->w_static[i] = w;
    }
  }
  bd_influence_free(il);
  bd_response_free(resp);
  bd_road_free(road);
  free(c.xc);
  return st;
}

bd_status bd_report_simulate(const bd_model *md, const bd_design_result *res, int threads,
                             bd_report_simulation *out, bd_error *err) {
  if (!md || !out || md->speeds.n == 0)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_report_simulate", "no model or no speeds");
  memset(out, 0, sizeof *out);
  bd_modes_params mp = bd_sim_modes_params(md);
  bd_modes *m = NULL;
  bd_status st = bd_modes_solve(&md->bridge, &mp, &m, err);
  bd_sim_speed *r = st == BD_OK ? calloc(md->speeds.n, sizeof *r) : NULL;
  if (st == BD_OK && !r) st = bd_error_set(err, BD_ERR_NOMEM, "bd_report_simulate", "out of memory");
  bd_sim_summary sum;
  if (st == BD_OK) {
    bd_sim_options so = bd_sim_options_default();
    so.threads = threads;
    so.response = bd_sim_response_params(md);
    st = bd_sim_run(md, m, &so, r, &sum, err);
  }
  if (st == BD_OK) {
    sweep_stats(md, r, out);
    double v = (res && res->simulation.critical_speed > 0.0) ? res->simulation.critical_speed
                                                             : r[sum.i_critical].speed;
    double x = res ? res->frequency.x_midspan : 0.0;
    if (!(x > 0.0)) { /* midspan of the longest span */
      size_t ref = 0;
      for (size_t i = 1; i < md->bridge.n_spans; i++)
        if (md->bridge.span[i] > md->bridge.span[ref]) ref = i;
      x = bd_bridge_support_x(&md->bridge, ref) + 0.5 * md->bridge.span[ref];
    }
    st = history(md, m, v, x, out, err);
  }
  free(r);
  bd_modes_free(m);
  return st;
}
