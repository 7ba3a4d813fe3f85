#include "src/loading/lift_plan_blend.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "src/core/conventions.h"

namespace shipmotion {

namespace {

constexpr double kTwoPi = 2.0 * kPi;

// S1(s) = int_{-w/2}^{s} K, S2(s) = int_{-w/2}^{s} S1, and their derivatives, for s relative
// to the knot; w = 0 gives the unblended step and ramp (right limits at s = 0)
struct Blend {
  double s1 = 0.0, s1_dot = 0.0, s1_ddot = 0.0;  // jump: value, rate, acceleration
  double s2 = 0.0, s2_dot = 0.0, s2_ddot = 0.0;  // kink
};
Blend calcBlend(double s, double w) {
  Blend b;
  if (s >= w / 2) {
    b.s1 = 1.0;
    b.s2 = s;
    b.s2_dot = 1.0;
    return b;
  }
  if (s <= -w / 2) return b;
  const double a = kTwoPi * s / w, u = s + w / 2;
  b.s1 = u / w + std::sin(a) / kTwoPi;
  b.s1_dot = (1.0 + std::cos(a)) / w;
  b.s1_ddot = -kTwoPi * std::sin(a) / (w * w);
  b.s2 = u * u / (2 * w) - w * (std::cos(a) + 1.0) / (kTwoPi * kTwoPi);
  b.s2_dot = b.s1;
  b.s2_ddot = b.s1_dot;
  return b;
}

}  // namespace

BlendedAngle::BlendedAngle(const TimeFunction& f, double blend_time)
    : blend_(blend_time), ready_(true) {
  if (!(blend_time >= 0.0))
    throw std::invalid_argument("blend time must be >= 0 s, got " + std::to_string(blend_time));
  const std::optional<TimeFunctionTerms> terms = decompose(f);
  if (!terms) throw std::invalid_argument("a crane angle must be built by the time functions");
  before_ = terms->before;
  // left limits of value and slope at each knot, from the piece before it
  double value = terms->before, slope = 0.0, t_prev = 0.0;
  for (const TimeFunctionTerms::Piece& piece : terms->pieces) {
    const double left = value + slope * (piece.t - t_prev);
    changes_.push_back({piece.t, piece.a - left, piece.b - slope});
    value = piece.a;
    slope = piece.b;
    t_prev = piece.t;
  }
  harmonics_ = terms->harmonics;
}

BlendedAngle::Sample BlendedAngle::calc(double t) const {
  if (!ready_) std::abort();
  Sample out;
  out.value = before_;
  for (const Change& c : changes_) {
    const Blend b = calcBlend(t - c.t, blend_);
    out.value += c.jump * b.s1 + c.kink * b.s2;
    out.rate += c.jump * b.s1_dot + c.kink * b.s2_dot;
    out.acceleration += c.jump * b.s1_ddot + c.kink * b.s2_ddot;
  }
  for (const auto& h : harmonics_) {
    const double c = std::cos(h.omega * t), s = std::sin(h.omega * t);
    out.value += h.sin_coefficient * s + h.cos_coefficient * c;
    out.rate += h.omega * (h.sin_coefficient * c - h.cos_coefficient * s);
    out.acceleration -= h.omega * h.omega * (h.sin_coefficient * s + h.cos_coefficient * c);
  }
  return out;
}

}  // namespace shipmotion
