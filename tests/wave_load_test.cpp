// ctest-labels: unit
// Froude-Krylov load on the fixed box barge against closed forms of the same pressure
// integral (PHYSICS.md section 4), calm-water consistency with the hydrostatics, linearity.
#include "forces/wave_load.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "forces/hydrostatic_force.h"
#include "tests/box_barge.h"

namespace shipmotion {
namespace {

// the closed forms of -int p_d n dS over the box's mean wetted surface (bottom z = -T, sides,
// ends; Bo on the bottom), p_d = rho g a e^(k z) cos(theta), deep water, at time t.
// head seas (beta = pi, theta = -(k x + w t)), moment about Bo:
//   F1 = 2 rho g a B (1 - e^-kT)/k sin(kL/2) sin(wt)          (ends: stern minus bow)
//   F3 = rho g a B e^-kT (2/k) sin(kL/2) cos(wt)                (bottom)
//   M5 = 2 rho g a B sin(wt) [e^-kT (sin(kL/2)/k^2 - L/2 cos(kL/2)/k) + J sin(kL/2)],
//   J = int_-T^0 (z + T) e^kz dz = T/k - (1 - e^-kT)/k^2.
// beam seas (beta = pi/2, theta = k y - w t), the same with L <-> B and
//   F2 = -2 rho g a L (1 - e^-kT)/k sin(kB/2) sin(wt)
//   M4 = 2 rho g a L sin(wt) [e^-kT (sin(kB/2)/k^2 - B/2 cos(kB/2)/k) + J sin(kB/2)].
Vector6 closedForm(const testing::BoxBarge& box, double a, double k, bool head, double t) {
  const double omega = std::sqrt(box.g * k), rg = box.rho * box.g;
  const double along = head ? box.L : box.B, across = head ? box.B : box.L;
  const double s = std::sin(k * along / 2), c = std::cos(k * along / 2), e = std::exp(-k * box.T);
  const double J = box.T / k - (1 - e) / (k * k);
  const double side = 2 * rg * a * across * (1 - e) / k * s * std::sin(omega * t);
  const double heave = rg * a * across * e * (2 / k) * s * std::cos(omega * t);
  const double moment = 2 * rg * a * across * std::sin(omega * t) *
                        (e * (s / (k * k) - along / 2 * c / k) + J * s);
  Vector6 tau = Vector6::Zero();
  tau[kHeave] = heave;
  if (head) {
    tau[kSurge] = side;
    tau[kPitch] = moment;
  } else {
    tau[kSway] = -side;
    tau[kRoll] = moment;
  }
  return tau;
}

std::shared_ptr<WaveField> regularField(double a, double length, double heading,
                                        double depth = kDeepWater) {
  RegularWave wave;
  wave.amplitude = a;
  wave.length = length;
  wave.heading = heading;
  return std::make_shared<WaveField>(makeRegularWaveField(wave, depth, 9.81));
}

HullMotion fixedBox(const testing::BoxBarge& box, double t) {
  HullMotion motion;
  motion.p_WBo = box.equilibrium().p_WBo;
  motion.time = t;
  return motion;
}

struct SeaCase {
  bool head;
  double length;  // m
};

class FroudeKrylovBoxTest : public ::testing::TestWithParam<SeaCase> {};

TEST_P(FroudeKrylovBoxTest, MatchesTheClosedFormOverAPeriod) {
  const testing::BoxBarge box;
  const double a = 0.01, length = GetParam().length, k = 2 * kPi / length;
  const bool head = GetParam().head;
  const auto mesh = std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D));
  const FroudeKrylovLoad load(mesh, regularField(a, length, head ? kPi : kPi / 2), box.rho);
  // amplitudes of the closed form (at w t = 0 and pi/2)
  const double period = 2 * kPi / std::sqrt(box.g * k);
  const Vector6 at_0 = closedForm(box, a, k, head, 0.0);
  const Vector6 at_quarter = closedForm(box, a, k, head, period / 4);
  const int dofs[3] = {head ? kSurge : kSway, kHeave, head ? kPitch : kRoll};
  for (int i = 0; i < 16; ++i) {
    const double t = i * period / 16;
    const Vector6 expected = closedForm(box, a, k, head, t);
    const Vector6 tau = load.calcLoad(fixedBox(box, t));
    for (int dof : dofs) {
      const double amplitude = std::hypot(at_0[dof], at_quarter[dof]);
      EXPECT_NEAR(tau[dof], expected[dof], 0.01 * amplitude) << "dof " << dof << " t " << t;
    }
    // the other components vanish by symmetry
    for (int dof : {head ? kSway : kSurge, head ? kRoll : kPitch, kYaw}) {
      EXPECT_NEAR(tau[dof], 0.0, 1e-6 * box.C33() * a * box.L) << "dof " << dof;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(HeadAndBeam, FroudeKrylovBoxTest,
                         ::testing::Values(SeaCase{true, 60.0}, SeaCase{true, 150.0},
                                           SeaCase{true, 300.0}, SeaCase{false, 25.0},
                                           SeaCase{false, 60.0}, SeaCase{false, 150.0}));

TEST(FroudeKrylov, LongWaveHeaveForceTendsToC33TimesAmplitude) {
  const testing::BoxBarge box;
  const double a = 0.01;
  const FroudeKrylovLoad load(std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D)),
                              regularField(a, 20000.0, kPi), box.rho);
  EXPECT_NEAR(load.calcLoad(fixedBox(box, 0.0))[kHeave], box.C33() * a, 0.01 * box.C33() * a);
}

TEST(FroudeKrylov, HeaveForceVanishesWhereSinKLOver2IsZero) {
  const testing::BoxBarge box;
  const double a = 0.01;
  for (double length : {box.L, box.L / 2}) {
    const FroudeKrylovLoad load(std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D)),
                                regularField(a, length, kPi), box.rho);
    for (double t : {0.0, 1.3, 2.9}) {
      EXPECT_NEAR(load.calcLoad(fixedBox(box, t))[kHeave], 0.0, 1e-4 * box.C33() * a)
          << "length " << length;
    }
  }
}

