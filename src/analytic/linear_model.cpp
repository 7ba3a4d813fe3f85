#include "src/analytic/linear_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include "src/core/gauss_kronrod.h"

namespace shipmotion {

namespace {

[[noreturn]] void throwInvalid(const std::string& name, double value, const std::string& range) {
  std::ostringstream out;
  out.precision(17);
  out << "LinearModel: " << name << " = " << value << " is invalid; valid range: " << range;
  throw std::invalid_argument(out.str());
}

struct Motion {
  double x = 0.0, v = 0.0;
};

// phi_k(z) = sum_j (-z)^j / (j + k)!: the exact integrals of e^(-z) that stay accurate as the
// damping vanishes (phi_1 = (1 - e^-z)/z, phi_2 = (z - 1 + e^-z)/z^2, phi_3 = ...).
void phiFunctions(double z, double& phi1, double& phi2, double& phi3) {
  if (std::abs(z) < 1.0) {
    phi1 = phi2 = phi3 = 0.0;
    double term = 1.0;  // (-z)^j / j!
    for (int j = 0; j < 30; ++j) {
      phi1 += term / (j + 1.0);
      phi2 += term / ((j + 1.0) * (j + 2.0));
      phi3 += term / ((j + 1.0) * (j + 2.0) * (j + 3.0));
      term *= -z / (j + 1.0);
    }
    return;
  }
  const double em1 = std::expm1(-z);  // e^-z - 1
  phi1 = -em1 / z;
  phi2 = (z + em1) / (z * z);
  phi3 = (0.5 * z * z - z - em1) / (z * z * z);
}

// free response of M x'' + c x' + C x = 0 from (x0, v0) after time s (PHYSICS.md 4): with
// alpha = c/(2M), q = C/M - alpha^2, x = e^(-alpha s) [x0 Cq + (v0 + alpha x0) Sq] where
// Cq = cos(sqrt(q) s), Sq = sin(sqrt(q) s)/sqrt(q) (under-damped), cosh/sinh (over-damped),
// 1 and s (critical). C = 0 (free body with damping) goes through the phi functions.
Motion homogeneous(double M, double c, double C, double x0, double v0, double s) {
  if (C == 0.0) {
    const double kappa = c / M;
    double p1, p2, p3;
    phiFunctions(kappa * s, p1, p2, p3);
    return {x0 + v0 * s * p1, v0 * std::exp(-kappa * s)};
  }
  const double alpha = c / (2.0 * M), q = C / M - alpha * alpha;
  double ECq, ESq;  // e^(-alpha s) Cq, e^(-alpha s) Sq
  if (std::abs(q) * s * s < 1e-6) {
    const double E = std::exp(-alpha * s), qs2 = q * s * s;
    ECq = E * (1.0 - qs2 / 2.0 + qs2 * qs2 / 24.0);
    ESq = E * s * (1.0 - qs2 / 6.0 + qs2 * qs2 / 120.0);
  } else if (q > 0.0) {
    const double wd = std::sqrt(q), E = std::exp(-alpha * s);
    ECq = E * std::cos(wd * s);
    ESq = E * std::sin(wd * s) / wd;
  } else {
    const double beta = std::sqrt(-q);
    const double slow = std::exp((beta - alpha) * s), fast = std::exp(-(alpha + beta) * s);
    ECq = 0.5 * (slow + fast);
    ESq = (slow - fast) / (2.0 * beta);
  }
  return {x0 * ECq + (v0 + alpha * x0) * ESq, v0 * ECq - (alpha * v0 + C / M * x0) * ESq};
}

// response from rest to the forcing a + b s over time s (Duhamel's integral in closed form).
Motion forcedByLinear(double M, double c, double C, double a, double b, double s) {
  if (C == 0.0) {
    // M v' + c v = a + b s: v = (a s phi1 + b s^2 phi2)/M, x = (a s^2 phi2 + b s^3 phi3)/M
    double p1, p2, p3;
    phiFunctions(c / M * s, p1, p2, p3);
    return {(a * s * s * p2 + b * s * s * s * p3) / M, (a * s * p1 + b * s * s * p2) / M};
  }
  // particular x_p = p0 + p1 s, plus the free response that cancels it at s = 0
  const double p1 = b / C, p0 = (a - c * p1) / C;
  const Motion free = homogeneous(M, c, C, -p0, -p1, s);
  return {p0 + p1 * s + free.x, p1 + free.v};
}

// steady response to s_k sin(w t) + c_k cos(w t): P sin + Q cos with
// (C - M w^2) P - c w Q = s_k, (C - M w^2) Q + c w P = c_k.
Motion harmonicResponse(double M, double c, double C, const TimeFunctionTerms::Harmonic& h,
                        double t) {
  const double w = h.omega, K = C - M * w * w, D = c * w, det = K * K + D * D;
  if (det <= 1e-24 * (C * C + M * M * w * w * w * w)) {
    throwInvalid("forcing harmonic omega (rad/s)", w,
                 "away from the undamped natural frequency sqrt(C/(M+A)) (add damping)");
  }
  const double P = (K * h.sin_coefficient + D * h.cos_coefficient) / det;
  const double Q = (K * h.cos_coefficient - D * h.sin_coefficient) / det;
  const double sn = std::sin(w * t), cs = std::cos(w * t);
  return {P * sn + Q * cs, w * (P * cs - Q * sn)};
}

}  // namespace

LinearModel::LinearModel(LinearModelInput input, LinearModelOptions options)
    : input_(std::move(input)), options_(options) {
  const auto& segments = input_.segments;
  if (segments.empty()) {
    throw std::invalid_argument(
        "LinearModel: segments is empty; valid: at least one segment starting at 0 s");
  }
  for (size_t k = 0; k < segments.size(); ++k) {
    const LinearSegment& s = segments[k];
    const std::string at = "segments[" + std::to_string(k) + "]";
    if (!std::isfinite(s.start)) throwInvalid(at + ".start (s)", s.start, "finite");
    if (k == 0 && s.start != 0.0) throwInvalid(at + ".start (s)", s.start, "0 (the first segment)");
    if (k > 0 && !(s.start > segments[k - 1].start)) {
      throwInvalid(at + ".start (s)", s.start, "> the previous start (strictly increasing)");
    }
    for (int i = 0; i < 6; ++i) {
      const std::string dof = "[" + std::to_string(i) + "]";
      if (!std::isfinite(s.inertia[i]) || s.inertia[i] <= 0.0) {
        throwInvalid(at + ".inertia" + dof + " (M + A, kg or kg m^2)", s.inertia[i],
                     "finite and > 0");
      }
      if (!std::isfinite(s.damping[i]) || s.damping[i] < 0.0) {
        throwInvalid(at + ".damping" + dof + " (N s/m or N m s/rad)", s.damping[i],
                     "finite and >= 0");
      }
      if (!std::isfinite(s.stiffness[i]) || s.stiffness[i] < 0.0) {
        throwInvalid(at + ".stiffness" + dof + " (N/m or N m/rad)", s.stiffness[i],
                     "finite and >= 0");
      }
    }
  }
  if (!std::isfinite(options_.rel_tol) || options_.rel_tol < 0.0 ||
      !std::isfinite(options_.abs_tol) || options_.abs_tol < 0.0 ||
      (options_.rel_tol == 0.0 && options_.abs_tol == 0.0)) {
    throwInvalid("options.rel_tol", options_.rel_tol, "finite, >= 0, with abs_tol, not both 0");
  }
  for (int i = 0; i < 6; ++i) {
    if (!input_.forcing[i]) input_.forcing[i] = makeConstant(0.0);
    terms_[i] = decompose(*input_.forcing[i]);
    std::vector<double>& e = events_[i];
    for (size_t k = 1; k < segments.size(); ++k) e.push_back(segments[k].start);
    if (terms_[i]) {
      for (const auto& q : terms_[i]->pieces)
        if (q.t > 0.0) e.push_back(q.t);
    } else {
      for (double t : input_.forcing[i]->breakpoints())
        if (t > 0.0) e.push_back(t);
    }
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
  }
}

LinearModel::State LinearModel::propagate(int dof, const LinearSegment& segment, double t0,
                                          State s0, double t1) const {
  const double M = segment.inertia[dof], c = segment.damping[dof], C = segment.stiffness[dof];
  const double h = t1 - t0;
  if (terms_[dof]) {
    // exact: free response of the state less the harmonic particular, plus the harmonic
    // particular, plus Duhamel's integral of the linear piece from rest
    const TimeFunctionTerms& terms = *terms_[dof];
    Motion p0, p1;
    for (const auto& harmonic : terms.harmonics) {
      const Motion a = harmonicResponse(M, c, C, harmonic, t0);
      const Motion b = harmonicResponse(M, c, C, harmonic, t1);
      p0.x += a.x;
      p0.v += a.v;
      p1.x += b.x;
      p1.v += b.v;
    }
    const auto [a, b] = evaluateLinearPart(terms, t0);
    const Motion free = homogeneous(M, c, C, s0.x - p0.x, s0.v - p0.v, h);
    const Motion forced = forcedByLinear(M, c, C, a, b, h);
    return {free.x + p1.x + forced.x, free.v + p1.v + forced.v};
  }
  // numerical Duhamel convolution: x(t1) = free + int_t0^t1 g(t1 - tau) f(tau) dtau, with g the
  // impulse response (the free response from (0, 1/M))
  const Motion free = homogeneous(M, c, C, s0.x, s0.v, h);
  if (h <= 0.0) return {free.x, free.v};
  const TimeFunction& f = *input_.forcing[dof];
  const VectorIntegrand integrand = [&](double tau, double* out) {
    const Motion g = homogeneous(M, c, C, 0.0, 1.0 / M, t1 - tau);
    const double ft = f.value(tau);
    out[0] = g.x * ft;
    out[1] = g.v * ft;
  };
  const QuadratureResult q =
      integrateAdaptive(integrand, 2, t0, t1, {options_.abs_tol * h * h, options_.abs_tol * h},
                        options_.rel_tol, options_.max_evaluations_per_interval);
  return {free.x + q.value[0], free.v + q.value[1]};
}

void LinearModel::solveDof(int dof, const std::vector<double>& sorted_times,
                           std::vector<State>& out) const {
  out.resize(sorted_times.size());
  const auto& segments = input_.segments;
  const std::vector<double>& events = events_[dof];
  const bool exact = terms_[dof].has_value();
  size_t segment = 0, next_event = 0;
  double anchor = 0.0;
  State state;
  const auto segmentAt = [&](double t) {
    while (segment + 1 < segments.size() && segments[segment + 1].start <= t) ++segment;
    return segments[segment];
  };
  for (size_t k = 0; k < sorted_times.size(); ++k) {
    const double t = sorted_times[k];
    while (next_event < events.size() && events[next_event] <= t) {
      const double e = events[next_event++];
      state = propagate(dof, segmentAt(anchor), anchor, state, e);
      anchor = e;
    }
    out[k] = propagate(dof, segmentAt(anchor), anchor, state, t);
    if (!exact) {
      // numerical: carry the state to every query time so each convolution is short
      state = out[k];
      anchor = t;
    }
  }
}

MotionHistory LinearModel::calcMotion(const std::vector<double>& times) const {
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || times[k] < 0.0) {
      throwInvalid("times[" + std::to_string(k) + "] (s)", times[k], "finite and >= 0");
    }
  }
  std::vector<size_t> order(times.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return times[a] < times[b]; });
  std::vector<double> sorted(times.size());
  for (size_t k = 0; k < order.size(); ++k) sorted[k] = times[order[k]];
  MotionHistory history;
  history.time = times;
  history.eta.assign(times.size(), Vector6::Zero());
  history.rates.assign(times.size(), Vector6::Zero());
  std::vector<State> states;
  for (int dof = 0; dof < 6; ++dof) {
    solveDof(dof, sorted, states);
    for (size_t k = 0; k < order.size(); ++k) {
      history.eta[order[k]][dof] = states[k].x;
      history.rates[order[k]][dof] = states[k].v;
    }
  }
  return history;
}

void LinearModel::calcDisplacementBatch(Dof dof, const double* times, double* out, size_t n) const {
  std::vector<double> sorted(times, times + n);
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(sorted[k]) || sorted[k] < 0.0 || (k > 0 && sorted[k] < sorted[k - 1])) {
      throwInvalid("times[" + std::to_string(k) + "] (s)", sorted[k], "finite, >= 0, sorted");
    }
  }
  std::vector<State> states;
  solveDof(dof, sorted, states);
  for (size_t k = 0; k < n; ++k) out[k] = states[k].x;
}

}  // namespace shipmotion
