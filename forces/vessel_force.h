// The one Simbody force element that sums every load on the vessel and adds the
// added-mass correction (added_mass.h), applied to the hull body at Bo.
//
// tau = sum of the HullLoads + the weight of the rigid composite (hull and everything
// welded to it, whose mass properties the model builder keeps current with
// setRigidMassProperties). Simbody's own gravity element applies the weight; this
// element applies the loads and f_A.
#pragma once

#include <memory>
#include <vector>

#include <Simbody.h>

#include "forces/added_mass.h"
#include "forces/hull_load.h"
#include "src/core/mass_properties.h"

namespace shipmotion {

class VesselForce : public SimTK::Force::Custom::Implementation {
 public:
  // A_Bo: added mass about Bo in B (validated); gravity in m/s^2.
  VesselForce(const SimTK::MobilizedBody& hull, const Matrix6& A_Bo, double gravity);

  void addLoad(std::shared_ptr<const HullLoad> load);
  const std::vector<std::shared_ptr<const HullLoad>>& getLoads() const { return loads_; }

  // mass properties (in B) of the rigid composite that moves with the hull.
  void setRigidMassProperties(const MassProperties& composite);
  const MassProperties& getRigidMassProperties() const { return composite_; }
  const Matrix6& getAddedMass() const { return A_Bo_; }

  // sum of the loads, without weight and added-mass terms, [F; M about Bo] in B.
  Vector6 calcLoadSum(const HullMotion& motion) const;
  // the weight of the composite as [F; M about Bo] in B.
  Vector6 calcWeight(const HullMotion& motion) const;
  // 1/2 nu^T A nu (J), the kinetic energy of the water moved with the hull.
  double calcAddedMassKineticEnergy(const SimTK::State& state) const;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

 private:
  SimTK::MobilizedBody hull_;
  Matrix6 A_Bo_;
  bool has_added_mass_;
  double gravity_;
  std::vector<std::shared_ptr<const HullLoad>> loads_;
  MassProperties composite_;
  Matrix6 M_RB_ = Matrix6::Zero();
  Matrix6 inverse_total_inertia_ = Matrix6::Zero();  // (M_RB + A)^-1
};

}  // namespace shipmotion
