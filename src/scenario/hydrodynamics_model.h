// vessel.hydrodynamics -> the vessel model: BEM data shifted to Bo, the radiation kernel and
// (state space) its realisation, A_inf as the vessel's added mass, and the linear
// excitation load (README "vessel.hydrodynamics"). No Simbody here.
//
// - the BEM frame's axes are B's; its origin O is at `origin` in B, so Bo is at -origin in
//   the BEM frame and the data are moved there (shiftReferencePoint);
// - A_inf: the file's, else Ogilvie's relation fitted over the tabulated frequencies from
//   2 % to 70 % of the table's span (where B is resolved);
// - the file's rho and g must be the scenario's water (within 0.5 %): coefficients scale
//   with rho, and the mesh's hydrostatics use the scenario's;
// - the data's hydrostatic stiffness is not used: the hull mesh gives the exact hydrostatics.
#pragma once

#include "src/scenario/scenario.h"
#include "src/scenario/scenario_model.h"

namespace shipmotion {

// fills model.vessel.added_mass_Bo, .radiation and (with waves) the excitation load;
// throws ScenarioError naming the scenario file, the key and the value.
void addHydrodynamics(const Scenario& scenario, ScenarioModel& model);

}  // namespace shipmotion
