/* test_design.c - the design job (src/core/design.c, run through the job API
 * job.h as the CLI runs it) and its input keys.
 *
 * References and tolerances:
 * - Loaded frequency (Rayleigh, design.h): for a simply supported uniform
 *   span the mass-normalised first mode is phi_1 = sqrt(2/(m L)) sin(pi x/L),
 *   so one mass M at midspan gives f1 / sqrt(1 + 2 M / (m L)) (hand algebra;
 *   closed-form modes and an exact influence-line position: 1e-9 relative).
 * - V-C2 ([HRB1959] worked example) through the design
 *   module with the paper's effects as overrides (examples/hrb1959-300ft.json):
 *   free-3 3 x 3.7 x 0.140 = 1.554, oscillating-2 2 x 38.6 x 0.140 = 10.808,
 *   obstruction-1 25 x 0.140 = 3.5, allowance 10.808; the paper prints 1.55,
 *   10.8, 3.5: checked to half a unit of the last printed digit, and the
 *   exact products at 1e-9.  AASHO at 300 ft: 50 / (300 + 125) = 0.117647
 *   (test vector 0.1176; 1e-9 relative, a closed form).
 * - E2 by simulation against the closed form (the computed-effects example):
 *   the closed form is the single-mode free-oscillation envelope at the
 *   instant the load reaches midspan, the simulation the multi-mode maximum;
 *   they agree within 5 % of E2 (observed 1.3 %), a property check, not a
 *   published value.
 */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_sf_log.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/design.h"
#include "bridgedyn/input.h"
#include "bridgedyn/job.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/vbi.h"
#include "harness.h"

/* The design job of an input text (the minimal file below plus `extra`) or
 * of a file, through the job API (job.h) as the CLI runs it; *st the status. */
static bd_job *open_job(const char *path, const char *text, bd_error *err, bd_status *st) {
  bd_job_options o = bd_job_options_default();
  o.text = text;
  bd_job *j = NULL;
  bd_error_init(err);
  *st = bd_job_open(path, &o, &j, err);
  return j;
}

/* Open and run the whole design job; NULL (and a failed check) on error. */
static bd_job *design_job(const char *path, const char *text, const char *what) {
  bd_error err;
  bd_status st;
  bd_job *j = open_job(path, text, &err, &st);
  if (st == BD_OK) st = bd_job_run_design(j, BD_DESIGN_PART_ALL, &err);
  bd_test_int(st, BD_OK, "%s: design job (%s)", what, err.message);
  if (st == BD_OK) return j;
  bd_job_free(j);
  return NULL;
}

static int has_assumption(const bd_design_result *r, const char *text) {
  for (size_t k = 0; k < r->n_assumptions; k++)
    if (strstr(r->assumption[k], text)) return 1;
  return 0;
}

static const bd_method1959_candidate *candidate(const bd_design_result *r, const char *name) {
  for (size_t k = 0; k < r->method.method.n_candidates; k++)
    if (strcmp(r->method.method.candidate[k].name, name) == 0) return &r->method.method.candidate[k];
  return NULL;
}

static const bd_codes_row *code_row(const bd_design_result *r, const char *id, const char *label) {
  for (size_t k = 0; k < r->codes.n_rows; k++)
    if (strcmp(r->codes.row[k].rule_id, id) == 0 && strstr(r->codes.row[k].case_label, label))
      return &r->codes.row[k];
  return NULL;
}

/* A minimal file: 20 m span, one 100 kN force, two speeds, nothing else. */
#define MINIMAL                                                                          \
  "{\"bridge\": {\"spans\": [\"20 m\"], \"section\": {\"EI\": \"7e9 N*m^2\", "                \
  "\"mass_per_length\": \"10000 kg/m\"}}, \"vehicle\": {\"model\": \"forces\", \"axles\": "   \
  "[{\"load\": \"100 kN\"}]}, \"speeds\": [\"15 m/s\", \"25 m/s\"]%s}"

static bd_job *minimal(const char *extra, bd_error *err, bd_status *st) {
  static char text[4096];
  snprintf(text, sizeof text, MINIMAL, extra);
  return open_job("test.json", text, err, st);
}

static bd_job *minimal_design(const char *extra, const char *what) {
  char text[4096];
  snprintf(text, sizeof text, MINIMAL, extra);
  return design_job("test.json", text, what);
}

