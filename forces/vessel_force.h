// The one Simbody force element that sums every load on the vessel and adds the
// added-mass correction (added_mass.h), applied to the hull body at Bo.
//
// tau = sum of the HullLoads + the weight of the rigid composite (hull and everything
// welded to it, whose mass properties the model builder keeps current with
// setRigidMassProperties) + f_A. The composite's weight is applied here, at its centre, and
// the composite's bodies are excluded from Simbody's gravity element (ShipSystem), which
// looked up each body's mass and pose at every evaluation (3.4 % of the instructions of
// bench/loading_1h.yaml with integrator auto) and now exists only to weigh the other bodies:
// the ship's cranes and the loads on the wires.
//
// A ship's crane's own mass rides on the hull on a body of its own whose position in B is
// prescribed (src/simulation/crane_body.h): it is in neither the composite nor the loads, yet
// the correction's tau must hold it (added_mass.h). With m_c at r(t) in B, r' = v_r and
// r'' = a_r relative to the hull, the hull and the crane obey
//   (M_RB + M_c(r)) nu' + C(nu) nu = tau + W_c - m_c [b; r x b],  b = a_r + 2 w x v_r,
// M_c(r) the rigid-body inertia of the point at r now and W_c its weight there: the
// correction uses that composite, so a crane's weight makes no spurious load at rest.
#pragma once

#include <memory>
#include <vector>

#include <Simbody.h>

#include "forces/added_mass.h"
#include "forces/hull_load.h"
#include "src/core/mass_properties.h"
#include "src/loading/lift_plan.h"

namespace shipmotion {

class VesselForce : public SimTK::Force::Custom::Implementation {
 public:
  // A_Bo: added mass about Bo in B (validated); gravity in m/s^2.
  VesselForce(const SimTK::MobilizedBody& hull, const Matrix6& A_Bo, double gravity);

  void addLoad(std::shared_ptr<const HullLoad> load);
  const std::vector<std::shared_ptr<const HullLoad>>& getLoads() const { return loads_; }
  // whether any load varies with time in [t0, t1] (HullLoad::variesWithTime)
  bool variesWithTime(double t0, double t1) const;

  // mass properties (in B) of the rigid composite that moves with the hull.
  void setRigidMassProperties(const MassProperties& composite);
  const MassProperties& getRigidMassProperties() const { return composite_; }
  const Matrix6& getAddedMass() const { return A_Bo_; }
  // the ship's cranes whose own mass moves on the hull (those of mass > 0 count; above)
  void setCranes(std::vector<ShipCrane> cranes);

  // sum of the loads, without weight and added-mass terms, [F; M about Bo] in B.
  Vector6 calcLoadSum(const HullMotion& motion) const;
  // the weight of the composite as [F; M about Bo] in B.
  Vector6 calcWeight(const HullMotion& motion) const;
  // m g z_G of the composite (J), Simbody's gravitational potential with its zero at z = 0
  double calcWeightPotentialEnergy(const HullMotion& motion) const;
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
  std::vector<ShipCrane> cranes_;

  // f_A with the cranes' masses at their G now added to the composite and to tau (above)
  Vector6 calcCorrectionWithCranes(const HullMotion& motion, const Vector6& tau_loads) const;
};

}  // namespace shipmotion
