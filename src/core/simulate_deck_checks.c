/* simulate_deck_checks.c - the convergence checks of a deck sweep (simulate.h, "the
 * checks of a deck sweep"): at the critical speed, on road profile 0, the
 * crossing again with half the time step and with twice the modes, the
 * relative change of the moment and deflection DAmF recorded as the beam's
 * sweep records them (sim.h, bd_sim_summary), so that the JSON, the sheet,
 * the CLI and the plausibility warnings (over BD_SIM_CONVERGENCE_LIMIT) are
 * the beam's.  Here: the records and the constant wheel forces (deck_mf.h);
 * the interaction's reruns are in simulate_deck_vbi.c, where its set-up is. */
#include <math.h>

#include "bridgedyn/simulate.h"

static double change(double ref, double check) { return fabs(ref - check) / check; }

void bd_simulate_deck_record_dt(bd_sim_summary *s, double dt_half, double moment, double deflection,
                                double moment_half, double deflection_half) {
  s->convergence_checked = 1;
  s->convergence_dt = dt_half;
  s->convergence_daf = moment_half;
  s->convergence_change = change(moment, moment_half);
  s->convergence_change_deflection = change(deflection, deflection_half);
  s->convergence_change_reaction = -1.0; /* the deck's reactions are not rerun */
}

void bd_simulate_deck_record_modes(bd_sim_summary *s, size_t n, size_t n_check, double moment,
                                   double deflection, double moment_check,
                                   double deflection_check) {
  s->modes_checked = 1;
  s->modes_n = n;
  s->modes_n_check = n_check;
  s->modes_daf = moment_check;
  s->modes_change = change(moment, moment_check);
  s->modes_change_deflection = change(deflection, deflection_check);
  s->modes_change_reaction = -1.0;
}

size_t bd_simulate_deck_check_modes(size_t n) { return 2 * n < BD_MAX_MODES ? 2 * n : BD_MAX_MODES; }

/* One crossing of the moving forces at the critical speed on the modes d
 * with parameters p (the tables are built again: they hold the modes and
 * the step). */
static bd_status mf_once(const bd_deck_modes *d, const bd_deck_static *s, const bd_load_point *pts,
                         size_t np, const bd_deck_vehicle *v, const bd_deck_mf_params *p,
                         double speed, bd_deck_mf_result *out, bd_error *err) {
  bd_deck_mf *mf = NULL;
  bd_status st = bd_deck_mf_alloc(d, s, pts, np, v, p, &mf, err);
  if (st == BD_OK) st = bd_deck_mf_run(mf, speed, out, err);
  bd_deck_mf_free(mf);
  return st;
}

bd_status bd_simulate_deck_mf_checks(const bd_model *md, const bd_deck_modes *d,
                                     const bd_deck_static *s, const bd_load_point *pts, size_t np,
                                     const bd_deck_vehicle *v, const bd_deck_mf_params *p,
                                     const bd_deck_mf_result *crit, bd_sim_summary *sum,
                                     bd_error *err) {
  bd_deck_mf_params p2 = *p;
  p2.steps_per_crossing = 2 * p->steps_per_crossing; /* dt/2 */
  bd_deck_mf_result res;
  bd_status st = mf_once(d, s, pts, np, v, &p2, crit->speed, &res, err);
  if (st != BD_OK) return st;
  bd_simulate_deck_record_dt(sum, res.dt, crit->moment.daf, crit->daf, res.moment.daf, res.daf);
  sum->convergence_per_crossing = 1; /* deck_mf.h: the step is set by the steps alone */
  size_t n = bd_deck_modes_count(d), n2 = bd_simulate_deck_check_modes(n);
  if (n2 <= n) return BD_OK;
  bd_modes_params mp = bd_sim_modes_params(md);
  mp.n_modes = n2;
  bd_deck_modes *d2 = NULL;
  st = bd_deck_modes_solve(&md->bridge, &mp, &d2, err);
  if (st == BD_OK) st = mf_once(d2, s, pts, np, v, p, crit->speed, &res, err);
  if (st == BD_OK)
    bd_simulate_deck_record_modes(sum, n, bd_deck_modes_count(d2), crit->moment.daf, crit->daf,
                                  res.moment.daf, res.daf);
  bd_deck_modes_free(d2);
  return st;
}
