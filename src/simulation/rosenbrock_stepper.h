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
// Loads that vary with time keep it second order (a W-method: time as a state whose
// Jacobian column is left at zero); "auto" uses it only on a quiet vessel, for its cost.
#pragma once

#include "src/simulation/embedded_stepper.h"

namespace shipmotion {

class RosenbrockStepper : public EmbeddedStepper {
 public:
  RosenbrockStepper(const SimTK::System& system, double accuracy)
      : EmbeddedStepper(system, accuracy) {}

 private:
  Eigen::MatrixXd jacobian_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double lu_step_ = 0.0;  // s, the step lu_ factors I - gamma h J for

  // the Jacobian at the start: one realization per state variable
  void prepare() override;
  void attempt(double t0, double h, const Eigen::VectorXd& y0, const Eigen::VectorXd& f0,
               Eigen::VectorXd* y1, Eigen::VectorXd* error) override;
  double nextStep(double h, double norm) const override;
};

}  // namespace shipmotion
