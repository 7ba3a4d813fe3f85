#include "src/loading/lift_plan.h"

#include <algorithm>
#include <cmath>

namespace shipmotion {

namespace {

// half-width of the central differences (s): the time functions are piecewise smooth, the
// truncation error h^2 f''' / 6 is negligible at this h, the rounding 1e-16 |f| / h too
constexpr double kRateStep = 1e-5;

}  // namespace

Vector3 ShipCrane::calcBoomDirection(double t) const {
  const double s = slew->value(t), l = luff->value(t);
  return {std::cos(l) * std::cos(s), std::cos(l) * std::sin(s), std::sin(l)};
}

Vector3 ShipCrane::calcTip(double t) const {
  return p_B_pedestal + boom_length * calcBoomDirection(t);
}

Vector3 ShipCrane::calcTipVelocity(double t) const {
  return (calcTip(t + kRateStep) - calcTip(t - kRateStep)) / (2 * kRateStep);
}

Vector3 ShipCrane::calcCentreOfGravity(double t) const {
  return p_B_pedestal + cog_fraction * boom_length * calcBoomDirection(t);
}

double SuspendedLoad::calcHoistShare(double t) const {
  if (t >= end()) return 1.0;  // first: an instant hand-over at start has taken it all
  if (t <= start) return 0.0;
  return (t - start) / duration;
}

double SuspendedLoad::calcUnstretchedLength(double t, double gravity) const {
  return wire_length->value(t) + (1.0 - calcHoistShare(t)) * mass * gravity / wire_stiffness;
}

double SuspendedLoad::calcUnstretchedLengthRate(double t, double gravity) const {
  // the share's rate exactly (right derivative at the kinks, as the run goes forward)
  const double share_rate = (t >= start && t < end() && duration > 0.0) ? 1.0 / duration : 0.0;
  const double hoisting =
      (wire_length->value(t + kRateStep) - wire_length->value(t - kRateStep)) / (2 * kRateStep);
  return hoisting - share_rate * mass * gravity / wire_stiffness;
}

std::vector<double> LiftPlan::getEventTimes(double duration) const {
  std::vector<double> times;
  for (const SuspendedLoad& lift : lifts) {
    for (const double t : {lift.start, lift.end(), lift.release}) {
      if (t > 0.0 && t <= duration) times.push_back(t);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace shipmotion
