#include "src/simulation/step_knots.h"

#include <algorithm>
#include <cmath>

#include "src/core/conventions.h"

namespace shipmotion {

Knot makeKnot(const SimTK::MultibodySystem& system, const SimTK::State& state) {
  system.realize(state, SimTK::Stage::Acceleration);
  Knot knot;
  knot.t = state.getTime();
  knot.q = toEigenVector(state.getQ());
  knot.qdot = toEigenVector(state.getQDot());
  knot.u = toEigenVector(state.getU());
  knot.udot = toEigenVector(state.getUDot());
  return knot;
}

namespace {

// the cubic Hermite basis at t in [a.t, b.t]: the weights of a's value, a's rate times h,
// b's value, b's rate times h
struct HermiteWeights {
  double h, h00, h10, h01, h11;
};

HermiteWeights hermiteWeights(const Knot& a, const Knot& b, double t) {
  const double h = b.t - a.t;
  const double s = h > 0.0 ? std::clamp((t - a.t) / h, 0.0, 1.0) : 1.0;
  return {h, (1 + 2 * s) * (1 - s) * (1 - s), s * (1 - s) * (1 - s), s * s * (3 - 2 * s),
          s * s * (s - 1)};
}

}  // namespace

void interpolateCoordinates(const Knot& a, const Knot& b, double t, Eigen::VectorXd* q,
                            Eigen::VectorXd* u) {
  const HermiteWeights w = hermiteWeights(a, b, t);
  *q = w.h00 * a.q + w.h10 * w.h * a.qdot + w.h01 * b.q + w.h11 * w.h * b.qdot;
  *u = w.h00 * a.u + w.h10 * w.h * a.udot + w.h01 * b.u + w.h11 * w.h * b.udot;
}

HullMotion interpolateMotion(const Knot& a, const Knot& b, double t) {
  const HermiteWeights w = hermiteWeights(a, b, t);
  const Eigen::Matrix<double, 7, 1> q = w.h00 * a.q.head<7>() + w.h10 * w.h * a.qdot.head<7>() +
                                        w.h01 * b.q.head<7>() + w.h11 * w.h * b.qdot.head<7>();
  const Vector6 u = w.h00 * a.u.head<6>() + w.h10 * w.h * a.udot.head<6>() + w.h01 * b.u.head<6>() +
                    w.h11 * w.h * b.udot.head<6>();
  const SimTK::Rotation R_WB(SimTK::Quaternion(SimTK::Vec4(q[0], q[1], q[2], q[3])));
  HullMotion motion;
  motion.time = t;
  motion.R_WB = toEigen(R_WB);
  motion.p_WBo = q.tail<3>();
  motion.nu = nuFromFreeSpeeds(SimTK::Vec3(u[0], u[1], u[2]), SimTK::Vec3(u[3], u[4], u[5]), R_WB);
  return motion;
}

double heelOf(const HullMotion& motion) { return rollPitchYawFromRotation(motion.R_WB)[0]; }

double findHeelCrossing(const Knot& a, const Knot& b, double limit) {
  double low = a.t, high = b.t;
  if (std::abs(heelOf(interpolateMotion(a, b, low))) > limit) return low;
  for (int i = 0; i < 60; ++i) {  // 2^-60 of the step
    const double middle = 0.5 * (low + high);
    (std::abs(heelOf(interpolateMotion(a, b, middle))) > limit ? high : low) = middle;
  }
  return high;
}

}  // namespace shipmotion
