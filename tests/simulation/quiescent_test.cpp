// ctest-labels: analytic
// A damped hull coming to rest: the pitch decays as exp(-t / tau) with tau = 2 I / b
// (closed form of a lightly damped oscillator) when the integrator's steps stay well inside
// their stability region, and what is left once the free steps grow to the limit of that
// region (|h omega| = 3.47 for RK-Merson) is a bounded oscillation of the order of the
// accuracy, not a load of ours (the 5e-5 deg left in bench/loading_1h.yaml after 2,000 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "src/core/conventions.h"
#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

struct Residual {
  double pitch = 0.0;      // rad, the largest |pitch| of the rows from t_from on
  double mean_step = 0.0;  // s
};

Residual runFromPitch(double accuracy, bool land_on_rows, double t_from, double* tau) {
  const testing::BoxBarge box;
  VesselModel model = box.model();
  const double b55 = 2 * box.Iyy() / 25.0;  // N m s/rad: tau = 25 s as in the loading case
  model.damping.linear << 0, 0, 2e6, 2e7, b55, 0;
  *tau = 2 * box.Iyy() / b55;
  ShipSystem ship(model);
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.initial_pose.R_WB = toEigen(rotationFromRollPitchYaw(0, degToRad(0.1), 0));
  options.duration = 1200;
  options.output_interval = 1.0;
  options.accuracy = accuracy;
  options.record_energy = land_on_rows;  // the integrator lands on every row: h <= 1 s
  const SimulationResult result = simulate(ship, options);
  EXPECT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  Residual residual;
  for (const OutputRow& row : result.rows) {
    if (row.time >= t_from) residual.pitch = std::max(residual.pitch, std::abs(row.eta[kPitch]));
  }
  residual.mean_step = options.duration / result.steps;
  return residual;
}

TEST(Quiescent, WithStepsInsideTheStabilityRegionThePitchDecaysToRoundOff) {
  // steps of at most 1 s (|h omega| <= 1.6, omega = 1.6 rad/s): the pitch stays within the
  // closed-form envelope theta_0 exp(-t / tau) (factor 2: the envelope's 1 / sqrt(1 - zeta^2)
  // and the accuracy), down to the rows' round-off (1e-14 rad)
  double tau = 0.0;
  for (const double t_from : {400.0, 800.0}) {
    const Residual residual = runFromPitch(1e-6, true, t_from, &tau);
    const double envelope = degToRad(0.1) * std::exp(-t_from / tau);
    EXPECT_LT(residual.pitch, std::max(2 * envelope, 1e-14)) << "from " << t_from << " s";
    EXPECT_LE(residual.mean_step, 1.0);
  }
}

TEST(Quiescent, WithFreeStepsWhatIsLeftIsOfTheOrderOfTheAccuracy) {
  // the free steps grow until |h omega| reaches the limit of RK-Merson's stability region,
  // where the error control holds them: the oscillation left is bounded by the error the
  // control accepts, which Simbody measures in absolute terms for coordinates below 1
  // (radians here), so it scales with the accuracy. 2 x accuracy: the error per step is
  // held below the accuracy, and the rows interpolate between steps.
  double tau = 0.0;
  for (const double accuracy : {1e-6, 1e-8}) {
    const Residual residual = runFromPitch(accuracy, false, 800.0, &tau);
    EXPECT_LT(residual.pitch, 2 * accuracy) << "accuracy " << accuracy;
  }
}

}  // namespace
}  // namespace shipmotion
