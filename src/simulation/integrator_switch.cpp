#include "src/simulation/integrator_switch.h"

#include <algorithm>
#include <cmath>

namespace shipmotion {

IntegratorSwitch::Method IntegratorSwitch::afterStep(
    const Step& step, const std::function<double()>& spectral_radius) {
  if (method_ == Method::kImplicit) {
    const double explicit_cost = explicit_rate_ * (step.time - switch_time_);
    if (static_cast<double>(step.realizations) - explicit_cost <= budget_) return method_;
    tried_ = true;
    return switchTo(Method::kExplicit);
  }
  window_.push_back({step.size, step.failures - last_failures_, step.time, step.realizations});
  last_failures_ = step.failures;
  if (static_cast<int>(window_.size()) > kWindow) window_.pop_front();
  if (wait_ > 0) --wait_;
  if (tried_ || wait_ > 0 || static_cast<int>(window_.size()) < kWindow || !step.steady ||
      !atStabilityLimit(step, spectral_radius)) {
    return method_;
  }
  const double span = window_.back().time - window_.front().time;
  explicit_rate_ =
      static_cast<double>(window_.back().realizations - window_.front().realizations) / span;
  switch_time_ = step.time;
  budget_ = kBudgetShare * explicit_rate_ * step.time_left;
  return switchTo(Method::kImplicit);
}

bool IntegratorSwitch::atStabilityLimit(const Step& step,
                                        const std::function<double()>& spectral_radius) {
  double smallest = window_.front().size;
  double largest = smallest;
  long failures = 0;
  // the first step's failed attempts happened before the window's time span began
  for (size_t i = 1; i < window_.size(); ++i) {
    smallest = std::min(smallest, window_[i].size);
    largest = std::max(largest, window_[i].size);
    failures += window_[i].failures;
  }
  const double mean = (window_.back().time - window_.front().time) / (kWindow - 1);
  if (largest > kPlateau * smallest || failures < kMinFailures ||
      step.time_left < kMinSpanSteps * mean) {
    return false;
  }
  if (mean * spectral_radius() >= kNearLimit * kStabilityLimit) return true;
  wait_ = next_wait_;  // the accuracy limit: diagnose again later
  next_wait_ *= 2;
  return false;
}

bool IntegratorSwitch::restart() {
  const bool changed = method_ != Method::kExplicit;
  tried_ = false;
  wait_ = 0;
  next_wait_ = kWindow;
  switchTo(Method::kExplicit);
  return changed;
}

IntegratorSwitch::Method IntegratorSwitch::switchTo(Method method) {
  method_ = method;
  window_.clear();
  last_failures_ = 0;
  return method_;
}

double estimateSpectralRadius(const SimTK::System& system, const SimTK::State& state,
                              int iterations) {
  SimTK::State probe = state;
  system.realize(probe, SimTK::Stage::Acceleration);
  const SimTK::Vector y0 = probe.getY();
  const SimTK::Vector f0 = probe.getYDot();
  // a start with a share of every mode: no symmetry of the hull or the loads makes it
  // orthogonal to the dominant one
  SimTK::Vector v(y0.size());
  for (int i = 0; i < v.size(); ++i) v[i] = 1.0 + 0.37 * std::sin(1.7 * (i + 1));
  // a finite-difference step small against the state, large against round-off
  const double h = 1e-6 * (1.0 + y0.normInf());
  double last = 0.0, radius = 0.0;
  for (int k = 0; k < iterations; ++k) {
    v /= v.norm();
    probe.updY() = y0 + h * v;
    system.realize(probe, SimTK::Stage::Acceleration);
    v = (probe.getYDot() - f0) / h;  // J v
    const double norm = v.norm();
    if (!(norm > 0.0)) return 0.0;
    // with v_k = J^k v_0 / |J^k v_0|: |J^(k+1) v_0| / |J^(k-1) v_0| = |J v_k| |J v_(k-1)|,
    // whose square root tends to the spectral radius also for a complex pair, where the
    // ratio of one step oscillates
    if (k > 0) radius = std::sqrt(norm * last);
    last = norm;
  }
  return radius;
}

}  // namespace shipmotion
