// The Cummins memory by direct convolution over the stored velocity history
// (radiation_force.h, RadiationModel::Method::kConvolution).
//
// Where the history lives, and why that is right under Simbody's integrators: the samples
// are an auto-update discrete variable of the State (Simbody's State, "auto-update
// discrete variables"). The variable holds the history up to the last ACCEPTED step: the
// velocity on the kernel's grid t_k = k dt (the body at rest before the start) and the
// last accepted (t_a, nu_a). A trial evaluation at (t, nu) sees the grid samples in
// (t_a, t] interpolated linearly between (t_a, nu_a) and (t, nu), and its own nu at t: a
// function of the state alone, whatever trial states a step tries or rejects. The
// history advanced to (t, nu) is the variable's update value (a cache entry); the
// integrator swaps it in when it starts the next step, i.e. only for accepted steps
// (AbstractIntegratorRep::stepTo calls State::autoUpdateDiscreteVariables() after
// realizing the accepted state), and the load at t is the same before and after the swap.
// Appending in calcForce instead would record rejected trial steps as history.
//
// The integral: trapezoid over tau_k = k dt of K(tau_k) nu(t - tau_k), nu(t - tau_k)
// linear between grid samples; error O(dt^2) in K's and nu's time scales, plus the linear
// interpolation over an integrator step h (O(h^2 nu'') on the grid samples it fills).
// Cost per evaluation: 2 x n multiply-adds per non-zero element of K (n samples) and a
// copy of the n-sample history into the update value; per simulated hour that times the
// evaluations the integrator makes (about 4 to 6 per step).
#pragma once

#include <memory>
#include <vector>

#include "forces/radiation_force.h"

namespace shipmotion {

// the history as the State holds it
struct RadiationHistory {
  std::vector<Vector6> grid;  // ring buffer: nu at t_k = k dt, the newest at `newest`
  long newest = -1;           // grid index k of the newest sample (-1: none)
  double t_a = 0.0;           // s, last accepted time
  Vector6 nu_a = Vector6::Zero();
  // nu at grid index k (zero before the start, k < 0 or older than the buffer)
  const Vector6& at(long k) const;
  // the history with the grid samples in (t_a, t] filled and (t_a, nu_a) = (t, nu)
  void advance(double t, const Vector6& nu, double dt);
};

class RadiationConvolutionForce : public RadiationMemory {
 public:
  RadiationConvolutionForce(const SimTK::Subsystem& forces, const SimTK::MobilizedBody& hull,
                            std::shared_ptr<const RadiationModel> model);

  Vector6 calcMemoryLoad(const SimTK::State& state) const override;
  void carryMemory(const SimTK::State& from, SimTK::State& to) const override;

  // the convolution of `history` advanced to (t, nu) (exposed for tests)
  Vector6 convolve(const RadiationHistory& history, double t, const Vector6& nu) const;

  void realizeTopology(SimTK::State& state) const override;
  void realizeVelocity(const SimTK::State& state) const override;

 private:
  const SimTK::Subsystem& forces_;
  SimTK::MobilizedBody hull_;
  std::shared_ptr<const RadiationModel> model_;
  std::vector<std::pair<int, int>> elements_;  // non-zero elements of K
  mutable SimTK::DiscreteVariableIndex index_;

  const RadiationHistory& getHistory(const SimTK::State& state) const;
  Vector6 calcNu(const SimTK::State& state) const;
};

}  // namespace shipmotion
