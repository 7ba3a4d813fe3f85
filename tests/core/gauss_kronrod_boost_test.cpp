// ctest-labels: unit
// Our adaptive G7-K15 (src/core/gauss_kronrod.h) against Boost.Math's
// gauss_kronrod<double, 15> on the integrands of model A (src/analytic/paper_model.cpp):
// a(tau) = M(tau) / (I + A + m(tau) r^2) per axis and (t2 - tau) a(tau), twelve components
// of one integrand, with a cargo mass that grows continuously (a cosine ramp, no closed
// form) under a harmonic and a ramped moment. Both must agree to their tolerances, and
// ours, sharing each evaluation among the twelve components, must need fewer evaluations
// of the (costly) right-hand side than Boost's scalar rule called per component: the
// reason the project keeps its own (gauss_kronrod.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <vector>

#include "src/core/gauss_kronrod.h"

namespace shipmotion {
namespace {

constexpr double kPi = 3.14159265358979323846;

// the right-hand side over the inertia of six axes at tau, as model A evaluates it
struct ModelAIntegrand {
  double t2;
  mutable long evaluations = 0;
  void accelerations(double tau, double* a) const {
    ++evaluations;
    // cargo of 150 t lifted over [5, 35] s on a cosine ramp, at 7 m from the centreline
    const double s = std::clamp((tau - 5.0) / 30.0, 0.0, 1.0);
    const double m = 1.5e5 * 0.5 * (1.0 - std::cos(kPi * s));
    const double inertia[6] = {9e6 + m,        9e6 + m + 1e7,         9e6 + m,
                               6e8 + m * 49.0, 5.6e9 + 6.4e9 + m * 1, 5.6e9 + m * 49.0};
    const double moment[6] = {0.0,
                              2e5 * std::sin(0.7 * tau),
                              -9.81 * m,
                              -9.81 * m * 7.0 + 1e6 * std::cos(0.3 * tau),
                              3e5 * std::min(tau, 20.0),
                              0.0};
    for (int i = 0; i < 6; ++i) a[i] = moment[i] / inertia[i];
  }
  void operator()(double tau, double* out) const {
    double a[6];
    accelerations(tau, a);
    for (int i = 0; i < 6; ++i) {
      out[i] = a[i];
      out[6 + i] = (t2 - tau) * a[i];
    }
  }
};

TEST(GaussKronrodBoost, AgreesOnModelAsIntegrandsWithFewerEvaluations) {
  const double t1 = 0.0, t2 = 60.0, rel_tol = 1e-10;
  ModelAIntegrand ours_f{t2};
  const std::vector<double> abs_tol(12, 1e-14);
  const QuadratureResult ours = integrateAdaptive(
      [&](double tau, double* out) { ours_f(tau, out); }, 12, t1, t2, abs_tol, rel_tol);

  ModelAIntegrand boost_f{t2};
  for (int i = 0; i < 12; ++i) {
    double error = 0.0;
    const double value = boost::math::quadrature::gauss_kronrod<double, 15>::integrate(
        [&](double tau) {
          double out[12];
          boost_f(tau, out);
          return out[i];
        },
        t1, t2, 30, rel_tol, &error);
    // both estimate their error well below 1e-9 of the value; the kink of the ramp at
    // 20 s and the cosine ramp's ends limit both to about that
    const double scale = std::max(std::abs(value), 1e-300);
    EXPECT_NEAR(ours.value[i], value, 1e-9 * scale) << "component " << i;
    EXPECT_LE(ours.error[i], 1e-9 * scale + 1e-14) << "component " << i;
  }
  // one evaluation of the right-hand side serves all twelve components in ours
  EXPECT_LT(ours_f.evaluations, boost_f.evaluations);
  std::printf("evaluations of the right-hand side: ours %ld, Boost per component %ld\n",
              ours_f.evaluations, boost_f.evaluations);
}

}  // namespace
}  // namespace shipmotion
