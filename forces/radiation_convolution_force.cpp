#include "forces/radiation_convolution_force.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "forces/hull_load_force.h"

namespace shipmotion {

const Vector6& RadiationHistory::at(long k) const {
  static const Vector6 kRest = Vector6::Zero();
  const long n = static_cast<long>(grid.size());
  if (k < 0 || k > newest || k <= newest - n) return kRest;
  return grid[static_cast<std::size_t>(k % n)];
}

void RadiationHistory::advance(double t, const Vector6& nu, double dt) {
  const long n = static_cast<long>(grid.size());
  // grid samples t_k in (t_a, t], linear between (t_a, nu_a) and (t, nu)
  const long last = static_cast<long>(std::floor(t / dt + 1e-9));
  const double span = t - t_a;
  for (long k = std::max(newest + 1, 0L); k <= last; ++k) {
    const double f = span > 0.0 ? std::clamp((k * dt - t_a) / span, 0.0, 1.0) : 1.0;
    grid[static_cast<std::size_t>(k % n)] = (1.0 - f) * nu_a + f * nu;
  }
  newest = std::max(newest, last);
  t_a = t;
  nu_a = nu;
}

RadiationConvolutionForce::RadiationConvolutionForce(const SimTK::Subsystem& forces,
                                                     const SimTK::MobilizedBody& hull,
                                                     std::shared_ptr<const RadiationModel> model)
    : forces_(forces), hull_(hull), model_(std::move(model)) {
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      bool any = false;
      for (const auto& k : model_->kernel.K) any = any || k(i, j) != 0.0;
      if (any) elements_.emplace_back(i, j);
    }
  }
}

void RadiationConvolutionForce::realizeTopology(SimTK::State& state) const {
  RadiationHistory empty;
  empty.grid.assign(model_->kernel.K.size(), Vector6::Zero());
  index_ = forces_.allocateAutoUpdateDiscreteVariable(state, SimTK::Stage::Dynamics,
                                                      new SimTK::Value<RadiationHistory>(empty),
                                                      SimTK::Stage::Velocity);
}

const RadiationHistory& RadiationConvolutionForce::getHistory(const SimTK::State& state) const {
  return SimTK::Value<RadiationHistory>::downcast(forces_.getDiscreteVariable(state, index_)).get();
}

// nu from the hull's mobilizer: the matter subsystem is realized to Velocity before the
// forces are (calcHullMotion waits for the whole system's Velocity stage, which is not yet
// reached while this subsystem realizes it)
Vector6 RadiationConvolutionForce::calcNu(const SimTK::State& state) const {
  return nuFromFreeSpeeds(hull_.getBodyAngularVelocity(state), hull_.getBodyOriginVelocity(state),
                          hull_.getBodyRotation(state));
}

// the update value: the history advanced to this state, swapped in when the step is accepted
void RadiationConvolutionForce::realizeVelocity(const SimTK::State& state) const {
  RadiationHistory& update =
      SimTK::Value<RadiationHistory>::updDowncast(forces_.updDiscreteVarUpdateValue(state, index_))
          .upd();
  update = getHistory(state);
  update.advance(state.getTime(), calcNu(state), model_->kernel.dt);
  forces_.markDiscreteVarUpdateValueRealized(state, index_);
}

Vector6 RadiationConvolutionForce::calcMemoryLoad(const SimTK::State& state) const {
  return convolve(getHistory(state), state.getTime(), calcNu(state));
}

Vector6 RadiationConvolutionForce::convolve(const RadiationHistory& history, double t,
                                            const Vector6& nu) const {
  const double dt = model_->kernel.dt;
  const double span = t - history.t_a;
  // nu on the grid: stored up to history.newest, then linear from (t_a, nu_a) to (t, nu)
  // (what RadiationHistory::advance would store, without copying the history)
  const auto sample = [&](long k) -> Vector6 {
    if (k <= history.newest) return history.at(k);
    const double f = span > 0.0 ? std::clamp((k * dt - history.t_a) / span, 0.0, 1.0) : 1.0;
    return (1.0 - f) * history.nu_a + f * nu;
  };
  const std::vector<Matrix6>& K = model_->kernel.K;
  const long n = static_cast<long>(K.size());
  // t = t_m + f dt; nu(t - k dt) = (1 - f) nu_(m-k) + f nu_(m-k+1) for k >= 1, nu(t) at k = 0
  const long m = static_cast<long>(std::floor(t / dt + 1e-9));
  const double f = std::clamp(t / dt - static_cast<double>(m), 0.0, 1.0);
  Vector6 force = Vector6::Zero();
  for (long k = 0; k < n && m - k + 1 >= 0; ++k) {
    const double weight = (k == 0 || k == n - 1) ? 0.5 * dt : dt;
    const Vector6 v = k == 0 ? nu : Vector6((1.0 - f) * sample(m - k) + f * sample(m - k + 1));
    const Matrix6& K_k = K[static_cast<std::size_t>(k)];
    for (const auto& [i, j] : elements_) force(i) -= weight * K_k(i, j) * v(j);
  }
  return force;
}

void RadiationConvolutionForce::carryMemory(const SimTK::State& from, SimTK::State& to) const {
  RadiationHistory carried = getHistory(from);
  carried.advance(from.getTime(), calcNu(from), model_->kernel.dt);
  SimTK::Value<RadiationHistory>::updDowncast(forces_.updDiscreteVariable(to, index_)).upd() =
      carried;
}

}  // namespace shipmotion
