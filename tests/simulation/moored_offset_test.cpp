// ctest-labels: analytic
// A moored vessel under a constant lateral force settles where the lines' pull balances it
// (forces/mooring_line.h, PHYSICS.md section 5), and a vessel pushed against the quay
// settles on its fenders at F / sum k (forces/fender.h): the full Simbody model against the
// static closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"
#include "src/simulation/simulator.h"

namespace shipmotion {
namespace {

// the box barge with four linear lines to the quay on its port side, all horizontal at the
// waterline (fairleads at z_B = 5 m on the draft of 5 m, anchors at z_W = 0) and just taut
// at the start; a lateral force to starboard acting at the same height, so that lines and
// force make no heeling couple; fore-aft symmetric, so no surge and no yaw. Sway damping
// near critical (zeta = 1.6e7 / (2 sqrt(K (m + A22))) = 0.98) settles it within the run.
const char* kMooredBarge = R"(name: moored-offset
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {sway: 1.0e7}
  damping:
    linear: {surge: 1.0e7, sway: 1.6e7, heave: 4.0e6, pitch: 4.0e9, yaw: 1.0e10}
    roll_damping_ratio: 0.3
moorings:
  - {name: fwd_spring, fairlead: [40.0, 10.0, 5.0], anchor: [58.0, 34.0, 0.0], length: 30.0, stiffness: 1.0e6}
  - {name: aft_spring, fairlead: [-40.0, 10.0, 5.0], anchor: [-58.0, 34.0, 0.0], length: 30.0, stiffness: 1.0e6}
  - {name: fwd_breast, fairlead: [20.0, 10.0, 5.0], anchor: [20.0, 30.0, 0.0], length: 20.0, stiffness: 1.0e6}
  - {name: aft_breast, fairlead: [-20.0, 10.0, 5.0], anchor: [-20.0, 30.0, 0.0], length: 20.0, stiffness: 1.0e6}
loads:
  - {type: force, name: wind, value: {type: ramp, start: 0.0, duration: 10.0, to: 3.28e5}, direction: [0.0, -1.0, 0.0], frame: world, point: [0.0, 0.0, 5.0]}
simulation: {duration: 150.0, output_interval: 10.0}
)";

constexpr double kForce = 3.28e5;  // N, to starboard
constexpr double kLine = 1.0e6;    // N/m

// the lines' pull to port with Bo moved by y (m) in sway: sum k (d - L0) (dy - y) / d with
// the exact geometry of each line (anchor - fairlead = (dx, dy) at the start)
double linePull(double y) {
  const double dx[] = {18.0, 18.0, 0.0, 0.0}, dy[] = {24.0, 24.0, 20.0, 20.0};
  const double L0[] = {30.0, 30.0, 20.0, 20.0};
  double pull = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double d = std::hypot(dx[i], dy[i] - y);
    if (d > L0[i]) pull += kLine * (d - L0[i]) * (dy[i] - y) / d;
  }
  return pull;
}

