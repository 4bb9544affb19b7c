/* test_rules.c - the design-code provisions in rules/codes/ and their
 * evaluation.  Reference values: the provisions' test vectors (the code formulas evaluated by hand) (computed from the
 * formulas there, printed to 3-4 digits: tolerance half a unit of the last
 * printed digit) and hand evaluations written next to each check.
 * Every provision id in rules/ must appear in this file (checked at the end). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/rules.h"
#include "harness.h"

static const bd_rules *R;

static double eval(const char *id, const char *fn, double x_si) {
  const bd_provision *p = bd_rules_find(R, id);
  const bd_function *f = bd_provision_function(p, fn);
  return f ? bd_function_eval_si(f, x_si, NULL) : (double)NAN;
}

static double param(const char *id, const char *name) {
  double v = (double)NAN;
  bd_provision_param(bd_rules_find(R, id), name, &v);
  return v;
}

static void test_aasho(void) {
  const double ft = 0.3048;
  /* aasho.impact: the provision's test vectors */
  bd_test_abs(eval("aasho.impact", "I", 20 * ft), 0.30, 1e-12, "aasho.impact L = 20 ft (cap)");
  bd_test_abs(eval("aasho.impact", "I", 40 * ft), 0.30, 1e-12, "aasho.impact L = 40 ft (cap)");
  bd_test_abs(eval("aasho.impact", "I", 50 * ft), 0.2857, 5e-5, "aasho.impact L = 50 ft");
  bd_test_abs(eval("aasho.impact", "I", 100 * ft), 0.2222, 5e-5, "aasho.impact L = 100 ft");
  bd_test_abs(eval("aasho.impact", "I", 200 * ft), 0.1538, 5e-5, "aasho.impact L = 200 ft");
  bd_test_abs(eval("aasho.impact", "I", 300 * ft), 0.1176, 5e-5, "aasho.impact L = 300 ft");
  /* cap reached at 50/0.3 - 125 = 41.67 ft */
  bd_test_abs(eval("aasho.impact", "I", 41.6667 * ft), 0.30, 1e-5, "aasho.impact cap at 41.67 ft");
  /* aasho.culvert: 0-1 ft 30%, 1-2 ft 20%, 2-3 ft 10%, >= 3 ft 0 */
  bd_test_abs(eval("aasho.culvert", "I", 0.5 * ft), 0.30, 1e-12, "aasho.culvert 0.5 ft");
  bd_test_abs(eval("aasho.culvert", "I", 1.5 * ft), 0.20, 1e-12, "aasho.culvert 1.5 ft");
  bd_test_abs(eval("aasho.culvert", "I", 2.5 * ft), 0.10, 1e-12, "aasho.culvert 2.5 ft");
  bd_test_abs(eval("aasho.culvert", "I", 4.0 * ft), 0.0, 1e-12, "aasho.culvert 4 ft");
  bd_test_abs(param("aasho.loaded-length", "cantilever_impact"), 0.30, 0, "aasho.loaded-length cantilever 30%%");
  bd_test_abs(param("aasho.vehicles", "h20_rear_kip"), 32, 0, "aasho.vehicles H20 rear axle 32 kip");
  bd_test_abs(param("aasho.vehicles", "lane_kip_per_ft"), 0.64, 0, "aasho.vehicles lane 0.64 kip/ft");
}

static void test_lrfd(void) {
  bd_test_abs(param("aashto-lrfd.im", "other_percent"), 33, 0, "aashto-lrfd.im 33%% other limit states");
  bd_test_abs(param("aashto-lrfd.im", "deck_joints_percent"), 75, 0, "aashto-lrfd.im 75%% deck joints");
  bd_test_abs(param("aashto-lrfd.im", "fatigue_percent"), 15, 0, "aashto-lrfd.im 15%% fatigue");
  /* aashto-lrfd.im-buried: 33 (1 - 0.125 D_E) %: D_E = 2 ft -> 24.75%, 10 ft -> 0 (floor) */
  bd_test_abs(eval("aashto-lrfd.im-buried", "IM", 2 * 0.3048), 0.2475, 1e-12, "aashto-lrfd.im-buried 2 ft");
  bd_test_abs(eval("aashto-lrfd.im-buried", "IM", 10 * 0.3048), 0.0, 1e-12, "aashto-lrfd.im-buried 10 ft");
  bd_test_abs(param("aashto-lrfd.hl93", "tandem_axle_kip"), 25, 0, "aashto-lrfd.hl93 tandem 25 kip");
}

