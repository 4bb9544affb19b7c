/* json_common.c - the blocks every command's JSON result starts with
 * (result_json.h). */
#include "bridgedyn/display_units.h"
#include "bridgedyn/result_json.h"

#ifndef BD_VERSION
#define BD_VERSION "unknown"
#endif

void bd_json_stats(bd_jdoc *d, bd_jnode *parent, const char *key, const bd_stats *s) {
  bd_jnode *o = bd_jdoc_add_object(d, parent, key);
  bd_jdoc_add_int(d, o, "n", (long)s->n);
  bd_jdoc_add_number(d, o, "mean", s->mean);
  bd_jdoc_add_number(d, o, "sd", s->sd);
  bd_jdoc_add_number(d, o, "min", s->min);
  bd_jdoc_add_number(d, o, "max", s->max);
  bd_jdoc_add_number(d, o, "confidence", s->confidence);
  bd_jdoc_add_bool(d, o, "ci_defined", s->ci_defined);
  bd_jdoc_add_number(d, o, "ci_low", s->ci_low);
  bd_jdoc_add_number(d, o, "ci_high", s->ci_high);
  bd_jdoc_add_number(d, o, "k", s->k);
  bd_jdoc_add_number(d, o, "characteristic", s->characteristic);
}

void bd_json_convergence(bd_jdoc *d, bd_jnode *parent, const bd_design_convergence *c) {
  bd_jnode *o = bd_jdoc_add_object(d, parent, "convergence");
  bd_jdoc_add_number(d, o, "speed", c->speed);
  bd_jdoc_add_number(d, o, "dt", c->dt);
  bd_jdoc_add_number(d, o, "dt_half", c->dt_half);
  bd_jdoc_add_number(d, o, "daf_moment_half_dt", c->daf_moment_half_dt);
  bd_jdoc_add_number(d, o, "relative_change_moment", c->change_moment);
  bd_jdoc_add_number(d, o, "relative_change_deflection", c->change_deflection);
  if (c->change_reaction >= 0.0)
    bd_jdoc_add_number(d, o, "relative_change_reaction", c->change_reaction);
  bd_jdoc_add_bool(d, o, "converged", c->change_moment <= BD_SIM_CONVERGENCE_LIMIT);
  if (!c->modes_checked) return;
  bd_jnode *mo = bd_jdoc_add_object(d, o, "modes");
  bd_jdoc_add_number(d, mo, "n_modes", (double)c->n_modes);
  bd_jdoc_add_number(d, mo, "n_modes_check", (double)c->n_modes_check);
  bd_jdoc_add_number(d, mo, "daf_moment_check", c->daf_moment_modes);
  bd_jdoc_add_number(d, mo, "relative_change_moment", c->change_moment_modes);
  bd_jdoc_add_number(d, mo, "relative_change_deflection", c->change_deflection_modes);
  if (c->change_reaction_modes >= 0.0)
    bd_jdoc_add_number(d, mo, "relative_change_reaction", c->change_reaction_modes);
  bd_jdoc_add_bool(d, mo, "converged", c->change_moment_modes <= BD_SIM_CONVERGENCE_LIMIT);
}

void bd_json_warnings(bd_jdoc *d, bd_jnode *parent, const bd_warnings *ws, int us_units) {
  bd_jnode *arr = bd_jdoc_add_array(d, parent, "warnings");
  for (size_t i = 0; ws && i < ws->n; i++) {
    const bd_warning *w = &ws->w[i];
    bd_jnode *o = bd_jdoc_add_object(d, arr, NULL);
    bd_jdoc_add_string(d, o, "code", w->code);
    bd_jdoc_add_string(d, o, "severity", bd_warn_severity_name(w->severity));
    bd_jdoc_add_string(d, o, "subject", w->subject);
    char m[2 * BD_WARN_TEXT];
    bd_jdoc_add_string(d, o, "message", bd_display_text(m, sizeof m, w->message, us_units));
    bd_jnode *p = bd_jdoc_add_object(d, o, "params");
    bd_jnode *u = bd_jdoc_add_object(d, o, "units");
    for (size_t k = 0; k < w->n_params; k++) {
      bd_jdoc_add_number(d, p, w->param[k].name, w->param[k].value);
      bd_jdoc_add_string(d, u, w->param[k].name, w->param[k].unit);
    }
  }
}

const char *const bd_json_modes_method_names[] = {"auto", "closed_form", "fe", NULL};

