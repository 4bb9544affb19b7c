/* sheet_sim.c - the simulation part of the calculation sheet: definitions,
 * DAF plot and table, time history, the [HumarKashif1993] envelope (blocks of
 * sheet_internal.h).
 */
#define _POSIX_C_SOURCE 200809L
#include "report/sheet_internal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>

/* ---- simulation --------------------------------------------------------------------------------- */

/* Room above the curves (data from lo to hi) for a legend at the upper right,
 * so it hides none of them. */
static void legend_room(bd_plot *p, double lo, double hi) {
  double t0, st;
  size_t nt;
  bd_plot_ticks(lo, hi + 0.45 * (hi - lo), 6, &t0, &st, &nt);
  p->fix_y = 1;
  p->ymin = fmin(t0, lo);
  p->ymax = t0 + st * (double)(nt - 1);
  p->legend = BD_LEGEND_UPPER_RIGHT;
}

/* Smallest and largest finite value of y[n] into lo, hi (kept when none). */
static void finite_range(const double *y, size_t n, double *lo, double *hi) {
  for (size_t i = 0; i < n; i++)
    if (isfinite(y[i])) *lo = fmin(*lo, y[i]), *hi = fmax(*hi, y[i]);
}

void bd_sheet_definitions(sheet *s) {
  const bd_design_result *r = s->r;
  char b[TXT * 2];
  bd_pdf_heading(s->d, 2, "Definitions used");
  bd_pdf_bullet(
      s->d,
      "DAF (deflection) = max_t w(x*, t) / max static w(x*), x* the section of the largest static "
      "deflection; DAmF the same for the sagging moment; FDAmF = largest total moment anywhere over "
      "the largest static moment anywhere [GonzalezSchmidt2017]. Static maxima are exact (influence "
      "lines), not sampled.");
  bd_pdf_bullet(
      s->d,
      "Time window: from the first axle's entry until the last axle leaves, plus the free-vibration "
      "time of the analysis options (the \"whole time history\" definition).");
  snprintf(b, sizeof b,
           "Statistics over the road profiles at each speed: mean, sample standard deviation σ, %s "
           "confidence "
           "interval of the mean (Student t), characteristic value mean + k σ with k = %s.",
           qty(s, s->md->analysis.confidence, BD_Q_PERCENT, 0, "confidence"),
           num(s, s->md->analysis.characteristic_k, 2, "k"));
  bd_pdf_bullet(s->d, b);
  snprintf(b, sizeof b,
           "Governing parameters [HumarKashif1993]: α = v / (2 L f_1) = %s at %s; φ = f_v / f_1; κ = "
           "m_v / (m L) = %s.",
           num(s, r->envelope.alpha, 4, "alpha"), qty(s, r->envelope.speed, BD_Q_SPEED, 1, "speed"),
           num(s, r->envelope.kappa, 4, "kappa"));
  bd_pdf_bullet(s->d, b);
  if (r->deck.type != BD_DECK_BEAM) bd_sheet_deck_definitions(s);
}

