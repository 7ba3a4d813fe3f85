#include "src/simulation/controller.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace shipmotion {

void ControllerState::toVector(double* out) const {
  const double values[kSize] = {integral, last_error, filtered, latch,     command,
                                samples,  measured,   setpoint, saturated, switches};
  std::copy(values, values + kSize, out);
}

ControllerState ControllerState::fromVector(const double* in) {
  ControllerState s;
  s.integral = in[0];
  s.last_error = in[1];
  s.filtered = in[2];
  s.latch = in[3];
  s.command = in[4];
  s.samples = in[5];
  s.measured = in[6];
  s.setpoint = in[7];
  s.saturated = in[8];
  s.switches = in[9];
  return s;
}

namespace {

uint64_t splitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// a uniform number in (0, 1)
double uniform(uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

}  // namespace

double noiseSample(unsigned seed, long long k) {
  // Box-Muller on two counter-based uniforms: the k-th sample needs no generator state
  // beyond k
  const uint64_t base = splitMix64((static_cast<uint64_t>(seed) << 32) ^ static_cast<uint64_t>(k));
  const double u1 = uniform(splitMix64(base)), u2 = uniform(splitMix64(base + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

ControllerState stepLaw(const ControllerLaw& law, const ControllerState& previous,
                        const LawInput& input) {
  ControllerState next = previous;
  const double e = input.setpoint - input.measured;
  const bool first = previous.samples == 0.0;
  double wanted = input.feed_forward;  // before any limit
  double integral = previous.integral;
  switch (law.type) {
    case ControllerLaw::Type::kPid: {
      integral = previous.integral + law.ki * e * input.dt;  // rectangle rule, this error in
      const double derivative = first ? 0.0 : law.kd * (e - previous.last_error) / input.dt;
      wanted += law.kp * e + integral + derivative;
      break;
    }
    case ControllerLaw::Type::kOnOff: {
      double latch = previous.latch;
      if (std::abs(e) > law.deadband) {
        latch = e > 0.0 ? 1.0 : -1.0;
      } else if (std::abs(e) < law.deadband - law.hysteresis) {
        latch = 0.0;
      }
      if (latch != previous.latch) next.switches += 1.0;
      next.latch = latch;
      wanted += latch * law.output;
      break;
    }
    case ControllerLaw::Type::kFeedForward: break;
    case ControllerLaw::Type::kExternal: wanted = input.external; break;
  }
  double command = std::clamp(wanted, law.output_min, law.output_max);
  if (std::isfinite(law.rate_limit)) {
    // from rest at the first sample (previous.command is 0): an actuator cannot jump either
    const double step = law.rate_limit * input.dt;
    command = std::clamp(command, previous.command - step, previous.command + step);
  }
  command =
      std::clamp(command, std::max(input.lower, -input.limit), std::min(input.upper, input.limit));
  const bool limited = command != wanted;
  if (law.type == ControllerLaw::Type::kPid) {
    // clamping anti-windup: keep the old integral when the command is limited and the
    // error pushes the same way as the excess
    const bool winding = limited && (wanted - command) * law.ki * e > 0.0;
    next.integral = law.anti_windup == ControllerLaw::AntiWindup::kClamping && winding
                        ? previous.integral
                        : integral;
  }
  next.command = command;
  next.saturated = limited ? 1.0 : 0.0;
  next.last_error = e;
  next.measured = input.measured;
  next.setpoint = input.setpoint;
  next.samples = previous.samples + 1.0;
  return next;
}

}  // namespace shipmotion
