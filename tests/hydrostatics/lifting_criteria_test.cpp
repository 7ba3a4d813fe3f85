// ctest-labels: analytic
// The lifting criteria (src/hydrostatics/lifting_criteria.h) on a deep box barge against the
// wall-sided closed forms of PHYSICS.md section 4. The box is L = 100, B = 20, D = 20 at a
// draft near 9.5 m, so the waterline cuts both sides up to atan(min(2 (D - T), 2 T) / B) =
// 43 deg: every angle the criteria use (to 40 deg) is wall-sided, where the closed forms are
// exact, and the hull's polyhedral hydrostatics are exact too. What is left is the solver's
// tolerance (1e-12 in displacement and lever), the bisections (1e-14 rad) and the
// quadrature (1e-10 m rad): 1e-7 relative is ample and still far below any modelling error.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "src/hydrostatics/lifting_criteria.h"

namespace shipmotion {
namespace {

constexpr double kRho = 1025.0, kG = 9.81;
constexpr double kL = 100.0, kB = 20.0, kD = 20.0;

// the box with its lightship (T0 = 9 m, KG 5 m) and 800 t of counter-ballast to starboard
// (y = -8, z = 1); 400 t hang at the tip (0, 22, 30) to port
LiftingCase boxLift() {
  MassProperties lightship;
  lightship.mass = kRho * kL * kB * 9.0;
  lightship.p_BG = Vector3(0.0, 0.0, 5.0);
  MassProperties ballast;
  ballast.mass = 8.0e5;
  ballast.p_BG = Vector3(0.0, -8.0, 1.0);
  LiftingCase lift;
  lift.name = "module";
  lift.vessel = combine(lightship, ballast);
  lift.load_mass = 4.0e5;
  lift.p_B_tip = Vector3(0.0, 22.0, 30.0);
  return lift;
}

// wall-sided GZ of the box with G at (0, y_G, KG) and mass M:
//   GZ(phi) = sin phi (GM + BM tan^2 phi / 2) + y_G cos phi
// and its integral F(phi) = -GM cos phi + (BM / 2)(1 / cos phi + cos phi) + y_G sin phi
struct WallSided {
  double GM, BM, y_G, T;
  explicit WallSided(const MassProperties& m) {
    T = m.mass / (kRho * kL * kB);
    BM = kB * kB / (12.0 * T);
    GM = T / 2 + BM - m.p_BG.z();
    y_G = m.p_BG.y();
  }
  double gz(double phi) const {
    const double t = std::tan(phi);
    return std::sin(phi) * (GM + BM * t * t / 2) + y_G * std::cos(phi);
  }
  double area(double a, double b) const { return F(b) - F(a); }  // int_a^b GZ
  double F(double phi) const {
    const double c = std::cos(phi);
    return -GM * c + BM / 2 * (1 / c + c) + y_G * std::sin(phi);
  }
  // the heel of GZ = 0: BM / 2 t^3 + GM t + y_G = 0, t = tan phi (one real root, GM > 0)
  double equilibrium() const {
    double t = -y_G / GM;
    for (int i = 0; i < 50; ++i) t -= (BM / 2 * t * t * t + GM * t + y_G) / (1.5 * BM * t * t + GM);
    return std::atan(t);
  }
};

double bisect(const std::function<double(double)>& f, double a, double b) {
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (a + b);
    ((f(m) > 0) == (f(a) > 0) ? a : b) = m;
  }
  return 0.5 * (a + b);
}

MassProperties withLoad(const LiftingCase& lift) {
  MassProperties load;
  load.mass = lift.load_mass;
  load.p_BG = lift.p_B_tip;
  return combine(lift.vessel, load);
}

TEST(LiftingCriteria, HeelFreeboardAndResidualAreaOfTheLiftAreTheWallSidedOnes) {
  const LiftingCase lift = boxLift();
  const LiftingCriteria c = evaluateLiftingCriteria(makeBoxHull(kL, kB, kD), lift, kRho, kG);
  const WallSided box(withLoad(lift));
  const double phi1 = box.equilibrium();
  ASSERT_LT(phi1, degToRad(-1.0));  // not trivial: a port heel of 2.4 deg
  EXPECT_NEAR(c.heel, phi1, 1e-7 * std::fabs(phi1));
  EXPECT_NEAR(c.trim, 0.0, 1e-9);
  // the port deck edge (y = +B/2) is the low one at a port heel; the
  // waterline pivots about the centreline at the draft T (a wall-sided box keeps its volume)
  const double freeboard = (kD - box.T) * std::cos(phi1) - kB / 2 * std::sin(std::fabs(phi1));
  EXPECT_NEAR(c.residual_freeboard, freeboard, 1e-7 * freeboard);
  // from phi_1 to 40 deg to port (GZ stays negative there: no second intercept before)
  const double area = box.area(phi1, -degToRad(40.0));
  EXPECT_NEAR(c.residual_area, area, 1e-7 * area);
  EXPECT_TRUE(c.criteria[0].pass && c.criteria[1].pass && c.criteria[2].pass);
}

TEST(LiftingCriteria, LoadDropRollsBackAgainstTheCounterBallastAsTheAreasSay) {
  const LiftingCase lift = boxLift();
  const LiftingCriteria c = evaluateLiftingCriteria(makeBoxHull(kL, kB, kD), lift, kRho, kG);
  const double phi1 = WallSided(withLoad(lift)).equilibrium();
  const WallSided box(lift.vessel);  // the load is gone: the counter-ballast heels it
  const double phi2 = box.equilibrium();
  ASSERT_GT(phi2, degToRad(3.0));  // to starboard, 5.5 deg
  EXPECT_NEAR(c.heel_after_drop, phi2, 1e-7 * phi2);
  const double A1 = -box.area(phi1, phi2), A2 = box.area(phi2, degToRad(40.0));
  EXPECT_NEAR(c.area_A1, A1, 1e-7 * A1);
  EXPECT_NEAR(c.area_A2, A2, 1e-7 * A2);
  // energy: int_{phi1}^{phi_r} GZ = 0 (no damping)
  const double roll_back =
      bisect([&](double p) { return box.area(phi1, p); }, phi2 + 1e-6, degToRad(40.0));
  EXPECT_NEAR(c.roll_back, roll_back, 1e-7 * roll_back);
  EXPECT_NEAR(c.criteria[4].value, A2 / A1, 1e-6 * A2 / A1);
  EXPECT_TRUE(c.criteria[3].pass && c.criteria[4].pass);
  EXPECT_TRUE(c.pass());
}

TEST(LiftingCriteria, EachCriterionFailsBeyondItsLimit) {
  const LiftingCase lift = boxLift();
  const HullMesh mesh = makeBoxHull(kL, kB, kD);
  const LiftingCriteria c = evaluateLiftingCriteria(mesh, lift, kRho, kG);
  // each limit just past the measured value: that criterion alone fails
  LiftingLimits limits;
  limits.max_heel = std::fabs(c.heel) * 0.999;
  limits.min_freeboard = c.residual_freeboard * 1.001;
  limits.min_residual_area = c.residual_area * 1.001;
  limits.max_heel_after_drop = std::fabs(c.heel_after_drop) * 0.999;
  limits.min_area_ratio = c.area_A2 / c.area_A1 * 1.001;
  const LiftingCriteria strict = evaluateLiftingCriteria(mesh, lift, kRho, kG, limits);
  ASSERT_EQ(strict.criteria.size(), 5u);
  for (const StabilityCriterion& criterion : strict.criteria)
    EXPECT_FALSE(criterion.pass) << criterion.name;
  EXPECT_FALSE(strict.pass());
}

}  // namespace
}  // namespace shipmotion