/* The envelope's rows against a brute force over phi (below test_vc2). */
static void check_rows(bd_job *j, size_t a, size_t b);

static void test_loaded_frequency(void) {
  /* the formula: f1 / sqrt(1 + M phi^2) for two masses by hand */
  double M[2] = {1000.0, 500.0}, phi[2] = {0.01, 0.02};
  bd_test_rel(bd_design_loaded_frequency(3.0, M, phi, 2), 3.0 / sqrt(1.0 + 0.1 + 0.2), 1e-15,
              "Rayleigh loaded frequency by hand");
  bd_test_rel(bd_design_loaded_frequency(3.0, M, phi, 0), 3.0, 1e-15, "no mass: unchanged");
  /* through the design job: one axle of 100 kN at midspan of 20 m */
  bd_job *j = minimal_design("", "the minimal file");
  if (!j) return;
  const bd_design_result *r = bd_job_design(j);
  double mass = 100e3 / BD_VEHICLE_GRAVITY, mL = 10000.0 * 20.0;
  bd_test_rel(r->frequency.front_position, 10.0, 1e-9, "one axle: largest midspan moment at midspan");
  bd_test_rel(r->frequency.f_loaded, r->frequency.f1 / sqrt(1.0 + 2.0 * mass / mL), 1e-9,
              "f_loaded = f1 / sqrt(1 + 2 M / (m L)) at midspan");
  bd_test(r->frequency.f_loaded < r->frequency.f1, "added mass lowers the frequency");
  /* closed form: pi/(2 L^2) sqrt(EI/m) = pi/800 sqrt(7e5) = 3.2855 Hz */
  bd_test_rel(r->frequency.f1_formula, M_PI / 800.0 * sqrt(7e5), 1e-12, "simple-span formula");
  bd_test_rel(r->frequency.f1, r->frequency.f1_formula, 1e-9, "closed-form modes = formula");
  /* defaults used are listed */
  bd_test(has_assumption(r, "lanes: not given"), "assumption listed: lanes");
  bd_test(has_assumption(r, "design speeds: not given"), "assumption listed: design speeds");
  bd_test(has_assumption(r, "E4 (obstruction): computed"), "assumption listed: E4 computed");
  bd_test(has_assumption(r, "p_full(L): the traffic model"), "assumption listed: p_full model");
  bd_test(has_assumption(r, "road: not given"), "assumption listed: smooth road");
  bd_test(has_assumption(r, "pedestrians: not carried"), "assumption listed: pedestrians");
  bd_test_int((long)r->method.n_speeds, 2, "both file speeds are design speeds (<= 5)");
  /* Humar-Kashif: kappa = vehicle mass / span mass; the envelope is the max */
  bd_test_rel(r->envelope.kappa, mass / mL, 1e-12, "kappa = m_v / (m L)");
  bd_test_rel(r->envelope.alpha, 25.0 / (2.0 * 20.0 * r->frequency.f1), 1e-12,
              "alpha at the highest design speed");
  int is_max = 1;
  for (size_t k = 0; k < BD_DESIGN_HK_POINTS; k++) is_max &= r->envelope.daf[k] <= r->envelope.envelope;
  bd_test(is_max && r->envelope.envelope >= 1.0, "envelope = max over phi, >= 1");
  bd_test_abs(r->envelope.phi[BD_DESIGN_HK_POINTS - 1], BD_DESIGN_HK_PHI_MAX, 1e-12, "phi grid ends at 2.5");
  bd_job_free(j);
  /* everything given: those assumptions disappear */
  j = minimal_design(", \"lanes\": {\"count\": 2}, \"design\": {\"speeds\": [\"20 m/s\"], "
                     "\"p_full\": 0.002, \"effects\": {\"E4\": 30}, \"pedestrians\": true}",
                     "the file with design options");
  if (!j) return;
  r = bd_job_design(j);
  bd_test(!has_assumption(r, "lanes: not given"), "lanes given: no assumption");
  bd_test(!has_assumption(r, "design speeds: not given"), "design speeds given: no assumption");
  bd_test(!has_assumption(r, "E4 (obstruction): computed"), "E4 given: no assumption");
  bd_test(!has_assumption(r, "p_full(L): the traffic"), "p_full given: no assumption");
  bd_test_rel(r->method.method.p_full, 0.002, 1e-15, "p_full override used");
  bd_test_rel(r->method.used.pct[BD_M1959_OBSTRUCTION], 30.0, 1e-15, "E4 override used");
  bd_test_int(r->resonance.footbridge.applicable, 1, "pedestrians: footbridge check applicable");
  bd_job_free(j);
}

