/* test_deck_reaction.c - support reactions of the decks with width
 * (deck_reaction.h, recorded by deck_mf.h and deck_resp.h).
 *
 * References and tolerances:
 *  - statics: at rest (q = f / omega^2) the reaction is the lever rule
 *    F (1 - x / L) exactly, at any transverse position (1e-10 relative: the
 *    rounding of the FE influence line); the static maximum of the [GuptaTraillNash1980] two-axle
 *    vehicle is P (2 - s / L) (1e-9);
 *  - the modal participation Gamma_i of the support line: closed form
 *    m sqrt(2 / (m L)) L / (n pi) for the sine modes of beam_torsion and for
 *    the plate's modes (m, 1), which are exact beam modes when D1 = 0
 *    (1e-8: the Gauss rule across the width); torsion modes none (1e-12);
 *  - on its axis and off it, beam_torsion gives model A's reactions: static
 *    maximum (1e-9) and DAF (1e-3 of the increment; the two solvers sample
 *    the peaks differently), on one simple span and on two continuous spans
 *    (FE modes), and with interaction (the HS20-44 friction vehicle on the
 *    entry ramp, braking: the tyre forces are model A's, test_vbi_deck.c);
 *  - a plate with Dy and Dxy 1e4 times larger gives the beam's reaction DAF
 *    (1 % of the increment, as the deflection in test_deck_mf.c);
 *  - equilibrium: a crawling vehicle (0.05 m/s) has a reaction DAF of 1 and
 *    R_0 + R_L = the axle loads on the deck at every step of its history
 *    (1e-3 of the load: the dynamic part vanishing);
 *  - the time history (bd_deck_mf_history) is the crossing: one row per step
 *    and the start, its largest deflection the DAmF's numerator (exact).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "bridgedyn/deck_mf.h"
#include "bridgedyn/moving_force.h"
#include "bridgedyn/vbi_deck.h"
#include "gupta1980.h"
#include "harness.h"

#define NP 41
#define P_AXLE 1.42336e5
#define S_AXLE 4.267

static bd_deck_vehicle gupta_vehicle(double y, double track) {
  bd_deck_vehicle v = {2, {P_AXLE, P_AXLE}, {0.0, S_AXLE}, y, track};
  return v;
}

typedef struct {
  size_t rows;
  double worst; /* max |R_0 + R_L - loads on the deck| / P */
  double L;
  double wmax;  /* the largest deflection of the rows */
} eq_ctx;

static void eq_row(void *ctx, const bd_deck_history_row *row) {
  eq_ctx *c = ctx;
  double on = 0.0;
  for (size_t j = 0; j < row->n_axles; j++) {
    double x = row->x_front - (j ? S_AXLE : 0.0);
    if (x >= 0.0 && x <= c->L) on += row->axle_force[j];
  }
  c->rows++;
  c->wmax = fmax(c->wmax, row->deflection);
  c->worst = fmax(c->worst, fabs(row->reaction[0] + row->reaction[1] - on) / P_AXLE);
}

/* One crossing of the deck b at points along y = 0; hist may be NULL. */
static int deck_run(const bd_bridge *b, const bd_deck_vehicle *v, double speed, size_t n_modes,
                    bd_deck_mf_result *r, eq_ctx *hist) {
  bd_error err;
  bd_error_init(&err);
  double L = bd_bridge_length(b), lines[2];
  bd_load_point pts[NP];
  for (int k = 0; k < NP; k++) pts[k] = (bd_load_point){L * k / (NP - 1.0), 0.0};
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = n_modes;
  bd_deck_modes *d = NULL;
  bd_deck_static *s = NULL;
  bd_deck_static_params sp = bd_deck_static_params_default();
  sp.n_terms = 100;
  size_t nl = bd_deck_vehicle_lines(v, lines);
  bd_deck_mf_params p = bd_deck_mf_params_default();
  bd_deck_mf *mf = NULL;
  int ok = bd_deck_modes_solve(b, &mp, &d, &err) == BD_OK &&
           bd_deck_static_alloc(b, pts, NP, lines, nl, &sp, &s, &err) == BD_OK &&
           bd_deck_mf_alloc(d, s, pts, NP, v, &p, &mf, &err) == BD_OK &&
           bd_deck_mf_history(mf, speed, hist ? eq_row : NULL, hist, r, &err) == BD_OK;
  if (!ok) printf("  deck run: %s\n", err.message);
  bd_deck_mf_free(mf);
  bd_deck_modes_free(d);
  bd_deck_static_free(s);
  return ok;
}

