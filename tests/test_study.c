/* test_study.c - the study engine (study.h) and the study reader
 * (study_io.h): static extremes both ways, fatigue of one crossing by hand,
 * relative lives, bad entries, and results independent of the threads. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bridgedyn/influence.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/study.h"
#include "bridgedyn/study_io.h"
#include "harness.h"

static const char *write_tmp(const char *name, const char *text) {
  static char path[512];
  snprintf(path, sizeof path, "/tmp/bd-test-study-%ld-%s", (long)getpid(), name);
  FILE *f = fopen(path, "w");
  if (!f) return NULL;
  fputs(text, f);
  fclose(f);
  return path;
}

static bd_study *load_text(const char *name, const char *text, bd_error *err) {
  bd_study *s = NULL;
  const char *p = write_tmp(name, text);
  bd_error_init(err);
  if (!p) return NULL;
  bd_status st = bd_study_load(p, NULL, &s, NULL, err);
  remove(p);
  return st == BD_OK ? s : NULL;
}

typedef struct {
  bd_study_result *r;
  bd_study_speed *sp;
} run_out;

static run_out run(const bd_study *s, int threads) {
  size_t n = bd_study_task_count(s), nsp = bd_study_n_speeds(s);
  run_out o = {calloc(n, sizeof *o.r), calloc(n * nsp + 1, sizeof *o.sp)};
  bd_study_options so = bd_study_options_default();
  so.threads = threads;
  bd_study_run(s, &so, o.r, o.sp);
  bd_study_finish(s, o.r);
  return o;
}

static void run_free(run_out *o) {
  free(o->r);
  free(o->sp);
}

/* One 100 kN axle on a 20 m simple span, moment at midspan: the history is
 * 0 -> P L / 4 -> 0: two reversals of range P L / 4 = 500 kN m, two half
 * cycles (ASTM E1049-85 counts each unclosed reversal as half a cycle) = one
 * cycle; with W = 0.01 m^3 the stress range is 50 MPa on category 71:
 * N = 5e6 (dsigma_D / 50)^5, D = 1 / N. */
static void test_one_axle_by_hand(void) {
  const char *txt =
      "{\"bridges\": [{\"spans\": [\"20 m\"], \"section\": {\"EI\": 7e10, \"mass_per_length\": 2e4}}],"
      " \"vehicles\": [{\"name\": \"axle\", \"model\": \"forces\", \"axles\": [{\"load\": \"100 kN\", \"offset\": 0}],"
      "   \"payload\": \"5 t\"},"
      "  {\"name\": \"two axles\", \"model\": \"forces\", \"axles\": [{\"load\": \"100 kN\", \"offset\": 0},"
      "   {\"load\": \"100 kN\", \"offset\": \"30 m\"}], \"payload\": \"10 t\"}],"
      " \"effects\": [{\"type\": \"moment\", \"span\": 0, \"at\": 0.5, \"section_modulus\": \"0.01 m^3\"},"
      "   {\"type\": \"reaction\", \"support\": 0, \"shear_area\": \"0.002 m^2\"},"
      "   {\"type\": \"hogging\", \"support\": 1, \"section_modulus\": \"0.01 m^3\"},"
      "   {\"type\": \"deflection\", \"span\": 0, \"stress_per_effect\": 1e9}],"
      " \"fatigue\": {\"curve\": \"en1993-1-9.direct.71\", \"reference_life\": 100}}";
  bd_error err;
  bd_study *s = load_text("one-axle.json", txt, &err);
  bd_test(s != NULL, "one-axle study loads (%s: %s)", err.where, err.message);
  if (!s) return;
  run_out o = run(s, 1);
  const bd_study_effect_result *m = &o.r[0].e[0];
  bd_test_int(o.r[0].status, BD_OK, "one-axle task ok (%s)", o.r[0].message);
  bd_test_rel(m->max, 100e3 * 20.0 / 4.0, 1e-9, "max midspan moment = P L / 4 (exact influence line)");
  bd_test_rel(m->cycles, 1.0, 0, "one crossing of one axle: two half cycles");
  bd_test_rel(m->max_range, 50e6, 1e-9, "stress range = P L / 4 / W = 50 MPa");
  double sD = pow(0.4, 1.0 / 3.0) * 71e6;
  bd_test_rel(m->damage, 1.0 / (5e6 * pow(sD / 50e6, 5)), 1e-9, "damage = 1 / N(50 MPa) on category 71");
  bd_test_rel(o.r[0].e[1].max, 100e3, 1e-9, "reaction at support 0: the whole axle load");
  bd_test(!o.r[0].e[2].applicable, "hogging at support 1 of a simple span: not applicable");
  bd_test_rel(o.r[0].e[3].max, 100e3 * 8000.0 / (48.0 * 7e10), 1e-9,
              "midspan deflection = P L^3 / (48 EI)");
  /* two axles 30 m apart never share the 20 m span: four reversals of 500 kN m
   * -> two cycles; D = 2 x one axle; same payload: 10 t / 5 t */
  const bd_study_effect_result *m2 = &o.r[1].e[0];
  bd_test_rel(m2->cycles, 2.0, 0, "two separate axles: two cycles");
  bd_test_rel(m2->damage, 2.0 * m->damage, 1e-9, "two separate axles: twice the damage");
  bd_test_rel(m2->life_count, 0.5, 1e-9, "life, same number of vehicles = D_ref / D = 0.5");
  bd_test_rel(m2->life_payload, 1.0, 1e-9, "life, same payload = 0.5 x 10 t / 5 t = 1");
  bd_test_rel(m2->ratio, 1.0, 1e-12, "static ratio of the two-axle vehicle = 1 (one axle at a time)");
  bd_test_rel(o.r[0].e[0].ratio, 1.0, 0, "the reference's own ratio is 1");
  run_out o2 = run(s, 2);
  int same = 1;
  for (size_t t = 0; t < bd_study_task_count(s); t++)
    same &= memcmp(&o.r[t], &o2.r[t], sizeof o.r[t]) == 0;
  bd_test(same, "results identical (bytes) with 1 and 2 threads");
  run_free(&o2);
  run_free(&o);
  bd_study_free(s);
}

