// ctest-labels: regression
// The public API (include/shipmotion/shipmotion.h): the same rows, summary and
// hydrostatics as the command, closed-form hydrostatics of the box barge, bad input with
// the command's exit-2 message, and the stepped run: a controller outside the scenario,
// sampling at the scenario controller's instants, reproduces that controller's run.
#include <gtest/gtest.h>
#include <shipmotion/shipmotion.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "src/app/commands.h"
#include "src/core/output_files.h"
#include "src/scenario/scenario_reader.h"
#include "tests/support/box_barge.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

using Rows = std::vector<std::vector<double>>;

// the box barge of tests/support/box_barge.h (T = 5 m, KG = 6 m) released at 3 deg heel
const char* const kBarge = R"(name: api-barge
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [8.0, 25.0, 26.0]
  damping: {linear: {heave: 2.0e6, pitch: 1.0e9}, roll_damping_ratio: 0.05}
simulation: {duration: 8.0, output_interval: 0.5, initial_offset: {roll_deg: 3.0}}
)";

size_t columnIndex(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  EXPECT_NE(it, columns.end()) << name;
  return static_cast<size_t>(it - columns.begin());
}

// the text without its "wall_time_s" line (run_info's timing)
std::string withoutWallTime(const std::string& text) {
  const size_t at = text.find("\"wall_time_s\"");
  if (at == std::string::npos) return text;
  const size_t begin = text.rfind('\n', at), end = text.find('\n', at);
  return text.substr(0, begin) + text.substr(end);
}

TEST(Api, VersionIsTheProjects) { EXPECT_EQ(api::version(), SHIPMOTION_VERSION); }

// the rows are those of the command's timeseries.csv, digit for digit (the CSV numbers
// read back as the same doubles), and the summary's keys those of summary.json
TEST(Api, RowsAreTheCommandsTimeseries) {
  const std::string dir = testing::freshTestDir("api_rows").string();
  const std::string path = dir + "/barge.yaml";
  writeFileAtomic(path, kBarge);
  RunOptions options;
  options.out_dir = dir + "/out";
  options.report = false;
  ASSERT_EQ(runScenario(readScenario(path), options).exit_code, kExitOk);
  const CsvTable csv = CsvTable::parse(readFile(options.out_dir + "/timeseries.csv"), "csv");

  const api::RunResult result = api::simulate(api::Scenario::fromFile(path));
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.columns, csv.getColumns());
  ASSERT_EQ(result.rows.size(), csv.getRowCount());
  for (size_t r = 0; r < result.rows.size(); ++r)
    for (size_t c = 0; c < result.columns.size(); ++c)
      EXPECT_EQ(formatCsvNumber(result.rows[r][c]), csv.getRow(r)[c]) << result.columns[c];
  // summary.json's text but for the run's wall time
  EXPECT_EQ(withoutWallTime(result.summary_json),
            withoutWallTime(readFile(options.out_dir + "/summary.json")));
}

TEST(Api, ObserverSeesEveryRowAndCanStop) {
  const api::Scenario scenario = api::Scenario::fromYaml(kBarge);
  size_t seen = 0;
  const api::RunResult all = api::simulate(scenario, [&](const std::vector<double>& row) {
    EXPECT_DOUBLE_EQ(row[0], 0.5 * static_cast<double>(seen));  // time_s every 0.5 s
    ++seen;
    return true;
  });
  EXPECT_EQ(seen, all.rows.size());
  EXPECT_EQ(all.rows.size(), 17u);  // 0, 0.5, ..., 8 s
  const api::RunResult stopped =
      api::simulate(scenario, [](const std::vector<double>& row) { return row[0] < 2.0; });
  EXPECT_EQ(stopped.exit_code, 130);
  EXPECT_EQ(stopped.rows.size(), 5u);  // 0 .. 2 s: the row at 2 s said stop
  EXPECT_NE(stopped.summary_json.find("\"complete\": false"), std::string::npos);
}

