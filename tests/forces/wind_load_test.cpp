// ctest-labels: analytic
// Wind heeling (IMO weather criterion lever, cos^2 fall-off): the moment at a heel, and the
// static heel of the box barge on Simbody against the lever balance on its GZ curve.
#include "forces/wind_load.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

WindHeelingParameters windOn(double area, double lever, double speed) {
  WindHeelingParameters p;
  p.lateral_area = area;
  p.lever = lever;
  p.wind_speed = makeConstant(speed);
  return p;
}

TEST(WindHeeling, MomentIsPAZScaledWithSpeedSquaredAndCosSquaredOfHeel) {
  const double A = 1500.0, Z = 9.0, U = 30.0;
  const WindHeelingLoad load(windOn(A, Z, U));
  const double upright = 504.0 * std::pow(U / 26.0, 2) * A * Z;
  HullMotion motion;
  EXPECT_NEAR(load.calcLoad(motion)[kRoll], upright, 1e-9 * upright);
  const double heel = degToRad(15.0);
  motion.R_WB = toEigen(rotationFromRollPitchYaw(heel, 0.02, 0.4));
  EXPECT_NEAR(load.calcLoad(motion)[kRoll], upright * std::pow(std::cos(heel), 2), 1e-9 * upright);
  EXPECT_TRUE(load.calcLoad(motion).head<3>().isZero(0.0));
  // lw1 = P A Z / (g Delta)
  EXPECT_NEAR(load.calcHeelingLever(0.0, 1.0e7, 9.81), upright / (9.81 * 1.0e7), 1e-12);
  // from starboard: the other way; a gust of 1.5 and no fall-off
  WindHeelingParameters p = windOn(A, Z, U);
  p.from_port = false;
  p.gust_factor = makeConstant(1.5);
  p.constant_with_heel = true;
  EXPECT_NEAR(WindHeelingLoad(p).calcLoad(motion)[kRoll], -1.5 * upright, 1e-9 * upright);
}

TEST(WindHeeling, StaticHeelBalancesTheLeverOnTheGzCurve) {
  const testing::BoxBarge box;
  const double A = 2000.0, Z = 12.0, U = 40.0;
  const double lw1 = 504.0 * std::pow(U / 26.0, 2) * A * Z / (box.g * box.mass());
  // GZ(phi) = lw1 cos^2(phi), wall-sided GZ = sin(phi) (GM + BM tan^2(phi) / 2), bisection
  double lo = 0.0, hi = 0.4;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double gz = std::sin(mid) * (box.GM_T() + 0.5 * box.BM_T() * std::pow(std::tan(mid), 2));
    (gz < lw1 * std::pow(std::cos(mid), 2) ? lo : hi) = mid;
  }
  const double expected = 0.5 * (lo + hi);
  ASSERT_LT(std::tan(expected), 2 * box.T / box.B);  // wall-sided range
  VesselModel model = box.model();
  const double zeta = 0.7;
  model.damping.linear[kHeave] = 2 * zeta * std::sqrt(box.C33() * box.mass());
  model.damping.linear[kRoll] = 2 * zeta * std::sqrt(box.C44() * box.Ixx());
  model.damping.linear[kPitch] = 2 * zeta * std::sqrt(box.C55() * box.Iyy());
  model.loads.push_back(std::make_shared<WindHeelingLoad>(windOn(A, Z, U)));
  ShipSystem ship(model);
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.duration = 50.0;
  options.output_interval = 1.0;
  options.accuracy = 1e-8;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  EXPECT_GT(expected, degToRad(3.0));
  EXPECT_NEAR(result.rows.back().eta[kRoll], expected, 0.005 * expected);
}

TEST(WindHeeling, RejectsBadInput) {
  WindHeelingParameters p = windOn(0.0, 5.0, 20.0);
  try {
    WindHeelingLoad load(p);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("wind heeling"), std::string::npos);
    EXPECT_NE(what.find("lateral area"), std::string::npos);
    EXPECT_NE(what.find("> 0"), std::string::npos);
  }
  EXPECT_THROW(WindHeelingLoad(windOn(-3.0, 5.0, 20.0)), std::invalid_argument);
  EXPECT_THROW(WindHeelingLoad(windOn(100.0, 0.0, 20.0)), std::invalid_argument);
  p = windOn(100.0, 5.0, 20.0);
  p.reference_wind_speed = 0.0;
  EXPECT_THROW(WindHeelingLoad{p}, std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
