/* sheet_deck.c - the calculation sheet of a deck with width (bridge.type
 * beam_torsion or plate; design.h, "a deck with width"): the deck model in
 * the input summary, the method of its modes in step 1, the modes table with
 * their kinds and the plot of the first mode shapes across the width, the
 * DAmF per speed with the governing point (x, y) in the simulation.  The
 * blocks of sheet_step1.c, sheet_input.c and sheet_sim.c call these for a
 * deck; the beam's sheet is unchanged.
 * Ref: [GuptaTraillNash1980] models B and C; DAmF / FDAmF [GonzalezSchmidt2017]
 * with (x, y) points. */
#define _POSIX_C_SOURCE 200809L
#include "report/sheet_internal.h"

#include "bridgedyn/deck_resp.h"
#include "bridgedyn/simulate.h"

/* "bending 2", "torsion 1", "plate 1,2". */
static const char *kind_label(const bd_design_deck *k, size_t i, char *buf, size_t size) {
  if (k->kind[i] == BD_MODE_PLATE)
    snprintf(buf, size, "plate %zu,%zu", k->order_m[i], k->order_n[i]);
  else
    snprintf(buf, size, "%s %zu", bd_mode_kind_name(k->kind[i]), k->order_m[i]);
  return buf;
}

const char *bd_sheet_mode_label(const sheet *s, size_t i, char *buf, size_t size) {
  if (s->r->deck.type == BD_DECK_BEAM || i >= s->r->frequency.n_modes) {
    snprintf(buf, size, "%zu", i + 1);
    return buf;
  }
  char kl[32];
  snprintf(buf, size, "%zu: %s", i + 1, kind_label(&s->r->deck, i, kl, sizeof kl));
  return buf;
}

/* How the characteristic DAmF was formed: the beam's rule, mean + k sd over
 * the road profiles at the speed of its largest value. */
static const char *char_rule(sheet *s, char *buf, size_t size) {
  const bd_design_simulation *m = &s->r->simulation;
  if (m->n_profiles > 1)
    snprintf(buf, size, "mean + %s σ of %zu road profiles, σ = %s at %s", sig(s, m->k, 3, "k"),
             m->n_profiles, sig(s, m->sd_char, 3, "sd"),
             qty(s, m->speed_char, BD_Q_SPEED, 1, "speed"));
  else
    snprintf(buf, size, "one road profile: the run's value (σ = 0)");
  return buf;
}

void bd_sheet_deck_key_results(sheet *s) {
  const bd_design_deck *k = &s->r->deck;
  const bd_design_deck_speed *g = &k->per_speed[k->i_governing];
  const bd_load_point *p = &g->point_moment;
  char b[TXT];
  snprintf(b, sizeof b, "moment at x = %s, y = %s", qty(s, p->x, BD_Q_LENGTH, 2, "x"),
           qty(s, p->y, BD_Q_LENGTH, 2, "y"));
  kv(s, "Simulated DAmF at the governing point", "DAF_mean",
     num(s, s->r->simulation.daf_mean, 4, "DAF mean"), b);
  kv(s, "Simulated characteristic DAmF", "DAF_k", num(s, s->r->simulation.daf_char, 4, "DAF char"),
     char_rule(s, b, sizeof b));
}

static const char *model_name(bd_deck_type t) {
  return t == BD_DECK_PLATE ? "orthotropic plate, simply supported ends, free edges (model C)"
                            : "beam with Saint-Venant torsion (model B)";
}

/* A deck property with 4 significant digits in the project's display units
 * (display_units.h, quantity q); in a US project the SI value in brackets
 * as display_units.h brackets a mass ("1.630×10⁵ kip ft [2.210×10⁸ N m]"):
 * a checker compares the rigidities with SI sources.  si_unit: the SI unit in which an SI project reads it
 * (the plate's N m, not kN m: the source's); NULL: q's SI display unit. */