/* Unequal spans: the backward direction is a different set of positions;
 * the study's extreme is the larger of the two. */
static void test_both_directions(void) {
  const char *txt =
      "{\"bridges\": [{\"name\": \"12 + 30 m\", \"spans\": [\"12 m\", \"30 m\"], "
      "   \"section\": {\"EI\": 7e10, \"mass_per_length\": 2e4}}],"
      " \"vehicles\": [{\"name\": \"asym\", \"model\": \"forces\", \"axles\": [{\"load\": \"50 kN\", \"offset\": 0},"
      "   {\"load\": \"200 kN\", \"offset\": \"4 m\"}]}],"
      " \"effects\": [{\"type\": \"hogging\", \"support\": 1}, {\"type\": \"shear\", \"support\": 1}]}";
  bd_error err;
  bd_study *s = load_text("both-ways.json", txt, &err);
  bd_test(s != NULL, "two-way study loads (%s: %s)", err.where, err.message);
  if (!s) return;
  run_out o = run(s, 1);
  const bd_bridge *b = &s->bridges[0].bridge;
  double x = bd_bridge_support_x(b, 1);
  bd_influence *il = NULL;
  bd_influence_alloc(b, BD_RESP_MOMENT, &x, 1, 0, &il, &err);
  double F[2] = {50e3, 200e3}, off[2] = {0, 4}, Fb[2] = {200e3, 50e3}, offb[2] = {0, 4};
  bd_extreme fw = bd_influence_extreme(il, 0, F, off, 2, 0);
  bd_extreme bw = bd_influence_extreme(il, 0, Fb, offb, 2, 0);
  bd_influence_free(il);
  const bd_study_effect_result *h = &o.r[0].e[0];
  bd_test_rel(h->min, fmin(fw.min, bw.min), 1e-6, "hogging = the more negative of both directions");
  bd_test_rel(h->governing, h->min, 0, "hogging governs by its minimum");
  bd_test(fw.min != bw.min, "the two directions differ on unequal spans (%g vs %g)", fw.min, bw.min);
  bd_test_int(h->dir_min, bw.min < fw.min ? -1 : 1, "direction of the hogging extreme recorded");
  const bd_study_effect_result *v = &o.r[0].e[1];
  bd_test(fabs(v->governing) >= fabs(v->max) && fabs(v->governing) >= fabs(v->min),
          "shear governs by the larger magnitude");
  run_free(&o);
  bd_study_free(s);
}

