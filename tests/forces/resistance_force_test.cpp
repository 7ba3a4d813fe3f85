// ctest-labels: analytic
// Surge resistance (ITTC 1957 line with form factor) and thrust: the closed form at a state,
// and the steady speed of the box barge on Simbody under a constant thrust.
#include "forces/resistance_force.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

constexpr double kNu = 1.188e-6, kFormFactor = 0.2;

// R(u) written out: 1/2 rho S (1 + k) 0.075 / (log10(u L / nu) - 2)^2 u^2
double resistance(const testing::BoxBarge& box, double u, double S) {
  const double re = u * box.L / kNu;
  return 0.5 * box.rho * S * (1 + kFormFactor) * 0.075 / std::pow(std::log10(re) - 2, 2) * u * u;
}

// the box's wetted surface at draft T: bottom, two sides, two ends
double wettedArea(const testing::BoxBarge& box) {
  return box.L * box.B + 2 * (box.L + box.B) * box.T;
}

ResistanceParameters parameters(const testing::BoxBarge& box) {
  ResistanceParameters p;
  p.length = box.L;
  p.form_factor = kFormFactor;
  p.kinematic_viscosity = kNu;
  p.water_density = box.rho;
  p.p_BoR = Vector3(0, 0, box.KG);
  return p;
}

TEST(Resistance, FrictionLineIsTheIttc1957Formula) {
  for (double re : {1e6, 1e8, 2e9}) {
    EXPECT_NEAR(ittc1957FrictionCoefficient(re), 0.075 / std::pow(std::log10(re) - 2, 2), 1e-15);
  }
  // held below Re = 1e5
  EXPECT_EQ(ittc1957FrictionCoefficient(10.0), ittc1957FrictionCoefficient(1e5));
}

TEST(Resistance, MatchesTheClosedFormWithTheCurrentWettedSurface) {
  const testing::BoxBarge box;
  const ResistanceLoad load(std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D)),
                            parameters(box));
  HullMotion motion;
  motion.p_WBo = box.equilibrium().p_WBo;
  for (double u : {0.5, 3.0, 8.0}) {
    motion.nu[kSurge] = u;
    const Vector6 tau = load.calcLoad(motion);
    const double R = resistance(box, u, wettedArea(box));
    EXPECT_NEAR(tau[kSurge], -R, 1e-9 * R);
    // through p_BoR = (0, 0, KG): the pitch moment KG x (-R) about y is -KG R
    EXPECT_NEAR(tau[kPitch], -box.KG * R, 1e-9 * R * box.KG);
    // astern it opposes the motion too
    motion.nu[kSurge] = -u;
    EXPECT_NEAR(load.calcLoad(motion)[kSurge], R, 1e-9 * R);
  }
  // deeper draft: more wetted surface, more resistance
  motion.nu[kSurge] = 3.0;
  motion.p_WBo.z() = -6.0;
  testing::BoxBarge deeper = box;
  deeper.T = 6.0;
  EXPECT_NEAR(load.calcLoad(motion)[kSurge], -resistance(box, 3.0, wettedArea(deeper)),
              1e-9 * resistance(box, 3.0, wettedArea(deeper)));
}

TEST(Resistance, SteadySpeedUnderConstantThrustSolvesThrustEqualsResistance) {
  const testing::BoxBarge box;
  const double thrust = 3.0e5;  // N
  // the root of T = R(u) by bisection, S of the upright box
  double lo = 0.0, hi = 50.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (resistance(box, mid, wettedArea(box)) < thrust ? lo : hi) = mid;
  }
  const double u_expected = 0.5 * (lo + hi);
  VesselModel model = box.model();
  // thrust and resistance through G: no moment, the hull stays upright at its draft
  model.loads.push_back(std::make_shared<ResistanceLoad>(model.mesh, parameters(box)));
  model.loads.push_back(std::make_shared<ThrustLoad>(makeConstant(thrust), Vector3(0, 0, box.KG)));
  ShipSystem ship(model);
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  // m u' = T - c u^2 gives u = u_inf tanh(t / tau), tau = m / (c u_inf) = m u_inf / T;
  // after 8 tau, 1 - tanh(8) = 2e-7
  const double tau = box.mass() * u_expected / thrust;
  options.duration = 8 * tau;
  options.output_interval = 10.0;
  options.accuracy = 1e-8;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  EXPECT_NEAR(result.rows.back().nu[kSurge], u_expected, 1e-4 * u_expected);
}

TEST(Resistance, RejectsBadInput) {
  const testing::BoxBarge box;
  const auto mesh = std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D));
  ResistanceParameters p = parameters(box);
  p.length = 0.0;
  try {
    ResistanceLoad load(mesh, p);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("resistance"), std::string::npos);
    EXPECT_NE(what.find("length"), std::string::npos);
    EXPECT_NE(what.find("> 0"), std::string::npos);
  }
  p = parameters(box);
  p.form_factor = -0.1;
  EXPECT_THROW(ResistanceLoad(mesh, p), std::invalid_argument);
  p = parameters(box);
  p.kinematic_viscosity = 0.0;
  EXPECT_THROW(ResistanceLoad(mesh, p), std::invalid_argument);
  EXPECT_THROW(ResistanceLoad(nullptr, parameters(box)), std::invalid_argument);
  EXPECT_THROW(ThrustLoad(nullptr, Vector3::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
