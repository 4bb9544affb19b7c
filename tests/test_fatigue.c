/* test_fatigue.c - rainflow counting, S-N curves of rules/fatigue, Miner's
 * sum, and the EN 1991-2 fatigue vehicles of rules/vehicles. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/fatigue.h"
#include "bridgedyn/fatigue_io.h"
#include "bridgedyn/rules.h"
#include "bridgedyn/vehicle.h"
#include "bridgedyn/vehicle_io.h"
#include "harness.h"

/* Total count of cycles of range r in the list. */
static double count_range(const bd_cycle *c, size_t n, double r) {
  double k = 0.0;
  for (size_t i = 0; i < n; i++)
    if (fabs(c[i].range - r) < 1e-12) k += c[i].count;
  return k;
}

/* ASTM E1049-85 section 5.4.4, Fig. 6 and Table 4 (the worked example of the
 * standard; V-tag of [GonzalezSchmidt2017] section 3: rainflow per E1049). */
static void test_astm_example(void) {
  const double x[] = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
  double work[18];
  bd_cycle c[9];
  size_t n = bd_rainflow(x, 9, work, c);
  bd_test_abs(count_range(c, n, 3), 0.5, 0, "ASTM E1049 example: range 3 counts 0.5");
  bd_test_abs(count_range(c, n, 4), 1.5, 0, "ASTM E1049 example: range 4 counts 1.5");
  bd_test_abs(count_range(c, n, 6), 0.5, 0, "ASTM E1049 example: range 6 counts 0.5");
  bd_test_abs(count_range(c, n, 8), 1.0, 0, "ASTM E1049 example: range 8 counts 1.0");
  bd_test_abs(count_range(c, n, 9), 0.5, 0, "ASTM E1049 example: range 9 counts 0.5");
  double total = 0.0;
  for (size_t i = 0; i < n; i++) total += c[i].count;
  bd_test_abs(total, 4.0, 0, "ASTM E1049 example: 4 cycles in all");
  /* the full cycle of range 4 is (-1, 3): mean 1 */
  int found = 0;
  for (size_t i = 0; i < n; i++)
    if (c[i].count == 1.0 && c[i].range == 4.0) found = c[i].mean == 1.0;
  bd_test(found, "ASTM E1049 example: the full cycle of range 4 has mean 1");

  /* the same history with points on monotone runs and plateaus added */
  const double y[] = {-2, 0, 1, 1, -3, 5, 2, -1, 3, 3, -4, 4, -2};
  double tp[13], w2[26];
  bd_cycle c2[13];
  bd_test_int((long)bd_rainflow_turning_points(y, 13, tp), 9, "turning points of the padded history");
  size_t n2 = bd_rainflow(y, 13, w2, c2);
  bd_test_abs(count_range(c2, n2, 4), 1.5, 0, "padded history: range 4 still counts 1.5");
  bd_test_int((long)bd_rainflow(y, 1, w2, c2), 0, "one point: no cycle");
}

