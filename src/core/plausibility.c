/* plausibility.c - plausibility warnings of a result, as data.
 *
 * Purpose: say when a result that computed without error is not credible
 * (plausibility.h states every threshold and why).
 * Method: compare the result's own numbers with the thresholds; each
 * finding carries its numbers as parameters so writers need no parsing, and
 * its message carries dimensional numbers as SI quantity marks (quantity.h)
 * that the writers render in the project's display units.
 */
#include "bridgedyn/plausibility.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "bridgedyn/constants.h"
#include "bridgedyn/quantity.h"

#if defined(__GNUC__)
#define BD_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define BD_PRINTF(a, b)
#endif

#define TWO_PI 6.283185307179586

void bd_warnings_init(bd_warnings *ws) {
  if (ws) memset(ws, 0, sizeof *ws);
}

const char *bd_warn_severity_name(bd_warn_severity s) {
  switch (s) {
    case BD_WARN_NOTE: return "note";
    case BD_WARN_WARNING: return "warning";
    case BD_WARN_SEVERE: return "severe";
  }
  return "?";
}

size_t bd_warnings_count(const bd_warnings *ws, bd_warn_severity at_least) {
  size_t n = 0;
  for (size_t i = 0; ws && i < ws->n; i++) n += ws->w[i].severity >= at_least;
  return n;
}

static bd_warning *add(bd_warnings *ws, const char *code, bd_warn_severity sev,
                       const char *subject, const char *fmt, ...) BD_PRINTF(5, 6);
static bd_warning *add(bd_warnings *ws, const char *code, bd_warn_severity sev,
                       const char *subject, const char *fmt, ...) {
  if (!ws) return NULL;
  if (ws->n >= BD_WARN_MAX) {
    ws->dropped++;
    return NULL;
  }
  bd_warning *w = &ws->w[ws->n++];
  memset(w, 0, sizeof *w);
  snprintf(w->code, sizeof w->code, "%s", code);
  w->severity = sev;
  snprintf(w->subject, sizeof w->subject, "%s", subject);
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(w->message, sizeof w->message, fmt, ap);
  va_end(ap);
  return w;
}

static void param(bd_warning *w, const char *name, double value, const char *unit) {
  if (!w || w->n_params >= BD_WARN_PARAMS) return;
  bd_warn_param *p = &w->param[w->n_params++];
  snprintf(p->name, sizeof p->name, "%s", name);
  p->value = value;
  snprintf(p->unit, sizeof p->unit, "%s", unit);
}

static int outside_band(double f) {
  return !(f >= BD_PLAUS_VEHICLE_F_MIN && f <= BD_PLAUS_VEHICLE_F_MAX);
}

static void frequency_check(bd_warnings *ws, const char *subject, const char *what, double f) {
  if (!outside_band(f)) return;
  bd_warning *w = add(ws, "vehicle_frequency", BD_WARN_WARNING, subject,
                      "%s frequency %.3g Hz is outside %.1f-%.0f Hz, the range of road vehicles "
                      "(body bounce about 1-5 Hz, axle hop 8-15 Hz): check masses and stiffnesses",
                      what, f, BD_PLAUS_VEHICLE_F_MIN, BD_PLAUS_VEHICLE_F_MAX);
  param(w, "frequency", f, "Hz");
  param(w, "min", BD_PLAUS_VEHICLE_F_MIN, "Hz");
  param(w, "max", BD_PLAUS_VEHICLE_F_MAX, "Hz");
}

