// The Cummins memory force by direct convolution over the stored velocity history:
//   F_rad(t) = -int_0^T K(tau) x'(t - tau) d tau      (T the kernel's duration)
// (radiation_kernel.h). The history is sampled on the kernel's grid t_k = k dt: push() one
// velocity per step (the body at rest before the first), and the integral is the trapezoid
// rule over the samples, error O(dt^2 K'') with K's smooth scale (for the sphere, dt =
// 0.05 s against K's 0.5 s time scale). Cost per evaluation: 6 x 6 x n multiply-adds for
// the n samples of K (the elements that are zero are skipped), the same every step, so a
// simulated hour costs 3600 / dt evaluations of it; memory n velocities (a ring buffer).
// The history is the body's and carries across cargo events unchanged (the rigid mass
// changes, not the hydrodynamics).
#pragma once

#include <vector>

#include "src/hydrodynamics/radiation_kernel.h"

namespace shipmotion {

class RadiationConvolution {
 public:
  explicit RadiationConvolution(RadiationKernel kernel);

  // appends the velocity [u v w p q r] at the next sample time
  void push(const Vector6& velocity);
  // -int K(tau) v(t_last - tau) d tau at the last pushed sample
  Vector6 calcForce() const;
  double dt() const { return kernel_.dt; }

 private:
  RadiationKernel kernel_;
  std::vector<std::pair<int, int>> elements_;  // the non-zero elements of K
  std::vector<Vector6> history_;               // ring buffer, n samples
  std::size_t newest_ = 0;
  std::size_t count_ = 0;
};

}  // namespace shipmotion