void bd_sheet_daf_plot(sheet *s) {
  if (s->r->deck.type != BD_DECK_BEAM) {
    bd_sheet_deck_daf_plot(s);
    return;
  }
  const bd_design_simulation *m = &s->r->simulation;
  if (m->n_speeds == 0) {
    bd_pdf_text(s->d, "(no simulation data)");
    return;
  }
  size_t n = m->n_speeds;
  double *v = malloc(6 * n * sizeof *v);
  if (!v) {
    bd_pdf_fail(s->d, BD_ERR_NOMEM, "sheet", "out of memory");
    return;
  }
  double *mean = v + n, *chr = v + 2 * n, *lo = v + 3 * n, *hi = v + 4 * n, *wm = v + 5 * n;
  double f = bd_pdf_unit_factor(s->d, BD_Q_SPEED);
  for (size_t i = 0; i < n; i++) {
    const bd_design_speed_stats *q = &m->per_speed[i];
    v[i] = q->speed * f;
    mean[i] = q->daf_moment.mean;
    chr[i] = q->daf_moment.characteristic;
    lo[i] = q->daf_moment.ci_low;
    hi[i] = q->daf_moment.ci_high;
    wm[i] = q->daf_deflection.mean;
  }
  char xl[48], lk[64], lc[64];
  snprintf(xl, sizeof xl, "speed v [%s]", bd_pdf_unit(s->d, BD_Q_SPEED));
  snprintf(lk, sizeof lk, "mean + %s σ (characteristic)", num(s, m->k, 1, "k"));
  snprintf(lc, sizeof lc, "%s CI of the mean", qty(s, m->confidence, BD_Q_PERCENT, 0, "confidence"));
  bd_plot p;
  bd_plot_init(&p, "Moment DAF vs speed over the road profiles", xl, "DAF [-]");
  if (m->per_speed[0].daf_moment.ci_defined)
    bd_plot_add(&p, BD_PLOT_BAND, v, lo, hi, n, BD_COLOR_LIGHT_BLUE, lc);
  bd_plot_series *a =
      bd_plot_add(&p, BD_PLOT_LINE, v, mean, NULL, n, BD_COLOR_BLUE, "mean moment DAF (DAmF)");
  if (a) a->width = 1.3, a->line_marker = n <= 12 ? 2 : 0; /* filled circles below */
  if (m->n_profiles > 1) {
    bd_plot_series *c = bd_plot_add(&p, BD_PLOT_LINE, v, chr, NULL, n, BD_COLOR_RED, lk);
    if (c) c->dash = 1;
  }
  bd_plot_series *w = bd_plot_add(&p, BD_PLOT_LINE, v, wm, NULL, n, BD_COLOR_GREY,
                                  "mean deflection DAF");
  if (w) w->dash = 2;
  if (n <= 12) {
    bd_plot_series *pt =
        bd_plot_add(&p, BD_PLOT_POINTS, v, mean, NULL, n, BD_COLOR_BLUE, NULL);
    if (pt) pt->marker = 1;
  }
  bd_sheet_allowance_line(s, &p);
  bd_plot_series *cv =
      bd_plot_add(&p, BD_PLOT_VLINE, NULL, NULL, NULL, 0, BD_COLOR_GREEN, "critical speed");
  if (cv) cv->value = s->r->simulation.critical_speed * f, cv->dash = 2;
  double cx[1] = {s->r->simulation.critical_speed * f}, cy[1] = {s->r->simulation.daf_deflection};
  bd_plot_series *cp = bd_plot_add(&p, BD_PLOT_POINTS, cx, cy, NULL, 1, BD_COLOR_GREEN, NULL);
  if (cp) cp->marker = 3;
  bd_sheet_speed_plot_draw(s, &p, v, n);
  free(v);
}

void bd_sheet_allowance_line(sheet *s, bd_plot *p) {
  if (!s->r->method.method.applicable) return; /* no factor to draw, not 1.0 */
  bd_plot_series *h =
      bd_plot_add(p, BD_PLOT_HLINE, NULL, NULL, NULL, 0, BD_COLOR_ORANGE, "1959 allowance factor");
  if (h) h->value = s->r->method.allowance_factor, h->dash = 1;
}

void bd_sheet_speed_plot_draw(sheet *s, bd_plot *p, const double *v, size_t n) {
  p->legend = BD_LEGEND_UPPER_LEFT;
  /* from 0 to a tick beyond the highest speed, so that a critical speed at
   * the end of the range stays visible */
  double t0, ts;
  size_t nt;
  bd_plot_ticks(0.0, (n == 1 ? 2.0 : 1.04) * v[n - 1], 6, &t0, &ts, &nt);
  p->fix_x = 1;
  p->xmin = 0.0;
  p->xmax = t0 + ts * (double)(nt - 1);
  bd_plot_draw(s->d, p, PLOT_H + 20.0);
}

