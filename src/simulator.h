// Runs a ShipSystem in time: integrator choice, output rows at a fixed interval, and a
// clean stop on NaN, sinking or capsize that keeps the rows so far.
#pragma once

#include <string>
#include <vector>

#include "src/ship_system.h"

namespace shipmotion {

struct SimulationOptions {
  double duration = 60.0;          // s, > 0
  double output_interval = 0.1;    // s, > 0
  std::string integrator = "cpodes";  // cpodes, rk_merson, rk_feldberg, rk3, verlet
  double accuracy = 1e-6;          // relative accuracy of the integrator, in (0, 0.1]
  double capsize_heel = kPi / 2;   // rad: stop when |roll| exceeds it
  HullPose initial_pose;
  Vector6 initial_nu = Vector6::Zero();
};

// one output row: the state of the vessel at `time`.
struct OutputRow {
  double time = 0.0;                 // s
  Vector6 eta = Vector6::Zero();     // [x y z roll pitch yaw] of Bo in W (m, rad)
  Vector6 nu = Vector6::Zero();      // [u v w p q r] in B (m/s, rad/s)
  double submerged_volume = 0.0;     // m^3
  double energy = 0.0;               // J, kinetic (incl. added mass) + potential
};

enum class StopReason { kCompleted, kNotFinite, kSinking, kCapsize, kIntegratorFailure };

struct SimulationResult {
  std::vector<OutputRow> rows;
  StopReason stop_reason = StopReason::kCompleted;
  std::string stop_message;   // why the run stopped early, empty when completed
  long steps = 0;             // integrator steps taken
  long force_evaluations = 0; // realizations of the derivatives
  double wall_time = 0.0;     // s
};

// throws std::invalid_argument for an unknown integrator or an option out of range.
void validateSimulationOptions(const SimulationOptions& options);

SimulationResult simulate(ShipSystem& ship, const SimulationOptions& options);

// the names the `integrator` option accepts.
std::vector<std::string> integratorNames();

}  // namespace shipmotion
