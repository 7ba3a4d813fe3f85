// ctest-labels: analytic
// `compare` with controllers (src/output/control_comparison.cpp) on a 100 x 20 x 10 m box
// barge at 5 m draft with wing tanks at y = +-6 m (lever 12 m), a step heeling moment at
// t = 5 s: the figures of the controlled and the uncontrolled run against independent
// computation from the two runs' rows and tank volumes, the uncontrolled run against the
// static heel M / C44, and model B of the closed loop, as compare builds it, against the loop
// built by hand from the box formulas (PHYSICS.md sections 4 and 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "src/analytic/closed_loop_model.h"
#include "src/output/comparison.h"
#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"
#include "tests/support/box_equilibrium.h"
#include "tests/support/cli_runner.h"
#include "tests/support/control_barge.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

// the barge of tests/support/control_barge.h: its constants and box formulas
using control_barge::Barge;
using control_barge::kB;
using control_barge::kB44;
using control_barge::kDraft;
using control_barge::kG;
using control_barge::kL;
using control_barge::kLever;
using control_barge::kLightKG;
using control_barge::kMoment;
using control_barge::kRho;
using control_barge::kRxx;
using control_barge::kTankFill;
constexpr double kStepTime = 5.0;  // s: the step heeling moment kMoment from then on

std::string scenarioText(const std::string& controller, double duration, double output,
                         const std::string& cargo = "") {
  return control_barge::bargeScenario(
      "  - {type: heeling_moment, value: {type: step, time: 5.0, value: 2.0e6}}\n", controller,
      duration, output, cargo);
}

// the controlled run, the one with every controller off, and compare's result
struct Both {
  Scenario scenario, free_scenario;
  ScenarioModel model, free_model;
  SimulationResult result, free_result;
  ComparisonResult comparison;
};

Both runBothOf(Scenario scenario) {
  Both both;
  both.scenario = std::move(scenario);
  both.free_scenario = both.scenario;
  both.free_scenario.controllers.clear();
  both.model = buildScenarioModel(both.scenario);
  both.free_model = buildScenarioModel(both.free_scenario);
  ShipSystem ship(both.model.vessel), free_ship(both.free_model.vessel);
  both.result = simulate(ship, both.model.options);
  both.free_result = simulate(free_ship, both.free_model.options);
  both.comparison = compareWithModels(both.scenario, both.model, both.result.rows);
  addControlComparison(both.comparison, both.scenario, both.model, both.result, both.free_scenario,
                       both.free_model, both.free_result);
  return both;
}

Both runBoth(const std::string& text) {
  return runBothOf(readScenarioFromString(text, "compare_control.yaml"));
}

double heelDeg(const OutputRow& row) { return radToDeg(row.eta[kRoll]); }

bool hasColumn(const CsvTable& table, const std::string& name) {
  const std::vector<std::string>& columns = table.getColumns();
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

// the metric of model against the run `against` in channel and window (null when missing)
const ErrorMetric* findMetric(const std::vector<ErrorMetric>& metrics, const std::string& model,
                              const std::string& against, const std::string& channel,
                              const std::string& window) {
  for (const ErrorMetric& m : metrics) {
    if (m.model == model && m.against == against && m.channel == channel && m.window == window)
      return &m;
  }
  return nullptr;
}

// time with |heel| > band counted row by row (each row stands for one output interval):
// differs from the linear join by at most one interval per crossing of the band
double rowsOutside(const std::vector<OutputRow>& rows, double band, double dt, int* crossings) {
  double time = 0.0;
  *crossings = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    const bool out = std::abs(heelDeg(rows[i])) > band;
    if (out != (std::abs(heelDeg(rows[i - 1])) > band)) ++*crossings;
    if (out) time += dt;
  }
  return time;
}

const std::string kOnOff =
    "  - name: anti_heel\n"
    "    signal: roll_deg\n"
    "    law: {type: on_off, deadband: 0.1, hysteresis: 0.05}\n"
    "    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: 0.5}\n"
    "    sample_period: 0.5\n";

