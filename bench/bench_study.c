/* bench_study.c - timings of `study` (not a test).
 *
 *   ./build/bench_study [bridges] [threads]
 *
 * (a) static + fatigue: `bridges` bridges (default 1000: a family of simple
 *     and two-span slabs, spans 10-59.9 m) x 6 vehicles (the four 2+3 trucks,
 *     FLM3, FLM4 lorry 3) x 4 effects (moment at mid-span 1, shear at
 *     supports 0 and 1, hogging at support 1), EN 1993-1-9 category 71,
 *     the default position step L/500; wall time of bd_study_run.
 * (b) interaction: the 15 m slab of examples/truck5-slab15-iso-a.json, the
 *     40 t library truck, class A road, 5 profiles x 7 speeds, 10 modes, on
 *     one thread: crossings per second of the study task against bd_sim_run
 *     on the same model (what `simulate` runs), alternated, best of three.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bridgedyn/input.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/study.h"
#include "bridgedyn/study_io.h"

#include "bench_clock.h"

static const char *write_study(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  if (!f) return NULL;
  fputs(text, f);
  fclose(f);
  return path;
}

static bd_study *load(const char *path, bd_error *err) {
  bd_study *s = NULL;
  bd_error_init(err);
  if (bd_study_load(path, NULL, &s, NULL, err) != BD_OK) {
    fprintf(stderr, "bench_study: %s: %s\n", err->where, err->message);
    return NULL;
  }
  return s;
}

static int bench_static(long bridges, int threads) {
  char text[4096], path[256];
  long per = bridges / 2 > 0 ? bridges / 2 : 1;
  snprintf(text, sizeof text,
           "{\"name\": \"bench\", \"bridges\": [{\"family\": {\"spans\": {\"from\": \"10 m\", \"to\": "
           "\"%.6f m\", \"step\": \"0.1 m\"}, \"n_spans\": [1, 2], \"section\": {\"type\": \"slab\", "
           "\"width\": \"15 m\", \"depth\": \"1 m\", \"E\": \"35 GPa\", \"density\": 2500}, "
           "\"slab_depth_ratio\": 0.05, \"damping_ratio\": 0.03}}],"
           " \"vehicles\": [{\"id\": \"truck5-40t\", \"payload\": \"26 t\"}, {\"id\": \"truck5-38t\", "
           "\"payload\": \"24 t\"}, {\"id\": \"truck5-41t\", \"payload\": \"27 t\"}, {\"id\": "
           "\"truck5-44t\", \"payload\": \"30 t\"}, {\"id\": \"flm3-en1991-2\"}, {\"id\": "
           "\"flm4-3-en1991-2\"}],"
           " \"effects\": [{\"type\": \"moment\", \"span\": 0}, {\"type\": \"shear\", \"support\": 0},"
           " {\"type\": \"shear\", \"support\": 1}, {\"type\": \"hogging\", \"support\": 1}],"
           " \"fatigue\": {\"curve\": \"en1993-1-9.direct.71\", \"reference_stress_range\": \"60 MPa\"}}",
           10.0 + 0.1 * (double)(per - 1));
  snprintf(path, sizeof path, "/tmp/bench-study-%ld.json", (long)getpid());
  if (!write_study(path, text)) return 1;
  bd_error err;
  double t0 = bench_wall_s();
  bd_study *s = load(path, &err);
  remove(path);
  if (!s) return 1;
  double t_load = bench_wall_s() - t0;
  size_t n = bd_study_task_count(s);
  bd_study_result *r = calloc(n, sizeof *r);
  bd_study_speed *sp = calloc(1, sizeof *sp);
  bd_study_options o = bd_study_options_default();
  o.threads = threads;
  t0 = bench_wall_s();
  bd_study_run(s, &o, r, sp);
  bd_study_finish(s, r);
  double t_run = bench_wall_s() - t0;
  size_t failed = 0;
  for (size_t t = 0; t < n; t++) failed += r[t].status != BD_OK;
  printf("(a) static + fatigue: %zu bridges x %zu vehicles x %zu effects = %zu tasks (%zu failed), "
         "%d thread(s): load %.3f s, run %.3f s (%.0f tasks/s)\n",
         s->n_bridges, s->n_vehicles, s->n_effects, n, failed, threads, t_load, t_run,
         (double)n / t_run);
  free(r);
  free(sp);
  bd_study_free(s);
  return 0;
}

static int bench_interaction(void) {
  const char *study =
      "{\"name\": \"bench vbi\", \"bridges\": [{\"file\": \"" BD_SOURCE_DIR
      "/examples/truck5-slab15-iso-a.json\"}],"
      " \"vehicles\": [{\"id\": \"truck5-40t\"}], \"effects\": [{\"type\": \"moment\", \"span\": 0}],"
      " \"static\": false,"
      " \"dynamic\": {\"method\": \"interaction\", \"speeds\": {\"from\": \"60 km/h\", \"to\": "
      "\"120 km/h\", \"step\": \"10 km/h\"}, \"road\": {\"class\": \"A\", \"profiles\": 5, \"seed\": 1}},"
      " \"analysis\": {\"modes\": 10, \"convergence_check\": false}}";
  char path[256];
  snprintf(path, sizeof path, "/tmp/bench-study-vbi-%ld.json", (long)getpid());
  if (!write_study(path, study)) return 1;
  bd_error err;
  bd_study *s = load(path, &err);
  remove(path);
  if (!s) return 1;
  size_t nsp = bd_study_n_speeds(s), crossings = nsp * s->dyn->road.n_profiles;
  bd_study_result r;
  bd_study_speed *sp = calloc(nsp, sizeof *sp);
  /* the same model through bd_sim_run */
  bd_model *md = malloc(sizeof *md);
  bd_study_crossing_model(s, &s->bridges[0].bridge, &s->vehicles[0], 0, md);
  bd_modes_params mp = bd_sim_modes_params(md);
  bd_modes *m = NULL;
  bd_sim_speed *out = calloc(nsp, sizeof *out);
  bd_sim_summary sum;
  bd_sim_options so = bd_sim_options_default();
  so.threads = 1;
  so.response = bd_sim_response_params(md);
  /* alternate the two, best of three each (the machine is shared) */
  double t_study = 1e30, t_sim = 1e30;
  bd_status st = BD_OK;
  for (int rep = 0; rep < 3 && st == BD_OK; rep++) {
    double t0 = bench_wall_s();
    bd_study_task_run(s, 0, &r, sp);
    double t1 = bench_wall_s();
    bd_modes_free(m);
    m = NULL;
    st = bd_modes_solve(&md->bridge, &mp, &m, &err);
    if (st == BD_OK) st = bd_sim_run(md, m, &so, out, &sum, &err);
    double t2 = bench_wall_s();
    if (t1 - t0 < t_study) t_study = t1 - t0;
    if (t2 - t1 < t_sim) t_sim = t2 - t1;
  }
  printf("(b) interaction, one thread, %zu crossings: study task %.1f crossings/s (%s), "
         "bd_sim_run %.1f crossings/s; ratio %.3f; DAmF at 120 km/h %.6f vs %.6f\n",
         crossings, (double)crossings / t_study, r.status == BD_OK ? "ok" : r.message,
         (double)crossings / t_sim, t_sim / t_study, sp[nsp - 1].daf_moment,
         st == BD_OK ? out[nsp - 1].daf_moment.mean : 0.0);
  bd_modes_free(m);
  free(out);
  free(md);
  free(sp);
  bd_study_free(s);
  return 0;
}

int main(int argc, char **argv) {
  long bridges = argc > 1 ? atol(argv[1]) : 1000;
  int threads = argc > 2 ? atoi(argv[2]) : 0;
  if (bridges < 1) bridges = 1000;
  int rc = bench_static(bridges, threads);
  if (!rc) rc = bench_interaction();
  return rc;
}
