// ctest-labels: unit
// The laws one sample at a time (src/simulation/controller.h) against the formulas the README
// states for them, by hand: PID u = kp e + sum(ki e T) + kd (e - e_prev) / T clamped to
// [output_min, output_max] and moved by at most rate_limit T per sample (from rest at the
// first), clamping anti-windup against no protection, on/off with deadband and hysteresis,
// the feed-forward alone and added, and the seeded white noise.
#include "src/simulation/controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace shipmotion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

LawInput inputOf(double error, double dt = 0.1, double limit = 10.0) {
  LawInput in;
  in.measured = -error;  // setpoint 0: e = -measured
  in.setpoint = 0.0;
  in.dt = dt;
  in.limit = limit;
  in.lower = -kInf;
  in.upper = kInf;
  return in;
}

// the commands of a law over a sequence of errors, from rest
std::vector<ControllerState> runLaw(const ControllerLaw& law, const std::vector<double>& errors,
                                    double dt = 0.1, double limit = 10.0) {
  std::vector<ControllerState> states;
  ControllerState s;
  for (const double e : errors) {
    s = stepLaw(law, s, inputOf(e, dt, limit));
    states.push_back(s);
  }
  return states;
}

TEST(Controller, PidIsTheRectangleRuleOfTheReadme) {
  ControllerLaw law;
  law.kp = 2.0;
  law.ki = 0.5;
  law.kd = 0.3;
  const std::vector<double> errors = {1.0, 0.5, -0.25};
  const std::vector<ControllerState> s = runLaw(law, errors);
  // u0 = 2 + 0.5 0.1 1 (no derivative at the first sample); u1 = 1 + 0.05 (1 + 0.5)
  // + 0.3 (0.5 - 1) / 0.1; u2 = -0.5 + 0.05 (1.25) + 0.3 (-0.75) / 0.1
  EXPECT_NEAR(s[0].command, 2.05, 1e-12);
  EXPECT_NEAR(s[1].command, 1.0 + 0.075 - 1.5, 1e-12);
  EXPECT_NEAR(s[2].command, -0.5 + 0.0625 - 2.25, 1e-12);
  for (const ControllerState& x : s) EXPECT_EQ(x.saturated, 0.0);
}

TEST(Controller, OutputLimitsClampTheCommandAndFlagIt) {
  ControllerLaw law;
  law.kp = 1.0;
  law.output_min = -1.0;
  law.output_max = 2.0;
  const std::vector<ControllerState> s = runLaw(law, {5.0, 1.5, -0.5, -7.0});
  EXPECT_EQ(s[0].command, 2.0);
  EXPECT_EQ(s[0].saturated, 1.0);
  EXPECT_EQ(s[1].command, 1.5);
  EXPECT_EQ(s[1].saturated, 0.0);
  EXPECT_EQ(s[2].command, -0.5);
  EXPECT_EQ(s[3].command, -1.0);
  EXPECT_EQ(s[3].saturated, 1.0);
  // the actuator's own limit and what it can do now (a pump from an empty tank) clamp too
  ControllerState from_rest;
  LawInput in = inputOf(5.0, 0.1, 0.8);
  EXPECT_EQ(stepLaw(law, from_rest, in).command, 0.8);
  in.upper = 0.0;
  EXPECT_EQ(stepLaw(law, from_rest, in).command, 0.0);
  EXPECT_EQ(stepLaw(law, from_rest, in).saturated, 1.0);
}

// rate limit 0.5 per s at T = 0.1 s: from rest the command climbs 0.05 per sample towards
// kp e = 1, the first sample included (an actuator at rest cannot jump), then holds there;
// a reversal descends at the same rate
TEST(Controller, RateLimitMovesTheCommandByRateTimesPeriodFromRest) {
  ControllerLaw law;
  law.kp = 1.0;
  law.rate_limit = 0.5;
  std::vector<double> errors(25, 1.0);
  errors.insert(errors.end(), 5, -1.0);
  const std::vector<ControllerState> s = runLaw(law, errors);
  for (int n = 0; n < 20; ++n) {
    EXPECT_NEAR(s[n].command, 0.05 * (n + 1), 1e-12) << n;
    EXPECT_EQ(s[n].saturated, n < 19 ? 1.0 : 0.0) << n;
  }
  for (int n = 20; n < 25; ++n) EXPECT_NEAR(s[n].command, 1.0, 1e-12) << n;
  for (int n = 25; n < 30; ++n) EXPECT_NEAR(s[n].command, 1.0 - 0.05 * (n - 24), 1e-12) << n;
}