void bd_plausibility_vehicle(const bd_vehicle *v, size_t index, bd_warnings *ws) {
  if (!v || v->n_bodies == 0) return; /* constant forces: nothing dynamic to check */
  char subject[64];
  for (size_t b = 0; b < v->n_bodies; b++) {
    snprintf(subject, sizeof subject, "vehicle %zu body %zu", index + 1, b + 1);
    frequency_check(ws, subject, "body bounce", bd_vehicle_bounce_omega(v, b) / TWO_PI);
  }
  double load[BD_VEHICLE_MAX_AXLES] = {0};
  int have_loads = bd_vehicle_static_loads(v, "vehicle", load, NULL, NULL) == BD_OK;
  for (size_t a = 0; a < v->n_axles; a++) {
    snprintf(subject, sizeof subject, "vehicle %zu axle %zu", index + 1, a + 1);
    const bd_vehicle_tyre *t = &v->tyre[a];
    if (v->axle[a].mass > 0.0 && !t->rigid)
      frequency_check(ws, subject, "axle hop",
                      sqrt((v->suspension[a].stiffness + t->stiffness) / v->axle[a].mass) / TWO_PI);
    if (!have_loads) continue;
    char q1[BD_QUANTITY_MARK_SIZE], q2[BD_QUANTITY_MARK_SIZE];
    if (!(load[a] > 0.0)) {
      bd_warning *w = add(ws, "vehicle_static", BD_WARN_SEVERE, subject,
                          "static load %s: the axle does not stand on the road (the vehicle "
                          "is not in static equilibrium on its tyres)",
                          bd_quantity_mark(q1, sizeof q1, BD_Q_FORCE, load[a], 4, NULL, 0.0));
      param(w, "static_load", load[a], "N");
      continue;
    }
    if (!t->rigid && t->stiffness > 0.0 &&
        (load[a] + v->axle[a].mass * BD_VEHICLE_GRAVITY) / t->stiffness > BD_PLAUS_TYRE_DEFLECTION) {
      double d = (load[a] + v->axle[a].mass * BD_VEHICLE_GRAVITY) / t->stiffness;
      bd_warning *w = add(ws, "vehicle_static", BD_WARN_WARNING, subject,
                          "static tyre deflection %s exceeds %s: the tyre stiffness is too low "
                          "for the load",
                          bd_quantity_mark(q1, sizeof q1, BD_Q_SMALL_LENGTH, d, 3, NULL, 0.0),
                          bd_quantity_mark(q2, sizeof q2, BD_Q_SMALL_LENGTH,
                                           BD_PLAUS_TYRE_DEFLECTION, 3, NULL, 0.0));
      param(w, "deflection", d, "m");
      param(w, "limit", BD_PLAUS_TYRE_DEFLECTION, "m");
    }
  }
}

void bd_plausibility_vehicles(const bd_model *md, bd_warnings *ws) {
  for (size_t i = 0; md && i < md->n_vehicles; i++)
    bd_plausibility_vehicle(&md->vehicles[i].vehicle, i, ws);
}

void bd_plausibility_sweep(const bd_sim_speed *res, size_t n, const bd_sim_summary *sum,
                           bd_warnings *ws) {
  if (!res || n == 0) return;
  double ratio = 0.0, v_ratio = 0.0;
  size_t axle = 0, losses = 0, crossings = 0;
  for (size_t i = 0; i < n; i++) {
    if (res[i].n_contacts && res[i].max_force_ratio > ratio) {
      ratio = res[i].max_force_ratio;
      v_ratio = res[i].speed;
      axle = res[i].max_force_axle;
    }
    losses += res[i].contact_losses;
    crossings += res[i].n_profiles * res[i].n_contacts;
  }
  if (ratio > BD_PLAUS_FORCE_RATIO) {
    char q[BD_QUANTITY_MARK_SIZE];
    bd_warning *w = add(ws, "axle_force_ratio",
                        ratio > BD_PLAUS_FORCE_RATIO_SEVERE ? BD_WARN_SEVERE : BD_WARN_WARNING,
                        "simulation",
                        "largest tyre force %.3g x static (axle %zu at %s) exceeds %.0f x: "
                        "beyond measured dynamic wheel loads; a vehicle mode rings in resonance "
                        "or the vehicle data are implausible",
                        ratio, axle + 1, bd_quantity_mark(q, sizeof q, BD_Q_SPEED, v_ratio, 4, NULL, 0.0),
                        BD_PLAUS_FORCE_RATIO);
    param(w, "ratio", ratio, "1");
    param(w, "limit", BD_PLAUS_FORCE_RATIO, "1");
    param(w, "speed", v_ratio, "m/s");
  }
  double fraction = crossings ? (double)losses / (double)crossings : 0.0;
  if (losses > 0) {
    bd_warn_severity s = fraction > BD_PLAUS_LOSS_FRACTION_SEVERE ? BD_WARN_SEVERE
                         : fraction > BD_PLAUS_LOSS_FRACTION      ? BD_WARN_WARNING
                                                                  : BD_WARN_NOTE;
    bd_warning *w = add(ws, "contact_loss", s, "simulation",
                        "%zu contact losses in %zu axle crossings (%.3g per axle crossing%s)",
                        losses, crossings, fraction,
                        s == BD_WARN_NOTE ? "" : ": wheels leave the road far more often than on "
                                                 "a real road; check the road and the vehicle");
    param(w, "losses", (double)losses, "1");
    param(w, "axle_crossings", (double)crossings, "1");
    param(w, "fraction", fraction, "1");
    param(w, "limit", BD_PLAUS_LOSS_FRACTION, "1");
  }
  bd_plausibility_convergence(sum, ws);
}