static const char *prop(sheet *s, double v, bd_pdf_quantity q, const char *si_unit,
                        const char *what, char *buf, size_t size) {
  char d[64];
  if (!us(s) && !si_unit) return qsig(s, v, q, 4, what, buf, size);
  if (!us(s)) {
    snprintf(buf, size, "%s %s", sig(s, v, 4, what), si_unit);
    return buf;
  }
  qsig(s, v, q, 4, what, d, sizeof d);
  if (si_unit)
    snprintf(buf, size, "%s [%s %s]", d, sig(s, v, 4, what), si_unit);
  else
    snprintf(buf, size, "%s [%s %s]", d, sig(s, bd_display_value(0, q, v), 4, what),
             bd_display_unit(0, q));
  return buf;
}

/* Whether vehicle 1 rolls (the JSON's vehicle_roll, the CLI's "roll: on"). */
static void roll_row(sheet *s) {
  const bd_vehicle *v = &s->md->vehicles[0].vehicle;
  char b[TXT];
  if (!bd_vehicle_has_roll(v)) {
    kv(s, "Vehicle roll", "", "off", "planar vehicle: each axle's load shared by its two wheel lines");
    return;
  }
  b[0] = '\0';
  for (size_t i = 0; i < v->n_bodies; i++) {
    char q[192];
    size_t n = strlen(b);
    snprintf(b + n, sizeof b - n, "%s%s", i ? "; " : "",
             prop(s, v->body[i].roll_inertia, BD_Q_MASS_INERTIA, "kg m²", "roll inertia", q, sizeof q));
  }
  kv(s, "Vehicle roll (each axle two wheels at y ± s_t/2; roll inertia per body)", "I_roll", "on",
     b);
}

/* Where the responses were recorded across the deck: the user's
 * analysis.response_lines, else the default set of bd_simulate_deck_points. */
static void response_lines_row(sheet *s) {
  const bd_analysis *a = &s->md->analysis;
  char t[TXT];
  t[0] = '\0';
  for (size_t i = 0; i < a->n_response_lines; i++) {
    size_t n = strlen(t);
    snprintf(t + n, sizeof t - n, "%s%s", i ? ", " : "",
             qty(s, a->response_line[i], BD_Q_LENGTH, 2, "response line y"));
  }
  if (a->n_response_lines)
    kv(s, "Response lines", "y_r", t, "given (analysis.response_lines)");
  else if (s->md->bridge.type == BD_DECK_PLATE) {
    snprintf(t, sizeof t, "%d lines evenly across", BD_SIMULATE_PLATE_LINES);
    kv(s, "Response lines", "y_r", t, "edges included (default)");
  } else
    kv(s, "Response lines", "y_r", "edges and axis", "default");
}

