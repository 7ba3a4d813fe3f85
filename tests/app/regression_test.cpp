// ctest-labels: regression
// Golden-file regression of a short scenario (tests/data/golden/short_loading.yaml) with a
// tolerance per channel, and the same run against closed forms.
//
// The golden file short_loading_timeseries.csv was produced ONCE by a reviewed run
// (`shipmotion compare short_loading.yaml`, cpodes, accuracy 1e-7) and checked by hand
// against the static heel and draft of PHYSICS.md section 4: 200 t at y = 5 m, kg = 11 m
// on the 100 x 20 x 10 box (T = 5, KG = 6) gives T' = 5.0976 m, KG' = 6.0957 m,
// GM' = 2.9922 m; with the 1e6 N m heeling moment the net moment 8.81e6 N m heels it
// 1.645 deg to port (wall-sided), the run ends at -1.6439 deg. Regenerate it only after a
// reviewed change of the physics, never to make this test pass.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "src/app/commands.h"
#include "src/core/output_files.h"
#include "src/scenario/scenario_reader.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

const std::string kGolden = SHIPMOTION_TEST_DATA_DIR "/golden";

// absolute tolerance per channel: the integrator's accuracy (1e-7) on motions of order
// 1 deg and 0.1 m, with room for another platform's round-off
const std::map<std::string, double> kTolerance = {
    {"time_s", 1e-12}, {"z_m", 1e-5},    {"roll_deg", 2e-4},    {"pitch_deg", 1e-6},
    {"mass_kg", 1e-6}, {"yg_m", 1e-9},   {"zg_m", 1e-9},        {"draft_mid_m", 1e-5},
    {"gm_t_m", 1e-5},  {"gm_l_m", 1e-3}, {"hook_load_N", 1e-3}, {"heeling_moment_N_m", 1e-6}};

std::map<std::string, std::vector<double>> readColumns(const CsvTable& table) {
  std::map<std::string, std::vector<double>> columns;
  for (size_t c = 0; c < table.getColumns().size(); ++c) {
    for (size_t r = 0; r < table.getRowCount(); ++r)
      columns[table.getColumns()[c]].push_back(std::stod(table.getRow(r)[c]));
  }
  return columns;
}

// The golden scenario is run once, on first use, and its outcome kept: a run that fails
// (it throws, exits non-zero or writes no timeseries) is recorded as an error that every
// test of the suite reports as a FAILURE. An assertion inside SetUpTestSuite would make
// gtest print SKIPPED for each test, which ctest used to count as a pass.
struct GoldenRun {
  std::string error;  // empty when the run succeeded
  std::map<std::string, std::vector<double>> columns;
};

const GoldenRun& goldenRun() {
  static const GoldenRun run = [] {
    GoldenRun result;
    try {
      const std::string out_dir =
          (::shipmotion::testing::testTempRoot() / "shipmotion_regression").string();
      std::filesystem::remove_all(out_dir);
      RunOptions options;
      options.out_dir = out_dir;
      options.report = false;
      const RunOutcome outcome =
          runScenario(readScenario(kGolden + "/short_loading.yaml"), options);
      if (outcome.exit_code != kExitOk) {
        result.error = "the golden scenario exited " + std::to_string(outcome.exit_code) + ": " +
                       outcome.message;
        return result;
      }
      result.columns =
          readColumns(CsvTable::parse(readFile(out_dir + "/timeseries.csv"), "timeseries.csv"));
    } catch (const std::exception& error) {
      result.error = std::string("the golden scenario failed to run: ") + error.what();
    }
    return result;
  }();
  return run;
}

class Regression : public ::testing::Test {
 protected:
  // a fatal failure in SetUp (per test, unlike SetUpTestSuite) fails the test
  void SetUp() override { ASSERT_TRUE(goldenRun().error.empty()) << goldenRun().error; }
  const std::map<std::string, std::vector<double>>& run_ = goldenRun().columns;
};

TEST_F(Regression, MatchesTheGoldenFilePerChannel) {
  const auto golden =
      readColumns(CsvTable::parse(readFile(kGolden + "/short_loading_timeseries.csv"), "golden"));
  ASSERT_EQ(golden.size(), kTolerance.size());
  for (const auto& [name, expected] : golden) {
    ASSERT_TRUE(run_.count(name)) << name;
    const std::vector<double>& actual = run_.at(name);
    ASSERT_EQ(actual.size(), expected.size()) << name;
    for (size_t i = 0; i < expected.size(); ++i)
      EXPECT_NEAR(actual[i], expected[i], kTolerance.at(name)) << name << " at row " << i;
  }
}

TEST_F(Regression, EndsAtTheClosedFormStaticHeelAndDraft) {
  // PHYSICS.md section 4: adding w at (y, kg) to the box
  const double rho = 1025.0, g = 9.81, L = 100.0, B = 20.0;
  const double mass0 = 1.025e7, w = 2.0e5, y = 5.0, kg = 11.0;
  const double mass = mass0 + w;
  const double T = mass / (rho * L * B);
  const double KG = (mass0 * 6.0 + w * kg) / mass;
  const double BM = B * B / (12.0 * T);
  const double GM = T / 2.0 + BM - KG;
  // net heeling moment (port down positive here): w g y - 1e6 N m
  const double lever = (w * g * y - 1.0e6) / (mass * g);
  double t = lever / GM;  // wall-sided: BM/2 t^3 + GM t = lever, by Newton
  for (int i = 0; i < 20; ++i)
    t -= (BM / 2.0 * t * t * t + GM * t - lever) / (1.5 * BM * t * t + GM);
  const double heel_deg = -radToDeg(std::atan(t));
  const double final_heel = run_.at("roll_deg").back();
  EXPECT_NEAR(final_heel, heel_deg, 0.01 * std::abs(heel_deg));  // decay residual < 1 %
  // midship draft along z_B: T' for the wall-sided box at any heel, heave residual < 1 mm
  EXPECT_NEAR(run_.at("draft_mid_m").back(), T, 1e-3);
  EXPECT_NEAR(run_.at("mass_kg").back(), mass, 1e-6);
  EXPECT_NEAR(run_.at("zg_m").back(), KG, 1e-9);
}

}  // namespace
}  // namespace shipmotion
