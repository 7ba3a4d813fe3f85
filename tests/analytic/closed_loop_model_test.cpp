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

// exp(A t) y for a diagonalisable A, from its complex eigen-decomposition V diag(e^(l t)) V^-1
// (not the model's Pade scaling and squaring)
template <int N>
Eigen::Matrix<double, N, 1> propagateByEigenvectors(const Eigen::Matrix<double, N, N>& A,
                                                    const Eigen::Matrix<double, N, 1>& y,
                                                    double t) {
  const Eigen::EigenSolver<Eigen::Matrix<double, N, N>> solver(A);
  const Eigen::Matrix<std::complex<double>, N, N> V = solver.eigenvectors();
  Eigen::Matrix<std::complex<double>, N, 1> w =
      V.partialPivLu().solve(y.template cast<std::complex<double>>());
  for (int i = 0; i < N; ++i) w[i] *= std::exp(solver.eigenvalues()[i] * t);
  return (V * w).real();
}

// the continuous PI loop whose coefficients change at one cargo event (an item placed on
// deck at 8 s, mid-transient: more inertia, less GM, more damping): solved by hand piecewise,
// the state y = [x, x', M_w, int x, M] (M_w in N m, unscaled) carried through the event
// unchanged, each interval by the eigen-decomposition of its own 5 x 5 matrix
TEST(ClosedLoopModel, CoefficientsChangeAtACargoEventWithTheStateCarriedAcross) {
  ClosedLoopParameters p = barge();
  p.ki = 4.0;
  const ClosedLoopSegment after{8.0, 6.1e8, 9.0e7, 2.3e8};
  p.changes.push_back(after);
  const double M = 2.0e6, t_event = after.start;
  const auto matrix = [&](double I, double b, double C) {
    Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
    A(0, 1) = 1.0;
    A(1, 0) = -C / I;
    A(1, 1) = -b / I;
    A(1, 2) = 1.0 / I;
    A(1, 4) = 1.0 / I;
    A(2, 0) = -p.water_moment * p.kp;
    A(2, 3) = -p.water_moment * p.ki;
    A(3, 0) = 1.0;
    return A;
  };
  const Eigen::Matrix<double, 5, 5> A0 = matrix(p.inertia, p.damping, p.stiffness);
  const Eigen::Matrix<double, 5, 5> A1 = matrix(after.inertia, after.damping, after.stiffness);
  Eigen::Matrix<double, 5, 1> y0 = Eigen::Matrix<double, 5, 1>::Zero();
  y0[4] = M;
  const Eigen::Matrix<double, 5, 1> y_event = propagateByEigenvectors<5>(A0, y0, t_event);
  std::vector<double> times, hand;
  for (int i = 0; i <= 160; ++i) {
    const double t = 0.25 * i;
    times.push_back(t);
    hand.push_back(t <= t_event ? propagateByEigenvectors<5>(A0, y0, t)[0]
                                : propagateByEigenvectors<5>(A1, y_event, t - t_event)[0]);
  }
  const std::vector<double> x = solveClosedLoop(p, *makeStep(0.0, M), times);
  // the loop without the change: the event must matter for the test to mean anything
  ClosedLoopParameters unchanged = p;
  unchanged.changes.clear();
  const std::vector<double> before = solveClosedLoop(unchanged, *makeStep(0.0, M), times);
  double peak = 0.0, difference = 0.0;
  for (size_t k = 0; k < times.size(); ++k) {
    peak = std::max(peak, std::abs(hand[k]));
    difference = std::max(difference, std::abs(before[k] - hand[k]));
  }
  ASSERT_GT(peak, 1e-3);
  EXPECT_GT(difference, 0.1 * peak);
  for (size_t k = 0; k < times.size(); ++k) {
    // two exact solutions: agreement to the rounding of the exponentials (measured ~1e-8 of
    // the peak: the eigenvectors' condition number, about 1e3, times the scaling and squaring's
    // rounding over 40 s); 1e-6 leaves margin and is 1e5 times below the event's effect
    EXPECT_NEAR(x[k], hand[k], 1e-6 * peak) << "t = " << times[k];
  }
}

// a change to the same coefficients is no change at all, sampled or not
TEST(ClosedLoopModel, AChangeToTheSameCoefficientsChangesNothing) {
  for (const double period : {0.0, 0.1}) {
    ClosedLoopParameters p = barge();
    p.ki = 4.0;
    p.sample_period = period;
    ClosedLoopParameters split = p;
    split.changes.push_back({7.05, p.inertia, p.damping, p.stiffness});
    const std::vector<double> times = {1.0, 7.05, 9.0, 30.0};
    const std::vector<double> a = solveClosedLoop(p, *makeStep(2.0, 2.0e6), times);
    const std::vector<double> b = solveClosedLoop(split, *makeStep(2.0, 2.0e6), times);
    for (size_t k = 0; k < times.size(); ++k)
      EXPECT_NEAR(a[k], b[k], 1e-9 * std::abs(a[k])) << period << " " << times[k];
  }
}

TEST(ClosedLoopModel, RefusesChangesOutOfOrderOrWithoutStiffness) {
  ClosedLoopParameters p = barge();
  p.changes = {{5.0, 1e8, 1e7, 1e8}, {5.0, 1e8, 1e7, 1e8}};
  EXPECT_THROW(solveClosedLoop(p, *makeStep(0.0, 1.0), {1.0}), std::invalid_argument);
  p.changes = {{5.0, 1e8, 1e7, 0.0}};
  EXPECT_THROW(solveClosedLoop(p, *makeStep(0.0, 1.0), {1.0}), std::invalid_argument);
}

TEST(ClosedLoopModel, RefusesAMomentWithHarmonics) {
  EXPECT_THROW(solveClosedLoop(barge(), *makeSine(1.0, 10.0, 0.0, 0.0), {1.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
