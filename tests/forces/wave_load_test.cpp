// ctest-labels: unit
// Froude-Krylov load on the fixed box barge against closed forms of the same pressure
// integral (PHYSICS.md section 4), calm-water consistency with the hydrostatics, linearity.
#include "forces/wave_load.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "forces/hydrostatic_force.h"
#include "tests/support/box_barge.h"
#include "tests/support/environment.h"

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
  const double moment =
      2 * rg * a * across * std::sin(omega * t) * (e * (s / (k * k) - along / 2 * c / k) + J * s);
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
                                        double depth = kDeepWater, double g = 9.81) {
  RegularWave wave;
  wave.amplitude = a;
  wave.length = length;
  wave.heading = heading;
  return std::make_shared<WaveField>(makeRegularWaveField(wave, depth, g));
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

// how ctest lists the parameter
void PrintTo(const SeaCase& c, std::ostream* out) {
  *out << (c.head ? "head" : "beam") << " seas, wave length " << c.length << " m";
}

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
                                           SeaCase{false, 60.0}, SeaCase{false, 150.0}),
                         [](const ::testing::TestParamInfo<SeaCase>& instance) {
                           // e.g. HeadSeas60m, BeamSeas25m
                           return std::string(instance.param.head ? "HeadSeas" : "BeamSeas") +
                                  std::to_string(static_cast<int>(instance.param.length)) + "m";
                         });

// the closed form at another gravity and water density: the wave's frequency (omega^2 = g k)
// and the pressure (rho g a e^kz) both follow them
using testing::Environment;

class FroudeKrylovEnvironmentTest : public ::testing::TestWithParam<Environment> {};

TEST_P(FroudeKrylovEnvironmentTest, HeadSeasMatchTheClosedFormOverAPeriod) {
  testing::BoxBarge box;
  box.rho = GetParam().rho;
  box.g = GetParam().g;
  const double a = 0.01, length = 150.0, k = 2 * kPi / length;
  const auto mesh = std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D));
  const FroudeKrylovLoad load(mesh, regularField(a, length, kPi, kDeepWater, box.g), box.rho);
  const double period = 2 * kPi / std::sqrt(box.g * k);
  const Vector6 at_0 = closedForm(box, a, k, true, 0.0);
  const Vector6 at_quarter = closedForm(box, a, k, true, period / 4);
  for (int i = 0; i < 16; ++i) {
    const double t = i * period / 16;
    const Vector6 expected = closedForm(box, a, k, true, t);
    const Vector6 tau = load.calcLoad(fixedBox(box, t));
    for (int dof : {kSurge, kHeave, kPitch}) {
      // as in MatchesTheClosedFormOverAPeriod: the mesh's panel integration within 1 %
      const double amplitude = std::hypot(at_0[dof], at_quarter[dof]);
      EXPECT_NEAR(tau[dof], expected[dof], 0.01 * amplitude) << "dof " << dof << " t " << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(OtherGravityAndDensity, FroudeKrylovEnvironmentTest,
                         testing::otherEnvironments(), testing::environmentName);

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

// Gauss-Legendre nodes and weights on [0, 1] (Newton on P_n from Chebyshev guesses)
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1);
      const double dt = p1 / dp;
      t -= dt;
      if (std::abs(dt) < 1e-16) break;
    }
    x[i] = 0.5 * (1 - t);
    w[i] = 1.0 / ((1 - t * t) * dp * dp);
  }
}

// brute force: the triangle cut into 4^levels congruent pieces, each by a collapsed
// (Duffy) n x n Gauss-Legendre product rule of the point pressure head.
DynamicHeadIntegral bruteForceHead(const WaveSnapshot& sea, const Vector3 q[3]) {
  std::vector<double> x, w;
  gaussLegendre(24, x, w);
  DynamicHeadIntegral sum;
  std::function<void(const Vector3&, const Vector3&, const Vector3&, int)> add =
      [&](const Vector3& a, const Vector3& b, const Vector3& c, int level) {
        if (level > 0) {
          const Vector3 ab = (a + b) / 2, bc = (b + c) / 2, ca = (c + a) / 2;
          add(a, ab, ca, level - 1);
          add(ab, b, bc, level - 1);
          add(ca, bc, c, level - 1);
          add(ab, bc, ca, level - 1);
          return;
        }
        const double two_A = (b - a).cross(c - a).norm();
        for (size_t i = 0; i < x.size(); ++i) {
          for (size_t j = 0; j < x.size(); ++j) {
            const double u = x[i], v = x[j];
            const Vector3 p = a + u * ((1 - v) * (b - a) + v * (c - a));
            const double h = w[i] * w[j] * two_A * u * sea.calcPressureHead(p);
            sum.head += h;
            sum.head_moment += h * p;
          }
        }
      };
  add(q[0], q[1], q[2], 2);
  return sum;
}