TEST(FroudeKrylov, FiniteDepthHeaveForceUsesTheCoshDecay) {
  const testing::BoxBarge box;
  const double a = 0.01, h = 20.0, length = 150.0, k = 2 * kPi / length;
  const FroudeKrylovLoad load(std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D)),
                              regularField(a, length, kPi, h), box.rho);
  const double expected = box.rho * box.g * a * box.B * (2 / k) * std::sin(k * box.L / 2) *
                          std::cosh(k * (h - box.T)) / std::cosh(k * h);
  EXPECT_NEAR(load.calcLoad(fixedBox(box, 0.0))[kHeave], expected, 0.01 * std::abs(expected));
}

TEST(FroudeKrylov, ForceIsLinearInAmplitudeForSmallAmplitude) {
  const testing::BoxBarge box;
  const auto mesh = std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D));
  const FroudeKrylovLoad small(mesh, regularField(0.01, 80.0, 3 * kPi / 4), box.rho);
  const FroudeKrylovLoad twice(mesh, regularField(0.02, 80.0, 3 * kPi / 4), box.rho);
  for (double t : {0.4, 2.0, 5.1}) {
    const Vector6 tau1 = small.calcLoad(fixedBox(box, t));
    const Vector6 tau2 = twice.calcLoad(fixedBox(box, t));
    for (int dof = 0; dof < 6; ++dof) {
      EXPECT_NEAR(tau2[dof], 2 * tau1[dof], 2e-3 * tau1.head<3>().norm() * (dof < 3 ? 1 : box.L))
          << "dof " << dof;
    }
  }
}

