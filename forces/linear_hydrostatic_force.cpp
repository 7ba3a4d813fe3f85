#include "forces/linear_hydrostatic_force.h"

#include <cmath>
#include <utility>

namespace shipmotion {

namespace {

// central-difference steps: 1 mm in heave, 1e-4 rad in roll and pitch (a truncation error
// of (h^2 / 6) tau''' and, at a mesh vertex on the waterline, half the jump of dA_wp/dz
// times h: both far below the 1e-3 to which the tests compare the stiffness)
const Vector3 kStep(1e-3, 1e-4, 1e-4);

// the pose of [z, roll, pitch] at x = y = 0, yaw 0 (surge, sway and yaw do not change the
// calm-water load in B)
HullMotion poseAt(const Vector3& q) {
  HullMotion motion;
  motion.p_WBo = Vector3(0.0, 0.0, q(0));
  motion.R_WB = rotationFromRollPitch(q(1), q(2));
  return motion;
}

}  // namespace

LinearHydrostaticLoad::LinearHydrostaticLoad(std::shared_ptr<const HullMesh> mesh,
                                             double water_density, double gravity,
                                             const FloatingEquilibrium& equilibrium)
    : HydrostaticLoad(std::move(mesh), water_density, gravity),
      q_0_(equilibrium.heave, equilibrium.roll, equilibrium.pitch) {
  // the exact load in W axes (yaw 0: W is the heading frame H), [F_W; M_Bo_W]
  const auto load = [&](const Vector3& q) {
    const HullMotion motion = poseAt(q);
    const Vector6 tau_B = HydrostaticLoad::calcLoad(motion);
    Vector6 tau_H;
    tau_H << motion.R_WB * tau_B.head<3>(), motion.R_WB * tau_B.tail<3>();
    return tau_H;
  };
  const auto energy = [&](const Vector3& q) {
    return HydrostaticLoad::calcPotentialEnergy(poseAt(q));
  };
  tau_0_ = load(q_0_);
  U_0_ = energy(q_0_);
  for (int a = 0; a < 3; ++a) {
    const Vector3 e = kStep(a) * Vector3::Unit(a);
    J_.col(a) = (load(q_0_ + e) - load(q_0_ - e)) / (2.0 * kStep(a));
    const double up = energy(q_0_ + e), down = energy(q_0_ - e);
    U_gradient_(a) = (up - down) / (2.0 * kStep(a));
    U_hessian_(a, a) = (up - 2.0 * U_0_ + down) / (kStep(a) * kStep(a));
    for (int b = 0; b < a; ++b) {
      const Vector3 f = kStep(b) * Vector3::Unit(b);
      U_hessian_(a, b) = (energy(q_0_ + e + f) - energy(q_0_ + e - f) - energy(q_0_ - e + f) +
                          energy(q_0_ - e - f)) /
                         (4.0 * kStep(a) * kStep(b));
      U_hessian_(b, a) = U_hessian_(a, b);
    }
  }
}

Vector3 LinearHydrostaticLoad::calcDeviation(const HullMotion& motion, const Vector3& rpy) const {
  return Vector3(motion.p_WBo.z(), rpy[0], rpy[1]) - q_0_;
}

Vector6 LinearHydrostaticLoad::calcLoad(const HullMotion& motion) const {
  // linear in the heading frame H = Rz(yaw), where buoyancy stays vertical (a restoring
  // linear in B would tilt with the hull and push it sideways: a spurious mean force from
  // heave times pitch), then in B: R_BH = R_WB^T Rz(yaw)
  const Vector3 rpy = rollPitchYawFromRotation(motion.R_WB);
  const Vector6 tau_H = tau_0_ + J_ * calcDeviation(motion, rpy);
  const Matrix3 R_BH =
      motion.R_WB.transpose() * toEigen(rotationFromRollPitchYaw(0.0, 0.0, rpy[2]));
  Vector6 tau_B;
  tau_B << R_BH * tau_H.head<3>(), R_BH * tau_H.tail<3>();
  return tau_B;
}

double LinearHydrostaticLoad::calcPotentialEnergy(const HullMotion& motion) const {
  const Vector3 dq = calcDeviation(motion, rollPitchYawFromRotation(motion.R_WB));
  return U_0_ + U_gradient_.dot(dq) + 0.5 * dq.dot(U_hessian_ * dq);
}

Matrix3 LinearHydrostaticLoad::getStiffness() const { return -J_.block<3, 3>(2, 0); }

}  // namespace shipmotion
