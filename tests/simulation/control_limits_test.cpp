// ctest-labels: analytic
// Controllers in the loop at their limits and with their other parts, against closed forms
// on the box barge of tests/support/control_barge.h: saturation with and without
// anti-windup, feed-forward from the cargo plan, moment and force actuators, a setpoint
// that is a time function, the signal's lag and seeded noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "src/simulation/controller.h"
#include "tests/support/control_barge.h"

namespace shipmotion {
namespace {

using namespace control_barge;

// a 100 t item on the quay crane, 8 m to port, handed over in `duration` s from t = 10 s:
// M = -m g y = -7.85e6 N m at the end (about 1.45 deg to port without control), balanced
// by 65 m^3 moved from wing_port to wing_stbd
std::string craneLift(double duration) {
  return "cargo:\n"
         "  - {name: heavy, mass: 100000.0, size: [6.0, 4.0, 3.0], centre_of_gravity: [0.0, "
         "8.0, 11.5], load: {time: 10.0, duration: " +
         std::to_string(duration) + "}}\n";
}

double largestHeelDeg(const SimulationResult& r, double from = 0.0) {
  double largest = 0.0;
  for (const OutputRow& row : r.rows)
    if (row.time >= from) largest = std::max(largest, std::abs(radToDeg(row.eta[kRoll])));
  return largest;
}

// the largest heel to starboard (the overshoot of a port heel), deg
double overshootDeg(const SimulationResult& r) {
  double largest = 0.0;
  for (const OutputRow& row : r.rows) largest = std::max(largest, radToDeg(row.eta[kRoll]));
  return largest;
}

// a fast lift (10 s) with a pump of 0.5 m^3/s: the 65 m^3 take at least 130 s, so the heel
// leaves a 0.5 deg band whatever the law; an unprotected integral winds up while the pump is
// at its limit and carries the water past the balance (a heel to starboard), the clamped
// one does not
TEST(ControlLoop, SaturationWithAndWithoutAntiWindup) {
  // sampled at 0.5 s (a sixteenth of the roll period) to keep the test short
  const std::string clamped = piController("anti_heel", 200.0, 10.0, 0.5, "", 0.5);
  const std::string unprotected =
      piController("anti_heel", 200.0, 10.0, 0.5, ", anti_windup: none", 0.5);
  const SimulationResult a = run(bargeScenario("", clamped, 300.0, 0.5, craneLift(10.0)));
  const SimulationResult b = run(bargeScenario("", unprotected, 300.0, 0.5, craneLift(10.0)));
  ASSERT_EQ(a.stop_reason, StopReason::kCompleted) << a.stop_message;
  ASSERT_EQ(b.stop_reason, StopReason::kCompleted) << b.stop_message;
  EXPECT_GT(largestHeelDeg(a), 0.5);
  EXPECT_GT(largestHeelDeg(b), 0.5);
  const double with = overshootDeg(a), without = overshootDeg(b);
  std::cout << "overshoot to starboard: " << with << " deg clamped, " << without
            << " deg unprotected\n";
  EXPECT_LT(with, 0.1);                       // returns without a real overshoot
  EXPECT_GT(without, 0.3);                    // the wound-up integral overshoots
  EXPECT_LT(largestHeelDeg(a, 250.0), 0.05);  // and the clamped loop settles
}

// a quasi-static lift (200 s hand-over, 25 roll periods): the feed-forward from the plan
// alone keeps the heel within 0.2 deg; a weak proportional loop alone (Kp = 20 m^3/s/rad)
// lags the ramp by q / Kp = 0.33 / 20 rad, about 0.9 deg
TEST(ControlLoop, FeedForwardFromTheCargoPlanHoldsAQuasiStaticLift) {
  const std::string feed_forward =
      "  - name: anti_heel\n"
      "    signal: roll_deg\n"
      "    law: {type: feed_forward}\n"
      "    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: 2.0}\n"
      "    sample_period: 0.1\n";
  const SimulationResult ff = run(bargeScenario("", feed_forward, 250.0, 0.5, craneLift(200.0)));
  const SimulationResult fb = run(
      bargeScenario("", piController("anti_heel", 20.0, 0.0, 2.0), 250.0, 0.5, craneLift(200.0)));
  ASSERT_EQ(ff.stop_reason, StopReason::kCompleted) << ff.stop_message;
  ASSERT_EQ(fb.stop_reason, StopReason::kCompleted) << fb.stop_message;
  std::cout << "largest heel: " << largestHeelDeg(ff) << " deg feed-forward, " << largestHeelDeg(fb)
            << " deg feedback only\n";
  EXPECT_LT(largestHeelDeg(ff), 0.2);
  EXPECT_GT(largestHeelDeg(fb), 0.2);
  // added to the same weak loop (feed_forward: true), the feed-forward does the work: the
  // loop only trims what is left, within the 0.2 deg too
  const SimulationResult both =
      run(bargeScenario("", piController("anti_heel", 20.0, 0.0, 2.0, ", feed_forward: true"),
                        250.0, 0.5, craneLift(200.0)));
  ASSERT_EQ(both.stop_reason, StopReason::kCompleted) << both.stop_message;
  std::cout << "largest heel: " << largestHeelDeg(both) << " deg feed-forward and feedback\n";
  EXPECT_LT(largestHeelDeg(both), 0.2);
  EXPECT_LT(largestHeelDeg(both), 0.5 * largestHeelDeg(fb));
}

// a proportional law on a moment actuator (a pure torque, Kp = 1e8 N m/rad) and on a
// vertical force at y = 8 m (Kp / 8 N/rad: the same moment about x_B) under the step moment:
// the static heel M / (C44 + Kp), and with the actuator's limit (2e5 N m, 2.5e4 N) below what
// the loop asks, (M - limit) / C44 with the command at -limit and flagged. After 150 s the
// roll transient (1 / (zeta omega_n) = 13 s) is e^-11 of itself; at 0.3 deg the wall-sided
// GZ is GM sin(phi) within 1e-4, and the force's sinkage (1 mm) changes GM by 1e-4: 0.5 %
// holds both and is far below the 25 % the controller moves the heel by.
TEST(ControlLoop, MomentAndForceActuatorsHoldTheStaticHeelOfTheirLawAndLimit) {
  const Barge b;
  const double kp_rad = 1.0e8;
  const auto controller = [&](const std::string& actuator, double kp_per_rad) {
    return "  - name: stabiliser\n"
           "    signal: roll_deg\n"
           "    law: {type: pid, kp: " +
           std::to_string(kp_per_rad * kPi / 180.0) + "}\n    actuator: " + actuator +
           "\n    sample_period: 0.1\n";
  };
  struct Case {
    std::string actuator;
    double kp, limit;  // per rad; the command's limit
    double moment;     // N m about x_B per unit of command
  };
  const std::vector<Case> cases = {
      {"{type: moment, axis: roll, max_moment: 1.0e7}", kp_rad, 1.0e7, 1.0},
      {"{type: moment, axis: roll, max_moment: 2.0e5}", kp_rad, 2.0e5, 1.0},
      {"{type: force, direction: [0.0, 0.0, 1.0], point: [0.0, 8.0, 5.0], max_force: 1.0e7}",
       kp_rad / 8.0, 1.0e7, 8.0},
      {"{type: force, direction: [0.0, 0.0, 1.0], point: [0.0, 8.0, 5.0], max_force: 2.5e4}",
       kp_rad / 8.0, 2.5e4, 8.0}};
  for (const Case& c : cases) {
    const SimulationResult r =
        run(bargeScenario(kStepMoment, controller(c.actuator, c.kp), 150.0, 1.0));
    ASSERT_EQ(r.stop_reason, StopReason::kCompleted) << r.stop_message;
    const double free_heel = kMoment / (b.C44 + c.kp * c.moment);
    const bool limited = c.kp * free_heel > c.limit;
    const double expected = limited ? (kMoment - c.limit * c.moment) / b.C44 : free_heel;
    const OutputRow& last = r.rows.back();
    EXPECT_NEAR(last.eta[kRoll], expected, 0.005 * expected) << c.actuator;
    EXPECT_NEAR(commandOf(last), limited ? -c.limit : -c.kp * last.eta[kRoll], 1e-3 * c.limit)
        << c.actuator;
    EXPECT_EQ(last.control.at(3), limited ? 1.0 : 0.0) << c.actuator;
  }
}

// a PI pump tracks a setpoint that is a time function: a ramp to 0.3 deg (starboard down)
// over 20 s from t = 10 s, then held. The pump integrates into the water's moment, the PI law
// adds a second integrator: the heel ends on the setpoint, and the water moved to starboard
// balances C44 theta (rho g l V = C44 theta, the heel small: 0.5 %)
TEST(ControlLoop, PiTracksASetpointThatIsATimeFunction) {
  std::string controller = piController("anti_heel", 200.0, 10.0, 100.0);
  const std::string signal = "    signal: roll_deg\n";
  controller.replace(controller.find(signal), signal.size(),
                     signal + "    setpoint: {type: ramp, start: 10.0, duration: 20.0, to: 0.3}\n");
  ScenarioModel model;
  const SimulationResult r = run(bargeScenario("", controller, 300.0, 1.0), &model);
  ASSERT_EQ(r.stop_reason, StopReason::kCompleted) << r.stop_message;
  for (const OutputRow& row : r.rows) {
    const double setpoint = 0.3 * std::clamp((row.time - 10.0) / 20.0, 0.0, 1.0);
    EXPECT_NEAR(row.control.at(1), setpoint, 1e-12) << row.time;  // anti_heel_setpoint
  }
  EXPECT_NEAR(radToDeg(r.rows.back().eta[kRoll]), 0.3, 0.01);
  const Barge b;
  const double moved = kTankFill - model.plan->getTankVolume(0, 300.0);  // out of wing_port
  const double expected = b.C44 * degToRad(0.3) / (kRho * kG * kLever);
  EXPECT_NEAR(moved, expected, 0.005 * expected);
}

// the measured signal: a load's value column (1 N m from t = 1.05 s, too small to move the
// barge) through a first-order lag tau = 2 s sampled at T = 0.1 s, and through seeded noise.
// The lag, updated exactly with each sample held over the period before it, is
// y_n = 1 - exp(-(t_n - 1.0) / tau) from the first sample after the step (t = 1.1 s): the
// continuous lag of a step at 1.0 s, within (1 - e^(-T / (2 tau))) = 2.5 % of the continuous
// lag of the true step at 1.05 s. The noise adds sigma noiseSample(seed, n) at sample n:
// the same seed gives the same run, its spread is sigma within 5 sqrt(1 / (2 n)).
TEST(ControlLoop, SignalLagAndSeededNoiseOnTheMeasuredValue) {
  const std::string load =
      "  - {type: heeling_moment, name: probe, value: {type: step, time: 1.05, value: 1.0}}\n";
  const auto controller = [](const std::string& name, const std::string& extra) {
    return "  - name: " + name +
           "\n"
           "    signal: probe_N_m\n"
           "    law: {type: external}\n"
           "    actuator: {type: moment, axis: roll, max_moment: 1.0}\n"
           "    sample_period: 0.1\n" +
           extra;
  };
  const std::string controllers = controller("lagged", "    signal_lag: 2.0\n") +
                                  controller("noisy", "    signal_noise: 0.01\n    seed: 3\n");
  const std::string text = bargeScenario(load, controllers, 100.0, 0.1);
  const SimulationResult r = run(text);
  ASSERT_EQ(r.stop_reason, StopReason::kCompleted) << r.stop_message;
  double squares = 0.0;
  int n = 0;
  for (const OutputRow& row : r.rows) {
    const double t = row.time;
    const double lagged = row.control.at(0), noisy = row.control.at(4);
    const double discrete = t < 1.05 ? 0.0 : 1.0 - std::exp(-(t - 1.0) / 2.0);
    const double continuous = t < 1.05 ? 0.0 : 1.0 - std::exp(-(t - 1.05) / 2.0);
    EXPECT_NEAR(lagged, discrete, 1e-12) << t;
    EXPECT_NEAR(lagged, continuous, 1.0 - std::exp(-0.1 / 4.0)) << t;
    const double truth = t < 1.05 ? 0.0 : 1.0;
    const long long k = std::llround(t / 0.1);
    EXPECT_NEAR(noisy - truth, 0.01 * noiseSample(3, k), 1e-15) << t;
    squares += (noisy - truth) * (noisy - truth);
    ++n;
  }
  ASSERT_GT(n, 900);
  EXPECT_NEAR(std::sqrt(squares / n), 0.01, 0.01 * 5.0 * std::sqrt(0.5 / n));
  const SimulationResult again = run(text);
  ASSERT_EQ(again.rows.size(), r.rows.size());
  for (size_t i = 0; i < r.rows.size(); ++i) EXPECT_EQ(again.rows[i].control, r.rows[i].control);
}
}  // namespace
}  // namespace shipmotion