// on/off pump (0.5 m^3/s, band 0.1 deg) against the same barge without it over 150 s
TEST(ControlComparison, OnOffFiguresMatchTheRowsOfBothRuns) {
  const double dt = 0.5;
  const Both both = runBoth(scenarioText(kOnOff, 150.0, dt));
  ASSERT_EQ(both.result.stop_reason, StopReason::kCompleted) << both.result.stop_message;
  ASSERT_EQ(both.free_result.stop_reason, StopReason::kCompleted);
  ASSERT_TRUE(both.comparison.control.has_value());
  const ControlComparison& control = *both.comparison.control;
  ASSERT_EQ(control.figures.size(), 1u);
  const ControlFigures& f = control.figures[0];
  EXPECT_EQ(f.band, 0.1);  // the deadband
  const std::vector<OutputRow>& rows = both.result.rows;
  const std::vector<OutputRow>& free_rows = both.free_result.rows;

  // peak and final heel, each run from its own rows
  const auto expectPeakAndFinal = [](const ControlRunFigures& figures,
                                     const std::vector<OutputRow>& run) {
    const auto peak = std::max_element(run.begin(), run.end(), [](const auto& a, const auto& b) {
      return std::abs(heelDeg(a)) < std::abs(heelDeg(b));
    });
    EXPECT_DOUBLE_EQ(figures.peak.value, heelDeg(*peak));
    EXPECT_DOUBLE_EQ(figures.peak.time, peak->time);
    EXPECT_DOUBLE_EQ(figures.final_value, heelDeg(run.back()));
  };
  expectPeakAndFinal(f.controlled, rows);
  expectPeakAndFinal(f.uncontrolled, free_rows);
  // without control the barge settles at the static heel M / C44 (positive: starboard down);
  // 145 s after the step leave e^(-zeta omega_n 145) ~ 1e-3 of the transient, and the heel of
  // 0.35 deg keeps GZ within 1e-4 of GM sin(phi) (wall-sided): 1 % holds both
  const Barge b;
  const double static_heel = radToDeg(kMoment / b.C44);
  EXPECT_NEAR(f.uncontrolled.final_value, static_heel, 0.01 * static_heel);
  EXPECT_EQ(f.uncontrolled.max_flow, 0.0);
  EXPECT_EQ(f.uncontrolled.water_moved, 0.0);

  // the pump from the port tank's volume at the rows: samples and rows share the 0.5 s grid,
  // so the flow is constant over each interval and |dV| / dt is the flow
  double moved = 0.0, max_rate = 0.0;
  for (size_t i = 1; i < rows.size(); ++i) {
    const double dv = both.model.plan->getTankVolume(0, rows[i].time) -
                      both.model.plan->getTankVolume(0, rows[i - 1].time);
    moved += std::abs(dv);
    max_rate = std::max(max_rate, std::abs(dv) / (rows[i].time - rows[i - 1].time));
  }
  EXPECT_NEAR(f.controlled.water_moved, moved, 1e-9 * moved);
  EXPECT_NEAR(f.controlled.max_flow, max_rate, 1e-9);
  EXPECT_NEAR(f.controlled.max_flow, 0.5, 1e-12);  // on/off runs at full flow
  // the water moved to port balances the moment: rho g l V = M within the band's slack
  // (0.1 deg of heel is C44 0.1 pi / 180 = 5.8e5 N m, about 30 % of M)
  const double balance = kMoment / (kRho * kG * kLever);
  EXPECT_GT(moved, 0.6 * balance);

  // time outside the band: counted row by row, within one interval per crossing
  int crossings = 0;
  const double counted = rowsOutside(rows, f.band, dt, &crossings);
  EXPECT_NEAR(f.controlled.time_outside, counted, (crossings + 1) * dt);
  const double free_counted = rowsOutside(free_rows, f.band, dt, &crossings);
  EXPECT_NEAR(f.uncontrolled.time_outside, free_counted, (crossings + 1) * dt);
  EXPECT_GT(f.uncontrolled.time_outside, 130.0);  // out of the band from soon after the step
  EXPECT_LT(f.controlled.time_outside, 0.5 * f.uncontrolled.time_outside);

  // the uncontrolled motions beside the controlled run, and model B says why it is not drawn
  ASSERT_EQ(control.uncontrolled.size(), rows.size());
  for (size_t i = 0; i < rows.size(); i += 37)
    EXPECT_DOUBLE_EQ(control.uncontrolled[i][0], free_rows[i].eta[kRoll]);
  EXPECT_NE(control.closed_loop.error.find("on/off"), std::string::npos)
      << control.closed_loop.error;
  const CsvTable table = makeComparisonTable(both.comparison);
  EXPECT_TRUE(hasColumn(table, "roll_uncontrolled_deg"));
  EXPECT_FALSE(hasColumn(table, "roll_closed_loop_deg"));
}