static void test_eurocode(void) {
  /* en1991-2.freq-limits: the provision's test vectors (printed to 2-3 decimals) */
  bd_test_abs(eval("en1991-2.freq-limits", "upper", 10), 16.93, 0.005, "en1991-2.freq-limits upper 10 m");
  bd_test_abs(eval("en1991-2.freq-limits", "lower", 10), 8.00, 0.005, "en1991-2.freq-limits lower 10 m");
  bd_test_abs(eval("en1991-2.freq-limits", "upper", 25), 8.530, 0.0005, "en1991-2.freq-limits upper 25 m");
  bd_test_abs(eval("en1991-2.freq-limits", "lower", 25), 3.507, 0.0005, "en1991-2.freq-limits lower 25 m");
  bd_test_abs(eval("en1991-2.freq-limits", "upper", 50), 5.08, 0.005, "en1991-2.freq-limits upper 50 m");
  bd_test_abs(eval("en1991-2.freq-limits", "lower", 50), 2.33, 0.005, "en1991-2.freq-limits lower 50 m");
  bd_test_abs(eval("en1991-2.freq-limits", "upper", 100), 3.02, 0.005, "en1991-2.freq-limits upper 100 m");
  bd_test_abs(eval("en1991-2.freq-limits", "lower", 100), 1.54, 0.005, "en1991-2.freq-limits lower 100 m");
  /* continuity of the lower branches at 20 m: 80/20 = 4.00, 23.58 * 20^-0.592 = 4.00 */
  bd_test_abs(eval("en1991-2.freq-limits", "lower", 20.0001), 4.0, 0.01, "en1991-2.freq-limits lower continuous at 20 m");
  int in = 1;
  bd_function_eval_si(bd_provision_function(bd_rules_find(R, "en1991-2.freq-limits"), "upper"), 150, &in);
  bd_test(!in, "en1991-2.freq-limits: L = 150 m is outside the band (not applicable)");
  /* en1991-2.n0-deflection: delta0 = 10 mm -> 17.75/sqrt(10) = 5.6131 Hz */
  bd_test_rel(eval("en1991-2.n0-deflection", "n0", 0.010), 17.75 / sqrt(10.0), 1e-12, "en1991-2.n0-deflection 10 mm");
  /* en1991-2.dphi-fat: the provision's test vectors */
  bd_test_abs(eval("en1991-2.dphi-fat", "dphi_fat", 0), 1.30, 1e-12, "en1991-2.dphi-fat D = 0");
  bd_test_abs(eval("en1991-2.dphi-fat", "dphi_fat", 2), 1.20, 1e-12, "en1991-2.dphi-fat D = 2 m");
  bd_test_abs(eval("en1991-2.dphi-fat", "dphi_fat", 6), 1.00, 1e-12, "en1991-2.dphi-fat D = 6 m");
  bd_test_abs(eval("en1991-2.dphi-fat", "dphi_fat", 12), 1.00, 1e-12, "en1991-2.dphi-fat D = 12 m (floor)");
  /* en1991-2.phi-rail: the provision's values */
  bd_test_abs(eval("en1991-2.phi-rail", "Phi2", 20), 1.1571, 5e-5, "en1991-2.phi-rail Phi2 20 m");
  bd_test_abs(eval("en1991-2.phi-rail", "Phi3", 20), 1.2356, 5e-5, "en1991-2.phi-rail Phi3 20 m");
  bd_test_abs(eval("en1991-2.phi-rail", "Phi2", 35), 1.0719, 5e-5, "en1991-2.phi-rail Phi2 35 m");
  bd_test_abs(eval("en1991-2.phi-rail", "Phi3", 35), 1.1079, 5e-5, "en1991-2.phi-rail Phi3 35 m");
  bd_test_abs(eval("en1991-2.phi-rail", "Phi2", 1), 1.67, 1e-12, "en1991-2.phi-rail Phi2 capped at 1.67");
  bd_test(bd_rules_find(R, "en1991-2.lm1-builtin") != NULL, "en1991-2.lm1-builtin is present (statement only)");
  bd_test_rel(param("en1991-1-4.f2", "K_simply_supported"), M_PI, 1e-12, "en1991-1-4.f2 K = pi simply supported");
  bd_test_abs(param("en1991-1-4.f2", "K_fixed"), 4.7, 0, "en1991-1-4.f2 K = 4.7 fixed");
  bd_test_abs(param("en1990-a2.footbridge", "a_vertical_m_s2"), 0.7, 0, "en1990-a2.footbridge 0.7 m/s2");
  bd_test_abs(param("en1990-a2.footbridge", "check_below_hz"), 5.0, 0, "en1990-a2.footbridge below 5 Hz");
}

