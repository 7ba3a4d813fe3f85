// ctest-labels: unit
#include "src/output/run_report_summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "src/core/output_files.h"
#include "src/output/report_format.h"
#include "tests/support/cli_runner.h"
#include "tests/support/report_numbers.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

using ::shipmotion::testing::cli;

RunFacts sampleFacts() {
  RunFacts f;
  f.vessel = "The barge";
  f.cargo_loaded_t = 90.0;
  f.max_heel_deg = -0.9712;
  f.max_heel_time = 133.0;
  f.final_heel_deg = -0.9697;
  f.settled = true;
  f.min_gm_m = 3.0874;
  f.min_gm_time = 138.25;
  f.imo_evaluated = true;
  f.end_time = 200.0;
  return f;
}

// the wording, against sentences written by hand
TEST(RunSentence, SaysWhatHappened) {
  EXPECT_EQ(describeRun(sampleFacts()),
            "The barge took 90.0 t of cargo; the heel reached 0.971 deg to port at 133 s and "
            "settled at 0.970 deg to port; the least GM_T (fluid) was 3.087 m (at 138.25 s); "
            "every IMO 2008 IS Code 2.2 criterion holds.");
}

TEST(RunSentence, NamesFailuresStopsAndStarboard) {
  RunFacts f = sampleFacts();
  f.cargo_loaded_t = 0.0;
  f.cargo_unloaded_t = 30.0;
  f.max_heel_deg = 12.5;
  f.final_heel_deg = 3.0;
  f.settled = false;
  f.imo_failures = {"GM (with all cargo on board)"};
  EXPECT_EQ(describeRun(f),
            "The barge gave 30.0 t of cargo; the heel reached 12.50 deg to starboard at 133 s "
            "and was 3.00 deg to starboard at the end (200 s), still moving; the least GM_T "
            "(fluid) was 3.087 m (at 138.25 s); IMO 2008 IS Code 2.2 criteria that fail: GM "
            "(with all cargo on board).");
  f.completed = false;
  f.end_time = 41.5;
  f.stop_message = "capsize: |roll| > 90 deg";
  f.imo_evaluated = false;
  f.final_heel_deg = -1e-17;
  const std::string stopped = describeRun(f);
  EXPECT_NE(stopped.find("and was 0.000 deg when the run stopped at 41.5 s (capsize: |roll| > "
                         "90 deg)"),
            std::string::npos)
      << stopped;
  EXPECT_EQ(stopped.find("IMO"), std::string::npos);
}

// the facts of a real run, against what its own timeseries.csv and scenario say: 200 t
// taken (the scenario's one item), the heel to port (the item's weight at y = 5 m heels
// to port and outweighs the 1e6 N m heeling moment to starboard), the least GM_T fluid of
// the rows
TEST(RunSentence, TheReportOfARunStatesItsFacts) {
  const std::string dir =
      (::shipmotion::testing::testTempRoot() / "run_report_summary_test").string();
  const auto result =
      cli({"run", SHIPMOTION_TEST_DATA_DIR "/golden/short_loading.yaml", "--out", dir});
  ASSERT_EQ(result.code, 0) << result.err;
  const std::string report = readFile(dir + "/report.html");
  const CsvTable rows = CsvTable::parse(readFile(dir + "/timeseries.csv"), "timeseries.csv");
  const auto column = [&](const std::string& name) {
    const auto& c = rows.getColumns();
    return static_cast<size_t>(std::find(c.begin(), c.end(), name) - c.begin());
  };
  double min_gm = 1e9, max_heel = 0.0;
  for (size_t i = 0; i < rows.getRowCount(); ++i) {
    min_gm = std::min(min_gm, std::stod(rows.getRow(i)[column("gm_t_fluid_m")]));
    max_heel = std::max(max_heel, std::abs(std::stod(rows.getRow(i)[column("roll_deg")])));
  }
  const size_t start = report.find("<span class=\"summary\">The box barge took 200.0 t of cargo;");
  ASSERT_NE(start, std::string::npos) << report.substr(0, 3000);
  const std::string sentence = report.substr(start, report.find("</span>", start) - start);
  EXPECT_NE(sentence.find("deg to port at"), std::string::npos) << sentence;
  EXPECT_NE(sentence.find("was " + formatLength(min_gm) + " m"), std::string::npos) << sentence;
  // the largest heel is over every integrator step, so at least that of the 1 s rows
  const size_t at = sentence.find("reached ") + 8;
  const double heel = std::stod(sentence.substr(at));
  EXPECT_GE(heel, max_heel - 0.0005) << sentence;
  EXPECT_LE(heel, max_heel + 0.05) << sentence;
  // the load's time function echoed as the scenario writes it
  EXPECT_NE(report.find("{&quot;type&quot;: &quot;ramp&quot;, &quot;start&quot;: 20, "
                        "&quot;duration&quot;: 5, &quot;to&quot;: 1000000}"),
            std::string::npos);
  // every table of the report: numbers as report_format.h prints them, units in the headings
  for (const std::string& bad : ::shipmotion::testing::checkReportNumbers(report))
    ADD_FAILURE() << "report.html: " << bad;
}

}  // namespace
}  // namespace shipmotion
