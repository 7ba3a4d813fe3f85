#include "forces/radiation_state_space_force.h"

#include <utility>

namespace shipmotion {

RadiationStateSpaceForce::RadiationStateSpaceForce(const SimTK::Subsystem& forces,
                                                   const SimTK::MobilizedBody& hull,
                                                   std::shared_ptr<const RadiationModel> model)
    : forces_(forces), hull_(hull), model_(std::move(model)) {}

void RadiationStateSpaceForce::realizeTopology(SimTK::State& state) const {
  const int order = model_->state_space.order();
  z0_ = forces_.allocateZ(state, SimTK::Vector(order, 0.0));
}

Vector6 RadiationStateSpaceForce::calcMemoryLoad(const SimTK::State& state) const {
  const SimTK::Vector& z = forces_.getZ(state);
  Vector6 force = Vector6::Zero();
  int offset = z0_;
  for (const auto& element : model_->state_space.elements) {
    const int r = element.fit.order();
    double y = 0.0;
    for (int s = 0; s < r; ++s) y += element.fit.C(s) * z[offset + s];
    force(element.i) -= y;
    offset += r;
  }
  return force;
}

// z' = A z + B nu_j per element
void RadiationStateSpaceForce::realizeVelocity(const SimTK::State& state) const {
  const SimTK::Vector& z = forces_.getZ(state);
  SimTK::Vector& z_dot = forces_.updZDot(state);
  // from the mobilizer: the matter subsystem is realized to Velocity before the forces are
  // (calcHullMotion waits for the whole system's Velocity stage)
  const Vector6 nu =
      nuFromFreeSpeeds(hull_.getBodyAngularVelocity(state), hull_.getBodyOriginVelocity(state),
                       hull_.getBodyRotation(state));
  int offset = z0_;
  for (const auto& element : model_->state_space.elements) {
    const int r = element.fit.order();
    for (int a = 0; a < r; ++a) {
      double sum = element.fit.B(a) * nu(element.j);
      for (int b = 0; b < r; ++b) sum += element.fit.A(a, b) * z[offset + b];
      z_dot[offset + a] = sum;
    }
    offset += r;
  }
}

}  // namespace shipmotion
