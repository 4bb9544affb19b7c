/* stats.c - summary statistics of a sample: mean, sample standard deviation,
 * range, Student-t confidence interval of the mean, mean + k sd.
 *
 * Method: gsl_stats_mean / gsl_stats_sd_m (n - 1 denominator, two-pass about
 * the mean), gsl_stats_minmax, quantile gsl_cdf_tdist_Pinv((1 + c)/2, n - 1).
 * Ref: [GonzalezSchmidt2017] section 4.5 (mean, standard deviation and 95%
 * confidence interval of the DAmF over 15 road profiles per speed).
 */
#include "bridgedyn/stats.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>

static bd_status check_args(const double *x, size_t n, double confidence, double k,
                            bd_error *err) {
  const char *w = "bd_stats_compute";
  if (!x || n == 0) return bd_error_set(err, BD_ERR_INPUT, w, "empty sample (n = 0)");
  if (!(confidence > 0.0 && confidence < 1.0))
    return bd_error_set(err, BD_ERR_INPUT, w, "confidence must be in (0, 1), got %g",
                        confidence);
  if (!isfinite(k))
    return bd_error_set(err, BD_ERR_INPUT, w, "k must be finite, got %g", k);
  for (size_t i = 0; i < n; i++)
    if (!isfinite(x[i]))
      return bd_error_set(err, BD_ERR_NUMERIC, w, "sample value %zu is not finite (%g)", i,
                          x[i]);
  return BD_OK;
}

bd_status bd_stats_compute(const double *x, size_t n, double confidence, double k,
                           bd_stats *out, bd_error *err) {
  if (!out) return bd_error_set(err, BD_ERR_INTERNAL, "bd_stats_compute", "NULL output");
  memset(out, 0, sizeof *out);
  bd_status s = check_args(x, n, confidence, k, err);
  if (s) return s;
  out->n = n;
  out->confidence = confidence;
  out->k = k;
  out->mean = gsl_stats_mean(x, 1, n);
  gsl_stats_minmax(&out->min, &out->max, x, 1, n);
  if (n == 1) {
    /* no degrees of freedom: sd 0 by convention, interval undefined */
    out->ci_low = out->ci_high = out->characteristic = out->mean;
    return BD_OK;
  }
  out->sd = gsl_stats_sd_m(x, 1, n, out->mean);
  out->t_quantile = gsl_cdf_tdist_Pinv(0.5 * (1.0 + confidence), (double)(n - 1));
  if (!isfinite(out->t_quantile))
    return bd_error_set(err, BD_ERR_NUMERIC, "bd_stats_compute",
                        "Student t quantile not finite for confidence %g, %zu dof", confidence,
                        n - 1);
  out->ci_half_width = out->t_quantile * out->sd / sqrt((double)n);
  out->ci_low = out->mean - out->ci_half_width;
  out->ci_high = out->mean + out->ci_half_width;
  out->ci_defined = 1;
  out->characteristic = out->mean + k * out->sd;
  return BD_OK;
}
