/* test_input_concrete.c - concrete modulus from the strength (rules
 * en1992-1-1.ecm and aci318.ec) in the slab, composite and properties forms. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bridgedyn/input.h"
#include "harness.h"

static bd_status parse(const char *section, bd_model *m, bd_error *err) {
  char text[2048];
  snprintf(text, sizeof text,
           "{\"bridge\": {\"spans\": [\"15 m\"], \"section\": %s},"
           " \"vehicle\": {\"axles\": [{\"load\": \"100 kN\"}]}, \"speeds\": [\"20 m/s\"]}",
           section);
  bd_error_init(err);
  return bd_input_parse(text, "concrete.json", m, err);
}

int main(void) {
  gsl_set_error_handler_off();
  bd_model *m = malloc(sizeof *m);
  bd_error err;
  /* EN 1992-1-1 Table 3.1: f_ck = 30 MPa -> f_cm = 38 MPa -> E_cm = 22 (3.8)^0.3 = 32.837 GPa
   * (the table prints 33 GPa for C30/37: rounded) */
  bd_status st = parse("{\"type\": \"slab\", \"width\": \"15 m\", \"depth\": \"0.75 m\", "
                       "\"concrete_strength\": \"30 MPa\", \"density\": \"2500 kg/m^3\"}", m, &err);
  bd_test_int(st, BD_OK, "slab with concrete_strength (%s %s)", err.where, err.message);
  bd_test_rel(m->section[0].E, 22e9 * pow(3.8, 0.3), 1e-12, "en1992-1-1.ecm: C30 -> 32.84 GPa");
  bd_test_abs(m->section[0].E / 1e9, 33.0, 0.5, "en1992-1-1.ecm: Table 3.1 prints 33 GPa for C30/37");
  bd_test_contains(m->section[0].E_rule, "en1992-1-1.ecm", "the rule used is recorded");
  bd_test_rel(m->section[0].EI, 22e9 * pow(3.8, 0.3) * 15 * pow(0.75, 3) / 12, 1e-12, "EI from it");
  /* ACI 318 19.2.2.1(b): f'c = 4000 psi -> 57000 sqrt(4000) = 3.605e6 psi = 24.856 GPa */
  st = parse("{\"type\": \"properties\", \"I\": \"0.5 m^4\", \"area\": \"7 m^2\", "
             "\"concrete_strength\": \"4000 psi\", \"E_rule\": \"aci318\", \"density\": \"2400 kg/m^3\"}",
             m, &err);
  bd_test_int(st, BD_OK, "properties with aci318 (%s %s)", err.where, err.message);
  bd_test_rel(m->section[0].E, 57000.0 * sqrt(4000.0) * 6894.757293168, 1e-9, "aci318.ec: 4000 psi -> 24.86 GPa");
  /* composite: E_concrete from the strength */
  st = parse("{\"type\": \"composite\", \"deck_width\": \"10 m\", \"slab_thickness\": \"0.2 m\", "
             "\"concrete_strength\": \"40 MPa\", \"concrete_density\": \"2500 kg/m^3\", \"n_girders\": 4, "
             "\"girder_area\": \"0.03 m^2\", \"girder_I\": \"0.01 m^4\", \"girder_depth\": \"1.2 m\"}",
             m, &err);
  bd_test_int(st, BD_OK, "composite with concrete_strength (%s %s)", err.where, err.message);
  bd_test_rel(m->section[0].E, 22e9 * pow(4.8, 0.3), 1e-12, "en1992-1-1.ecm: C40 -> 35.22 GPa");
  bd_test_rel(m->section[0].modular_ratio, 200e9 / (22e9 * pow(4.8, 0.3)), 1e-12, "modular ratio from it");
  /* both given, neither given, bad rule name */
  st = parse("{\"type\": \"slab\", \"width\": \"15 m\", \"depth\": \"0.75 m\", \"E\": \"35 GPa\", "
             "\"concrete_strength\": \"30 MPa\", \"density\": \"2500 kg/m^3\"}", m, &err);
  bd_test_int(st, BD_ERR_INPUT, "E and concrete_strength both given: rejected");
  bd_test_contains(err.where, "$.bridge.section.concrete_strength", "both given: path");
  st = parse("{\"type\": \"slab\", \"width\": \"15 m\", \"depth\": \"0.75 m\", \"density\": \"2500 kg/m^3\"}",
             m, &err);
  bd_test_int(st, BD_ERR_INPUT, "no modulus and no strength: rejected");
  bd_test_contains(err.message, "concrete_strength", "neither given: the message names both ways");
  st = parse("{\"type\": \"slab\", \"width\": \"15 m\", \"depth\": \"0.75 m\", \"concrete_strength\": \"30 MPa\", "
             "\"E_rule\": \"bs8110\", \"density\": \"2500 kg/m^3\"}", m, &err);
  bd_test_int(st, BD_ERR_INPUT, "unknown E_rule rejected");
  bd_test_contains(err.where, "$.bridge.section.E_rule", "unknown E_rule: path");
  st = parse("{\"type\": \"slab\", \"width\": \"15 m\", \"depth\": \"0.75 m\", \"concrete_strength\": \"30 kg\", "
             "\"density\": \"2500 kg/m^3\"}", m, &err);
  bd_test_int(st, BD_ERR_INPUT, "a strength in kg rejected");
  free(m);
  return bd_test_summary();
}
