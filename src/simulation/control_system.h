// The controllers of a run and their actuators (controller.h has the laws and conventions).
//
// - Sampling: controller k samples at t = n T_k exactly (n = 0, 1, ...): the simulator stops
//   the integrator there (getNextEventTime), hands the exact state's output row to
//   handleEvent, which computes the commands and holds them until the next sample
//   (zero-order hold).
// - Pumps reuse the cargo plan's ballast machinery: their flows go into a PumpSchedule that
//   the plan reads (piecewise-constant flows, tank fills exact piecewise-linear in time,
//   weight exact at every instant through CargoLoad, inertia folded into the ballast slot every
//   fold interval while any pump exists). A pump stops exactly when its source runs dry or
//   its target is full (an event between samples) with a warning, never making water
//   negative; it does not restart against that tank.
// - Moment and force actuators are external loads whose value is the held command. The
//   moment actuator is an idealisation: a pure torque source about a hull axis (a fin
//   stabiliser or an active anti-roll device without its own dynamics, lift curve or speed
//   dependence); the force actuator a force of fixed direction and point in B (a tug or a
//   thruster without its own dynamics).
// - The laws' state lives in the Simbody State (ShipSystem keeps a discrete variable of
//   getStateSize() numbers); this object mirrors the last sample for the output rows.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "forces/hull_load.h"
#include "src/loading/cargo_plan.h"
#include "src/loading/lift_plan.h"
#include "src/loading/pump_schedule.h"
#include "src/simulation/controller.h"
#include "src/simulation/row_parts.h"

namespace shipmotion {

struct ColumnReaders;
struct OutputRow;
struct SignalSources;

// a warning the controllers raise during a run (a pump stopped at an empty or full tank)
struct ControlEvent {
  double time = 0.0;  // s
  std::string message;
};

class ControlSystem {
 public:
  // plan: the cargo plan with the tanks the pumps name (its pump schedule is set here);
  // throws std::invalid_argument for a definition that cannot work (unknown tank index,
  // non-positive limit or sample period).
  ControlSystem(std::vector<ControllerDefinition> controllers, std::shared_ptr<CargoPlan> plan,
                double gravity, double fold_interval = 10.0);
  ~ControlSystem();
  ControlSystem(const ControlSystem&) = delete;
  ControlSystem& operator=(const ControlSystem&) = delete;

  const std::vector<ControllerDefinition>& getControllers() const { return controllers_; }
  // the columns of timeseries.csv the signals may name (timeseries_columns.h): from
  // construction the plan's items and tanks and the controllers' own columns (refused); the
  // scenario model sets them all (loads, wave, lifts and cranes, moorings and fenders). A
  // signal that names no column is an error at the first sample (std::invalid_argument).
  void setSignalSources(SignalSources names, ColumnReaders readers);
  // the lifts and cranes whose columns (wire tension, swing, tip) signals may name; may be null
  void setLifts(std::shared_ptr<const LiftPlan> lifts);
  // the parts of an output row the signals read (RowPart bits); every part while a signal
  // names no column
  unsigned getSignalParts() const;
  // the loads of the moment and force actuators, to add to the vessel's loads.
  std::vector<std::shared_ptr<const HullLoad>> makeActuatorLoads() const;
  // numbers of controller state in the Simbody State: ControllerState::kSize per controller.
  int getStateSize() const;
  bool hasPumps() const { return !pump_of_.empty() && schedule_->getPumps().size() > 0; }

  // a new run: flows zero, holds at their initial values, events cleared; the initial
  // state vector (getStateSize() numbers).
  std::vector<double> reset();
  // the next time after t (s) at which handleEvent must run: a sample, a pump stop or a fold.
  double getNextEventTime(double t) const;
  // whether t is a fold time of the pumps' water (the slots' inertia is then refreshed).
  bool isFoldTime(double t) const;
  // at time t with row the exact state there: samples the controllers due at t, stops pumps
  // at empty or full tanks, updates the holds; states is the State's controller vector.
  void handleEvent(double t, const OutputRow& row, std::vector<double>* states);

  // the measured value, setpoint, command and saturation flag (0 or 1) per controller, as
  // held since the last event (the timeseries columns, controller by controller).
  std::vector<double> getRowValues() const;
  // the command an external law holds from its next sample on (a stepping API's
  // set_input); throws std::invalid_argument for an unknown actuator or controller name
  // or a controller whose law is not external.
  void setExternalCommand(const std::string& name, double value);
  const std::vector<ControlEvent>& getEvents() const { return events_; }
  const PumpSchedule& getPumpSchedule() const { return *schedule_; }
  // the pump index of controller k (-1 when its actuator is not a pump; a pump pair's first)
  int getPump(int controller) const { return pump_of_.at(controller); }
  // a pump pair's second pump (-1 for any other actuator)
  int getSecondPump(int controller) const { return pair_of_.at(controller); }

  // the heeling (axis kRoll, N m about x_B) or trimming (kPitch, about y_B) moment of the
  // cargo's weight on the hull at t, from the plan: the share each hand-over has put on the
  // hull (all of an item on a ship's crane, whose hook is above it), -g w y and g w x.
  double calcCargoMoment(Dof axis, double t) const;

 private:
  struct Hold;
  // the column names and readers the signals may name and controller k's signal column
  // (timeseries_columns.h, kept out of this header: most of the project includes it)
  struct Signals;
  std::vector<ControllerDefinition> controllers_;
  std::shared_ptr<CargoPlan> plan_;
  std::shared_ptr<PumpSchedule> schedule_;
  std::unique_ptr<Signals> signals_;
  std::string signal_problem_;  // why a signal names no column; empty when all do
  double gravity_;
  double fold_interval_;
  std::vector<int> pump_of_;
  std::vector<int> pair_of_;                  // a pump pair's second pump, else -1
  std::vector<std::shared_ptr<Hold>> holds_;  // moment/force actuators' held commands
  std::vector<ControllerState> current_;
  std::vector<double> external_;
  std::vector<ControlEvent> events_;
  double pending_stop_;  // s, next pump stop (inf: none)

  void resolveSignals();
  double calcFeedForward(int k, double t) const;
  void limitsOfPump(int pump, double t, double* lower, double* upper) const;
  void limitsOfActuator(int k, double t, double* lower, double* upper) const;
  void stopPumpAtLimits(int k, int pump, double t);
  void stopPumpsAtLimits(double t);
  void predictPumpStop(double t);
  void applyCommand(int k, double t);
};

}  // namespace shipmotion
