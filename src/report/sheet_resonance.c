/* sheet_resonance.c - steps 4-5 of the calculation sheet: member note and the
 * resonance checks (blocks of sheet_internal.h).
 */
#define _POSIX_C_SOURCE 200809L
#include "report/sheet_internal.h"

/* ---- step 4, step 5 ------------------------------------------------------------------------------ */

void bd_sheet_member_note(sheet *s) {
  const bd_design_members *m = &s->r->members;
  bd_pdf_text(s->d, m->note);
  kv_begin(s);
  kv(s, s->r->deck.type == BD_DECK_BEAM ? "Simulated mean moment DAF (largest over speeds)"
                                         : "Simulated DAmF at the governing point (largest over speeds)",
     "", num(s, m->daf_moment, 4, "DAF moment"),
     "");
  kv(s, s->r->deck.type == BD_DECK_BEAM ? "Simulated end-shear (reaction) DAF"
                                         : "Simulated support-line reaction DAF (largest over speeds)",
     "", num(s, m->daf_reaction, 4, "DAF reaction"), qty(s, m->speed_reaction, BD_Q_SPEED, 1, "speed"));
  bd_pdf_table_end(s->d);
}

static int flag_style(bd_resonance_flag f) {
  return f == BD_RES_INSIDE ? BD_ROW_FLAG : f == BD_RES_NEAR ? BD_ROW_NEAR : BD_ROW_NORMAL;
}

static void omitted_note(sheet *s, size_t omitted) {
  if (!omitted) return;
  char b[160];
  snprintf(
      b, sizeof b,
      "%zu clear rows of modes %d and higher not listed (all rows are in the design JSON, resonance).",
      omitted, RES_MODES_SHOWN + 1);
  bd_pdf_paragraph(s->d, BD_FONT_OBLIQUE, 0.0, b);
  bd_pdf_space(s->d, 4.0);
}

void bd_sheet_resonance_bands(sheet *s) {
  const bd_resonance_result *r = &s->r->resonance;
  char b[TXT];
  snprintf(b, sizeof b, "Near-resonance margin %s. Shaded red: inside a band or range; yellow: near.",
           qty(s, r->margin, BD_Q_PERCENT, 0, "margin"));
  bd_pdf_text(s->d, b);
  bd_pdf_heading(s->d, 2, "Bridge frequencies against the vehicle frequency bands");
  bd_pdf_table t = {
      6,
      {0.8, 1.2, 2.2, 1.8, 1.0, 1.3},
      {BD_ALIGN_CENTER, BD_ALIGN_RIGHT, BD_ALIGN_LEFT, BD_ALIGN_RIGHT, BD_ALIGN_CENTER, BD_ALIGN_RIGHT},
      {"Mode", "f [Hz]", "Vehicle band", "Band [Hz]", "Flag", "Margin [%]"},
      0.0};
  if (s->r->deck.type != BD_DECK_BEAM) t.width[0] = 1.6; /* "3: torsion 1" on one line */
  bd_pdf_table_begin(s->d, &t);
  size_t omitted = 0;
  for (size_t i = 0; i < r->n_bands && i < BD_RES_MAX_BAND_ROWS; i++) {
    const bd_resonance_band_row *w = &r->band[i];
    if (w->mode >= RES_MODES_SHOWN && w->flag == BD_RES_CLEAR) {
      omitted++;
      continue;
    }
    char m[48], band[64];
    bd_sheet_mode_label(s, w->mode, m, sizeof m);
    if (w->f_hi > w->f_lo) /* a band; a single frequency has no width */
      snprintf(band, sizeof band, "%s – %s", num(s, w->f_lo, 2, "band"), num(s, w->f_hi, 2, "band"));
    else
      snprintf(band, sizeof band, "%s", num(s, w->f_lo, 2, "band"));
    const char *c[6] = {m,
                        num(s, w->f, 3, "f"),
                        w->band,
                        band,
                        bd_resonance_flag_name(w->flag),
                        num(s, w->margin_percent, 1, "margin")};
    bd_pdf_table_row(s->d, c, flag_style(w->flag));
  }
  bd_pdf_table_end(s->d);
  omitted_note(s, omitted);
}

