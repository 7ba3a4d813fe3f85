// The implicit method of integrator "auto" (integrator_switch.h): ROS2, the linearly implicit
// Rosenbrock W-method of order 2 of Verwer, Spee, Blom and Hundsdorfer (SIAM J. Sci. Comput.
// 20, 1999), L-stable, with its embedded first-order solution for the error estimate:
//   (I - gamma h J) k1 = f(y_n)
//   (I - gamma h J) k2 = f(y_n + h k1) - 2 k1,                      gamma = 1 + 1/sqrt(2)
//   y_n+1 = y_n + 3/2 h k1 + 1/2 h k2,   error estimate y_n+1 - (y_n + h k1) = h/2 (k1 + k2)
// Two realizations a step, no Newton iteration, and second order for any matrix J (a
// W-method): J is the Jacobian of the state derivatives at the start, by forward differences,
// and only the method's stability, not its order, rests on it staying close.
//
// Why not Simbody's CPodes: on a vessel at rest its difference-quotient Jacobian is noise.
// CPODES sizes the increment of y_j as max(sqrt(eps) |y_j|, 1000 h eps N |f|_wrms / w_j),
// and at rest both y_j (velocities, small angles) and f are of the order of the accuracy:
// increments of 1e-20 or less, whose force differences lie below the round-off of the
// buoyancy (1e8 N on the bench barge). Its Newton iteration then failed at steps of 10-70 s
// and the quiet hour cost 100 to 2,000 evaluations at random. Here the increment is
// sqrt(eps) max(|y_j|, its unit scale) (1 m, 1 rad, 1 m/s by default), 1e-8: forces of
// 0.01-1 N against round-off of 1e-8 N.
//
// The error norm is Simbody's (AbstractIntegratorRep): the RMS of the q errors scaled by
// N Wu N+, and of the u and z errors by their weights, relative above one unit; a step is
// accepted when the largest of the three is at most the accuracy. The quaternion is
// normalized after every accepted step (System::projectQ), and auto-update discrete
// variables (the convolution's history) advance after it, as with Simbody's integrators.
// Loads that vary with time keep it second order (a W-method: time as a state whose
// Jacobian column is left at zero); "auto" uses it only on a quiet vessel, for its cost.
#pragma once

#include <Simbody.h>
#include <Eigen/Dense>

namespace shipmotion {

class RosenbrockStepper {
 public:
  RosenbrockStepper(const SimTK::System& system, double accuracy);

  // from `state` on, trying `initial_step` (s) first: the Jacobian there costs one
  // realization per state variable
  void initialize(const SimTK::State& state, double initial_step);
  // one accepted step, ending at t_max at the latest; throws SimTK::Exception::Cant when the
  // step size collapses
  void step(double t_max);

  const SimTK::State& getState() const { return state_; }
  double getPreviousStepSizeTaken() const { return previous_step_; }
  long getNumStepsTaken() const { return steps_; }
  long getNumRealizations() const { return realizations_; }
  long getNumErrorTestFailures() const { return failures_; }

 private:
  const SimTK::System& system_;
  const double accuracy_;
  SimTK::State state_;  // realized to Acceleration between steps
  Eigen::MatrixXd jacobian_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double lu_step_ = 0.0;  // s, the step lu_ factors I - gamma h J for
  double step_ = 0.0;     // s, the next step to try
  double previous_step_ = 0.0;
  long steps_ = 0;
  long realizations_ = 0;
  long failures_ = 0;

  Eigen::VectorXd derivatives(const SimTK::State& state);
  void evaluateJacobian();
  // Simbody's norm of `error`, u and z scaled relative to their values u0, z0 above one unit
  double errorNorm(const Eigen::VectorXd& error, const SimTK::Vector& u0,
                   const SimTK::Vector& z0) const;
};

}  // namespace shipmotion