/* The constant forces on a deck take their step from steps_per_crossing
 * only (deck_mf.h): advising analysis.dt there would change nothing. */
const char *bd_plausibility_dt_advice(const bd_sim_summary *sum) {
  return sum && sum->convergence_per_crossing ? "raise analysis.steps_per_crossing"
                                              : "reduce analysis.dt";
}

/* The warning of the dt/2 check for quantity what ("the moment DAF", "a
 * support reaction's DAF") changing by change; tail says what is not
 * converged. */
static void dt_warning(const bd_sim_summary *sum, bd_warnings *ws, const char *code,
                       const char *what, double change, const char *tail) {
  bd_warning *w = add(ws, code, BD_WARN_WARNING, "simulation",
                      "%s changes by %.2f%% with half the time step (limit %.1f%%): %s; %s", what,
                      100.0 * change, 100.0 * BD_SIM_CONVERGENCE_LIMIT, tail,
                      bd_plausibility_dt_advice(sum));
  param(w, "change", change, "1");
  param(w, "limit", BD_SIM_CONVERGENCE_LIMIT, "1");
  param(w, "dt", sum->convergence_dt, "s");
}

/* The same for the modes check. */
static void modes_warning(const bd_sim_summary *sum, bd_warnings *ws, const char *code,
                          const char *what, double change, const char *tail) {
  bd_warning *w = add(ws, code, BD_WARN_WARNING, "simulation",
                      "%s changes by %.2f%% from %zu to %zu modes (limit %.1f%%): %s; %s", what,
                      100.0 * change, sum->modes_n, sum->modes_n_check,
                      100.0 * BD_SIM_CONVERGENCE_LIMIT, tail, BD_PLAUS_MODES_ADVICE);
  param(w, "change", change, "1");
  param(w, "limit", BD_SIM_CONVERGENCE_LIMIT, "1");
  param(w, "modes", (double)sum->modes_n, "1");
  param(w, "modes_check", (double)sum->modes_n_check, "1");
}

void bd_plausibility_convergence(const bd_sim_summary *sum, bd_warnings *ws) {
  const double lim = BD_SIM_CONVERGENCE_LIMIT;
  if (!sum) return;
  if (sum->convergence_checked && sum->convergence_change > lim)
    dt_warning(sum, ws, "convergence_dt", "the moment DAF", sum->convergence_change,
               "not converged in the time step");
  if (sum->convergence_checked && sum->convergence_change_reaction > lim)
    dt_warning(sum, ws, "convergence_dt_reaction", "a support reaction's DAF",
               sum->convergence_change_reaction,
               "the reactions are not converged in the time step (the moment may be)");
  if (sum->modes_checked && sum->modes_change > lim)
    modes_warning(sum, ws, "convergence_modes", "the moment DAF", sum->modes_change,
                  "not converged in the number of modes");
  if (sum->modes_checked && sum->modes_change_reaction > lim)
    modes_warning(sum, ws, "convergence_modes_reaction", "a support reaction's DAF",
                  sum->modes_change_reaction,
                  "the reactions are not converged in the number of modes (the moment may be)");
}

void bd_plausibility_daf(double daf, double code_max, const char *what, bd_warnings *ws) {
  if (!isfinite(daf)) return;
  if (daf > BD_PLAUS_DAF_MAX && (code_max <= 0.0 || daf > code_max)) {
    char codes[64] = "";
    if (code_max > 0.0) snprintf(codes, sizeof codes, "largest code factor %.3f, ", code_max);
    bd_warning *w = add(ws, "daf_range", BD_WARN_SEVERE, "simulation",
                        "%s %.3f is beyond the range any code or study reports (%sstudies "
                        "below %.1f): check the vehicle, the road and the convergence",
                        what, daf, codes, BD_PLAUS_DAF_MAX);
    param(w, "daf", daf, "1");
    if (code_max > 0.0) param(w, "code_max", code_max, "1");
    param(w, "limit", BD_PLAUS_DAF_MAX, "1");
  } else if (code_max > 0.0 && daf > code_max) {
    bd_warning *w = add(ws, "daf_range", BD_WARN_WARNING, "simulation",
                        "%s %.3f exceeds every code factor of the comparison (largest %.3f)", what,
                        daf, code_max);
    param(w, "daf", daf, "1");
    param(w, "code_max", code_max, "1");
  }
}