// a PI law (Kp = 200 m^3/s/rad, Ki = 10 m^3/s/(rad s), sampled at 0.1 s, pump never at its
// limit): compare's model B of the closed loop is the loop built from the box formulas, and
// follows the simulation within 1 % of the peak heel (below 1 deg: linear restoring)
TEST(ControlComparison, ClosedLoopModelBIsTheLoopOfTheBoxFormulas) {
  const double kp = 200.0, ki = 10.0;  // per rad
  const std::string pi =
      "  - name: anti_heel\n"
      "    signal: roll_deg\n"
      "    law: {type: pid, kp: " +
      std::to_string(kp * kPi / 180.0) + ", ki: " + std::to_string(ki * kPi / 180.0) +
      "}\n"
      "    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: "
      "100.0}\n"
      "    sample_period: 0.1\n";
  const Both both = runBoth(scenarioText(pi, 60.0, 0.5));
  ASSERT_EQ(both.result.stop_reason, StopReason::kCompleted) << both.result.stop_message;
  const ControlComparison& control = *both.comparison.control;
  ASSERT_EQ(control.closed_loop.error, "");
  ASSERT_EQ(control.closed_loop_channel, 0);
  const Barge b;
  ClosedLoopParameters loop;
  loop.inertia = b.I;
  loop.damping = kB44;
  loop.stiffness = b.C44;
  loop.water_moment = kRho * kG * kLever;
  loop.kp = kp;
  loop.ki = ki;
  loop.sample_period = 0.1;
  const std::vector<double> hand =
      solveClosedLoop(loop, *makeStep(kStepTime, kMoment), both.comparison.time);
  double peak = 0.0;
  for (const double x : hand) peak = std::max(peak, std::abs(x));
  EXPECT_LT(radToDeg(peak), 1.0);
  ASSERT_EQ(control.closed_loop.motion.size(), hand.size());
  for (size_t i = 0; i < hand.size(); ++i) {
    const double t = both.comparison.time[i];
    // the box formulas and the code's hydrostatic table agree to ~1e-6 in C44 and I
    EXPECT_NEAR(control.closed_loop.motion[i][0], hand[i], 1e-3 * peak) << "t = " << t;
    EXPECT_NEAR(both.comparison.simulation[i][0], hand[i], 0.01 * peak) << "t = " << t;
  }
  const CsvTable table = makeComparisonTable(both.comparison);
  EXPECT_TRUE(hasColumn(table, "roll_closed_loop_deg"));
}

// the same PI law while a 1000 t block is placed on deck at 20 s, 0.3 m to starboard of the
// centreline (KG 12 m): the mass, the roll inertia and GM_T (3.2 m -> 2.3 m) change mid-run
// and model B of the closed loop, its coefficients rebuilt at the event with the state
// carried across, follows the simulation within 1 % of the peak heel (below 2 deg)
TEST(ControlComparison, ClosedLoopModelBFollowsTheRunAcrossACargoEvent) {
  const std::string pi =
      "  - name: anti_heel\n"
      "    signal: roll_deg\n"
      "    law: {type: pid, kp: 3.4907, ki: 0.17453}\n"
      "    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: 100.0}\n"
      "    sample_period: 0.1\n";
  const std::string block =
      "cargo:\n"
      "  - {name: block, mass: 1.0e6, size: [10.0, 10.0, 4.0], centre_of_gravity: [0.0, -0.3, "
      "12.0], load: {time: 20.0, duration: 0.0}}\n";
  // heave damped near critical (zeta 0.7): the sinkage of 0.49 m at the event settles within
  // seconds instead of modulating GM_T (by about 0.6 m per m of draft) for the rest of the run
  std::string text = scenarioText(pi, 60.0, 0.5, block);
  const std::string roll_damping = "damping: {linear: {roll: " + std::to_string(kB44);
  text.replace(text.find(roll_damping), roll_damping.size(), roll_damping + ", heave: 2.0e7");
  const Both both = runBoth(text);
  ASSERT_EQ(both.result.stop_reason, StopReason::kCompleted) << both.result.stop_message;
  const ControlComparison& control = *both.comparison.control;
  ASSERT_EQ(control.closed_loop.error, "");
  ASSERT_EQ(control.closed_loop.motion.size(), both.comparison.time.size());
  double peak = 0.0, peak_after = 0.0;
  for (size_t i = 0; i < both.comparison.time.size(); ++i) {
    peak = std::max(peak, std::abs(both.comparison.simulation[i][0]));
    if (both.comparison.time[i] > 20.0)
      peak_after = std::max(peak_after, std::abs(both.comparison.simulation[i][0]));
  }
  EXPECT_LT(radToDeg(peak), 2.0);     // the range of the linear loop
  EXPECT_GT(peak_after, 0.5 * peak);  // the block's moment heels the barge again
  for (size_t i = 0; i < both.comparison.time.size(); ++i) {
    EXPECT_NEAR(control.closed_loop.motion[i][0], both.comparison.simulation[i][0], 0.01 * peak)
        << "t = " << both.comparison.time[i];
  }
}

