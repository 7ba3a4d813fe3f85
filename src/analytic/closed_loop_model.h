// Model B of a closed anti-heeling loop (PHYSICS.md section 5): the linearised roll (or
// pitch) oscillator I x'' + b x' + C x = M(t) + M_w with a pump between two tanks as the
// integrator of the water moment, M_w' = k_w q (k_w = rho_w g lever, N m per m^3), and the
// linear law q = -(Kp x + Ki int x) (x in rad, q in m^3/s), either continuous or sampled
// with a zero-order hold (q_n = -(Kp x_n + sum_{m<=n} Ki T x_m), the rectangle rule of
// src/simulation/controller.h). Between events (samples, knots of M, changes of the
// coefficients at cargo events) the system is linear time-invariant with M linear in time, so
// the state is carried exactly by the matrix exponential of the augmented system
// [x, x', M_w, int x, M, M', q]; at a change of the coefficients (open-loop model B's
// segments, src/analytic/linear_model.h) x, x', M_w, int x and the held q carry over.
//
// Only linear laws without limits: saturation and on/off laws make the loop nonlinear and
// this model does not apply (the caller says so and draws nothing). Harmonic parts of M are
// not supported either (decompose() must give a piecewise-linear function).
#pragma once

#include <vector>

#include "src/core/time_function.h"

namespace shipmotion {

// the oscillator's coefficients from start on (until the next change)
struct ClosedLoopSegment {
  double start = 0.0;      // s, > 0
  double inertia = 0.0;    // kg m^2, I + A about G
  double damping = 0.0;    // N m s/rad
  double stiffness = 0.0;  // N m/rad, C44 (or C55)
};

struct ClosedLoopParameters {
  double inertia = 0.0;                    // kg m^2, I + A about G (from t = 0 to the first change)
  double damping = 0.0;                    // N m s/rad
  double stiffness = 0.0;                  // N m/rad, C44 (or C55)
  std::vector<ClosedLoopSegment> changes;  // later coefficients, starts strictly increasing
  double water_moment = 0.0;               // N m per m^3 moved, k_w = rho_w g lever
  double kp = 0.0;                         // m^3/s per rad
  double ki = 0.0;                         // m^3/s per rad s
  double sample_period = 0.0;              // s; 0: the continuous law
};

// x(t) (rad) at each of times (s, sorted, >= 0) from rest at t = 0; moment: the heeling
// moment in N m. Throws std::invalid_argument for non-positive inertia or stiffness (of any
// segment), a negative sample period, unsorted times or change starts, or a moment with
// harmonic terms.
std::vector<double> solveClosedLoop(const ClosedLoopParameters& parameters,
                                    const TimeFunction& moment, const std::vector<double>& times);

}  // namespace shipmotion