void bd_sheet_daf_table(sheet *s) {
  if (s->r->deck.type != BD_DECK_BEAM) {
    bd_sheet_deck_daf_table(s);
    return;
  }
  const bd_design_simulation *m = &s->r->simulation;
  char b[64], k[128];
  bd_pdf_heading(s->d, 2, "Simulated DAF (the user's vehicles, speeds and road)");
  kv_begin(s);
  snprintf(b, sizeof b, "%zu speeds × %zu profiles", m->n_speeds, m->n_profiles);
  kv(s, "Runs", "", b, "");
  kv(s, "Largest mean moment DAF", "DAF_mean", num(s, m->daf_mean, 4, "DAF mean"),
     qty(s, m->speed_mean, BD_Q_SPEED, 1, "speed"));
  snprintf(k, sizeof k, "mean + %s σ", num(s, m->k, 1, "k"));
  kv(s, "Largest characteristic moment DAF", "DAF_k", num(s, m->daf_char, 4, "DAF char"), k);
  kv(s, "Standard deviation there", "σ", num(s, m->sd_char, 4, "sd"),
     qty(s, m->speed_char, BD_Q_SPEED, 1, "speed"));
  kv(s, "Critical speed (largest mean deflection DAF)", "v_cr",
     qty(s, m->critical_speed, BD_Q_SPEED, 1, "speed"), "");
  kv(s, "Deflection DAF at v_cr", "DAF_w", num(s, m->daf_deflection, 4, "DAF w"), "");
  snprintf(b, sizeof b, "%zu", m->contact_losses);
  kv(s, "Contact losses (all runs)", "", b, m->contact_losses ? "wheels left the deck (warning)" : "");
  bd_sheet_convergence_rows(s);
  bd_pdf_table_end(s->d);
  bd_sheet_plausibility_here(s, "simulation", 0);
}

void bd_sheet_convergence_rows(sheet *s) {
  const bd_design_convergence *c = &s->r->simulation.convergence;
  char b[64], k[128];
  char lim[48];
  snprintf(lim, sizeof lim, "limit %s %%", num(s, 100.0 * BD_SIM_CONVERGENCE_LIMIT, 1, "limit"));
  if (c->checked) {
    snprintf(b, sizeof b, "Δ = %s %%", num(s, 100.0 * c->change_moment, 3, "dt change"));
    snprintf(k, sizeof k, "%s: %s", lim,
             c->change_moment <= BD_SIM_CONVERGENCE_LIMIT ? "converged" : "NOT converged");
    kv(s, "Time step: moment DAF with dt/2 at v_cr", "Δ_dt", b, k);
    if (c->change_reaction >= 0.0) {
      snprintf(b, sizeof b, "Δ = %s %%", num(s, 100.0 * c->change_reaction, 3, "dt change R"));
      snprintf(k, sizeof k, "%s: %s", lim,
               c->change_reaction <= BD_SIM_CONVERGENCE_LIMIT ? "converged" : "NOT converged");
      kv(s, "Time step: support reaction DAFs with dt/2 (largest)", "ΔR_dt", b, k);
    }
  } else {
    kv(s, "Time step: moment DAF with dt/2", "Δ_dt", "not checked",
       "moving forces, or analysis.convergence_check off");
  }
  if (c->modes_checked) {
    snprintf(b, sizeof b, "Δ = %s %%", num(s, 100.0 * c->change_moment_modes, 3, "modes change"));
    snprintf(k, sizeof k, "%zu → %zu modes, %s: %s", c->n_modes, c->n_modes_check, lim,
             c->change_moment_modes <= BD_SIM_CONVERGENCE_LIMIT ? "converged" : "NOT converged");
    kv(s, "Modes: moment DAF with twice the modes", "Δ_modes", b, k);
    if (c->change_reaction_modes >= 0.0) {
      snprintf(b, sizeof b, "Δ = %s %%",
               num(s, 100.0 * c->change_reaction_modes, 3, "modes change R"));
      snprintf(k, sizeof k, "%s: %s", lim,
               c->change_reaction_modes <= BD_SIM_CONVERGENCE_LIMIT ? "converged" : "NOT converged");
      kv(s, "Modes: support reaction DAFs with twice the modes (largest)", "ΔR_modes", b, k);
    }
  } else {
    kv(s, "Modes: moment DAF with twice the modes", "Δ_modes", "not checked", "");
  }
}

