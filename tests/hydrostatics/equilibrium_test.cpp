// ctest-labels: analytic
#include "src/hydrostatics/equilibrium.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace shipmotion {
namespace {

// box barge of PHYSICS.md section 4
constexpr double kL = 100.0, kB = 20.0, kD = 10.0, kRho = 1025.0, kG = 9.81;

// root of BM/2 t^3 + GM t - d = 0 (PHYSICS.md section 4, wall-sided list), by bisection:
// the left side increases with t when GM > 0
double wallSidedTan(double BM, double GM, double d) {
  double lo = d < 0 ? -10.0 : 0.0, hi = d < 0 ? 0.0 : 10.0;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.5 * (lo + hi);
    (0.5 * BM * t * t * t + GM * t - d > 0 ? hi : lo) = t;
  }
  return 0.5 * (lo + hi);
}

TEST(Equilibrium, BoxDraftForAGivenMass) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  for (double T : {0.5, 5.0, 9.5}) {
    const double mass = kRho * kL * kB * T;
    const FloatingEquilibrium eq = findEquilibrium(box, mass, Vector3(0, 0, 3.0), kRho, kG);
    // T = m / (rho L B): Bo on the keel sits at z_W = -T
    EXPECT_NEAR(-eq.heave, T, 1e-9 * T) << T;
    EXPECT_NEAR(eq.roll, 0.0, 1e-9);
    EXPECT_NEAR(eq.pitch, 0.0, 1e-9);
    EXPECT_NEAR(eq.submerged.volume * kRho, mass, 1e-9 * mass);
  }
}

TEST(Equilibrium, OffCentreGravityGivesTheWallSidedHeel) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  const double T = 5.0, KG = 6.0;
  const double BM = kB * kB / (12 * T), GM = T / 2 + BM - KG;
  const double mass = kRho * kL * kB * T;
  for (double d : {0.01, 0.2, 1.0}) {
    // G to starboard (y_B < 0) lists the hull to starboard: positive roll
    const FloatingEquilibrium eq = findEquilibrium(box, mass, Vector3(0, -d, KG), kRho, kG);
    const double t = wallSidedTan(BM, GM, d);
    ASSERT_LE(std::abs(t), 2 * T / kB);  // the waterline stays on the sides and off the deck
    EXPECT_NEAR(std::tan(eq.roll), t, 1e-9 * std::max(t, 1e-3)) << d;
    // wall-sided: the waterline pivots about the centreline point at height T above Bo
    EXPECT_NEAR(-eq.heave, T * std::cos(eq.roll), 1e-9 * T);
    EXPECT_NEAR(eq.pitch, 0.0, 1e-9);
    // small-angle formula tan(phi) = w y / (Delta GM), here w y / Delta = d
    if (d <= 0.01) {
      EXPECT_NEAR(std::tan(eq.roll), d / GM, 1e-4 * d / GM);
    }
  }
}

TEST(Equilibrium, LongitudinalOffsetGivesTheWallSidedTrim) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  const double T = 5.0, KG = 6.0;
  const double BM_L = kL * kL / (12 * T), GM_L = T / 2 + BM_L - KG;
  const double mass = kRho * kL * kB * T;
  for (double e : {0.5, 5.0}) {
    // G forward trims the bow down: positive pitch
    const FloatingEquilibrium eq = findEquilibrium(box, mass, Vector3(e, 0, KG), kRho, kG);
    const double t = wallSidedTan(BM_L, GM_L, e);
    ASSERT_LE(std::abs(t), 2 * T / kL);
    EXPECT_NEAR(std::tan(eq.pitch), t, 1e-9 * t) << e;
    EXPECT_NEAR(eq.roll, 0.0, 1e-9);
    EXPECT_NEAR(eq.submerged.volume * kRho, mass, 1e-9 * mass);
  }
}

TEST(Equilibrium, CombinedOffsetsBalanceTheLevers) {
  const HullMesh wigley = makeWigleyHull(100, 10, 6.25, 10, 40, 10);
  const double mass = 0.8 * kRho * 4 * 100 * 10 * 6.25 / 9;
  const Vector3 p_BG(2.0, 0.1, 3.0);
  const FloatingEquilibrium eq = findEquilibrium(wigley, mass, p_BG, kRho, kG);
  EXPECT_NEAR(eq.submerged.volume * kRho, mass, 1e-9 * mass);
  // B on the vertical through G
  EXPECT_NEAR(eq.submerged.p_WC.x(), eq.p_WG.x(), 1e-9 * 100);
  EXPECT_NEAR(eq.submerged.p_WC.y(), eq.p_WG.y(), 1e-9 * 100);
  EXPECT_GT(eq.pitch, 0.0);
  EXPECT_LT(eq.roll, 0.0);  // G to port, port side down
}

TEST(Equilibrium, InvalidInputsNameTheValueAndRange) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  const auto message = [&](double mass) {
    try {
      findEquilibrium(box, mass, Vector3(0, 0, 5), kRho, kG);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message(-1.0).find("mass -1 kg is invalid; it must be finite and > 0"),
            std::string::npos);
  EXPECT_NE(message(std::nan("")).find("mass nan kg"), std::string::npos);
  // full immersion: rho L B D = 20,500,000 kg
  const std::string heavy = message(2.1e7);
  EXPECT_NE(heavy.find("no floating equilibrium: mass 2.1e+07 kg exceeds the displacement at "
                       "full immersion 2.05e+07 kg"),
            std::string::npos)
      << heavy;
  EXPECT_THROW(findEquilibrium(box, 1e6, Vector3(0, 0, 5), -1.0, kG), std::invalid_argument);
  EXPECT_THROW(findEquilibrium(box, 1e6, Vector3(0, 0, 5), kRho, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
