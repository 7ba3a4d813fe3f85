// ctest-labels: unit
// The quay fender (forces/fender.h): compression only (it pushes the hull away from the quay
// and never pulls), the load-deflection law at the hull's bearing point, the regularised
// Coulomb friction against sliding, and F = -dU/dx by finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "forces/fender.h"

namespace shipmotion {
namespace {

constexpr double kStiffness = 2.0e6;  // N/m

// a fender on a quay to port: face at y = 10 m, pushing towards -y
FenderParameters portFender() {
  FenderParameters p;
  p.name = "fender";
  p.p_W_face = Vector3(25.0, 10.0, 5.0);
  p.n_W = Vector3(0.0, -2.0, 0.0);  // normalised by the fender
  p.p_B_contact = Vector3(25.0, 10.0, 10.0);
  p.curve = ElasticCurve::linear(kStiffness);
  return p;
}

// the hull upright with Bo at (0, y, -5): the bearing point is at y_W = 10 + y
HullMotion hullAt(double y) {
  HullMotion motion;
  motion.p_WBo = Vector3(0.0, y, -5.0);
  return motion;
}

TEST(Fender, OnlyPushes) {
  const Fender fender(portFender());
  // from 0.5 m clear of the face to 0.5 m into it: never a pull, and k delta when compressed
  for (int i = -50; i <= 50; ++i) {
    const double y = 0.01 * i;  // > 0: the hull moved towards the quay by y
    const Vector6 tau = fender.calcLoad(hullAt(y));
    EXPECT_LE(tau[kSway], 0.0) << y;  // along n = -y_W only
    EXPECT_EQ(tau[kSurge], 0.0);
    EXPECT_EQ(tau[kHeave], 0.0);
    EXPECT_NEAR(tau[kSway], y > 0.0 ? -kStiffness * y : 0.0, 1e-6) << y;
    EXPECT_EQ(fender.calcReading(hullAt(y)).isInContact(), y > 0.0) << y;
  }
  // the moment about Bo of a push at the bearing point (25, 10, 10): M = p x F
  const Vector6 tau = fender.calcLoad(hullAt(0.1));
  const Vector3 M = Vector3(25.0, 10.0, 10.0).cross(Vector3(0.0, -kStiffness * 0.1, 0.0));
  EXPECT_NEAR((tau.tail<3>() - M).norm(), 0.0, 1e-6);
}

TEST(Fender, TableFenderFollowsItsLoadDeflectionCurve) {
  FenderParameters p = portFender();
  p.curve = ElasticCurve::table({{0.2, 2e5}, {0.4, 8e5}});
  const Fender fender(p);
  EXPECT_NEAR(fender.calcReading(hullAt(0.1)).normal_force, 1e5, 1e-6);
  EXPECT_NEAR(fender.calcReading(hullAt(0.3)).normal_force, 5e5, 1e-6);
  EXPECT_NEAR(fender.calcReading(hullAt(0.5)).normal_force, 1.1e6, 1e-6);
  EXPECT_EQ(fender.calcReading(hullAt(-0.1)).normal_force, 0.0);
}

TEST(Fender, FrictionOpposesSlidingAndIsBoundedByMuN) {
  FenderParameters p = portFender();
  p.friction = 0.3;
  const Fender fender(p);
  HullMotion hull = hullAt(0.1);  // N = 2e5 N
  // surging forward at 0.5 m/s >> v_s = 0.01 m/s: close to mu N, backwards
  hull.nu[kSurge] = 0.5;
  const FenderReading fast = fender.calcReading(hull);
  const double muN = 0.3 * 2e5;
  EXPECT_LT(fast.friction_W.x(), 0.0);
  EXPECT_LE(fast.friction_W.norm(), muN);
  EXPECT_NEAR(fast.friction_W.norm(), muN * 0.5 / std::hypot(0.5, 0.01), 1e-6);
  // the normal velocity is not sliding: pressing into the fender gives no friction
  hull.nu.setZero();
  hull.nu[kSway] = 0.3;
  EXPECT_NEAR(fender.calcReading(hull).friction_W.norm(), 0.0, 1e-9);
  // clear of the face: no friction either
  HullMotion clear = hullAt(-0.1);
  clear.nu[kSurge] = 0.5;
  EXPECT_TRUE(fender.calcLoad(clear).isZero(0.0));
}

TEST(Fender, ForceIsMinusTheGradientOfItsEnergy) {
  // heeled and yawed so that the bearing point's depth in the face is a function of all
  // six coordinates; central differences with h = 1e-5: exact for the piecewise-quadratic U
  // inside a segment but for round-off of the deflection (~1e-14 m from coordinates ~25 m)
  // times F ~ 1e5 N over 2 h, ~1e-4 N: a tolerance of 1e-6 of the force and of the moment
  HullMotion hull = hullAt(0.05);
  hull.R_WB =
      (Eigen::AngleAxisd(0.02, Vector3::UnitZ()) * Eigen::AngleAxisd(-0.03, Vector3::UnitX()))
          .toRotationMatrix();
  FenderParameters p = portFender();
  p.curve = ElasticCurve::table({{0.2, 2e5}, {0.4, 8e5}, {1.0, 2e6}});
  const Fender fender(p);
  const Vector6 tau = fender.calcLoad(hull);
  ASSERT_GT(fender.calcReading(hull).normal_force, 0.0);
  const Vector3 F_W = hull.R_WB * tau.head<3>(), M_W = hull.R_WB * tau.tail<3>();
  const double h = 1e-5;
  for (int i = 0; i < 3; ++i) {
    HullMotion plus = hull, minus = hull;
    plus.p_WBo[i] += h;
    minus.p_WBo[i] -= h;
    EXPECT_NEAR(-(fender.calcPotentialEnergy(plus) - fender.calcPotentialEnergy(minus)) / (2 * h),
                F_W[i], 1e-6 * F_W.norm())
        << i;
    plus = hull;
    minus = hull;
    plus.R_WB = Eigen::AngleAxisd(h, Vector3::Unit(i)).toRotationMatrix() * hull.R_WB;
    minus.R_WB = Eigen::AngleAxisd(-h, Vector3::Unit(i)).toRotationMatrix() * hull.R_WB;
    EXPECT_NEAR(-(fender.calcPotentialEnergy(plus) - fender.calcPotentialEnergy(minus)) / (2 * h),
                M_W[i], 1e-6 * M_W.norm())
        << i;
  }
}

TEST(Fender, RefusesAZeroNormalAndNegativeFriction) {
  FenderParameters p = portFender();
  p.n_W = Vector3::Zero();
  EXPECT_THROW(Fender fender(p), std::invalid_argument);
  p = portFender();
  p.friction = -0.1;
  EXPECT_THROW(Fender fender(p), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
