// Runs a ShipSystem in time: integrator choice, output rows at a fixed interval, and a
// clean stop on NaN, sinking, capsize or a collapsing step that keeps the rows so far.
// The stop conditions and the extremes are checked at every integrator step, not only at
// the output rows.
#pragma once

#include <atomic>
#include <cmath>
#include <functional>
#include <stdexcept>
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
  // ballast water is folded into the ballast slot's rigid body every fold_interval seconds while
  // it flows (the weight is exact at every instant; the inertia lags by at most one interval)
  double ballast_fold_interval = 10.0;  // s, > 0
  bool record_energy = false;           // fill OutputRow::energy (costs one force evaluation a row)
  // every row in SimulationResult::rows (the report and the comparisons read them). false,
  // for a caller that takes the rows from `observer` as they come (timeseries.csv): only
  // the first row, the last one observed and any after it (a stop row) are kept, so that
  // the memory does not grow with the run (without an observer every row is kept)
  bool keep_rows = true;
  // called with every row once it is recorded (progress, Ctrl-C); returning false stops
  // the run cleanly with StopReason::kStoppedByCaller. May be empty.
  std::function<bool(const OutputRow&)> observer;
  // Ctrl-C: checked at every integrator step and in every force evaluation; when it is up
  // the run stops with StopReason::kStoppedByCaller at the last completed step. May be null.
  const std::atomic<bool>* interrupted = nullptr;
  // stepping from outside (the public API's Simulation, src/api/): when set, the run pauses
  // at t = 0 before the controllers' first sample, then at every time the call returns,
  // before the controllers sample there, so that a command set during the pause
  // (ControlSystem::setExternalCommand) holds from that very instant. Called with the row
  // of the exact state at the pause; returns the next pause time (s, > the row's time;
  // +inf: no more pauses) or NaN to stop the run (StopReason::kStoppedByCaller). The loop's
  // own state (rows, extremes, counters) carries on; the integrator restarts from the
  // paused State as at any event. May be empty.
  std::function<double(const OutputRow&)> pause;
  // the step-collapse guard: the run stops (kIntegratorFailure) when step_window steps in
  // a row advance the time by less than step_window * min_mean_step, i.e. more than
  // 1 / min_mean_step steps per simulated second, where the loads are beyond what the
  // integrator can follow (a run would otherwise go on for ever)
  double min_mean_step = 1e-5;  // s, > 0
  long step_window = 1000;      // steps, >= 1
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
  // per controller: measured value, setpoint, command, saturated (0/1) as held at `time`
  // (ControlSystem::getRowValues); empty without controllers
  std::vector<double> control;
  std::vector<WireReading> wires;  // one per lift (issue 12), in the lift plan's order
  // kg on the wires: lifted off and not yet landed or dropped (not in `mass`, which is the
  // hull, the items on board, the tank water and the cranes)
  double hanging_mass = 0.0;
};

// the largest magnitude of a quantity and when it occurred (value keeps its sign)
struct Extreme {
  double value = 0.0;  // in the quantity's unit
  double time = 0.0;   // s
  void update(double candidate, double t) {
    if (std::abs(candidate) > std::abs(value)) *this = {candidate, t};
  }
};

// extremes over every integrator step and every output row (the rows alone miss what
// happens between them)
struct MotionExtremes {
  Extreme heel;       // rad, eta[kRoll]
  Extreme trim;       // rad, eta[kPitch]
  Extreme draft;      // m, the deepest of draft_mid, draft_fwd and draft_aft
  Extreme hook_load;  // N
  // m, the smallest GM_T - free_surface_correction (signed) over the rows, which alone
  // compute the waterplane
  Extreme min_gm_t_fluid;
};

// a bug, not physics: a force element threw, or the driver failed for a reason other than
// the integrator's. The command reports it as an internal error (exit 4).
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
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
  std::vector<OutputRow> rows;  // every row, or those SimulationOptions::keep_rows says
  long row_count = 0;           // rows recorded, kept or not
  MotionExtremes extremes;
  StopReason stop_reason = StopReason::kCompleted;
  std::string stop_message;                  // why the run stopped early, empty when completed
  std::vector<double> event_times;           // s, cargo and ballast events handled exactly
  std::vector<ControlEvent> control_events;  // warnings of the controllers (pump stops)
  long control_samples = 0;                  // events handled for the controllers
  long steps = 0;                            // integrator steps taken
  long force_evaluations = 0;                // of the loads (ShipSystem::getForceEvaluations)
  long integrator_switches = 0;              // integrator "auto" between its methods
  double wall_time = 0.0;                    // s
};

// throws std::invalid_argument for an unknown integrator or an option out of range.
void validateSimulationOptions(const SimulationOptions& options);

// Stops on physics (NaN, sinking, capsize), on an integrator failure or a collapsing step
// (kIntegratorFailure, with the reason) and on the caller's request. Throws
// std::invalid_argument for bad options and InternalError, with the original message, when
// a force element throws or anything else fails that is not the integrator's doing.
SimulationResult simulate(ShipSystem& ship, const SimulationOptions& options);

// the names the `integrator` option accepts.
std::vector<std::string> integratorNames();

}  // namespace shipmotion