static void test_others(void) {
  /* ohbdc-1983.dla breakpoints */
  bd_test_abs(eval("ohbdc-1983.dla", "DLA", 0.8), 0.20, 1e-12, "ohbdc-1983.dla f = 0.8 Hz");
  bd_test_abs(eval("ohbdc-1983.dla", "DLA", 1.75), 0.30, 1e-12, "ohbdc-1983.dla f = 1.75 Hz (midway)");
  bd_test_abs(eval("ohbdc-1983.dla", "DLA", 3.5), 0.40, 1e-12, "ohbdc-1983.dla f = 3.5 Hz");
  bd_test_abs(eval("ohbdc-1983.dla", "DLA", 5.25), 0.325, 1e-12, "ohbdc-1983.dla f = 5.25 Hz");
  bd_test_abs(eval("ohbdc-1983.dla", "DLA", 10), 0.25, 1e-12, "ohbdc-1983.dla f = 10 Hz");
  bd_test_abs(param("chbdc.dla", "one_axle"), 0.40, 0, "chbdc.dla one axle 0.40");
  bd_test_abs(param("chbdc.dla", "three_or_more_axles"), 0.25, 0, "chbdc.dla three axles 0.25");
  bd_test_abs(eval("chbdc.dla", "buried", 1.0), 0.20, 1e-12, "chbdc.dla buried 1 m: 0.40 (1 - 0.5)");
  bd_test_abs(eval("chbdc.dla", "buried", 3.0), 0.10, 1e-12, "chbdc.dla buried 3 m: floor 0.10");
  /* jtg-d60-2015.mu: the provision's test vectors */
  bd_test_abs(eval("jtg-d60-2015.mu", "mu", 4.5), 0.2501, 5e-5, "jtg-d60-2015.mu f = 4.5 Hz");
  bd_test_abs(eval("jtg-d60-2015.mu", "mu", 10), 0.3912, 5e-5, "jtg-d60-2015.mu f = 10 Hz");
  bd_test_abs(eval("jtg-d60-2015.mu", "mu", 1.0), 0.05, 1e-12, "jtg-d60-2015.mu f < 1.5 Hz");
  bd_test_abs(eval("jtg-d60-2015.mu", "mu", 20), 0.45, 1e-12, "jtg-d60-2015.mu f > 14 Hz");
  /* jra.i-steel: L = 30 m -> 20/80 = 0.25 */
  bd_test_abs(eval("jra.i-steel", "steel", 30), 0.25, 1e-12, "jra.i-steel L = 30 m");
  bd_test_abs(eval("jra.i-steel", "rc", 30), 0.14, 1e-12, "jra.i-steel RC 7/(20+30)");
  bd_test_abs(eval("jra.i-steel", "pc", 15), 0.25, 1e-12, "jra.i-steel PC 10/(25+15)");
  /* sia-160.phi */
  bd_test_abs(eval("sia-160.phi", "phi", 3.0), 1.8, 1e-12, "sia-160.phi 3 Hz");
  bd_test_abs(eval("sia-160.phi", "phi", 4.5), 1.6, 1e-12, "sia-160.phi 4.5 Hz (linear)");
  bd_test_abs(eval("sia-160.phi", "phi", 8.0), 1.4, 1e-12, "sia-160.phi 8 Hz");
  bd_test_abs(param("as5100.dla", "m1600_moving"), 0.30, 0, "as5100.dla M1600 moving 0.30");
  /* the "25 % on the heaviest axle" behind HA is unconfirmed: no parameter any more */
  bd_test(isnan(param("bs5400.builtin", "ha_heaviest_axle_impact")), "bs5400.builtin: no HA 25%% number");
  /* concrete moduli (used in tests/test_input_concrete.c) */
  bd_test_abs(param("en1992-1-1.ecm", "a_GPa"), 22, 0, "en1992-1-1.ecm E_cm = 22 (f_cm/10)^0.3 GPa");
  bd_test_abs(param("en1992-1-1.ecm", "fcm_offset_MPa"), 8, 0, "en1992-1-1.ecm f_cm = f_ck + 8 MPa");
  bd_test_abs(param("aci318.ec", "a_psi"), 57000, 0, "aci318.ec E_c = 57000 sqrt(f'c) psi");
}

