// ctest-labels: unit
// The tank columns of timeseries.csv (src/simulation/timeseries_columns.h), also without
// controllers: a prescribed ballast transfer is followed in the results. Two transfers on a
// box barge, written by `shipmotion run`, against the transfers' own piecewise-linear
// volumes worked out by hand: 8 m^3 from `fore` to `aft` at 0.4 m^3/s from t = 5 s (done at
// 25 s), and 3 m^3 from the sea into `aft` at 0.1 m^3/s from t = 10 s (done at 40 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "src/core/output_files.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

const char* const kScenario = R"(name: transfers
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.0e7
  centre_of_gravity: [0.0, 0.0, 6.0]
tanks:
  - {name: fore, centre: [30.0, 0.0, 2.0], size: [10.0, 10.0, 4.0], initial_volume: 50.0}
  - {name: aft, centre: [-30.0, 0.0, 2.0], size: [10.0, 10.0, 4.0], initial_volume: 20.0}
transfers:
  - {from: fore, to: aft, start: 5.0, volume: 8.0, flow_rate: 0.4}
  - {from: sea, to: aft, start: 10.0, volume: 3.0, flow_rate: 0.1}
simulation: {duration: 50.0, output_interval: 1.0}
)";

double ramp(double t, double start, double volume, double rate) {
  return std::clamp((t - start) * rate, 0.0, volume);
}

TEST(TimeseriesColumns, TankVolumesFollowATransferWithoutControllers) {
  const std::filesystem::path dir = testing::freshTestDir("tank_columns");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "transfers.yaml") << kScenario;
  const auto r =
      testing::cli({"run", (dir / "transfers.yaml").string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const CsvTable table =
      CsvTable::parse(readFile((dir / "out" / "timeseries.csv").string()), "timeseries.csv");
  const auto& columns = table.getColumns();
  const auto index = [&](const std::string& name) {
    const auto at = std::find(columns.begin(), columns.end(), name);
    EXPECT_NE(at, columns.end()) << name;
    return static_cast<size_t>(at - columns.begin());
  };
  const size_t time = index("time_s"), fore = index("tank_fore_m3"), aft = index("tank_aft_m3");
  ASSERT_LT(aft, columns.size());
  ASSERT_GE(table.getRowCount(), 50u);
  for (size_t i = 0; i < table.getRowCount(); ++i) {
    const double t = std::stod(table.getRow(i)[time]);
    const double moved = ramp(t, 5.0, 8.0, 0.4), sea = ramp(t, 10.0, 3.0, 0.1);
    // CSV cells carry 10 significant digits
    EXPECT_NEAR(std::stod(table.getRow(i)[fore]), 50.0 - moved, 1e-8) << t;
    EXPECT_NEAR(std::stod(table.getRow(i)[aft]), 20.0 + moved + sea, 1e-8) << t;
  }
}

}  // namespace
}  // namespace shipmotion
