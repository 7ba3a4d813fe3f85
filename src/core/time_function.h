// Scalar functions of time with exact first and second integrals: the loads, cargo weights
// and moments of the analytical models (paper eqs. 2-3, PHYSICS.md section 3) and the
// time-dependent force elements all use these.
//
// value(t) is f(t); integral(t) = int_0^t f(tau) dtau; secondIntegral(t) =
// int_0^t (t - tau) f(tau) dtau (the kernel of paper eq. 3). All closed form. Units are the
// caller's (N, N m, kg ...); time in s. Negative t is allowed (integrals then run backwards).
// Bad parameters throw std::invalid_argument naming the parameter, its value and the valid
// range.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shipmotion {

class TimeFunction {
 public:
  virtual ~TimeFunction() = default;
  virtual double value(double t) const = 0;
  // int_0^t f(tau) dtau
  virtual double integral(double t) const = 0;
  // int_0^t (t - tau) f(tau) dtau
  virtual double secondIntegral(double t) const = 0;
  // times of jumps or kinks (s), sorted and unique, for event scheduling and quadrature;
  // empty for smooth functions.
  virtual std::vector<double> breakpoints() const;
  // true when f takes one value at every time in [t0, t1] (a constant, or a step or table
  // before or after its changes); the safe default: false.
  virtual bool isConstantOn(double /*t0*/, double /*t1*/) const { return false; }
};

using TimeFunctionPtr = std::shared_ptr<const TimeFunction>;

// f(t) = value.
TimeFunctionPtr makeConstant(double value);

// f(t) = before for t < time, value for t >= time (s).
TimeFunctionPtr makeStep(double time, double value, double before = 0.0);

// f(t) = from before start, linear over [start, start + duration], to after (s);
// duration = 0 gives a step at start. duration must be >= 0.
TimeFunctionPtr makeRamp(double start, double duration, double from, double to);

// f(t) = mean + amplitude sin(2 pi t / period + phase_rad); period (s) > 0.
TimeFunctionPtr makeSine(double amplitude, double period, double phase_rad, double mean);

// f(t) = mean + amplitude cos(2 pi t / period + phase_rad); period (s) > 0.
TimeFunctionPtr makeCosine(double amplitude, double period, double phase_rad, double mean);

// piecewise linear through points (time s, value), times strictly increasing; held at the
// first value before the first time and at the last value after the last time.
TimeFunctionPtr makeTable(std::vector<std::pair<double, double>> points);

// table read from a CSV file: a header row, then rows "time, v1, v2, ..."; the first column
// is time (s), the value column is found by its header name (default: the second column).
TimeFunctionPtr makeTableFromCsv(const std::string& path, const std::string& column = "");

// f(t) = sum of the terms (an empty sum is zero).
TimeFunctionPtr makeSum(std::vector<TimeFunctionPtr> terms);

// f(t) = factor * g(t).
TimeFunctionPtr makeScaled(double factor, TimeFunctionPtr f);

// the exact structure of a function built by the factories above: a piecewise-linear part
// plus harmonics, f(t) = pl(t) + sum_k [s_k sin(w_k t) + c_k cos(w_k t)]. the analytical
// models use it for closed-form Duhamel integrals.
struct TimeFunctionTerms {
  struct Piece {
    double t;  // knot (s); the piece holds from t to the next knot
    double a;  // value at the knot (right limit)
    double b;  // slope until the next knot (unit/s)
  };
  struct Harmonic {
    double omega;            // rad/s, > 0
    double sin_coefficient;  // unit
    double cos_coefficient;  // unit
  };
  double before = 0.0;        // piecewise-linear part left of the first knot
  std::vector<Piece> pieces;  // knots strictly increasing
  std::vector<Harmonic> harmonics;
};

// the piecewise-linear part of terms at t: its right-limit value and slope (unit, unit/s).
std::pair<double, double> evaluateLinearPart(const TimeFunctionTerms& terms, double t);

// the terms of f, or nullopt when f (or one of its terms) is not built by the factories.
std::optional<TimeFunctionTerms> decompose(const TimeFunction& f);

// the function with these terms, collapsed into one piecewise-linear part plus harmonics
// (fast to evaluate; makeFromTerms(*decompose(f)) equals f). knots must be strictly increasing.
TimeFunctionPtr makeFromTerms(const TimeFunctionTerms& terms);

}  // namespace shipmotion
