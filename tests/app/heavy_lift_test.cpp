// ctest-labels: regression
// scenarios/heavy_lift.yaml end to end (issue 12): the run writes its files and the report's
// lifting section, the module hangs on its wire and is landed, the counter-ballast keeps
// the heel small; hydrostatics writes the lifting criteria.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "src/core/conventions.h"
#include "src/core/output_files.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

using testing::cli;

const std::string kScenario = SHIPMOTION_SOURCE_DIR "/scenarios/heavy_lift.yaml";

TEST(HeavyLift, RunsLandsTheModuleAndSettlesAtTheStaticHeel) {
  const std::string dir = testing::freshTestDir("heavy_lift").string();
  const auto r = cli({"run", kScenario, "--out", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string report = readFile(dir + "/report.html");
  for (const char* text : {"Lifting", "Wire tension", "Swing of the loads",
                           "residual freeboard (m)", "load drop: A2 / A1"})
    EXPECT_NE(report.find(text), std::string::npos) << text;
  const CsvTable table = CsvTable::parse(readFile(dir + "/timeseries.csv"), "timeseries.csv");
  const auto& columns = table.getColumns();
  const auto value = [&](size_t row, const std::string& name) {
    const size_t i =
        static_cast<size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
    EXPECT_LT(i, columns.size()) << name;
    return i < columns.size() ? std::stod(table.getRow(row)[i]) : NAN;
  };
  const size_t last = table.getRowCount() - 1;
  ASSERT_GE(value(last, "time_s"), 449.0);
  // the module hangs at 270 s (tension near its weight, slewing) and is on board at the end
  const size_t mid = 540;  // t = 270 s, mid-slew
  EXPECT_NEAR(value(mid, "module_wire_tension_N"), 200000.0 * 9.81, 0.05 * 200000.0 * 9.81);
  EXPECT_EQ(value(last, "hanging_load_kg"), 0.0);
  EXPECT_EQ(value(last, "module_wire_tension_N"), 0.0);
  // landed: on board and in mass_kg, nothing hanging; the counter-ballast kept the heel
  // small throughout (the lifting criterion's 10 deg is far; a wrong-signed pump or a lost
  // counter-ballast shows as degrees: the 200 t module at the 22 m tip is worth 6.6 deg)
  EXPECT_EQ(value(last, "items_on_board"), 1.0);
  EXPECT_NEAR(value(last, "mass_kg") - value(0, "mass_kg"), 200000.0, 1e-6 * 1e7);
  double max_heel = 0.0;
  for (size_t i = 0; i <= last; ++i) max_heel = std::max(max_heel, std::fabs(value(i, "roll_deg")));
  EXPECT_LT(max_heel, 1.5);
}

TEST(HeavyLift, HydrostaticsWritesTheLiftingCriteria) {
  const std::string dir = testing::freshTestDir("heavy_lift_hydro").string();
  const auto r = cli({"hydrostatics", kScenario, "--out", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string json = readFile(dir + "/hydrostatics.json");
  for (const char* key : {"\"lifting_criteria\"", "\"item\": \"module\"", "\"heel_deg\"",
                          "\"residual_freeboard_m\"", "\"residual_area_m_rad\"",
                          "\"heel_after_drop_deg\"", "\"roll_back_deg\"", "\"area_A1_m_rad\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace shipmotion