/* One bad bridge and one bad vehicle: both reported with their study paths,
 * the other tasks computed. */
static void test_bad_entries(void) {
  const char *txt =
      "{\"bridges\": [{\"spans\": [\"20 m\"], \"section\": {\"EI\": 7e10, \"mass_per_length\": 2e4}},"
      "   {\"spans\": [\"-12.5 m\"], \"section\": {\"EI\": 7e10, \"mass_per_length\": 2e4}}],"
      " \"vehicles\": [{\"id\": \"truck5-40t\"}, {\"id\": \"truck9\"}, {\"id\": \"truck5-44t\"}],"
      " \"effects\": [{\"type\": \"moment\", \"span\": 0}]}";
  bd_error err;
  bd_study *s = load_text("bad-entries.json", txt, &err);
  bd_test(s != NULL, "study with bad entries still loads (%s: %s)", err.where, err.message);
  if (!s) return;
  bd_test_int((long)bd_study_failed_entries(s), 2, "two failed entries");
  bd_test(s->bridges[1].failed, "the negative span is failed");
  bd_test_contains(s->bridges[1].error.where, "$.bridges[1].spans[0]", "bad bridge path %s",
                   s->bridges[1].error.where);
  bd_test_contains(s->bridges[1].error.message, "-12.5 m", "bad bridge message gives the value");
  bd_test(s->vehicles[1].failed, "the unknown library id is failed");
  bd_test_contains(s->vehicles[1].error.where, "$.vehicles[1].id", "bad vehicle path %s",
                   s->vehicles[1].error.where);
  run_out o = run(s, 1);
  bd_test_int(o.r[0].status, BD_OK, "bridge 0 x vehicle 0 computed");
  bd_test_int(o.r[2].status, BD_OK, "bridge 0 x vehicle 2 computed");
  bd_test_int(o.r[1].status, BD_ERR_INPUT, "bridge 0 x bad vehicle: failed");
  bd_test_int(o.r[3].status, BD_ERR_INPUT, "bad bridge x vehicle 0: failed");
  bd_test_contains(o.r[3].message, "$.bridges[1]", "failed task names the entry");
  /* [GonzalezSchmidt2017] section 3.3: the 44 t configuration is more aggressive */
  bd_test(o.r[2].e[0].ratio > 1.05, "44 t over 40 t: moment ratio %g > 1.05", o.r[2].e[0].ratio);
  run_free(&o);
  bd_study_free(s);
}

static void test_load_errors(void) {
  bd_error err;
  bd_study *s = load_text("bad-effect.json",
                          "{\"bridges\": [{\"spans\": [10], \"section\": {\"EI\": 1e9, \"mass_per_length\": 1e3}}],"
                          " \"vehicles\": [{\"id\": \"truck5-40t\"}], \"effects\": [{\"type\": \"torque\"}]}",
                          &err);
  bd_test(s == NULL, "unknown effect type rejected");
  bd_test_int(err.code, BD_ERR_INPUT, "unknown effect type: input error");
  bd_test_contains(err.where, "$.effects[0].type", "unknown effect type: path %s", err.where);
  s = load_text("bad-curve.json",
                "{\"bridges\": [{\"spans\": [10], \"section\": {\"EI\": 1e9, \"mass_per_length\": 1e3}}],"
                " \"vehicles\": [{\"id\": \"truck5-40t\"}], \"effects\": [{\"type\": \"moment\", "
                "\"section_modulus\": 0.01}], \"fatigue\": {\"curve\": \"en1993-1-9.direct.72\"}}",
                &err);
  bd_test(s == NULL, "unknown S-N curve rejected");
  bd_test_contains(err.where, "$.fatigue.curve", "unknown curve: path %s", err.where);
  bd_test_contains(err.message, "en1993-1-9.direct.72", "unknown curve named");
  s = load_text("bad-speeds.json",
                "{\"bridges\": [{\"spans\": [10], \"section\": {\"EI\": 1e9, \"mass_per_length\": 1e3}}],"
                " \"vehicles\": [{\"id\": \"truck5-40t\"}], \"effects\": [{\"type\": \"moment\"}],"
                " \"dynamic\": {\"method\": \"forces\", \"speeds\": [\"-3 m/s\"]}}",
                &err);
  bd_test(s == NULL, "negative speed rejected");
  bd_test_contains(err.where, "$.dynamic.speeds", "negative speed: path %s", err.where);
  s = load_text("bad-family.json",
                "{\"bridges\": [{\"family\": {\"spans\": [10, 20], \"section\": {\"EI\": 1e9, "
                "\"mass_per_length\": 1e3}, \"slab_depth_ratio\": 0.05}}],"
                " \"vehicles\": [{\"id\": \"truck5-40t\"}], \"effects\": [{\"type\": \"moment\"}]}",
                &err);
  bd_test(s != NULL && s->n_bridges == 1 && s->bridges[0].failed,
          "family with a depth ratio on a direct section: one failed entry");
  if (s)
    bd_test_contains(s->bridges[0].error.where, "$.bridges[0].family.slab_depth_ratio",
                     "bad family: path %s", s->bridges[0].error.where);
  bd_study_free(s);
}

