// Integrator "auto": RK-Merson (merson_stepper.h, the method and step control of Simbody's
// integrator) while the vessel moves, the linearly implicit Rosenbrock method ROS2
// (rosenbrock_stepper.h) while RK-Merson is held back by its stability limit.
//
// An explicit Runge-Kutta step is stable only while h lambda lies in the method's stability
// region, however small the motion: for RK-Merson |h omega| < 3.46 on the imaginary axis.
// The box barge of bench/loading_1h.yaml pitches at 1.13 rad/s, so at rest its steps stay
// near 3 s and one in six that it tries beyond fails the error test: the last 2,700 s of the
// hour, with the barge at rest, cost 70 % of the run's evaluations. ROS2 is L-stable,
// and on the quiet vessel its steps grow to minutes; on a moving vessel, second order needs
// far shorter steps than RK-Merson's fourth at accuracy 1e-6, hence the switch. Both hold
// the local error to the same accuracy, in the same norm, so the choice is one of cost,
// never of accuracy.
//
// The rules (Shampine's stiffness detection for explicit methods, applied after every
// accepted step):
// - explicit to implicit when RK-Merson is at its stability limit, not at its accuracy
//   limit: the symptom, the last kWindow accepted steps within a factor kPlateau of each
//   other with at least kMinFailures failed attempts among them, then the diagnosis, the
//   window's mean step times the spectral radius of the Jacobian (estimateSpectralRadius,
//   a few evaluations) at least kNearLimit of the boundary; with at least kMinSpanSteps
//   such steps left before the next event (the implicit start, a Jacobian and a few growing
//   steps, must pay for itself) and no load varying with time alone until then
//   (HullLoad::variesWithTime: waves keep a vessel moving). A diagnosis that finds the accuracy
//   limit waits twice as many steps as the last before the next one.
// - implicit back to explicit, for the rest of the segment, when the implicit steps have
//   cost more than the explicit ones would have at their rate over the window, plus
//   kBudgetShare of what the explicit ones would cost up to the next event (the implicit
//   method first resolves the remnant of the explicit one's stability cycle at small
//   steps);
// - an event restart starts explicit (an event sets the vessel moving), with the last
//   full-size RK-Merson step as its first (RunLoop::restartAt); the implicit start tries
//   that step too.
// A trial thus costs at most kBudgetShare of the segment's explicit cost, plus the
// diagnoses (kRadiusIterations each, ever rarer). Measured (bench/simulation_bench, every
// evaluation counted): the case of bench/loading_1h.yaml 8,660 -> 2,887 evaluations, an hour
// of roll decay 7,907 -> 1,747.
#pragma once

#include <deque>
#include <functional>

#include <Simbody.h>

namespace shipmotion {

class IntegratorSwitch {
 public:
  enum class Method { kExplicit, kImplicit };

  static constexpr int kWindow = 16;  // accepted steps
  // max / min step size in the window: at the limit RK-Merson's accepted steps swing
  // between 2.3 and 4.2 s on the bench barge, one failed attempt in three
  static constexpr double kPlateau = 2.5;
  static constexpr int kMinFailures = 3;           // failed attempts within the window
  static constexpr double kStabilityLimit = 3.46;  // RK-Merson's |h omega| on the imaginary axis
  static constexpr double kNearLimit = 0.6;        // h rho / kStabilityLimit at the limit
  // window-mean steps left before the event: the implicit start costs a Jacobian (13
  // realizations for a hull alone) and a few steps, what RK-Merson spends on 5-8 steps
  static constexpr double kMinSpanSteps = 30;
  static constexpr double kBudgetShare = 0.25;
  static constexpr int kRadiusIterations = 12;  // realizations of a diagnosis

  // what the integrator reports after an accepted step, counted since its last
  // initialization (or statistics reset)
  struct Step {
    double time;        // s, the step's end
    double size;        // s
    long failures;      // error-test failures so far
    long realizations;  // so far
    double time_left;   // s, to the next event or the end of the run
    bool steady;        // no load varies with time alone until then
  };

  Method getMethod() const { return method_; }
  // the method for the next step: a new value means the caller starts the other
  // integrator from the present state (and resets its counters). spectral_radius (1/s) is
  // called only for a diagnosis.
  Method afterStep(const Step& step, const std::function<double()>& spectral_radius);
  // an event restarts the integrator (counters reset): explicit from here on; true when
  // that is a change of method
  bool restart();

 private:
  struct Accepted {
    double size;
    long failures;  // failed attempts before this step was accepted
    double time;
    long realizations;
  };
  Method method_ = Method::kExplicit;
  bool tried_ = false;  // an implicit trial in this segment returned to explicit
  std::deque<Accepted> window_;
  long last_failures_ = 0;
  int wait_ = 0;                // accepted steps before the next diagnosis
  int next_wait_ = kWindow;     // after a diagnosis that finds the accuracy limit
  double explicit_rate_ = 0.0;  // realizations per second over the window at the switch
  double switch_time_ = 0.0;    // s
  double budget_ = 0.0;         // realizations the implicit trial may spend beyond that

  bool atStabilityLimit(const Step& step, const std::function<double()>& spectral_radius);
  Method switchTo(Method method);
};

// the spectral radius (1/s) of the Jacobian of the state derivatives at `state` (its q, u,
// z), by power iteration on finite differences, `iterations` realizations of a copy of it
// (the state itself is not touched). Close to the largest natural frequency of a lightly
// damped vessel, and a little below it when two modes are close.
double estimateSpectralRadius(const SimTK::System& system, const SimTK::State& state,
                              int iterations);

}  // namespace shipmotion
