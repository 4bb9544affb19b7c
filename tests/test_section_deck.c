/* test_section_deck.c - the deck properties derived from a section
 * (bd_section_torsion and bd_section_plate, src/core/section.c), against the
 * closed forms of README "Decks with width", computed here by hand.
 *
 * References (all closed forms, so the tolerance is rounding only, 1e-12):
 *  - torsion of a solid rectangle w x d, w >= d (Roark's Formulas):
 *    J = w d^3 / 3 (1 - 0.63 d / w), G = E / (2 (1 + nu));
 *  - polar mass inertia of the rectangle per length plus the superimposed dead
 *    load spread over the width: I_p = rho w d (w^2 + d^2) / 12 + sdl w^2 / 12;
 *    with radius_of_gyration r: I_p = m r^2;
 *  - isotropic plate (Timoshenko & Woinowsky-Krieger ch. 11):
 *    D = E d^3 / (12 (1 - nu^2)), D1 = nu D, Dxy = (1 - nu) D / 2;
 *  - composite: Dx = EI / width, the slab's Dy, D1, Dxy; mass_per_area = m / width.
 */
#include "bridgedyn/section.h"
#include "harness.h"

/* Slab 4 m x 0.5 m, E = 3e10 Pa, rho = 2500 kg/m^3, sdl = 600 kg/m, nu = 0.2:
 * m = 2500 * 4 * 0.5 + 600 = 5600 kg/m. */
static bd_section slab(void) {
  return (bd_section){.kind = BD_SECTION_SLAB, .width = 4.0, .depth = 0.5, .E = 3e10,
                      .density = 2500.0, .superimposed_dead_load = 600.0};
}

static void test_torsion_slab(void) {
  bd_section s = slab();
  bd_error err;
  bd_error_init(&err);
  bd_test_int(bd_section_derive(&s, "$.bridge.section", &err), BD_OK, "slab derive");
  bd_test_rel(s.mass_per_length, 5600.0, 1e-14, "slab m [kg/m]");
  bd_test_int(bd_section_torsion(&s, 0.2, "$.bridge.section", &err), BD_OK, "slab torsion");
  /* G = 3e10 / 2.4 = 1.25e10 Pa; J = 4 * 0.125 / 3 * (1 - 0.63 * 0.125)
   * = 0.460625 / 3 m^4; GJ = 5757812500 / 3 N m^2 */
  bd_test_rel(s.GJ, 5757812500.0 / 3.0, 1e-12, "slab GJ = G J (Roark) [N m^2]");
  /* I_p = 2500 * 4 * 0.5 * (16 + 0.25) / 12 + 600 * 16 / 12 = 81250/12 + 800 */
  bd_test_rel(s.polar_inertia, 81250.0 / 12.0 + 800.0, 1e-12,
              "slab I_p = rho w d (w^2+d^2)/12 + sdl w^2/12 [kg m^2/m]");
  /* the sides swapped (d > w): the formula takes the longer side as w, so the
   * same J; the inertia is symmetric in w and d for the rectangle, the sdl
   * term uses the width: 2500 * 0.5 * 4 * 16.25 / 12 + 600 * 0.25 / 12 */
  bd_section t = slab();
  t.width = 0.5;
  t.depth = 4.0;
  bd_section_derive(&t, "$", NULL);
  bd_test_int(bd_section_torsion(&t, 0.2, "$", NULL), BD_OK, "tall slab torsion");
  bd_test_rel(t.GJ, 5757812500.0 / 3.0, 1e-12, "tall slab GJ: sides swapped");
  bd_test_rel(t.polar_inertia, 81250.0 / 12.0 + 12.5, 1e-12, "tall slab I_p");
  /* given values win over the slab's defaults */
  bd_section g = slab();
  g.GJ = 1.0e9;
  g.polar_inertia = 5000.0;
  bd_section_derive(&g, "$", NULL);
  bd_section_torsion(&g, 0.2, "$", NULL);
  bd_test_rel(g.GJ, 1.0e9, 0, "given GJ kept");
  bd_test_rel(g.polar_inertia, 5000.0, 0, "given I_p kept");
  /* a different nu moves G only: nu = 0.3, G = 3e10 / 2.6 */
  bd_section h = slab();
  bd_section_derive(&h, "$", NULL);
  bd_section_torsion(&h, 0.3, "$", NULL);
  bd_test_rel(h.GJ, 3e10 / 2.6 * 0.460625 / 3.0, 1e-12, "slab GJ with nu = 0.3");
}

