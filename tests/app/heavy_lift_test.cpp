// ctest-labels: regression
// scenarios/heavy_lift.yaml end to end (issue 12): the run writes its files and the report's
// lifting section, the module hangs on its wire and is landed, the counter-ballast keeps
// the heel small, the barge settles at the static equilibrium of its final loading condition
// and its lines and fenders hold it at the quay; hydrostatics writes the lifting criteria.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "src/core/conventions.h"
#include "src/core/output_files.h"
#include "tests/support/box_equilibrium.h"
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
  // landed: on board and in mass_kg, nothing hanging; the counter-ballast kept the heel
  // small throughout (the lifting criterion's 10 deg is far; a wrong-signed pump or a lost
  // counter-ballast shows as degrees: the 200 t module at the 22 m tip is worth 6.6 deg)
  EXPECT_EQ(value(last, "items_on_board"), 1.0);
  EXPECT_NEAR(value(last, "mass_kg") - value(0, "mass_kg"), 200000.0, 1e-6 * 1e7);
  double max_heel = 0.0;
  for (size_t i = 0; i <= last; ++i) max_heel = std::max(max_heel, std::fabs(value(i, "roll_deg")));
  EXPECT_LT(max_heel, 1.5);
  // settled at the end at the exact equilibrium of the loading condition (the box's
  // wall-sided floating equilibrium, tests/support/box_equilibrium.h), computed row by row
  // from the scenario's data: lightship 9,000 t at (0, 0, 5.5); the module at its slot; the
  // crane's 40 t at its G at slew 180, luff 50 (pedestal + 12.5 m (-cos 50, 0, sin 50)); the
  // tank water as the row has it, each tank a block on its floor (z = 0.5 m) at y = +-8 m.
  // The PID pump drives the roll towards 0, so a spurious moment shows as the static heel of
  // the water it pumped against it (0.11 deg when the crane's weight was missing from the
  // added-mass correction). The mean over [410, 450] s of roll minus its static heel: the
  // roll left by the landing and the pump (+-0.02 deg, decay time 1 / (zeta omega) = 13 s)
  // averages over five roll periods to a few thousandths; the lines' vertical components
  // (the bollards within 0.1 m of the fairleads' height, 15-25 m away) heel the barge by
  // less than 0.005 deg; the pump's slow change of the water (0.15 m^3/s) lags by less than
  // 0.002 deg: 0.02 deg.
  testing::BoxBarge box;
  box.KG = 5.5;
  box.T = 9.0e6 / (box.rho * box.L * box.B);  // the lightship as the box's own mass
  const double luff = degToRad(50.0);
  const Vector3 crane_G =
      Vector3(0.0, 6.0, 10.0) + 12.5 * Vector3(-std::cos(luff), 0.0, std::sin(luff));
  const double tank_area = 30.0 * 4.0;
  const auto staticAttitude = [&](size_t row) {
    const double port = value(row, "tank_wing_port_m3"), stbd = value(row, "tank_wing_stbd_m3");
    return testing::boxEquilibrium(
        box, {{200000.0, Vector3(-16.07, 6.0, 12.0)},
              {40000.0, crane_G},
              {1025.0 * port, Vector3(0.0, 8.0, 0.5 + port / tank_area / 2)},
              {1025.0 * stbd, Vector3(0.0, -8.0, 0.5 + stbd / tank_area / 2)}});
  };
  double roll_error = 0.0, pitch_error = 0.0;
  int n = 0;
  for (size_t i = 0; i <= last; ++i) {
    if (value(i, "time_s") < 410.0) continue;
    const testing::Attitude expected = staticAttitude(i);
    roll_error += value(i, "roll_deg") - radToDeg(expected.roll);
    pitch_error += value(i, "pitch_deg") - radToDeg(expected.pitch);
    ++n;
  }
  ASSERT_GT(n, 40);
  EXPECT_NEAR(roll_error / n, 0.0, 0.02);
  EXPECT_NEAR(pitch_error / n, 0.0, 0.02);
  EXPECT_LT(staticAttitude(last).pitch, degToRad(-0.1));  // not trivial: trimmed by the stern
  // moored: the lines and fenders hold the barge at the quay in surge, sway and yaw while it
  // lifts (with the linear damping that stood in for them it had drifted 2.3 m in sway and
  // turned 0.3 deg). Sway where the hull bears on the fenders, at the deck edge (0, 10, 10)
  // in B: Bo's own sway is mostly the heel about that edge, 10 m sin(heel). The wire's
  // horizontal pull, m g sin(swing) = 40 kN at the 1.2 deg the module swings, against the
  // fenders' 2 MN/m and the lines' 0.8 MN/m is 1.5 cm; the heel's rocking on the fenders
  // adds some cm: 0.15 m bounds it. Surge against the springs' 1 MN/m: a few cm. Yaw against
  // 2e9 N m/rad of fenders and breast lines, the wire's pull 16 m aft: 0.02 deg at most
  // (bounded by 0.05 deg).
  double max_surge = 0.0, max_sway = 0.0, max_yaw = 0.0;
  for (size_t i = 0; i <= last; ++i) {
    const double heel = degToRad(value(i, "roll_deg"));
    const double deck_edge = value(i, "y_m") + 10.0 * std::cos(heel) - 10.0 * std::sin(heel) - 10.0;
    max_surge = std::max(max_surge, std::fabs(value(i, "x_m")));
    max_sway = std::max(max_sway, std::fabs(deck_edge));
    max_yaw = std::max(max_yaw, std::fabs(value(i, "yaw_deg")));
  }
  EXPECT_LT(max_surge, 0.05);
  EXPECT_LT(max_sway, 0.15);
  EXPECT_LT(max_yaw, 0.05);
  for (const char* line :
       {"bow_line", "stern_line", "fwd_spring", "aft_spring", "fwd_breast", "aft_breast"}) {
    EXPECT_GT(value(last, std::string(line) + "_tension_N"), 0.0) << line;
  }
  EXPECT_NE(report.find("Mooring line tensions"), std::string::npos);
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
