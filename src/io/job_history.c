/* job_history.c - the time history of one crossing as CSV (job.h,
 * bd_job_write_history_csv; the file of `simulate --csv`).
 *
 * The crossing is the core's (simulate.h bd_simulate_forces_history for
 * constant forces, history.h bd_history_run with interaction: the recipe
 * the design's history uses too); the columns are at the sections of
 * bd_history_sections, found on the crossing's response grid at its first
 * step, when the header is written.  A deck with width (simulate.h
 * bd_simulate_deck_history, bd_simulate_deck_vbi_history): the deflection
 * and the moment at their governing points and the support reactions. */
#include <stdio.h>
#include <string.h>

#include "bridgedyn/history.h"
#include "bridgedyn/job.h"
#include "job_internal.h"

typedef struct {
  FILE *f;
  const bd_model *md;
  size_t n_out;
  size_t sec[BD_HISTORY_MAX_SECTIONS];
  int header_done;
} csv_ctx;

/* The grid sections nearest the history's sections. */
static void find_sections(csv_ctx *c, const bd_response *r) {
  double x[BD_HISTORY_MAX_SECTIONS];
  c->n_out = bd_history_sections(c->md, x);
  for (size_t k = 0; k < c->n_out; k++) c->sec[k] = bd_response_find(r, x[k]);
}

static void section_columns(const csv_ctx *c, const bd_response *r) {
  for (size_t k = 0; k < c->n_out; k++) {
    double x = bd_response_section_x(r, c->sec[k]);
    fprintf(c->f, ",w_at_%.3fm_m,M_at_%.3fm_Nm", x, x);
  }
}

static void section_values(const csv_ctx *c, const bd_response *r) {
  for (size_t k = 0; k < c->n_out; k++)
    fprintf(c->f, ",%.9e,%.6e", bd_response_current_deflection(r, c->sec[k]),
            bd_response_current_moment(r, c->sec[k]));
}

/* ---- constant forces ---- */

static void forces_header(csv_ctx *c, const bd_response *r) {
  find_sections(c, r);
  fprintf(c->f, "# bridgedyn time history: deflection [m] positive down, moment [N m] sagging "
                "positive, axle forces [N]\n");
  fprintf(c->f, "t_s,x_front_m");
  section_columns(c, r);
  for (size_t j = 0; j < c->md->vehicle.n_axles; j++) fprintf(c->f, ",F_axle%zu_N", j + 1);
  fprintf(c->f, "\n");
  c->header_done = 1;
}

static void forces_row(void *ctx, double t, const double *q, size_t n_forces,
                       const double *x_force, const double *force, const bd_response *r) {
  csv_ctx *c = ctx;
  (void)q;
  if (!c->header_done) forces_header(c, r);
  fprintf(c->f, "%.6f,%.4f", t, n_forces ? x_force[0] : 0.0);
  section_values(c, r);
  for (size_t j = 0; j < n_forces; j++) fprintf(c->f, ",%.6e", force[j]);
  fprintf(c->f, "\n");
}

/* ---- interaction ---- */

/* The vehicle DOF columns, named with their unit (the CSV header says every
 * column's unit): per vehicle i, body b bounce [m] and pitch [rad] where it
 * has one, then axle j hop [m] - the order of the VBI state (vbi.h).  When
 * the state holds other DOFs than the model's vehicles give, numbered
 * columns "u<k>_m_or_rad" instead. */
static void vehicle_dof_columns(const csv_ctx *c, size_t n_dofs) {
  size_t n = 0;
  for (size_t i = 0; i < c->md->n_vehicles; i++) n += bd_vehicle_dofs(&c->md->vehicles[i].vehicle);
  if (n != n_dofs) {
    for (size_t k = 0; k < n_dofs; k++) fprintf(c->f, ",u%zu_m_or_rad", k + 1);
    return;
  }
  for (size_t i = 0; i < c->md->n_vehicles; i++) {
    const bd_vehicle *v = &c->md->vehicles[i].vehicle;
    for (size_t b = 0; b < v->n_bodies; b++) {
      fprintf(c->f, ",v%zu_body%zu_bounce_m", i + 1, b + 1);
      if (bd_vehicle_body_has_pitch(v, b)) fprintf(c->f, ",v%zu_body%zu_pitch_rad", i + 1, b + 1);
    }
    for (size_t j = 0; j < v->n_axles; j++) fprintf(c->f, ",v%zu_axle%zu_hop_m", i + 1, j + 1);
  }
}

static void vbi_header(csv_ctx *c, const bd_vbi_state *s) {
  find_sections(c, s->resp);
  fprintf(c->f, "# bridgedyn time history (vehicle-bridge interaction): deflection [m] positive "
                "down, moment [N m] sagging positive, tyre forces [N], vehicle DOFs [m or rad] "
                "positive down / nose down, per vehicle: bounce and pitch of each body, then the hop of each axle\n");
  fprintf(c->f, "t_s,x_front_m,recording");
  section_columns(c, s->resp);
  for (size_t j = 0; j < s->n_contacts; j++) fprintf(c->f, ",x_contact%zu_m,F_contact%zu_N", j + 1, j + 1);
  vehicle_dof_columns(c, s->n_vehicle_dofs);
  fprintf(c->f, "\n");
  c->header_done = 1;
}