/* Family expansion: spans x n_spans, slab depth L / 20 (EI ~ L^3). */
static void test_family(void) {
  bd_error err;
  bd_study *s = load_text("family.json",
                          "{\"bridges\": [{\"family\": {\"spans\": {\"from\": \"10 m\", \"to\": \"30 m\", "
                          "\"step\": \"10 m\"}, \"n_spans\": [1, 2], \"section\": {\"type\": \"slab\", "
                          "\"width\": \"15 m\", \"depth\": \"1 m\", \"E\": \"35 GPa\", \"density\": 2500}, "
                          "\"slab_depth_ratio\": 0.05}}],"
                          " \"vehicles\": [{\"id\": \"truck5-40t\"}], \"effects\": [{\"type\": \"moment\"}]}",
                          &err);
  bd_test(s != NULL, "family loads (%s: %s)", err.where, err.message);
  if (!s) return;
  bd_test_int((long)s->n_bridges, 6, "3 spans x 2 layouts = 6 bridges");
  bd_test_int((long)s->bridges[4].bridge.n_spans, 2, "bridge 4 has two spans");
  double ei10 = s->bridges[0].bridge.segment[0].EI, ei20 = s->bridges[1].bridge.segment[0].EI;
  bd_test_rel(ei20 / ei10, 8.0, 1e-12, "depth L/20: EI(20 m) / EI(10 m) = 2^3");
  bd_test_rel(ei10, 35e9 * 15.0 * pow(0.5, 3) / 12.0, 1e-12, "EI of the 10 m slab (15 m x 0.5 m)");
  bd_study_free(s);
}

/* The moving-force history at a crawl speed gives the static damage (DAF ~ 1);
 * at a speed the response amplifies, more. */
