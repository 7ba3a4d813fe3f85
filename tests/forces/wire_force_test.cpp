// ctest-labels: unit
// The crane wire's tension-only spring-damper law (forces/wire_force.h) against its closed
// form, its energy (F = -dU/dx) and the slack cases.
#include <gtest/gtest.h>

#include <cmath>

#include "forces/wire_force.h"

namespace shipmotion {
namespace {

const Vector3 kHook(1.0, -2.0, 30.0);
constexpr double kStiffness = 5.0e7;  // N/m
constexpr double kDamping = 2.0e5;    // N s/m
constexpr double kLength = 12.0;      // m

TEST(WireReading, TautWireTensionIsSpringPlusDampingAlongTheWire) {
  // the load 12.05 m from the hook along (3, 4, -12)/13, moving away along the wire at 0.1 m/s
  // while the hoist pays out at 0.02 m/s: T = k 0.05 + c (0.1 - 0.02)
  const Vector3 e = Vector3(3.0, 4.0, -12.0) / 13.0;
  const Vector3 p = kHook + 12.05 * e;
  const Vector3 v = 0.1 * e + Vector3(4.0, -3.0, 0.0) * 0.7;  // plus a sideways velocity
  const WireReading wire =
      calcWireReading(kHook, Vector3::Zero(), p, v, kLength, 0.02, kStiffness, kDamping);
  EXPECT_NEAR(wire.tension, kStiffness * 0.05 + kDamping * 0.08, 1e-6);
  EXPECT_FALSE(wire.slack);
  EXPECT_NEAR(wire.stretch, 0.05, 1e-12);
  EXPECT_NEAR((wire.e_W - e).norm(), 0.0, 1e-15);
  // the swing from the downward vertical: tan = 5 / 12
  EXPECT_NEAR(wire.swing, std::atan2(5.0, 12.0), 1e-14);
  EXPECT_NEAR(wire.offsetX(), 12.05 * 3.0 / 13.0, 1e-12);
  EXPECT_NEAR(wire.offsetY(), 12.05 * 4.0 / 13.0, 1e-12);
}

TEST(WireReading, HookVelocityCountsInTheStretchRate) {
  // hook and load moving together: no stretch rate, spring only
  const Vector3 p = kHook - Vector3(0, 0, 12.03);
  const Vector3 v(0.3, 0.2, -0.4);
  const WireReading wire = calcWireReading(kHook, v, p, v, kLength, 0.0, kStiffness, kDamping);
  EXPECT_NEAR(wire.tension, kStiffness * 0.03, 1e-6);
}

TEST(WireReading, SlackWireCarriesNoForce) {
  // shorter than its unstretched length: slack, whatever the velocities
  const Vector3 p = kHook - Vector3(0, 0, 11.5);
  const WireReading slack = calcWireReading(kHook, Vector3::Zero(), p, Vector3(0, 0, -3.0), kLength,
                                            0.0, kStiffness, kDamping);
  EXPECT_EQ(slack.tension, 0.0);
  EXPECT_TRUE(slack.slack);
  EXPECT_NEAR(slack.stretch, -0.5, 1e-12);
  // taut but closing fast: the damping would push, a wire cannot (tension only)
  const Vector3 q = kHook - Vector3(0, 0, 12.001);
  const WireReading closing = calcWireReading(kHook, Vector3::Zero(), q, Vector3(0, 0, 1.0),
                                              kLength, 0.0, kStiffness, kDamping);
  ASSERT_LT(kStiffness * 0.001 - kDamping * 1.0, 0.0);
  EXPECT_EQ(closing.tension, 0.0);
  EXPECT_TRUE(closing.slack);
}

TEST(WireReading, SpringForceIsMinusTheGradientOfItsEnergy) {
  // U(p) = 1/2 k (|p - h| - L)^2; the force on the load -T e must equal -grad U. Central
  // differences with h = 1e-4 m: truncation (third derivative of U ~ k / d) h^2 / 6 ~ 1e-2 N,
  // rounding 1e-16 U / h ~ 1e-6 N; so 0.05 N of a force of order 5e6 N (1e-8 relative)
  const auto energy = [](const Vector3& p) {
    const double s = (p - kHook).norm() - kLength;
    return s > 0.0 ? 0.5 * kStiffness * s * s : 0.0;
  };
  const Vector3 p = kHook + Vector3(2.0, -1.0, -11.9);
  const WireReading wire =
      calcWireReading(kHook, Vector3::Zero(), p, Vector3::Zero(), kLength, 0.0, kStiffness, 0.0);
  const Vector3 force = -wire.tension * wire.e_W;
  const double h = 1e-4;
  for (int i = 0; i < 3; ++i) {
    Vector3 step = Vector3::Zero();
    step[i] = h;
    const double gradient = (energy(p + step) - energy(p - step)) / (2 * h);
    EXPECT_NEAR(force[i], -gradient, 0.05) << "component " << i;
  }
}

TEST(SuspendedLoad, HandOverTakesInTheStaticStretch) {
  SuspendedLoad lift;
  lift.mass = 1.5e5;
  lift.wire_length = makeConstant(kLength);
  lift.wire_stiffness = kStiffness;
  lift.start = 10.0;
  lift.duration = 20.0;
  const double g = 9.81, stretch = lift.mass * g / kStiffness;
  EXPECT_DOUBLE_EQ(lift.calcUnstretchedLength(5.0, g), kLength + stretch);
  EXPECT_DOUBLE_EQ(lift.calcUnstretchedLength(20.0, g), kLength + 0.5 * stretch);
  EXPECT_DOUBLE_EQ(lift.calcUnstretchedLength(40.0, g), kLength);
  EXPECT_NEAR(lift.calcUnstretchedLengthRate(20.0, g), -stretch / 20.0, 1e-12);
  EXPECT_NEAR(lift.calcUnstretchedLengthRate(40.0, g), 0.0, 1e-12);
}

TEST(ShipCrane, BoomTipFollowsSlewAndLuff) {
  // PHYSICS.md section 5: p = pedestal + L (cos luff cos slew, cos luff sin slew, sin luff)
  ShipCrane crane;
  crane.p_B_pedestal = Vector3(0.0, 7.0, 12.0);
  crane.boom_length = 25.0;
  crane.slew = makeRamp(0.0, 10.0, 0.0, kPi / 2);  // 0 -> 90 deg over 10 s
  crane.luff = makeConstant(kPi / 4);
  crane.prepareMotion();  // blend_time 0: the ramp as given
  const double c = 25.0 * std::cos(kPi / 4);
  EXPECT_NEAR((crane.calcTip(0.0) - Vector3(c, 7.0, 12.0 + c)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((crane.calcTip(10.0) - Vector3(0.0, 7.0 + c, 12.0 + c)).norm(), 0.0, 1e-12);
  // at 5 s the slew rate is pi/20 rad/s: tip velocity = rate * c * (-sin, cos, 0)(45 deg)
  const double rate = kPi / 20;
  const Vector3 expected = rate * c * Vector3(-std::sin(kPi / 4), std::cos(kPi / 4), 0.0);
  EXPECT_NEAR((crane.calcTipVelocity(5.0) - expected).norm(), 0.0, 1e-8);
  crane.cog_fraction = 0.4;
  EXPECT_NEAR((crane.calcCentreOfGravity(0.0) - Vector3(0.4 * c, 7.0, 12.0 + 0.4 * c)).norm(), 0.0,
              1e-12);
}

}  // namespace
}  // namespace shipmotion