/* rules/codes/resonance-bands.json (research findings used by the resonance
 * check, tests/test_resonance.c exercises them in use). */
static void test_resonance_rules(void) {
  bd_test_abs(param("resonance.vehicle-bands", "body_bounce_max_hz"), 4.5, 0, "resonance.vehicle-bands body bounce up to 4.5 Hz");
  bd_test_abs(param("resonance.near-margin", "margin"), 0.15, 0, "resonance.near-margin 15%%");
  bd_test_abs(param("resonance.pulsating-force", "live_load_fraction"), 0.03, 0, "resonance.pulsating-force 3%% of the live load");
  bd_test_abs(param("resonance.divine-short", "L_max_m"), 15, 0, "resonance.divine-short 8-15 m");
  bd_test_abs(param("resonance.divine-short-medium", "f_max_hz"), 8, 0, "resonance.divine-short-medium 4-8 Hz");
  bd_test_abs(param("resonance.divine-medium", "L_max_m"), 100, 0, "resonance.divine-medium 30-100 m");
  bd_test_abs(param("resonance.divine-long", "L_min_m"), 100, 0, "resonance.divine-long over 100 m");
}

/* method-1959.*: rules/codes/hrb1959.json ([HRB1959], "probable
 * combinations"; the paper's stated values, exact).  tests/test_method1959.c
 * exercises them in use. */