static void test_vc2(void) {
  bd_job *j = design_job("examples/hrb1959-300ft.json", NULL, "V-C2");
  if (!j) return;
  const bd_design_result *r = bd_job_design(j);
  const bd_method1959_candidate *c = candidate(r, "free-3");
  bd_test(c && c->accepted, "V-C2 free-3 accepted");
  if (c) bd_test_abs(c->increment_pct, 1.55, 0.005, "V-C2 free oscillation 3 axles 1.55%% (paper)");
  if (c) bd_test_rel(c->increment_pct, 3 * 3.7 * 0.140, 1e-9, "V-C2 3 x 3.7 x 0.140");
  c = candidate(r, "free-5");
  bd_test(c && !c->accepted, "V-C2 free-5 rejected (8.2e-6)");
  c = candidate(r, "oscillating-2");
  bd_test(c && c->accepted, "V-C2 oscillating-2 accepted");
  if (c) bd_test_abs(c->increment_pct, 10.8, 0.05, "V-C2 oscillating 2 axles 10.8%% (paper)");
  c = candidate(r, "oscillating-4");
  bd_test(c && !c->accepted, "V-C2 oscillating-4 rejected (8.2e-6)");
  c = candidate(r, "obstruction-1");
  if (c) bd_test_abs(c->increment_pct, 3.5, 0.05, "V-C2 obstruction one axle 3.5%% (paper)");
  c = candidate(r, "obstruction-2-lanes");
  bd_test(c && !c->accepted, "V-C2 obstruction in both lanes rejected (1.05e-6)");
  bd_test_abs(r->method.method.allowance_pct, 10.8, 0.05, "V-C2 allowance 10.8%% (paper)");
  bd_test_rel(r->method.allowance_factor, 1.0 + 2 * 38.6 * 0.140 / 100.0, 1e-9, "allowance factor");
  bd_test_int(r->method.overridden[BD_M1959_OSCILLATING], 1, "E3 marked as an input override");
  const bd_codes_row *a = code_row(r, "aasho.impact", "positive moment");
  bd_test(a != NULL, "AASHO positive-moment row present");
  if (a) bd_test_rel(a->value, 50.0 / 425.0, 1e-9, "AASHO 300 ft: 50/(300+125) = 11.8%%");
  const bd_codes_row *x = code_row(r, "method", "1959");
  bd_test(x != NULL, "1959 method row in the comparison");
  if (x) bd_test_rel(x->factor, r->method.allowance_factor, 1e-12, "1959 row carries the allowance");
  bd_test(r->frequency.check.has_deflection, "n0 from the dead-load deflection computed");
  /* the envelope of a two-axle body on a long span: D(phi) oscillates (period about 2 alpha),
   * the last row's coarser grid (a step of alpha / 2) still finds the brute force's peak */
  bd_test_int(r->envelope.two_axle, 1, "V-C2: the envelope's two-axle body");
  check_rows(j, BD_DESIGN_HK_ALPHA_DESIGN, BD_DESIGN_HK_ALPHAS - 1);
  /* The 1959 numbers come from the rules only: without the method-1959.*
   * provisions the method is refused, naming the provision (no copy of the
   * numbers is built in to fall back on). */
  bd_design_options o = *bd_job_design_options(j);
  o.n_prov = 0;
  bd_design_result *r2 = bd_design_result_alloc();
  bd_error err;
  bd_error_init(&err);
  bd_status st = r2 ? bd_design_run(bd_job_model(j), &o, r2, &err) : BD_ERR_NOMEM;
  bd_test_int(st, BD_ERR_RULES, "no method-1959 provisions: refused (%s)", err.message);
  bd_test_contains(err.where, "method-1959.", "the refusal names the provision");
  bd_design_result_free(r2);
  bd_job_free(j);
}

