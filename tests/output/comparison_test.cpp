// ctest-labels: analytic
// The simulation beside models A and B on a heeling-moment case of the PHYSICS.md box barge,
// and the models' inputs against hand-computed coefficients.
#include "src/output/comparison.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"

namespace shipmotion {
namespace {

// box L = 100, B = 20, D = 10, T = 5, KG = 6, k_xx = 7 m, A44 = 1.6e8 kg m^2, zeta = 0.05;
// a step heeling moment M0 = 5e6 N m at t = 0
const std::string kCase = R"(
name: heel-step
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9}
  damping:
    linear: {heave: 2.0e6, pitch: 1.0e9}
    roll_damping_ratio: 0.05
loads:
  - {type: heeling_moment, value: 5.0e6}
simulation: {duration: 80.0, output_interval: 0.05, accuracy: 1.0e-7}
compare: [paper, linear]
)";

struct CaseRun {
  Scenario scenario;
  ScenarioModel model;
  SimulationResult result;
  ComparisonResult comparison;
};

CaseRun runCase(const std::string& text) {
  CaseRun run{readScenarioFromString(text, "heel_step.yaml"), {}, {}, {}};
  run.model = buildScenarioModel(run.scenario);
  ShipSystem ship(run.model.vessel);
  run.result = simulate(ship, run.model.options);
  run.comparison = compareWithModels(run.scenario, run.model, run.result.rows);
  return run;
}

const double kC44 = 1025.0 * 9.81 * 10000.0 * (2.5 + 400.0 / 60.0 - 6.0);  // N m/rad
const double kI44 = 1.025e7 * 49.0 + 1.6e8;                                // kg m^2

TEST(Comparison, LinearModelCoefficientsFromTheHydrostaticTable) {
  const Scenario scenario = readScenarioFromString(kCase, "heel_step.yaml");
  const ScenarioModel model = buildScenarioModel(scenario);
  const LinearModelInput input = makeLinearModelInput(scenario, model);
  ASSERT_EQ(input.segments.size(), 1u);
  const LinearSegment& s = input.segments[0];
  EXPECT_NEAR(s.stiffness[kRoll], kC44, 1e-6 * kC44);
  EXPECT_NEAR(s.stiffness[kHeave], 1025.0 * 9.81 * 2000.0, 1e-3);
  EXPECT_NEAR(s.inertia[kRoll], kI44, 1e-6 * kI44);
  EXPECT_NEAR(s.damping[kRoll], 2.0 * 0.05 * std::sqrt(kC44 * kI44), 1.0);
  EXPECT_DOUBLE_EQ(input.forcing[kRoll]->value(3.0), 5.0e6);
  const PaperModelInput paper = makePaperModelInput(scenario, model);
  EXPECT_NEAR(paper.V, 10000.0, 1e-6);
  EXPECT_NEAR(paper.L_xx, 1.025e7 * 49.0, 1e-3);
  EXPECT_DOUBLE_EQ(paper.L_x, 1.6e8);
  EXPECT_DOUBLE_EQ(paper.x1, 0.0);
}