TEST(FroudeKrylov, CalmWaterGivesExactlyZeroSoHydrostaticsIsUnchanged) {
  const testing::BoxBarge box;
  const auto mesh = std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D, 3));
  RegularWave wave;
  wave.amplitude = 0.0;
  wave.period = 7.0;
  const FroudeKrylovLoad calm(mesh, std::make_shared<WaveField>(makeRegularWaveField(wave)),
                              box.rho, {5.0, 8.0});
  wave.amplitude = 2.0;
  // before the ramp starts the sea is calm too
  const FroudeKrylovLoad ramped(
      mesh, std::make_shared<WaveField>(makeRegularWaveField(wave, kDeepWater, 9.81, 30.0)),
      box.rho);
  const HydrostaticLoad hydrostatics(mesh, box.rho, box.g);
  HullMotion motion;
  motion.R_WB = toEigen(rotationFromRollPitchYaw(0.2, -0.05, 0.7));
  motion.p_WBo = Vector3(3.0, -2.0, -5.5);
  motion.time = 11.0;
  EXPECT_EQ(calm.calcLoad(motion), Vector6::Zero());
  EXPECT_EQ(hydrostatics.calcLoad(motion) + calm.calcLoad(motion), hydrostatics.calcLoad(motion));
  motion.time = 0.0;
  EXPECT_EQ(ramped.calcLoad(motion), Vector6::Zero());
  motion.time = 15.0;
  EXPECT_NE(ramped.calcLoad(motion), Vector6::Zero());
}

TEST(FroudeKrylov, TotalPressureOnAHullInALongWaveIsTheBuoyancyBelowTheLocalSurface) {
  // a wave much longer than the box, at its crest: hydrostatics + FK ~ rho g V' with V' the
  // volume below the raised surface (the dynamic pressure barely decays over the draft)
  const testing::BoxBarge box;
  const double a = 0.5;
  const auto mesh = std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D));
  const FroudeKrylovLoad load(mesh, regularField(a, 50000.0, kPi), box.rho, {10.0, 8.0});
  const HydrostaticLoad hydrostatics(mesh, box.rho, box.g);
  const HullMotion motion = fixedBox(box, 0.0);
  const double total = (hydrostatics.calcLoad(motion) + load.calcLoad(motion))[kHeave];
  const double expected = box.rho * box.g * box.L * box.B * (box.T + a);
  EXPECT_NEAR(total, expected, 1e-3 * expected);
}

TEST(FroudeKrylov, ElevationAtAHullPointIsTheFieldAtItsPosition) {
  const auto field = regularField(1.0, 100.0, kPi / 3);
  HullMotion motion;
  motion.R_WB = toEigen(rotationFromRollPitchYaw(0, 0, kPi / 2));
  motion.p_WBo = Vector3(10.0, 0.0, -5.0);
  motion.time = 4.0;
  // the bow point (50, 0, 0) in B is at (10, 50) in W after a 90 deg yaw
  EXPECT_NEAR(calcElevationAtHullPoint(*field, motion, Vector3(50, 0, 0)),
              field->calcElevation(10.0, 50.0, 4.0), 1e-12);
}

TEST(FroudeKrylov, RejectsBadInput) {
  const auto mesh = std::make_shared<HullMesh>(makeBoxHull(10, 2, 1));
  const auto field = regularField(1.0, 50.0, 0.0);
  EXPECT_THROW(FroudeKrylovLoad(nullptr, field, 1025.0), std::invalid_argument);
  EXPECT_THROW(FroudeKrylovLoad(mesh, nullptr, 1025.0), std::invalid_argument);
  EXPECT_THROW(FroudeKrylovLoad(mesh, field, -1.0), std::invalid_argument);
  EXPECT_THROW(FroudeKrylovLoad(mesh, field, 1025.0, {-1.0, 8.0}), std::invalid_argument);
  EXPECT_THROW(FroudeKrylovLoad(mesh, field, 1025.0, {0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
