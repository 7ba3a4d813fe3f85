// ctest-labels: analytic
// The box barge's hydrostatic table and free-floating equilibrium at a gravity and a water
// density other than 9.81 and 1025 (PHYSICS.md section 4 with rho and g as given): no
// closed-form test elsewhere uses another g, so a g fixed inside the code went unseen.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "src/hydrostatics/equilibrium.h"
#include "src/hydrostatics/hydrostatic_table.h"
#include "tests/support/environment.h"

namespace shipmotion {
namespace {

constexpr double kL = 100.0, kB = 20.0, kD = 10.0, kKG = 6.0;

using testing::Environment;

class HydrostaticsEnvironmentTest : public ::testing::TestWithParam<Environment> {};

TEST_P(HydrostaticsEnvironmentTest, BoxTableMatchesTheClosedForms) {
  const double rho = GetParam().rho, g = GetParam().g;
  const double T = 4.0, mass = rho * kL * kB * T;  // draft T = m / (rho L B)
  const HydrostaticTable t =
      computeHydrostaticTable(makeBoxHull(kL, kB, kD), mass, Vector3(0, 0, kKG), rho, g);
  const double V = kL * kB * T;
  const double GM_T = T / 2 + kB * kB / (12 * T) - kKG, GM_L = T / 2 + kL * kL / (12 * T) - kKG;
  // the mesh is exact for the box: only the solver's tolerance (1e-12) and round-off remain
  const double rel = 1e-9;
  EXPECT_NEAR(t.volume, V, rel * V);
  EXPECT_NEAR(t.displacement, mass, rel * mass);
  EXPECT_NEAR(t.draft_mid, T, rel * T);
  EXPECT_NEAR(t.GM_T, GM_T, rel * GM_T);
  EXPECT_NEAR(t.GM_L, GM_L, rel * GM_L);
  EXPECT_NEAR(t.C33, rho * g * kL * kB, rel * rho * g * kL * kB);
  EXPECT_NEAR(t.C44, rho * g * V * GM_T, rel * rho * g * V * GM_T);
  EXPECT_NEAR(t.C55, rho * g * V * GM_L, rel * rho * g * V * GM_L);
  EXPECT_NEAR(t.TPC, rho * kL * kB / 1e5, rel * rho * kL * kB / 1e5);
  EXPECT_NEAR(t.MCT1cm, mass / 1000 * GM_L / (100 * kL), rel * mass / 1000 * GM_L / (100 * kL));
}

TEST_P(HydrostaticsEnvironmentTest, OffCentreGravityGivesTheWallSidedHeel) {
  const double rho = GetParam().rho, g = GetParam().g;
  const double T = 5.0, mass = rho * kL * kB * T, d = 0.2;
  const double BM = kB * kB / (12 * T), GM = T / 2 + BM - kKG;
  const FloatingEquilibrium eq =
      findEquilibrium(makeBoxHull(kL, kB, kD), mass, Vector3(0, -d, kKG), rho, g);
  // BM/2 t^3 + GM t = d, by Newton from the small-angle root
  double t = d / GM;
  for (int i = 0; i < 30; ++i) t -= (BM / 2 * t * t * t + GM * t - d) / (1.5 * BM * t * t + GM);
  EXPECT_NEAR(std::tan(eq.roll), t, 1e-9 * t);
  EXPECT_NEAR(-eq.heave, T * std::cos(eq.roll), 1e-9 * T);
  EXPECT_NEAR(eq.submerged.volume * rho, mass, 1e-9 * mass);
}

INSTANTIATE_TEST_SUITE_P(OtherGravityAndDensity, HydrostaticsEnvironmentTest,
                         testing::otherEnvironments(), testing::environmentName);

}  // namespace
}  // namespace shipmotion