static void test_method1959(void) {
  const double ft = 0.3048;
  bd_test_abs(param("method-1959.probabilities", "acceptance_threshold"), 1e-4, 0, "method-1959.probabilities threshold 1e-4");
  bd_test_abs(param("method-1959.probabilities", "p_free_in_phase"), 0.25, 0, "method-1959.probabilities free oscillations in phase 0.25");
  bd_test_abs(param("method-1959.probabilities", "p_oscillating"), 0.25, 0, "method-1959.probabilities oscillating axle 0.25");
  bd_test_abs(param("method-1959.probabilities", "p_oscillating_in_phase"), 0.25, 0, "method-1959.probabilities oscillating in phase 0.25");
  bd_test_abs(param("method-1959.probabilities", "p_obstruction_both_lanes"), 0.01, 0, "method-1959.probabilities obstruction both lanes 0.01");
  bd_test_abs(param("method-1959.probabilities", "p_obstruction_middle_fifth"), 0.2, 0, "method-1959.probabilities middle fifth 0.2");
  bd_test_abs(param("method-1959.probabilities", "pulsating_fraction"), 0.25, 0, "method-1959.probabilities pulsating force 25%%");
  bd_test_abs(param("method-1959.combinations", "p_combination_in_phase"), 0.25, 0, "method-1959.combinations two effects in phase 0.25");
  bd_test_abs(param("method-1959.combinations", "max_axles"), 5, 0, "method-1959.combinations 5 axles enumerated");
  bd_test_abs(param("method-1959.traffic", "heavy_fraction"), 0.05, 0, "method-1959.traffic heavy trucks 5%%");
  bd_test_abs(param("method-1959.traffic", "truck_spacing_ft"), 50, 0, "method-1959.traffic one truck every 50 ft");
  bd_test_abs(param("method-1959.traffic", "count_at_least"), 0, 0, "method-1959.traffic exactly-k count");
  bd_test_abs(eval("method-1959.absorption", "reduction", 50 * ft), 0.0, 1e-12, "method-1959.absorption 50 ft: 0");
  bd_test_abs(eval("method-1959.absorption", "reduction", 75 * ft), 0.10, 1e-12, "method-1959.absorption 75 ft: 10%%");
  bd_test_abs(eval("method-1959.absorption", "reduction", 150 * ft), 0.25, 1e-12, "method-1959.absorption 150 ft: 25%%");
  bd_test_abs(eval("method-1959.absorption", "reduction", 225 * ft), 0.375, 1e-12, "method-1959.absorption 225 ft: 37.5%% (linear)");
  bd_test_abs(eval("method-1959.absorption", "reduction", 300 * ft), 0.50, 1e-12, "method-1959.absorption 300 ft: 50%%");
  bd_test_abs(eval("method-1959.absorption", "reduction", 400 * ft), 0.50, 1e-12, "method-1959.absorption 400 ft: held at 50%%");
  bd_test_abs(param("method-1959.loading", "single_axle_kip"), 32, 0, "method-1959.loading single axle 32 kip");
  bd_test_abs(param("method-1959.loading", "lane_kip_per_ft"), 0.64, 0, "method-1959.loading lane 0.64 kip/ft");
  bd_test_abs(param("method-1959.loading", "lane_moment_kip"), 18, 0, "method-1959.loading lane 18 kip (moment)");
  bd_test_abs(param("method-1959.loading", "lanes"), 2, 0, "method-1959.loading 2 lanes");
  bd_test_abs(param("method-1959.loading-hl93", "combine_truck_and_lane"), 1, 0, "method-1959.loading-hl93 truck + lane");
  bd_test_abs(param("method-1959.loading-hl93", "tandem_axle_kip"), 25, 0, "method-1959.loading-hl93 tandem 2 x 25 kip");
}

/* text refused with BD_ERR_RULES at path_part, naming the file (and holding
 * message_part when not NULL). */
static void expect_rules_message(const char *text, const char *path_part,
                                 const char *message_part, const char *what) {
  bd_rules *r = bd_rules_alloc();
  bd_error err;
  bd_error_init(&err);
  bd_status st = bd_rules_parse(r, text, "bad.json", &err);
  bd_test_int(st, BD_ERR_RULES, "rules error status: %s", what);
  bd_test_contains(err.where, path_part, "rules error path: %s", what);
  if (message_part) bd_test_contains(err.message, message_part, "rules error message: %s", what);
  bd_test_contains(err.file, "bad.json", "rules error file: %s", what);
  bd_rules_free(r);
}

static void expect_rules_error(const char *text, const char *path_part, const char *what) {
  expect_rules_message(text, path_part, NULL, what);
}

/* A text longer than its field (provision.h) is refused with the key, the
 * limit and the file, not cut: main cut it silently (get_string).  The '@'
 * of text becomes len characters 'x'. */
