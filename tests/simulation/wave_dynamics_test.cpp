// ctest-labels: analytic
// The free-floating box barge on Simbody in small regular head waves (Froude-Krylov load):
// the steady heave response against the linear oscillator with the closed-form FK force.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "forces/wave_load.h"
#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

TEST(WaveDynamics, HeaveAmplitudeAndPhaseInHeadSeasMatchTheLinearResponse) {
  // head seas of 150 m (omega = 0.64 rad/s, below the heave resonance at 1.14 rad/s),
  // a = 0.1 m; A33 = m / 2 and zeta_3 = 0.1, so the transient (e-folding 1 / (zeta omega_n)
  // = 8.7 s) has died out after the 20 s ramp plus 50 s.
  const testing::BoxBarge box;
  const double a = 0.1, length = 150.0, k = 2 * kPi / length, omega = std::sqrt(box.g * k);
  const double A33 = 0.5 * box.mass(), M33 = box.mass() + A33;
  const double b33 = 2 * 0.1 * std::sqrt(box.C33() * M33);
  VesselModel model =
      box.model((Vector6() << 0.05 * box.mass(), 0, A33, 0, box.Iyy(), 0).finished());
  model.damping.linear[kHeave] = b33;
  // surge has no restoring: a little damping keeps the barge from drifting off (a drift u
  // would shift the encounter frequency by k u); it does not act on heave
  model.damping.linear[kSurge] = 0.1 * box.mass() * omega;
  model.damping.linear[kPitch] = 0.2 * std::sqrt(box.C55() * 2 * box.Iyy());
  RegularWave wave;
  wave.amplitude = a;
  wave.length = length;
  wave.heading = kPi;
  const double ramp = 20.0;
  auto field = std::make_shared<WaveField>(makeRegularWaveField(wave, kDeepWater, box.g, ramp));
  model.loads.push_back(std::make_shared<FroudeKrylovLoad>(model.mesh, field, box.rho));
  ShipSystem ship(model);

  const double period = 2 * kPi / omega;
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.duration = ramp + 50.0 + 5 * period;
  options.output_interval = period / 50;
  options.accuracy = 1e-7;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;

  // least-squares fit z = c0 + c1 cos(w t) + c2 sin(w t) over the last 5 periods (exactly
  // 250 samples, so the normal equations are diagonal up to round-off)
  const double t0 = options.duration - 5 * period;
  double s0 = 0, s1 = 0, s2 = 0;
  int n = 0;
  for (const OutputRow& row : result.rows) {
    if (row.time < t0 - 1e-9) continue;
    if (n == 250) break;
    s0 += row.eta[kHeave];
    s1 += row.eta[kHeave] * std::cos(omega * row.time);
    s2 += row.eta[kHeave] * std::sin(omega * row.time);
    ++n;
  }
  ASSERT_EQ(n, 250);
  const double c0 = s0 / n, c1 = 2 * s1 / n, c2 = 2 * s2 / n;

  // the linear response to F3 cos(w t), F3 from PHYSICS.md section 4 (x of Bo at 0)
  const double F3 =
      box.rho * box.g * a * box.B * (2 / k) * std::sin(k * box.L / 2) * std::exp(-k * box.T);
  const double re = box.C33() - M33 * omega * omega, im = omega * b33;
  const double expected_amplitude = F3 / std::hypot(re, im);
  const double expected_lag = std::atan2(im, re);
  // tolerance 1 %: the effects left out of the linear model are all small here: the FK
  // force on the moving hull changes by k z_a ~ 0.2 % and by the surge excursion k x_a ~
  // 0.1 % in phase, the waterline band is second order (a / T = 2 %, but on the wall
  // sides it acts horizontally), heave-pitch coupling vanishes by fore-aft symmetry, the
  // transient is below e^(-5.7) ~ 0.3 % of the response and the fit over whole periods is
  // exact for a sinusoid
  EXPECT_NEAR(std::hypot(c1, c2), expected_amplitude, 0.01 * expected_amplitude);
  EXPECT_NEAR(std::atan2(c2, c1), expected_lag, 0.01);
  EXPECT_NEAR(c0, -box.T, 0.02 * expected_amplitude);  // second-order mean offset
}

}  // namespace
}  // namespace shipmotion
