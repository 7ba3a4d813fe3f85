// ctest-labels: regression
// A lift end to end through the command: the documented columns, and bad lift input that
// exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <string>

#include "src/core/output_files.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

using testing::cli;

const char* kQuayLift = R"(name: quay-lift
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
cranes:
  - {name: deck_crane, pedestal: [0.0, 7.0, 12.0], boom_length: 25.0, slew_deg: 90.0, luff_deg: 45.0, mass: 0.0}
cargo:
  - name: module
    mass: 150000.0
    size: [8.0, 5.0, 4.0]
    centre_of_gravity: [0.0, 0.0, 12.0]
    lift: {crane: quay, hook: [0.0, 30.0, 30.0], wire_length: 12.0, wire_stiffness: 5.0e7, start: 1.0, duration: 2.0, release: 8.0}
simulation:
  duration: 10.0
  output_interval: 0.5
)";

std::string writeScenario(const std::string& name, const std::string& text) {
  const std::string file = (testing::testTempRoot() / (name + ".yaml")).string();
  writeFileAtomic(file, text);
  return file;
}

TEST(LiftCommand, RunWritesTheWireAndCraneColumns) {
  const std::string dir = testing::freshTestDir("lift_run").string();
  const auto r = cli({"run", writeScenario("lift_run", kQuayLift), "--out", dir, "--no-report"});
  ASSERT_EQ(r.code, 0) << r.err;
  const CsvTable table = CsvTable::parse(readFile(dir + "/timeseries.csv"), "timeseries.csv");
  const std::vector<std::string>& columns = table.getColumns();
  for (const char* column :
       {"module_wire_tension_N", "module_swing_deg", "module_offset_x_m", "module_offset_y_m",
        "module_wire_slack", "deck_crane_tip_x_m", "deck_crane_tip_y_m", "deck_crane_tip_z_m"}) {
    EXPECT_NE(std::find(columns.begin(), columns.end(), column), columns.end()) << column;
  }
  EXPECT_EQ(table.getRowCount(), 21u);
}

// a controller beside a hanging load: each sample's row carries every body's coordinates (the
// merge of lifts and controllers once sampled a row without the load's and crashed)
TEST(LiftCommand, AControllerRunsBesideAHangingLoad) {
  std::string text = kQuayLift;
  text.insert(text.find("simulation:"), R"(controllers:
  - name: watch
    signal: roll_deg
    setpoint: 0.0
    law: {type: pid, kp: 0.0}
    actuator: {type: moment, axis: roll, max_moment: 1.0}
    sample_period: 0.5
)");
  const std::string dir = testing::freshTestDir("lift_control").string();
  const auto r = cli({"run", writeScenario("lift_control", text), "--out", dir, "--no-report"});
  ASSERT_EQ(r.code, 0) << r.err;
  const CsvTable table = CsvTable::parse(readFile(dir + "/timeseries.csv"), "timeseries.csv");
  const auto column = [&](const std::string& name) {
    const auto& columns = table.getColumns();
    return static_cast<size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const size_t measured = column("watch_measured"), roll = column("roll_deg");
  const size_t tension = column("module_wire_tension_N");
  ASSERT_LT(std::max({measured, roll, tension}), table.getColumns().size());
  // rows fall on the samples, which are taken before the row: the law saw the row's heel
  for (size_t i = 0; i < table.getRowCount(); ++i) {
    EXPECT_DOUBLE_EQ(std::stod(table.getRow(i)[measured]), std::stod(table.getRow(i)[roll]))
        << "row " << i;
  }
  // hanging at rest between the end of the hand-over (3 s) and the release (8 s): m g
  const double weight = 150000.0 * 9.81;
  EXPECT_NEAR(std::stod(table.getRow(14)[tension]), weight, 1e-3 * weight);
}

TEST(LiftCommand, BadLiftExitsTwoAndWritesNothing) {
  std::string text = kQuayLift;
  text.replace(text.find("wire_stiffness: 5.0e7"), 21, "wire_stiffness: -1.0");
  const std::string dir = testing::freshTestDir("lift_bad").string();
  const auto r = cli({"run", writeScenario("lift_bad", text), "--out", dir});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cargo[0].lift.wire_stiffness = -1.0"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/timeseries.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/summary.json"));
}

// a crane lift whose wire breaks at 4 s, a quay lift landed at 8 s and counter-ballast
// water pumped to sea from 2 s at 0.5 m^3/s for 6 m^3
const char* kDropAndLand = R"(name: drop-and-land
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
cranes:
  - {name: deck_crane, pedestal: [0.0, 7.0, 12.0], boom_length: 25.0, slew_deg: 90.0, luff_deg: 45.0, mass: 40000.0}
cargo:
  - name: module
    mass: 20000.0
    size: [2.0, 2.0, 2.0]
    centre_of_gravity: [0.0, 0.0, 12.0]
    lift: {crane: deck_crane, wire_length: 12.0, wire_stiffness: 5.0e7, start: 0.0, duration: 0.0, release: 100.0, load_drop: 4.0}
  - name: crate
    mass: 30000.0
    size: [2.0, 2.0, 2.0]
    centre_of_gravity: [0.0, 0.0, 11.0]
    lift: {crane: quay, hook: [0.0, 30.0, 30.0], wire_length: 12.0, wire_stiffness: 5.0e7, start: 1.0, duration: 1.0, release: 8.0}
tanks:
  - {name: counter, centre: [0.0, -8.0, 2.0], size: [10.0, 4.0, 4.0], initial_volume: 80.0}
transfers:
  - {from: counter, to: sea, start: 2.0, volume: 6.0, flow_rate: 0.5}
simulation:
  duration: 10.0
  output_interval: 0.25
)";

