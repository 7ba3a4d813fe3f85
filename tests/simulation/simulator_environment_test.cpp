// ctest-labels: analytic
// The Simbody model at a gravity and a water density other than 9.81 and 1025: the
// equilibrium draft, the natural periods and the static heel under a heeling moment against
// PHYSICS.md section 4 with rho and g as given. Gravity enters the weight (Simbody's
// gravity) and the buoyancy (the hydrostatic force) separately: a g fixed in either breaks
// the balance, which no test at g = 9.81 can see.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"
#include "tests/support/constant_load.h"
#include "tests/support/environment.h"

namespace shipmotion {
namespace {

using testing::ConstantLoad;

using testing::Environment;

class SimulatorEnvironmentTest : public ::testing::TestWithParam<Environment> {
 protected:
  testing::BoxBarge box() const {
    testing::BoxBarge b;
    b.rho = GetParam().rho;
    b.g = GetParam().g;
    return b;
  }
};

// mean period from upward zero crossings of eta[dof] - mean, linearly interpolated
double measurePeriod(const std::vector<OutputRow>& rows, int dof, double mean) {
  std::vector<double> crossings;
  for (size_t i = 1; i < rows.size(); ++i) {
    const double a = rows[i - 1].eta[dof] - mean, b = rows[i].eta[dof] - mean;
    if (a < 0 && b >= 0)
      crossings.push_back(rows[i - 1].time + (rows[i].time - rows[i - 1].time) * (-a) / (b - a));
  }
  EXPECT_GE(crossings.size(), 3u);
  if (crossings.size() < 2) return 0.0;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST_P(SimulatorEnvironmentTest, StaysAtTheClosedFormDraft) {
  // m = rho L B T: at rest at draft T = 5 m whatever rho and g, if weight and buoyancy use
  // the same g
  const testing::BoxBarge b = box();
  ShipSystem ship(b.model());
  SimulationOptions options;
  options.initial_pose = b.equilibrium();
  options.duration = 30.0;
  options.output_interval = 1.0;
  options.accuracy = 1e-8;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  for (const OutputRow& row : result.rows) {
    EXPECT_NEAR(row.eta[kHeave], -b.T, 1e-6) << "t = " << row.time;
    EXPECT_NEAR(row.eta[kRoll], 0.0, 1e-9) << "t = " << row.time;
  }
}

TEST_P(SimulatorEnvironmentTest, HeaveAndRollPeriodsAreTwoPiSqrtInertiaOverStiffness) {
  const testing::BoxBarge b = box();
  for (int dof : {kHeave, kRoll}) {
    ShipSystem ship(b.model());
    SimulationOptions options;
    options.initial_pose = b.equilibrium();
    options.accuracy = 1e-8;
    double inertia = b.mass(), stiffness = b.C33();  // C33 = rho g L B
    if (dof == kHeave) {
      options.initial_pose.p_WBo.z() += 0.05;
    } else {
      inertia = b.Ixx();
      stiffness = b.C44();  // rho g V GM_T
      const Matrix3 R = toEigen(rotationFromRollPitchYaw(degToRad(0.5), 0, 0));
      options.initial_pose.R_WB = R;
      options.initial_pose.p_WBo = Vector3(0, 0, b.KG - b.T) - R * Vector3(0, 0, b.KG);
    }
    const double expected = 2 * kPi * std::sqrt(inertia / stiffness);
    options.duration = 6.2 * expected;
    options.output_interval = expected / 200;
    const SimulationResult result = simulate(ship, options);
    ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
    // as NaturalPeriodTest: zero crossings of 200 rows a period, small amplitude: 0.5 %
    EXPECT_NEAR(measurePeriod(result.rows, dof, dof == kHeave ? -b.T : 0.0), expected,
                0.005 * expected)
        << (dof == kHeave ? "heave" : "roll");
  }
}

TEST_P(SimulatorEnvironmentTest, HeelingMomentGivesTheWallSidedStaticHeel) {
  // a couple M about x_B heels the box until Delta g GZ(phi) = M, GZ wall-sided:
  // sin(phi) (GM + BM tan^2(phi) / 2) = M / (Delta g); heavy roll and heave damping
  // (zeta 0.5) leave a residual of e^-(zeta omega t), far below the tolerance
  const testing::BoxBarge b = box();
  VesselModel model = b.model();
  const double lever = 0.1;  // m: about 1.8 deg
  const double M = lever * b.mass() * b.g;
  Vector6 tau = Vector6::Zero();
  tau[kRoll] = M;
  model.loads.push_back(std::make_shared<ConstantLoad>(tau));
  model.damping.linear[kRoll] = std::sqrt(b.C44() * b.Ixx());
  model.damping.linear[kHeave] = std::sqrt(b.C33() * b.mass());
  ShipSystem ship(model);
  SimulationOptions options;
  options.initial_pose = b.equilibrium();
  const double period = 2 * kPi * std::sqrt(b.Ixx() / b.C44());
  options.duration = 12 * period;
  options.output_interval = period / 4;
  options.accuracy = 1e-8;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  double phi = lever / b.GM_T();
  for (int i = 0; i < 30; ++i) {
    const double t = std::tan(phi), c = std::cos(phi);
    const double f = std::sin(phi) * (b.GM_T() + b.BM_T() * t * t / 2) - lever;
    const double df =
        c * (b.GM_T() + b.BM_T() * t * t / 2) + std::sin(phi) * b.BM_T() * t / (c * c);
    phi -= f / df;
  }
  EXPECT_NEAR(result.rows.back().eta[kRoll], phi, 1e-4 * phi);
  // the displacement is kept: the draft at the centreline is T along z_B
  EXPECT_NEAR(result.rows.back().draft_mid, b.T, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(OtherGravityAndDensity, SimulatorEnvironmentTest,
                         testing::otherEnvironments(), testing::environmentName);

}  // namespace
}  // namespace shipmotion