void bd_sheet_deck_model(sheet *s) {
  const bd_design_deck *k = &s->r->deck;
  const bd_bridge *b = &s->md->bridge;
  char t1[192], t2[192], t3[TXT];
  bd_pdf_heading(s->d, 2, "Deck across its width");
  kv_begin(s);
  kv(s, "Deck model", "", bd_deck_type_name(k->type), model_name(k->type));
  kv(s, "Deck width", "b", qty(s, k->width, BD_Q_LENGTH, ldec(s), "width"), "");
  if (k->type == BD_DECK_PLATE) {
    /* D [N m²/m] = [N m]: a moment's display unit per unit width */
    kv(s, "Longitudinal rigidity", "D_x", prop(s, b->plate.Dx, BD_Q_MOMENT, "N m", "Dx", t1, sizeof t1),
       "per unit width");
    kv(s, "Transverse rigidity", "D_y", prop(s, b->plate.Dy, BD_Q_MOMENT, "N m", "Dy", t1, sizeof t1),
       "per unit width");
    kv(s, "Poisson coupling", "D_1", prop(s, b->plate.D1, BD_Q_MOMENT, "N m", "D1", t1, sizeof t1), "");
    kv(s, "Twisting rigidity", "D_xy", prop(s, b->plate.Dxy, BD_Q_MOMENT, "N m", "Dxy", t1, sizeof t1),
       "H = D_1 + 2 D_xy");
    kv(s, "Mass per area", "ρ",
       prop(s, b->plate.mass_per_area, BD_Q_MASS_AREA, "kg/m²", "rho", t1, sizeof t1), "");
  } else {
    for (size_t i = 0; i < b->n_segments; i++) {
      if (i > 0 && b->GJ[i] == b->GJ[i - 1] && b->polar_inertia[i] == b->polar_inertia[i - 1])
        continue; /* one row per distinct section */
      snprintf(t3, sizeof t3, "segment %zu", i + 1);
      kv(s, "Torsional rigidity", "GJ", prop(s, b->GJ[i], BD_Q_EI, NULL, "GJ", t1, sizeof t1),
         b->n_segments > 1 ? t3 : "");
      kv(s, "Polar mass moment of inertia", "I_p",
         prop(s, b->polar_inertia[i], BD_Q_MASS_INERTIA_LENGTH, "kg m²/m", "Ip", t2, sizeof t2),
         b->n_segments > 1 ? t3 : "");
    }
  }
  t3[0] = '\0';
  for (size_t i = 0; i < k->n_lanes; i++) {
    size_t n = strlen(t3);
    snprintf(t3 + n, sizeof t3 - n, "%s%s", i ? ", " : "",
             qty(s, k->lane_y[i], BD_Q_LENGTH, 2, "lane y"));
  }
  kv(s, "Lane centre lines", "y_i", t3, "y from the centre line, + to the left");
  kv(s, "Vehicle 1 centre line", "y_v", qty(s, k->vehicle_y, BD_Q_LENGTH, 3, "vehicle y"),
     "its lane's plus the lateral offset");
  kv(s, "Track (wheel-line spacing)", "s_t", qty(s, k->track, BD_Q_LENGTH, 3, "track"),
     "axle load shared by two wheel lines");
  response_lines_row(s);
  roll_row(s);
  bd_pdf_table_end(s->d);
}

void bd_sheet_deck_frequency(sheet *s) {
  const bd_design_deck *k = &s->r->deck;
  const bd_design_frequency *f = &s->r->frequency;
  char b[TXT];
  if (k->type == BD_DECK_PLATE) {
    bd_pdf_text(s->d, "Orthotropic plate (Huber), simply supported along x = 0, L, free along y = ±b/2:");
    bd_pdf_formula(s->d, "D_x w_xxxx + 2 H w_xxyy + D_y w_yyyy + ρ w_tt = p,  H = D_1 + 2 D_xy");
    snprintf(b, sizeof b,
             "Modes by the Levy separation w = sin(m π x / L) Y(y): the transverse problem of each m "
             "with %zu Hermite-cubic elements across the width; every mode mass-normalised over the "
             "deck.",
             bd_sheet_elements_per_span(s));
    bd_pdf_text(s->d, b);
  } else {
    bd_pdf_text(s->d, "Bending of the beam as model A, plus Saint-Venant torsion of its centre line:");
    bd_pdf_formula(s->d, "GJ θ'' - I_p θ_tt = -m_t,  deflection at y: w + y θ");
    if (f->modes_method == BD_MODES_CLOSED_FORM)
      bd_pdf_formula(s->d, "f_t,n = (n / (2 L)) √(GJ / I_p),  f_b,n = (n² π / (2 L²)) √(EI / m)");
    else
      bd_pdf_text(s->d, "Finite elements along the beam: one twist and the bending DOFs per node.");
  }
  snprintf(b, sizeof b,
           "The bending beam of the section (EI, m) as a simple span, for comparison: f_ss = (π / (2 "
           "L²)) √(EI / m) = %s Hz; its first mode %s Hz drives the single-axle runs of steps 2-3.",
           num(s, f->f1_formula, 3, "f_ss"), num(s, k->f1_beam, 3, "f1 beam"));
  bd_pdf_text(s->d, b);
  char kl[32];
  snprintf(b, sizeof b, "f_1 = %s Hz (%s, mode %zu of the deck: the first bending mode)",
           num(s, f->f1, 3, "f1"), kind_label(k, k->i_bending, kl, sizeof kl), k->i_bending + 1);
  bd_pdf_paragraph(s->d, BD_FONT_BOLD, 14.0, b);
}