// KG 12 m: GM_T < 0 and no angle of loll below the deck edge, so from 5 deg the barge
// falls over; the run stops where the heel crosses 30 deg (found by bisection inside the
// step), and that last row, which the observer is not shown, is in the result
TEST(Api, APhysicalStopKeepsItsLastRow) {
  std::string text = kBarge;
  text.replace(text.find("centre_of_gravity: [0.0, 0.0, 6.0]"), 34,
               "centre_of_gravity: [0.0, 0.0, 12.0]");
  text.replace(text.find("simulation: {"), 13, "simulation: {capsize_heel_deg: 30.0, ");
  text.replace(text.find("duration: 8.0"), 13, "duration: 120.0");
  // a roll damping ratio needs GM_T > 0
  text.replace(text.find(", roll_damping_ratio: 0.05"), 26, "");
  size_t seen = 0;
  const api::RunResult result = api::simulate(api::Scenario::fromYaml(text), [&](const auto&) {
    ++seen;
    return true;
  });
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_NE(result.stop_message.find("capsized"), std::string::npos) << result.stop_message;
  ASSERT_EQ(result.rows.size(), seen + 1);
  const size_t roll = columnIndex(result.columns, "roll_deg");
  EXPECT_NEAR(std::abs(result.rows.back()[roll]), 30.0, 1e-6);
  EXPECT_NE(result.summary_json.find("\"stop_reason\": \"capsize\""), std::string::npos);
}

// the box barge's closed forms: V = m / rho, T = V / (L B), GM_T = T/2 + B^2/(12 T) - KG
TEST(Api, HydrostaticsOfTheBoxBargeInClosedForm) {
  const testing::BoxBarge barge;
  const std::string json = api::computeHydrostaticsJson(api::Scenario::fromYaml(kBarge));
  const auto number = [&](const std::string& key) {
    const size_t at = json.find("\"" + key + "\": ");
    EXPECT_NE(at, std::string::npos) << key;
    return std::stod(json.substr(at + key.size() + 4));
  };
  // the equilibrium is solved to far below these tolerances (1e-9 m on the draft)
  EXPECT_NEAR(number("displacement_m3"), barge.volume(), 1e-6 * barge.volume());
  EXPECT_NEAR(number("draft_m"), barge.T, 1e-8);
  EXPECT_NEAR(number("gm_t_m"), barge.GM_T(), 1e-8);
  EXPECT_NEAR(number("gm_l_m"), barge.GM_L(), 1e-6);
}

TEST(Api, HydrostaticsAreTheCommandsFile) {
  const std::string dir = testing::freshTestDir("api_hydrostatics").string();
  writeFileAtomic(dir + "/barge.yaml", kBarge);
  const testing::CliResult command =
      testing::cli({"hydrostatics", dir + "/barge.yaml", "--out", dir + "/out"});
  ASSERT_EQ(command.code, kExitOk) << command.err;
  EXPECT_EQ(api::computeHydrostaticsJson(api::Scenario::fromFile(dir + "/barge.yaml")),
            readFile(dir + "/out/hydrostatics.json"));
}

// with a ship's crane lift, lifting_criteria too (the API once left it out)
TEST(Api, HydrostaticsWithLiftsAreTheCommandsFile) {
  const std::string dir = testing::freshTestDir("api_hydrostatics_lift").string();
  const std::string scenario = SHIPMOTION_SOURCE_DIR "/scenarios/heavy_lift.yaml";
  const testing::CliResult command = testing::cli({"hydrostatics", scenario, "--out", dir});
  ASSERT_EQ(command.code, kExitOk) << command.err;
  const std::string json = api::computeHydrostaticsJson(api::Scenario::fromFile(scenario));
  EXPECT_NE(json.find("\"lifting_criteria\": ["), std::string::npos);
  EXPECT_EQ(json, readFile(dir + "/hydrostatics.json"));
}

TEST(Api, BadInputThrowsTheCommandsExit2Message) {
  const std::string dir = testing::freshTestDir("api_bad").string();
  std::string text = kBarge;
  text.replace(text.find("mass: 1.025e7"), 13, "mass: -5.0");
  writeFileAtomic(dir + "/bad.yaml", text);
  const testing::CliResult command = testing::cli({"run", dir + "/bad.yaml", "--out", dir + "/o"});
  ASSERT_EQ(command.code, kExitBadInput);
  try {
    api::Scenario::fromFile(dir + "/bad.yaml");
    FAIL() << "no InputError";
  } catch (const api::InputError& error) {
    EXPECT_EQ(command.err, std::string("shipmotion run: error: ") + error.what() + "\n");
    EXPECT_NE(std::string(error.what()).find("bad.yaml:4:"), std::string::npos) << error.what();
  }
  EXPECT_THROW(api::Scenario::fromYaml("name: x\nvessel: 3\n"), api::InputError);
  EXPECT_THROW(api::Scenario::fromFile(dir + "/missing.yaml"), api::InputError);
}

