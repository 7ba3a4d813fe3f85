// The vessel as the Simbody builder and the simulator see it: hull geometry, rigid mass
// properties, added mass, damping and the loads acting on it. No Simbody types here.
#pragma once

#include <memory>
#include <vector>

#include "forces/damping_force.h"
#include "forces/fender.h"
#include "forces/hull_load.h"
#include "forces/mooring_line.h"
#include "forces/radiation_force.h"
#include "src/core/mass_properties.h"
#include "src/geometry/hull_mesh.h"
#include "src/loading/cargo_plan.h"
#include "src/loading/lift_plan.h"
#include "src/simulation/control_system.h"

namespace shipmotion {

struct VesselModel {
  std::shared_ptr<const HullMesh> mesh;
  MassProperties lightship;                 // the hull's own rigid mass, in B
  Matrix6 added_mass_Bo = Matrix6::Zero();  // about Bo, in B (see forces/added_mass.h)
  DampingCoefficients damping;
  double water_density = kDefaultWaterDensity;  // kg/m^3
  double gravity = kDefaultGravity;             // m/s^2
  // every load besides hydrostatics and damping (external moments, waves, resistance)
  std::vector<std::shared_ptr<const HullLoad>> loads;
  // cargo items and ballast tanks; may be null (no cargo)
  std::shared_ptr<const CargoPlan> cargo;
  // controllers in the loop and their actuators (control_system.h); may be null (none).
  // Their moment and force actuators are among `loads`; their pumps act through `cargo`.
  std::shared_ptr<ControlSystem> control;
  // cranes and lifts on wires (issue 12); may be null. A lifted item is also in `cargo`,
  // on board from its release
  std::shared_ptr<const LiftPlan> lifts;
  // mooring lines and fenders (issue 12): loads on the hull besides `loads`, kept by type
  // for their output columns
  std::vector<std::shared_ptr<const MooringLine>> mooring_lines;
  std::vector<std::shared_ptr<const Fender>> fenders;
  // the Cummins radiation memory from BEM data (issue 13); null without. Its A_inf is in
  // added_mass_Bo
  std::shared_ptr<const RadiationModel> radiation;
};

}  // namespace shipmotion