// the static offset: linePull(y) = F, by bisection (the pull rises monotonically as y falls)
double staticOffset(double force) {
  double lo = -1.0, hi = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (linePull(mid) > force ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SimulationResult run(const std::string& yaml) {
  const ScenarioModel model = buildScenarioModel(readScenarioFromString(yaml, "moored.yaml"));
  ShipSystem ship(model.vessel);
  return simulate(ship, model.options);
}

TEST(MooredOffset, LateralForceSettlesAtTheOffsetTheLinesPredict) {
  const double expected = staticOffset(kForce);
  // the small-offset stiffness K = sum k n_y^2 = 2 k (24/30)^2 + 2 k gives 0.1 m; the exact
  // geometry differs from it by a little (the springs turn as the barge moves)
  EXPECT_NEAR(expected, -kForce / (2 * kLine * 0.64 + 2 * kLine), 2e-3);
  const SimulationResult result = run(kMooredBarge);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const OutputRow& last = result.rows.back();
  // 1% as the issue asks; the run itself (accuracy 1e-6, settled to e^-50) is far closer
  EXPECT_NEAR(last.eta[kSway], expected, 0.01 * std::fabs(expected));
  std::cout << "sway " << last.eta[kSway] << " m, static " << expected << " m, relative error "
            << (last.eta[kSway] - expected) / expected << "\n";
  // no surge, no yaw (symmetric: only the integrator's error, ~1e-6 m), and at rest
  EXPECT_NEAR(last.eta[kSurge], 0.0, 1e-4);
  EXPECT_NEAR(last.eta[kYaw], 0.0, 1e-7);
  EXPECT_NEAR(last.nu[kSway], 0.0, 1e-5);
}

TEST(MooredOffset, PushedAgainstTwoFendersSettlesAtForceOverStiffness) {
  // no lines; two linear fenders whose faces touch the port side at the start, the force now
  // to port (towards the quay): delta = F / (2 k_f)
  std::string yaml = kMooredBarge;
  const size_t from = yaml.find("moorings:"), to = yaml.find("loads:");
  yaml.replace(from, to - from, R"(fenders:
  - {name: fwd_fender, position: [25.0, 10.0, 0.0], normal: [0.0, -1.0, 0.0], hull_point: [25.0, 10.0, 5.0], stiffness: 2.0e6}
  - {name: aft_fender, position: [-25.0, 10.0, 0.0], normal: [0.0, -1.0, 0.0], hull_point: [-25.0, 10.0, 5.0], stiffness: 2.0e6}
)");
  yaml.replace(yaml.find("direction: [0.0, -1.0, 0.0]"), 27, "direction: [0.0, 1.0, 0.0]");
  const SimulationResult result = run(yaml);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double expected = kForce / (2 * 2.0e6);
  EXPECT_NEAR(result.rows.back().eta[kSway], expected, 0.01 * expected);
}

TEST(MooredOffset, UndampedLinesAndFendersConserveEnergy) {
  // no damping anywhere, no load: pretensioned lines pull the barge against fenders on
  // tables, it bounces between them (lines and fenders turn taut, slack, touched and clear
  // over the run, the kinks of their laws included); lines and fenders are conservative, so
  // kinetic + gravity + hydrostatic + line and fender energy stays constant. Tolerance: the
  // integrator's accuracy 1e-8 over ~20 oscillations, relative to the energy that moves
  // (~1e5 J), far below the energy a dropped term would add or remove (the pretension's
  // work, ~1e4 J)
  std::string yaml = kMooredBarge;
  const size_t from = yaml.find("  damping:"), to = yaml.find("moorings:");
  yaml.replace(from, to - from, "");
  const auto replaceAll = [&yaml](const std::string& a, const std::string& b) {
    for (size_t at = yaml.find(a); at != std::string::npos; at = yaml.find(a, at + b.size()))
      yaml.replace(at, a.size(), b);
  };
  replaceAll("length: 30.0, stiffness: 1.0e6",
             "pretension: 1.0e5, table: [[0.2, 1.0e5], [0.5, 4.0e5]]");
  replaceAll("length: 20.0, stiffness: 1.0e6", "pretension: 1.0e5, stiffness: 5.0e5");
  const size_t loads = yaml.find("loads:"), sim = yaml.find("simulation:");
  yaml.replace(loads, sim - loads, R"(fenders:
  - {name: fwd_fender, position: [25.0, 10.2, 0.0], normal: [0.0, -1.0, 0.0], hull_point: [25.0, 10.0, 5.0], table: [[0.1, 1.0e5], [0.3, 5.0e5]]}
  - {name: aft_fender, position: [-25.0, 10.2, 0.0], normal: [0.0, -1.0, 0.0], hull_point: [-25.0, 10.0, 5.0], stiffness: 1.0e6}
)");
  yaml.replace(yaml.find("simulation: {duration: 150.0, output_interval: 10.0}"), 52,
               "simulation: {duration: 300.0, output_interval: 1.0, accuracy: 1.0e-8}");
  ScenarioModel model = buildScenarioModel(readScenarioFromString(yaml, "energy.yaml"));
  model.options.record_energy = true;
  ShipSystem ship(model.vessel);
  const SimulationResult result = simulate(ship, model.options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  double lo = result.rows.front().energy, hi = lo, y_min = 0.0, y_max = 0.0;
  for (const OutputRow& row : result.rows) {
    lo = std::min(lo, row.energy);
    hi = std::max(hi, row.energy);
    y_min = std::min(y_min, row.eta[kSway]);
    y_max = std::max(y_max, row.eta[kSway]);
  }
  // it did move: towards the quay into the fenders (faces 0.2 m off the hull at the start)
  EXPECT_GT(y_max, 0.2);
  EXPECT_NEAR(hi - lo, 0.0, 10.0);
  std::cout << "energy drift " << hi - lo << " J, sway " << y_min << " .. " << y_max << " m\n";
}

}  // namespace
}  // namespace shipmotion
