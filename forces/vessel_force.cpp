#include "forces/vessel_force.h"

#include <utility>

#include <Eigen/LU>

#include "forces/hull_load_force.h"

namespace shipmotion {

VesselForce::VesselForce(const SimTK::MobilizedBody& hull, const Matrix6& A_Bo, double gravity)
    : hull_(hull), A_Bo_(A_Bo), has_added_mass_(!A_Bo.isZero(0.0)), gravity_(gravity) {
  validateAddedMass(A_Bo_);
}

void VesselForce::addLoad(std::shared_ptr<const HullLoad> load) {
  loads_.push_back(std::move(load));
}

void VesselForce::setRigidMassProperties(const MassProperties& composite) {
  validateMassProperties(composite, "vessel");
  composite_ = composite;
  M_RB_ = calcRigidBodyInertia(composite);
  inverse_total_inertia_ = (M_RB_ + A_Bo_).inverse();
}

Vector6 VesselForce::calcLoadSum(const HullMotion& motion) const {
  Vector6 tau = Vector6::Zero();
  for (const auto& load : loads_) tau += load->calcLoad(motion);
  return tau;
}

Vector6 VesselForce::calcWeight(const HullMotion& motion) const {
  const Vector3 F_B = motion.R_WB.transpose() * Vector3(0.0, 0.0, -composite_.mass * gravity_);
  Vector6 weight;
  weight << F_B, composite_.p_BG.cross(F_B);
  return weight;
}

double VesselForce::calcAddedMassKineticEnergy(const SimTK::State& state) const {
  const Vector6 nu = calcHullMotion(state, hull_).nu;
  return 0.5 * nu.dot(A_Bo_ * nu);
}

void VesselForce::calcForce(const SimTK::State& state,
                            SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                            SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                            SimTK::Vector& /*mobility_forces*/) const {
  const HullMotion motion = calcHullMotion(state, hull_);
  Vector6 tau_applied = calcLoadSum(motion);
  if (has_added_mass_) {
    // the correction sees every load, the weight included
    tau_applied += calcAddedMassCorrection(M_RB_, A_Bo_, inverse_total_inertia_,
                                           tau_applied + calcWeight(motion), motion.nu);
  }
  hull_.applyBodyForce(state, spatialForceInGround(tau_applied, hull_.getBodyRotation(state)),
                       body_forces);
}

SimTK::Real VesselForce::calcPotentialEnergy(const SimTK::State& state) const {
  const HullMotion motion = calcHullMotion(state, hull_);
  double energy = 0.0;
  for (const auto& load : loads_) energy += load->calcPotentialEnergy(motion);
  return energy;
}

}  // namespace shipmotion
