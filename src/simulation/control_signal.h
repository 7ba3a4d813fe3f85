// The signals a controller can measure: columns of timeseries.csv, in that column's unit,
// taken from an output row of the run, the cargo plan (tank volumes, items on board) and
// the lift plan (wires, crane tips).
#pragma once

#include <string>
#include <vector>

namespace shipmotion {

struct OutputRow;
class CargoPlan;
struct LiftPlan;

// the names behind the per-tank, per-item, per-lift and per-crane columns
struct SignalSources {
  std::vector<std::string> tanks;   // tank_<name>_m3
  std::vector<std::string> items;   // on_board_<item>
  std::vector<std::string> lifts;   // items on wires: <item>_wire_tension_N, _swing_deg, ...
  std::vector<std::string> cranes;  // ship's cranes: <crane>_tip_x_m, _tip_y_m, _tip_z_m
};

// the names a controller's `signal` accepts: every column of timeseries.csv but time_s,
// the external loads' values, the wave elevation and the controllers' own columns.
std::vector<std::string> controlSignalNames(const SignalSources& sources);

// the physical range of a signal's setpoint (signal unit): +-90 deg for roll_deg and
// pitch_deg, unlimited (+-inf) for the others.
void controlSignalRange(const std::string& signal, double* lo, double* hi);

// the signal's value in row (plan, lifts: may be null when there are none); throws
// std::invalid_argument for an unknown name.
double readControlSignal(const std::string& signal, const OutputRow& row, const CargoPlan* plan,
                         const LiftPlan* lifts = nullptr);

}  // namespace shipmotion
