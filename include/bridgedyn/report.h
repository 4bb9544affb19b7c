/* bridgedyn/report.h - the PDF calculation sheet of the design job.
 *
 * bd_report_render() lays out a bd_design_result (design.h) as a
 * calculation sheet a checking engineer can follow line by line, in the
 * order of the 1959 design procedure (DOMAIN.md section 1): title block on
 * every page, input summary, step 1 frequency (formula, substituted values,
 * result, empirical cross-check plot), steps 2-3 the 1959 method, the
 * simulation (DAF vs speed, midspan history at the critical speed, the
 * Humar-Kashif envelope), the code comparison (table and bar chart), step 4
 * member stresses, step 5 resonance, assumptions, warnings, references.
 * Which sections, titles, blocks and page defaults: templates/NAME.json
 * (template.h).  Plots are vector paths; the DejaVu fonts are embedded.
 *
 * The design result has no per-speed curves nor time history; those come
 * from a bd_report_simulation: pass one in the params, or let the renderer
 * compute it (bd_report_simulate: the model's sweep and one crossing at
 * the critical speed).
 *
 * Output: written to a temporary file in the directory of `path` and
 * renamed into place; on any failure no file is left (and an existing file
 * at path is untouched).  Deterministic: the same inputs and creation time
 * give byte-identical files.  Errors: BD_ERR_IO (template or output file),
 * BD_ERR_INPUT (template content), BD_ERR_REPORT (libharu, fonts, an
 * unknown block name), or those of the simulation.
 *
 * Layer: the only module with libharu (src/report); reads templates
 * through the io layer.
 */
#ifndef BRIDGEDYN_REPORT_H
#define BRIDGEDYN_REPORT_H

#include <stddef.h>

#include "bridgedyn/design.h"
#include "bridgedyn/error.h"
#include "bridgedyn/model.h"

#define BD_REPORT_HIST_MAX 4000 /* points of the plotted time history */

/* Per-speed DAF statistics and the midspan history at the critical speed. */
typedef struct {
  size_t n_speeds;
  double speed[BD_MAX_SPEEDS];        /* [m/s] */
  double moment_mean[BD_MAX_SPEEDS];  /* DAmF over the road profiles [-] */
  double moment_sd[BD_MAX_SPEEDS];    /* [-] */
  double moment_char[BD_MAX_SPEEDS];  /* mean + k sd [-] */
  double moment_ci_low[BD_MAX_SPEEDS], moment_ci_high[BD_MAX_SPEEDS]; /* CI of the mean [-] */
  double deflection_mean[BD_MAX_SPEEDS]; /* deflection DAF [-] */
  int ci_defined;                     /* 0 with one profile per speed */
  double confidence;                  /* of the CI (e.g. 0.95) */
  double k;                           /* characteristic multiplier */
  size_t n_profiles;
  /* time history, profile 0, at history_speed */
  double history_speed;               /* [m/s] */
  double x_section;                   /* section of the history [m] */
  size_t n_hist;
  double t[BD_REPORT_HIST_MAX];       /* [s] */
  double w_static[BD_REPORT_HIST_MAX];/* static axle loads at the same positions [m, down +] */
  double w_total[BD_REPORT_HIST_MAX]; /* total deflection [m, down +] */
} bd_report_simulation;

bd_report_simulation *bd_report_simulation_alloc(void); /* zeroed; NULL if no memory */
void bd_report_simulation_free(bd_report_simulation *s);

/* Run the model's sweep (bd_sim_run) and one crossing (profile 0) at the
 * critical speed of res (res->simulation.critical_speed; the sweep's when
 * res is NULL), recording the deflection at the midspan of the reference
 * span (res->frequency.x_midspan; the longest span's when res is NULL). */
bd_status bd_report_simulate(const bd_model *md, const bd_design_result *res, int threads,
                             bd_report_simulation *out, bd_error *err);

typedef struct {
  const char *template_name;  /* "full" (default), "summary", or a .json path */
  const char *template_dir;   /* NULL: bd_template_default_dir() */
  long long creation_time;    /* seconds since 1970 UTC; < 0: $SOURCE_DATE_EPOCH
                                 when set, else the current time */
  const char *font_dir;       /* NULL: /usr/share/fonts/truetype/dejavu */
  const char *rules_dir;      /* NULL: bd_rules_default_dir() (EN band, references) */
  const bd_report_simulation *simulation; /* NULL: computed (bd_report_simulate) */
  int threads;                /* for that computation; 0: OpenMP default */
} bd_report_params;

bd_report_params bd_report_params_default(void);

bd_status bd_report_render(const bd_model *md, const bd_design_result *res,
                           const bd_report_params *p, const char *path, bd_error *err);

/* bd_report_render, also giving the sheet's page count and the number of
 * warnings it lists from the rendering itself (non-finite values printed
 * "n/a", points left out of plots); pages and warnings may be NULL. */
bd_status bd_report_render_ex(const bd_model *md, const bd_design_result *res,
                              const bd_report_params *p, const char *path, size_t *pages,
                              size_t *warnings, bd_error *err);

#endif