static void test_dynamic_history(void) {
#define HIST_FMT \
      "{\"bridges\": [{\"spans\": [\"20 m\"], \"section\": {\"EI\": 7e10, \"mass_per_length\": 2e4}}]," \
      " \"vehicles\": [{\"name\": \"axle\", \"model\": \"forces\", \"axles\": [{\"load\": \"100 kN\", \"offset\": 0}]}]," \
      " \"effects\": [{\"type\": \"moment\", \"span\": 0, \"section_modulus\": \"0.01 m^3\"}," \
      "   {\"type\": \"reaction\", \"support\": 0, \"shear_area\": \"0.002 m^2\"}]," \
      " \"fatigue\": {\"curve\": \"en1993-1-9.direct.71\"%s}, \"analysis\": {\"modes\": 5}}"
  char txt[1200];
  snprintf(txt, sizeof txt, HIST_FMT, "");
  bd_error err;
  bd_study *st = load_text("hist-static.json", txt, &err);
  snprintf(txt, sizeof txt, HIST_FMT, ", \"history\": \"moving_forces\", \"speed\": \"0.5 m/s\"");
  bd_study *dy = load_text("hist-slow.json", txt, &err);
  bd_test(st && dy, "static and dynamic-history studies load (%s: %s)", err.where, err.message);
  snprintf(txt, sizeof txt, HIST_FMT, ", \"history\": \"moving_forces\", \"speed\": \"100 km/h\"");
  bd_study *fast = load_text("hist-fast.json", txt, &err);
  if (st && dy && fast) {
    run_out a = run(st, 1), b = run(dy, 1), c = run(fast, 1);
    bd_test_int(b.r[0].status, BD_OK, "dynamic history task ok (%s)", b.r[0].message);
    bd_test_rel(b.r[0].e[0].max_range, a.r[0].e[0].max_range, 2e-3,
                "crawl speed: moving-force stress range = static (moment)");
    bd_test_rel(b.r[0].e[0].damage, a.r[0].e[0].damage, 1e-2, "crawl speed: damage = static (moment)");
    bd_test_rel(b.r[0].e[1].max_range, a.r[0].e[1].max_range, 2e-3,
                "crawl speed: stress range = static (reaction)");
    bd_test(c.r[0].e[0].max_range > a.r[0].e[0].max_range,
            "100 km/h: the dynamic range exceeds the static one (%g > %g)", c.r[0].e[0].max_range,
            a.r[0].e[0].max_range);
    run_free(&a);
    run_free(&b);
    run_free(&c);
  }
  bd_study_free(st);
  bd_study_free(dy);
  bd_study_free(fast);
  snprintf(txt, sizeof txt,
           "{\"bridges\": [{\"spans\": [20], \"section\": {\"EI\": 7e10, \"mass_per_length\": 2e4}}],"
           " \"vehicles\": [{\"id\": \"truck5-40t\"}], \"effects\": [{\"type\": \"shear\", "
           "\"support\": 0, \"shear_area\": 0.01}], \"fatigue\": {\"curve\": \"en1993-1-9.direct.71\", "
           "\"history\": \"moving_forces\", \"speed\": 20}}");
  bd_study *bad = load_text("hist-shear.json", txt, &err);
  bd_test(bad == NULL, "moving-force history of a shear effect rejected");
  bd_test_contains(err.where, "$.effects[0]", "shear history: path %s", err.where);
  bd_study_free(bad);
}

/* The modes count of a study without analysis.modes (bd_study_modes_params). */
static size_t study_modes(const bd_study *s) {
  bd_modes_params mp;
  bd_error err;
  bd_error_init(&err);
  if (bd_study_modes_params(s, &s->bridges[0].bridge, &mp, &err) != BD_OK) return 0;
  return mp.n_modes;
}

#define DEFAULT_MODES_FMT \
  "{\"bridges\": [{\"spans\": [\"%s\"], \"section\": {\"EI\": %s, \"mass_per_length\": 2e4}," \
  "   \"damping_ratio\": 0.02}]," \
  " \"vehicles\": [{\"name\": \"axle\", \"model\": \"forces\", \"axles\": [{\"load\": \"100 kN\", \"offset\": 0}]}," \
  "  {\"name\": \"quarter car\", \"model\": \"quarter_car\", \"sprung_mass\": \"10 t\"," \
  "   \"unsprung_mass\": \"1 t\", \"suspension_stiffness\": \"1e6 N/m\", \"tyre_stiffness\": \"1e7 N/m\"," \
  "   \"suspension_damping\": \"1e4 N*s/m\"}]," \
  " \"effects\": [{\"type\": \"moment\", \"span\": 0, \"section_modulus\": \"0.01 m^3\"}], \"static\": false%s," \
  " \"analysis\": {\"convergence_check\": false}}"

/* Without analysis.modes a study keeps, on each bridge, the largest count of
 * `simulate`'s rule (sim.h) over the crossings it runs.  A quarter car with
 * a 16.7 Hz axle hop (f_limit 33 Hz: 4 modes of the 40 m span, 1.84-29.4
 * Hz) listed after constant forces (3 modes, the least per span): the
 * interaction keeps 4 and gives the DAmF of bd_sim_run with the quarter
 * car's own count to the last digit (the same model and modes), not the one
 * of the 3 modes that the study's placeholder of constant forces gave.  Run
 * as moving forces the car has no vehicle frequency: 3 modes.  The fatigue
 * history counts at its own speed: 250 m/s on a soft 10 m span (modes 1.11,
 * 4.44, 10.0, 17.8, 27.8 Hz; f_limit = 2 v / (2 L) = 25 Hz) keeps 4, where the
 * placeholder's 10 m/s kept 3. */
