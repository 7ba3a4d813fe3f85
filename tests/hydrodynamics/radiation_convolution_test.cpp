// ctest-labels: analytic
#include "src/hydrodynamics/radiation_convolution.h"

#include <cmath>

#include <gtest/gtest.h>

namespace shipmotion {
namespace {

// K33 = c e^(-a t), heave velocity v = V sin(W t) from rest at t = 0:
// int_0^t c e^(-a s) V sin(W (t - s)) ds = c V (a sin Wt - W cos Wt + W e^(-a t)) / (a^2 + W^2)
TEST(RadiationConvolution, MatchesTheClosedFormForAnExponentialKernel) {
  const double c = 2.0e5, a = 0.8, V = 0.3, W = 1.1, dt = 0.01;
  RadiationKernel kernel;
  kernel.dt = dt;
  for (int k = 0; k <= 3000; ++k) {  // 30 s: e^(-24) of the peak is left out
    Matrix6 m = Matrix6::Zero();
    m(2, 2) = c * std::exp(-a * dt * k);
    kernel.K.push_back(m);
  }
  RadiationConvolution convolution(kernel);
  double worst = 0.0;
  const double scale = c * V / std::sqrt(a * a + W * W);
  for (int k = 0; k <= 4000; ++k) {
    const double t = dt * k;
    Vector6 v = Vector6::Zero();
    v(2) = V * std::sin(W * t);
    convolution.push(v);
    const double expected = -c * V *
                            (a * std::sin(W * t) - W * std::cos(W * t) + W * std::exp(-a * t)) /
                            (a * a + W * W);
    const Vector6 f = convolution.calcForce();
    worst = std::max(worst, std::abs(f(2) - expected));
    EXPECT_EQ(f(0), 0.0);
  }
  // trapezoid: (dt^2 / 12) max|d^2/ds^2 (K v)| t ~ (1e-4 / 12) (a + W)^2 c V 40 s ~ 3e-4 of
  // the amplitude c V / sqrt(a^2 + W^2); 1e-3 leaves room, a missing half weight at tau = 0
  // (dt K(0) v / 2 ~ 1e-3 c V) or a sign shows
  EXPECT_LT(worst, 1e-3 * scale);
}

}  // namespace
}  // namespace shipmotion
