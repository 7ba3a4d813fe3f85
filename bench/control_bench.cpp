// The cost of control in the loop (issue 11): 1 h of the box barge taking three containers
// by crane (bench/bench_barge.h), uncontrolled and with a PID anti-heeling pump between the
// wing tanks sampled at 10 Hz, both in one run of this program so that the ratio is of the
// same machine state. Counters: rtf of each, ratio = controlled / uncontrolled wall time
// (the goal: at most 1.5), cpu_ratio the same in this process's CPU time (steadier on
// a loaded machine), cpu_us_per_sample the controlled run's extra CPU time per sample, and
// step_ratio = controlled / uncontrolled integrator steps: the ratio's lower bound while
// every sample stops the integrator and a step costs the same in both runs.
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <memory>

#include "bench/bench_barge.h"
#include "src/simulation/simulator.h"

namespace shipmotion {
namespace {

VesselModel craneBarge(bool controlled) {
  VesselModel model = bench::makeBenchBarge(true);
  const std::vector<CargoItem> items = bench::makeBenchItems({60.0, 180.0, 300.0}, 30.0);
  BallastTank port{"wing_port", Vector3(0, 7, 2), Vector3(10, 4, 4), 120.0, 1025.0};
  BallastTank starboard{"wing_starboard", Vector3(0, -7, 2), Vector3(10, 4, 4), 120.0, 1025.0};
  auto plan = std::make_shared<CargoPlan>(items, std::vector<BallastTank>{port, starboard},
                                          std::vector<BallastTransfer>{});
  if (controlled) {
    ControllerDefinition pid;
    pid.name = "anti_heel";
    pid.signal = "roll_deg";
    pid.setpoint = makeConstant(0.0);
    pid.law.kp = 0.5;   // m^3/s per deg
    pid.law.ki = 0.01;  // m^3/s per deg s
    pid.law.output_min = -1.0;
    pid.law.output_max = 1.0;
    pid.actuator.from = 0;
    pid.actuator.to = 1;
    pid.actuator.max = 1.0;  // m^3/s
    pid.sample_period = 0.1;
    model.control = std::make_shared<ControlSystem>(std::vector<ControllerDefinition>{pid}, plan,
                                                    model.gravity);
  }
  model.cargo = plan;
  return model;
}

// this process's CPU time (s)
double cpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

SimulationOptions hourLong() {
  SimulationOptions options;
  options.duration = 3600;
  options.output_interval = 1.0;
  options.initial_pose.p_WBo = Vector3(0, 0, -bench::kT);
  return options;
}

void BM_CraneHourControlledVersusUncontrolled(benchmark::State& state) {
  ShipSystem free_ship(craneBarge(false));
  ShipSystem controlled_ship(craneBarge(true));
  const SimulationOptions options = hourLong();
  double free_wall = 0.0, controlled_wall = 0.0, free_cpu = 0.0, controlled_cpu = 0.0;
  SimulationResult free_result, controlled_result;
  for (auto _ : state) {
    const double t0 = cpuSeconds();
    free_result = simulate(free_ship, options);
    const double t1 = cpuSeconds();
    controlled_result = simulate(controlled_ship, options);
    free_cpu += t1 - t0;
    controlled_cpu += cpuSeconds() - t1;
    free_wall += free_result.wall_time;
    controlled_wall += controlled_result.wall_time;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["rtf_uncontrolled"] = options.duration * n / free_wall;
  state.counters["rtf_controlled"] = options.duration * n / controlled_wall;
  state.counters["ratio"] = controlled_wall / free_wall;
  state.counters["cpu_ratio"] = controlled_cpu / free_cpu;
  const double samples = static_cast<double>(controlled_result.control_samples);
  state.counters["cpu_us_per_sample"] = 1e6 * (controlled_cpu - free_cpu) / (n * samples);
  state.counters["step_ratio"] =
      static_cast<double>(controlled_result.steps) / static_cast<double>(free_result.steps);
  state.counters["steps_uncontrolled"] = static_cast<double>(free_result.steps);
  state.counters["steps_controlled"] = static_cast<double>(controlled_result.steps);
  state.counters["samples"] = static_cast<double>(controlled_result.control_samples);
}

BENCHMARK(BM_CraneHourControlledVersusUncontrolled)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