static void test_computed(void) {
  bd_job *j = design_job("examples/hrb1959-300ft-computed.json", NULL, "computed effects");
  if (!j) return;
  const bd_design_result *r = bd_job_design(j);
  const bd_design_method *dm = &r->method;
  bd_test_rel(dm->computed.pct[BD_M1959_FREE], dm->closed_max.pct[BD_M1959_FREE], 0.05,
              "E2 simulated vs closed form within 5%% (300 ft)");
  for (size_t e = 0; e < BD_M1959_N_EFFECTS; e++)
    bd_test(isfinite(dm->used.pct[e]) && dm->used.pct[e] >= 0.0 && !dm->overridden[e],
            "E%zu computed, finite, >= 0", e + 1);
  bd_test(dm->method.r_computed && dm->method.p_full_computed && dm->method.absorption_computed,
          "r, p_full, absorption from the rules");
  bd_test_abs(dm->method.absorption, 0.5, 1e-9, "absorption 50%% at 300 ft (method-1959.absorption)");
  bd_test_abs(dm->method.p_full, 0.0021, 0.00005, "p_full(300 ft) = 0.0021 (traffic model)");
  /* without a library axle: the sprung-mass fallback, stated (the core's run with
   * the job's provisions and modes, the axle left out) */
  bd_design_options o2 = *bd_job_design_options(j);
  o2.has_axle = 0;
  bd_design_result *r2 = bd_design_result_alloc();
  bd_error err;
  bd_error_init(&err);
  bd_status st = r2 ? bd_design_run(bd_job_model(j), &o2, r2, &err) : BD_ERR_NOMEM;
  bd_test_int(st, BD_OK, "design with the sprung-mass fallback (%s)", err.message);
  if (st == BD_OK) {
    bd_test(has_assumption(r2, "sprung mass of the axle load"), "fallback axle listed as an assumption");
    bd_test_rel(r2->method.vehicle_frequency, 1.28, 1e-9, "fallback axle at 1.28 Hz");
  }
  bd_design_result_free(r2);
  bd_job_free(j);
}

/* The envelope's DAF at one phi, run here as [HumarKashif1993] states the
 * model: the vehicle mass as one sprung mass at phi f1, or (S/L >= 0.05) the
 * two-axle body of section 5.3 (a1 = 0.5, pitch index 1), undamped, flat
 * road, the model's solver parameters. */
static double sprung_daf(const bd_modes *m, bd_response *resp, const bd_model *md,
                         const bd_design_result *r, double speed, double phi) {
  const bd_design_envelope *e = &r->envelope;
  double f1 = r->frequency.f1, S = e->s_over_l * r->frequency.ref_L;
  bd_vehicle v;
  bd_error err;
  bd_error_init(&err);
  bd_status st = e->two_axle ? bd_vehicle_two_axle(e->vehicle_mass, phi * f1, 0.0, S, 0.5, 1.0, &v, &err)
                             : bd_vehicle_sprung_mass(e->vehicle_mass, phi * f1, 0.0, &v, &err);
  if (st != BD_OK) return NAN;
  bd_vbi_vehicle veh = bd_vbi_vehicle_default(&v);
  veh.speed = speed;
  bd_vbi_params p = bd_sim_vbi_params(md);
  bd_vbi_result res;
  if (bd_vbi_run(m, resp, NULL, &veh, 1, &p, NULL, NULL, &res, &err) != BD_OK) return NAN;
  return res.daf.daf_deflection;
}

/* One alpha row of the envelope curve against a brute-force maximum over
 * 500 values of phi in (0, 2.5] (step h = 0.005).  Near a smooth maximum
 * D(phi*) - D(phi) = D''/2 (phi - phi*)^2: the brute force lies within h/2 of
 * the peak, the refined phi within the golden-section bracket (1e-3), so both
 * agree to |D''|/2 (h/2)^2 with D'' the brute force's second difference
 * there (the bound is computed, not chosen). */
