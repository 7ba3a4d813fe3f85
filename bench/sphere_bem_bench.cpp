// Real-time factor of the BEM sphere (issue 13): 1 h of the Capytaine sphere
// (../shared/reference/bem/capytaine-sphere) in a 100-component JONSWAP sea (Hs 2 m, Tp 8 s,
// head seas, water 50 m deep), linear excitation, with the radiation memory by direct
// convolution and by the state space, each with the mesh's exact hydrostatics and with the
// linear ones (vessel.hydrodynamics.hydrostatics). Counters: rtf_cpu = simulated / CPU time of the
// process (the figure to quote on a shared machine), rtf = simulated / wall time, steps,
// force evaluations, us (CPU) per evaluation, and the state-space order. Skips (with a message
// naming the folder) when the reference data are absent.
#include <benchmark/benchmark.h>

#include <ctime>
#include <filesystem>
#include <string>

#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"
#include "src/simulation/simulator.h"

namespace shipmotion {
namespace {

const std::string kSphereDir = SHIPMOTION_SOURCE_DIR "/../shared/reference/bem/capytaine-sphere";

// resolution: the sphere mesh's latitude bands (0: the default 32, 4096 triangles)
std::string scenarioText(const std::string& radiation, int resolution,
                         const std::string& hydrostatics) {
  return "name: sphere-jonswap\nenvironment:\n  water_density: 1000.0\n"
         "  waves: {type: jonswap, significant_height: 2.0, peak_period: 8.0, heading_deg: 0, "
         "components: 100, water_depth: 50.0, ramp_time: 20.0}\n"
         "vessel:\n  hull: {type: sphere, radius: 5.0, resolution: " +
         std::to_string(resolution) +
         "}\n  mass: 2.618e5\n"
         "  centre_of_gravity: [0.0, 0.0, 3.0]\n  radii_of_gyration: [3.0, 3.0, 3.0]\n"
         "  surge_form_factor: -1\n"
         "  damping: {linear: {surge: 2.0e4, sway: 2.0e4, yaw: 1.0e5}}\n"
         "  hydrodynamics: {file: " +
         kSphereDir + "/sphere_hydrodynamics.nc, format: capytaine, radiation: " + radiation +
         ", hydrostatics: " + hydrostatics +
         ", origin: [0, 0, 5], rotation_centre: [0, 0, -2]}\n"
         "simulation:\n  duration: 3600.0\n  output_interval: 1.0\n";
}

void BM_SphereJonswapOneHour(benchmark::State& state, const std::string& radiation, int resolution,
                             const std::string& hydrostatics) {
  if (!std::filesystem::exists(kSphereDir)) {
    state.SkipWithError((kSphereDir + " is absent").c_str());
    return;
  }
  const Scenario scenario = readScenarioFromString(
      scenarioText(radiation, resolution, hydrostatics), kSphereDir + "/b.yaml");
  ScenarioModel model = buildScenarioModel(scenario);
  ShipSystem ship(model.vessel);
  SimulationResult result;
  double cpu = 0.0;  // s of CPU time of the process (one thread)
  for (auto _ : state) {
    timespec start{}, end{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &start);
    result = simulate(ship, model.options);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &end);
    cpu = static_cast<double>(end.tv_sec - start.tv_sec) + 1e-9 * (end.tv_nsec - start.tv_nsec);
  }
  state.counters["rtf_cpu"] = model.options.duration / cpu;
  state.counters["rtf"] = model.options.duration / result.wall_time;
  state.counters["steps"] = static_cast<double>(result.steps);
  state.counters["evaluations"] = static_cast<double>(result.force_evaluations);
  state.counters["us_per_evaluation"] = 1e6 * cpu / result.force_evaluations;
  state.counters["states"] =
      model.vessel.radiation ? model.vessel.radiation->state_space.order() : 0.0;
}

BENCHMARK_CAPTURE(BM_SphereJonswapOneHour, convolution, std::string("convolution"), 0,
                  std::string("nonlinear"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SphereJonswapOneHour, state_space, std::string("state_space"), 0,
                  std::string("nonlinear"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
// the exact hydrostatics of the mesh were ~74 % of the instructions (callgrind): a mesh of
// 16 bands (1024 triangles) shows what a coarser hull costs, linear hydrostatics what the
// Cummins equation with C x costs
BENCHMARK_CAPTURE(BM_SphereJonswapOneHour, state_space_16_bands, std::string("state_space"), 16,
                  std::string("nonlinear"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SphereJonswapOneHour, convolution_linear_hydrostatics,
                  std::string("convolution"), 0, std::string("linear"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SphereJonswapOneHour, state_space_linear_hydrostatics,
                  std::string("state_space"), 0, std::string("linear"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
