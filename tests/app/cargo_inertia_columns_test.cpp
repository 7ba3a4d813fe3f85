// ctest-labels: regression
// The mass_kg, xg/yg/zg and ixx/iyy/izz columns of timeseries.csv after each cargo event,
// not only at row 0: the lightship plus every item on board, about the current G, worked
// out here axis by axis (own inertia m l^2 / 12 plus the parallel-axis term m d^2).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "src/app/commands.h"
#include "src/core/output_files.h"
#include "src/scenario/scenario_reader.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

// lightship 1.025e7 kg at G (0, 0, 6), radii of gyration (7, 25, 25) m; c1 on board from
// t = 3 s, c2 from t = 6 s
const char* kScenario = R"(name: inertia-columns
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  damping: {roll_damping_ratio: 0.2}
cargo:
  - {name: c1, mass: 3.0e4, size: [12.2, 2.44, 2.59], centre_of_gravity: [20.0, 6.0, 11.3],
     load: {time: 1.0, duration: 2.0}}
  - {name: c2, mass: 5.0e4, size: [6.0, 4.0, 3.0], centre_of_gravity: [-15.0, -4.0, 11.5],
     load: {time: 4.0, duration: 2.0}}
simulation:
  duration: 8.0
  output_interval: 0.5
)";

struct Item {
  double mass;
  double size[3];
  double p[3];
};

// the expected row: the items given on board with the lightship
struct Expected {
  double mass = 0, G[3] = {0, 0, 0}, I[3] = {0, 0, 0};
};

Expected expectedWith(const std::vector<Item>& on_board) {
  std::vector<Item> parts = {{1.025e7, {0, 0, 0}, {0, 0, 6}}};
  parts.insert(parts.end(), on_board.begin(), on_board.end());
  Expected e;
  for (const Item& part : parts) {
    e.mass += part.mass;
    for (int i = 0; i < 3; ++i) e.G[i] += part.mass * part.p[i];
  }
  for (double& g : e.G) g /= e.mass;
  const double k[3] = {7.0, 25.0, 25.0};
  for (int i = 0; i < 3; ++i) e.I[i] = 1.025e7 * k[i] * k[i];
  for (size_t n = 0; n < parts.size(); ++n) {
    const Item& part = parts[n];
    const double d[3] = {part.p[0] - e.G[0], part.p[1] - e.G[1], part.p[2] - e.G[2]};
    const double s[3] = {part.size[0], part.size[1], part.size[2]};
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, l = (i + 2) % 3;
      // I_ii about G: own (blocks only; the lightship's is m k^2 above) + m (d_j^2 + d_l^2)
      if (n > 0) e.I[i] += part.mass * (s[j] * s[j] + s[l] * s[l]) / 12.0;
      e.I[i] += part.mass * (d[j] * d[j] + d[l] * d[l]);
    }
  }
  return e;
}

TEST(CargoInertiaColumns, FollowTheItemsOnBoardAboutTheCurrentG) {
  const std::string dir =
      (::shipmotion::testing::testTempRoot() / "shipmotion_inertia_columns").string();
  std::filesystem::remove_all(dir);
  RunOptions options;
  options.out_dir = dir;
  options.report = false;
  const RunOutcome outcome =
      runScenario(readScenarioFromString(kScenario, "inertia.yaml"), options);
  ASSERT_EQ(outcome.exit_code, kExitOk) << outcome.message;
  const CsvTable table = CsvTable::parse(readFile(dir + "/timeseries.csv"), "timeseries.csv");
  const std::vector<std::string>& columns = table.getColumns();
  const auto column = [&](const std::string& name) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    EXPECT_NE(it, columns.end()) << name;
    return static_cast<size_t>(it - columns.begin());
  };
  const Item c1{3.0e4, {12.2, 2.44, 2.59}, {20.0, 6.0, 11.3}};
  const Item c2{5.0e4, {6.0, 4.0, 3.0}, {-15.0, -4.0, 11.5}};
  const char* g_names[3] = {"xg_m", "yg_m", "zg_m"};
  const char* i_names[3] = {"ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2"};
  int checked_after_c1 = 0, checked_after_c2 = 0;
  for (size_t r = 0; r < table.getRowCount(); ++r) {
    const double t = std::stod(table.getRow(r)[column("time_s")]);
    if ((t > 0.5 && t < 3.0) || (t > 3.5 && t < 6.0)) continue;  // during a hand-over
    const Expected e = t < 1.0   ? expectedWith({})
                       : t < 6.0 ? expectedWith({c1})
                                 : expectedWith({c1, c2});
    if (t >= 6.0) ++checked_after_c2;
    if (t >= 3.0 && t < 6.0) ++checked_after_c1;
    const auto value = [&](const char* name) { return std::stod(table.getRow(r)[column(name)]); };
    EXPECT_NEAR(value("mass_kg"), e.mass, 1e-9 * e.mass) << "t = " << t;
    for (int i = 0; i < 3; ++i) {
      // the file's 10 significant digits or more: 1e-8 relative
      EXPECT_NEAR(value(g_names[i]), e.G[i], 1e-8 * 10.0) << g_names[i] << " at t = " << t;
      EXPECT_NEAR(value(i_names[i]), e.I[i], 1e-8 * e.I[i]) << i_names[i] << " at t = " << t;
    }
  }
  EXPECT_GE(checked_after_c1, 2);
  EXPECT_GE(checked_after_c2, 4);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shipmotion