/* The first mode shapes across the width at their x of the largest amplitude. */
static void shapes_plot(sheet *s) {
  const bd_design_deck *k = &s->r->deck;
  if (k->n_shapes == 0) return;
  static const bd_pdf_color color[BD_DESIGN_DECK_SHAPES] = {BD_COLOR_BLUE, BD_COLOR_RED,
                                                        BD_COLOR_GREEN, BD_COLOR_ORANGE};
  double y[BD_DESIGN_DECK_NY];
  double fy = bd_pdf_unit_factor(s->d, BD_Q_LENGTH);
  for (size_t j = 0; j < BD_DESIGN_DECK_NY; j++) y[j] = k->y[j] * fy;
  char xl[64], lab[BD_DESIGN_DECK_SHAPES][96], kl[32];
  snprintf(xl, sizeof xl, "y across the deck [%s] (+ left of the traffic)", bd_pdf_unit(s->d, BD_Q_LENGTH));
  bd_plot p;
  bd_plot_init(&p, "First mode shapes across the width, at x of each mode's largest amplitude", xl,
               "φ / max |φ| [-]");
  for (size_t i = 0; i < k->n_shapes; i++) {
    snprintf(lab[i], sizeof lab[i], "mode %zu, %s, %s Hz, x = %s", i + 1,
             kind_label(k, i, kl, sizeof kl), num(s, s->r->frequency.frequency[i], 2, "f"),
             qty(s, k->shape[i].x_max, BD_Q_LENGTH, 2, "x"));
    bd_plot_series *a = bd_plot_add(&p, BD_PLOT_LINE, y, k->across[i], NULL, BD_DESIGN_DECK_NY,
                                    color[i], lab[i]);
    if (a) a->width = 1.2, a->dash = (int)(i % 3);
  }
  bd_plot_series *v = bd_plot_add(&p, BD_PLOT_VLINE, NULL, NULL, NULL, 0, BD_COLOR_GREY,
                                  "vehicle centre line");
  if (v) v->value = k->vehicle_y * fy, v->dash = 2;
  p.fix_x = p.fix_y = 1;
  p.xmin = -0.5 * k->width * fy;
  p.xmax = 0.5 * k->width * fy;
  p.ymin = -1.2;
  p.ymax = 1.6; /* room for the legend above the shapes */
  p.legend = BD_LEGEND_UPPER_LEFT;
  bd_plot_draw(s->d, &p, PLOT_H);
}

void bd_sheet_deck_modes_table(sheet *s) {
  const bd_design_frequency *f = &s->r->frequency;
  const bd_design_deck *k = &s->r->deck;
  char hx[32];
  bd_pdf_table t = {6,
                    {0.8, 1.4, 1.2, 1.0, 1.6, 1.8},
                    {BD_ALIGN_CENTER, BD_ALIGN_LEFT, BD_ALIGN_RIGHT, BD_ALIGN_RIGHT, BD_ALIGN_RIGHT,
                     BD_ALIGN_RIGHT},
                    {"Mode i", "Kind", "f_i [Hz]", "f_i / f_1", uhead(s, hx, sizeof hx, "x, y of max |φ|", BD_Q_LENGTH),
                     "nodes along, across"},
                    0.0};
  bd_pdf_table_begin(s->d, &t);
  for (size_t i = 0; i < f->n_modes; i++) {
    char i_s[16], kl[32], xy[64], nodes[32];
    snprintf(i_s, sizeof i_s, "%zu", i + 1);
    double fl = bd_pdf_unit_factor(s->d, BD_Q_LENGTH);
    snprintf(xy, sizeof xy, "%s, %s", num(s, k->shape[i].x_max * fl, 2, "x_max"),
             num(s, k->shape[i].y_max * fl, 2, "y_max"));
    snprintf(nodes, sizeof nodes, "%d, %d", k->shape[i].nodes_along, k->shape[i].nodes_across);
    const char *c[6] = {i_s, kind_label(k, i, kl, sizeof kl), num(s, f->frequency[i], 3, "f_i"),
                        num(s, f->frequency[i] / f->f1, 3, "ratio"), xy, nodes};
    bd_pdf_table_row(s->d, c, i == k->i_bending ? BD_ROW_SHADE : BD_ROW_NORMAL);
  }
  bd_pdf_table_end(s->d);
  char b[TXT];
  snprintf(b, sizeof b,
           "Shaded: f_1, the first bending mode (the 1959 method, the frequency checks, the codes). "
           "%zu modes solved, the first %zu listed; the resonance check covers every listed mode, "
           "torsional and transverse ones included.",
           k->n_modes_total, f->n_modes);
  bd_pdf_text(s->d, b);
  shapes_plot(s);
}