void bd_sheet_history_plot(sheet *s) {
  const bd_design_history *m = &s->r->simulation.history;
  if (m->n_hist < 2) {
    bd_pdf_text(s->d, s->r->deck.type != BD_DECK_BEAM
                          ? "(no time history: the deck sweep records the DAFs at its points)"
                          : "(no time history)");
    return;
  }
  size_t n = m->n_hist;
  double *ws = malloc(2 * n * sizeof *ws);
  if (!ws) {
    bd_pdf_fail(s->d, BD_ERR_NOMEM, "sheet", "out of memory");
    return;
  }
  double *wt = ws + n, f = bd_pdf_unit_factor(s->d, BD_Q_SMALL_LENGTH);
  double smax = 0.0, tmax = 0.0;
  for (size_t i = 0; i < n; i++) {
    ws[i] = m->w_static[i] * f;
    wt[i] = m->w_total[i] * f;
    if (isfinite(ws[i])) smax = fmax(smax, ws[i]);
    if (isfinite(wt[i])) tmax = fmax(tmax, wt[i]);
  }
  bd_pdf_need(s->d, PLOT_H + 40.0); /* keep the heading with its plot */
  bd_pdf_heading(s->d, 2, "Response history at the critical speed");
  char title[160], yl[48];
  snprintf(title, sizeof title, "Deflection at x = %s, v = %s (road profile 0, as in the JSON)",
           qty(s, m->x_section, BD_Q_LENGTH, 2, "x"), qty(s, m->history_speed, BD_Q_SPEED, 1, "speed"));
  snprintf(yl, sizeof yl, "deflection w [%s], down +", bd_pdf_unit(s->d, BD_Q_SMALL_LENGTH));
  bd_plot p;
  bd_plot_init(&p, title, "time t [s]", yl);
  bd_plot_series *a = bd_plot_add(&p, BD_PLOT_LINE, m->t, ws, NULL, n, BD_COLOR_GREY,
                                  "static (axle loads at the same positions)");
  if (a) a->dash = 1;
  bd_plot_series *b = bd_plot_add(&p, BD_PLOT_LINE, m->t, wt, NULL, n, BD_COLOR_BLUE, "total (dynamic)");
  if (b) b->width = 1.1;
  /* room above the curves for the legend, so it hides none of them */
  double lo = 0.0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(wt[i])) lo = fmin(lo, wt[i]);
  legend_room(&p, lo, fmax(smax, tmax));
  bd_plot_draw(s->d, &p, PLOT_H);
  char line[TXT];
  snprintf(line, sizeof line, "Largest static %s, largest total %s in this run: ratio %s.",
           qty(s, smax / f, BD_Q_SMALL_LENGTH, us(s) ? 3 : 2, "w static"), /* in: 3 decimals */
           qty(s, tmax / f, BD_Q_SMALL_LENGTH, us(s) ? 3 : 2, "w total"),
           num(s, smax > 0.0 ? tmax / smax : (double)NAN, 3, "history ratio"));
  bd_pdf_text(s->d, line);
  free(ws);
}

#define HK_CURVE 241 /* points of a drawn envelope curve */

/* The Steffen interpolant of the computed (px, py) at HK_CURVE points; 0
 * when the values cannot be interpolated (non-finite, x not increasing). */
static size_t smooth_curve(const double *px, const double *py, size_t n, double *x, double *y) {
  for (size_t i = 0; i < n; i++)
    if (!isfinite(px[i]) || !isfinite(py[i]) || (i && px[i] <= px[i - 1])) return 0;
  gsl_interp *ip = gsl_interp_alloc(gsl_interp_steffen, n);
  gsl_interp_accel *acc = gsl_interp_accel_alloc();
  size_t m = 0;
  if (ip && acc && gsl_interp_init(ip, px, py, n) == GSL_SUCCESS) {
    for (m = 0; m < HK_CURVE; m++) {
      x[m] = px[0] + (px[n - 1] - px[0]) * (double)m / (double)(HK_CURVE - 1);
      if (m == HK_CURVE - 1) x[m] = px[n - 1];
      y[m] = gsl_interp_eval(ip, px, py, x[m], acc);
    }
  }
  gsl_interp_accel_free(acc);
  gsl_interp_free(ip);
  return m;
}