static void test_default_modes(void) {
  char txt[2000];
  snprintf(txt, sizeof txt, DEFAULT_MODES_FMT, "40 m", "7e10",
           ", \"dynamic\": {\"method\": \"interaction\", \"speeds\": [\"20 m/s\", \"30 m/s\"]}");
  bd_error err;
  bd_study *s = load_text("default-modes.json", txt, &err);
  bd_test(s != NULL, "default-modes study loads (%s: %s)", err.where, err.message);
  if (!s) return;
  const bd_bridge *b = &s->bridges[0].bridge;
  bd_model *md = malloc(sizeof *md);
  bd_study_crossing_model(s, b, &s->vehicles[1], 0, md); /* the interaction task's model */
  bd_modes_params mp = bd_sim_modes_params(md);
  size_t n_placeholder = bd_sim_modes_params_for(s->dyn, b).n_modes;
  bd_test_int((int)mp.n_modes, 4, "simulate's rule for the quarter car: 4 modes");
  bd_test_int((int)n_placeholder, 3, "the placeholder's count: 3 modes");
  bd_test_int((int)study_modes(s), 4, "the interaction study: the largest count, 4 modes");
  bd_study_result r;
  bd_study_speed sp[2];
  bd_sim_speed out[2];
  bd_sim_summary sum;
  bd_sim_options so = bd_sim_options_default();
  so.threads = 1;
  so.response = bd_sim_response_params(md);
  bd_modes *m = NULL;
  bd_status st = bd_modes_solve(b, &mp, &m, &err);
  if (st == BD_OK) st = bd_sim_run(md, m, &so, out, &sum, &err);
  bd_test_int(st, BD_OK, "bd_sim_run of the quarter car (%s)", err.message);
  bd_study_task_run(s, 1, &r, sp);
  bd_test_int(r.status, BD_OK, "study task of the quarter car (%s)", r.message);
  for (size_t k = 0; st == BD_OK && k < 2; k++)
    bd_test_rel(sp[k].daf_moment, out[k].daf_moment.mean, 1e-12,
                "%.0f m/s: the study's DAmF %.9f = simulate's %.9f (its own 4 modes)", out[k].speed,
                sp[k].daf_moment, out[k].daf_moment.mean);
  bd_modes_free(m);
  m = NULL;
  mp.n_modes = n_placeholder;
  if (st == BD_OK) st = bd_modes_solve(b, &mp, &m, &err);
  if (st == BD_OK) st = bd_sim_run(md, m, &so, out, &sum, &err);
  bd_test(st == BD_OK && fabs(out[1].daf_moment.mean - sp[1].daf_moment) > 1e-9,
          "with the placeholder's 3 modes the DAmF differs (%.9f vs %.9f)", out[1].daf_moment.mean,
          sp[1].daf_moment);
  bd_modes_free(m);
  free(md);
  bd_study_free(s);
  snprintf(txt, sizeof txt, DEFAULT_MODES_FMT, "40 m", "7e10",
           ", \"dynamic\": {\"method\": \"forces\", \"speeds\": [\"20 m/s\", \"30 m/s\"]}");
  s = load_text("default-modes-forces.json", txt, &err);
  bd_test(s && study_modes(s) == 3, "the same vehicles as moving forces: 3 modes (%zu)",
          s ? study_modes(s) : 0);
  bd_study_free(s);
  snprintf(txt, sizeof txt, DEFAULT_MODES_FMT, "10 m", "1e8",
           ", \"fatigue\": {\"curve\": \"en1993-1-9.direct.71\", \"history\": \"moving_forces\","
           " \"speed\": \"250 m/s\"}");
  s = load_text("default-modes-fatigue.json", txt, &err);
  bd_test(s != NULL, "fatigue study loads (%s: %s)", err.where, err.message);
  if (s) {
    bd_test_int((int)bd_sim_modes_params_for(s->dyn, &s->bridges[0].bridge).n_modes, 3,
                "the placeholder's 10 m/s on the soft 10 m span: 3 modes");
    bd_test_int((int)study_modes(s), 4, "the fatigue history at 250 m/s: 4 modes");
  }
  bd_study_free(s);
}

int main(void) {
  test_default_modes();
  test_dynamic_history();
  test_one_axle_by_hand();
  test_both_directions();
  test_bad_entries();
  test_load_errors();
  test_family();
  return bd_test_summary();
}
