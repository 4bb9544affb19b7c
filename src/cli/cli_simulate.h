/* cli_simulate.h - the text tables of `simulate`, one file per kind of
 * sweep (job.h bd_job_sim_kind): cmd_simulate.c (constant forces, and the
 * command), cmd_simulate_vbi.c (interaction), cmd_simulate_deck.c (a deck
 * with width).  Only cmd_simulate.c calls them. */
#ifndef BD_CLI_SIMULATE_H
#define BD_CLI_SIMULATE_H

#include "bridgedyn/job.h"

/* The interaction table, the contact and entry warnings (stderr) and the
 * sweep's findings from r->n_vehicle_warnings on (stdout). */
void cli_print_simulate_interaction(const bd_model *md, const bd_job_simulate_result *r);

/* The deck table. */
void cli_print_simulate_deck(const bd_model *md, const bd_job_simulate_result *r);
/* The same with interaction (cmd_simulate_deck_vbi.c). */
void cli_print_simulate_deck_vbi(const bd_model *md, const bd_job_simulate_result *r);
/* The line of a deck sweep's largest reaction DAF (cmd_simulate_deck.c): g
 * at speed [m/s]. */
void cli_print_deck_reaction(const bd_deck_reaction *g, double speed);

/* The lines of the convergence checks of a sweep's summary (dt/2, twice the
 * modes; the beam's and the decks', simulate.h), with a warning above
 * BD_SIM_CONVERGENCE_LIMIT. */
void cli_print_convergence(const bd_sim_summary *sum);

#endif
