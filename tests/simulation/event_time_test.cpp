// ctest-labels: unit
// A cargo event happens at its own time even when the integrator returns a hair before it
// (within the loop's 1e-9 s tolerance of the segment's end). Before, the cargo plan was then
// read at the state's time, just before the item was due: the item stayed out of the hull's
// bodies until the next event while its hook load already held it up, and the hull rose
// 4.4 cm during the hand-over (the 1 h loading case of bench/loading_1h.yaml at accuracy
// 1e-11, whose steps end 9.7e-10 s before the third item's event at 300 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/simulator.h"

namespace shipmotion {
namespace {

// bench/loading_1h.yaml up to the end of the third hand-over (330 s)
constexpr const char* kLoading = R"(name: loading
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [8.0, 25.0, 26.0]
  added_mass: {surge: 5.125e5, sway: 1.025e7, heave: 1.025e7, roll: 1.312e8, pitch: 6.40625e9, yaw: 6.929e9}
  damping:
    linear: {surge: 1.0e5, sway: 1.0e6, heave: 2.0e6, pitch: 1.0e9, yaw: 1.0e8}
    roll_damping_ratio: 0.05
cargo:
  - {name: c1, mass: 5.0e4, size: [12.2, 2.44, 2.59], centre_of_gravity: [-30.0, 5.0, 11.3], load: {time: 60.0, duration: 30.0}}
  - {name: c2, mass: 5.0e4, size: [12.2, 2.44, 2.59], centre_of_gravity: [0.0, -3.0, 11.3], load: {time: 180.0, duration: 30.0}}
  - {name: c3, mass: 5.0e4, size: [12.2, 2.44, 2.59], centre_of_gravity: [30.0, 2.0, 11.3], load: {time: 300.0, duration: 30.0}}
tanks:
  - {name: wing_port, centre: [0.0, 7.0, 2.0], size: [10.0, 4.0, 4.0], initial_volume: 120.0}
  - {name: wing_starboard, centre: [0.0, -7.0, 2.0], size: [10.0, 4.0, 4.0], initial_volume: 40.0}
simulation:
  duration: 340.0
  output_interval: 1.0
)";

SimulationResult runLoading(double accuracy) {
  const ScenarioModel model = buildScenarioModel(readScenarioFromString(kLoading, "loading.yaml"));
  ShipSystem ship(model.vessel);
  SimulationOptions options = model.options;
  options.accuracy = accuracy;
  return simulate(ship, options);
}

TEST(EventTime, AHandOverSinksTheHullAtEveryAccuracy) {
  // each item's weight passes from the crane's hook to the hull over 30 s, five heave
  // periods: the hull follows it quasi-statically and sinks, it never rises above its draft
  // at the hand-over's start by more than the overshoot of a 30 s ramp (below 1 mm: the
  // item adds 24 mm of draft in all). Accuracies 1e-9 to 1e-11 agree within 1e-6 m on
  // the heave (1e-9 and 1e-10 agree to 8e-8 m).
  const SimulationResult reference = runLoading(1e-9);
  for (const double accuracy : {1e-10, 1e-11}) {
    const SimulationResult result = runLoading(accuracy);
    ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
    ASSERT_EQ(result.rows.size(), reference.rows.size());
    double worst = 0.0;
    for (size_t i = 0; i < result.rows.size(); ++i) {
      worst = std::max(worst, std::abs(result.rows[i].eta[2] - reference.rows[i].eta[2]));
    }
    EXPECT_LT(worst, 1e-6) << "accuracy " << accuracy;
    for (const double t_load : {60.0, 180.0, 300.0}) {
      const double z_start = result.rows[static_cast<size_t>(t_load)].eta[2];
      double rise = 0.0;
      for (size_t i = static_cast<size_t>(t_load); i <= static_cast<size_t>(t_load) + 30; ++i) {
        rise = std::max(rise, result.rows[i].eta[2] - z_start);
      }
      EXPECT_LT(rise, 1e-3) << "accuracy " << accuracy << ", hand-over at " << t_load << " s";
      EXPECT_EQ(result.rows[static_cast<size_t>(t_load)].items_on_board,
                reference.rows[static_cast<size_t>(t_load)].items_on_board);
    }
  }
}

}  // namespace
}  // namespace shipmotion
