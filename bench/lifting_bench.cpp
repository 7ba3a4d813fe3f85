// The cost of a lift on a wire (issue 12): scenarios/heavy_lift.yaml for 1 h simulated at
// accuracy 1e-6 (RK-Merson, one row a second), as shipped (the crane's prescribed body, the
// module's body on its Translation mobilizer, its wire force on both sides, the controller)
// and the same scenario without the lift (no crane, the module placed at its release time
// as a plain item), both in one run of this program so that they see the same machine.
// Counters: rtf of each (simulated / wall time), steps, evaluations (derivative
// realizations), us_per_eval of each and extra_us_per_eval, their difference: what the
// extra bodies and forces cost per evaluation. A benchmark only: no timing in unit tests.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/simulator.h"

namespace shipmotion {
namespace {

// the scenario next to this source's folder
std::string scenarioPath() {
  return (std::filesystem::path(__FILE__).parent_path().parent_path() / "scenarios" /
          "heavy_lift.yaml")
      .string();
}

struct Case {
  ScenarioModel model;
  std::unique_ptr<ShipSystem> ship;
};

Case makeCase(bool with_lift) {
  Scenario scenario = readScenario(scenarioPath());
  scenario.simulation.duration = 3600.0;
  scenario.simulation.output_interval = 1.0;
  scenario.simulation.accuracy = 1e-6;
  if (!with_lift) {
    scenario.cranes.clear();
    for (CargoSpec& item : scenario.cargo) {
      if (!item.lift) continue;
      item.load = {item.lift->release, 0.0};
      item.lift.reset();
      item.crane = "quay";
    }
  }
  Case c;
  c.model = buildScenarioModel(scenario);
  c.ship = std::make_unique<ShipSystem>(c.model.vessel);
  return c;
}

void BM_HeavyLiftHourWithAndWithoutTheLift(benchmark::State& state) {
  Case lift = makeCase(true), plain = makeCase(false);
  SimulationResult with, without;
  double wall_with = 0.0, wall_without = 0.0;
  for (auto _ : state) {
    with = simulate(*lift.ship, lift.model.options);
    without = simulate(*plain.ship, plain.model.options);
    wall_with += with.wall_time;
    wall_without += without.wall_time;
  }
  const double n = static_cast<double>(state.iterations());
  const double us_with = 1e6 * wall_with / n / static_cast<double>(with.force_evaluations);
  const double us_without = 1e6 * wall_without / n / static_cast<double>(without.force_evaluations);
  state.counters["rtf_lift"] = 3600.0 * n / wall_with;
  state.counters["rtf_plain"] = 3600.0 * n / wall_without;
  state.counters["steps_lift"] = static_cast<double>(with.steps);
  state.counters["steps_plain"] = static_cast<double>(without.steps);
  state.counters["evals_lift"] = static_cast<double>(with.force_evaluations);
  state.counters["evals_plain"] = static_cast<double>(without.force_evaluations);
  state.counters["us_per_eval_lift"] = us_with;
  state.counters["us_per_eval_plain"] = us_without;
  state.counters["extra_us_per_eval"] = us_with - us_without;
  state.counters["completed"] = with.stop_reason == StopReason::kCompleted ? 1.0 : 0.0;
}

BENCHMARK(BM_HeavyLiftHourWithAndWithoutTheLift)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
