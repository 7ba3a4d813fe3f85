// The columns of timeseries.csv (README "Results"), in order: each with its unit, the parts
// of an output row it reads and how its value comes from the row and the run's plans. One
// table for the results writer (src/output/results_writer.h) and the controllers' signals
// (src/simulation/control_signal.h).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "forces/fender.h"
#include "forces/mooring_line.h"
#include "src/core/time_function.h"
#include "src/loading/cargo_plan.h"
#include "src/loading/lift_plan.h"
#include "src/simulation/row_parts.h"
#include "src/waves/wave_field.h"

namespace shipmotion {

struct OutputRow;

struct TimeSeriesColumn {
  std::string name;                // as in the header of timeseries.csv, its unit at the end
  std::string unit;                // SI ("1" for counts, "0/1" for flags)
  unsigned parts = kRowMotion;     // RowPart bits the value reads from the row
  bool controller_output = false;  // <controller>_measured, _setpoint, _command, _saturated
  std::function<double(const OutputRow&)> value;  // empty in a table of names only
};

// the names behind the per-entity columns, in the scenario's order (a scenario's as read,
// or a model's)
struct SignalSources {
  std::vector<std::string> items;        // on_board_<item>
  std::vector<std::string> loads;        // the loads' value columns, unit included
  bool waves = false;                    // wave_elevation_m
  std::vector<std::string> tanks;        // tank_<name>_m3
  std::vector<std::string> controllers;  // <name>_measured, _setpoint, _command, _saturated
  std::vector<std::string> lifts;        // items on wires: <item>_wire_tension_N, ...
  std::vector<std::string> cranes;       // ship's cranes: <crane>_tip_x_m, _tip_y_m, _tip_z_m
  std::vector<std::string> moorings;     // <line>_tension_N, <line>_slack
  std::vector<std::string> fenders;      // <fender>_force_N
};

// what the values read, entity by entity as in SignalSources; an entity whose reader is
// missing reads 0 (a table of names needs none)
struct ColumnReaders {
  std::shared_ptr<const CargoPlan> plan;  // items and tanks
  std::vector<TimeFunctionPtr> loads;     // one per SignalSources::loads
  std::shared_ptr<const WaveField> waves;
  std::shared_ptr<const LiftPlan> lifts;  // its cranes' tips (the wires come from the row)
  std::vector<std::shared_ptr<const MooringLine>> moorings;
  std::vector<std::shared_ptr<const Fender>> fenders;
};

// the columns of timeseries.csv; readers null: names, units and parts only.
std::vector<TimeSeriesColumn> makeTimeSeriesColumns(const SignalSources& names,
                                                    const ColumnReaders* readers = nullptr);

// an entity's name as part of a column name: letters, digits and '_' ("box-1" -> "box_1")
std::string columnWord(const std::string& name);

}  // namespace shipmotion