// the anti-heeling PID of a moment actuator, in the scenario or outside it (law external)
std::string controlled(const std::string& law) {
  return R"(name: api-pid
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [8.0, 25.0, 26.0]
  damping: {linear: {heave: 2.0e6, pitch: 1.0e9}, roll_damping_ratio: 0.02}
# no tank and no cargo: the first sample then reads a state nothing had realized (exit 4,
# "State Cache entry was out of date", before control_sampling realized it)
controllers:
  - name: fin
    signal: roll_deg
    setpoint: 0.5
    law: )" +
         law + R"(
    actuator: {type: moment, axis: roll, max_moment: 1.0e9}
    sample_period: 0.1
simulation: {duration: 6.0, output_interval: 0.25, initial_offset: {roll_deg: 4.0}}
)";
}
constexpr double kKp = 2.0e6, kKi = 4.0e5, kKd = 1.0e6;  // N m per deg, per deg s, per deg/s
constexpr double kSample = 0.1;                          // s

// stepLaw's PID (src/simulation/controller.cpp) written again: rectangle-rule integral,
// backward-difference derivative (none at the first sample); the limit is never reached
struct Pid {
  double integral = 0.0, last_error = 0.0;
  bool first = true;
  double step(double measured, double setpoint) {
    const double e = setpoint - measured;
    integral = integral + kKi * e * kSample;
    const double derivative = first ? 0.0 : kKd * (e - last_error) / kSample;
    first = false;
    last_error = e;
    return kKp * e + integral + derivative;
  }
};

Rows runOutside(const std::string& law_text, double* max_command) {
  api::Simulation sim(api::Scenario::fromYaml(controlled(law_text)));
  const size_t roll = columnIndex(sim.getColumns(), "roll_deg");
  Pid pid;
  *max_command = 0.0;
  while (!sim.isFinished()) {
    const api::State state = sim.getState();
    const double command = pid.step(state.values[roll], 0.5);
    *max_command = std::max(*max_command, std::abs(command));
    sim.setInput("fin", command);
    sim.advance(kSample);
  }
  EXPECT_EQ(sim.getResult().exit_code, 0);
  return sim.getRows();
}

TEST(Api, OutsideControllerReproducesTheScenariosPid) {
  const std::string pid_law = "{type: pid, kp: 2.0e6, ki: 4.0e5, kd: 1.0e6}";
  const api::RunResult inside = api::simulate(api::Scenario::fromYaml(controlled(pid_law)));
  double max_command = 0.0;
  const Rows outside = runOutside("{type: external}", &max_command);
  ASSERT_EQ(inside.exit_code, 0);
  ASSERT_EQ(outside.size(), inside.rows.size());
  EXPECT_GT(max_command, 1e6);  // the controller did work ...
  EXPECT_LT(max_command, 1e9);  // ... without reaching the limit (no anti-windup to mirror)
  // the same commands at the same instants, the integrator restarted at the same instants:
  // the runs agree to rounding; 1e-9 of each column's range is the issue's bound
  for (size_t c = 0; c < inside.columns.size(); ++c) {
    double range = 0.0;
    for (const auto& row : inside.rows) range = std::max(range, std::abs(row[c]));
    for (size_t r = 0; r < outside.size(); ++r)
      EXPECT_NEAR(outside[r][c], inside.rows[r][c], 1e-9 * std::max(range, 1e-300))
          << inside.columns[c] << " at t = " << inside.rows[r][0];
  }
  // and the controller moved the heel from 4 deg towards its 0.5 deg setpoint
  const size_t roll = columnIndex(inside.columns, "roll_deg");
  EXPECT_LT(std::abs(inside.rows.back()[roll] - 0.5), 1.0);
}