static void check_row(const bd_modes *m, bd_response *resp, const bd_model *md,
                      const bd_design_result *r, size_t row) {
  const bd_design_envelope *e = &r->envelope;
  enum { N = 500 };
  const double h = BD_DESIGN_HK_PHI_MAX / N;
  double d[N + 2];
  size_t best = 1;
  for (size_t k = 1; k <= N + 1; k++) {
    d[k] = sprung_daf(m, resp, md, r, e->curve_speed[row], h * (double)k);
    if (k <= N && d[k] > d[best]) best = k;
  }
  double curv = best > 1 && best < N ? fabs(d[best - 1] - 2.0 * d[best] + d[best + 1]) / (h * h) : 0.0;
  double tol = 0.5 * curv * (0.5 * h) * (0.5 * h) + 1e-9;
  printf("# row %zu: alpha %.4f, refined D_max %.7f at phi %.4f; brute force %.7f at %.4f "
         "(D'' %.3g, tolerance %.2g)\n",
         row, e->curve_alpha[row], e->curve_d_max[row], e->curve_phi[row], d[best], h * (double)best,
         curv, tol);
  bd_test_abs(e->curve_d_max[row], d[best], tol,
              "row %zu: refined maximum over phi = brute-force maximum over 500 phi", row);
  bd_test_abs(e->curve_phi[row], h * (double)best, 2.0 * h, "row %zu: at the same phi", row);
}

/* The envelope curve D_max(alpha) ([HumarKashif1993] Fig. 14/16) of the
 * minimal file: the alpha grid covers the design speeds (15, 25 m/s) and a
 * little beyond, the design row is the code comparison's envelope, every
 * maximum is never below the phi grid's and equals a brute-force one. */
static void test_envelope_curve(void) {
  bd_job *j = minimal_design("", "the envelope curve");
  if (!j) return;
  const bd_design_result *r = bd_job_design(j);
  const bd_design_envelope *e = &r->envelope;
  const size_t at = BD_DESIGN_HK_ALPHA_DESIGN;
  double per_speed = e->alpha / e->speed;
  bd_test_rel(e->curve_alpha[at], e->alpha, 1e-15, "design row at the highest design speed");
  bd_test_rel(e->curve_d_max[at], e->envelope, 1e-15, "design row = the code comparison's envelope");
  bd_test(e->curve_alpha[0] <= 15.0 * per_speed && e->curve_alpha[BD_DESIGN_HK_ALPHAS - 1] > e->alpha,
          "alpha grid from below the lowest design speed to beyond the highest");
  int increasing = 1;
  for (size_t i = 1; i < BD_DESIGN_HK_ALPHAS; i++) {
    increasing &= e->curve_alpha[i] > e->curve_alpha[i - 1];
    bd_test_rel(e->curve_speed[i] * per_speed, e->curve_alpha[i], 1e-12, "row %zu: v = 2 alpha L f1", i);
  }
  bd_test(increasing, "alpha increasing");
  int above_grid = 1;
  for (size_t k = 0; k < BD_DESIGN_HK_POINTS; k++) above_grid &= e->daf[k] <= e->envelope;
  bd_test(above_grid, "refined envelope >= every phi grid point at the design alpha");
  check_rows(j, at, 0);
  bd_job_free(j);
}

/* Rows a and b of a design job's envelope against the brute force, and the
 * design axle's own phi under the envelope at the design alpha. */
static void check_rows(bd_job *j, size_t a, size_t b) {
  const bd_design_result *r = bd_job_design(j);
  const bd_modes *m = NULL;
  bd_error err;
  bd_error_init(&err);
  bd_response *resp = NULL;
  const bd_model *md = bd_job_model(j);
  bd_response_params rp = bd_sim_response_params(md);
  bd_status st = bd_job_modes(j, &m, &err);
  if (st == BD_OK) st = bd_response_alloc(m, &rp, NULL, 0, &resp, &err);
  bd_test_int(st, BD_OK, "modes and response for the brute force (%s)", err.message);
  if (st == BD_OK) {
    double phi = r->method.vehicle_frequency / r->frequency.f1;
    double dv = sprung_daf(m, resp, md, r, r->envelope.speed, phi);
    bd_test(dv <= r->envelope.envelope, "D(phi = %.3f of the design axle) = %.5f <= D_max = %.5f",
            phi, dv, r->envelope.envelope);
    check_row(m, resp, md, r, a);
    check_row(m, resp, md, r, b);
  }
  bd_response_free(resp);
}

static void bad(const char *extra, const char *where, const char *what) {
  bd_error err;
  bd_status st;
  bd_job_free(minimal(extra, &err, &st));
  bd_test_int(st, BD_ERR_INPUT, "%s rejected", what);
  bd_test_contains(err.where, where, "%s: where", what);
}

