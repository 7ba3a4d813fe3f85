// The cost of a lift on a wire (issue 12): scenarios/heavy_lift.yaml for 1 h simulated at
// accuracy 1e-6 (RK-Merson, one row a second), as shipped (the crane's prescribed body, the
// module's body on its Translation mobilizer, its wire force on both sides, the controller)
// and the same scenario without the lift (no crane, the module placed at its release time
// as a plain item), both in one run of this program so that they see the same machine.
// Counters: rtf of each (simulated / wall time), steps and wall time per step. The cost per
// evaluation is measured directly (BM_Evaluation): one realization of the whole system
// through Stage::Acceleration (every force, the crane's prescribed motion, the load body)
// at t = 270 s, mid-slew with the module hanging, repeated with the time nudged so that
// nothing is cached; us_per_eval with and without the lift, and their difference
// (extra_us_per_eval), what the extra bodies and forces cost per evaluation. (The run's
// force_evaluations counter counts each evaluation once since 2026-12-23; before, it summed
// the integrator's running realization count at every restart. Since 2026-12-24 it counts
// the loads' evaluations, each step's end included, which Simbody's integrators left out.) A
// benchmark only: no timing in unit tests.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>

#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/simulator.h"

namespace shipmotion {
namespace {

// the scenario in the source tree (__FILE__ would depend on where the build compiles it from)
std::string scenarioPath() { return SHIPMOTION_SOURCE_DIR "/scenarios/heavy_lift.yaml"; }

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
  state.counters["rtf_lift"] = 3600.0 * n / wall_with;
  state.counters["rtf_plain"] = 3600.0 * n / wall_without;
  state.counters["steps_lift"] = static_cast<double>(with.steps);
  state.counters["steps_plain"] = static_cast<double>(without.steps);
  state.counters["us_per_step_lift"] = 1e6 * wall_with / n / static_cast<double>(with.steps);
  state.counters["us_per_step_plain"] = 1e6 * wall_without / n / static_cast<double>(without.steps);
  state.counters["completed"] =
      with.stop_reason == StopReason::kCompleted && without.stop_reason == StopReason::kCompleted
          ? 1.0
          : 0.0;
}

// one realization through Acceleration at t = 270 s (the module hanging, the boom slewing)
double timeEvaluations(Case& c, int count) {
  SimTK::State s = c.ship->makeState(c.model.options.initial_pose);
  s.setTime(270.0);
  s = c.ship->applyCargoPlan(s);
  const SimTK::MultibodySystem& system = c.ship->getSystem();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    s.setTime(270.0 + 1e-9 * i);  // invalidates Time and every stage above
    system.realize(s, SimTK::Stage::Acceleration);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / count;
}

void BM_Evaluation(benchmark::State& state) {
  Case lift = makeCase(true), plain = makeCase(false);
  constexpr int kCount = 20000;
  double with = 0.0, without = 0.0;
  for (auto _ : state) {
    with += timeEvaluations(lift, kCount);
    without += timeEvaluations(plain, kCount);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["us_per_eval_lift"] = 1e6 * with / n;
  state.counters["us_per_eval_plain"] = 1e6 * without / n;
  state.counters["extra_us_per_eval"] = 1e6 * (with - without) / n;
}

BENCHMARK(BM_Evaluation)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_HeavyLiftHourWithAndWithoutTheLift)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