static char *filled(const char *text, size_t len) {
  const char *at = strchr(text, '@');
  size_t head = (size_t)(at - text), n = strlen(text) + len;
  char *out = malloc(n);
  memcpy(out, text, head);
  memset(out + head, 'x', len);
  memcpy(out + head + len, at + 1, strlen(at + 1) + 1);
  return out;
}

static void expect_too_long(const char *text, size_t len, const char *path_part,
                            const char *message_part, const char *what) {
  char *t = filled(text, len);
  expect_rules_message(t, path_part, message_part, what);
  free(t);
}

#define PROV(ID, NOTE, REST)                                                              \
  "{\"code\":\"X\",\"edition\":\"1\",\"provisions\":[{\"id\":\"" ID "\",\"clause\":\"c\","    \
  "\"status\":\"verified\",\"quantity\":\"I\",\"applies_to\":\"a\",\"note\":\"" NOTE "\"" REST "}]}"

static void test_too_long(void) {
  expect_too_long(PROV("@", "n", ""), 64, "$.provisions[0]",
                  "\"id\" is longer than 63 characters (got 64)", "id");
  expect_too_long(PROV("x", "@", ""), BD_PROV_NOTE, "$.provisions[0]",
                  "\"note\" is longer than 4095 characters", "note");
  expect_too_long("{\"code\":\"@\",\"edition\":\"1\",\"provisions\":[]}", BD_PROV_TEXT, "$",
                  "\"code\" is longer than 159 characters", "code");
  expect_too_long(PROV("x", "n", ",\"functions\":{\"I\":{\"variable\":\"L\",\"unit\":\"@\","
                               "\"result_unit\":\"1\",\"pieces\":[{\"form\":\"constant\","
                               "\"range\":[0,1]}]}}"),
                  32, "$.provisions[0].functions.I", "\"unit\" is longer than 31", "unit");
  expect_too_long(PROV("x", "n", ",\"functions\":{\"@\":{\"variable\":\"L\",\"unit\":\"m\","
                               "\"result_unit\":\"1\",\"pieces\":[{\"form\":\"constant\","
                               "\"range\":[0,1]}]}}"),
                  48, "$.provisions[0].functions.", "a function name longer than 47", "function name");
  expect_too_long(PROV("x", "n", ",\"parameters\":{\"@\":1}"), 48, "$.provisions[0].parameters.",
                  "a parameter name longer than 47", "parameter name");
  /* the longest text that fits is kept whole */
  char *text = filled(PROV("x", "@", ""), BD_PROV_NOTE - 1);
  bd_rules *r = bd_rules_alloc();
  bd_error err;
  bd_error_init(&err);
  bd_test_int(bd_rules_parse(r, text, "fits.json", &err), BD_OK, "a note of 4095 characters loads");
  const bd_provision *p = bd_rules_find(r, "x");
  bd_test(p && strlen(p->note) == BD_PROV_NOTE - 1, "... and is kept whole");
  bd_rules_free(r);
  free(text);
  /* method-1959.traffic's note (1715 characters, rules/codes/hrb1959.json) was cut at 1023 */
  p = bd_rules_find(R, "method-1959.traffic");
  size_t n = p ? strlen(p->note) : 0;
  bd_test(n > 1023 && strcmp(p->note + n - 29, "the method is not applicable.") == 0,
          "method-1959.traffic's note is whole (%zu characters)", n);
}