// an integral law (ki = 1, T = 1 s) against output_max = 1 with e = 1 for 4 samples, then
// e = -1: clamped, the integral stops at 1 and the command leaves the limit at once
// (1 - 1 = 0); unprotected, it winds up to 4 and the command stays at the limit until it
// has unwound (4 - 1 = 3, 2, 1, then 0)
TEST(Controller, ClampingAntiWindupHoldsTheIntegralAtTheLimit) {
  ControllerLaw law;
  law.ki = 1.0;
  law.output_max = 1.0;
  const std::vector<double> errors = {1.0, 1.0, 1.0, 1.0, -1.0, -1.0, -1.0, -1.0};
  const std::vector<ControllerState> clamped = runLaw(law, errors, 1.0);
  law.anti_windup = ControllerLaw::AntiWindup::kNone;
  const std::vector<ControllerState> none = runLaw(law, errors, 1.0);
  const std::vector<double> clamped_commands = {1, 1, 1, 1, 0, -1, -2, -3};
  const std::vector<double> none_commands = {1, 1, 1, 1, 1, 1, 1, 0};
  for (size_t n = 0; n < errors.size(); ++n) {
    EXPECT_NEAR(clamped[n].command, clamped_commands[n], 1e-12) << n;
    EXPECT_NEAR(none[n].command, none_commands[n], 1e-12) << n;
  }
  EXPECT_NEAR(clamped[3].integral, 1.0, 1e-12);
  EXPECT_NEAR(none[3].integral, 4.0, 1e-12);
}

// deadband 0.1, hysteresis 0.04: on at +-output once |e| > 0.1, off once |e| < 0.06, kept
// in between; reversing through the band switches twice
TEST(Controller, OnOffSwitchesOutsideTheBandAndOffInsideTheInnerBand) {
  ControllerLaw law;
  law.type = ControllerLaw::Type::kOnOff;
  law.deadband = 0.1;
  law.hysteresis = 0.04;
  law.output = 0.5;
  const std::vector<double> errors = {0.05, 0.099, 0.11, 0.08, 0.061, 0.059, 0.09, -0.2, -0.07};
  const std::vector<double> commands = {0, 0, 0.5, 0.5, 0.5, 0, 0, -0.5, -0.5};
  const std::vector<ControllerState> s = runLaw(law, errors);
  for (size_t n = 0; n < errors.size(); ++n) EXPECT_EQ(s[n].command, commands[n]) << n;
  EXPECT_EQ(s.back().switches, 3.0);  // on, off, on reversed
}

TEST(Controller, FeedForwardAloneOrAddedToTheLaw) {
  ControllerLaw alone;
  alone.type = ControllerLaw::Type::kFeedForward;
  LawInput in = inputOf(0.3);
  in.feed_forward = 0.7;
  EXPECT_NEAR(stepLaw(alone, ControllerState(), in).command, 0.7, 1e-15);  // ignores e
  ControllerLaw pid;
  pid.kp = 2.0;
  EXPECT_NEAR(stepLaw(pid, ControllerState(), in).command, 0.7 + 0.6, 1e-15);
  ControllerLaw on_off;
  on_off.type = ControllerLaw::Type::kOnOff;
  on_off.deadband = 0.1;
  on_off.hysteresis = 0.05;
  on_off.output = 1.0;
  EXPECT_NEAR(stepLaw(on_off, ControllerState(), in).command, 0.7 + 1.0, 1e-15);
  in.limit = 1.2;  // the sum is limited like any command
  EXPECT_NEAR(stepLaw(on_off, ControllerState(), in).command, 1.2, 1e-15);
}

// the noise is N(0, 1): over 200,000 samples the mean is within 5 standard errors
// (5 / sqrt(n) = 0.011), the variance within 5 sqrt(2 / n) = 0.016, the share beyond 2 sigma
// (0.0455) within 5 sqrt(p (1 - p) / n) = 0.0023, neighbours uncorrelated within 5 / sqrt(n);
// the same seed gives the same sequence, another seed another one
TEST(Controller, NoiseIsSeededUnitWhiteNoise) {
  const int n = 200000;
  double sum = 0.0, squares = 0.0, lagged = 0.0, beyond = 0.0, previous = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = noiseSample(7, k);
    sum += x;
    squares += x * x;
    if (std::abs(x) > 2.0) beyond += 1.0;
    if (k > 0) lagged += x * previous;
    previous = x;
  }
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(squares / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(beyond / n, 0.0455, 5.0 * std::sqrt(0.0455 * 0.9545 / n));
  EXPECT_NEAR(lagged / (n - 1), 0.0, 5.0 / std::sqrt(n));
  int same = 0;
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(noiseSample(7, k), noiseSample(7, k));
    if (noiseSample(7, k) == noiseSample(8, k)) ++same;
  }
  EXPECT_EQ(same, 0);
}

}  // namespace
}  // namespace shipmotion
