// Dense output between integrator steps: the state at the end of a step as a knot (q, u and
// their rates), and the motion at any time between two knots by cubic Hermite
// interpolation. The run's output rows, its stop times (capsize crossings) and the
// controllers' rows read the motion from here rather than copying Simbody States.
#pragma once

#include <Simbody.h>
#include <Eigen/Dense>

#include "forces/hull_load.h"

namespace shipmotion {

// the system's generalized coordinates and their rates at the end of an integrator step.
// The hull comes first: q = [quaternion of R_WB; p_WBo], u = [w_WB; v_WBo] in W (the Free
// mobilizer's own); cargo slots are welds; suspended loads (lift_system.h) follow.
struct Knot {
  double t = 0.0;
  Eigen::VectorXd q, qdot;
  Eigen::VectorXd u, udot;
};

// every coordinate and rate is finite (a row interpolated from the knot then is)
inline bool isFinite(const Knot& knot) {
  return knot.q.allFinite() && knot.qdot.allFinite() && knot.u.allFinite() && knot.udot.allFinite();
}

// realizes `state` to Acceleration (for the rates) and copies it
Knot makeKnot(const SimTK::MultibodySystem& system, const SimTK::State& state);

// every q and u at t in [a.t, b.t], cubic Hermite as interpolateMotion
void interpolateCoordinates(const Knot& a, const Knot& b, double t, Eigen::VectorXd* q,
                            Eigen::VectorXd* u);

// the hull's motion at t in [a.t, b.t] by cubic Hermite interpolation of q and u with their
// rates (fourth-order accurate, like the integrators' own dense output); the quaternion is
// normalized afterwards
HullMotion interpolateMotion(const Knot& a, const Knot& b, double t);

// the hull's motion at a knot itself
inline HullMotion knotMotion(const Knot& knot) { return interpolateMotion(knot, knot, knot.t); }

// rad, roll of the hull (eta[kRoll])
double heelOf(const HullMotion& motion);

// the first time in [a.t, b.t] at which |heel| exceeds `limit`, by bisection on the
// interpolated motion (|heel(a)| <= limit < |heel(b)|): the capsize time then does not
// depend on where the steps or the output rows fall
double findHeelCrossing(const Knot& a, const Knot& b, double limit);

}  // namespace shipmotion
