// A single HullLoad as a stand-alone Simbody force element on the hull body.
#pragma once

#include <memory>

#include <Simbody.h>

#include "forces/hull_load.h"

namespace shipmotion {

// the hull's motion read from a Simbody state (Velocity stage).
HullMotion calcHullMotion(const SimTK::State& state, const SimTK::MobilizedBody& hull);

class HullLoadForce : public SimTK::Force::Custom::Implementation {
 public:
  HullLoadForce(const SimTK::MobilizedBody& hull, std::shared_ptr<const HullLoad> load);
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
  bool dependsOnlyOnPositions() const override { return load_->dependsOnlyOnPose(); }

 private:
  SimTK::MobilizedBody hull_;
  std::shared_ptr<const HullLoad> load_;
};

// adds `load` acting on `hull` to `forces`.
SimTK::Force::Custom addHullLoadForce(SimTK::GeneralForceSubsystem& forces,
                                      const SimTK::MobilizedBody& hull,
                                      std::shared_ptr<const HullLoad> load);

}  // namespace shipmotion