// the same PI law on a pump of 0.01 m^3/s: the command saturates, the loop is nonlinear and
// model B of the closed loop is not drawn
TEST(ControlComparison, ASaturatedLoopHasNoClosedLoopModel) {
  const std::string pi =
      "  - name: anti_heel\n"
      "    signal: roll_deg\n"
      "    law: {type: pid, kp: 3.0, ki: 0.2}\n"
      "    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: 0.01}\n"
      "    sample_period: 0.1\n";
  const Both both = runBoth(scenarioText(pi, 15.0, 0.5));
  const ControlComparison& control = *both.comparison.control;
  EXPECT_NE(control.closed_loop.error.find("limited from t = 5"), std::string::npos)
      << control.closed_loop.error;
  EXPECT_TRUE(control.closed_loop.motion.empty());
  EXPECT_NEAR(control.figures[0].controlled.max_flow, 0.01, 1e-15);
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// `shipmotion compare` of a scenario with a controller and no analytical models: the
// uncontrolled columns in comparison.csv, the figures in summary.json, the report's table
TEST(ControlComparison, CompareWritesTheUncontrolledRunAndTheTable) {
  const std::filesystem::path dir = testing::freshTestDir("compare_control");
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "on_off.yaml";
  std::ofstream(file) << scenarioText(kOnOff, 30.0, 0.5) << "compare: [linear]\n";
  const auto r = testing::cli({"compare", file.string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = readText(dir / "out" / "comparison.csv");
  EXPECT_NE(csv.find("roll_uncontrolled_deg"), std::string::npos);
  const std::string summary = readText(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"time_outside_band_s\""), std::string::npos);
  EXPECT_NE(summary.find("on/off law is nonlinear"), std::string::npos);
  const std::string report = readText(dir / "out" / "report.html");
  EXPECT_NE(report.find("Control: with and without"), std::string::npos);
  EXPECT_NE(report.find("uncontrolled run (model C)"), std::string::npos);
  // the report says which run each model is measured against: the open-loop models against
  // the run without control, the closed loop against the run with control
  EXPECT_NE(report.find("measures them against the run without control"), std::string::npos);
  EXPECT_NE(report.find("<td>run without control</td>"), std::string::npos);
  EXPECT_EQ(report.find("<td>simulation (model C)</td>"), std::string::npos);
  EXPECT_NE(summary.find("\"against\": \"uncontrolled_run\""), std::string::npos);
}

// scenarios/paper_fig4_pi.yaml, the paper's Fig. 4 case with a PI anti-heeling pump: model
// A, without restoring, grows as sum M_n (t - t_n)^2 / (2 I) (the heeling moment from 0 s,
// the 50 t item's 4.905e6 N m from 0.5 s), while the controlled roll stays bounded, decays,
// and follows model B of the closed loop
TEST(ControlComparison, PaperFig4WithPiStaysBoundedWhereModelAGrows) {
  const Both both = runBothOf(readScenario(SHIPMOTION_SOURCE_DIR "/scenarios/paper_fig4_pi.yaml"));
  ASSERT_EQ(both.result.stop_reason, StopReason::kCompleted) << both.result.stop_message;
  const ComparisonResult& c = both.comparison;
  const auto paper = std::find_if(c.models.begin(), c.models.end(),
                                  [](const ModelRun& m) { return m.name == "paper"; });
  ASSERT_NE(paper, c.models.end());
  ASSERT_EQ(paper->error, "");
  const size_t last = c.time.size() - 1, middle = last / 2;
  ASSERT_DOUBLE_EQ(c.time[last], 2 * c.time[middle]);
  const double a_end = paper->motion[last][0], a_middle = paper->motion[middle][0];
  const auto growth = [](double t) {
    return 5.0e5 * t * t + 50000.0 * 9.81 * 10.0 * (t - 0.5) * (t - 0.5);
  };
  // t^2: no restoring (the item's lever from G is 10 m; the moment of its weight only)
  EXPECT_NEAR(a_end / a_middle, growth(c.time[last]) / growth(c.time[middle]), 1e-6);
  double first_half = 0.0, second_half = 0.0;
  for (size_t i = 0; i <= last; ++i)
    (i <= middle ? first_half : second_half) =
        std::max(i <= middle ? first_half : second_half, std::abs(c.simulation[i][0]));
  EXPECT_GT(first_half, 0.0);
  EXPECT_LT(second_half, 0.5 * first_half);  // bounded and decaying
  EXPECT_GT(std::abs(a_end), 100.0 * first_half);
  // the run without control settles at its static heel instead; the PI loop (slowest pole
  // near -0.02 1/s) has brought the heel back well below it
  EXPECT_LT(std::abs(c.simulation[last][0]), 0.2 * std::abs(c.control->uncontrolled[last][0]))
      << c.simulation[last][0] << " vs " << c.control->uncontrolled[last][0];
  // model B of the closed loop holds here (a PI law never at its limit, small heel)
  ASSERT_EQ(c.control->closed_loop.error, "");
  // and the report says which model holds where: A at early times only, the closed loop's B
  // while the command stays within its limits
  EXPECT_NE(paper->validity.find("holds at early times"), std::string::npos) << paper->validity;
  EXPECT_NE(c.control->closed_loop.validity.find("holds for small heel"), std::string::npos)
      << c.control->closed_loop.validity;
  for (size_t i = 0; i <= last; ++i)
    EXPECT_NEAR(c.control->closed_loop.motion[i][0], c.simulation[i][0], 0.05 * first_half)
        << "t = " << c.time[i];
  // and its error metric is against the run with control, the one it models: the same bound
  const ErrorMetric* loop =
      findMetric(c.control->metrics, "closed_loop", "controlled_run", "roll_deg", "whole_run");
  ASSERT_NE(loop, nullptr);
  EXPECT_LT(loop->max_abs, radToDeg(0.05 * first_half));
  EXPECT_NEAR(loop->sim_max_abs, radToDeg(first_half), 1e-9);
  // model A, open loop, against the run without control
  EXPECT_NE(findMetric(c.control->metrics, "paper", "uncontrolled_run", "roll_deg", "whole_run"),
            nullptr);
}

// scenarios/anti_heeling.yaml, the README tour's control case: a 150 t module lifted onto the
// port side by the barge's own crane, an on/off pump (1.5 m^3/s, band 0.3 deg) between wing
// tanks at y = +-8 m (20 x 4 m plan, floors at z = 0). Both runs end at the exact static
// equilibrium of the box with the module and the tanks' water as point weights
// (tests/support/box_equilibrium.h): the run without control with 200 m^3 in each tank, the
// run with control with the water the pump left. 250 s after the lift leave e^-20 of the
// roll transient (damping ratio 0.1); the closed form leaves out the tanks' free surface,
// 0.6 % of GM_T (the loading table's solid and fluid GM_T): 1 % of the uncontrolled heel, and
// 0.005 deg of the controlled 0.15 deg. The pump switches on once and off once, and moves its
// full flow times the time it runs.
TEST(ControlComparison, AntiHeelingScenarioOfTheReadmeTourEndsAtItsStaticHeels) {
  const Both both = runBothOf(readScenario(SHIPMOTION_SOURCE_DIR "/scenarios/anti_heeling.yaml"));
  ASSERT_EQ(both.result.stop_reason, StopReason::kCompleted) << both.result.stop_message;
  ASSERT_EQ(both.free_result.stop_reason, StopReason::kCompleted);
  testing::BoxBarge box;
  box.KG = 5.5;
  box.T = 9.0e6 / (box.rho * box.L * box.B);  // the lightship as the box's own mass
  const auto staticHeelDeg = [&](double port, double stbd) {
    return radToDeg(testing::boxEquilibrium(box, {{150000.0, Vector3(0.0, 7.0, 12.0)},
                                                  {1025.0 * port, Vector3(0.0, 8.0, port / 160)},
                                                  {1025.0 * stbd, Vector3(0.0, -8.0, stbd / 160)}})
                        .roll);
  };
  const double free_final = heelDeg(both.free_result.rows.back());
  const double free_static = staticHeelDeg(200.0, 200.0);
  EXPECT_LT(free_static, -1.0);  // to port
  EXPECT_NEAR(free_final, free_static, 0.01 * std::abs(free_static));
  const CargoPlan& plan = *both.model.plan;
  const double port = plan.getTankVolume(0, 300.0), stbd = plan.getTankVolume(1, 300.0);
  EXPECT_NEAR(port + stbd, 400.0, 1e-9);
  EXPECT_NEAR(heelDeg(both.result.rows.back()), staticHeelDeg(port, stbd), 0.005);
  // the command on the 0.5 s grid of the samples and rows: one switch on, one off
  int switches = 0;
  double running = 0.0;
  const std::vector<OutputRow>& rows = both.result.rows;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].control.at(2) != rows[i - 1].control.at(2)) ++switches;
    if (rows[i - 1].control.at(2) != 0.0) running += rows[i].time - rows[i - 1].time;
  }
  EXPECT_EQ(switches, 2);
  const ControlFigures& f = both.comparison.control->figures.at(0);
  EXPECT_NEAR(f.controlled.water_moved, 1.5 * running, 1e-9);
  EXPECT_NEAR(200.0 - port, 1.5 * running, 1e-9);  // out of the port tank
  EXPECT_NEAR(f.controlled.final_value, heelDeg(rows.back()), 1e-12);
  EXPECT_LT(std::abs(f.controlled.final_value), 0.3);  // inside the band
}

