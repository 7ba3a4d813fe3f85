#include "src/analytic/closed_loop_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include <Eigen/Dense>

namespace shipmotion {

namespace {

// state [x, v, M_w / I, int x, M / I, M' / I, q]: the moments divided by the inertia, so
// that the matrix is well scaled for the exponential's scaling and squaring (with M_w itself
// the entries span 1e-9 .. 1e7 and the squarings lose about 1e-4 of the result)
using State = Eigen::Matrix<double, 7, 1>;
using Matrix = Eigen::Matrix<double, 7, 7>;

Matrix systemMatrix(const ClosedLoopParameters& p, const ClosedLoopSegment& coefficients) {
  const double inertia = coefficients.inertia;
  Matrix A = Matrix::Zero();
  A(0, 1) = 1.0;
  A(1, 0) = -coefficients.stiffness / inertia;
  A(1, 1) = -coefficients.damping / inertia;
  A(1, 2) = 1.0;
  A(1, 4) = 1.0;
  A(3, 0) = 1.0;
  A(4, 5) = 1.0;
  if (p.sample_period > 0.0) {
    A(2, 6) = p.water_moment / inertia;  // the held flow
  } else {
    A(2, 0) = -p.water_moment * p.kp / inertia;  // q = -(Kp x + Ki int x)
    A(2, 3) = -p.water_moment * p.ki / inertia;
  }
  return A;
}

// the coefficients from t = 0, then each change
std::vector<ClosedLoopSegment> listSegments(const ClosedLoopParameters& p) {
  std::vector<ClosedLoopSegment> segments = {{0.0, p.inertia, p.damping, p.stiffness}};
  for (const ClosedLoopSegment& change : p.changes) {
    if (!(change.start > segments.back().start) || !std::isfinite(change.start))
      throw std::invalid_argument(
          "closed-loop model: coefficient changes must start at t > 0, "
          "strictly increasing");
    segments.push_back(change);
  }
  for (const ClosedLoopSegment& segment : segments) {
    if (!(segment.inertia > 0.0) || !(segment.stiffness > 0.0))
      throw std::invalid_argument("closed-loop model: inertia and stiffness must be > 0");
    if (!(segment.damping >= 0.0))
      throw std::invalid_argument("closed-loop model: damping must be >= 0");
  }
  return segments;
}

}  // namespace

std::vector<double> solveClosedLoop(const ClosedLoopParameters& p, const TimeFunction& moment,
                                    const std::vector<double>& times) {
  const std::vector<ClosedLoopSegment> segments = listSegments(p);
  if (!(p.sample_period >= 0.0))
    throw std::invalid_argument("closed-loop model: sample period < 0");
  if (!std::is_sorted(times.begin(), times.end()))
    throw std::invalid_argument("closed-loop model: times must be sorted");
  const std::optional<TimeFunctionTerms> terms = decompose(moment);
  if (!terms || !terms->harmonics.empty())
    throw std::invalid_argument("closed-loop model: the moment must be piecewise linear");
  // event times: the moment's knots, the samples and the changes, up to the last output time
  const double end = times.empty() ? 0.0 : times.back();
  std::vector<double> events;
  for (const auto& piece : terms->pieces)
    if (piece.t > 0.0 && piece.t <= end) events.push_back(piece.t);
  if (p.sample_period > 0.0)
    for (long n = 1; n * p.sample_period <= end; ++n) events.push_back(n * p.sample_period);
  for (size_t k = 1; k < segments.size(); ++k)
    if (segments[k].start <= end) events.push_back(segments[k].start);
  std::sort(events.begin(), events.end());
  events.erase(std::unique(events.begin(), events.end()), events.end());

  size_t segment = 0;
  Matrix A = systemMatrix(p, segments[0]);
  double discrete_integral = 0.0;  // sum Ki T x_m of the sampled law
  State z = State::Zero();
  double t = 0.0;
  // at an event: the new coefficients (the water's moment M_w kept, its scaling by the inertia
  // changed), the moment's value and slope from its decomposition, the sample's flow
  const auto atEvent = [&](double time) {
    while (segment + 1 < segments.size() && segments[segment + 1].start <= time) {
      ++segment;
      z[2] *= segments[segment - 1].inertia / segments[segment].inertia;
      A = systemMatrix(p, segments[segment]);
    }
    const double inertia = segments[segment].inertia;
    const auto [value, slope] = evaluateLinearPart(*terms, time);
    z[4] = value / inertia;
    z[5] = slope / inertia;
    if (p.sample_period > 0.0 &&
        std::abs(time - std::round(time / p.sample_period) * p.sample_period) < 1e-9) {
      discrete_integral += p.ki * p.sample_period * z[0];
      z[6] = -(p.kp * z[0] + discrete_integral);
    }
  };
  atEvent(0.0);
  std::vector<double> out;
  size_t next_event = 0;
  for (const double target : times) {
    while (next_event < events.size() && events[next_event] <= target) {
      z = (A * (events[next_event] - t)).exp() * z;
      t = events[next_event++];
      atEvent(t);
    }
    out.push_back(((A * (target - t)).exp() * z)[0]);
  }
  return out;
}

}  // namespace shipmotion
