// Scenario -> lift plan (issue 12): the ship's cranes and the items lifted on wires, from
// the plain input structs. No Simbody here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "src/geometry/hull_mesh.h"
#include "src/hydrostatics/hydrostatics.h"
#include "src/hydrostatics/lifting_criteria.h"
#include "src/loading/cargo_plan.h"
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

// the cases the lifting criteria check (IS Code Part B 2.9.1.2: the most unfavourable
// condition): for each load on a ship's crane, the moment while it hangs free (from the end
// of its hand-over to its landing or drop) at which the loaded vessel's G lies farthest off
// the centreline, sampled at 200 instants; the vessel then carries the items on board, the
// tank water (the counter-ballast of the plan) and the crane at its G. Loads on a quay hook
// put only their wire on the hull and are left out.
std::vector<LiftingCase> buildLiftingCases(const LiftPlan& plan, const CargoPlan& cargo,
                                           const MassProperties& lightship);

}  // namespace shipmotion
