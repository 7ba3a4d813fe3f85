// The explicit method of integrator "auto" (integrator_switch.h): the Runge-Kutta-Merson
// method with the first step and the step control of Simbody's RungeKuttaMersonIntegrator
// (the default integrator), on the shared step loop of embedded_stepper.h: the same steps
// to rounding (embedded_stepper_test), but at an event, where it goes on with its last step.
// Hairer, Norsett and Wanner, Solving ODEs I, table 4.1:
//   k1 = f(t, y)
//   k2 = f(t + h/3, y + h/3 k1)
//   k3 = f(t + h/3, y + h/6 (k1 + k2))
//   k4 = f(t + h/2, y + h/8 (k1 + 3 k3))
//   k5 = f(t + h,   y5),   y5 = y + h/2 (k1 - 3 k3 + 4 k4)
//   y_n+1 = y + h/6 (k1 + 4 k4 + k5)                        fourth order, propagated
//   error estimate y-hat - y_n+1 = (y_n+1 - y5) / 5, y-hat = y + h/10 (k1 + 3 k3 + 4 k4 + 2 k5)
// Four realizations an attempt and one at the accepted step's end, which is the next step's
// k1. The estimate is that of the third-order solution, O(h^4) (O(h^5) on a linear system
// with constant coefficients, where y-hat is of fifth order), so the step follows the
// accuracy with the exponent 1/4, and as Simbody's AbstractIntegratorRep::adjustStepSize
// does: 0.9 h (1 / norm)^(1/4), within 0.1 h and 5 h, unchanged after an accepted step unless
// it would grow by more than 1.2, and at most 0.9 h after a rejected one. Its stability
// limit on the imaginary axis is |h omega| = 3.46 (IntegratorSwitch::kStabilityLimit).
#pragma once

#include "src/simulation/embedded_stepper.h"

namespace shipmotion {

class MersonStepper : public EmbeddedStepper {
 public:
  MersonStepper(const SimTK::System& system, double accuracy) : EmbeddedStepper(system, accuracy) {}

 private:
  void attempt(double t0, double h, const Eigen::VectorXd& y0, const Eigen::VectorXd& f0,
               Eigen::VectorXd* y1, Eigen::VectorXd* error) override;
  double nextStep(double h, double norm) const override;
};

}  // namespace shipmotion
