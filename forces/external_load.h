// External loads given as functions of time: the paper's heeling moment M_kr(t), trimming
// moment M_diff(t), yaw moment M_z(t) (paper eqs. 1), and a general force F(t) with a moment
// M(t) acting at a point of the hull, expressed in B (turning with the hull) or in W (fixed
// direction in space).
//
// Signs (PHYSICS.md section 1): moments are right-handed about x_B, y_B, z_B, so a positive
// heeling moment heels the ship starboard down, a positive trimming moment trims it bow
// down, a positive yaw moment turns the bow to port.
//
// A force F at the point P of the hull gives about Bo
//   tau = [F_B; p_BoP x F_B + M_B],   F_B = F (frame B) or R_WB^T F (frame W),
// the same for M (a couple is the same about every point).
//
// Dependence: the axis moments and a body-frame point load depend only on time; a
// world-frame point load on time and attitude. None reads velocities or state variables.
#pragma once

#include <array>
#include <memory>
#include <string>

#include <Simbody.h>

#include "forces/hull_load.h"
#include "src/core/time_function.h"

namespace shipmotion {

// the frame in which a load's components are given.
enum class LoadFrame { kBody, kWorld };

// a moment M(t) (N m) about one axis of B: x_B (heel), y_B (trim) or z_B (yaw).
class AxisMomentLoad : public HullLoad {
 public:
  // axis: kRoll, kPitch or kYaw (conventions.h); moment: N m, not null; name for output.
  // throws std::invalid_argument naming the element for a null moment or another axis.
  AxisMomentLoad(Dof axis, TimeFunctionPtr moment, std::string name);

  Vector6 calcLoad(const HullMotion& motion) const override;
  std::string name() const override { return name_; }
  bool variesWithTime(double t0, double t1) const override {
    return !moment_->isConstantOn(t0, t1);
  }
  Dof getAxis() const { return axis_; }
  const TimeFunction& getMoment() const { return *moment_; }

 private:
  Dof axis_;
  TimeFunctionPtr moment_;
  std::string name_;
};

// M_kr(t) about x_B, named "heeling_moment"; positive heels starboard down.
std::shared_ptr<AxisMomentLoad> makeHeelingMoment(TimeFunctionPtr moment);
// M_diff(t) about y_B, named "trimming_moment"; positive trims bow down.
std::shared_ptr<AxisMomentLoad> makeTrimmingMoment(TimeFunctionPtr moment);
// M_z(t) about z_B, named "yaw_moment"; positive turns the bow to port.
std::shared_ptr<AxisMomentLoad> makeYawMoment(TimeFunctionPtr moment);

// three time functions, one per component (x, y, z); a null component is zero.
using TimeVector3 = std::array<TimeFunctionPtr, 3>;

// a force F(t) (N) at the point P (p_BoP in B, m) and a moment M(t) (N m), components in
// `frame`.
class PointLoad : public HullLoad {
 public:
  // throws std::invalid_argument naming the element for a non-finite p_BoP or an empty name.
  PointLoad(std::string name, LoadFrame frame, const Vector3& p_BoP, TimeVector3 force,
            TimeVector3 moment = {});

  Vector6 calcLoad(const HullMotion& motion) const override;
  std::string name() const override { return name_; }
  bool variesWithTime(double t0, double t1) const override;
  LoadFrame getFrame() const { return frame_; }
  const Vector3& getPoint() const { return p_BoP_; }
  // F(t) and M(t) in the load's own frame (N, N m).
  Vector3 calcForce(double time) const;
  Vector3 calcMoment(double time) const;

 private:
  std::string name_;
  LoadFrame frame_;
  Vector3 p_BoP_;
  TimeVector3 force_;
  TimeVector3 moment_;
};

// stand-alone Simbody force elements (hull_load_force.h) for the loads above.
SimTK::Force::Custom addHeelingMomentForce(SimTK::GeneralForceSubsystem& forces,
                                           const SimTK::MobilizedBody& hull,
                                           TimeFunctionPtr moment);
SimTK::Force::Custom addTrimmingMomentForce(SimTK::GeneralForceSubsystem& forces,
                                            const SimTK::MobilizedBody& hull,
                                            TimeFunctionPtr moment);
SimTK::Force::Custom addYawMomentForce(SimTK::GeneralForceSubsystem& forces,
                                       const SimTK::MobilizedBody& hull, TimeFunctionPtr moment);
SimTK::Force::Custom addPointLoadForce(SimTK::GeneralForceSubsystem& forces,
                                       const SimTK::MobilizedBody& hull, std::string name,
                                       LoadFrame frame, const Vector3& p_BoP, TimeVector3 force,
                                       TimeVector3 moment = {});

}  // namespace shipmotion
