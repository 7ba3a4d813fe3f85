#include "forces/vessel_force.h"

#include <algorithm>
#include <utility>

#include <Eigen/LU>

#include "forces/hull_load_force.h"

namespace shipmotion {

VesselForce::VesselForce(const SimTK::MobilizedBody& hull, const Matrix6& A_Bo, double gravity)
    : hull_(hull), A_Bo_(A_Bo), has_added_mass_(!A_Bo.isZero(0.0)), gravity_(gravity) {
  validateAddedMass(A_Bo_);
}

bool VesselForce::variesWithTime(double t0, double t1) const {
  return std::any_of(loads_.begin(), loads_.end(),
                     [&](const auto& load) { return load->variesWithTime(t0, t1); });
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

void VesselForce::setCranes(std::vector<ShipCrane> cranes) {
  cranes_.clear();
  for (ShipCrane& crane : cranes) {
    if (crane.mass > 0.0) cranes_.push_back(std::move(crane));
  }
}

Vector6 VesselForce::calcCorrectionWithCranes(const HullMotion& motion,
                                              const Vector6& tau_loads) const {
  Matrix6 M = M_RB_;
  Vector6 tau = tau_loads + calcWeight(motion);
  const Vector3 w = motion.nu.tail<3>();
  for (const ShipCrane& crane : cranes_) {
    const ShipCrane::BoomPoint boom = crane.calcBoomPoint(crane.cog_fraction, motion.time);
    MassProperties point;  // no inertia of its own, as its Simbody body
    point.mass = crane.mass;
    point.p_BG = crane.p_B_pedestal + boom.p;
    M += calcRigidBodyInertia(point);
    // its weight, less the force its motion relative to the hull takes: m_c (a_r + 2 w x v_r)
    const Vector3 f_B = motion.R_WB.transpose() * Vector3(0.0, 0.0, -crane.mass * gravity_) -
                        crane.mass * (boom.a + 2.0 * w.cross(boom.v));
    tau.head<3>() += f_B;
    tau.tail<3>() += point.p_BG.cross(f_B);
  }
  const Matrix6 inverse_total = (M + A_Bo_).inverse();
  return calcAddedMassCorrection(M, A_Bo_, inverse_total, tau, motion.nu);
}

Vector6 VesselForce::calcLoadSum(const HullMotion& motion) const {
  Vector6 tau = Vector6::Zero();
  // first what can run beside this thread (the Froude-Krylov load's helper), then every
  // load in order: the hydrostatics and the rest overlap the helper's share
  for (const auto& load : loads_) load->prepareLoad(motion);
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
  const Vector6 weight = calcWeight(motion);
  Vector6 tau_applied = calcLoadSum(motion);
  if (has_added_mass_ && !cranes_.empty()) {
    tau_applied += calcCorrectionWithCranes(motion, tau_applied);
  } else if (has_added_mass_) {
    // the correction sees every load, the weight included
    tau_applied += calcAddedMassCorrection(M_RB_, A_Bo_, inverse_total_inertia_,
                                           tau_applied + weight, motion.nu);
  }
  tau_applied += weight;
  hull_.applyBodyForce(state, spatialForceInGround(tau_applied, hull_.getBodyRotation(state)),
                       body_forces);
}

SimTK::Real VesselForce::calcPotentialEnergy(const SimTK::State& state) const {
  const HullMotion motion = calcHullMotion(state, hull_);
  double energy = calcWeightPotentialEnergy(motion);
  for (const auto& load : loads_) energy += load->calcPotentialEnergy(motion);
  return energy;
}

double VesselForce::calcWeightPotentialEnergy(const HullMotion& motion) const {
  const double z_G = (motion.R_WB * composite_.p_BG + motion.p_WBo).z();
  return composite_.mass * gravity_ * z_G;
}

}  // namespace shipmotion
