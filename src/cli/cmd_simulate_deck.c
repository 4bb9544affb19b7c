/* cmd_simulate_deck.c - the text output of `simulate` on a deck with width
 * (bridge.type beam_torsion or plate; cli_simulate.h): per speed the DAmF at
 * the point of the largest static deflection and the FDAmF, in the
 * project's display units (the speed also in m/s, as the input gives it); the
 * largest DAmF of the moment and the largest reaction DAF. */
#include <stdio.h>

#include "cli.h"
#include "cli_simulate.h"

void cli_print_simulate_deck(const bd_model *md, const bd_job_simulate_result *r) {
  const bd_simulate_deck_result *d = r->deck;
  const bd_load_point *pt = d->point;
  printf("Moving wheel forces on the %s deck (width %s): %s, centre line y = %s, "
         "track %s; %zu modes, %zu response points\n",
         bd_deck_type_name(md->bridge.type), cli_q(md->bridge.width, BD_Q_LENGTH, 3),
         md->vehicle.name, cli_q(d->vehicle.y, BD_Q_LENGTH, 3),
         cli_q(d->vehicle.track, BD_Q_LENGTH, 3), bd_deck_modes_count(d->modes), d->n_points);
  printf("  %10s %10s %10s %10s %10s %12s %10s %10s\n", "v [m/s]", cli_head("v", BD_Q_SPEED),
         "DAmF", cli_head("x", BD_Q_LENGTH), cli_head("y", BD_Q_LENGTH),
         cli_head("static", BD_Q_SMALL_LENGTH), "FDAmF", cli_head("y_F", BD_Q_LENGTH));
  for (size_t k = 0; k < d->n_speeds; k++) {
    const bd_deck_mf_result *x = &d->result[k];
    /* 4 significant digits: 3 decimals of an inch would leave 2 of a small deflection */
    printf("  %10.3f %10.2f %10.4f %10.3f %10.3f %#12.4g %10.4f %10.3f\n", x->speed,
           cli_val(x->speed, BD_Q_SPEED), x->daf, cli_val(pt[x->point_static].x, BD_Q_LENGTH),
           cli_val(pt[x->point_static].y, BD_Q_LENGTH), cli_val(x->static_max, BD_Q_SMALL_LENGTH),
           x->fdaf, cli_val(pt[x->point_dynamic].y, BD_Q_LENGTH));
  }
  printf("Largest DAmF %.4f at %.3f m/s (%s)\n", d->result[d->i_max].daf, d->result[d->i_max].speed,
         cli_q(d->result[d->i_max].speed, BD_Q_SPEED, 2));
  size_t km = d->i_moment;
  printf("Largest DAmF of the moment %.4f at %.3f m/s (%s, at x = %s, y = %s)\n",
         d->result[km].moment.daf, d->result[km].speed,
         md->bridge.type == BD_DECK_PLATE ? "Mx per unit width" : "section moment",
         cli_q(pt[d->result[km].moment.point_static].x, BD_Q_LENGTH, 3),
         cli_q(pt[d->result[km].moment.point_static].y, BD_Q_LENGTH, 3));
  const bd_deck_mf_result *xr = &d->result[d->i_reaction];
  if (xr->n_reactions) cli_print_deck_reaction(&xr->reaction[xr->reaction_governing], xr->speed);
  cli_print_convergence(&d->summary);
}

void cli_print_deck_reaction(const bd_deck_reaction *g, double speed) {
  printf("Largest reaction DAF %.4f at %.3f m/s (%s; support %zu at x = %s, static %s, dynamic %s)\n",
         g->daf, speed, cli_q(speed, BD_Q_SPEED, 2), g->support, cli_q(g->x, BD_Q_LENGTH, 3),
         cli_q(g->static_max, BD_Q_FORCE, 1), cli_q(g->dynamic_max, BD_Q_FORCE, 1));
}