struct ExactCase {
  const char* name;
  double length;   // wavelength (m)
  double heading;  // rad
  double depth;    // m
  Vector3 q[3];    // triangle in W, below z = 0
};

TEST(FroudeKrylov, ExactPanelIntegralEqualsBruteForceQuadrature) {
  const Vector3 a(-3.0, 2.0, -1.5), b(9.0, -4.0, -6.0), c(4.0, 8.0, -3.0);  // tilted
  const double e = 1e-7;  // near-coincident vertex exponents
  const ExactCase cases[] = {
      {"short wave, tilted", 12.0, 0.7, kDeepWater, {a, b, c}},
      {"wave of the panel size", 60.0, 2.2, kDeepWater, {a, b, c}},
      {"long wave (series)", 3000.0, 1.1, kDeepWater, {a, b, c}},
      {"finite depth", 40.0, -0.4, 25.0, {a, b, c}},
      // beam seas: the edge ab along x at one depth has f_a = f_b exactly
      {"edge along the crest",
       15.0,
       kPi / 2,
       kDeepWater,
       {Vector3(0, 1, -2), Vector3(20, 1, -2), Vector3(5, 9, -7)}},
      // two vertices e apart, the third far (mixed), and all three within e (series)
      {"nearly coincident pair",
       10.0,
       0.3,
       kDeepWater,
       {Vector3(0, 0, -2), Vector3(e, e, -2 - e), Vector3(6, 9, -7)}},
      {"tiny triangle",
       10.0,
       0.3,
       kDeepWater,
       {Vector3(1, 2, -2), Vector3(1 + e, 2, -2), Vector3(1, 2 + e, -2 - e)}},
  };
  for (const ExactCase& ec : cases) {
    RegularWave wave;
    wave.amplitude = 1.3;
    wave.length = ec.length;
    wave.heading = ec.heading;
    wave.phase = 0.4;
    const WaveField field = makeRegularWaveField(wave, ec.depth, 9.81);
    const WaveSnapshot sea(field, 3.7);
    const DynamicHeadIntegral exact = integrateDynamicHead(sea, ec.q);
    const DynamicHeadIntegral brute = bruteForceHead(sea, ec.q);
    // relative to the size of the integrand's integral: amplitude times area (and lever)
    const double area = 0.5 * (ec.q[1] - ec.q[0]).cross(ec.q[2] - ec.q[0]).norm();
    const double scale = wave.amplitude * area;
    const double lever = std::max({ec.q[0].norm(), ec.q[1].norm(), ec.q[2].norm()});
    EXPECT_NEAR(exact.head, brute.head, 1e-10 * scale) << ec.name;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(exact.head_moment[i], brute.head_moment[i], 1e-10 * scale * lever)
          << ec.name << " moment " << i;
    }
  }
}

TEST(FroudeKrylov, IrregularSeaLoadIsCloseToAFineQuadratureOfTheSamePressure) {
  // the box in a 100-component sea, z < 0 part only (a draft-deep sea with tiny
  // amplitudes, so the waterline band is negligible): the exact integral against the
  // brute-force one on each wetted face, summed
  const testing::BoxBarge box;
  IrregularSea sea_input;
  sea_input.Hs = 1e-4;
  sea_input.Tp = 8.0;
  sea_input.heading = 2.5;
  const auto field = std::make_shared<WaveField>(makeIrregularWaveField(sea_input));
  const auto mesh = std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D));
  const FroudeKrylovLoad load(mesh, field, box.rho);
  const HullMotion motion = fixedBox(box, 12.0);
  const WaveSnapshot sea(*field, motion.time);
  Vector3 F = Vector3::Zero();
  for (const auto& t : mesh->triangles) {
    Vector3 q[3];
    for (int i = 0; i < 3; ++i) q[i] = mesh->vertices[t[i]] + motion.p_WBo;
    // the part below z = 0 (box faces are either below or cut at z = 0 at their middle)
    if (std::max({q[0].z(), q[1].z(), q[2].z()}) > 0.0) continue;
    const Vector3 N = (q[1] - q[0]).cross(q[2] - q[0]).normalized();
    F -= box.rho * box.g * bruteForceHead(sea, q).head * N;
  }
  const Vector6 tau = load.calcLoad(motion);
  // only the bottom is entirely below z = 0: compare the heave force, dominated by it
  // (the sides add no heave)
  EXPECT_NEAR(tau[kHeave], F.z(), 1e-8 * box.C33() * field->calcAmplitudeBound());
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