void bd_sheet_resonance_speeds(sheet *s) {
  const bd_resonance_result *r = &s->r->resonance;
  char vh[48];
  snprintf(vh, sizeof vh, "v_res [%s]", bd_pdf_unit(s->d, BD_Q_SPEED));
  bd_pdf_heading(s->d, 2, "Speed-dependent excitation f = v / s");
  if (r->n_speed == 0) {
    bd_pdf_text(s->d, "(no deck features or axle spacings given)");
    return;
  }
  char sh[24];
  snprintf(sh, sizeof sh, "s [%s]", bd_pdf_unit(s->d, BD_Q_LENGTH));
  bd_pdf_table t = {7,
                    {2.4, 1.1, 0.8, 1.1, 1.4, 1.0, 1.2},
                    {BD_ALIGN_LEFT, BD_ALIGN_RIGHT, BD_ALIGN_CENTER, BD_ALIGN_RIGHT, BD_ALIGN_RIGHT,
                     BD_ALIGN_CENTER, BD_ALIGN_RIGHT},
                    {"Source", sh, "Mode", "f [Hz]", vh, "Flag", "Margin [%]"},
                    0.0};
  if (s->r->deck.type != BD_DECK_BEAM) t.width[2] = 1.6; /* the mode with its kind */
  bd_pdf_table_begin(s->d, &t);
  size_t omitted = 0;
  for (size_t i = 0; i < r->n_speed && i < BD_RES_MAX_SPEED_ROWS; i++) {
    const bd_resonance_speed_row *w = &r->speed[i];
    if (w->mode >= RES_MODES_SHOWN && w->flag == BD_RES_CLEAR) {
      omitted++;
      continue;
    }
    char m[48];
    bd_sheet_mode_label(s, w->mode, m, sizeof m);
    const char *c[7] = {w->source,
                        num(s, w->spacing * bd_pdf_unit_factor(s->d, BD_Q_LENGTH), 3, "s"),
                        m,
                        num(s, w->f, 3, "f"),
                        num(s, w->v_res * bd_pdf_unit_factor(s->d, BD_Q_SPEED), 1, "v_res"),
                        bd_resonance_flag_name(w->flag),
                        num(s, w->margin_percent, 1, "margin")};
    bd_pdf_table_row(s->d, c, flag_style(w->flag));
  }
  bd_pdf_table_end(s->d);
  omitted_note(s, omitted);
}

void bd_sheet_resonance_alpha(sheet *s) {
  const bd_resonance_result *r = &s->r->resonance;
  char vh[48], lh[24];
  snprintf(vh, sizeof vh, "v = 2 α L f_1 [%s]", bd_pdf_unit(s->d, BD_Q_SPEED));
  bd_pdf_heading(s->d, 2, "Speed of the moving-force DAF peak (α = 0.6)");
  bd_pdf_table t = {
      6,
      {0.8, 1.2, 1.1, 1.8, 1.0, 1.8},
      {BD_ALIGN_CENTER, BD_ALIGN_RIGHT, BD_ALIGN_RIGHT, BD_ALIGN_RIGHT, BD_ALIGN_CENTER, BD_ALIGN_RIGHT},
      {"Span", uhead(s, lh, sizeof lh, "L", BD_Q_LENGTH), "f_1 [Hz]", vh, "Flag", "α over the speed range"},
      0.0};
  bd_pdf_table_begin(s->d, &t);
  for (size_t i = 0; i < r->n_alpha && i < BD_RES_MAX_SPANS; i++) {
    const bd_resonance_alpha_row *w = &r->alpha[i];
    char sp[16], al[64];
    snprintf(sp, sizeof sp, "%zu", w->span + 1);
    snprintf(al, sizeof al, "%s – %s", num(s, w->alpha_min, 3, "alpha"),
             num(s, w->alpha_max, 3, "alpha"));
    const char *c[6] = {sp,
                        num(s, w->L * bd_pdf_unit_factor(s->d, BD_Q_LENGTH), 2, "L"),
                        num(s, w->f1, 3, "f1"),
                        num(s, w->v_alpha * bd_pdf_unit_factor(s->d, BD_Q_SPEED), 1, "v"),
                        bd_resonance_flag_name(w->flag),
                        al};
    bd_pdf_table_row(s->d, c, flag_style(w->flag));
  }
  bd_pdf_table_end(s->d);
}

