// A crane's slew or luff angle as a C2 function of time (issue 12): the piecewise-linear
// time function the scenario gives, with every kink (and jump) blended over a time w centred
// on it. The blend is the convolution of the function with the raised-cosine kernel
//   K(s) = (1 + cos(2 pi s / w)) / w  on |s| <= w / 2 (zero outside, unit area),
// so a kink of slope change db at t_k becomes db S2(t - t_k) and a jump da becomes
// da S1(t - t_k), with S1 = H * K, S2 = ramp * K (closed form below). The angle's second
// derivative is then continuous (K is C1), which a position-level prescribed motion under a
// hanging load needs: the integrator sees no impulse at the kinks. Outside the blends the
// angle is the given one exactly; a ramp reaches its end value w / 2 after its end time.
// Harmonic terms are smooth and kept as they are. w = 0 keeps the function unblended.
// The hoist's wire length is blended the same way (SuspendedLoad::wire_motion, in m): a
// hanging load follows the wire's length, so a kink there is an acceleration step too.
#pragma once

#include <optional>
#include <vector>

#include "src/core/time_function.h"

namespace shipmotion {

class BlendedAngle {
 public:
  BlendedAngle() = default;
  // f must be built by the factories (decompose(f) exists); blend_time w >= 0 (s)
  BlendedAngle(const TimeFunction& f, double blend_time);

  struct Sample {
    double value = 0.0, rate = 0.0, acceleration = 0.0;  // rad, rad/s, rad/s^2 (or m, m/s...)
  };
  // aborts when default-constructed (an internal invariant: ShipCrane::prepareMotion first)
  Sample calc(double t) const;
  double value(double t) const { return calc(t).value; }

 private:
  struct Change {
    double t;     // s, the knot
    double jump;  // value change at the knot
    double kink;  // slope change at the knot
  };
  double before_ = 0.0;
  std::vector<Change> changes_;
  std::vector<TimeFunctionTerms::Harmonic> harmonics_;
  double blend_ = 0.0;
  bool ready_ = false;
};

}  // namespace shipmotion
