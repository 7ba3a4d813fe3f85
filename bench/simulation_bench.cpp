// Real-time factor of the Simbody vessel (issues 2 and 4): 1 h of simulated time of the
// box barge, (a) roll decay for each integrator, (b) three containers loaded by crane and
// a ballast transfer, with RK-Merson, RK-Feldberg, CPodes and "auto" (RK-Merson and ROS2).
// Counters: rtf = simulated / wall time, steps, force evaluations, and us per evaluation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "bench/bench_barge.h"
#include "src/simulation/simulator.h"

namespace shipmotion {
namespace {

using bench::kKG;
using bench::kT;

VesselModel makeBarge() { return bench::makeBenchBarge(true); }

SimulationOptions hourLong(const std::string& integrator) {
  SimulationOptions options;
  options.integrator = integrator;
  options.accuracy = 1e-6;
  options.duration = 3600;
  options.output_interval = 1.0;
  options.initial_pose.p_WBo = Vector3(0, 0, -kT);
  return options;
}

void report(benchmark::State& state, const SimulationResult& result, double duration) {
  state.counters["rtf"] = duration / result.wall_time;
  state.counters["steps"] = static_cast<double>(result.steps);
  state.counters["evaluations"] = static_cast<double>(result.force_evaluations);
  state.counters["us_per_evaluation"] = 1e6 * result.wall_time / result.force_evaluations;
}

void BM_RollDecayOneHour(benchmark::State& state, const std::string& integrator) {
  ShipSystem ship(makeBarge());
  SimulationOptions options = hourLong(integrator);
  const Matrix3 R = toEigen(rotationFromRollPitchYaw(degToRad(5.0), 0, 0));
  options.initial_pose.R_WB = R;
  options.initial_pose.p_WBo = Vector3(0, 0, kKG - kT) - R * Vector3(0, 0, kKG);
  SimulationResult result;
  for (auto _ : state) result = simulate(ship, options);
  report(state, result, options.duration);
}

void BM_CraneLoadingAndBallastOneHour(benchmark::State& state, const std::string& integrator) {
  VesselModel model = makeBarge();
  const std::vector<CargoItem> items = bench::makeBenchItems({60.0, 180.0, 300.0}, 30.0);
  BallastTank port{"wing_port", Vector3(0, 7, 2), Vector3(10, 4, 4), 120.0, 1025.0};
  BallastTank starboard{"wing_starboard", Vector3(0, -7, 2), Vector3(10, 4, 4), 40.0, 1025.0};
  model.cargo = std::make_shared<CargoPlan>(items, std::vector<BallastTank>{port, starboard},
                                            std::vector<BallastTransfer>{{0, 1, 600, 40, 0.2}});
  ShipSystem ship(model);
  const SimulationOptions options = hourLong(integrator);
  SimulationResult result;
  for (auto _ : state) result = simulate(ship, options);
  report(state, result, options.duration);
  state.counters["events"] = static_cast<double>(result.event_times.size());
}

BENCHMARK_CAPTURE(BM_RollDecayOneHour, cpodes, std::string("cpodes"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RollDecayOneHour, rk_merson, std::string("rk_merson"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RollDecayOneHour, rk_feldberg, std::string("rk_feldberg"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RollDecayOneHour, rk3, std::string("rk3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RollDecayOneHour, auto, std::string("auto")) -> Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CraneLoadingAndBallastOneHour, cpodes, std::string("cpodes"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CraneLoadingAndBallastOneHour, rk_merson, std::string("rk_merson"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CraneLoadingAndBallastOneHour, rk_feldberg, std::string("rk_feldberg"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CraneLoadingAndBallastOneHour, auto, std::string("auto"))
    -> Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
