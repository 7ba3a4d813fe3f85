// ctest-labels: regression
// scenarios/heavy_lift.yaml end to end (issue 12): the run writes its files and the report's
// lifting section, the module is landed, and the settled heel is the static one of the final
// loading condition (wall-sided box: tan(phi) solves BM/2 t^3 + GM t + y_G = 0, PHYSICS.md
// section 4, with the row's own mass and G, which the loading plan gives independently of
// the motion); hydrostatics writes the lifting criteria.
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
  // settled at the end: the static heel of the box with the row's mass and G (the
  // controller's pump has stopped moving the G much: its heel error is small); 0.05 deg
  // covers the small-angle wall-sided solve and the residual motion of the last minute
  const double rho = 1025.0, L = 100.0, B = 20.0;
  const double M = value(last, "mass_kg"), y_G = value(last, "yg_m"), KG = value(last, "zg_m");
  const double T = M / (rho * L * B), BM = B * B / (12 * T), GM = T / 2 + BM - KG;
  double t = -y_G / GM;
  for (int i = 0; i < 50; ++i) t -= (BM / 2 * t * t * t + GM * t + y_G) / (1.5 * BM * t * t + GM);
  EXPECT_NEAR(value(last, "roll_deg"), radToDeg(std::atan(t)), 0.05);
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
