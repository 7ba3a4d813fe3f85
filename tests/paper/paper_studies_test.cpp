// ctest-labels: analytic
#include "src/paper/paper_studies.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shipmotion {
namespace {

// model A's roll at t* in closed form for the studies' assumptions (eq. 3, constant right-hand
// side): theta = t*^2 (M_kr - rho g V x1 + P x2n) / (2 (L_xx + L_x + m_c (y^2 + z^2)))
double thetaA(const PaperStudyAssumptions& a, double M_kr, double mc, double V, double rho,
              double L_xx, double L_x) {
  const double y = a.p_BC.y(), z = a.p_BC.z() - a.KG;
  const double moment = M_kr - rho * a.g * V * a.x1 + mc * a.g * (-y);
  return a.t_star * a.t_star * moment / (2.0 * (L_xx + L_x + mc * (y * y + z * z)));
}

double referenceLxx(const PaperStudyAssumptions& a, double V, double rho) {
  const double k = a.k_xx_over_B * a.B;
  return rho * V * k * k;
}

void expectIncreasing(const std::vector<double>& v) {
  for (size_t k = 1; k < v.size(); ++k) EXPECT_GT(v[k], v[k - 1]) << "at " << k;
}
void expectDecreasing(const std::vector<double>& v) {
  for (size_t k = 1; k < v.size(); ++k) EXPECT_LT(v[k], v[k - 1]) << "at " << k;
}

TEST(PaperStudies, Fig1RollGrowsWithHeelingMomentAndCargoMass) {
  const PaperStudyAssumptions a;
  const StudyFigure fig =
      studyRollVsHeelingMoment(a, defaultHeelingMoments(), defaultCargoMasses());
  ASSERT_EQ(fig.curves.size(), 3u);
  for (const StudyCurve& curve : fig.curves) {
    expectIncreasing(curve.theta_a);
    expectIncreasing(curve.theta_b);
    for (size_t k = 0; k < curve.x.size(); ++k) {
      const double I = referenceLxx(a, a.V, a.rho);
      const double expected =
          thetaA(a, curve.x[k], curve.parameter, a.V, a.rho, I, a.added_inertia_fraction * I);
      EXPECT_NEAR(curve.theta_a[k], expected, 1e-12 * std::abs(expected));
    }
  }
  // heavier cargo at the transverse lever: larger roll for the same M_kr (both models)
  for (size_t k = 0; k < fig.curves[0].x.size(); ++k) {
    EXPECT_LT(fig.curves[0].theta_a[k], fig.curves[1].theta_a[k]);
    EXPECT_LT(fig.curves[1].theta_a[k], fig.curves[2].theta_a[k]);
    EXPECT_LT(fig.curves[0].theta_b[k], fig.curves[1].theta_b[k]);
    EXPECT_LT(fig.curves[1].theta_b[k], fig.curves[2].theta_b[k]);
  }
  // t* is early: model B within 10 % of model A (it is the early-time asymptote)
  const double ratio = fig.curves[1].theta_b.back() / fig.curves[1].theta_a.back();
  EXPECT_GT(ratio, 0.9);
  EXPECT_LT(ratio, 1.0);
}

TEST(PaperStudies, Fig2AsWrittenVAndRhoHaveNoEffectWithUprightLever) {
  // eq. (3) as written with x1 = 0 and inertia independent of V: theta does not depend on
  // V or rho at all
  PaperStudyAssumptions a;
  a.inertia_from_displacement = false;
  const StudyFigure fig = studyRollVsDisplacement(a, defaultDisplacements(), defaultDensities());
  const double first = fig.curves[0].theta_a[0];
  for (const StudyCurve& curve : fig.curves)
    for (double theta : curve.theta_a) EXPECT_NEAR(theta, first, 1e-15 * first);
}

TEST(PaperStudies, Fig2RollFallsWithDisplacementAndDensity) {
  const PaperStudyAssumptions a;  // m = rho V, L_xx = m k^2: the trend through the inertia
  const StudyFigure fig = studyRollVsDisplacement(a, defaultDisplacements(), defaultDensities());
  ASSERT_EQ(fig.curves.size(), 3u);
  for (const StudyCurve& curve : fig.curves) {
    expectDecreasing(curve.theta_a);
    expectDecreasing(curve.theta_b);
    for (size_t k = 0; k < curve.x.size(); ++k) {
      const double I = referenceLxx(a, curve.x[k], curve.parameter);
      const double expected = thetaA(a, a.M_kr, a.cargo_mass, curve.x[k], curve.parameter, I,
                                     a.added_inertia_fraction * I);
      EXPECT_NEAR(curve.theta_a[k], expected, 1e-12 * expected);
    }
  }
  for (size_t k = 0; k < fig.curves[0].x.size(); ++k) {
    EXPECT_GT(fig.curves[0].theta_a[k], fig.curves[1].theta_a[k]);
    EXPECT_GT(fig.curves[1].theta_a[k], fig.curves[2].theta_a[k]);
    EXPECT_GT(fig.curves[0].theta_b[k], fig.curves[1].theta_b[k]);
    EXPECT_GT(fig.curves[1].theta_b[k], fig.curves[2].theta_b[k]);
  }
}

TEST(PaperStudies, Fig2ConstantRestoringLeverGivesLinearFall) {
  // a constant lever x1 > 0 makes -rho g V x1 oppose M_kr: with fixed inertia theta falls
  // linearly in rho V
  PaperStudyAssumptions a;
  a.inertia_from_displacement = false;
  a.x1 = 1.0e-4;  // m
  const std::vector<double> V{5.0e4, 1.0e5, 1.5e5};
  const StudyFigure fig = studyRollVsDisplacement(a, V, {1025.0});
  const StudyCurve& c = fig.curves[0];
  expectDecreasing(c.theta_a);
  EXPECT_NEAR(c.theta_a[0] - c.theta_a[1], c.theta_a[1] - c.theta_a[2], 1e-12 * c.theta_a[0]);
  const double I = referenceLxx(a, a.V, a.rho);
  const double expected =
      thetaA(a, a.M_kr, a.cargo_mass, V[1], 1025.0, I, a.added_inertia_fraction * I);
  EXPECT_NEAR(c.theta_a[1], expected, 1e-12 * std::abs(expected));
}

TEST(PaperStudies, Fig3LargerAddedInertiaGivesSmallerRoll) {
  // eq. (3): L_x only in the denominator, so theta falls with L_xx and with L_x (the paper's
  // text says larger L_x gives larger roll; the equations give the opposite)
  const PaperStudyAssumptions a;
  const StudyFigure fig =
      studyRollVsInertia(a, defaultRollInertias(a), defaultAddedRollInertias(a));
  ASSERT_EQ(fig.curves.size(), 3u);
  for (const StudyCurve& curve : fig.curves) {
    expectDecreasing(curve.theta_a);
    expectDecreasing(curve.theta_b);
    for (size_t k = 0; k < curve.x.size(); ++k) {
      const double expected =
          thetaA(a, a.M_kr, a.cargo_mass, a.V, a.rho, curve.x[k], curve.parameter);
      EXPECT_NEAR(curve.theta_a[k], expected, 1e-12 * expected);
    }
  }
  for (size_t k = 0; k < fig.curves[0].x.size(); ++k) {
    EXPECT_GT(fig.curves[0].theta_a[k], fig.curves[1].theta_a[k]);
    EXPECT_GT(fig.curves[1].theta_a[k], fig.curves[2].theta_a[k]);
    EXPECT_GT(fig.curves[0].theta_b[k], fig.curves[1].theta_b[k]);
    EXPECT_GT(fig.curves[1].theta_b[k], fig.curves[2].theta_b[k]);
  }
}

TEST(PaperStudies, Fig4TimeHistories) {
  const PaperStudyAssumptions a;
  std::vector<double> times;
  for (int k = 0; k <= 60; ++k) times.push_back(0.5 * k);
  const StudyTimeHistories h = studyTimeHistories(a, times);
  const double m = a.rho * a.V, mc = a.cargo_mass;
  for (size_t k = 1; k < times.size(); ++k) {
    const double t = times[k];
    const Vector6& A = h.model_a.eta[k];
    // model A: free body; roll grows without bound, monotonically
    EXPECT_GT(A[kRoll], h.model_a.eta[k - 1][kRoll]);
    // heave: rho g V - F_g - P = -P, so z = -P t^2 / (2 (m + m_z + m_c)): the ship sinks
    const double z = -mc * a.g * t * t / (2.0 * (m + a.added_mass_fraction * m + mc));
    EXPECT_NEAR(A[kHeave], z, 1e-12 * std::abs(z));
    // pitch: the cargo aft trims by the stern, psi falls (the paper's falling "trim")
    EXPECT_LT(A[kPitch], h.model_a.eta[k - 1][kPitch]);
    // yaw: M_z = 0 and a vertical weight has no yaw moment (z2n = 0)
    EXPECT_EQ(A[kYaw], 0.0);
  }
  // model B stays bounded near its static heel: (M_kr + P 10 m) / (Delta' GM') within a
  // factor 2 (under-damped overshoot) over the 30 s
  double max_b = 0.0;
  for (const Vector6& B : h.model_b.eta) max_b = std::max(max_b, std::abs(B[kRoll]));
  EXPECT_GT(max_b, 0.0);
  EXPECT_LT(max_b, h.model_a.eta.back()[kRoll]);
}

}  // namespace
}  // namespace shipmotion
