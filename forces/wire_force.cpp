#include "forces/wire_force.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "forces/hull_load_force.h"

namespace shipmotion {

WireReading calcWireReading(const Vector3& p_W_hook, const Vector3& v_W_hook,
                            const Vector3& p_W_load, const Vector3& v_W_load, double L,
                            double L_dot, double k, double c) {
  WireReading reading;
  reading.p_W_hook = p_W_hook;
  reading.p_W_load = p_W_load;
  const Vector3 r = p_W_load - p_W_hook;
  const double d = r.norm();
  if (d > 0.0) reading.e_W = r / d;
  // angle from the downward vertical: atan2 keeps it accurate near 0
  reading.swing = std::atan2(r.head<2>().norm(), -r.z());
  reading.stretch = d - L;
  if (!(reading.stretch > 0.0)) return reading;
  const double d_dot = reading.e_W.dot(v_W_load - v_W_hook);
  const double tension = k * reading.stretch + c * (d_dot - L_dot);
  if (tension > 0.0) {
    reading.tension = tension;
    reading.slack = false;
  }
  return reading;
}

WireLink::WireLink(SuspendedLoad lift, std::optional<ShipCrane> crane, double gravity,
                   SimTK::MobilizedBody hull, SimTK::MobilizedBody load)
    : lift_(std::move(lift)),
      crane_(std::move(crane)),
      gravity_(gravity),
      hull_(std::move(hull)),
      load_(std::move(load)) {}

namespace {

struct HookPoint {
  Vector3 p_W, v_W, p_B;
};

// the hook in W: fixed ashore, or the boom tip p_B(t) on the hull moving with nu = [v; w]
HookPoint calcHook(const SuspendedLoad& lift, const std::optional<ShipCrane>& crane,
                   const HullMotion& hull) {
  if (!crane) return {lift.p_W_hook, Vector3::Zero(), Vector3::Zero()};
  const double t = hull.time;
  HookPoint hook;
  hook.p_B = crane->calcTip(t);
  hook.p_W = hull.p_WBo + hull.R_WB * hook.p_B;
  const Vector3 v_B =
      hull.nu.head<3>() + hull.nu.tail<3>().cross(hook.p_B) + crane->calcTipVelocity(t);
  hook.v_W = hull.R_WB * v_B;
  return hook;
}

}  // namespace

WireReading WireLink::calcReading(const HullMotion& hull, const Vector3& p_W_load,
                                  const Vector3& v_W_load) const {
  const HookPoint hook = calcHook(lift_, crane_, hull);
  if (lift_.isDone(hull.time)) {  // landed or dropped: the wire carries nothing
    WireReading landed;
    landed.p_W_hook = hook.p_W;
    landed.p_W_load = hook.p_W;
    landed.p_B_hook = hook.p_B;
    return landed;
  }
  const double t = hull.time;
  WireReading reading = calcWireReading(
      hook.p_W, hook.v_W, p_W_load, v_W_load, lift_.calcUnstretchedLength(t, gravity_),
      lift_.calcUnstretchedLengthRate(t, gravity_), lift_.wire_stiffness, lift_.wire_damping);
  reading.p_B_hook = hook.p_B;
  return reading;
}

WireReading WireLink::calcReading(const SimTK::State& state) const {
  return calcReading(calcHullMotion(state, hull_), toEigen(load_.getBodyOriginLocation(state)),
                     toEigen(load_.getBodyOriginVelocity(state)));
}

Vector3 WireLink::calcPickUpPoint(const HullMotion& hull) const {
  const HookPoint hook = calcHook(lift_, crane_, hull);
  // the static hanging length: with the stretch m g / k still to be taken in (lift_plan.h)
  // the wire is just taut and unloaded; after an instant hand-over it carries the weight
  const double length = lift_.calcWireLength(0.0) + lift_.mass * gravity_ / lift_.wire_stiffness;
  const double dx = lift_.pick_offset.x(), dy = lift_.pick_offset.y();
  const double below = std::sqrt(std::max(0.0, length * length - dx * dx - dy * dy));
  return hook.p_W + Vector3(dx, dy, -below);
}

void WireLoadForce::calcForce(const SimTK::State& state,
                              SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                              SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                              SimTK::Vector& /*mobility_forces*/) const {
  const WireReading wire = link_->calcReading(state);
  if (wire.slack) return;
  link_->getLoadBody().applyForceToBodyPoint(state, SimTK::Vec3(0),
                                             toSimTK(-wire.tension * wire.e_W), body_forces);
}

SimTK::Real WireLoadForce::calcPotentialEnergy(const SimTK::State& state) const {
  const WireReading wire = link_->calcReading(state);
  if (!(wire.stretch > 0.0) || link_->getLift().isDone(state.getTime())) return 0.0;
  return 0.5 * link_->getLift().wire_stiffness * wire.stretch * wire.stretch;
}

Vector6 WireHullLoad::calcLoad(const HullMotion& motion) const {
  Vector6 tau = Vector6::Zero();
  if (motion.state == nullptr || link_->getLift().crane < 0) return tau;
  const WireReading wire = link_->calcReading(*motion.state);
  if (wire.slack) return tau;
  const Vector3 F_B = motion.R_WB.transpose() * (wire.tension * wire.e_W);
  tau << F_B, wire.p_B_hook.cross(F_B);
  return tau;
}

}  // namespace shipmotion
