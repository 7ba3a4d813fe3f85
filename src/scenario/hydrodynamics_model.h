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
// - hydrostatics: nonlinear (default), the hull mesh's exact integral; linear, the mesh's
//   load linearised about the equilibrium of t = 0 (forces/linear_hydrostatic_force.h), the
//   stiffness the frequency-domain model of `compare` uses too. The data's hydrostatic
//   stiffness is not used (its roll and pitch terms may hold gravity's -m g z_G, which
//   Simbody applies exactly); where it gives C33, a linear C33 more than 1 % from it is
//   warned about.
#pragma once

#include "src/scenario/scenario.h"
#include "src/scenario/scenario_model.h"

namespace shipmotion {

// fills model.vessel.added_mass_Bo, .radiation, (with waves) the excitation load and (linear
// hydrostatics) the linear hydrostatic load among .loads, in place of the mesh's;
// throws ScenarioError naming the scenario file, the key and the value.
void addHydrodynamics(const Scenario& scenario, ScenarioModel& model);

}  // namespace shipmotion