void bd_sheet_deck_definitions(sheet *s) {
  const bd_design_deck *k = &s->r->deck;
  char b[TXT];
  snprintf(b, sizeof b,
           "Deck with width: %s of vehicle 1 on %zu response points (x, y); DAmF = max over time "
           "of the %s at the governing point (x, y) of its largest static value / that static "
           "maximum; FDAmF = max over time and points / the static maximum anywhere%s.",
           k->interaction ? "vehicle-bridge interaction" : "constant wheel forces", k->n_points,
           k->type == BD_DECK_PLATE ? "moment per unit width M_x" : "section moment",
           k->n_profiles > 1 ? "; over the road profiles the mean and the characteristic value "
                               "mean + k σ, as on the beam"
                             : "");
  bd_pdf_bullet(s->d, b);
}

void bd_sheet_deck_daf_plot(sheet *s) {
  const bd_design_deck *k = &s->r->deck;
  size_t n = k->n_speeds;
  if (n == 0) {
    bd_pdf_text(s->d, "(no simulation data)");
    return;
  }
  double *v = malloc(4 * n * sizeof *v);
  if (!v) {
    bd_pdf_fail(s->d, BD_ERR_NOMEM, "sheet", "out of memory");
    return;
  }
  double *dm = v + n, *dx = v + 2 * n, *dw = v + 3 * n;
  double f = bd_pdf_unit_factor(s->d, BD_Q_SPEED);
  for (size_t i = 0; i < n; i++) {
    const bd_design_deck_speed *q = &k->per_speed[i];
    v[i] = q->speed * f;
    dm[i] = q->daf_moment.mean;
    dx[i] = q->daf_moment.characteristic;
    dw[i] = q->daf_deflection.mean;
  }
  char xl[48];
  snprintf(xl, sizeof xl, "speed v [%s]", bd_pdf_unit(s->d, BD_Q_SPEED));
  bd_plot p;
  bd_plot_init(&p, "Moment DAmF at the governing point vs speed", xl, "DAF [-]");
  bd_plot_series *a =
      bd_plot_add(&p, BD_PLOT_LINE, v, dm, NULL, n, BD_COLOR_BLUE, "mean moment DAmF");
  if (a) a->width = 1.3, a->line_marker = n <= 12 ? 2 : 0;
  if (k->n_profiles > 1) {
    bd_plot_series *c = bd_plot_add(&p, BD_PLOT_LINE, v, dx, NULL, n, BD_COLOR_RED,
                                    "characteristic (mean + k σ)");
    if (c) c->dash = 1;
  }
  bd_plot_series *w =
      bd_plot_add(&p, BD_PLOT_LINE, v, dw, NULL, n, BD_COLOR_GREY, "mean deflection DAmF");
  if (w) w->dash = 2;
  bd_sheet_allowance_line(s, &p);
  bd_plot_series *g =
      bd_plot_add(&p, BD_PLOT_VLINE, NULL, NULL, NULL, 0, BD_COLOR_GREEN, "governing speed");
  if (g) g->value = k->per_speed[k->i_governing].speed * f, g->dash = 2;
  bd_sheet_speed_plot_draw(s, &p, v, n);
  free(v);
}