/* Rows of the step-5 tables with flag f (bands, v / s, α, critical speeds). */
static size_t count_flag(const bd_resonance_result *r, bd_resonance_flag f) {
  size_t n = 0;
  for (size_t i = 0; i < r->n_bands; i++) n += r->band[i].flag == f;
  for (size_t i = 0; i < r->n_speed; i++) n += r->speed[i].flag == f;
  for (size_t i = 0; i < r->n_alpha && i < BD_RES_MAX_SPANS; i++) n += r->alpha[i].flag == f;
  for (size_t i = 0; i < r->n_critical && i < BD_RES_MAX_CRITICAL; i++) n += r->critical[i].flag == f;
  return n;
}

/* The section's conclusion, in one bold line. */
static void resonance_verdict(sheet *s) {
  const bd_resonance_result *r = &s->r->resonance;
  size_t in = count_flag(r, BD_RES_INSIDE), near = count_flag(r, BD_RES_NEAR);
  char b[TXT];
  const char *m = qty(s, r->margin, BD_Q_PERCENT, 0, "margin");
  if (in)
    snprintf(b, sizeof b,
             "Verdict: resonance possible: %zu row%s inside a band, %zu near one (within %s); the "
             "shaded rows above name the modes and the excitations.",
             in, in == 1 ? "" : "s", near, m);
  else if (near)
    snprintf(b, sizeof b,
             "Verdict: no row inside a band, but %zu row%s within %s of one (near): resonance is "
             "not excluded there; see the shaded rows above.",
             near, near == 1 ? "" : "s", m);
  else
    snprintf(b, sizeof b, "Verdict: no resonance: no row inside a band or within %s of one.", m);
  bd_pdf_paragraph(s->d, BD_FONT_BOLD, 0.0, b);
}

void bd_sheet_resonance_other(sheet *s) {
  const bd_resonance_result *r = &s->r->resonance;
  char b[TXT + 128];
  for (size_t i = 0; i < r->n_critical && i < BD_RES_MAX_CRITICAL; i++) {
    snprintf(b, sizeof b, "Critical speed of the sweep %s (α = %s): %s.",
             qty(s, r->critical[i].v, BD_Q_SPEED, 1, "v"), num(s, r->critical[i].alpha, 4, "alpha"),
             bd_resonance_flag_name(r->critical[i].flag));
    bd_pdf_bullet(s->d, b);
  }
  for (size_t i = 0; i < r->n_divine && i < BD_RES_MAX_SPANS; i++) {
    const bd_resonance_divine_row *w = &r->divine[i];
    if (!w->has_band) continue;
    char band[96]; /* the band in the display units: the quoted text gives it in m */
    if (isfinite(w->L_hi))
      snprintf(band, sizeof band, "%s to %s", qty(s, w->L_lo, BD_Q_LENGTH, 1, "L_min"),
               qty(s, w->L_hi, BD_Q_LENGTH, 1, "L_max"));
    else
      snprintf(band, sizeof band, "over %s", qty(s, w->L_lo, BD_Q_LENGTH, 1, "L_min"));
    snprintf(b, sizeof b, "Span %zu (L = %s, band %s), %s [%s]: %s", w->span + 1,
             qty(s, w->L, BD_Q_LENGTH, 2, "L"), band, w->rule_id, w->status, w->text);
    bd_pdf_bullet(s->d, b);
  }
  if (r->footbridge.applicable) {
    snprintf(b, sizeof b, "Footbridge comfort (rule en1990-a2.footbridge): %s", r->footbridge.text);
    bd_pdf_bullet(s->d, b);
  }
  if (r->pulsating_note[0]) bd_pdf_bullet(s->d, r->pulsating_note);
  resonance_verdict(s);
}