static void test_curves(const bd_sn_set *s) {
  const char *cats[] = {"160", "140", "125", "112", "100", "90", "80",
                        "71",  "63",  "56",  "50",  "45",  "40", "36"};
  for (size_t k = 0; k < sizeof cats / sizeof cats[0]; k++) {
    char id[64];
    snprintf(id, sizeof id, "en1993-1-9.direct.%s", cats[k]);
    const bd_sn_curve *c = bd_sn_find(s, id);
    bd_test(c != NULL, "curve %s in rules/fatigue", id);
    if (!c) continue;
    double dc = atof(cats[k]) * 1e6;
    /* the definition of the detail category: dsigma_C at 2e6 cycles */
    bd_test_rel(bd_sn_cycles(c, dc), 2e6, 1e-12, "%s: N(dsigma_C) = 2e6", id);
    bd_test_rel(bd_sn_stress(c, 2e6), dc, 1e-12, "%s: dsigma(2e6) = dsigma_C", id);
  }
  const bd_sn_curve *c = bd_sn_find(s, "en1993-1-9.direct.71");
  if (!c) return;
  /* dsigma_D = (2/5)^(1/3) dsigma_C at 5e6, dsigma_L = (5/100)^(1/5) dsigma_D at 1e8 */
  double sD = pow(0.4, 1.0 / 3.0) * 71e6, sL = pow(0.05, 0.2) * sD;
  bd_test_rel(c->threshold, sD, 1e-12, "EN 71: threshold = dsigma_D = 0.737 dsigma_C");
  bd_test_rel(bd_sn_cycles(c, sD), 5e6, 1e-12, "EN 71: N(dsigma_D) = 5e6");
  bd_test_rel(bd_sn_cycles(c, 0.9 * sD), 5e6 * pow(1 / 0.9, 5), 1e-12, "EN 71: slope 5 below dsigma_D");
  bd_test_rel(bd_sn_cycles(c, sL * 1.000001), 1e8 / pow(1.000001, 5), 1e-9, "EN 71: N just above dsigma_L");
  bd_test(isinf(bd_sn_cycles(c, 0.99 * sL)), "EN 71: below the cut-off no damage");
  bd_test_rel(bd_sn_stress(c, 1e9), sL, 1e-12, "EN 71: stress beyond 1e8 cycles = dsigma_L");
  bd_test_rel(bd_sn_cycles(c, 2 * 71e6), 2e6 / 8, 1e-12, "EN 71: slope 3 above dsigma_C");
  /* AASHTO LRFD: N = A / dsigma^3, A in ksi^3 (1 ksi = 6894757.293 Pa) */
  const bd_sn_curve *a = bd_sn_find(s, "aashto-lrfd.fatigue.C");
  bd_test(a != NULL, "curve aashto-lrfd.fatigue.C in rules/fatigue");
  if (a) {
    double ksi = 6894757.293168361;
    bd_test_rel(bd_sn_cycles(a, 10 * ksi), 44e8 / 1000, 1e-9, "AASHTO C: N(10 ksi) = A / 10^3");
    bd_test_rel(bd_sn_cycles(a, 2 * ksi), 44e8 / 8, 1e-9, "AASHTO C: slope 3 continues below the CAFT");
    bd_test_rel(a->threshold, 10 * ksi, 1e-9, "AASHTO C: CAFT 10 ksi");
  }
  bd_test(bd_sn_find(s, "aashto-lrfd.fatigue.E'") != NULL, "curve aashto-lrfd.fatigue.E' found");
}

static void test_miner(const bd_sn_set *s) {
  const bd_sn_curve *c = bd_sn_find(s, "en1993-1-9.direct.80");
  if (!c) return;
  /* constant amplitude: D = n / N exactly */
  bd_cycle one = {100e6, 0.0, 1.0};
  double N = bd_sn_cycles(c, 100e6);
  bd_test_rel(bd_sn_damage(c, &one, 1, 1.0) * N, 1.0, 1e-14, "constant amplitude: D = n / N");
  bd_test_rel(N, 2e6 * pow(0.8, 3), 1e-12, "N(100 MPa) on category 80 = 2e6 (80/100)^3");
  /* two-level block by hand: 1000 cycles at 120 MPa, 5000 half+half at 50 MPa
   * (50 MPa < dsigma_D = 58.9 MPa: slope 5 from (dsigma_D, 5e6)) */
  bd_cycle blk[3] = {{120.0, 0.0, 1000.0}, {50.0, 10.0, 2500.0}, {50.0, -10.0, 2500.0}};
  double sD = pow(0.4, 1.0 / 3.0) * 80e6;
  double hand = 1000.0 / (2e6 * pow(80.0 / 120.0, 3)) + 5000.0 / (5e6 * pow(sD / 50e6, 5));
  bd_test_rel(bd_sn_damage(c, blk, 3, 1e6), hand, 1e-12, "two-level block = hand sum (scale 1 MPa)");
  /* invalid curve */
  bd_sn_curve bad = *c;
  bad.n_end[0] = 1e6;
  bd_error err;
  bd_error_init(&err);
  bd_test_int(bd_sn_check(&bad, "$.x", &err), BD_ERR_RULES, "segment ending before N_ref rejected");
}