static void test_input(void) {
  bad(", \"design\": {\"sped\": [\"20 m/s\"]}", "$.design.sped", "unknown design key");
  bad(", \"design\": {\"effects\": {\"E5\": 3}}", "$.design.effects.E5", "unknown effect");
  bad(", \"design\": {\"p_full\": 2}", "$.design.p_full", "p_full > 1");
  bad(", \"design\": {\"speeds\": [\"-3 m/s\"]}", "$.design.speeds[0]", "negative design speed");
  bad(", \"design\": {\"features\": [{\"name\": \"x\"}]}", "$.design.features[0]", "feature without spacing");
  bad(", \"design\": {\"material\": \"wood\"}", "$.design.material", "unknown material");
  bad(", \"design\": {\"probabilities\": {\"p_oscillating\": -0.1}}",
      "$.design.probabilities.p_oscillating", "negative probability");
  const char *const *keys = bd_input_keys("$.design.probabilities");
  bd_test(keys != NULL, "key table $.design.probabilities exists");
  for (size_t k = 0; keys && k < BD_DESIGN_N_PROBABILITIES; k++)
    bd_test(strcmp(keys[k], bd_design_probability_name(k)) == 0,
            "probability key %zu = %s", k, bd_design_probability_name(k));
  bd_test(bd_design_probability_name(BD_DESIGN_N_PROBABILITIES) == NULL, "name past the end is NULL");
  bd_error err;
  bd_status st;
  bd_job *j = minimal(", \"design\": {\"speeds\": [\"60 mph\", \"40 mph\"], \"effects\": {\"E2\": 3.7}, "
                      "\"probabilities\": {\"p_oscillating\": 0.5}, \"features\": [{\"name\": "
                      "\"floor beams\", \"spacing\": \"25 ft\"}], \"joint_distance\": \"2 m\"}",
                      &err, &st);
  bd_test_int(st, BD_OK, "design options parse (%s)", err.message);
  if (st != BD_OK) {
    bd_job_free(j);
    return;
  }
  const bd_model *m = bd_job_model(j);
  bd_test_rel(m->design.speed[0], 40 * 0.44704, 1e-12, "design speeds sorted, mph converted");
  bd_test_int(m->design.has_effect[1], 1, "E2 override flagged");
  bd_test_int(m->design.has_effect[0], 0, "E1 not flagged");
  bd_test_rel(m->design.probability[1], 0.5, 1e-15, "p_oscillating override");
  bd_test_rel(m->design.feature[0].spacing, 25 * 0.3048, 1e-12, "feature spacing in ft");
  bd_test_rel(m->design.joint_distance, 2.0, 1e-15, "joint distance");
  bd_job_free(j);
}

/* bd_job_open turns GSL's aborting default handler off (job.h) and keeps a
 * program's own; main turned nothing off before (a library caller such as
 * the Python package got abort() on any GSL error). */
static int own_calls;
static void own_handler(const char *reason, const char *file, int line, int gsl_errno) {
  (void)reason, (void)file, (void)line, (void)gsl_errno;
  own_calls++;
}

static void test_gsl_handler(void) {
  bd_error err;
  bd_status st;
  gsl_set_error_handler(NULL); /* GSL's default: abort */
  bd_job *j = open_job("examples/slab-20m.json", NULL, &err, &st);
  bd_job_free(j);
  gsl_error_handler_t *h = gsl_set_error_handler(NULL);
  gsl_set_error_handler(h);
  bd_test(h != NULL, "bd_job_open turned GSL's aborting default handler off");
  if (h) { /* a GSL error now returns its status (with the default: abort) */
    gsl_sf_result r;
    bd_test_int(gsl_sf_log_e(-1.0, &r), GSL_EDOM, "... a GSL error returns its status");
  }
  gsl_set_error_handler(own_handler);
  j = open_job("examples/slab-20m.json", NULL, &err, &st);
  bd_job_free(j);
  bd_test(gsl_set_error_handler_off() == own_handler, "a program's own GSL handler is kept");
}

int main(void) {
  test_gsl_handler();
  gsl_set_error_handler_off();
  test_loaded_frequency();
  test_vc2();
  test_computed();
  test_envelope_curve();
  test_input();
  return bd_test_summary();
}
