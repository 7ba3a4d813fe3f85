// ctest-labels: analytic
// Controllers in the loop against closed forms (PHYSICS.md section 5), on a 100 x 20 x 10 m
// box barge at 5 m draft with two wing tanks at y = +-6 m (lever l = 12 m):
// - proportional flow control q = -Kp theta: with the linear roll oscillator the loop is
//   I theta''' + b theta'' + C44 theta' + rho g l Kp theta = dM/dt, solved here with
//   Eigen's matrix exponential, continuous and sampled (the exact discrete-time solution of
//   the same loop with a zero-order hold);
// - a PI law returns the heel to zero and the water moved balances the moment;
// - on/off with deadband and hysteresis, a tank running dry or full, the integral across a
//   cargo event. The barge is tests/support/control_barge.h; saturation, feed-forward, the
//   actuators, setpoints and the signal's lag and noise are in control_limits_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "src/analytic/closed_loop_model.h"
#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/controller.h"
#include "src/simulation/ship_system.h"
#include "src/simulation/simulator.h"
#include "tests/support/control_barge.h"

namespace shipmotion {
namespace {

using namespace control_barge;

// the roll oscillator with the water moment as a third state, x = [theta, theta', M_w]:
// I theta'' + b theta' + C44 theta = M + M_w, M_w' = rho g l q (PHYSICS.md section 5)
Eigen::Matrix3d plantMatrix(const Barge& b) {
  Eigen::Matrix3d A;
  A << 0, 1, 0, -b.C44 / b.I, -kB44 / b.I, 1 / b.I, 0, 0, 0;
  return A;
}

constexpr double kKpPerRad = 50.0;  // m^3/s per rad of heel
const double kKpPerDeg = kKpPerRad * kPi / 180.0;

std::string proportionalController(double sample_period) {
  return "  - name: anti_heel\n"
         "    signal: roll_deg\n"
         "    setpoint: 0.0\n"
         "    law: {type: pid, kp: " +
         std::to_string(kKpPerDeg) + "}\n" +
         "    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: 100.0}\n" +
         "    sample_period: " + std::to_string(sample_period) + "\n";
}

double peakOf(const std::vector<double>& values) {
  double peak = 0.0;
  for (double v : values) peak = std::max(peak, std::abs(v));
  return peak;
}

// continuous loop: the closed-loop matrix with q = -Kp theta and the step as a constant
// input, x(t) = [expm of the augmented 4 x 4 matrix] [0; 1]
TEST(ControlLoop, ProportionalPumpMatchesTheThirdOrderLoopWithoutSampling) {
  const Barge b;
  // sampled at 10 ms: a hold of 10 ms delays the loop by about 5 ms, a phase of
  // omega_n 5 ms = 0.004 rad at the roll frequency (0.8 rad/s), well inside 1 % of the peak
  const SimulationResult r =
      run(bargeScenario(kStepMoment, proportionalController(0.01), 40.0, 0.5));
  ASSERT_EQ(r.stop_reason, StopReason::kCompleted) << r.stop_message;
  Eigen::Matrix4d aug = Eigen::Matrix4d::Zero();
  aug.topLeftCorner<3, 3>() = plantMatrix(b);
  aug(2, 0) = -kRho * kG * kLever * kKpPerRad;
  aug(1, 3) = kMoment / b.I;
  std::vector<double> expected, simulated;
  for (const OutputRow& row : r.rows) {
    const Eigen::Vector4d x = (aug * row.time).exp() * Eigen::Vector4d(0, 0, 0, 1);
    expected.push_back(x[0]);
    simulated.push_back(row.eta[kRoll]);
  }
  const double peak = peakOf(expected);
  EXPECT_LT(radToDeg(peak), 2.0);
  EXPECT_GT(radToDeg(peak), 0.3);  // a real response, not a flat line
  // the 10 ms hold shifts the response by about 6e-4 of the peak (a tenth of the 0.1 s
  // hold's 6e-3, next test), the hydrostatics' nonlinearity by 1.3e-4; measured up to 5e-3
  // here (the integrator restarted at each of the 4,000 samples, against 1.3e-4 at 0.1 s)
  for (size_t i = 0; i < expected.size(); ++i)
    ASSERT_NEAR(simulated[i], expected[i], 0.01 * peak) << "t = " << r.rows[i].time;
}

// the exact one-period map of the linear roll loop with a held moment M and flow q:
// x_{k+1} = Phi x_k + Gamma [M; q], from the augmented 5 x 5 exponential
struct HeldStep {
  Eigen::Matrix3d Phi;
  Eigen::Matrix<double, 3, 2> Gamma;
};

HeldStep heldStep(const Barge& b, double T) {
  Eigen::Matrix<double, 5, 5> aug = Eigen::Matrix<double, 5, 5>::Zero();
  aug.topLeftCorner<3, 3>() = plantMatrix(b);
  aug(1, 3) = 1.0 / b.I;           // input 1: the heeling moment M
  aug(2, 4) = kRho * kG * kLever;  // input 2: the flow q
  const Eigen::Matrix<double, 5, 5> step = (aug * T).exp();
  return {step.topLeftCorner<3, 3>(), step.topRightCorner<3, 2>()};
}

// sampled loop: between samples x' = A0 x + B_M M + B_q q_k with q_k = -Kp theta(t_k) held
TEST(ControlLoop, SampledProportionalPumpMatchesTheExactDiscreteTimeLoop) {
  const Barge b;
  const double T = 0.1;
  const SimulationResult r = run(bargeScenario(kStepMoment, proportionalController(T), 60.0, T));
  ASSERT_EQ(r.stop_reason, StopReason::kCompleted) << r.stop_message;
  const HeldStep step = heldStep(b, T);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  std::vector<double> expected;
  for (size_t k = 0; k < r.rows.size(); ++k) {
    expected.push_back(x[0]);
    const double q = -kKpPerRad * x[0];
    x = step.Phi * x + step.Gamma * Eigen::Vector2d(kMoment, q);
  }
  const double peak = peakOf(expected);
  EXPECT_LT(radToDeg(peak), 2.0);
  // the simulation's hydrostatics are exact: the wall-sided GZ's BM tan^2(phi) / 2 term is
  // 1.3e-4 of GM at the peak (0.63 deg), the water's shift of G less; 1e-3 of the peak
  for (size_t i = 0; i < expected.size(); ++i)
    ASSERT_NEAR(r.rows[i].eta[kRoll], expected[i], 1e-3 * peak) << "t = " << r.rows[i].time;
  // and the sampled loop is not the continuous one: the hold of 0.1 s shows by several times
  // that bound (6e-3 of the peak), so a run that ignored the hold would fail above
  Eigen::Matrix4d continuous = Eigen::Matrix4d::Zero();
  continuous.topLeftCorner<3, 3>() = plantMatrix(b);
  continuous(2, 0) = -kRho * kG * kLever * kKpPerRad;
  continuous(1, 3) = kMoment / b.I;
  double apart = 0.0;
  for (size_t i = 0; i < expected.size(); ++i) {
    const double held_not = ((continuous * r.rows[i].time).exp() * Eigen::Vector4d(0, 0, 0, 1))[0];
    apart = std::max(apart, std::abs(held_not - expected[i]));
  }
  EXPECT_GT(apart, 3e-3 * peak);
}

// a PI law on the pump returns the heel to zero; the water moved then balances the moment:
// rho g l V = M (PHYSICS.md section 5). Gains Kp = 200 m^3/s/rad, Ki = 10 m^3/s/(rad s):
// the closed loop's slowest poles are at -0.039 1/s (eigenvalues of the 4 x 4 loop matrix),
// so 300 s leave e^(-11.7) of the transient.
TEST(ControlLoop, PiReturnsTheHeelToZeroAndTheWaterBalancesTheMoment) {
  ScenarioModel model;
  const SimulationResult r =
      run(bargeScenario(kStepMoment, piController("anti_heel", 200.0, 10.0, 100.0), 300.0, 1.0),
          &model);
  ASSERT_EQ(r.stop_reason, StopReason::kCompleted) << r.stop_message;
  EXPECT_LT(std::abs(radToDeg(r.rows.back().eta[kRoll])), 0.01);
  // a positive moment heels to starboard: the water goes to port
  const double moved = model.plan->getTankVolume(0, 300.0) - kTankFill;  // into wing_port
  const double expected = kMoment / (kRho * kG * kLever);
  EXPECT_NEAR(moved, expected, 0.005 * expected);
  // model B of the same sampled PI loop (src/analytic/closed_loop_model.h) follows the
  // simulation within 1 % of the peak heel (the heel stays below 1 deg: linear restoring)
  const Barge b;
  ClosedLoopParameters loop;
  loop.inertia = b.I;
  loop.damping = kB44;
  loop.stiffness = b.C44;
  loop.water_moment = kRho * kG * kLever;
  loop.kp = 200.0;
  loop.ki = 10.0;
  loop.sample_period = 0.1;
  std::vector<double> times, simulated;
  for (const OutputRow& row : r.rows) {
    times.push_back(row.time);
    simulated.push_back(row.eta[kRoll]);
  }
  const std::vector<double> linear = solveClosedLoop(loop, *makeStep(0.0, kMoment), times);
  const double peak = peakOf(linear);
  EXPECT_LT(radToDeg(peak), 1.0);
  for (size_t i = 0; i < times.size(); ++i)
    EXPECT_NEAR(simulated[i], linear[i], 0.01 * peak) << "t = " << times[i];
  // and the mass is conserved: what left one tank arrived in the other
  EXPECT_NEAR(model.plan->getTankVolume(0, 300.0) + model.plan->getTankVolume(1, 300.0),
              2 * kTankFill, 1e-9);
}

// on/off with a band of 0.1 deg and a hysteresis of 0.05 deg: the pump (0.5 m^3/s) runs
// when |heel| > 0.1 deg and stops when |heel| < 0.05 deg; the 14-17 m^3 that bring the step
// moment's static heel (0.37 deg) into the band take about 30 s of pumping. The switches are
// those of the same relay on the exact discrete-time linear loop (heldStep), sample by
// sample: their number, and each switch within 0.5 s (the two loops differ by under 1 % of the
// heel, which moves a crossing of the band by a few samples at most).
TEST(ControlLoop, OnOffHoldsTheHeelInTheBandWithFewSwitches) {
  const std::string controller =
      "  - name: anti_heel\n"
      "    signal: roll_deg\n"
      "    law: {type: on_off, deadband: 0.1, hysteresis: 0.05}\n"
      "    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: 0.5}\n"
      "    sample_period: 0.1\n";
  const SimulationResult r = run(bargeScenario(kStepMoment, controller, 300.0, 0.1));
  ASSERT_EQ(r.stop_reason, StopReason::kCompleted) << r.stop_message;
  std::vector<double> switch_times;
  for (size_t i = 1; i < r.rows.size(); ++i) {
    const double before = commandOf(r.rows[i - 1]), now = commandOf(r.rows[i]);
    if (before == now) continue;
    switch_times.push_back(r.rows[i].time);
    const double e = -measuredOf(r.rows[i]);  // setpoint 0
    // the law switches on only outside the band and off only inside the inner band
    if (now != 0.0) {
      EXPECT_GT(std::abs(e), 0.1) << "t = " << r.rows[i].time;
    }
    if (now == 0.0) {
      EXPECT_LT(std::abs(e), 0.05) << "t = " << r.rows[i].time;
    }
  }
  // the relay on the linear loop, sampled at the same 0.1 s
  const HeldStep step = heldStep(Barge(), 0.1);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double latch = 0.0;
  std::vector<double> expected_times;
  for (int k = 0; k <= 3000; ++k) {
    const double e = -radToDeg(x[0]);
    const double before = latch;
    if (std::abs(e) > 0.1) latch = e > 0.0 ? 1.0 : -1.0;
    if (std::abs(e) < 0.05) latch = 0.0;
    if (latch != before) expected_times.push_back(0.1 * k);
    x = step.Phi * x + step.Gamma * Eigen::Vector2d(kMoment, 0.5 * latch);
  }
  ASSERT_GE(expected_times.size(), 2u);  // on, then off at least once
  ASSERT_EQ(switch_times.size(), expected_times.size());
  for (size_t i = 0; i < switch_times.size(); ++i)
    EXPECT_NEAR(switch_times[i], expected_times[i], 0.5) << "switch " << i;
  for (const OutputRow& row : r.rows) {
    if (row.time > expected_times.back() + 60.0) {
      EXPECT_LE(std::abs(radToDeg(row.eta[kRoll])), 0.1) << row.time;
    }
  }
  std::cout << "on/off: " << switch_times.size()
            << " switches, the last at t = " << switch_times.back() << " s\n";
}

// a tank running dry: the pump (an external law holding +1 m^3/s) empties wing_port's 55 m^3
// at exactly t = 55 s (neither a sample nor a fold time), stops there with a warning event, and no
// water is lost or made
std::string dryScenario() {
  std::string text = bargeScenario("",
                                   "  - name: pump\n"
                                   "    signal: roll_deg\n"
                                   "    law: {type: external, initial: 1.0}\n"
                                   "    actuator: {type: pump, from: wing_port, to: "
                                   "wing_stbd, max_flow: 2.0}\n"
                                   "    sample_period: 0.3\n",
                                   80.0, 1.0);
  const std::string fill = "initial_volume: 120.0";  // the first is wing_port's
  text.replace(text.find(fill), fill.size(), "initial_volume: 55.0");
  return text;
}

TEST(ControlLoop, TankRunningDryStopsThePumpWithAWarningAndExactMass) {
  ScenarioModel model;
  const SimulationResult r = run(dryScenario(), &model);
  ASSERT_EQ(r.stop_reason, StopReason::kCompleted) << r.stop_message;
  ASSERT_EQ(r.control_events.size(), 1u);
  EXPECT_NEAR(r.control_events[0].time, 55.0, 1e-9);
  EXPECT_NE(r.control_events[0].message.find("'wing_port' is empty"), std::string::npos)
      << r.control_events[0].message;
  const CargoPlan& plan = *model.plan;
  for (double t : {0.0, 25.0, 54.9, 55.0, 55.1, 80.0}) {
    const double port = plan.getTankVolume(0, t), stbd = plan.getTankVolume(1, t);
    EXPECT_GE(port, -1e-9) << t;
    EXPECT_NEAR(port, std::max(55.0 - t, 0.0), 1e-9) << t;
    EXPECT_NEAR(port + stbd, 175.0, 1e-9) << t;
  }
  const double m0 = r.rows.front().mass.mass;
  for (const OutputRow& row : r.rows) {
    EXPECT_NEAR(row.mass.mass, m0, 1e-9 * m0) << row.time;
    if (row.time > 55.0) {
      EXPECT_EQ(commandOf(row), 0.0) << row.time;
    }
    if (row.time > 55.0) {
      EXPECT_EQ(row.control.at(3), 1.0) << row.time;  // saturated
    }
  }
}

// a tank running full: the pump (an external law holding -1 m^3/s, so to -> from: from
// wing_stbd into wing_port) fills wing_port's 240 m^3 from 228.5 m^3 at exactly t = 11.5 s,
// stops there with a warning naming the full tank, does not restart, and the water is kept
TEST(ControlLoop, TankRunningFullStopsThePumpWithAWarningAndExactMass) {
  std::string text = dryScenario();
  const std::string fill = "initial_volume: 55.0";
  text.replace(text.find(fill), fill.size(), "initial_volume: 228.5");
  const std::string initial = "initial: 1.0";
  text.replace(text.find(initial), initial.size(), "initial: -1.0");
  ScenarioModel model;
  const SimulationResult r = run(text, &model);
  ASSERT_EQ(r.stop_reason, StopReason::kCompleted) << r.stop_message;
  ASSERT_EQ(r.control_events.size(), 1u);
  EXPECT_NEAR(r.control_events[0].time, 11.5, 1e-9);
  EXPECT_NE(r.control_events[0].message.find("'wing_port' is full"), std::string::npos)
      << r.control_events[0].message;
  const CargoPlan& plan = *model.plan;
  for (double t : {0.0, 5.0, 11.4, 11.5, 11.6, 80.0}) {
    const double port = plan.getTankVolume(0, t), stbd = plan.getTankVolume(1, t);
    EXPECT_NEAR(port, std::min(228.5 + t, 240.0), 1e-9) << t;
    EXPECT_LE(port, 240.0 + 1e-9) << t;
    EXPECT_NEAR(port + stbd, 348.5, 1e-9) << t;
  }
  for (const OutputRow& row : r.rows) {
    if (row.time > 11.5) {
      EXPECT_EQ(commandOf(row), 0.0) << row.time;
    }
  }
}

// the integral term survives a cargo event: with kp = 0 the command is the integral, and
// each sample adds exactly ki e T, also across the event at t = 5 s (where the ship system
// builds a new State for the new topology)
TEST(ControlLoop, IntegralIsContinuousAcrossACargoEvent) {
  const std::string cargo =
      "cargo:\n"
      "  - {name: box, mass: 50000.0, size: [2.0, 2.0, 2.0], centre_of_gravity: [0.0, 5.0, "
      "11.0], load: {time: 5.05, duration: 0.0}}\n";
  const double ki_per_deg_s = 0.2;
  const std::string controller =
      "  - name: anti_heel\n"
      "    signal: roll_deg\n"
      "    law: {type: pid, ki: 0.2}\n"
      "    actuator: {type: pump, from: wing_port, to: wing_stbd, "
      "max_flow: 100.0}\n"
      "    sample_period: 0.1\n";
  const SimulationResult r = run(bargeScenario("", controller, 10.0, 0.1, cargo));
  ASSERT_EQ(r.stop_reason, StopReason::kCompleted) << r.stop_message;
  ASSERT_FALSE(r.event_times.empty());
  double largest = 0.0;
  for (size_t i = 1; i < r.rows.size(); ++i) {
    const double e = -measuredOf(r.rows[i]);
    // rectangle rule of the law, on the values the rows show
    EXPECT_NEAR(commandOf(r.rows[i]) - commandOf(r.rows[i - 1]), ki_per_deg_s * e * 0.1, 1e-12)
        << "t = " << r.rows[i].time;
    largest = std::max(largest, std::abs(commandOf(r.rows[i])));
  }
  EXPECT_GT(largest, 1e-3);  // the item heels the barge: the integral grows
}

}  // namespace
}  // namespace shipmotion
