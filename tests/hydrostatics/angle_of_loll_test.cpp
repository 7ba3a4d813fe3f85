// ctest-labels: analytic
// The angle of loll of an unstable box barge against the wall-sided closed form
// (PHYSICS.md section 4): GZ = sin(phi) (GM + BM tan^2(phi) / 2) = 0 at
// tan^2(phi) = -2 GM / BM.
#include "src/hydrostatics/angle_of_loll.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/hydrostatics/hydrostatic_table.h"

namespace shipmotion {
namespace {

constexpr double kL = 100.0, kB = 20.0, kD = 10.0, kT = 5.0;

// the closed form for the box at draft T with G at KG on the centreline
double wallSidedLoll(double KG) {
  const double BM = kB * kB / (12.0 * kT);
  const double GM = kT / 2.0 + BM - KG;
  return std::atan(std::sqrt(-2.0 * GM / BM));
}

struct Water {
  double rho, g;
};

TEST(AngleOfLoll, BoxBargeMatchesTheWallSidedClosedForm) {
  const HullMesh mesh = makeBoxHull(kL, kB, kD);
  // the angle depends on the geometry only: the same at another water density and gravity
  for (const Water water : {Water{1025.0, 9.81}, Water{1000.0, 1.62}}) {
    const double mass = water.rho * kL * kB * kT;
    // GM = -0.133 m and -0.333 m: tan(phi) = 0.2 and 0.316, within the wall-sided range
    // tan(phi) <= min(2 (D - T) / B, 2 T / B) = 0.5
    for (double KG : {9.3, 9.5}) {
      const double expected = wallSidedLoll(KG);
      ASSERT_LT(std::tan(expected), 0.5);
      const AngleOfLoll loll =
          computeAngleOfLoll(mesh, mass, Vector3(0, 0, KG), 0.0, water.rho, water.g);
      ASSERT_TRUE(loll.found_starboard);
      ASSERT_TRUE(loll.found_port);
      // the box mesh is exact and the bisection stops at 1e-8 rad; the heave balance of
      // each GZ point converges to far less than that
      EXPECT_NEAR(loll.starboard, expected, 1e-7) << KG;
      EXPECT_NEAR(loll.port, -expected, 1e-7) << KG;
      // and GZ there is zero, after being negative (heeling) just short of it
      const auto gz = [&](double heel) {
        return computeGzCurve(mesh, mass, Vector3(0, 0, KG), {heel}, water.rho, water.g).front().GZ;
      };
      EXPECT_NEAR(gz(loll.starboard), 0.0, 1e-7);
      EXPECT_LT(gz(0.5 * loll.starboard), 0.0);
      EXPECT_GT(gz(1.5 * loll.starboard), 0.0);
    }
  }
}

TEST(AngleOfLoll, NoneWhenGzNeverReturnsToZero) {
  // G far above the deck: GZ = sin(phi) (GM + BM tan^2 / 2) stays negative while wall-sided,
  // and beyond it the deck edge immerses and GZ falls further
  const HullMesh mesh = makeBoxHull(kL, kB, kD);
  const double mass = 1025.0 * kL * kB * kT;
  const AngleOfLoll loll = computeAngleOfLoll(mesh, mass, Vector3(0, 0, 40.0), 0.0);
  EXPECT_FALSE(loll.found_starboard);
  EXPECT_FALSE(loll.found_port);
}

}  // namespace
}  // namespace shipmotion