TEST(Api, SteppedRunsAreDeterministicAndPauseOnTheGrid) {
  double max_a = 0.0, max_b = 0.0;
  const Rows a = runOutside("{type: external}", &max_a);
  const Rows b = runOutside("{type: external}", &max_b);
  EXPECT_EQ(a, b);
  api::Simulation sim(api::Scenario::fromYaml(controlled("{type: external}")));
  EXPECT_EQ(sim.getTime(), 0.0);
  for (int n = 1; n <= 30; ++n) {
    sim.advance(kSample);
    EXPECT_EQ(sim.getTime(), n * kSample);  // n T exactly, not a sum of rounded steps
  }
}

// a pump held at Q from t = 0 moves Q t of water from one tank to the other (the tanks'
// volumes are exact piecewise-linear functions of time)
TEST(Api, SetInputDrivesAPump) {
  const std::string text = R"(name: api-pump
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 9.0e6
  centre_of_gravity: [0.0, 0.0, 5.5]
  radii_of_gyration: [7.0, 25.0, 25.0]
  damping: {linear: {heave: 2.0e6, pitch: 1.0e9}, roll_damping_ratio: 0.1}
tanks:
  - {name: port, centre: [0.0, 8.0, 2.5], size: [20.0, 4.0, 5.0], initial_volume: 200.0}
  - {name: stbd, centre: [0.0, -8.0, 2.5], size: [20.0, 4.0, 5.0], initial_volume: 200.0}
controllers:
  - name: trim
    signal: roll_deg
    setpoint: 0.0
    law: {type: external}
    actuator: {name: pump, type: pump, from: port, to: stbd, max_flow: 1.5}
    sample_period: 0.5
simulation: {duration: 20.0, output_interval: 1.0}
)";
  api::Simulation sim(api::Scenario::fromYaml(text));
  sim.setInput("pump", 0.5);  // by the actuator's name, m^3/s
  sim.advance(10.0);
  const api::State state = sim.getState();
  EXPECT_DOUBLE_EQ(state.time, 10.0);
  EXPECT_NEAR(state.values[columnIndex(state.names, "tank_port_m3")], 200.0 - 5.0, 1e-9);
  EXPECT_NEAR(state.values[columnIndex(state.names, "tank_stbd_m3")], 200.0 + 5.0, 1e-9);
  // the weight moved to starboard (y < 0) heels the barge to starboard: roll > 0 is
  // starboard down (PHYSICS.md section 1)
  EXPECT_GT(state.eta[3], 0.0);
  try {
    sim.setInput("nothing", 1.0);
    ADD_FAILURE() << "no InputError";
  } catch (const api::InputError& error) {
    // names the scenario, the call and what there is to set
    EXPECT_EQ(std::string(error.what()),
              "<string>: set_input(nothing, 1): no controller or actuator named 'nothing'; the "
              "inputs: trim, pump");
  }
  EXPECT_THROW(sim.setInput("pump", std::nan("")), api::InputError);
  EXPECT_THROW(sim.advance(0.0), api::InputError);
  sim.advance(100.0);  // beyond the end: the run finishes
  EXPECT_TRUE(sim.isFinished());
  EXPECT_DOUBLE_EQ(sim.getTime(), 20.0);
  EXPECT_THROW(sim.advance(1.0), std::logic_error);
  EXPECT_EQ(sim.getResult().rows.size(), 21u);
}

TEST(Api, InputOfAScenarioControllerIsRefused) {
  api::Simulation sim(
      api::Scenario::fromYaml(controlled("{type: pid, kp: 1.0, ki: 0.0, kd: 0.0}")));
  EXPECT_THROW(sim.setInput("fin", 1.0), api::InputError);
  api::Simulation plain(api::Scenario::fromYaml(kBarge));
  EXPECT_THROW(plain.setInput("fin", 1.0), api::InputError);
}

TEST(Api, DestroyedWhilePausedEndsCleanly) {
  for (int i = 0; i < 3; ++i) {
    api::Simulation sim(api::Scenario::fromYaml(kBarge));
    sim.advance(1.0);
  }
}

}  // namespace
}  // namespace shipmotion