static void vbi_row(void *ctx, const bd_vbi_state *s) {
  csv_ctx *c = ctx;
  if (!s->resp) return;
  if (!c->header_done) vbi_header(c, s);
  fprintf(c->f, "%.6f,%.4f,%d", s->t, s->n_contacts ? s->x_contact[0] : 0.0, s->recording);
  section_values(c, s->resp);
  for (size_t j = 0; j < s->n_contacts; j++) fprintf(c->f, ",%.4f,%.6e", s->x_contact[j], s->force[j]);
  for (size_t j = 0; j < s->n_vehicle_dofs; j++) fprintf(c->f, ",%.6e", s->u[j]);
  fprintf(c->f, "\n");
}

/* ---- decks with width (simulate.h, bd_simulate_deck_history and
 * bd_simulate_deck_vbi_history) ---- */

static void deck_header(csv_ctx *c, const bd_deck_history_row *row, int vbi) {
  int plate = c->md->bridge.type == BD_DECK_PLATE;
  fprintf(c->f,
          "# bridgedyn time history on the %s deck (%s): deflection [m] positive down at the "
          "deflection's governing point (x = %.4f m, y = %.4f m), %s at the moment's governing "
          "point (x = %.4f m, y = %.4f m), support reactions [N] positive upward (the total "
          "of each support line), %s\n",
          bd_deck_type_name(c->md->bridge.type),
          vbi ? "vehicle-bridge interaction, road profile 0, while the vehicle is on the deck"
              : "constant wheel forces",
          row->point_deflection.x, row->point_deflection.y,
          plate ? "moment per unit width Mx [N m/m] sagging positive"
                : "section moment [N m] sagging positive",
          row->point_moment.x, row->point_moment.y,
          vbi ? "tyre forces [N], vehicle DOFs [m or rad] positive down / nose down"
              : "axle forces [N]");
  fprintf(c->f, "t_s,x_front_m,w_gov_m,%s", plate ? "Mx_gov_Nm_per_m" : "M_gov_Nm");
  for (size_t k = 0; k < row->n_reactions; k++)
    fprintf(c->f, ",R_at_%.3fm_N", bd_deck_reactions_x(row->supports, k));
  c->header_done = 1;
}

static void deck_values(const csv_ctx *c, const bd_deck_history_row *row) {
  fprintf(c->f, "%.6f,%.4f,%.9e,%.6e", row->t, row->x_front, row->deflection, row->moment);
  for (size_t k = 0; k < row->n_reactions; k++) fprintf(c->f, ",%.6e", row->reaction[k]);
}

static void deck_row(void *ctx, const bd_deck_history_row *row) {
  csv_ctx *c = ctx;
  if (!c->header_done) {
    deck_header(c, row, 0);
    for (size_t j = 0; j < row->n_axles; j++) fprintf(c->f, ",F_axle%zu_N", j + 1);
    fprintf(c->f, "\n");
  }
  deck_values(c, row);
  for (size_t j = 0; j < row->n_axles; j++) fprintf(c->f, ",%.6e", row->axle_force[j]);
  fprintf(c->f, "\n");
}

static void deck_vbi_row(void *ctx, const bd_vbi_state *s, const bd_deck_history_row *row) {
  csv_ctx *c = ctx;
  if (!c->header_done) {
    deck_header(c, row, 1);
    for (size_t j = 0; j < s->n_contacts; j++)
      fprintf(c->f, ",x_contact%zu_m,F_contact%zu_N", j + 1, j + 1);
    vehicle_dof_columns(c, s->n_vehicle_dofs);
    fprintf(c->f, "\n");
  }
  deck_values(c, row);
  for (size_t j = 0; j < s->n_contacts; j++) fprintf(c->f, ",%.4f,%.6e", s->x_contact[j], s->force[j]);
  for (size_t j = 0; j < s->n_vehicle_dofs; j++) fprintf(c->f, ",%.6e", s->u[j]);
  fprintf(c->f, "\n");
}

bd_status bd_job_check_history(const bd_job *j, bd_error *err) {
  if (!j || !j->md)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_job_check_history", "the job is not open");
  return BD_OK; /* every bridge type writes one */
}

bd_status bd_job_write_history_csv(const bd_job *j, double v, FILE *f, bd_error *err) {
  const bd_job_simulate_result *r = bd_job_simulate(j);
  if (!r || !f)
    return bd_error_set(err, BD_ERR_INTERNAL, "bd_job_write_history_csv", "no simulate result yet");
  bd_status st = bd_job_check_history(j, err);
  if (st != BD_OK) return st;
  if (!(v > 0.0)) v = r->critical_speed;
  csv_ctx c;
  memset(&c, 0, sizeof c);
  c.f = f;
  c.md = j->md;
  if (r->kind == BD_JOB_SIM_FORCES) {
    bd_mf_result res;
    return bd_simulate_forces_history(j->md, r->modes, v, forces_row, &c, &res, err);
  }
  if (r->kind == BD_JOB_SIM_DECK)
    return bd_simulate_deck_history(j->md, r->deck->modes, v, deck_row, &c, err);
  if (r->kind == BD_JOB_SIM_DECK_VBI)
    return bd_simulate_deck_vbi_history(j->md, r->deck_vbi->modes, v, deck_vbi_row, &c, err);
  bd_vbi_result res;
  return bd_history_run(j->md, r->modes, v, j->md->analysis.output_section,
                        j->md->analysis.n_output_sections, vbi_row, &c, &res, err);
}
