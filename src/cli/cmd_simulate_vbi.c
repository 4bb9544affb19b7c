/* cmd_simulate_vbi.c - the text output of `simulate` with vehicle-bridge
 * interaction (cli_simulate.h): the table of the statistics over the road
 * profiles, the convergence checks and the findings. */
#include <math.h>
#include <stdio.h>

#include "cli.h"
#include "cli_simulate.h"

static void print_table(const bd_model *md, const bd_sim_speed *res, const bd_sim_summary *sum) {
  size_t np = res[0].n_profiles;
  printf("Vehicle-bridge interaction: %zu vehicle%s, %zu road profile%s per speed\n",
         md->n_vehicles, md->n_vehicles > 1 ? "s" : "", np, np > 1 ? "s" : "");
  char vh[16];
  snprintf(vh, sizeof vh, "v [%s]", cli_unit(BD_Q_SPEED));
  printf("  %9s %9s %9s %9s %9s %9s %9s %8s %6s\n", "v [m/s]", vh, "DAF_w", "DAF_M",
         "sd_M", "char_M", "FDAF_M", "F/Fst", "loss");
  for (size_t k = 0; k < md->speeds.n; k++) {
    const bd_sim_speed *s = &res[k];
    printf("  %9.3f %9.2f %9.4f %9.4f %9.4f %9.4f %9.4f %8.3f %6zu\n", s->speed, cli_val(s->speed, BD_Q_SPEED),
           s->daf_deflection.mean, s->daf_moment.mean, s->daf_moment.sd,
           s->daf_moment.characteristic, s->fdaf_moment.mean, s->max_force_ratio,
           s->contact_losses);
  }
  const bd_sim_speed *c = &res[sum->i_critical], *mm = &res[sum->i_moment];
  printf("Maximum mean deflection DAF %.4f at %.3f m/s (%s): critical speed\n",
         c->daf_deflection.mean, c->speed, cli_q(c->speed, BD_Q_SPEED, 2));
  printf("Maximum mean moment DAF (DAmF) %.4f at %.3f m/s (%s); characteristic (mean + %.3g sd) "
         "%.4f\n",
         mm->daf_moment.mean, mm->speed, cli_q(mm->speed, BD_Q_SPEED, 2), md->analysis.characteristic_k,
         res[sum->i_characteristic].daf_moment.characteristic);
  cli_print_convergence(sum);
}

void cli_print_convergence(const bd_sim_summary *sum) {
  if (sum->convergence_checked) {
    printf("Convergence: dt/2 = %.3g s at the critical speed changes the moment DAF by %.3f%% "
           "(deflection %.3f%%",
           sum->convergence_dt, 100.0 * sum->convergence_change,
           100.0 * sum->convergence_change_deflection);
    if (sum->convergence_change_reaction >= 0.0)
      printf(", reactions up to %.3f%%", 100.0 * sum->convergence_change_reaction);
    printf(")");
    if (sum->convergence_change > BD_SIM_CONVERGENCE_LIMIT)
      printf("  WARNING: above %.1f%%, %s", 100.0 * BD_SIM_CONVERGENCE_LIMIT,
             bd_plausibility_dt_advice(sum));
    printf("\n");
  }
  if (sum->modes_checked) {
    printf("Modes: %zu instead of %zu modes at the critical speed change the moment DAF by "
           "%.3f%% (deflection %.3f%%",
           sum->modes_n_check, sum->modes_n, 100.0 * sum->modes_change,
           100.0 * sum->modes_change_deflection);
    if (sum->modes_change_reaction >= 0.0)
      printf(", reactions up to %.3f%%", 100.0 * sum->modes_change_reaction);
    printf(")%s\n", sum->modes_change > BD_SIM_CONVERGENCE_LIMIT
                        ? "  WARNING: above 0.5%, " BD_PLAUS_MODES_ADVICE
                        : "");
  }
}

static void warnings(const bd_model *md, const bd_sim_speed *res) {
  size_t losses = 0;
  for (size_t k = 0; k < md->speeds.n; k++) losses += res[k].contact_losses;
  if (losses)
    fprintf(stderr, "bridgedyn: warning: %zu loss%s of tyre contact (the wheel left the deck); "
                    "see results[].contact_loss\n", losses, losses > 1 ? "es" : "");
  for (size_t k = 0; k < md->n_vehicles; k++)
    if (fabs(md->vehicles[k].initial_bounce) > 1.0)
      fprintf(stderr, "bridgedyn: warning: $.vehicles[%zu].initial_bounce: |A_v| = %.3g > 1 "
                      "means loss of contact on entry\n", k, fabs(md->vehicles[k].initial_bounce));
}

void cli_print_simulate_interaction(const bd_model *md, const bd_job_simulate_result *r) {
  print_table(md, r->sim, &r->summary);
  warnings(md, r->sim);
  cli_print_warnings(stdout, "Warnings", &r->warnings, r->n_vehicle_warnings);
}
