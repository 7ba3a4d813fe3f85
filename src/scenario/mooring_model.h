// Scenario -> mooring lines and fenders (issue 12), the hull loads that hold the vessel at
// the quay. No Simbody here.
#pragma once

#include "src/hydrostatics/hydrostatics.h"
#include "src/scenario/scenario.h"
#include "src/simulation/vessel_model.h"

namespace shipmotion {

// adds the scenario's lines and fenders to vessel.mooring_lines and vessel.fenders. A line
// given by its pretension P gets the unstretched length L0 = d_0 - F^-1(P), d_0 the
// fairlead-anchor distance at the start pose; throws ScenarioError naming the file,
// moorings[i].pretension and the value when that leaves L0 <= 0.
void addMooring(const Scenario& scenario, const HullPose& start, VesselModel* vessel);

}  // namespace shipmotion
