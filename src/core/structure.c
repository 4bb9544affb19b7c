/* structure.c - the bridge a solver sees (structure.h): one switch over the
 * bridge types for the length, the modal frequencies and the mode shapes at
 * a load point.
 *
 * Why the beam evaluates an axle once: its modes do not depend on y, so the
 * mean over the wheel lines is its value at x (evaluating it twice would
 * cost a second evaluation and give the same numbers).
 */
#include "bridgedyn/structure.h"

#include <string.h>

bd_structure bd_structure_beam(const bd_modes *m) { return (bd_structure){m, NULL}; }
bd_structure bd_structure_deck(const bd_deck_modes *d) { return (bd_structure){NULL, d}; }

const bd_bridge *bd_structure_bridge(const bd_structure *s) {
  return s->beam ? bd_modes_bridge(s->beam) : s->deck ? bd_deck_modes_bridge(s->deck) : NULL;
}

double bd_structure_length(const bd_structure *s) {
  return s->beam ? bd_modes_length(s->beam)
         : s->deck ? bd_bridge_length(bd_deck_modes_bridge(s->deck))
                   : 0.0;
}

size_t bd_structure_modes(const bd_structure *s) {
  return s->beam ? bd_modes_count(s->beam) : s->deck ? bd_deck_modes_count(s->deck) : 0;
}

double bd_structure_omega(const bd_structure *s, size_t i) {
  return s->beam ? bd_modes_omega(s->beam, i) : bd_deck_modes_omega(s->deck, i);
}

double bd_structure_damping(const bd_structure *s, size_t i) {
  return s->beam ? bd_modes_damping(s->beam, i) : bd_deck_modes_damping(s->deck, i);
}

void bd_structure_eval(const bd_structure *s, bd_load_point p, double *phi, double *dphi) {
  if (s->beam) bd_modes_eval_at(s->beam, p, phi, dphi, NULL);
  else if (s->deck && dphi) bd_deck_modes_eval_dx(s->deck, p, phi, dphi);
  else if (s->deck) bd_deck_modes_eval(s->deck, p, phi, NULL);
}

void bd_structure_eval_axle(const bd_structure *s, double x, const double *y, size_t n_lines,
                            double *phi, double *dphi) {
  if (s->beam) { /* every step of a crossing: straight to the beam's modes */
    bd_modes_eval(s->beam, x, phi, dphi, NULL);
    return;
  }
  bd_structure_eval(s, (bd_load_point){x, y[0]}, phi, dphi);
  if (n_lines < 2) return;
  size_t nm = bd_structure_modes(s);
  double p2[BD_MAX_MODES], d2[BD_MAX_MODES];
  bd_structure_eval(s, (bd_load_point){x, y[1]}, p2, dphi ? d2 : NULL);
  for (size_t i = 0; i < nm; i++) phi[i] = 0.5 * (phi[i] + p2[i]);
  for (size_t i = 0; dphi && i < nm; i++) dphi[i] = 0.5 * (dphi[i] + d2[i]);
}