/* The beam's moving-force result on b's bending beam (model A). */
static int beam_run(const bd_bridge *b, size_t n_modes, double speed, bd_mf_result *mr) {
  bd_bridge beam = *b;
  beam.type = BD_DECK_BEAM;
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = n_modes;
  bd_modes *m = NULL;
  bd_response *resp = NULL;
  bd_error err;
  bd_error_init(&err);
  bd_response_params rp = bd_response_params_default();
  bd_deck_vehicle v = gupta_vehicle(0.0, 0.0);
  bd_mf_params p = bd_mf_params_default();
  p.force_recursion = 1;
  int ok = bd_modes_solve(&beam, &mp, &m, &err) == BD_OK &&
           bd_response_alloc(m, &rp, NULL, 0, &resp, &err) == BD_OK &&
           bd_moving_force_run(m, resp, v.load, v.offset, 2, speed, &p, NULL, NULL, mr, &err) ==
               BD_OK;
  if (!ok) printf("  beam run: %s\n", err.message);
  bd_response_free(resp);
  bd_modes_free(m);
  return ok;
}

static void test_statics_and_gamma(void) {
  bd_bridge bt = gupta_model_b(), pl = gupta_model_c(1.0);
  const bd_bridge *bs[2] = {&bt, &pl};
  double L = 18.288;
  for (int k = 0; k < 2; k++) {
    bd_modes_params mp = bd_modes_params_default();
    mp.n_modes = 10;
    bd_deck_modes *d = NULL;
    bd_deck_reactions *r = NULL;
    bd_error err;
    bd_error_init(&err);
    bd_deck_vehicle v = gupta_vehicle(1.5, 1.8);
    if (bd_deck_modes_solve(bs[k], &mp, &d, &err) != BD_OK ||
        bd_deck_reactions_alloc(d, v.load, v.offset, 2, 0.0, &r, &err) != BD_OK) {
      bd_test(0, "set-up: %s", err.message);
      bd_deck_modes_free(d);
      continue;
    }
    const char *name = k ? "plate" : "beam_torsion";
    bd_test_int((long)bd_deck_reactions_count(r), 2, "%s: two support lines", name);
    double x = 5.0, F = 1.0e5, qd[BD_MAX_MODES] = {0.0}, R[2];
    bd_deck_reactions_eval(r, 1, &x, &F, qd, R);
    bd_test_rel(R[0], F * (1.0 - x / L), 1e-10, "%s: at rest the lever rule, left", name);
    bd_test_rel(R[1], F * x / L, 1e-10, "%s: at rest the lever rule, right", name);
    bd_test_rel(bd_deck_reactions_static_max(r, 0), P_AXLE * (2.0 - S_AXLE / L), 1e-9,
                "%s: static maximum P (2 - s / L) [N]", name);
    double mass = k ? pl.plate.mass_per_area * pl.width : bt.segment[0].mass;
    for (size_t i = 0; i < bd_deck_modes_count(d); i++) {
      size_t m, n;
      bd_deck_modes_order(d, i, &m, &n);
      bd_mode_kind kind = bd_deck_modes_kind(d, i);
      double om = bd_deck_modes_omega(d, i), g = bd_deck_reactions_modal(r, 0)[i] / (om * om);
      if (kind == BD_MODE_TORSION) {
        bd_test(fabs(g) <= 1e-12, "%s: torsion mode %zu has no reaction (%g)", name, i + 1, g);
      } else if (kind == BD_MODE_BENDING || n == 1) {
        double ref = mass * sqrt(2.0 / (mass * L)) * L / ((double)m * M_PI);
        bd_test_rel(fabs(g), ref, 1e-8, "%s: Gamma of mode %zu (m = %zu) closed form", name,
                    i + 1, m);
      }
    }
    bd_deck_reactions_free(r);
    bd_deck_modes_free(d);
  }
}

/* The bending modes among the n lowest of deck b. */
static size_t bending_modes(const bd_bridge *b, size_t n) {
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = n;
  bd_deck_modes *d = NULL;
  bd_error err;
  bd_error_init(&err);
  size_t nb = 0;
  if (bd_deck_modes_solve(b, &mp, &d, &err) == BD_OK)
    for (size_t i = 0; i < bd_deck_modes_count(d); i++)
      nb += bd_deck_modes_kind(d, i) == BD_MODE_BENDING;
  bd_deck_modes_free(d);
  return nb;
}

