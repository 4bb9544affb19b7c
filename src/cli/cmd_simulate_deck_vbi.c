/* cmd_simulate_deck_vbi.c - the text output of `simulate` on a deck with
 * width with vehicle-bridge interaction (cli_simulate.h; the sweep is the
 * library's, simulate.h bd_simulate_deck_vbi): per speed the mean DAmF of
 * the deflection and of the moment over the road profiles, with the points
 * of their largest static values (profile 0), in the project's display
 * units (the speed also in m/s, as the input gives it). */
#include <stdio.h>

#include "cli.h"
#include "cli_simulate.h"

void cli_print_simulate_deck_vbi(const bd_model *md, const bd_job_simulate_result *r) {
  const bd_simulate_deck_vbi_result *d = r->deck_vbi;
  const bd_load_point *pt = d->point;
  printf("Vehicle-bridge interaction on the %s deck (width %s): %s, centre line y = %s, "
         "track %s; %zu modes, %zu response points, %zu road profile(s)\n",
         bd_deck_type_name(md->bridge.type), cli_q(md->bridge.width, BD_Q_LENGTH, 3),
         md->vehicles[0].vehicle.name, cli_q(d->y, BD_Q_LENGTH, 3), cli_q(d->track, BD_Q_LENGTH, 3),
         bd_deck_modes_count(d->modes), d->n_points, d->n_roads);
  const bd_vehicle *v = &md->vehicles[0].vehicle;
  if (bd_vehicle_has_roll(v)) { /* the roll DOF is on: say so, with the inertias */
    printf("  roll: on, each axle two wheels on y +- track/2; roll inertia per body [kg m^2]:");
    for (size_t b = 0; b < v->n_bodies; b++) printf(" %.5g", v->body[b].roll_inertia);
    printf("\n");
  }
  printf("  %10s %10s %10s %10s %10s %10s %10s %10s\n", "v [m/s]", cli_head("v", BD_Q_SPEED),
         "DAmF w", cli_head("x", BD_Q_LENGTH), cli_head("y", BD_Q_LENGTH), "DAmF M",
         cli_head("x_M", BD_Q_LENGTH), cli_head("y_M", BD_Q_LENGTH));
  for (size_t k = 0; k < d->n_speeds; k++) {
    const bd_simulate_deck_vbi_speed *s = &d->result[k];
    const bd_deck_daf *w = &s->first.deflection, *m = &s->first.moment;
    printf("  %10.3f %10.2f %10.4f %10.3f %10.3f %10.4f %10.3f %10.3f\n", s->speed,
           cli_val(s->speed, BD_Q_SPEED), s->daf_deflection.mean,
           cli_val(pt[w->point_static].x, BD_Q_LENGTH), cli_val(pt[w->point_static].y, BD_Q_LENGTH),
           s->daf_moment.mean, cli_val(pt[m->point_static].x, BD_Q_LENGTH),
           cli_val(pt[m->point_static].y, BD_Q_LENGTH));
  }
  printf("Largest DAmF of the moment %.4f at %.3f m/s (%s)\n", d->result[d->i_max].daf_moment.mean,
         d->result[d->i_max].speed, cli_q(d->result[d->i_max].speed, BD_Q_SPEED, 2));
  if (d->n_roads > 1) {
    const bd_stats *c = &d->result[d->i_characteristic].daf_moment;
    printf("Characteristic DAmF of the moment (mean + %g sd over the profiles) %.4f at %.3f m/s "
           "(%s)\n",
           c->k, c->characteristic, d->result[d->i_characteristic].speed,
           cli_q(d->result[d->i_characteristic].speed, BD_Q_SPEED, 2));
  }
  const bd_simulate_deck_vbi_speed *xr = &d->result[d->i_reaction];
  if (xr->n_reactions) cli_print_deck_reaction(&xr->reaction[xr->reaction_governing], xr->speed);
  cli_print_convergence(&d->summary);
}
