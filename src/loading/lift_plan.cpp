#include "src/loading/lift_plan.h"

#include <algorithm>
#include <cmath>

namespace shipmotion {

namespace {

// half-width of the central differences (s): the time functions are piecewise smooth, the
// truncation error h^2 f''' / 6 is negligible at this h, the rounding 1e-16 |f| / h too
constexpr double kRateStep = 1e-5;

}  // namespace

void ShipCrane::prepareMotion() {
  slew_motion = BlendedAngle(*slew, blend_time);
  luff_motion = BlendedAngle(*luff, blend_time);
}

Vector3 ShipCrane::calcBoomDirection(double t) const {
  const double s = slew_motion.value(t), l = luff_motion.value(t);
  return {std::cos(l) * std::cos(s), std::cos(l) * std::sin(s), std::sin(l)};
}

Vector3 ShipCrane::calcTip(double t) const {
  return p_B_pedestal + boom_length * calcBoomDirection(t);
}

Vector3 ShipCrane::calcTipVelocity(double t) const { return calcBoomPoint(1.0, t).v; }

// d = (cos l cos s, cos l sin s, sin l): d' = d_s s' + d_l l', d'' = d_s s'' + d_l l'' +
// d_ss s'^2 + 2 d_sl s' l' + d_ll l'^2
ShipCrane::BoomPoint ShipCrane::calcBoomPoint(double f, double t) const {
  const BlendedAngle::Sample a = slew_motion.calc(t), b = luff_motion.calc(t);
  const double cs = std::cos(a.value), ss = std::sin(a.value);
  const double cl = std::cos(b.value), sn = std::sin(b.value);
  const Vector3 d(cl * cs, cl * ss, sn);
  const Vector3 d_s(-cl * ss, cl * cs, 0.0), d_l(-sn * cs, -sn * ss, cl);
  const Vector3 d_ss(-cl * cs, -cl * ss, 0.0), d_ll(-cl * cs, -cl * ss, -sn);
  const Vector3 d_sl(sn * ss, -sn * cs, 0.0);
  const double r = f * boom_length;
  BoomPoint point;
  point.p = r * d;
  point.v = r * (d_s * a.rate + d_l * b.rate);
  point.a = r * (d_s * a.acceleration + d_l * b.acceleration + d_ss * a.rate * a.rate +
                 2.0 * d_sl * a.rate * b.rate + d_ll * b.rate * b.rate);
  return point;
}

Vector3 ShipCrane::calcCentreOfGravity(double t) const {
  return p_B_pedestal + cog_fraction * boom_length * calcBoomDirection(t);
}

void SuspendedLoad::prepareMotion() {
  wire_motion.reset();
  if (blend_time > 0.0) wire_motion = BlendedAngle(*wire_length, blend_time);
}

double SuspendedLoad::calcWireLength(double t) const {
  return wire_motion ? wire_motion->value(t) : wire_length->value(t);
}

double SuspendedLoad::calcHoistShare(double t) const {
  if (t >= end()) return 1.0;  // first: an instant hand-over at start has taken it all
  if (t <= start) return 0.0;
  return (t - start) / duration;
}

double SuspendedLoad::calcUnstretchedLength(double t, double gravity) const {
  return calcWireLength(t) + (1.0 - calcHoistShare(t)) * mass * gravity / wire_stiffness;
}

double SuspendedLoad::calcUnstretchedLengthRate(double t, double gravity) const {
  // the share's rate exactly (right derivative at the kinks, as the run goes forward)
  const double share_rate = (t >= start && t < end() && duration > 0.0) ? 1.0 / duration : 0.0;
  const double hoisting =
      wire_motion ? wire_motion->calc(t).rate
                  : (wire_length->value(t + kRateStep) - wire_length->value(t - kRateStep)) /
                        (2 * kRateStep);
  return hoisting - share_rate * mass * gravity / wire_stiffness;
}

std::vector<double> LiftPlan::getEventTimes(double duration) const {
  std::vector<double> times;
  for (const SuspendedLoad& lift : lifts) {
    for (const double t : {lift.start, lift.end(), lift.release, lift.load_drop}) {
      if (t > 0.0 && t <= duration) times.push_back(t);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace shipmotion
