// ctest-labels: regression
// A lift end to end through the command: the documented columns, and bad lift input that
// exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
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

}  // namespace
}  // namespace shipmotion