/* D(φ) at the design α: the computed grid, the refined maximum, φ = 0. */
static void envelope_phi_plot(sheet *s) {
  const bd_design_envelope *e = &s->r->envelope;
  /* The DAF is computed at BD_DESIGN_HK_POINTS values of φ (design.h: a
   * step of 0.025, dense enough for the oscillation of D(φ)); the curve between them is the
   * monotone cubic (Steffen) interpolant of those values: smooth, through every computed point,
   * with no overshoot beyond them (gsl_interp_steffen). */
  double cx[HK_CURVE], cy[HK_CURVE];
  size_t nc = smooth_curve(e->phi, e->daf, BD_DESIGN_HK_POINTS, cx, cy);
  bd_plot p;
  bd_plot_init(&p, "Vehicle-model DAF vs frequency ratio φ = f_v / f_1 at the design α",
               "φ [-]", "DAF [-]");
  bd_plot_series *a = bd_plot_add(&p, BD_PLOT_LINE, nc ? cx : e->phi, nc ? cy : e->daf, NULL,
                                  nc ? nc : BD_DESIGN_HK_POINTS, BD_COLOR_BLUE,
                                  "this vehicle model, α and κ");
  if (BD_DESIGN_HK_POINTS <= 30) { /* markers only where they stay apart */
    if (a) a->line_marker = 1;   /* open circles, as the computed points */
    bd_plot_series *cp = bd_plot_add(&p, BD_PLOT_POINTS, e->phi, e->daf, NULL, BD_DESIGN_HK_POINTS,
                                     BD_COLOR_BLUE, NULL);
    if (cp) cp->marker = 0;
  }
  double px[1] = {e->phi_at}, py[1] = {e->envelope};
  bd_plot_series *pt =
      bd_plot_add(&p, BD_PLOT_POINTS, px, py, NULL, 1, BD_COLOR_RED, "envelope point (max)");
  if (pt) pt->marker = 1;
  bd_plot_series *h =
      bd_plot_add(&p, BD_PLOT_HLINE, NULL, NULL, NULL, 0, BD_COLOR_GREY, "moving force (φ = 0)");
  if (h) h->value = e->daf[0], h->dash = 2;
  double lo = e->envelope, hi = e->envelope;
  finite_range(e->daf, BD_DESIGN_HK_POINTS, &lo, &hi);
  legend_room(&p, lo, hi);
  bd_plot_draw(s->d, &p, PLOT_H - 20.0);
}

/* D_max(α) over the α grid ([HumarKashif1993] Fig. 14/16): the computed
 * points (open circles) joined by their monotone cubic interpolant, the
 * design point (the highest design speed) filled, the lowest design speed. */