static void test_negative(void) {
  expect_rules_error("{\"code\":\"X\",\"edition\":\"1\",\"provisions\":[{\"id\":\"x\",\"clause\":\"c\","
                     "\"status\":\"maybe\",\"quantity\":\"I\",\"applies_to\":\"a\",\"note\":\"n\"}]}",
                     "$.provisions[0]", "bad status");
  expect_rules_error("{\"code\":\"X\",\"edition\":\"1\",\"provisions\":[{\"id\":\"x\",\"clause\":\"c\","
                     "\"status\":\"verified\",\"quantity\":\"I\",\"applies_to\":\"a\",\"note\":\"n\","
                     "\"functions\":{\"I\":{\"variable\":\"L\",\"unit\":\"ft\",\"result_unit\":\"1\","
                     "\"pieces\":[{\"form\":\"cubic\",\"range\":[0,1]}]}}}]}",
                     "$.provisions[0].functions.I.pieces[0]", "unknown form");
  expect_rules_error("{\"code\":\"X\",\"edition\":\"1\",\"provisions\":[{\"clause\":\"c\"}]}",
                     "$.provisions[0]", "missing id");
  expect_rules_error("{\"code\":\"X\",\"edition\":\"1\",\"provisions\":[{\"id\":\"x\",\"clause\":\"c\","
                     "\"status\":\"verified\",\"quantity\":\"I\",\"applies_to\":\"a\",\"note\":\"n\","
                     "\"functions\":{\"I\":{\"variable\":\"L\",\"unit\":\"furlongs per fortnight x\","
                     "\"result_unit\":\"1\",\"pieces\":[{\"form\":\"constant\",\"range\":[0,1]}]}}}]}",
                     "$.provisions[0].functions.I", "unknown unit");
  expect_rules_error("{\"code\":\"X\",\"edition\":\"1\",\"provisions\":[{\"id\":\"x\",\"clause\":\"c\","
                     "\"status\":\"verified\",\"quantity\":\"I\",\"applies_to\":\"a\",\"note\":\"n\","
                     "\"parameters\":{\"k\":\"three\"}}]}",
                     "$.provisions[0].parameters.k", "non-numeric parameter");
  expect_rules_error("{\"code\":\"X\"", "$", "JSON syntax");
}

/* The status of every provision as the re-check of 2026-12-15 left it
 * (verified: code text read; reported: a published implementation, textbook
 * or paper states it; to-verify: not confirmed), and its corrections. */
