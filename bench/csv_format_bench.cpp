// Cost of writing one CSV number (issue 14, goal 3): formatCsvNumber (std::to_chars, the
// shortest text that reads back as the same double) beside printf's "%.10g" (the format
// before, not exact) and "%.17g" (exact, but not the shortest), on the kind of values a
// time series holds (fixed seed). CPU time per number.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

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

BENCHMARK(BM_ToChars);
BENCHMARK(BM_Printf10g);
BENCHMARK(BM_Printf17g);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
