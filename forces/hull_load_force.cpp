#include "forces/hull_load_force.h"

#include <utility>

namespace shipmotion {

HullMotion calcHullMotion(const SimTK::State& state, const SimTK::MobilizedBody& hull) {
  const SimTK::Transform& X_WB = hull.getBodyTransform(state);
  HullMotion motion;
  motion.time = state.getTime();
  motion.R_WB = toEigen(X_WB.R());
  motion.p_WBo = toEigen(X_WB.p());
  if (state.getSystemStage() >= SimTK::Stage::Velocity) {
    motion.nu = nuFromFreeSpeeds(hull.getBodyAngularVelocity(state),
                                 hull.getBodyOriginVelocity(state), X_WB.R());
  }
  motion.state = &state;
  return motion;
}

const SubmergedVolume& HullMotion::getSubmerged(const HullMesh& mesh) const {
  if (submerged_mesh_ != &mesh || submerged_pose_.R_WB != R_WB || submerged_pose_.p_WBo != p_WBo) {
    submerged_pose_.R_WB = R_WB;
    submerged_pose_.p_WBo = p_WBo;
    submerged_ = computeSubmergedVolume(mesh, submerged_pose_);
    submerged_mesh_ = &mesh;
  }
  return submerged_;
}

HullLoadForce::HullLoadForce(const SimTK::MobilizedBody& hull, std::shared_ptr<const HullLoad> load)
    : hull_(hull), load_(std::move(load)) {}

void HullLoadForce::calcForce(const SimTK::State& state,
                              SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                              SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                              SimTK::Vector& /*mobility_forces*/) const {
  const HullMotion motion = calcHullMotion(state, hull_);
  const Vector6 tau_Bo_B = load_->calcLoad(motion);
  hull_.applyBodyForce(state, spatialForceInGround(tau_Bo_B, hull_.getBodyRotation(state)),
                       body_forces);
}

SimTK::Real HullLoadForce::calcPotentialEnergy(const SimTK::State& state) const {
  return load_->calcPotentialEnergy(calcHullMotion(state, hull_));
}

SimTK::Force::Custom addHullLoadForce(SimTK::GeneralForceSubsystem& forces,
                                      const SimTK::MobilizedBody& hull,
                                      std::shared_ptr<const HullLoad> load) {
  SimTK::Force::Custom force(forces, new HullLoadForce(hull, std::move(load)));
  return force;
}

}  // namespace shipmotion
