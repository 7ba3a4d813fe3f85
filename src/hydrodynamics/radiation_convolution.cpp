#include "src/hydrodynamics/radiation_convolution.h"

#include <utility>

namespace shipmotion {

RadiationConvolution::RadiationConvolution(RadiationKernel kernel) : kernel_(std::move(kernel)) {
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      bool any = false;
      for (const auto& k : kernel_.K) any = any || k(i, j) != 0.0;
      if (any) elements_.emplace_back(i, j);
    }
  }
  history_.assign(kernel_.K.size(), Vector6::Zero());
}

void RadiationConvolution::push(const Vector6& velocity) {
  newest_ = (newest_ + 1) % history_.size();
  history_[newest_] = velocity;
  if (count_ < history_.size()) ++count_;
}

Vector6 RadiationConvolution::calcForce() const {
  Vector6 force = Vector6::Zero();
  if (count_ == 0) return force;
  const std::size_t n = history_.size();
  // trapezoid over tau_k = k dt, k = 0 .. n - 1; samples before the first push are zero
  // (the body at rest), so the sum stops at the oldest stored sample
  for (std::size_t k = 0; k < count_; ++k) {
    const double weight = (k == 0 || k == n - 1) ? 0.5 * kernel_.dt : kernel_.dt;
    const Vector6& v = history_[(newest_ + n - k) % n];
    for (const auto& [i, j] : elements_) force(i) -= weight * kernel_.K[k](i, j) * v(j);
  }
  return force;
}

}  // namespace shipmotion