static void test_radius_of_gyration(void) {
  bd_section s = slab();
  s.radius_of_gyration = 1.5;
  bd_section_derive(&s, "$", NULL);
  bd_test_int(bd_section_torsion(&s, 0.2, "$", NULL), BD_OK, "slab with r");
  bd_test_rel(s.polar_inertia, 5600.0 * 2.25, 1e-12, "r given: I_p = m r^2 (slab)");
  /* a direct section: GJ given, r gives I_p = 20000 * 2^2 */
  bd_section d = {.kind = BD_SECTION_DIRECT, .EI = 7e10, .mass_per_length = 20000.0,
                  .GJ = 3e10, .radius_of_gyration = 2.0};
  bd_section_derive(&d, "$", NULL);
  bd_test_int(bd_section_torsion(&d, 0.2, "$", NULL), BD_OK, "direct with GJ and r");
  bd_test_rel(d.polar_inertia, 80000.0, 1e-14, "r given: I_p = m r^2 (direct)");
  /* a direct section without GJ: an error naming where.GJ */
  d.GJ = 0.0;
  bd_error err;
  bd_error_init(&err);
  bd_test_int(bd_section_torsion(&d, 0.2, "$.bridge.section", &err), BD_ERR_INPUT,
              "direct without GJ refused");
  bd_test_contains(err.where, "$.bridge.section.GJ", "direct without GJ: where");
}

static void test_plate_slab(void) {
  bd_section s = slab();
  bd_section_derive(&s, "$", NULL);
  bd_plate_props p;
  bd_section_plate(&s, 4.0, 0.2, &p);
  /* D = 3e10 * 0.125 / (12 * 0.96) = 3.75e9 / 11.52 N m */
  const double D = 3.75e9 / 11.52;
  bd_test_rel(p.Dx, D, 1e-12, "slab plate Dx = D");
  bd_test_rel(p.Dy, D, 1e-12, "slab plate Dy = D");
  bd_test_rel(p.D1, 0.2 * D, 1e-12, "slab plate D1 = nu D");
  bd_test_rel(p.Dxy, 0.4 * D, 1e-12, "slab plate Dxy = (1 - nu) D / 2");
  bd_test_rel(p.mass_per_area, 1400.0, 1e-14, "slab mass_per_area = 5600 / 4 [kg/m^2]");
}

static void test_plate_composite(void) {
  /* bd_section_plate reads only the derived EI and mass of a composite (the
   * transformed section is tested in tests/test_section.c) and its slab's E and
   * thickness: set them directly.  Deck width 8 m, slab 0.2 m, E_c = 25e9 Pa,
   * EI = 8e9 N m^2, m = 5000 kg/m. */
  bd_section s = {.kind = BD_SECTION_COMPOSITE, .width = 8.0, .depth = 0.2, .E = 25e9,
                  .EI = 8e9, .mass_per_length = 5000.0};
  bd_plate_props p;
  bd_section_plate(&s, 8.0, 0.2, &p);
  /* slab: D = 25e9 * 0.008 / (12 * 0.96) = 2e8 / 11.52 N m */
  const double D = 2e8 / 11.52;
  bd_test_rel(p.Dx, 1e9, 1e-12, "composite plate Dx = EI / width = 8e9 / 8");
  bd_test_rel(p.Dy, D, 1e-12, "composite plate Dy = slab D");
  bd_test_rel(p.D1, 0.2 * D, 1e-12, "composite plate D1 = nu D (slab)");
  bd_test_rel(p.Dxy, 0.4 * D, 1e-12, "composite plate Dxy = (1 - nu) D / 2 (slab)");
  bd_test_rel(p.mass_per_area, 625.0, 1e-14, "composite mass_per_area = 5000 / 8 [kg/m^2]");
}

int main(void) {
  test_torsion_slab();
  test_radius_of_gyration();
  test_plate_slab();
  test_plate_composite();
  return bd_test_summary();
}
