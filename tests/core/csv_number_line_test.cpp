// ctest-labels: unit
// CsvNumberLine (src/core/csv_number_line.h): the lines of timeseries.csv built in one
// buffer, a repeated value copied from the line before. Its text is checked against
// literal expectations (the shortest round-trip texts of Python's repr) and against the
// cell-by-cell csvLine (output_files.h) on random rows with repeats and the widest numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "src/core/csv_number_line.h"
#include "src/core/output_files.h"

namespace shipmotion {
namespace {

std::string lineOf(CsvNumberLine& line, const std::vector<double>& values) {
  line.clear();
  for (double value : values) line.add(value);
  return line.finish();
}

TEST(CsvNumberLine, WritesTheShortestTextOfEachNumberLineByLine) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CsvNumberLine line(4);
  EXPECT_EQ(lineOf(line, {0.1, 1.025e7, -0.0, nan}), "0.1,10250000,0,nan\n");
  // repeated, then changed, then back: the text follows the value, never the line before
  EXPECT_EQ(lineOf(line, {0.1, 1.025e7, -0.0, nan}), "0.1,10250000,0,nan\n");
  EXPECT_EQ(lineOf(line, {0.1 + 0.2, 6.4e19, 1.0, HUGE_VAL}),
            "0.30000000000000004,6.4e+19,1,inf\n");
  EXPECT_EQ(lineOf(line, {0.1, 6.4e19, 0.0, -HUGE_VAL}), "0.1,6.4e+19,0,-inf\n");
  // a line ended early holds the columns added so far
  line.clear();
  line.add(-2.0 / 3.0);
  EXPECT_EQ(line.finish(), "-0.6666666666666666\n");
}

TEST(CsvNumberLine, WritesWhatCsvLineWritesOnRowsWithRepeats) {
  // columns that hold their value for a while (a mass between events, a flag) beside
  // columns that change every row, random bit patterns and the widest texts (fixed seed)
  std::mt19937_64 random(20261224);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::vector<double> specials = {0.0,
                                        -0.0,
                                        std::numeric_limits<double>::quiet_NaN(),
                                        -std::numeric_limits<double>::quiet_NaN(),
                                        HUGE_VAL,
                                        -HUGE_VAL,
                                        5e-324,
                                        -2.2250738585072014e-308,
                                        -std::numeric_limits<double>::max(),
                                        1e7,
                                        123.0};
  const size_t columns = 37;
  CsvNumberLine line(columns);
  std::vector<double> values(columns, 0.0);
  int repeated = 0;
  for (int row = 0; row < 4000; ++row) {
    for (size_t c = 0; c < columns; ++c) {
      const int kind = static_cast<int>(random() % 10);
      if (kind < 4) {
        ++repeated;  // held from the row before
      } else if (kind < 6) {
        values[c] = specials[random() % specials.size()];
      } else if (kind < 8) {
        values[c] = unit(random) * std::pow(10.0, static_cast<int>(random() % 40) - 20);
      } else {
        const std::uint64_t bits = random();
        std::memcpy(&values[c], &bits, sizeof bits);
      }
    }
    ASSERT_EQ(lineOf(line, values), csvLine(values)) << "row " << row;
  }
  EXPECT_GT(repeated, 4000 * static_cast<int>(columns) / 3);
  // every column at the widest text at once: the buffer has room
  const std::vector<double> widest(columns, -2.2250738585072014e-308);
  EXPECT_EQ(lineOf(line, widest), csvLine(widest));
  EXPECT_EQ(csvLine(widest).size(), columns * (kCsvNumberMaxSize + 1));
}

TEST(CsvNumberLineDeathTest, MoreNumbersThanColumnsAbort) {
  CsvNumberLine line(1);
  line.add(1.0);
  EXPECT_DEATH(line.add(2.0), "");
}

}  // namespace
}  // namespace shipmotion
