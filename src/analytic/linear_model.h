// Model B: linearised restoring (PHYSICS.md sections 3-4). Each degree of freedom is a damped
// oscillator
//   (M + A) x'' + b x' + C x = f(t),   C33 = rho g A_wp, C44 = rho g V GM_T, C55 = rho g V GM_L,
// surge, sway and yaw with C = 0 (free body with damping). Coefficients are piecewise constant
// between events (segments); at each segment start the state (x, x') is carried across, so the
// new static equilibrium emerges. Solved by Duhamel's integral in closed form for forcing built
// from steps, ramps, tables (all piecewise linear) and sinusoids, under-, critically and
// over-damped, and C = 0; other forcing falls back to numerical convolution (G7-K15).
// Motions are measured from the initial equilibrium; as in model A the dofs are uncoupled and
// the translations are those of the point the coefficients refer to (G for the box barge).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "src/analytic/motion_history.h"
#include "src/core/conventions.h"
#include "src/core/time_function.h"

namespace shipmotion {

struct LinearSegment {
  double start = 0.0;                   // s; the first segment starts at 0
  Vector6 inertia = Vector6::Ones();    // M + A per dof (kg, kg m^2), > 0
  Vector6 damping = Vector6::Zero();    // b (N s/m, N m s/rad), >= 0
  Vector6 stiffness = Vector6::Zero();  // C (N/m, N m/rad), >= 0
};

struct LinearModelInput {
  std::vector<LinearSegment> segments;     // starts strictly increasing, first at 0
  std::array<TimeFunctionPtr, 6> forcing;  // f per dof (N, N m) in eta order; null = 0
};

struct LinearModelOptions {
  double rel_tol = 1e-10;  // numerical convolution only (forcing not built by the factories)
  double abs_tol = 0.0;    // per unit time (m/s or rad/s)
  int max_evaluations_per_interval = 200000;
};

class LinearModel {
 public:
  // throws std::invalid_argument naming the parameter, its value and the valid range.
  explicit LinearModel(LinearModelInput input, LinearModelOptions options = {});

  // eta and rates at the given times (s, >= 0, any order); O(n log n + events).
  MotionHistory calcMotion(const std::vector<double>& times) const;

  // x of one dof at sorted times (s) into out: the batched path of the benchmarks.
  void calcDisplacementBatch(Dof dof, const double* times, double* out, size_t n) const;

  // true when dof is solved in closed form (its forcing is built by the factories).
  bool isClosedForm(Dof dof) const { return terms_[dof].has_value(); }

  const LinearModelInput& getInput() const { return input_; }

 private:
  struct State {
    double x = 0.0, v = 0.0;
  };
  // propagates dof from state at t0 to t1 (same segment and forcing piece).
  State propagate(int dof, const LinearSegment& segment, double t0, State s0, double t1) const;
  void solveDof(int dof, const std::vector<double>& sorted_times, std::vector<State>& out) const;

  LinearModelInput input_;
  LinearModelOptions options_;
  std::array<std::optional<TimeFunctionTerms>, 6> terms_;
  std::array<std::vector<double>, 6> events_;  // segment starts and forcing knots, > 0
};

}  // namespace shipmotion
