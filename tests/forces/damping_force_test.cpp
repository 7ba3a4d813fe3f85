// ctest-labels: unit
#include "forces/damping_force.h"

#include <gtest/gtest.h>

#include <random>

namespace shipmotion {
namespace {

TEST(DampingForce, LinearAndQuadraticClosedForm) {
  DampingCoefficients c;
  c.linear << 1, 2, 3, 4, 5, 6;
  c.quadratic << 10, 20, 30, 40, 50, 60;
  const DampingLoad load(c);
  HullMotion motion;
  motion.nu << 0.5, -0.2, 0.1, -0.3, 0.05, 0.02;
  const Vector6 tau = load.calcLoad(motion);
  for (int i = 0; i < 6; ++i) {
    const double x = motion.nu[i];
    EXPECT_NEAR(tau[i], -c.linear[i] * x - c.quadratic[i] * x * std::abs(x), 1e-15);
  }
}

TEST(DampingForce, ReferencePointMovesTheLoad) {
  // pure roll rate p about R = (0, 0, 6): velocity of R is w x r = 0, the roll moment about
  // R is -b44 p, and a sway velocity at R gives a sway force whose moment about Bo is r x F.
  DampingCoefficients c;
  c.linear << 0, 7, 0, 11, 0, 0;
  c.p_BR = Vector3(0, 0, 6);
  const DampingLoad load(c);
  HullMotion motion;
  motion.nu << 0, 0, 0, 0.1, 0, 0;  // at Bo: v_R = v_Bo + w x r = (0, -0.6, 0)
  const Vector6 tau = load.calcLoad(motion);
  const double v_R = -0.1 * 6;
  EXPECT_NEAR(tau[kSway], -7 * v_R, 1e-14);
  EXPECT_NEAR(tau[kRoll], -11 * 0.1 + (-6.0) * (-7 * v_R), 1e-13);
}

TEST(DampingForce, PowerIsNeverPositive) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3, 3), b(0, 10);
  for (int trial = 0; trial < 100; ++trial) {
    DampingCoefficients c;
    for (int i = 0; i < 6; ++i) {
      c.linear[i] = b(rng);
      c.quadratic[i] = b(rng);
    }
    c.p_BR = Vector3(u(rng), u(rng), u(rng));
    HullMotion motion;
    for (int i = 0; i < 6; ++i) motion.nu[i] = u(rng);
    EXPECT_LE(DampingLoad(c).calcLoad(motion).dot(motion.nu), 1e-12);
  }
}

TEST(DampingForce, RejectsNegativeCoefficients) {
  DampingCoefficients c;
  c.linear[kRoll] = -1.0;
  try {
    DampingLoad load(c);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("roll"), std::string::npos);
  }
}

}  // namespace
}  // namespace shipmotion