// a point mass with its own roll inertia about its centroid (kg m^2), in B
struct RollMass {
  double mass, y, z, own;
};

// scenarios/anti_heeling.yaml: model B, open loop (the pump left out), against the run
// without control, the run it models. The bounds from the box formulas (PHYSICS.md section
// 4), with the lightship as the box's own mass at KG 5.5, the 200 m^3 of each wing tank at
// y = +-8 m, z = 1.25 m, and the 150 t module at y = 7, z = 12 m, whose whole weight is on
// the hull from the lift-off at 20 s (a step of moment M = m g 7 m):
// - settled (the last 50 %): model B's static heel M / (g Delta' GM') against the exact
//   static heel of the box (wall-sided, tests/support/box_equilibrium.h), plus the free
//   surface of the tanks that the simulation's water has and the point weights have not
//   (0.6 % of GM_T, the loading table's solid and fluid GM_T), plus what is left of the
//   transient after 130 s, e^(-zeta w_n 130 s);
// - the whole run: while the module is handed over (20 - 50 s) model B may hold the
//   coefficients of t = 0 while the simulation carries the module's mass from the lift-off:
//   to first order in the differences of the two damped oscillators after the step, the
//   static heels differ by dphi (at most twice that with the transient) and the phases by
//   (dw / w + dzeta / zeta) w t, whose largest effect phi_st t e^(-zeta w t) is phi_st /
//   (e zeta); plus the wall-sided stiffening (BM' tan^2 / 2 + tan^2 / 3 of the heel, relative)
//   and the free surface at the peak heel. Measured against the run with control instead, the
//   error is the pump's work, about the whole static heel (1.4 deg), far outside both.
TEST(ControlComparison, OpenLoopModelBOfTheAntiHeelingLiftFollowsTheUncontrolledRun) {
  const Both both = runBothOf(readScenario(SHIPMOTION_SOURCE_DIR "/scenarios/anti_heeling.yaml"));
  ASSERT_EQ(both.free_result.stop_reason, StopReason::kCompleted);
  const ControlComparison& control = *both.comparison.control;
  const ErrorMetric* settled =
      findMetric(control.metrics, "linear", "uncontrolled_run", "roll_deg", "last_50_percent");
  const ErrorMetric* whole =
      findMetric(control.metrics, "linear", "uncontrolled_run", "roll_deg", "whole_run");
  ASSERT_TRUE(settled && whole);
  // the open-loop metrics against the scenario's own run say so
  ASSERT_NE(
      findMetric(both.comparison.metrics, "linear", "controlled_run", "roll_deg", "whole_run"),
      nullptr);
  EXPECT_EQ(findMetric(control.metrics, "closed_loop", "controlled_run", "roll_deg", "whole_run"),
            nullptr);  // the on/off law: no closed-loop model

  const double rho = 1025.0, g = 9.81, L = 100.0, B = 20.0, zeta = 0.1, A44 = 1.6e8;
  const double m_tank = rho * 200.0, m_module = 150000.0, moment = m_module * g * 7.0;
  const std::vector<RollMass> light_and_tanks = {
      {9.0e6, 0.0, 5.5, 9.0e6 * 7.0 * 7.0},
      {m_tank, 8.0, 1.25, m_tank * (4.0 * 4.0 + 2.5 * 2.5) / 12.0},
      {m_tank, -8.0, 1.25, m_tank * (4.0 * 4.0 + 2.5 * 2.5) / 12.0}};
  std::vector<RollMass> loaded = light_and_tanks;
  loaded.push_back({m_module, 7.0, 12.0, m_module * (6.0 * 6.0 + 4.0 * 4.0) / 12.0});
  struct Coefficients {
    double mass, GM, BM, C44, I;
  };
  const auto coefficients = [&](const std::vector<RollMass>& masses) {
    Coefficients c{0.0, 0.0, 0.0, 0.0, A44};
    double my = 0.0, mz = 0.0;
    for (const RollMass& m : masses) {
      c.mass += m.mass;
      my += m.mass * m.y;
      mz += m.mass * m.z;
    }
    const double y_G = my / c.mass, KG = mz / c.mass, T = c.mass / (rho * L * B);
    for (const RollMass& m : masses)
      c.I += m.own + m.mass * ((m.y - y_G) * (m.y - y_G) + (m.z - KG) * (m.z - KG));
    c.BM = B * B / (12.0 * T);
    c.GM = T / 2.0 + c.BM - KG;
    c.C44 = g * c.mass * c.GM;
    return c;
  };
  const Coefficients start = coefficients(light_and_tanks), end = coefficients(loaded);
  const double free_surface = 0.006;  // of GM_T
  // settled
  const double phi_b = moment / end.C44;  // model B after the module is fully on board, rad
  testing::BoxBarge box;
  box.KG = 5.5;
  box.T = 9.0e6 / (rho * L * B);
  const double phi_exact = -testing::boxEquilibrium(box, {{m_module, Vector3(0.0, 7.0, 12.0)},
                                                          {m_tank, Vector3(0.0, 8.0, 1.25)},
                                                          {m_tank, Vector3(0.0, -8.0, 1.25)}})
                                .roll;
  const double w_n = std::sqrt(end.C44 / end.I);
  const double transient = phi_b * std::exp(-zeta * w_n * 130.0);
  const double settled_bound =
      radToDeg(std::abs(phi_b - phi_exact) + free_surface * phi_exact + transient);
  EXPECT_LT(settled_bound, 0.02);  // the bound itself: model B holds there
  EXPECT_LT(settled->max_abs, settled_bound);
  // the whole run
  const double b44 = 2.0 * zeta * std::sqrt(start.C44 * start.I);
  const double zeta_end = b44 / (2.0 * std::sqrt(end.C44 * end.I));
  const double phi_start = moment / start.C44;
  const double dw = std::abs(std::sqrt(end.C44 / end.I) / std::sqrt(start.C44 / start.I) - 1.0);
  const double dzeta = std::abs(zeta_end / zeta - 1.0);
  const double peak = (1.0 + std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta))) * phi_b;
  const double stiffening = end.BM * std::tan(peak) * std::tan(peak) / (2.0 * end.GM) +
                            std::tan(peak) * std::tan(peak) / 3.0;
  const double whole_bound = radToDeg(2.01 * std::abs(phi_start - phi_b) +
                                      phi_start * (dw + dzeta) / (std::exp(1.0) * zeta) +
                                      (stiffening + free_surface) * peak);
  EXPECT_LT(whole_bound, 0.1 * radToDeg(peak));  // within 10 % of the peak heel
  EXPECT_LT(whole->max_abs, whole_bound);
  std::printf(
      "model B against the run without control: settled %.5f deg (bound %.5f), whole "
      "run %.4f deg (bound %.4f)\n",
      settled->max_abs, settled_bound, whole->max_abs, whole_bound);
  EXPECT_GT(whole->sim_max_abs, 0.9 * radToDeg(peak));  // measured against the run that heels
}

}  // namespace
}  // namespace shipmotion