void bd_sheet_deck_daf_table(sheet *s) {
  const bd_design_deck *k = &s->r->deck;
  const bd_design_simulation *m = &s->r->simulation;
  const bd_design_deck_speed *g = &k->per_speed[k->i_governing];
  char b[TXT], pt[96];
  bd_pdf_heading(s->d, 2, "Simulated DAF on the deck (vehicle 1, the input's speeds and road)");
  kv_begin(s);
  snprintf(b, sizeof b, "%zu speeds × %zu profiles", m->n_speeds, m->n_profiles);
  kv(s, "Runs", "", b, k->interaction ? "vehicle-bridge interaction" : "constant wheel forces");
  const bd_load_point *gp = &g->point_moment;
  snprintf(pt, sizeof pt, "x = %s, y = %s", qty(s, gp->x, BD_Q_LENGTH, 3, "x"),
           qty(s, gp->y, BD_Q_LENGTH, 3, "y"));
  kv(s, "Governing point (largest static effect)", "(x, y)", pt,
     qty(s, g->speed, BD_Q_SPEED, 1, "speed"));
  kv(s, "DAmF of the moment there (mean)", "DAF_mean", num(s, m->daf_mean, 4, "DAF"),
     qty(s, m->speed_mean, BD_Q_SPEED, 1, "speed"));
  snprintf(pt, sizeof pt, "%s; compared with the codes", char_rule(s, b, sizeof b));
  kv(s, "Characteristic DAF", "DAF_k", num(s, m->daf_char, 4, "DAF k"), pt);
  kv(s, "Critical speed (largest deflection DAmF)", "v_cr",
     qty(s, m->critical_speed, BD_Q_SPEED, 1, "speed"), num(s, m->daf_deflection, 4, "DAF w"));
  snprintf(b, sizeof b, "%zu", m->contact_losses);
  kv(s, "Contact losses (all runs)", "", b, m->contact_losses ? "wheels left the deck (warning)" : "");
  bd_sheet_convergence_rows(s);
  bd_pdf_table_end(s->d);
  bd_sheet_plausibility_here(s, "simulation", 0);
  char hv[32], hx[48];
  bd_pdf_table t = {6,
                    {1.1, 1.2, 1.2, 1.2, 2.2, 1.2},
                    {BD_ALIGN_RIGHT, BD_ALIGN_RIGHT, BD_ALIGN_RIGHT, BD_ALIGN_RIGHT, BD_ALIGN_RIGHT,
                     BD_ALIGN_RIGHT},
                    {uhead(s, hv, sizeof hv, "v", BD_Q_SPEED), "DAmF w", "FDAmF w", "DAmF M",
                     uhead(s, hx, sizeof hx, "governing x, y", BD_Q_LENGTH), "FDAmF M"},
                    0.0};
  bd_pdf_table_begin(s->d, &t);
  double fl = bd_pdf_unit_factor(s->d, BD_Q_LENGTH), fv = bd_pdf_unit_factor(s->d, BD_Q_SPEED);
  for (size_t i = 0; i < k->n_speeds; i++) {
    const bd_design_deck_speed *q = &k->per_speed[i];
    const bd_load_point *p = &q->point_moment;
    char c0[32], c1[32], c2[32], c3[32], c4[64], c5[32];
    snprintf(c0, sizeof c0, "%s", num(s, q->speed * fv, 1, "v"));
    snprintf(c1, sizeof c1, "%s", num(s, q->daf_deflection.mean, 4, "DAmF w"));
    snprintf(c2, sizeof c2, "%s", num(s, q->fdaf_deflection, 4, "FDAmF w"));
    snprintf(c3, sizeof c3, "%s", num(s, q->daf_moment.mean, 4, "DAmF M"));
    snprintf(c4, sizeof c4, "%s, %s", num(s, p->x * fl, 2, "x"), num(s, p->y * fl, 2, "y"));
    snprintf(c5, sizeof c5, "%s", num(s, q->fdaf_moment, 4, "FDAmF M"));
    const char *c[6] = {c0, c1, c2, c3, c4, c5};
    bd_pdf_table_row(s->d, c, i == k->i_governing ? BD_ROW_SHADE : BD_ROW_NORMAL);
  }
  bd_pdf_table_end(s->d);
  snprintf(b, sizeof b,
           "Shaded: the governing speed. DAmF of the moment and deflection as means over the road "
           "profiles, FDAmF of profile 0; the governing point is that of the DAF the design uses "
           "(the moment): %s.",
           bd_deck_governing_rule());
  bd_pdf_text(s->d, b);
}
