// The ship's cranes in Simbody (issue 12): each crane's own mass is a point body on the hull
// whose position in B is prescribed in time, at the crane's G on the boom
// (ShipCrane::calcCentreOfGravity). Simbody's prescribed motion makes the moving mass exact:
// its weight acts at its G now, and its inertia, including the reaction of its slewing and
// luffing accelerations, goes to the hull through the mobilizer.
#pragma once

#include <Simbody.h>

#include "src/core/mass_properties.h"
#include "src/loading/lift_plan.h"

namespace shipmotion {

// adds one prescribed point body per crane of positive mass to `matter`, on the hull (the
// matter subsystem owns them; they need no handle afterwards).
void addCraneBodies(const LiftPlan& plan, SimTK::SimbodyMatterSubsystem& matter,
                    const SimTK::MobilizedBody& hull);

// loading + every crane's own mass as a point mass at its G at t (the loading condition over
// time: lightship + items on board + tank water + cranes).
MassProperties addCraneMasses(const LiftPlan& plan, const MassProperties& loading, double t);

}  // namespace shipmotion