static void test_beam_torsion_is_model_a(void) {
  bd_bridge bt = gupta_model_b();
  const double speeds[2] = {6.096, 27.432};
  for (int k = 0; k < 2; k++) {
    bd_mf_result mr;
    bd_deck_mf_result on, off;
    bd_deck_vehicle va = gupta_vehicle(0.0, 0.0), ve = gupta_vehicle(2.0, 1.8);
    if (!beam_run(&bt, 3, speeds[k], &mr) || !deck_run(&bt, &va, speeds[k], 7, &on, NULL) ||
        !deck_run(&bt, &ve, speeds[k], 7, &off, NULL))
      continue;
    for (size_t s = 0; s < 2; s++) {
      const bd_deck_reaction *g = &on.reaction[s];
      const bd_daf_support *a = &mr.daf.support[s];
      bd_test_rel(g->static_max, a->static_max_reaction, 1e-9,
                  "beam_torsion on its axis: static max reaction %zu = model A's [N]", s);
      bd_test(fabs(g->daf - a->daf_reaction) <= 1e-3 * fabs(a->daf_reaction - 1.0),
              "beam_torsion on its axis, %.3f m/s: reaction %zu DAF %.6f vs model A %.6f",
              speeds[k], s, g->daf, a->daf_reaction);
      bd_test_rel(off.reaction[s].dynamic_max, g->dynamic_max, 1e-9,
                  "beam_torsion, eccentric 2 m: reaction %zu = on the axis (torsion adds none)", s);
    }
  }
  /* two continuous spans: the FE modes and the interior support */
  double spans[2] = {15.0, 15.0};
  bd_bridge c = bd_bridge_continuous(2, spans, 1.942e9, 6037.0, 0.02);
  c.type = BD_DECK_BEAM_TORSION;
  c.width = 9.144;
  c.GJ[0] = 1.353e9;
  c.polar_inertia[0] = 4.144e4;
  bd_mf_result mr;
  bd_deck_mf_result on;
  bd_deck_vehicle ve = gupta_vehicle(1.0, 1.8);
  size_t nb = bending_modes(&c, 8); /* model A with the same bending modes */
  if (beam_run(&c, nb, 20.0, &mr) && deck_run(&c, &ve, 20.0, 8, &on, NULL)) {
    const bd_deck_reaction *g = &on.reaction[on.reaction_governing];
    bd_test_int((long)on.n_reactions, 3, "continuous: three supports");
    bd_test_int((long)g->support, (long)mr.daf.support_static_reaction,
                "continuous: the governing support is model A's");
    bd_test_rel(g->static_max, mr.daf.static_max_reaction, 1e-9,
                "continuous beam_torsion: static max reaction = model A's [N]");
    bd_test(fabs(g->daf - mr.daf.daf_reaction) <= 1e-3 * fabs(mr.daf.daf_reaction - 1.0),
            "continuous beam_torsion, eccentric: reaction DAF %.6f vs model A %.6f", g->daf,
            mr.daf.daf_reaction);
  }
}

static void test_stiff_plate_and_equilibrium(void) {
  bd_bridge stiff = gupta_model_c(1e4), pl = gupta_model_c(1.0);
  bd_mf_result mr;
  bd_deck_mf_result r;
  bd_deck_vehicle v = gupta_vehicle(0.0, 1.8);
  if (beam_run(&stiff, 5, 15.24, &mr) && deck_run(&stiff, &v, 15.24, 5, &r, NULL)) {
    for (size_t s = 0; s < 2; s++)
      bd_test(fabs(r.reaction[s].daf - mr.daf.support[s].daf_reaction) <=
                  1e-2 * fabs(mr.daf.support[s].daf_reaction - 1.0),
              "stiff plate: reaction %zu DAF %.6f vs the beam %.6f", s, r.reaction[s].daf,
              mr.daf.support[s].daf_reaction);
  }
  eq_ctx c = {0, 0.0, 18.288, -HUGE_VAL};
  bd_deck_vehicle ve = gupta_vehicle(2.0, 1.8);
  if (deck_run(&pl, &ve, 0.05, 10, &r, &c)) {
    bd_test(c.rows == bd_deck_mf_params_default().steps_per_crossing + 1,
            "history: one row per step and the start (%zu)", c.rows);
    bd_test(c.worst <= 1e-3, "crawling plate: R_0 + R_L = the loads on the deck (%.2e P)",
            c.worst);
    bd_test_abs(r.reaction[0].daf, 1.0, 1e-3, "crawling plate: reaction DAF 1");
    bd_test_rel(c.wmax, r.dynamic_at, 1e-15,
                "history: the rows' largest deflection is the DAmF's dynamic maximum [m]");
  }
}

