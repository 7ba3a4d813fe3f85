// Scenario -> lift plan (issue 12): the ship's cranes and the items lifted on wires, from
// the plain input structs. No Simbody here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "src/geometry/hull_mesh.h"
#include "src/hydrostatics/hydrostatics.h"
#include "src/loading/lift_plan.h"
#include "src/scenario/scenario.h"

namespace shipmotion {

// the cranes and lifts of the scenario (indices of items as in scenario.cargo); null when
// the scenario has neither.
std::shared_ptr<const LiftPlan> buildLiftPlan(const Scenario& scenario);

// throws ScenarioError naming the file, cargo[i].lift.hook and the point when a quay's hook
// lies inside the hull (its bounding box in B: exact for a box hull) at the start pose.
void checkHooksOutsideHull(const Scenario& scenario, const LiftPlan& plan, const HullMesh& mesh,
                           const HullPose& start);

}  // namespace shipmotion
