// ctest-labels: regression
// The quay-loading demo moored end to end through the command (scenarios/quay_loading.yaml):
// the line and fender columns, the barge staying put in surge, sway and yaw while it is
// loaded, the mass accounting untouched by the moorings, and bad mooring input that exits 2
// and writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "src/core/output_files.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

using testing::cli;

const std::string kDemo = SHIPMOTION_SOURCE_DIR "/scenarios/quay_loading.yaml";
const char* kLines[] = {"bow_line",   "stern_line", "fwd_spring",
                        "aft_spring", "fwd_breast", "aft_breast"};

// the demo's timeseries.csv, run once for the tests below
const CsvTable& demoTable() {
  static const CsvTable table = [] {
    const std::string dir = testing::freshTestDir("mooring_demo").string();
    const auto r = cli({"run", kDemo, "--out", dir, "--no-report"});
    EXPECT_EQ(r.code, 0) << r.err;
    return CsvTable::parse(readFile(dir + "/timeseries.csv"), "timeseries.csv");
  }();
  return table;
}

std::vector<double> column(const CsvTable& table, const std::string& name) {
  const auto& columns = table.getColumns();
  const size_t at =
      static_cast<size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  EXPECT_LT(at, columns.size()) << name;
  std::vector<double> values;
  if (at >= columns.size()) return values;
  for (size_t i = 0; i < table.getRowCount(); ++i) values.push_back(std::stod(table.getRow(i)[at]));
  return values;
}

double largest(const std::vector<double>& v) {
  double most = 0.0;
  for (const double x : v) most = std::max(most, std::fabs(x));
  return most;
}

TEST(MooringCommand, DemoHasTheLineAndFenderColumns) {
  const CsvTable& table = demoTable();
  ASSERT_EQ(table.getRowCount(), 2001u);
  for (const char* line : kLines) {
    const std::vector<double> tension = column(table, std::string(line) + "_tension_N");
    const std::vector<double> slack = column(table, std::string(line) + "_slack");
    ASSERT_FALSE(tension.empty());
    // every line starts at its pretension of 50 kN, and none goes slack while loading
    EXPECT_NEAR(tension.front(), 5.0e4, 1e-6 * 5.0e4) << line;
    EXPECT_EQ(largest(slack), 0.0) << line;
  }
  // the faces set 0.094 m in: 94 kN each on the 1 MN/m first segment of the table
  for (const char* fender : {"fwd_fender", "aft_fender"}) {
    const std::vector<double> force = column(table, std::string(fender) + "_force_N");
    ASSERT_FALSE(force.empty());
    EXPECT_NEAR(force.front(), 9.4e4, 1e-6 * 9.4e4) << fender;
  }
}

TEST(MooringCommand, DemoStaysPutInSurgeSwayAndYawWhileLoading) {
  const CsvTable& table = demoTable();
  // bounds: the deck edge, where lines and fenders hold the hull, stays at the fenders, so
  // Bo moves off the quay by 10 m x sin(heel) = 0.17 m at the 0.97 deg heel to port: sway
  // within 0.2 m. Surge and yaw have no force but small ones from the trim of the loading:
  // 0.01 m and 0.0005 deg (the unmoored barge's yaw drifts by 0.001 deg over the run)
  EXPECT_LT(largest(column(table, "x_m")), 0.01);
  EXPECT_LT(largest(column(table, "y_m")), 0.2);
  EXPECT_LT(largest(column(table, "yaw_deg")), 0.0005);
}

TEST(MooringCommand, MassAccountingIsUnchangedByTheMoorings) {
  const CsvTable& table = demoTable();
  const std::vector<double> mass = column(table, "mass_kg");
  ASSERT_FALSE(mass.empty());
  // lightship at the start, lightship + three 30 t containers at the end: lines and fenders
  // are loads, not masses
  EXPECT_EQ(mass.front(), 1.025e7);
  EXPECT_EQ(mass.back(), 1.025e7 + 3 * 3.0e4);
  const std::vector<double> yg = column(table, "yg_m");
  EXPECT_NEAR(yg.back(), 3 * 3.0e4 * 6.0 / (1.025e7 + 9.0e4), 1e-12);
}

std::string writeScenario(const std::string& name, const std::string& text) {
  const std::string file = (testing::testTempRoot() / (name + ".yaml")).string();
  writeFileAtomic(file, text);
  return file;
}

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  const char* expected;
};

TEST(MooringCommand, BadMooringInputExitsTwoAndWritesNothing) {
  const std::string demo = readFile(kDemo);
  const BadCase cases[] = {
      {"table", "[[0.5, 1.0e5], [1.0, 3.0e5]", "[[0.5, 1.0e5], [0.4, 3.0e5]",
       "moorings[0].table[1] = [0.4, 3.0e5]"},
      {"stiffness", "stiffness: 4.0e5", "stiffness: -4.0e5", "moorings[2].stiffness = -4.0e5"},
      {"fender", "friction: 0.1}", "friction: 0.1, stiffness: 1.0}", "either stiffness or table"},
      {"key", "hull_point: [25.0", "hull_pont: [25.0", "hull_pont"},
  };
  for (const BadCase& bad : cases) {
    std::string text = demo;
    const size_t at = text.find(bad.from);
    ASSERT_NE(at, std::string::npos) << bad.from;
    text.replace(at, std::string(bad.from).size(), bad.to);
    const std::string dir = testing::freshTestDir(std::string("mooring_bad_") + bad.name).string();
    const auto r =
        cli({"run", writeScenario(std::string("mooring_bad_") + bad.name, text), "--out", dir});
    EXPECT_EQ(r.code, 2) << bad.name;
    EXPECT_NE(r.err.find(bad.expected), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(".yaml:"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/timeseries.csv")) << bad.name;
    EXPECT_FALSE(std::filesystem::exists(dir + "/summary.json")) << bad.name;
  }
}

}  // namespace
}  // namespace shipmotion
