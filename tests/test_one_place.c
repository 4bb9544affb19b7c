/* test_one_place.c - derived rules that had two or three copies, now one
 * function each, checked against their users:
 * - the longest span (bd_span_longest): the 1959 method's reference span, the
 *   frequency band's L and the resonance alpha.  The copies disagreed for
 *   spans equal to within rounding: the design took the first, the frequency
 *   check the numerically largest (20 m and 20 m x (1 + 1e-13): L differed in
 *   the 13th digit); exact equality is asked for, the rule is a choice;
 * - the sections of a time history (bd_history_sections): the output
 *   sections, else every midspan (simulate --csv with and without
 *   interaction);
 * - the one-crossing recipe (bd_history_run): the design's sampled history
 *   (bd_history_record) and the crossing of simulate --csv are the same run,
 *   so the design history's total deflection equals the CSV's at the same
 *   section sample for sample (1e-12 relative: the same arithmetic on grids
 *   that hold the same section).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/design.h"
#include "bridgedyn/freqcheck.h"
#include "bridgedyn/history.h"
#include "bridgedyn/input.h"
#include "bridgedyn/response.h"
#include "bridgedyn/sim.h"
#include "harness.h"

static void test_longest_span(void) {
  const double spans[3] = {20.0, 20.0 * (1.0 + 1e-13), 15.0};
  bd_test_int((long)bd_span_longest(spans, 3), 0, "near-equal spans: the first is the longest");
  const double other[3] = {15.0, 20.0, 19.0};
  bd_test_int((long)bd_span_longest(other, 3), 1, "the longest of 15, 20, 19 m is span 2");
  bd_test_int((long)bd_span_longest(other, 0), 0, "no span: index 0");
  bd_bridge b = bd_bridge_continuous(3, spans, 7e9, 1e4, 0.02);
  bd_test_int((long)bd_bridge_longest_span(&b), 0, "bd_bridge_longest_span = bd_span_longest");
  bd_freqcheck c;
  bd_error err;
  bd_error_init(&err);
  bd_test_int(bd_freqcheck_compute(&b, 5.0, NULL, NULL, NULL, &c, &err), BD_OK,
              "cross-checks without provisions");
  bd_test(c.L == b.span[bd_bridge_longest_span(&b)],
          "frequency check's L = the design's reference span (%.17g vs %.17g m)", c.L,
          b.span[bd_bridge_longest_span(&b)]);
}

static void test_sections(void) {
  bd_model *m = malloc(sizeof *m);
  if (!m) return;
  bd_model_default(m);
  const double spans[2] = {20.0, 30.0};
  m->bridge = bd_bridge_continuous(2, spans, 7e9, 1e4, 0.02);
  double x[BD_HISTORY_MAX_SECTIONS];
  bd_test_int((long)bd_history_sections(m, x), 2, "no output sections: one per span");
  bd_test(x[0] == 10.0 && x[1] == 35.0, "midspans 10 and 35 m (got %g, %g)", x[0], x[1]);
  m->analysis.n_output_sections = 1;
  m->analysis.output_section[0] = 20.0;
  bd_test_int((long)bd_history_sections(m, x), 1, "output sections given: those");
  bd_test(x[0] == 20.0, "the output section at the support (got %g)", x[0]);
  free(m);
}

typedef struct {
  double x;
  size_t section, n;
  double *w; /* [BD_DESIGN_HIST_MAX] deflection while recording */
} csv_like;

static void record(void *ctx, const bd_vbi_state *s) {
  csv_like *c = ctx;
  if (!s->resp || !s->recording) return;
  if (c->n == 0) c->section = bd_response_find(s->resp, c->x);
  if (c->n < BD_DESIGN_HIST_MAX) c->w[c->n] = bd_response_current_deflection(s->resp, c->section);
  c->n++;
}

static void test_recipe(void) {
  bd_model *m = malloc(sizeof *m);
  bd_design_history *h = malloc(sizeof *h);
  csv_like c = {10.0, 0, 0, calloc(BD_DESIGN_HIST_MAX, sizeof(double))};
  bd_modes *modes = NULL;
  bd_error err;
  bd_error_init(&err);
  bd_status st = m && h && c.w ? bd_input_load("examples/quarter-car-20m.json", m, &err) : BD_ERR_NOMEM;
  bd_test_int(st, BD_OK, "examples/quarter-car-20m.json loads (%s)", err.message);
  bd_modes_params mp;
  if (st == BD_OK) {
    mp = bd_sim_modes_params(m);
    st = bd_modes_solve(&m->bridge, &mp, &modes, &err);
  }
  if (st == BD_OK) st = bd_history_record(m, modes, 20.0, 10.0, h, &err);
  bd_test_int(st, BD_OK, "the design's history at 20 m/s (%s)", err.message);
  bd_vbi_result res;
  if (st == BD_OK)
    st = bd_history_run(m, modes, 20.0, m->analysis.output_section, m->analysis.n_output_sections,
                        record, &c, &res, &err);
  bd_test_int(st, BD_OK, "the CSV's crossing at 20 m/s (%s)", err.message);
  if (st == BD_OK) {
    bd_test(h->n_hist == c.n && c.n > 100 && c.n < BD_DESIGN_HIST_MAX,
            "same recorded steps (%zu and %zu, unsampled)", h->n_hist, c.n);
    double worst = 0.0;
    for (size_t i = 0; i < h->n_hist && i < c.n; i++)
      worst = fmax(worst, fabs(h->w_total[i] - c.w[i]) / fmax(fabs(c.w[i]), 1e-12));
    bd_test(worst <= 1e-12, "design history = CSV deflection at midspan, sample by sample "
            "(largest relative difference %.3g)", worst);
  }
  bd_modes_free(modes);
  free(c.w);
  free(h);
  free(m);
}

/* The two span formulas against [HumarKashif1993]'s Table 1 bridge (96 ft =
 * 29.2608 m, m = 4991.55 kg/m, EI = 2.8972e10 N m^2: f1 = 4.42 Hz as printed)
 * and its alpha = 0.107 at 100 km/h (examples/humar-96ft-us.json); tolerances
 * half a unit of the printed last digit. */
static void test_span_formulas(void) {
  double f1 = bd_span_f1_simple(29.2608, 2.8972e10, 4991.55);
  bd_test_abs(f1, 4.42, 0.005, "simple-span f1 of the Table 1 bridge [Hz]");
  bd_test_abs(bd_span_alpha(100.0 / 3.6, 29.2608, 4.42), 0.107, 0.0005,
              "alpha at 100 km/h on the Table 1 bridge");
  bd_test(bd_span_alpha(0.0, 29.2608, 4.42) == 0.0, "alpha of speed 0 is 0");
  /* the inverse (the resonance check's speed at the peak alpha) */
  double v = bd_span_alpha_speed(0.107, 29.2608, 4.42);
  bd_test_rel(bd_span_alpha(v, 29.2608, 4.42), 0.107, 1e-15, "alpha of bd_span_alpha_speed(alpha)");
  /* 0.107 is printed to half a unit of 0.001: the speed to 0.0005 / 0.107 of 100 km/h */
  bd_test_abs(v, 100.0 / 3.6, 0.13, "speed of alpha = 0.107 on the Table 1 bridge [m/s]");
}

int main(void) {
  test_longest_span();
  test_span_formulas();
  test_sections();
  test_recipe();
  return bd_test_summary();
}
