/* bridgedyn/deck_reaction.h - support reactions of a deck with width (deck.h:
 * beam_torsion, plate; the beam too): the total reaction of each support line
 * under a vehicle's wheel forces and the deck's modal coordinates.
 *
 * Method (the "static + dynamic correction" form of deck_resp.h, applied to
 * the reaction; the same choice as response.h makes for the beam):
 *   R_k(t) = sum_j F_j RIL_k(x_j) + sum_i r_ik (q_i - f_i / omega_i^2),
 *   r_ik = omega_i^2 Gamma_ik,  Gamma_ik = integral over the deck of mu phi_i RIL_k dA,
 * RIL_k the exact reaction influence line of support k (influence.h) of the
 * deck's bending beam, mu the mass per area (beam types: per length, on the
 * axis).  Why: the total reaction of a support line does not depend on the
 * transverse position of a load, for both decks: the plate's end lines carry
 * the lever rule exactly (the plate is one simply supported span: moment
 * equilibrium about the other end line), and a fork support of beam_torsion
 * takes a load's torque P y as a torque, not as a vertical force, so its
 * vertical reaction is model A's.  The quasi-static part is therefore exact
 * whatever the number of modes, and the modal part is the reaction of the
 * inertia and damping forces: a mode shape q phi_i is held by the load
 * q omega_i^2 mu phi_i, whose reaction is the integral of it times RIL_k
 * (only phi is needed, no third derivative).  Torsion modes give no modal
 * reaction (phi = y theta: the mass is symmetric about the axis), so a
 * beam_torsion deck has model A's reactions at any eccentricity, continuous
 * spans included (the influence lines and the FE bending modes of the beam).
 * Quadrature: Gauss-Legendre, BD_DECK_REACTION_GAUSS points on
 * BD_DECK_REACTION_INTERVALS intervals per span along x (split at segment
 * ends) and, for the plate, on BD_DECK_REACTION_INTERVALS intervals across.
 * Units: reactions [N], positive upward; r_ik [N per unit modal coordinate].
 * Static extremes: bd_influence_extreme of the vehicle's static axle loads
 * (exact: every position with an axle on an influence-line node).
 *
 * Ownership: bd_deck_reactions_alloc allocates, bd_deck_reactions_free
 * (NULL-safe); d must outlive it.  Evaluation is read-only, thread-safe,
 * allocation-free.
 */
#ifndef BRIDGEDYN_DECK_REACTION_H
#define BRIDGEDYN_DECK_REACTION_H

#include <stddef.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/deck_modes.h"
#include "bridgedyn/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BD_DECK_REACTION_GAUSS 6
#define BD_DECK_REACTION_INTERVALS 48

typedef struct bd_deck_reactions bd_deck_reactions;

/* The reactions of every restrained support (not BD_SUPPORT_FREE) of d's
 * bridge for the vehicle's static axle loads load[n] [N] at offset[n] [m]
 * behind the front axle (their static extremes); static_step [m] as
 * bd_influence_extreme (0: length / 2000). */
bd_status bd_deck_reactions_alloc(const bd_deck_modes *d, const double *load,
                                  const double *offset, size_t n, double static_step,
                                  bd_deck_reactions **out, bd_error *err);
void bd_deck_reactions_free(bd_deck_reactions *r);

/* Supports with a reaction, left to right; k below is 0..count-1. */
size_t bd_deck_reactions_count(const bd_deck_reactions *r);
size_t bd_deck_reactions_support(const bd_deck_reactions *r, size_t k); /* support index */
double bd_deck_reactions_x(const bd_deck_reactions *r, size_t k);       /* [m] */
/* The largest and smallest static reaction over the crossing [N]. */
double bd_deck_reactions_static_max(const bd_deck_reactions *r, size_t k);
double bd_deck_reactions_static_min(const bd_deck_reactions *r, size_t k);
/* r_ik of support k, bd_deck_modes_count entries [N]. */
const double *bd_deck_reactions_modal(const bd_deck_reactions *r, size_t k);
/* The static reaction of support k under the forces F[j] [N] at x[j] [m]
 * (whatever their transverse position; off the bridge: nothing). */
double bd_deck_reactions_static(const bd_deck_reactions *r, size_t k, size_t n, const double *x,
                                const double *F);
/* Every support's total reaction into out[count]: the static part of F at
 * x plus sum_i r_ik qd_i, qd = q - f / omega^2 the dynamic correction. */
void bd_deck_reactions_eval(const bd_deck_reactions *r, size_t n, const double *x,
                            const double *F, const double *qd, double *out);

/* The extremes between two instants of a crossing: the static reaction
 * jumps where an axle enters or leaves the deck and has a kink where it
 * passes an interior support, so a sampled history misses its peaks.  For
 * every axle j passing a support between x0[j] and x1[j] (either way), the
 * reactions at that instant, the positions, forces F and dynamic
 * corrections qd linear in time between the two instants (qd is continuous
 * there: the mode shapes vanish at the supports) and the axle exactly on the
 * support, raise max[k] and lower min[k] (count entries).  No allocation. */
void bd_deck_reactions_between(const bd_deck_reactions *r, size_t n, const double *x0,
                               const double *x1, const double *F0, const double *F1,
                               const double *qd0, const double *qd1, double *max, double *min);

/* The method in words, for the JSON and the sheet. */
const char *bd_deck_reaction_rule(void);

#ifdef __cplusplus
}
#endif

#endif
