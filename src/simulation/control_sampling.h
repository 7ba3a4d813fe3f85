// The controllers' samples during a run (control_system.h has when and what): the exact
// state's output row goes to the controllers, their new commands and law states into the
// State's discrete variable. At a sample where only discrete variables change (no cargo
// event, no fold of the pumps' water) the integrator goes on in place: no restart and no
// State copy, its step size kept; Simbody recomputes the derivatives at the sample from
// Stage::Dynamics, where the controller states invalidate the State.
#pragma once

#include <functional>

#include "src/simulation/ship_system.h"

namespace shipmotion {

struct OutputRow;

class ControlSampler {
 public:
  // row_of: the output row of an exact state realized to Velocity (every body's coordinates:
  // a hanging load's wire is a signal too)
  using RowOf = std::function<OutputRow(const SimTK::State&)>;
  ControlSampler(ShipSystem& ship, ControlSystem& control, RowOf row_of);

  // a fresh start at t = 0 (flows zero, the plan applied); the first sample is sample()'s
  SimTK::State reset(const SimTK::State& state);
  // the controllers due at the state's time sample it; the state is realized to Velocity
  void sample(SimTK::State& state);
  // a sample on the integrator's advanced state (at the sample's time), continued from
  // Stage::Dynamics
  void sampleInPlace(SimTK::Integrator& integrator);
  long getSampleCount() const { return samples_; }

 private:
  ShipSystem& ship_;
  ControlSystem& control_;
  RowOf row_of_;
  long samples_ = 0;
};

}  // namespace shipmotion