TEST(Comparison, HeelingMomentSimulationAgainstModelsAAndB) {
  const CaseRun run = runCase(kCase);
  ASSERT_EQ(run.result.stop_reason, StopReason::kCompleted);
  ASSERT_EQ(run.comparison.models.size(), 2u);
  const ModelRun& a = run.comparison.models[0];
  const ModelRun& b = run.comparison.models[1];
  ASSERT_TRUE(a.error.empty()) << a.error;
  ASSERT_TRUE(b.error.empty()) << b.error;
  const double phi_static = 5.0e6 / kC44;  // 0.0157 rad, 0.90 deg
  const double omega = std::sqrt(kC44 / kI44);
  // the natural periods the report's early-time window is made of: 2 pi sqrt(I / C)
  EXPECT_NEAR(run.comparison.natural_periods[0], 2.0 * kPi / omega, 1e-6);
  EXPECT_NEAR(run.comparison.natural_periods[2],
              2.0 * kPi * std::sqrt((1.025e7 + 1.0e7) / (1025.0 * 9.81 * 2000.0)), 1e-6);
  const auto& time = run.comparison.time;
  for (size_t i = 0; i < time.size(); ++i) {
    const double sim = run.comparison.simulation[i][0];
    // B after the transient (zeta omega t > 3, t > 12.5 s): the wall-sided GZ differs from
    // GM phi by BM phi^2 / 2 / GM ~ 3e-4 relative, and roll-heave coupling is second order;
    // 0.5% of the static heel is the stated tolerance
    if (time[i] > 30.0) {
      EXPECT_NEAR(b.motion[i][0], sim, 5e-3 * phi_static) << time[i];
    }
    // A at early time: the free body M0 t^2 / (2 I) overestimates by the restoring and the
    // damping, relative (omega t)^2 / 12 + 2 zeta omega t / 3 (series of the step response),
    // under 3% for t <= 0.5 s
    if (time[i] > 0.0 && time[i] <= 0.5) {
      const double free_body = 5.0e6 * time[i] * time[i] / (2.0 * kI44);
      EXPECT_NEAR(a.motion[i][0], free_body, 1e-9 * free_body) << time[i];
      const double bound = std::pow(omega * time[i], 2) / 12.0 + 2.0 * 0.05 * omega * time[i] / 3.0;
      EXPECT_NEAR(a.motion[i][0], sim, (bound + 0.005) * std::abs(sim)) << time[i];
    }
  }
  // the metrics say the same: B good over the last half, A good over the first 10 % only
  // when the run is short against the period (here it is not: A's whole-run error is huge)
  bool found = false;
  for (const ErrorMetric& m : run.comparison.metrics) {
    if (m.model == "linear" && m.channel == "roll_deg" && m.window == "last_50_percent") {
      EXPECT_LT(m.max_abs, 5e-3 * radToDeg(phi_static));
      EXPECT_GT(m.sim_max_abs, 0.9 * radToDeg(phi_static));
      found = true;
    }
    if (m.model == "paper" && m.channel == "roll_deg" && m.window == "whole_run") {
      EXPECT_GT(m.max_abs, 10.0 * radToDeg(phi_static));
    }
  }
  EXPECT_TRUE(found);
}

// a transfer of 120 m^3 between wing tanks at y = +2.5 m (low, bottom at the keel) and
// y = -2.5 m (high, bottom 5.5 m above it), both 20 x 4 x 4 m holding 160 m^3 at t = 0 (no
// heel): the water goes up to starboard, so KG rises and GM_T falls by 2.7 % while the
// moment of 120 m^3 over 5 m heels the barge 1.1 deg to starboard
const std::string kTransferCase = R"(
name: wing-transfer
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.0e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9}
  damping:
    linear: {heave: 4.0e6, pitch: 4.0e9}
    roll_damping_ratio: 0.2
tanks:
  - {name: low_port, centre: [0.0, 2.5, 2.0], size: [20.0, 4.0, 4.0], initial_volume: 160.0}
  - {name: high_stbd, centre: [0.0, -2.5, 7.5], size: [20.0, 4.0, 4.0], initial_volume: 160.0}
transfers:
  - {from: low_port, to: high_stbd, start: 20.0, volume: 120.0, flow_rate: 2.0}
simulation: {duration: 300.0, output_interval: 0.5, accuracy: 1.0e-8}
compare: [linear]
)";