static void envelope_alpha_plot(sheet *s) {
  const bd_design_envelope *e = &s->r->envelope;
  const size_t n = BD_DESIGN_HK_ALPHAS, at = BD_DESIGN_HK_ALPHA_DESIGN;
  char b[TXT * 2];
  bd_pdf_need(s->d, PLOT_H + 70.0); /* the plot with its caption */
  double cx[HK_CURVE], cy[HK_CURVE];
  size_t nc = smooth_curve(e->curve_alpha, e->curve_d_max, n, cx, cy);
  bd_plot p;
  bd_plot_init(&p, "Envelope D_max(α) = max over φ of the vehicle-model DAF", "α = v / (2 L f_1) [-]",
               "D_max [-]");
  bd_plot_series *a = bd_plot_add(&p, BD_PLOT_LINE, nc ? cx : e->curve_alpha,
                                  nc ? cy : e->curve_d_max, NULL, nc ? nc : n, BD_COLOR_BLUE,
                                  "envelope over φ in [0, 2.5] (points computed)");
  if (a) a->line_marker = 1; /* open circles, as the computed points */
  bd_plot_series *cp =
      bd_plot_add(&p, BD_PLOT_POINTS, e->curve_alpha, e->curve_d_max, NULL, n, BD_COLOR_BLUE, NULL);
  if (cp) cp->marker = 0;
  double px[1] = {e->curve_alpha[at]}, py[1] = {e->curve_d_max[at]};
  bd_plot_series *pt = bd_plot_add(&p, BD_PLOT_POINTS, px, py, NULL, 1, BD_COLOR_RED,
                                   "design: highest design speed (code comparison)");
  if (pt) pt->marker = 1;
  double lowest = s->r->design_speed_min * e->curve_alpha[at] / e->curve_speed[at];
  if (lowest < e->curve_alpha[at]) { /* more than one design speed: their range */
    bd_plot_series *v = bd_plot_add(&p, BD_PLOT_VLINE, NULL, NULL, NULL, 0, BD_COLOR_GREY,
                                    "lowest design speed");
    if (v) v->value = lowest, v->dash = 2;
  }
  double lo = e->curve_d_max[at], hi = lo;
  finite_range(e->curve_d_max, n, &lo, &hi);
  legend_room(&p, lo, hi);
  bd_plot_draw(s->d, &p, PLOT_H - 20.0);
  char model[64];
  if (e->two_axle) snprintf(model, sizeof model, "the two-axle body, S/L = %s", num(s, e->s_over_l, 3, "S/L"));
  else snprintf(model, sizeof model, "one sprung mass");
  snprintf(b, sizeof b,
           "Figure: envelope curve of the model for κ = %s (%s), as [HumarKashif1993] "
           "Fig. 14 and 16 (the largest DAF over φ from 0 to %s against α, no initial bounce, "
           "undamped vehicle). Each point is the largest over a grid of φ (%d values at the design "
           "α, a step of %s α from %s to %s elsewhere), its %d highest peaks refined by Brent's "
           "method to %s in φ; the line between the points is their monotone cubic interpolant. "
           "α from %s (%s) to %s (%s); at the highest design speed %s: D_max = %s at φ = %s.",
           num(s, e->kappa, 4, "kappa"), model, num(s, BD_DESIGN_HK_PHI_MAX, 1, "phi"), BD_DESIGN_HK_POINTS,
           num(s, BD_DESIGN_HK_ROW_STEP, 1, "step"),
           num(s, BD_DESIGN_HK_PHI_MAX / (BD_DESIGN_HK_POINTS - 1), 3, "step"),
           num(s, BD_DESIGN_HK_ROW_STEP_MAX, 1, "step"), BD_DESIGN_HK_PEAKS,
           num(s, BD_DESIGN_HK_PHI_TOL, 3, "phi tolerance"), num(s, e->curve_alpha[0], 4, "alpha"),
           qty(s, e->curve_speed[0], BD_Q_SPEED, 1, "speed"), num(s, e->curve_alpha[n - 1], 4, "alpha"),
           qty(s, e->curve_speed[n - 1], BD_Q_SPEED, 1, "speed"), qty(s, e->curve_speed[at], BD_Q_SPEED, 1, "speed"),
           num(s, e->curve_d_max[at], 4, "envelope"), num(s, e->curve_phi[at], 3, "phi"));
  bd_pdf_text(s->d, b);
}

void bd_sheet_envelope(sheet *s) {
  const bd_design_envelope *e = &s->r->envelope;
  char b[TXT];
  bd_pdf_need(s->d, PLOT_H + 40.0);
  bd_pdf_heading(s->d, 2, "Humar-Kashif design envelope");
  char model[160];
  /* [HumarKashif1993]: S/L <= BD_DESIGN_HK_MIN_S_OVER_L gives about the single-mass value */
  if (e->two_axle)
    snprintf(model, sizeof model, "an undamped two-axle body with pitch (S/L = %s)", num(s, e->s_over_l, 3, "S/L"));
  else snprintf(model, sizeof model, "one undamped sprung mass");
  snprintf(b, sizeof b,
           "The design vehicle as %s of %s (κ = %s) at the highest design speed %s (α = %s); DAF of the "
           "deflection for φ from 0 to %s. Envelope point: DAF = %s at φ = %s.",
           model, qty(s, e->vehicle_mass, BD_Q_MASS, 1, "vehicle mass"), num(s, e->kappa, 4, "kappa"),
           qty(s, e->speed, BD_Q_SPEED, 1, "speed"), num(s, e->alpha, 4, "alpha"),
           num(s, BD_DESIGN_HK_PHI_MAX, 1, "phi"), num(s, e->envelope, 4, "envelope"), num(s, e->phi_at, 3, "phi"));
  bd_pdf_text(s->d, b);
  envelope_phi_plot(s);
  envelope_alpha_plot(s);
}
