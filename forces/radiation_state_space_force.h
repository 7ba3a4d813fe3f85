// The Cummins memory by the state-space realisation of K (radiation_state_space.h,
// RadiationModel::Method::kStateSpace): for each non-zero element (i, j) of K,
//   z_ij' = A_ij z_ij + B_ij nu_j,   tau_rad,i = -sum_j C_ij z_ij,
// the z being Simbody continuous states (Subsystem::allocateZ), integrated with q and u
// by the same error-controlled integrator, zero at the start (the body at rest before) and
// carried across cargo events with the rest of the state. The load depends on z alone,
// z' on z and nu: set at Velocity stage. Cost per evaluation: r^2 + 2 r multiply-adds for
// the r states of each element (the sphere's heave: r ~ 10), independent of the kernel's
// length; the integrator may need smaller steps if a pole is much faster than the motion.
#pragma once

#include <memory>

#include "forces/radiation_force.h"

namespace shipmotion {

class RadiationStateSpaceForce : public RadiationMemory {
 public:
  RadiationStateSpaceForce(const SimTK::Subsystem& forces, const SimTK::MobilizedBody& hull,
                           std::shared_ptr<const RadiationModel> model);

  Vector6 calcMemoryLoad(const SimTK::State& state) const override;
  // z is part of State::getZ(), which ShipSystem::carryState copies whole
  void carryMemory(const SimTK::State& /*from*/, SimTK::State& /*to*/) const override {}

  void realizeTopology(SimTK::State& state) const override;
  void realizeVelocity(const SimTK::State& state) const override;

 private:
  const SimTK::Subsystem& forces_;
  SimTK::MobilizedBody hull_;
  std::shared_ptr<const RadiationModel> model_;
  mutable SimTK::ZIndex z0_;  // first of this element's z
};

}  // namespace shipmotion
