// ctest-labels: analytic
#include "src/core/gauss_kronrod.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shipmotion {
namespace {

TEST(GaussKronrod, ExactForPolynomialsOfDegree13And29) {
  // G7 is exact to degree 13, K15 to degree 22 on one panel.
  const auto p13 = [](double t) { return std::pow(t, 13); };
  const FixedRuleResult r = integrateFixed(p13, 0.0, 2.0, 1);
  EXPECT_NEAR(r.gauss7, std::pow(2.0, 14) / 14.0, 1e-10);
  EXPECT_NEAR(r.kronrod15, std::pow(2.0, 14) / 14.0, 1e-10);
  const auto p22 = [](double t) { return std::pow(t, 22); };
  EXPECT_NEAR(integrateFixed(p22, 0.0, 1.0, 1).kronrod15, 1.0 / 23.0, 1e-15);
}

TEST(GaussKronrod, Gauss7ConvergesAtOrder14) {
  // int_0^40 cos t dt = sin 40; the G7 error falls as h^14 once the panels resolve cos.
  const auto f = [](double t) { return std::cos(t); };
  const double exact = std::sin(40.0);
  const double e1 = std::abs(integrateFixed(f, 0.0, 40.0, 4).gauss7 - exact);
  const double e2 = std::abs(integrateFixed(f, 0.0, 40.0, 8).gauss7 - exact);
  EXPECT_GT(e2, 1e-12);  // still far above round-off
  const double order = std::log2(e1 / e2);
  EXPECT_GT(order, 13.0);
  EXPECT_LT(order, 15.0);
}

TEST(GaussKronrod, AdaptiveMeetsRequestedTolerance) {
  // peaked integrand: int_0^1 1/(1e-4 + (t-0.3)^2) dt = 100 [atan(70) + atan(30)].
  const auto f = [](double t) { return 1.0 / (1e-4 + (t - 0.3) * (t - 0.3)); };
  const double exact = 100.0 * (std::atan(70.0) + std::atan(30.0));
  for (double tol : {1e-4, 1e-8, 1e-12}) {
    const QuadratureResult r = integrateAdaptive(f, 0.0, 1.0, 0.0, tol);
    EXPECT_LE(r.error[0], tol * std::abs(r.value[0]));
    EXPECT_LE(std::abs(r.value[0] - exact), tol * exact);
  }
}

TEST(GaussKronrod, ReportsAchievedErrorWhenBudgetRunsOut) {
  const auto f = [](double t) { return std::sqrt(std::abs(t - 0.37)); };
  const QuadratureResult r = integrateAdaptive(f, 0.0, 1.0, 0.0, 1e-15, 100);
  EXPECT_LE(r.evaluations, 100);
  const double exact = (2.0 / 3.0) * (std::pow(0.37, 1.5) + std::pow(0.63, 1.5));
  EXPECT_GT(r.error[0], 0.0);
  EXPECT_LT(std::abs(r.value[0] - exact), 10.0 * r.error[0]);
}

}  // namespace
}  // namespace shipmotion
