/* bridgedyn/section.h - section properties from geometry.
 *
 * Fills the derived fields (EI, mass_per_length, modular_ratio,
 * neutral_axis, I, area) of a bd_section from its inputs:
 *  - slab: I = w d^3 / 12, m = rho w d (Ref: [GonzalezSchmidt2017] Table 6);
 *  - composite: steel girders and a concrete slab over the full deck width,
 *    transformed to steel with n = E_steel / E_concrete; EI = E_steel I_tr;
 *  - properties: EI = E I, m = rho A;
 *  - direct: as given.
 * Superimposed dead load is added to the mass (not to the stiffness).
 */
#ifndef BRIDGEDYN_SECTION_H
#define BRIDGEDYN_SECTION_H

#include "bridgedyn/error.h"
#include "bridgedyn/model.h"

/* where: JSON path for messages ("$.bridge.section"). */
bd_status bd_section_derive(bd_section *s, const char *where, bd_error *err);

#endif
