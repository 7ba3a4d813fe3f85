// Builds the Simbody model of a vessel: the hull as a Free body from Ground, Simbody's
// gravity on the rigid masses, and one VesselForce carrying hydrostatics, damping, the
// other loads and the added-mass correction.
#pragma once

#include <Simbody.h>

#include "forces/vessel_force.h"
#include "src/hydrostatics.h"
#include "src/vessel_model.h"

namespace shipmotion {

class ShipSystem {
 public:
  explicit ShipSystem(const VesselModel& model);
  ShipSystem(const ShipSystem&) = delete;
  ShipSystem& operator=(const ShipSystem&) = delete;

  // a realized (Velocity stage) state with Bo at `pose` and the hull moving with nu.
  SimTK::State makeState(const HullPose& pose, const Vector6& nu = Vector6::Zero()) const;

  // the hull's pose and nu in `state` (Position / Velocity stage).
  HullMotion getMotion(const SimTK::State& state) const;
  // kinetic (rigid + added mass) and potential (gravity + hydrostatics) energy, J.
  double calcTotalEnergy(const SimTK::State& state) const;

  const SimTK::MultibodySystem& getSystem() const { return system_; }
  SimTK::MultibodySystem& updSystem() { return system_; }
  const SimTK::SimbodyMatterSubsystem& getMatter() const { return matter_; }
  const SimTK::MobilizedBody::Free& getHull() const { return hull_; }
  const VesselForce& getVesselForce() const { return *vessel_force_; }
  const VesselModel& getModel() const { return model_; }

 private:
  VesselModel model_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::Gravity gravity_;
  SimTK::MobilizedBody::Free hull_;
  VesselForce* vessel_force_;  // owned by the Force::Custom below
  SimTK::Force::Custom vessel_force_handle_;
};

// Simbody mass properties (inertia about the body origin) from ours (inertia about G).
SimTK::MassProperties toSimbodyMassProperties(const MassProperties& properties);

}  // namespace shipmotion