const char *bd_json_modes_method_name(bd_modes_method m) {
  return m >= BD_MODES_AUTO && m <= BD_MODES_FE ? bd_json_modes_method_names[m] : "fe";
}

const char *bd_json_direction_name(int direction) { return direction < 0 ? "backward" : "forward"; }

void bd_json_spans(bd_jdoc *d, bd_jnode *parent, const bd_daf_span *span, size_t n,
                   int dynamic, const int *moment_dir, const int *deflection_dir) {
  bd_jnode *arr = bd_jdoc_add_array(d, parent, "spans");
  for (size_t k = 0; k < n; k++) {
    const bd_daf_span *p = &span[k];
    bd_jnode *e = bd_jdoc_add_object(d, arr, NULL);
    bd_jdoc_add_number(d, e, "x_left", p->x_left);
    bd_jdoc_add_number(d, e, "x_right", p->x_right);
    if (p->has_sagging) {
      bd_jdoc_add_number(d, e, "static_max_moment", p->static_max_moment);
      bd_jdoc_add_number(d, e, "x_static_moment", p->x_static_moment);
      if (moment_dir) bd_jdoc_add_string(d, e, "direction_moment", bd_json_direction_name(moment_dir[k]));
      if (dynamic) {
        bd_jdoc_add_number(d, e, "dynamic_max_moment", p->dynamic_max_moment);
        bd_jdoc_add_number(d, e, "daf_moment", p->daf_moment);
      }
    }
    if (p->has_deflection) {
      bd_jdoc_add_number(d, e, "static_max_deflection", p->static_max_deflection);
      bd_jdoc_add_number(d, e, "x_static_deflection", p->x_static_deflection);
      if (deflection_dir)
        bd_jdoc_add_string(d, e, "direction_deflection", bd_json_direction_name(deflection_dir[k]));
      if (dynamic) {
        bd_jdoc_add_number(d, e, "dynamic_max_deflection", p->dynamic_max_deflection);
        bd_jdoc_add_number(d, e, "daf_deflection", p->daf_deflection);
      }
    }
  }
}

void bd_json_supports(bd_jdoc *d, bd_jnode *parent, const bd_daf_support *sup, size_t n,
                      int dynamic, const int *hogging_dir, const int *reaction_dir) {
  bd_jnode *arr = bd_jdoc_add_array(d, parent, "supports");
  for (size_t k = 0; k < n; k++) {
    const bd_daf_support *p = &sup[k];
    bd_jnode *e = bd_jdoc_add_object(d, arr, NULL);
    bd_jdoc_add_number(d, e, "x", p->x);
    if (p->has_hogging) {
      bd_jdoc_add_number(d, e, "static_min_moment", p->static_min_moment);
      if (hogging_dir) bd_jdoc_add_string(d, e, "direction_hogging", bd_json_direction_name(hogging_dir[k]));
      if (dynamic) {
        bd_jdoc_add_number(d, e, "dynamic_min_moment", p->dynamic_min_moment);
        bd_jdoc_add_number(d, e, "daf_hogging", p->daf_hogging);
      }
    }
    if (p->has_reaction) {
      bd_jdoc_add_number(d, e, "static_max_reaction", p->static_max_reaction);
      bd_jdoc_add_number(d, e, "static_min_reaction", p->static_min_reaction);
      if (reaction_dir)
        bd_jdoc_add_string(d, e, "direction_reaction", bd_json_direction_name(reaction_dir[k]));
      if (dynamic) {
        bd_jdoc_add_number(d, e, "dynamic_max_reaction", p->dynamic_max_reaction);
        bd_jdoc_add_number(d, e, "daf_reaction", p->daf_reaction);
        bd_jdoc_add_number(d, e, "dynamic_min_reaction", p->dynamic_min_reaction);
      }
    }
  }
}

void bd_json_program(bd_jdoc *d, const bd_model *m, const char *command) {
  bd_jnode *p = bd_jdoc_add_object(d, NULL, "program");
  bd_jdoc_add_string(d, p, "name", "bridgedyn");
  bd_jdoc_add_string(d, p, "version", BD_VERSION);
  bd_jdoc_add_string(d, p, "command", command);
  bd_jnode *in = bd_jdoc_add_object(d, NULL, "input");
  bd_jdoc_add_string(d, in, "file", m->source_file);
  bd_jdoc_add_string(d, in, "sha256", m->sha256);
  bd_jdoc_add_string(d, in, "project", m->project.name);
  bd_jdoc_add_string(d, in, "bridge_id", m->project.bridge_id);
}
