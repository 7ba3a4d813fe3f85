// ctest-labels: unit
// The blended crane angle (src/loading/lift_plan_blend.h) against an independent computation:
// the convolution of the given function with the raised-cosine kernel by adaptive quadrature,
// and its rate and acceleration against central differences of the value.
#include <gtest/gtest.h>

#include <cmath>

#include "src/core/conventions.h"
#include "src/core/gauss_kronrod.h"
#include "src/loading/lift_plan_blend.h"

namespace shipmotion {
namespace {

constexpr double kW = 4.0;  // s, blend time

// (f * K)(t) = int_{-w/2}^{w/2} f(t - s) (1 + cos(2 pi s / w)) / w ds
double convolved(const TimeFunction& f, double t) {
  const auto integrand = [&](double s) {
    return f.value(t - s) * (1.0 + std::cos(2 * kPi * s / kW)) / kW;
  };
  // split at the kinks of f(t - s) (s = t - t_k) so that each panel is smooth
  return integrateAdaptive(integrand, -kW / 2, kW / 2, 1e-13, 1e-13).value[0];
}

// a slew from 0 to 90 deg over [10, 40] s, a jump of 5 deg at 60 s and a sine from 80 s
TimeFunctionPtr slew() {
  return makeSum({makeRamp(10.0, 30.0, 0.0, kPi / 2), makeStep(60.0, degToRad(5.0)),
                  makeSine(0.1, 20.0, 0.0, 0.0)});
}

TEST(BlendedAngle, IsTheConvolutionWithTheRaisedCosineKernel) {
  const TimeFunctionPtr f = slew();
  const BlendedAngle angle(*f, kW);
  // the sine is not convolved (it is kept as given): compare the piecewise-linear part
  const TimeFunctionPtr linear =
      makeSum({makeRamp(10.0, 30.0, 0.0, kPi / 2), makeStep(60.0, degToRad(5.0))});
  const TimeFunctionPtr sine = makeSine(0.1, 20.0, 0.0, 0.0);
  for (const double t :
       {7.0, 8.1, 9.0, 10.0, 11.5, 12.0, 25.0, 38.2, 40.0, 41.9, 59.0, 60.0, 61.0, 70.0}) {
    // quadrature to 1e-13 on a kernel whose pieces are smooth: agree to 1e-10 rad
    EXPECT_NEAR(angle.value(t), convolved(*linear, t) + sine->value(t), 1e-10) << "t = " << t;
  }
  // outside the blends the angle is the given one exactly
  for (const double t : {0.0, 5.0, 13.0, 30.0, 43.0, 55.0, 63.0, 100.0})
    EXPECT_NEAR(angle.value(t), f->value(t), 1e-14) << "t = " << t;
}

TEST(BlendedAngle, RateAndAccelerationAreItsDerivativesAndContinuous) {
  const TimeFunctionPtr f = slew();
  const BlendedAngle angle(*f, kW);
  // central differences of step h: error h^2 f''' / 6 ~ 1e-9 at h = 1e-4 (f''' ~ 2 pi^2 /
  // w^3 * rate ~ 0.02), rounding 1e-16 / h^2 ~ 1e-8 for the second difference
  const double h = 1e-4;
  for (double t = 6.0; t < 66.0; t += 0.37) {
    const BlendedAngle::Sample s = angle.calc(t);
    const double fd_rate = (angle.value(t + h) - angle.value(t - h)) / (2 * h);
    const double fd_acc = (angle.calc(t + h).rate - angle.calc(t - h).rate) / (2 * h);
    EXPECT_NEAR(s.rate, fd_rate, 1e-8) << "t = " << t;
    EXPECT_NEAR(s.acceleration, fd_acc, 1e-7) << "t = " << t;
  }
  // C2 at the blend ends: the acceleration goes to the given function's (the sine's) there
  for (const double t : {8.0, 12.0, 38.0, 42.0, 58.0, 62.0}) {
    const double given = -0.1 * std::pow(2 * kPi / 20.0, 2) * std::sin(2 * kPi * t / 20.0);
    EXPECT_NEAR(angle.calc(t - 1e-9).acceleration, given, 1e-8) << "t = " << t;
    EXPECT_NEAR(angle.calc(t + 1e-9).acceleration, given, 1e-8) << "t = " << t;
  }
}

TEST(BlendedAngle, ZeroBlendTimeKeepsTheFunction) {
  const TimeFunctionPtr f = slew();
  const BlendedAngle angle(*f, 0.0);
  for (const double t : {0.0, 10.0, 25.0, 40.0, 59.9, 60.0, 90.0})
    EXPECT_NEAR(angle.value(t), f->value(t), 1e-14) << "t = " << t;
  EXPECT_NEAR(angle.calc(25.0).rate - 0.1 * 2 * kPi / 20.0 * std::cos(2 * kPi * 25.0 / 20.0),
              kPi / 2 / 30.0, 1e-14);
}

}  // namespace
}  // namespace shipmotion
