// The stop conditions of a run, checked at the end of every integrator step (the
// integrator's own states), and the extremes over the steps: a non-finite state, a capsize
// (stopped at the crossing of the limit), a hull wholly under water, a collapsing step
// and the caller's interrupt (Ctrl-C).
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

  bool isSubmerged(const HullMotion& motion) const;
  void updateExtremes(const HullMotion& motion, const Vector3& rpy, double t,
                      MotionExtremes* extremes) const;
  void findCapsize(const Knot& previous, const Knot& current, StepStop* found) const;
  void checkCollapse(const Knot& current, long steps, StepStop* found);
};

// the caller's interrupt flag (options.interrupted) is up
bool isInterrupted(const SimulationOptions& options);

}  // namespace shipmotion
