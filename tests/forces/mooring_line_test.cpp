// ctest-labels: unit
// The mooring line (forces/mooring_line.h) against its closed form: tension k (d - L0)
// along the line from the fairlead to the anchor, applied at the fairlead (force and moment
// recomputed here in W and turned into B), slack when unloaded, a table line following
// its table, pretension giving the static tension, damping on the extension rate, and
// F = -dU/dx by finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "forces/mooring_line.h"
#include "src/core/conventions.h"

namespace shipmotion {
namespace {

constexpr double kStiffness = 2.0e5;  // N/m
constexpr double kDamping = 3.0e4;    // N s/m

// the hull heeled, trimmed, yawed and moved off the origin, so that every frame term counts
HullMotion tiltedHull() {
  HullMotion motion;
  motion.R_WB = toEigen(rotationFromRollPitchYaw(0.05, -0.02, 0.3));
  motion.p_WBo = Vector3(1.5, -0.7, -5.0);
  return motion;
}

MooringLineParameters breastLine(double length) {
  MooringLineParameters p;
  p.name = "breast";
  p.p_B_fairlead = Vector3(30.0, 10.0, 10.0);
  p.p_W_anchor = Vector3(35.0, 30.0, 5.0);
  p.length = length;
  p.curve = ElasticCurve::linear(kStiffness);
  return p;
}

Vector3 fairleadInWorld(const HullMotion& m, const MooringLineParameters& p) {
  return m.p_WBo + m.R_WB * p.p_B_fairlead;
}

TEST(MooringLine, TautLineIsHookesLawAlongTheLineAtTheFairlead) {
  const HullMotion hull = tiltedHull();
  const MooringLineParameters p = breastLine(14.0);
  const Vector3 r = p.p_W_anchor - fairleadInWorld(hull, p);
  ASSERT_GT(r.norm(), 14.5);  // ~15.1 m with the hull's yaw
  const double T = kStiffness * (r.norm() - 14.0);
  // the load on the hull recomputed in W: force T r/|r| at the fairlead, moment about Bo
  const Vector3 F_W = T * r.normalized();
  const Vector3 M_W = (fairleadInWorld(hull, p) - hull.p_WBo).cross(F_W);
  const MooringLine line(p);
  const Vector6 tau = line.calcLoad(hull);
  const Vector3 F_B = hull.R_WB.transpose() * F_W, M_B = hull.R_WB.transpose() * M_W;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(tau[i], F_B[i], 1e-9 * T) << i;
    EXPECT_NEAR(tau[3 + i], M_B[i], 1e-9 * T * 50.0) << i;
  }
  const MooringReading reading = line.calcReading(hull);
  EXPECT_NEAR(reading.tension, T, 1e-9 * T);
  EXPECT_FALSE(reading.slack);
}

TEST(MooringLine, SlackLineCarriesNoForce) {
  const HullMotion hull = tiltedHull();
  const MooringLineParameters p = breastLine(30.0);  // longer than the distance (~15 m)
  const MooringLine line(p);
  EXPECT_TRUE(line.calcLoad(hull).isZero(0.0));
  EXPECT_TRUE(line.calcReading(hull).slack);
  EXPECT_EQ(line.calcPotentialEnergy(hull), 0.0);
  // slack and the hull moving fast away from the anchor: still nothing
  HullMotion moving = hull;
  moving.nu << -3.0, -3.0, 0.0, 0.0, 0.0, 0.1;
  MooringLineParameters damped = p;
  damped.damping = kDamping;
  EXPECT_TRUE(MooringLine(damped).calcLoad(moving).isZero(0.0));
}

TEST(MooringLine, DampingActsOnTheExtensionRateAndNeverPushes) {
  HullMotion hull;  // upright at the origin: the fairlead's velocity is nu's linear part
  MooringLineParameters p = breastLine(0.0);
  const Vector3 r = p.p_W_anchor - p.p_B_fairlead;
  p.length = r.norm() - 0.1;  // 0.1 m stretched: k x = 2e4 N
  p.damping = kDamping;
  const Vector3 e = r.normalized();
  // moving away from the anchor at 0.2 m/s (and sideways, which does not count)
  const Vector3 side = e.cross(Vector3::UnitZ()).normalized();
  hull.nu.head<3>() = -0.2 * e + 0.5 * side;
  const MooringLine line(p);
  EXPECT_NEAR(line.calcReading(hull).tension, kStiffness * 0.1 + kDamping * 0.2, 1e-6);
  EXPECT_NEAR(line.calcReading(hull).extension_rate, 0.2, 1e-12);
  // closing at 1 m/s: k x - c v = 2e4 - 3e4 < 0 would push; a line cannot
  hull.nu.head<3>() = 1.0 * e;
  EXPECT_EQ(line.calcReading(hull).tension, 0.0);
  EXPECT_TRUE(line.calcLoad(hull).isZero(0.0));
  // a yaw rate moves the fairlead too: v = w x p
  hull.nu.setZero();
  hull.nu[kYaw] = 0.01;
  const Vector3 v = Vector3(0, 0, 0.01).cross(p.p_B_fairlead);
  EXPECT_NEAR(line.calcReading(hull).extension_rate, -e.dot(v), 1e-14);
}

TEST(MooringLine, TableLineTensionFollowsTheTable) {
  HullMotion hull;
  MooringLineParameters p = breastLine(0.0);
  p.curve = ElasticCurve::table({{0.5, 1e5}, {1.0, 3e5}, {1.5, 7e5}});
  const double d = (p.p_W_anchor - p.p_B_fairlead).norm();
  // extensions at, between and past the table's points: the interpolated tensions by hand
  const double extensions[] = {0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0};
  const double tensions[] = {0.5e5, 1e5, 2e5, 3e5, 5e5, 7e5, 1.1e6};
  for (int i = 0; i < 7; ++i) {
    p.length = d - extensions[i];
    EXPECT_NEAR(MooringLine(p).calcReading(hull).tension, tensions[i], 1e-9 * tensions[i])
        << extensions[i];
  }
}

TEST(MooringLine, PretensionGivesTheStaticTension) {
  const HullMotion hull = tiltedHull();
  for (const ElasticCurve& curve :
       {ElasticCurve::linear(kStiffness), ElasticCurve::table({{0.5, 1e5}, {1.0, 3e5}})}) {
    MooringLineParameters p = breastLine(0.0);
    p.curve = curve;
    p.length = calcUnstretchedLength(fairleadInWorld(hull, p), p.p_W_anchor, curve, 1.5e5);
    EXPECT_NEAR(MooringLine(p).calcReading(hull).tension, 1.5e5, 1e-9 * 1.5e5);
  }
}

TEST(MooringLine, ForceIsMinusTheGradientOfItsEnergy) {
  // U(p_WBo, R_WB): translations give F_W = -dU/dp, small rotations about W axes through Bo
  // give M_W = -dU/dtheta. Central differences, h = 1e-5 m or rad: truncation ~ h^2 U''' is
  // negligible; round-off: d (~20 m, from coordinates ~35 m) to ~1e-14 m, times T ~ 1e5 N,
  // over 2 h: ~1e-4 N, so a tolerance of 1e-6 of the force (~0.1 N) and of the moment
  for (const bool table : {false, true}) {
    const HullMotion hull = tiltedHull();
    MooringLineParameters p = breastLine(14.0);  // taut by ~1.1 m
    if (table) p.curve = ElasticCurve::table({{0.5, 1e5}, {1.0, 3e5}, {3.0, 9e5}});
    const MooringLine line(p);
    const Vector6 tau = line.calcLoad(hull);
    ASSERT_GT(line.calcReading(hull).tension, 1e5);
    const Vector3 F_W = hull.R_WB * tau.head<3>(), M_W = hull.R_WB * tau.tail<3>();
    const double h = 1e-5;
    for (int i = 0; i < 3; ++i) {
      HullMotion plus = hull, minus = hull;
      plus.p_WBo[i] += h;
      minus.p_WBo[i] -= h;
      const double dU = line.calcPotentialEnergy(plus) - line.calcPotentialEnergy(minus);
      EXPECT_NEAR(-dU / (2 * h), F_W[i], 1e-6 * F_W.norm())
          << "force " << i << (table ? " table" : "");
      const Vector3 axis = Vector3::Unit(i);
      plus = hull;
      minus = hull;
      plus.R_WB = Eigen::AngleAxisd(h, axis).toRotationMatrix() * hull.R_WB;
      minus.R_WB = Eigen::AngleAxisd(-h, axis).toRotationMatrix() * hull.R_WB;
      const double dUr = line.calcPotentialEnergy(plus) - line.calcPotentialEnergy(minus);
      EXPECT_NEAR(-dUr / (2 * h), M_W[i], 1e-6 * M_W.norm())
          << "moment " << i << (table ? " table" : "");
    }
  }
}

TEST(MooringLine, RefusesNonPositiveLengthAndNegativeDamping) {
  EXPECT_THROW(MooringLine(breastLine(0.0)), std::invalid_argument);
  EXPECT_THROW(MooringLine(breastLine(-3.0)), std::invalid_argument);
  MooringLineParameters p = breastLine(10.0);
  p.damping = -1.0;
  EXPECT_THROW(MooringLine line(p), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
