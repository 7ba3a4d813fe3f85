// ctest-labels: unit
// timeseries.csv's numbers (src/output/results_writer.h): every value written, streamed or
// as a table, reads back as the identical double (shortest round-trip text, std::to_chars),
// and the streamed file has the bytes of the table.
#include "src/output/results_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

// a roll decay with a load and waves, so that every kind of column is there, of more rows
// than CsvNumberWriter writes in the caller's thread
const std::string kCase = R"(
name: round-trip
environment:
  waves: {type: regular, amplitude: 0.5, period: 7.0, heading_deg: 120}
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
simulation: {duration: 60.0, output_interval: 0.1, start_at_equilibrium: true}
)";

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  size_t begin = 0;
  while (true) {
    const size_t comma = line.find(',', begin);
    cells.push_back(line.substr(begin, comma - begin));
    if (comma == std::string::npos) return cells;
    begin = comma + 1;
  }
}

TEST(ResultsWriter, EveryTimeSeriesValueReadsBackAsTheIdenticalDouble) {
  const ScenarioModel model = buildScenarioModel(readScenarioFromString(kCase, "round_trip.yaml"));
  ShipSystem ship(model.vessel);
  const SimulationResult result = simulate(ship, model.options);
  ASSERT_GT(result.rows.size(), 100u);
  const std::string path = (testing::freshTestDir("results_writer_round_trip") / "ts.csv").string();
  TimeSeriesWriter writer(model, path);
  for (const OutputRow& row : result.rows) writer.addRow(row);
  writer.commit();
  const std::string text = readFile(path);
  EXPECT_EQ(text, makeTimeSeriesTable(model, result.rows).toString());  // streamed = table

  size_t line_begin = text.find('\n') + 1, row = 0, checked = 0;
  while (line_begin < text.size()) {
    const size_t line_end = text.find('\n', line_begin);
    const std::vector<std::string> cells =
        splitCells(text.substr(line_begin, line_end - line_begin));
    const std::vector<double> values = timeSeriesValues(model, result.rows[row]);
    ASSERT_EQ(cells.size(), values.size());
    for (size_t i = 0; i < cells.size(); ++i) {
      char* end = nullptr;
      const double back = std::strtod(cells[i].c_str(), &end);
      ASSERT_EQ(*end, '\0') << cells[i];
      // == (not the bits): -0 is written as 0; every other value must come back exactly
      EXPECT_EQ(back, values[i]) << "row " << row << " column " << i << ": " << cells[i];
      ++checked;
    }
    ++row;
    line_begin = line_end + 1;
  }
  EXPECT_EQ(row, result.rows.size());
  EXPECT_GT(checked, 1000u);
}

}  // namespace
}  // namespace shipmotion
