// ctest-labels: unit
// The sweep table's summary of a run takes its max heel from the simulator's extremes over
// every integrator step, not from the output rows (issue 10, item 4).
#include "src/output/run_summary.h"

#include <gtest/gtest.h>

#include "src/core/conventions.h"

namespace shipmotion {
namespace {

TEST(RunSummary, MaxHeelComesFromTheStepsNotTheRows) {
  // two upright rows, and a heel of -0.5 rad at t = 3 s between them
  SimulationResult result;
  result.rows.resize(2);
  result.rows[1].time = 10.0;
  result.extremes.heel = {-0.5, 3.0};
  const std::vector<std::string> columns = summaryColumns();
  const std::vector<double> values = summaryValues(result);
  ASSERT_EQ(values.size(), columns.size());
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == "max_heel_deg") {
      EXPECT_DOUBLE_EQ(values[i], -0.5 * 180.0 / kPi);
    } else if (columns[i] == "max_heel_time_s") {
      EXPECT_DOUBLE_EQ(values[i], 3.0);
    } else if (columns[i] == "final_heel_deg") {
      EXPECT_DOUBLE_EQ(values[i], 0.0);
    }
  }
}

}  // namespace
}  // namespace shipmotion