TEST(LiftCommand, MassAccountingHoldsAtEveryRowThroughADropAndALanding) {
  // hull + crane + items on board + hanging loads + tank water, from the scenario's numbers:
  // the module hangs until its wire breaks (4 s) and then is gone; the crate hangs from the
  // start of its hand-over (1 s) and is on board from its landing (8 s); the tank loses
  // 0.5 m^3/s of 1025 kg/m^3 water over [2, 14] s, cut at 6 m^3 (8 s)
  const std::string dir = testing::freshTestDir("lift_mass").string();
  const auto r =
      cli({"run", writeScenario("lift_mass", kDropAndLand), "--out", dir, "--no-report"});
  ASSERT_EQ(r.code, 0) << r.err;
  const CsvTable table = CsvTable::parse(readFile(dir + "/timeseries.csv"), "timeseries.csv");
  const auto& columns = table.getColumns();
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const size_t t_col = column("time_s"), mass = column("mass_kg"),
               hanging = column("hanging_load_kg"), tension = column("module_wire_tension_N");
  ASSERT_LT(std::max({t_col, mass, hanging, tension}), columns.size());
  ASSERT_EQ(table.getRowCount(), 41u);
  for (size_t i = 0; i < table.getRowCount(); ++i) {
    const auto& row = table.getRow(i);
    const double t = std::stod(row[t_col]);
    const double water = 1025.0 * (80.0 - 0.5 * std::clamp(t - 2.0, 0.0, 12.0));
    const double module = t < 4.0 ? 20000.0 : 0.0;
    const double crate_hanging = (t >= 1.0 && t < 8.0) ? 30000.0 : 0.0;
    const double crate_on_board = t >= 8.0 ? 30000.0 : 0.0;
    const double on_board = 1.025e7 + 40000.0 + water + crate_on_board;
    // the CSV keeps 10 significant figures at least: 1e-9 of 1e7 kg
    EXPECT_NEAR(std::stod(row[mass]), on_board, 1e-9 * on_board) << "t = " << t;
    EXPECT_NEAR(std::stod(row[hanging]), module + crate_hanging, 1e-6) << "t = " << t;
    EXPECT_NEAR(std::stod(row[mass]) + std::stod(row[hanging]), on_board + module + crate_hanging,
                1e-9 * on_board)
        << "t = " << t;
    if (t >= 4.0) {  // broken
      EXPECT_EQ(std::stod(row[tension]), 0.0) << "t = " << t;
    }
  }
}

// bad lifting input through the commands: exit 2, the message names the file, key and
// value, and nothing is written (run; validate refuses the same)
struct BadCommandLift {
  const char* name;
  const char* from;
  const char* to;
  const char* expected;
};

void PrintTo(const BadCommandLift& bad, std::ostream* out) { *out << bad.name; }

class LiftCommandBadInput : public ::testing::TestWithParam<BadCommandLift> {};

TEST_P(LiftCommandBadInput, ExitsTwoNamingTheKeyAndWritesNothing) {
  const BadCommandLift& bad = GetParam();
  std::string text = kDropAndLand;
  const size_t at = text.find(bad.from);
  ASSERT_NE(at, std::string::npos) << bad.from;
  text.replace(at, std::string(bad.from).size(), bad.to);
  const std::string file = writeScenario(std::string("bad_") + bad.name, text);
  const std::string dir = testing::freshTestDir(std::string("bad_") + bad.name).string();
  const auto run = cli({"run", file, "--out", dir});
  const auto validate = cli({"validate", file});
  for (const auto* r : {&run, &validate}) {
    EXPECT_EQ(r->code, 2) << r->err;
    EXPECT_NE(r->err.find("bad_" + std::string(bad.name) + ".yaml"), std::string::npos) << r->err;
    EXPECT_NE(r->err.find(bad.expected), std::string::npos) << r->err;
  }
  EXPECT_TRUE(!std::filesystem::exists(dir) || std::filesystem::is_empty(dir));
}

const BadCommandLift kBadCommandLifts[] = {
    {"HookInsideTheHull", "hook: [0.0, 30.0, 30.0]", "hook: [0.0, 3.0, 2.0]",
     "cargo[1].lift.hook = [0, 3, 2]"},
    {"PedestalOutsideTheHull", "pedestal: [0.0, 7.0, 12.0]", "pedestal: [0.0, 11.0, 12.0]",
     "cranes[0].pedestal = [0.0, 11.0, 12.0]"},
    {"Overload", "mass: 40000.0}", "mass: 40000.0, capacity: 10000.0}", "cargo[0].mass = 20000.0"},
    {"UnknownCrane", "crane: deck_crane", "crane: jib", "cargo[0].lift.crane = jib"},
    {"ZeroWireLength", "wire_length: 12.0, wire_stiffness: 5.0e7, start: 0.0",
     "wire_length: 0.0, wire_stiffness: 5.0e7, start: 0.0", "cargo[0].lift.wire_length = 0.0"},
    {"NegativeStiffness", "wire_stiffness: 5.0e7, start: 1.0", "wire_stiffness: -1.0, start: 1.0",
     "cargo[1].lift.wire_stiffness = -1.0"},
    {"DropAfterRelease", "load_drop: 4.0", "load_drop: 120.0", "cargo[0].lift.load_drop = 120.0"},
    {"NegativeWireBlendTime", "load_drop: 4.0", "load_drop: 4.0, blend_time: -2",
     "cargo[0].lift.blend_time = -2"},
};

INSTANTIATE_TEST_SUITE_P(Cases, LiftCommandBadInput, ::testing::ValuesIn(kBadCommandLifts),
                         [](const ::testing::TestParamInfo<BadCommandLift>& instance) {
                           return std::string(instance.param.name);
                         });

}  // namespace
}  // namespace shipmotion
