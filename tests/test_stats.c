/* test_stats.c - bd_stats_compute: hand values, Student-t quantiles from
 * tables, coverage of the confidence interval, n = 1 and n = 0 handling. */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "bridgedyn/stats.h"
#include "harness.h"

static void test_hand_values(void) {
  /* x = {1.02, 1.10, 1.05, 1.21, 1.07}: by hand, sum 5.45 -> mean 1.09;
   * deviations -0.07 0.01 -0.04 0.12 -0.02, squares sum 0.0214,
   * sd = sqrt(0.0214/4) = 0.0731436942; t_{0.975,4} = 2.776445 (Student t
   * table, 7 significant digits) -> half width 2.776445 * 0.0731436942 /
   * sqrt(5) = 0.0908198883.  Tolerances: 1e-12 for arithmetic, 2e-7 where
   * the 7-digit table value enters. */
  const double x[] = {1.02, 1.10, 1.05, 1.21, 1.07};
  bd_stats st;
  bd_error err;
  bd_error_init(&err);
  bd_status s = bd_stats_compute(x, 5, 0.95, 1.645, &st, &err);
  bd_test_int(s, BD_OK, "stats: status OK");
  bd_test_int((long)st.n, 5, "stats: n");
  bd_test_rel(st.mean, 1.09, 1e-12, "stats: mean (hand)");
  bd_test_rel(st.sd, sqrt(0.0214 / 4.0), 1e-12, "stats: sd n-1 (hand)");
  bd_test_rel(st.min, 1.02, 0.0, "stats: min");
  bd_test_rel(st.max, 1.21, 0.0, "stats: max");
  bd_test_rel(st.t_quantile, 2.776445, 2e-7, "stats: t_{0.975,4} (table)");
  bd_test_rel(st.ci_half_width, 2.776445 * sqrt(0.0214 / 4.0) / sqrt(5.0), 2e-7,
              "stats: CI half width");
  bd_test_rel(st.ci_low, 1.09 - 0.0908198883, 2e-8, "stats: CI low");
  bd_test_rel(st.ci_high, 1.09 + 0.0908198883, 2e-8, "stats: CI high");
  bd_test_int(st.ci_defined, 1, "stats: CI defined for n = 5");
  bd_test_rel(st.characteristic, 1.09 + 1.645 * sqrt(0.0214 / 4.0), 1e-12,
              "stats: characteristic mean + 1.645 sd");
}

static void test_quantiles(void) {
  /* Student t table (e.g. Abramowitz & Stegun Table 26.10), 6 decimals:
   * t_{0.975,1} = 12.706205, t_{0.975,10} = 2.228139, t_{0.95,4} = 2.131847. */
  const double two[] = {0.0, 1.0};
  const double eleven[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  bd_stats st;
  bd_stats_compute(two, 2, 0.95, 0.0, &st, NULL);
  bd_test_rel(st.t_quantile, 12.706205, 1e-7, "stats: t_{0.975,1} (table)");
  bd_stats_compute(eleven, 11, 0.95, 0.0, &st, NULL);
  bd_test_rel(st.t_quantile, 2.228139, 3e-7, "stats: t_{0.975,10} (table)");
  bd_test_rel(st.sd, sqrt(11.0), 1e-12, "stats: sd of 0..10 = sqrt(11) (closed form)");
  bd_stats_compute(eleven, 5, 0.90, 0.0, &st, NULL);
  bd_test_rel(st.t_quantile, 2.131847, 3e-7, "stats: t_{0.95,4} (table, 90%% interval)");
}

static void test_coverage(void) {
  /* Property: the 95% interval of the mean of n = 5 normal draws covers the
   * true mean in 95% of samples.  20000 trials: binomial sd
   * sqrt(0.95*0.05/20000) = 0.00154; tolerance 4 sd = 0.0062. */
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 20261212UL);
  const int trials = 20000;
  int covered = 0;
  double x[5];
  for (int t = 0; t < trials; t++) {
    for (int i = 0; i < 5; i++) x[i] = 3.0 + 0.5 * gsl_ran_gaussian(rng, 1.0);
    bd_stats st;
    bd_stats_compute(x, 5, 0.95, 0.0, &st, NULL);
    if (st.ci_low <= 3.0 && 3.0 <= st.ci_high) covered++;
  }
  gsl_rng_free(rng);
  bd_test_abs((double)covered / trials, 0.95, 0.0062, "stats: 95%% CI coverage, n = 5");
}

static void test_degenerate(void) {
  const double one = 1.23;
  bd_stats st;
  bd_error err;
  bd_error_init(&err);
  bd_test_int(bd_stats_compute(&one, 1, 0.95, 2.0, &st, &err), BD_OK, "stats: n = 1 OK");
  bd_test_rel(st.mean, 1.23, 0.0, "stats: n = 1 mean");
  bd_test_rel(st.sd, 0.0, 0.0, "stats: n = 1 sd = 0");
  bd_test_int(st.ci_defined, 0, "stats: n = 1 CI undefined");
  bd_test(st.ci_low == 1.23 && st.ci_high == 1.23 && st.ci_half_width == 0.0,
          "stats: n = 1 CI degenerate [mean, mean]");
  bd_test_rel(st.characteristic, 1.23, 0.0, "stats: n = 1 characteristic = mean");

  bd_error_init(&err);
  bd_test_int(bd_stats_compute(&one, 0, 0.95, 2.0, &st, &err), BD_ERR_INPUT,
              "stats: n = 0 is BD_ERR_INPUT");
  bd_test_contains(err.where, "bd_stats_compute", "stats: n = 0 where");
  bd_test_contains(err.message, "n = 0", "stats: n = 0 message");
  bd_test_int((long)st.n, 0, "stats: n = 0 zeroes the output");

  const double bad[] = {1.0, NAN, 2.0};
  bd_error_init(&err);
  bd_test_int(bd_stats_compute(bad, 3, 0.95, 2.0, &st, &err), BD_ERR_NUMERIC,
              "stats: NaN sample is BD_ERR_NUMERIC");
  bd_test_contains(err.message, "value 1", "stats: NaN message names index 1");

  bd_error_init(&err);
  bd_test_int(bd_stats_compute(bad, 1, 1.0, 2.0, &st, &err), BD_ERR_INPUT,
              "stats: confidence 1 rejected");
  bd_test_contains(err.message, "got 1", "stats: confidence message carries the value");
}

int main(void) {
  gsl_set_error_handler_off();
  test_hand_values();
  test_quantiles();
  test_coverage();
  test_degenerate();
  return bd_test_summary();
}
