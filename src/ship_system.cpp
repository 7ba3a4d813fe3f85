#include "src/ship_system.h"

#include <stdexcept>

#include "forces/hull_load_force.h"
#include "forces/hydrostatic_force.h"

namespace shipmotion {

SimTK::MassProperties toSimbodyMassProperties(const MassProperties& properties) {
  const Vector3& r = properties.p_BG;
  const Matrix3 I_Bo = properties.I_G_B + properties.mass * (r.squaredNorm() * Matrix3::Identity() -
                                                             r * r.transpose());
  const SimTK::Inertia inertia(SimTK::Vec3(I_Bo(0, 0), I_Bo(1, 1), I_Bo(2, 2)),
                               SimTK::Vec3(I_Bo(0, 1), I_Bo(0, 2), I_Bo(1, 2)));
  return {properties.mass, toSimTK(r), inertia};
}

namespace {

const VesselModel& validated(const VesselModel& model) {
  if (!model.mesh) throw std::invalid_argument("vessel: no hull mesh");
  validateMassProperties(model.lightship, "vessel lightship");
  validateAddedMass(model.added_mass_Bo);
  return model;
}

}  // namespace

ShipSystem::ShipSystem(const VesselModel& model)
    : model_(validated(model)),
      matter_(system_),
      forces_(system_),
      gravity_(forces_, matter_, -SimTK::ZAxis, model.gravity),
      hull_(matter_.Ground(), SimTK::Transform(),
            SimTK::Body::Rigid(toSimbodyMassProperties(model.lightship)), SimTK::Transform()),
      vessel_force_(new VesselForce(hull_, model.added_mass_Bo, model.gravity)),
      vessel_force_handle_(forces_, vessel_force_) {
  vessel_force_->setRigidMassProperties(model.lightship);
  vessel_force_->addLoad(
      std::make_shared<HydrostaticLoad>(model.mesh, model.water_density, model.gravity));
  if (!model.damping.linear.isZero(0.0) || !model.damping.quadratic.isZero(0.0)) {
    vessel_force_->addLoad(std::make_shared<DampingLoad>(model.damping));
  }
  for (const auto& load : model.loads) vessel_force_->addLoad(load);
  system_.realizeTopology();
}

SimTK::State ShipSystem::makeState(const HullPose& pose, const Vector6& nu) const {
  SimTK::State state = system_.getDefaultState();
  const SimTK::Rotation R_WB = toSimTKRotation(pose.R_WB);
  hull_.setQToFitTransform(state, SimTK::Transform(R_WB, toSimTK(pose.p_WBo)));
  system_.realize(state, SimTK::Stage::Position);
  const SimTK::SpatialVec speeds = freeSpeedsFromNu(nu, R_WB);
  hull_.setUToFitAngularVelocity(state, speeds[0]);
  hull_.setUToFitLinearVelocity(state, speeds[1]);
  system_.realize(state, SimTK::Stage::Velocity);
  return state;
}

HullMotion ShipSystem::getMotion(const SimTK::State& state) const {
  return calcHullMotion(state, hull_);
}

double ShipSystem::calcTotalEnergy(const SimTK::State& state) const {
  system_.realize(state, SimTK::Stage::Dynamics);
  return system_.calcEnergy(state) + vessel_force_->calcAddedMassKineticEnergy(state);
}

}  // namespace shipmotion