static void test_bad_rules(void) {
  bd_sn_set *s = bd_sn_alloc();
  bd_error err;
  bd_error_init(&err);
  const char *txt =
      "{\"code\":\"X\",\"edition\":\"1\",\"families\":[{\"id\":\"x\",\"clause\":\"1\","
      "\"status\":\"maybe\",\"note\":\"n\",\"reference_cycles\":2e6,"
      "\"segments\":[{\"slope\":3}],\"beyond_last\":\"continue\","
      "\"categories\":[{\"name\":\"1\",\"stress_range\":\"1 MPa\"}]}]}";
  bd_test_int(bd_sn_parse(s, txt, "bad.json", &err), BD_ERR_RULES, "bad status rejected");
  bd_test_contains(err.where, "$.families[0]", "bad status: path %s", err.where);
  bd_error_init(&err);
  const char *txt2 =
      "{\"code\":\"X\",\"edition\":\"1\",\"families\":[{\"id\":\"x\",\"clause\":\"1\","
      "\"status\":\"reported\",\"note\":\"n\",\"reference_cycles\":2e6,"
      "\"segments\":[{\"slope\":3}],\"beyond_last\":\"continue\","
      "\"categories\":[{\"name\":\"1\",\"stress_range\":\"1 m\"}]}]}";
  bd_test_int(bd_sn_parse(s, txt2, "bad.json", &err), BD_ERR_RULES, "stress with a length unit rejected");
  bd_test_contains(err.where, "$.families[0].categories[0].stress_range", "bad unit: path %s",
                   err.where);
  bd_test_contains(err.file, "bad.json", "bad unit: file %s", err.file);
  /* a text longer than its field is refused, not cut (main cut "to-verify-x..." to 15
   * characters and an id silently) */
  bd_error_init(&err);
  const char *txt3 =
      "{\"code\":\"X\",\"edition\":\"1\",\"families\":[{\"id\":\"x\",\"clause\":\"1\","
      "\"status\":\"reported\",\"note\":\"n\",\"reference_cycles\":2e6,"
      "\"segments\":[{\"slope\":3}],\"beyond_last\":\"continue\",\"stress_unit\":"
      "\"megapascals-and-a-very-long-name\","
      "\"categories\":[{\"name\":\"1\",\"stress_range\":\"1 MPa\"}]}]}";
  bd_test_int(bd_sn_parse(s, txt3, "bad.json", &err), BD_ERR_RULES, "a too long stress_unit");
  bd_test_contains(err.message, "\"stress_unit\" is longer than 31 characters (got 32)",
                   "too long: message %s", err.message);
  bd_test_contains(err.where, "$.families[0]", "too long: path %s", err.where);
  bd_sn_free(s);
}

/* The static library vehicles (status to-verify): EN 1991-2 FLM3 / FLM4 and
 * the CSA S6 CL-625 truck (50 + 125 + 125 + 175 + 150 kN over 18.0 m):
 * totals and first-to-last axle distances of the files. */
static void test_flm_vehicles(void) {
  struct {
    const char *id;
    size_t n;
    double total_kN, length;
  } cases[] = {{"flm3-en1991-2", 4, 480, 8.4},   {"flm4-1-en1991-2", 2, 200, 4.5},
               {"flm4-2-en1991-2", 3, 310, 5.5}, {"flm4-3-en1991-2", 5, 490, 11.0},
               {"flm4-4-en1991-2", 4, 390, 11.2}, {"flm4-5-en1991-2", 5, 450, 14.1},
               {"cl625-csa-s6", 5, 625, 18.0}};
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    char path[1200], name[128];
    snprintf(path, sizeof path, "%s/vehicles/%s.json", bd_rules_default_dir(), cases[k].id);
    bd_vehicle v;
    bd_error err;
    bd_error_init(&err);
    bd_status st = bd_vehicle_io_load(path, &v, name, sizeof name, &err);
    bd_test_int(st, BD_OK, "%s loads (%s %s)", cases[k].id, err.where, err.message);
    if (st != BD_OK) continue;
    double tot = 0.0;
    for (size_t j = 0; j < v.n_axles; j++) tot += v.static_load[j];
    bd_test_int((long)v.n_bodies, 0, "%s: constant forces (no bodies)", cases[k].id);
    bd_test_int((long)v.n_axles, (long)cases[k].n, "%s: axles", cases[k].id);
    bd_test_rel(tot, cases[k].total_kN * 1e3, 1e-12, "%s: total load", cases[k].id);
    bd_test_rel(v.axle[v.n_axles - 1].x, cases[k].length, 1e-12, "%s: first to last axle", cases[k].id);
  }
}

int main(void) {
  test_astm_example();
  bd_sn_set *s = NULL;
  bd_error err;
  bd_error_init(&err);
  bd_status st = bd_sn_load(bd_rules_default_dir(), &s, &err);
  bd_test_int(st, BD_OK, "rules/fatigue loads (%s: %s: %s)", err.file, err.where, err.message);
  if (st == BD_OK) {
    bd_test(bd_sn_count(s) >= 24, "%zu curves (14 + 2 EN, 8 AASHTO)", bd_sn_count(s));
    bd_test_int((long)bd_sn_file_count(s), 2, "two S-N files");
    test_curves(s);
    test_miner(s);
  }
  bd_sn_free(s);
  test_bad_rules();
  test_flm_vehicles();
  return bd_test_summary();
}