TEST(Comparison, LinearModelAfterABallastTransferHasTheTankWaterOfThen) {
  // closed form at the end (PHYSICS.md 4, the water as solid blocks as in the dynamics):
  // Delta = 1e7 + 1025 * 320 kg; KG from the lightship and the water's centroids, the port
  // tank 40 m^3 deep 0.5 m (z 0.25 m), the starboard one 280 m^3 deep 3.5 m (z 7.25 m);
  // heel = rho_w v l / (Delta GM_T), l = 5 m
  const double rho = 1025.0, L = 100.0, B = 20.0;
  const double delta = 1.0e7 + rho * 320.0;
  const double T = delta / (rho * L * B);
  const double KG = (1.0e7 * 6.0 + rho * (40.0 * 0.25 + 280.0 * 7.25)) / delta;
  const double GM_T = T / 2 + B * B / (12 * T) - KG;
  const double heel = rho * 120.0 * 5.0 / (delta * GM_T);  // positive: starboard down
  // the initial condition's GM_T, to show the test tells the two apart
  const double KG0 = (1.0e7 * 6.0 + rho * (160.0 * 1.0 + 160.0 * 6.5)) / delta;
  const double GM_T0 = T / 2 + B * B / (12 * T) - KG0;
  ASSERT_GT(GM_T0 - GM_T, 0.02 * GM_T);

  const Scenario scenario = readScenarioFromString(kTransferCase, "wing_transfer.yaml");
  const ScenarioModel model = buildScenarioModel(scenario);
  const LinearModelInput input = makeLinearModelInput(scenario, model);
  // segments at t = 0 and at the transfer's start (20 s) and end (80 s)
  ASSERT_EQ(input.segments.size(), 3u);
  EXPECT_DOUBLE_EQ(input.segments[1].start, 20.0);
  EXPECT_DOUBLE_EQ(input.segments[2].start, 80.0);
  const double C44_end = 9.81 * delta * GM_T;
  // the table's C44 is the slope at the heeled equilibrium: d(GZ)/d(phi) of the wall-sided
  // box is GM + 1.5 BM phi^2 at small phi, 1.5 BM phi^2 / GM = 1.2e-3 relative here
  const double BM = B * B / (12 * T);
  const double phi2 = 1.5 * BM * heel * heel / GM_T;
  ASSERT_LT(phi2, 1.5e-3);
  EXPECT_NEAR(input.segments[2].stiffness[kRoll], C44_end, 2 * phi2 * C44_end);

  const CaseRun run = runCase(kTransferCase);
  ASSERT_EQ(run.result.stop_reason, StopReason::kCompleted) << run.result.stop_message;
  ASSERT_EQ(run.comparison.models.size(), 1u);
  const ModelRun& b = run.comparison.models[0];
  ASSERT_TRUE(b.error.empty()) << b.error;
  // at rest after the transfer (zeta 0.2, 220 s after its end): model B at the closed form
  // within its C44's O(phi^2), the simulation within the wall-sided correction
  // BM phi^2 / (2 GM) = 4e-4, and the two within the sum of both: 2 * phi2 at most 3e-3,
  // against the 2.7 % of a model B that keeps the GM_T of the tanks at t = 0
  const double sim = run.comparison.simulation.back()[0];
  const double linear = b.motion.back()[0];
  EXPECT_NEAR(linear, heel, 2 * phi2 * heel);
  EXPECT_NEAR(sim, heel, phi2 * heel);
  EXPECT_NEAR(linear, sim, 2 * phi2 * heel);
}

TEST(Comparison, TableHasSideBySideColumns) {
  ComparisonResult c;
  c.time = {0.0, 1.0};
  c.simulation = {Vector3(0.0, 0.0, 0.0), Vector3(degToRad(1.0), 0.0, 0.5)};
  ModelRun run;
  run.name = "linear";
  run.motion = {Vector3(0.0, 0.0, 0.0), Vector3(degToRad(1.5), 0.0, 0.25)};
  c.models.push_back(run);
  const CsvTable table = makeComparisonTable(c);
  const std::vector<std::string> expected = {
      "time_s",         "roll_sim_deg",       "roll_linear_deg",       "roll_linear_diff_deg",
      "pitch_sim_deg",  "pitch_linear_deg",   "pitch_linear_diff_deg", "heave_sim_m",
      "heave_linear_m", "heave_linear_diff_m"};
  EXPECT_EQ(table.getColumns(), expected);
  EXPECT_EQ(table.getRow(1)[3], "0.5");
  EXPECT_EQ(table.getRow(1)[9], "-0.25");
}

}  // namespace
}  // namespace shipmotion