static void test_status(void) {
  static const struct {
    const char *id, *status;
  } want[] = {
      {"aasho.impact", "verified"},          {"aasho.loaded-length", "to-verify"},
      {"aasho.culvert", "to-verify"},        {"aasho.vehicles", "verified"},
      {"aashto-lrfd.im", "verified"},        {"aashto-lrfd.im-buried", "to-verify"},
      {"aashto-lrfd.hl93", "verified"},      {"en1991-2.lm1-builtin", "verified"},
      {"en1991-2.dphi-fat", "reported"},     {"en1991-2.freq-limits", "verified"},
      {"en1991-2.n0-deflection", "verified"}, {"en1991-2.phi-rail", "verified"},
      {"en1991-1-4.f2", "reported"},         {"en1990-a2.footbridge", "to-verify"},
      {"ohbdc-1983.dla", "to-verify"},       {"chbdc.dla", "to-verify"},
      {"jtg-d60-2015.mu", "verified"},       {"jtg-d60-2015.mu-local", "reported"},
      {"jtg-d60-2015.f", "to-verify"},       {"jra.i-steel", "reported"},
      {"sia-160.phi", "reported"},           {"as5100.dla", "reported"},
      {"bs5400.builtin", "reported"},        {"irc6.impact", "reported"},
      {"irc6.impact-aa70r", "to-verify"},    {"korea.i", "to-verify"},
  };
  for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
    const bd_provision *p = bd_rules_find(R, want[i].id);
    bd_test(p && strcmp(p->status, want[i].status) == 0, "%s is %s (got %s)", want[i].id,
            want[i].status, p ? p->status : "missing");
  }
  /* corrections: dphi_fat reaches 1.00 at D = 6 m (1.30 (1 - 6/26) = 1.0), not 7.8 m */
  bd_test_abs(eval("en1991-2.dphi-fat", "dphi_fat", 6.0), 1.0, 1e-12, "dphi_fat(6 m) = 1.00");
  bd_test_abs(eval("en1991-2.dphi-fat", "dphi_fat", 2.0), 1.20, 1e-12, "dphi_fat(2 m) = 1.20");
  const bd_provision *p = bd_rules_find(R, "en1991-2.dphi-fat");
  bd_test(p && strstr(p->note, "from D = 6.0 m") != NULL, "dphi_fat note: 1.00 from 6.0 m");
  p = bd_rules_find(R, "en1991-1-4.f2");
  bd_test(p && strstr(p->clause, "(F.6)") != NULL, "EN 1991-1-4 F.2 is expression (F.6)");
  p = bd_rules_find(R, "bs5400.builtin");
  bd_test(p && strstr(p->note, "both include an allowance for impact") != NULL,
          "BS 5400: HA and HB both include impact");
  p = bd_rules_find(R, "aasho.impact");
  bd_test(p && strstr(p->clause, "3.8.2.1") != NULL, "AASHO impact: Art. 3.8.2.1");
  /* new rows: IRC:6 208.2 steel 9/(13.5 + L), RC 4.5/(6 + L), constant beyond 45 m */
  bd_test_abs(eval("irc6.impact", "steel", 40.0), 9.0 / 53.5, 1e-12, "IRC:6 steel L = 40 m");
  bd_test_abs(eval("irc6.impact", "steel", 60.0), 0.154, 5e-4, "IRC:6 steel beyond 45 m 0.154");
  bd_test_abs(eval("irc6.impact", "rc", 20.0), 4.5 / 26.0, 1e-12, "IRC:6 RC L = 20 m");
  bd_test_abs(eval("irc6.impact", "rc", 60.0), 0.088, 5e-4, "IRC:6 RC beyond 45 m 0.088");
  bd_test_abs(param("jtg-d60-2015.mu-local", "local"), 0.30, 0, "JTG local loading mu = 0.30");
  bd_test_abs(param("jtg-d60-2015.f", "continuous_f1_coefficient"), 13.616, 0, "JTG f1 13.616");
  bd_test_abs(param("irc6.impact-aa70r", "tracked_short_percent"), 25, 0, "IRC AA tracked 25%%");
  bd_test_abs(eval("korea.i", "i", 40.0), 15.0 / 80.0, 1e-12, "Korea i = 15/(40 + L) at 40 m");
  bd_test_abs(eval("korea.i", "i", 5.0), 0.30, 1e-12, "Korea i capped at 0.3");
}

/* Every provision id in rules/ must be named somewhere in this file. */
static void test_ids_covered(void) {
  FILE *f = fopen("tests/test_rules.c", "rb");
  bd_test(f != NULL, "open tests/test_rules.c (tests run from the source tree)");
  if (!f) return;
  static char src[1 << 17];
  size_t n = fread(src, 1, sizeof src - 1, f);
  src[n] = '\0';
  fclose(f);
  for (size_t i = 0; i < bd_rules_count(R); i++) {
    char quoted[80];
    snprintf(quoted, sizeof quoted, "\"%s\"", bd_rules_get(R, i)->id);
    bd_test(strstr(src, quoted) != NULL, "rule %s is checked by a test", bd_rules_get(R, i)->id);
  }
  for (size_t i = 0; i < bd_rules_file_count(R); i++)
    bd_test(strlen(bd_rules_file_sha256(R, i)) == 64, "sha256 of %s", bd_rules_file_name(R, i));
}

int main(void) {
  gsl_set_error_handler_off();
  bd_rules *r = NULL;
  bd_error err;
  bd_error_init(&err);
  bd_status st = bd_rules_load(BD_SOURCE_DIR "/rules", &r, &err);
  bd_test_int(st, BD_OK, "load rules/ (%s %s)", err.where, err.message);
  if (!r) return bd_test_summary();
  R = r;
  test_aasho();
  test_lrfd();
  test_eurocode();
  test_others();
  test_resonance_rules();
  test_method1959();
  test_negative();
  test_too_long();
  test_status();
  test_ids_covered();
  bd_rules_free(r);
  return bd_test_summary();
}
