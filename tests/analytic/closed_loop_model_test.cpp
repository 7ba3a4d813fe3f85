// ctest-labels: analytic
// Model B of the closed loop against the roots of its cubic: with q = -Kp x the loop is
// I x''' + b x'' + C x' + k_w Kp x = dM/dt, so a step M at t = 0 gives the impulse response
// of 1 / P(s), x(t) = M sum_i e^(r_i t) / P'(r_i) over the roots r_i of
// P(s) = I s^3 + b s^2 + C s + k_w Kp (found here as eigenvalues of the companion matrix,
// not by the model's matrix exponential).
#include "src/analytic/closed_loop_model.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <complex>

namespace shipmotion {
namespace {

ClosedLoopParameters barge() {
  ClosedLoopParameters p;
  p.inertia = 5.06e8;
  p.damping = 8.0e7;
  p.stiffness = 3.11e8;
  p.water_moment = 1025.0 * 9.81 * 12.0;
  p.kp = 50.0;
  return p;
}

TEST(ClosedLoopModel, ContinuousProportionalLoopIsTheImpulseResponseOfTheCubic) {
  const ClosedLoopParameters p = barge();
  const double M = 2.0e6;
  Eigen::Matrix3d companion;
  const double a2 = p.damping / p.inertia, a1 = p.stiffness / p.inertia,
               a0 = p.water_moment * p.kp / p.inertia;
  companion << -a2, -a1, -a0, 1, 0, 0, 0, 1, 0;
  const Eigen::Vector3cd roots = companion.eigenvalues();
  std::vector<double> times;
  for (int i = 0; i <= 120; ++i) times.push_back(0.5 * i);
  const std::vector<double> x = solveClosedLoop(p, *makeStep(0.0, M), times);
  double peak = 0.0;
  for (double v : x) peak = std::max(peak, std::abs(v));
  ASSERT_GT(peak, 1e-3);
  for (size_t k = 0; k < times.size(); ++k) {
    std::complex<double> sum = 0.0;
    for (int i = 0; i < 3; ++i) {
      const std::complex<double> r = roots[i];
      const std::complex<double> dP = p.inertia * (3.0 * r * r + 2.0 * a2 * r + a1);
      sum += std::exp(r * times[k]) / dP;
    }
    // both exact: agreement to rounding of the exponentials
    EXPECT_NEAR(x[k], M * sum.real(), 1e-9 * peak) << "t = " << times[k];
  }
}

// a fine sampling approaches the continuous law: the hold of 10 ms delays the loop by about
// 5 ms, a phase of 0.004 rad at the roll frequency (0.78 rad/s): within 1 % of the peak
TEST(ClosedLoopModel, SampledLawApproachesTheContinuousOneAsThePeriodShrinks) {
  ClosedLoopParameters continuous = barge();
  ClosedLoopParameters sampled = continuous;
  sampled.sample_period = 0.01;
  const std::vector<double> times = {2.0, 4.0, 5.0, 10.0, 30.0, 60.0};
  const auto step = makeStep(0.0, 2.0e6);
  const std::vector<double> a = solveClosedLoop(continuous, *step, times);
  const std::vector<double> b = solveClosedLoop(sampled, *step, times);
  double peak = 0.0;
  for (double v : a) peak = std::max(peak, std::abs(v));
  for (size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(a[k], b[k], 0.01 * peak) << times[k];
}

TEST(ClosedLoopModel, RefusesAMomentWithHarmonics) {
  EXPECT_THROW(solveClosedLoop(barge(), *makeSine(1.0, 10.0, 0.0, 0.0), {1.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