/* Interaction: model B with the HS20-44 friction vehicle on its axis over the
 * entry ramp, braking (the [GuptaTraillNash1980] case of test_vbi_deck.c,
 * whose tyre forces are model A's): the reactions recorded by deck_resp.h
 * against the beam's response.h on the same crossing. */
static void test_interaction_is_model_a(void) {
  bd_error err;
  bd_error_init(&err);
  bd_bridge bt = gupta_model_b(), beam = bt;
  beam.type = BD_DECK_BEAM;
  bd_modes_params mp = bd_modes_params_default();
  mp.n_modes = 3;
  bd_modes *m = NULL;
  bd_deck_modes *d = NULL;
  bd_response *r = NULL;
  bd_deck_static *s = NULL;
  bd_deck_resp *dr = NULL;
  bd_response_params rp = bd_response_params_default();
  bd_road *road = gupta_ramp_road(0.02743, 18.288);
  bd_vbi_vehicle v = gupta_vbi_hs20(9.144, 1);
  v.track = 1.8;
  bd_vbi_params p = bd_vbi_params_default();
  bd_deck_vehicle dv;
  bd_load_point pts[NP];
  for (int k = 0; k < NP; k++) pts[k] = (bd_load_point){18.288 * k / (NP - 1.0), 0.0};
  double lines[2];
  bd_deck_static_params sp = bd_deck_static_params_default();
  sp.n_terms = 100;
  bd_vbi_result rb;
  bd_vbi_deck_result rd;
  int ok = bd_modes_solve(&beam, &mp, &m, &err) == BD_OK &&
           bd_response_alloc(m, &rp, NULL, 0, &r, &err) == BD_OK &&
           bd_vbi_run(m, r, road, &v, 1, &p, NULL, NULL, &rb, &err) == BD_OK;
  mp.n_modes = 7; /* the same 3 bending modes and 4 torsion modes */
  ok = ok && bd_deck_modes_solve(&bt, &mp, &d, &err) == BD_OK &&
       bd_vbi_deck_vehicle(&v, &dv, &err) == BD_OK;
  size_t nl = bd_deck_vehicle_lines(&dv, lines);
  ok = ok && bd_deck_static_alloc(&bt, pts, NP, lines, nl, &sp, &s, &err) == BD_OK &&
       bd_deck_resp_alloc(d, s, pts, NP, &dv, 2001, 0.0, 0, &dr, &err) == BD_OK &&
       bd_vbi_deck_run(d, dr, road, &v, &p, &rd, &err) == BD_OK;
  if (!ok) printf("  interaction: %s\n", err.message);
  bd_deck_reaction rx[BD_DECK_MAX_SUPPORTS];
  size_t n = ok ? bd_deck_resp_reaction_extremes(dr, rx) : 0;
  bd_test(ok && n == 2, "interaction: two support lines");
  for (size_t k = 0; k < n; k++) {
    const bd_daf_support *a = &rb.daf.support[k];
    bd_test_rel(rx[k].static_max, a->static_max_reaction, 1e-9,
                "interaction: static max reaction %zu = model A's [N]", k);
    bd_test(fabs(rx[k].daf - a->daf_reaction) <= 1e-3 * fabs(a->daf_reaction - 1.0),
            "interaction, ramp and braking: reaction %zu DAF %.6f vs model A %.6f", k, rx[k].daf,
            a->daf_reaction);
  }
  bd_deck_resp_free(dr);
  bd_deck_static_free(s);
  bd_deck_modes_free(d);
  bd_response_free(r);
  bd_modes_free(m);
  bd_road_free(road);
}

int main(void) {
  test_statics_and_gamma();
  test_interaction_is_model_a();
  test_beam_torsion_is_model_a();
  test_stiff_plate_and_equilibrium();
  return bd_test_summary();
}
