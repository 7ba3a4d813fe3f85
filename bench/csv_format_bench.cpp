// Cost of writing one CSV number (issue 14, goal 3): formatCsvNumber (std::to_chars, the
// shortest text that reads back as the same double) beside printf's "%.10g" (the format
// before, not exact) and "%.17g" (exact, but not the shortest), on the kind of values a
// time series holds (fixed seed). CPU time per number. And one row of timeseries.csv as
// the 1 h loading case writes it (35 columns, 15 of them held from the row before: mass,
// centre, inertia, the flags and tank volumes between events): the vector of values and
// csvLine as before beside CsvNumberLine (one reused buffer, held values copied). CPU time
// per row.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "src/core/csv_number_line.h"
#include "src/core/output_files.h"

namespace shipmotion {
namespace {

const std::vector<double>& values() {
  static const std::vector<double> v = [] {
    std::mt19937_64 random(14);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<double> out(4096);
    for (size_t i = 0; i < out.size(); ++i) out[i] = unit(random) * std::pow(10.0, int(i % 12) - 4);
    return out;
  }();
  return v;
}

void BM_ToChars(benchmark::State& state) {
  std::string line;
  size_t i = 0;
  for (auto _ : state) {
    line.clear();
    appendCsvNumber(line, values()[i++ & 4095]);
    benchmark::DoNotOptimize(line.data());
  }
}

void printfFormat(benchmark::State& state, const char* format) {
  std::string line;
  size_t i = 0;
  char buffer[40];
  for (auto _ : state) {
    line.clear();
    const int n = std::snprintf(buffer, sizeof buffer, format, values()[i++ & 4095]);
    line.append(buffer, size_t(n));
    benchmark::DoNotOptimize(line.data());
  }
}
void BM_Printf10g(benchmark::State& state) { printfFormat(state, "%.10g"); }
void BM_Printf17g(benchmark::State& state) { printfFormat(state, "%.17g"); }

// rows of the loading case's shape: the columns marked held change once every 500 rows
constexpr size_t kRowColumns = 35;
constexpr bool kHeld[kRowColumns] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1,
                                     1, 1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 1, 1, 1, 1, 1, 1};
const std::vector<std::vector<double>>& rows() {
  static const std::vector<std::vector<double>> r = [] {
    std::vector<std::vector<double>> out(4096, std::vector<double>(kRowColumns));
    for (size_t i = 0; i < out.size(); ++i) {
      for (size_t c = 0; c < kRowColumns; ++c) {
        const size_t k = kHeld[c] ? (i / 500) * 7 + c : i * kRowColumns + c;
        out[i][c] = values()[k & 4095];
      }
    }
    return out;
  }();
  return r;
}

// the row as csvLine of a vector of values (TimeSeriesWriter before)
void BM_RowCsvLine(benchmark::State& state) {
  size_t i = 0;
  for (auto _ : state) {
    const std::vector<double>& row = rows()[i++ & 4095];
    std::vector<double> values;
    values.reserve(kRowColumns);
    for (double v : row) values.push_back(v);
    const std::string line = csvLine(values);
    benchmark::DoNotOptimize(line.data());
  }
}

// the row in TimeSeriesWriter's CsvNumberLine
void BM_RowCsvNumberLine(benchmark::State& state) {
  CsvNumberLine line(kRowColumns);
  size_t i = 0;
  for (auto _ : state) {
    line.clear();
    for (double v : rows()[i++ & 4095]) line.add(v);
    benchmark::DoNotOptimize(line.finish().data());
  }
}

BENCHMARK(BM_ToChars);
BENCHMARK(BM_Printf10g);
BENCHMARK(BM_Printf17g);
BENCHMARK(BM_RowCsvLine);
BENCHMARK(BM_RowCsvNumberLine);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
