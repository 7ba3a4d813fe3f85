// The one-step methods of integrator "auto" (integrator_switch.h), written here rather than
// taken from Simbody's Integrator classes: RK-Merson while the vessel moves
// (merson_stepper.h), ROS2 while it is quiet (rosenbrock_stepper.h). Both work on a State of
// their own between steps, realized to Acceleration, so that a restart at an event (most
// are ballast folds) costs one realization at the new state, not an Integrator's
// initialization (1.2 million instructions on the bench barge, nearly half of what a fold's
// restart cost with it), and a step costs the method's realizations and a few vector
// operations.
//
// What they share lives here: the step loop (a step lands exactly on t_max rather than
// leave a sliver before it, and one cut well short for it leaves the step size as it was,
// as in Simbody; a rejected attempt is retried shorter; a non-finite estimate is a
// rejection; a collapsing step throws; whatever throws leaves the state of the step's
// start), the error norm, and the end of an accepted step.
//
// The error norm is Simbody's (AbstractIntegratorRep): the RMS of the q errors scaled by
// N Wu N+, and of the u and z errors by their weights, relative above one unit; a step is
// accepted when the largest of the three is at most the accuracy. After an accepted step the
// prescribed q take their values at the new time and the quaternions are normalized
// (System::projectQ where there are constraints, which also puts q back onto them; without,
// System::prescribeQ and SimbodyMatterSubsystem::normalizeQuaternions, which spare
// projectQ's two Position realizations), the new state is realized (the next step's
// first derivative), and the auto-update discrete variables (the convolution's history)
// advance, as with Simbody's integrators.
#pragma once

#include <Simbody.h>
#include <Eigen/Dense>

namespace shipmotion {

class EmbeddedStepper {
 public:
  virtual ~EmbeddedStepper() = default;
  EmbeddedStepper(const EmbeddedStepper&) = delete;
  EmbeddedStepper& operator=(const EmbeddedStepper&) = delete;

  // from `state` on, trying `initial_step` (s) first (Simbody's guess when it is not
  // positive: a tenth of System::getDefaultTimeScale)
  void initialize(SimTK::State state, double initial_step);
  // one accepted step, ending at t_max at the latest; throws SimTK::Exception::Cant when the
  // step size collapses
  void step(double t_max);

  const SimTK::State& getState() const { return state_; }
  double getPreviousStepSizeTaken() const { return previous_step_; }
  long getNumStepsTaken() const { return steps_; }
  long getNumRealizations() const { return realizations_; }
  long getNumErrorTestFailures() const { return failures_; }

 protected:
  EmbeddedStepper(const SimTK::System& system, double accuracy);

  // after initialize() has realized the start (ROS2 evaluates its Jacobian here)
  virtual void prepare() {}
  // one attempt of a step h from (t0, y0), whose derivatives are f0: the solution y1 and
  // the estimate of its local error. Stages are evaluated with stage(); after the attempt,
  // state_ holds the last stage (any q of the step weights the error norm).
  virtual void attempt(double t0, double h, const Eigen::VectorXd& y0, const Eigen::VectorXd& f0,
                       Eigen::VectorXd* y1, Eigen::VectorXd* error) = 0;
  // the next step after an attempt of h whose error norm is `norm` (1: the accuracy; not
  // finite: a trial state the loads could not take); accepted when norm <= 1
  virtual double nextStep(double h, double norm) const = 0;

  // the derivatives at (t, y), state_ moved there and realized (one realization)
  Eigen::VectorXd stage(double t, const Eigen::VectorXd& y);
  // the derivatives of `state`, realized first unless it is already (then no realization)
  Eigen::VectorXd derivatives(const SimTK::State& state);

  const SimTK::System& system_;
  // the bodies of a MultibodySystem without constraints: an accepted step's q needs only
  // its quaternions normalized (null otherwise: System::projectQ)
  const SimTK::SimbodyMatterSubsystem* unconstrained_matter_;
  const double accuracy_;
  SimTK::State state_;  // realized to Acceleration between steps

 private:
  double step_ = 0.0;  // s, the next step to try
  double previous_step_ = 0.0;
  long steps_ = 0;
  long realizations_ = 0;
  long failures_ = 0;

  // Simbody's norm of `error`, u and z scaled relative to their values in y0 (the step's
  // start) above one unit
  double errorNorm(const Eigen::VectorXd& error, const Eigen::VectorXd& y0);
  SimTK::Vector dq_, du_, dq_weighted_;  // errorNorm's, kept for their storage
};

}  // namespace shipmotion
