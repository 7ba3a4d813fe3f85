// The stop conditions of a run, checked at its start and at the end of every integrator
// step (the integrator's own states), and the extremes over the steps: a non-finite state,
// a capsize (stopped at the crossing of the limit), a hull wholly under water, a collapsing
// step and the caller's interrupt (Ctrl-C).
//
// The output rows are not checked again: a row is the cubic interpolant between the start
// of a step and its end, both checked here. A non-finite end stops the run before any row
// of its step (each would be a mix with the non-finite end); a capsize within the step
// stops it at the crossing, before the rows after it; a sinking stops it at the step's end.
// What the interpolant alone could show, a heel past the limit between two step ends that
// are both within it, is the interpolant's excursion between two states that passed: a
// check of the rows would stop there only when an output time happened to fall on it, so
// that the stop would depend on the output interval (it must not: the capsize time is the
// same whatever the rows, simulator_stops_test.cpp).
#pragma once

#include <string>
#include <vector>

#include "src/simulation/row_maker.h"
#include "src/simulation/simulator.h"
#include "src/simulation/step_knots.h"

namespace shipmotion {

// a stop found at the end of an integrator step
struct StepStop {
  StopReason reason = StopReason::kCompleted;  // kCompleted: no stop
  double time = 0.0;                           // s
  HullMotion motion;                           // the state at `time`
  bool exact = false;  // `time` is the end of the step (the integrator's own state)
  bool record_row = true;
  // s: the step's rows before this time are kept (`time`, but the step's start when its end
  // is non-finite)
  double rows_until = 0.0;
  std::string message;
};

class StepStopCheck {
 public:
  StepStopCheck(const RowMaker& row_maker, const VesselModel& model,
                const SimulationOptions& options);

  // the stop at the end of the step previous -> current, if any; `steps`: the run's steps
  // so far, for the step-collapse guard. The extremes take the step's end, unless it
  // capsized (a capsize's extremes end at its crossing, with the stop row).
  StepStop check(const Knot& previous, const Knot& current, long steps, MotionExtremes* extremes);
  // the stop at the start of the run, if any: non-finite, capsized or under water from the
  // outset (its row is the record; it has the extremes)
  StepStop checkStart(const Knot& start) const;

  // why the hull cannot be followed, when the reason is plain (else empty)
  std::string collapseHint(const HullMotion& motion) const;

  double getHullVolume() const { return hull_volume_; }  // m^3, the whole hull's

 private:
  const RowMaker& row_maker_;
  const VesselModel& model_;
  const SimulationOptions& options_;
  double hull_volume_;
  // the hull's vertices in B, highest first: a floating hull is found above water after
  // one or a few of them
  std::vector<Vector3> vertices_;
  // the step-collapse guard's window: total steps and time at its start
  long window_steps_ = 0;
  double window_time_ = 0.0;

  StepStop noStopAt(const Knot& knot) const;
  void setNotFinite(const Knot& previous, StepStop* found) const;
  void setSinking(StepStop* found) const;
  bool isSubmerged(const HullMotion& motion) const;
  void updateExtremes(const HullMotion& motion, const Vector3& rpy, double t,
                      MotionExtremes* extremes) const;
  void findCapsize(const Knot& previous, const Knot& current, StepStop* found) const;
  void checkCollapse(const Knot& current, long steps, StepStop* found);
};

// the caller's interrupt flag (options.interrupted) is up
bool isInterrupted(const SimulationOptions& options);

}  // namespace shipmotion
