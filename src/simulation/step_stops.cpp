#include "src/simulation/step_stops.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shipmotion {

StepStopCheck::StepStopCheck(const RowMaker& row_maker, const VesselModel& model,
                             const SimulationOptions& options)
    : row_maker_(row_maker),
      model_(model),
      options_(options),
      hull_volume_(enclosedVolume(row_maker.getHydrostatics().getMesh())),
      vertices_(row_maker.getHydrostatics().getMesh().vertices.begin(),
                row_maker.getHydrostatics().getMesh().vertices.end()) {
  std::sort(vertices_.begin(), vertices_.end(),
            [](const Vector3& a, const Vector3& b) { return a.z() > b.z(); });
}

StepStop StepStopCheck::check(const Knot& previous, const Knot& current, long steps,
                              MotionExtremes* extremes) {
  StepStop found = noStopAt(current);
  if (!isFinite(current)) {
    setNotFinite(previous, &found);
    return found;
  }
  const Vector3 rpy = rollPitchYawFromRotation(found.motion.R_WB);
  const bool capsized = std::abs(rpy[0]) > options_.capsize_heel;
  if (!capsized) updateExtremes(found.motion, rpy, current.t, extremes);
  if (capsized) {
    findCapsize(previous, current, &found);
  } else if (isSubmerged(found.motion)) {
    setSinking(&found);
  } else {
    checkCollapse(current, steps, &found);
  }
  if (found.reason == StopReason::kCompleted && isInterrupted(options_)) {
    std::ostringstream out;
    out << "stopped by the caller at t = " << current.t << " s";
    found.reason = StopReason::kStoppedByCaller;
    found.record_row = false;
    found.message = out.str();
  }
  return found;
}

StepStop StepStopCheck::checkStart(const Knot& start) const {
  StepStop found = noStopAt(start);
  if (!isFinite(start)) {
    setNotFinite(start, &found);
  } else if (std::abs(heelOf(found.motion)) > options_.capsize_heel) {
    findCapsize(start, start, &found);
  } else if (isSubmerged(found.motion)) {
    setSinking(&found);
  }
  return found;
}

std::string StepStopCheck::collapseHint(const HullMotion& motion) const {
  if (!motion.p_WBo.allFinite()) return "";
  return row_maker_.getHydrostatics().calcSubmerged(motion).volume > 0.0
             ? ""
             : " (the hull is out of the water)";
}

// no stop yet: the state at the knot (a step's end)
StepStop StepStopCheck::noStopAt(const Knot& knot) const {
  StepStop found;
  found.time = knot.t;
  found.exact = true;
  found.rows_until = knot.t;
  found.motion = knotMotion(knot);
  return found;
}

// the state or its rates (the interpolant's slopes) became non-finite within the step
// previous -> current: none of its rows can be interpolated
void StepStopCheck::setNotFinite(const Knot& previous, StepStop* found) const {
  std::ostringstream out;
  out << "the state became non-finite (NaN or infinite) at t = " << found->time << " s";
  found->reason = StopReason::kNotFinite;
  found->rows_until = previous.t;
  found->message = out.str();
}

void StepStopCheck::setSinking(StepStop* found) const {
  std::ostringstream out;
  out << "the vessel sank at t = " << found->time << " s: the whole hull (" << hull_volume_
      << " m^3) is under water";
  found->reason = StopReason::kSinking;
  found->message = out.str();
}

// every vertex of the hull below the calm water plane (z_W < 0)
bool StepStopCheck::isSubmerged(const HullMotion& motion) const {
  const Vector3 z_W_in_B = motion.R_WB.row(2).transpose();
  for (const Vector3& p_BoV : vertices_) {
    if (motion.p_WBo.z() + z_W_in_B.dot(p_BoV) > 0.0) return false;
  }
  return true;
}

void StepStopCheck::updateExtremes(const HullMotion& motion, const Vector3& rpy, double t,
                                   MotionExtremes* extremes) const {
  extremes->heel.update(rpy[0], t);
  extremes->trim.update(rpy[1], t);
  extremes->draft.update(row_maker_.deepestDraft(motion), t);
  if (model_.cargo) extremes->hook_load.update(model_.cargo->calcHookLoad(t, model_.gravity), t);
}

// the stop at the crossing of the capsize limit within the step (bisection of the step's
// interpolant), so that its time depends neither on the steps nor on the rows
void StepStopCheck::findCapsize(const Knot& previous, const Knot& current, StepStop* found) const {
  found->time = current.t > previous.t ? findHeelCrossing(previous, current, options_.capsize_heel)
                                       : current.t;
  found->exact = found->time >= current.t;
  found->rows_until = found->time;
  if (!found->exact) found->motion = interpolateMotion(previous, current, found->time);
  std::ostringstream out;
  out << "the vessel capsized at t = " << found->time << " s: heel "
      << radToDeg(heelOf(found->motion)) << " deg passes the capsize limit "
      << radToDeg(options_.capsize_heel) << " deg";
  found->reason = StopReason::kCapsize;
  found->message = out.str();
}

// the guard against a collapsing step: step_window steps that advance the time by less than
// step_window * min_mean_step stop the run (it would otherwise go on for ever)
void StepStopCheck::checkCollapse(const Knot& current, long steps, StepStop* found) {
  if (steps - window_steps_ < options_.step_window) return;
  const double advanced = current.t - window_time_;
  if (advanced < static_cast<double>(steps - window_steps_) * options_.min_mean_step) {
    std::ostringstream out;
    out << "the integrator's step collapsed at t = " << current.t << " s: " << steps - window_steps_
        << " steps advanced the time by only " << advanced << " s (a mean step below "
        << options_.min_mean_step << " s); the loads are beyond what the model can follow"
        << collapseHint(found->motion);
    found->reason = StopReason::kIntegratorFailure;
    found->message = out.str();
  }
  window_steps_ = steps;
  window_time_ = current.t;
}

bool isInterrupted(const SimulationOptions& options) {
  return options.interrupted != nullptr && options.interrupted->load();
}

}  // namespace shipmotion
