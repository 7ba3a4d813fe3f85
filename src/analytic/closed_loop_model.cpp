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

Matrix systemMatrix(const ClosedLoopParameters& p) {
  Matrix A = Matrix::Zero();
  A(0, 1) = 1.0;
  A(1, 0) = -p.stiffness / p.inertia;
  A(1, 1) = -p.damping / p.inertia;
  A(1, 2) = 1.0;
  A(1, 4) = 1.0;
  A(3, 0) = 1.0;
  A(4, 5) = 1.0;
  if (p.sample_period > 0.0) {
    A(2, 6) = p.water_moment / p.inertia;  // the held flow
  } else {
    A(2, 0) = -p.water_moment * p.kp / p.inertia;  // q = -(Kp x + Ki int x)
    A(2, 3) = -p.water_moment * p.ki / p.inertia;
  }
  return A;
}

}  // namespace

std::vector<double> solveClosedLoop(const ClosedLoopParameters& p, const TimeFunction& moment,
                                    const std::vector<double>& times) {
  if (!(p.inertia > 0.0) || !(p.stiffness > 0.0))
    throw std::invalid_argument("closed-loop model: inertia and stiffness must be > 0");
  if (!(p.sample_period >= 0.0))
    throw std::invalid_argument("closed-loop model: sample period < 0");
  if (!std::is_sorted(times.begin(), times.end()))
    throw std::invalid_argument("closed-loop model: times must be sorted");
  const std::optional<TimeFunctionTerms> terms = decompose(moment);
  if (!terms || !terms->harmonics.empty())
    throw std::invalid_argument("closed-loop model: the moment must be piecewise linear");
  const Matrix A = systemMatrix(p);
  // event times: the moment's knots and the samples, up to the last output time
  const double end = times.empty() ? 0.0 : times.back();
  std::vector<double> events;
  for (const auto& piece : terms->pieces)
    if (piece.t > 0.0 && piece.t <= end) events.push_back(piece.t);
  if (p.sample_period > 0.0)
    for (long n = 1; n * p.sample_period <= end; ++n) events.push_back(n * p.sample_period);
  std::sort(events.begin(), events.end());
  events.erase(std::unique(events.begin(), events.end()), events.end());

  double discrete_integral = 0.0;  // sum Ki T x_m of the sampled law
  State z = State::Zero();
  double t = 0.0;
  // at an event: the moment's value and slope from its decomposition, the sample's flow
  const auto atEvent = [&](double time) {
    const auto [value, slope] = evaluateLinearPart(*terms, time);
    z[4] = value / p.inertia;
    z[5] = slope / p.inertia;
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
