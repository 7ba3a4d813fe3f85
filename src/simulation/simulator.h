// Runs a ShipSystem in time: integrator choice, output rows at a fixed interval, and a
// clean stop on NaN, sinking or capsize that keeps the rows so far.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "src/simulation/ship_system.h"

namespace shipmotion {

struct OutputRow;

struct SimulationOptions {
  double duration = 60.0;                // s, > 0
  double output_interval = 0.1;          // s, > 0
  std::string integrator = "rk_merson";  // default chosen by bench/simulation_bench
  double accuracy = 1e-6;                // relative accuracy of the integrator, in (0, 0.1]
  double capsize_heel = kPi / 2;         // rad: stop when |roll| exceeds it
  HullPose initial_pose;
  Vector6 initial_nu = Vector6::Zero();
  // ballast water is folded into the tanks' rigid slots every fold_interval seconds while
  // it flows (the weight is exact at every instant; the inertia lags by at most one interval)
  double ballast_fold_interval = 10.0;  // s, > 0
  bool record_energy = false;           // fill OutputRow::energy (costs one force evaluation a row)
  // called with every row once it is recorded (progress, Ctrl-C); returning false stops
  // the run cleanly with StopReason::kStoppedByCaller. May be empty.
  std::function<bool(const OutputRow&)> observer;
};

// one output row: the state of the vessel at `time`.
struct OutputRow {
  double time = 0.0;              // s
  Vector6 eta = Vector6::Zero();  // [x y z roll pitch yaw] of Bo in W (m, rad)
  Vector6 nu = Vector6::Zero();   // [u v w p q r] in B (m/s, rad/s)
  double submerged_volume = 0.0;  // m^3
  double energy = 0.0;            // J, kinetic (incl. added mass) + potential
  // loading condition
  MassProperties mass;     // rigid mass of the vessel now, G and inertia in B
  double draft_mid = 0.0;  // m, keel to water plane along z_B at midship (a draft mark)
  double draft_fwd = 0.0;  // m, likewise at the forward end of the hull (max x)
  double draft_aft = 0.0;  // m, at the aft end (min x)
  double GM_T = 0.0;       // m, from the current waterplane: z_C + I_T / V - z_G
  double GM_L = 0.0;       // m, likewise about the transverse axis
  double free_surface_correction = 0.0;  // m, sum(rho_w i_t) / Delta, to subtract from GM_T
  double hook_load = 0.0;                // N carried by the crane hooks
  int items_on_board = 0;                // cargo items attached to the hull
};

enum class StopReason {
  kCompleted,
  kNotFinite,
  kSinking,
  kCapsize,
  kIntegratorFailure,
  kStoppedByCaller,
};

struct SimulationResult {
  std::vector<OutputRow> rows;
  StopReason stop_reason = StopReason::kCompleted;
  std::string stop_message;         // why the run stopped early, empty when completed
  std::vector<double> event_times;  // s, cargo and ballast events handled exactly
  long steps = 0;                   // integrator steps taken
  long force_evaluations = 0;       // realizations of the derivatives
  double wall_time = 0.0;           // s
};

// throws std::invalid_argument for an unknown integrator or an option out of range.
void validateSimulationOptions(const SimulationOptions& options);

SimulationResult simulate(ShipSystem& ship, const SimulationOptions& options);

// the names the `integrator` option accepts.
std::vector<std::string> integratorNames();

}  // namespace shipmotion
