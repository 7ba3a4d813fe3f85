#include "forces/external_load.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "forces/hull_load_force.h"

namespace shipmotion {
namespace {

double valueOrZero(const TimeFunctionPtr& f, double t) { return f ? f->value(t) : 0.0; }

}  // namespace

AxisMomentLoad::AxisMomentLoad(Dof axis, TimeFunctionPtr moment, std::string name)
    : axis_(axis), moment_(std::move(moment)), name_(std::move(name)) {
  if (axis_ != kRoll && axis_ != kPitch && axis_ != kYaw) {
    std::ostringstream out;
    out << name_ << ": axis index " << int(axis_) << " is invalid; valid: " << int(kRoll)
        << " (x_B), " << int(kPitch) << " (y_B) or " << int(kYaw) << " (z_B)";
    throw std::invalid_argument(out.str());
  }
  if (!moment_) {
    throw std::invalid_argument(name_ + ": moment is null; valid: a non-null TimeFunctionPtr");
  }
}

Vector6 AxisMomentLoad::calcLoad(const HullMotion& motion) const {
  // a pure couple about the body axis: no force, the same moment about every point
  Vector6 tau = Vector6::Zero();
  tau[axis_] = moment_->value(motion.time);
  return tau;
}

std::shared_ptr<AxisMomentLoad> makeHeelingMoment(TimeFunctionPtr moment) {
  return std::make_shared<AxisMomentLoad>(kRoll, std::move(moment), "heeling_moment");
}
std::shared_ptr<AxisMomentLoad> makeTrimmingMoment(TimeFunctionPtr moment) {
  return std::make_shared<AxisMomentLoad>(kPitch, std::move(moment), "trimming_moment");
}
std::shared_ptr<AxisMomentLoad> makeYawMoment(TimeFunctionPtr moment) {
  return std::make_shared<AxisMomentLoad>(kYaw, std::move(moment), "yaw_moment");
}

PointLoad::PointLoad(std::string name, LoadFrame frame, const Vector3& p_BoP, TimeVector3 force,
                     TimeVector3 moment)
    : name_(std::move(name)),
      frame_(frame),
      p_BoP_(p_BoP),
      force_(std::move(force)),
      moment_(std::move(moment)) {
  if (name_.empty()) {
    throw std::invalid_argument("point load: name is empty; valid: a non-empty output name");
  }
  if (!p_BoP_.allFinite()) {
    std::ostringstream out;
    out << name_ << ": point p_BoP = (" << p_BoP_.transpose()
        << ") m is invalid; valid: finite coordinates in B";
    throw std::invalid_argument(out.str());
  }
}

Vector3 PointLoad::calcForce(double time) const {
  return {valueOrZero(force_[0], time), valueOrZero(force_[1], time), valueOrZero(force_[2], time)};
}

Vector3 PointLoad::calcMoment(double time) const {
  return {valueOrZero(moment_[0], time), valueOrZero(moment_[1], time),
          valueOrZero(moment_[2], time)};
}

bool PointLoad::variesWithTime(double t0, double t1) const {
  const auto varies = [&](const TimeFunctionPtr& f) { return f && !f->isConstantOn(t0, t1); };
  return std::any_of(force_.begin(), force_.end(), varies) ||
         std::any_of(moment_.begin(), moment_.end(), varies);
}

Vector6 PointLoad::calcLoad(const HullMotion& motion) const {
  Vector3 F_B = calcForce(motion.time);
  Vector3 M_B = calcMoment(motion.time);
  if (frame_ == LoadFrame::kWorld) {
    // a fixed direction in space turns in B as the hull moves
    F_B = motion.R_WB.transpose() * F_B;
    M_B = motion.R_WB.transpose() * M_B;
  }
  Vector6 tau;
  tau << F_B, p_BoP_.cross(F_B) + M_B;
  return tau;
}

SimTK::Force::Custom addHeelingMomentForce(SimTK::GeneralForceSubsystem& forces,
                                           const SimTK::MobilizedBody& hull,
                                           TimeFunctionPtr moment) {
  return addHullLoadForce(forces, hull, makeHeelingMoment(std::move(moment)));
}

SimTK::Force::Custom addTrimmingMomentForce(SimTK::GeneralForceSubsystem& forces,
                                            const SimTK::MobilizedBody& hull,
                                            TimeFunctionPtr moment) {
  return addHullLoadForce(forces, hull, makeTrimmingMoment(std::move(moment)));
}

SimTK::Force::Custom addYawMomentForce(SimTK::GeneralForceSubsystem& forces,
                                       const SimTK::MobilizedBody& hull, TimeFunctionPtr moment) {
  return addHullLoadForce(forces, hull, makeYawMoment(std::move(moment)));
}

SimTK::Force::Custom addPointLoadForce(SimTK::GeneralForceSubsystem& forces,
                                       const SimTK::MobilizedBody& hull, std::string name,
                                       LoadFrame frame, const Vector3& p_BoP, TimeVector3 force,
                                       TimeVector3 moment) {
  return addHullLoadForce(forces, hull,
                          std::make_shared<PointLoad>(std::move(name), frame, p_BoP,
                                                      std::move(force), std::move(moment)));
}

}  // namespace shipmotion
