// One run of a ShipSystem in time (simulate(), simulator.h): the run's state as members and
// its steps as methods. A run starts (the state at t = 0, its row), then goes segment by
// segment: it integrates up to the next event (a cargo event, a fold of the ballast water,
// a control sample, a pause), checking the stops at every integrator step and writing the
// rows due in it; it applies the event; it ends at the duration or at the first stop.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include <Simbody.h>

#include "src/simulation/control_sampling.h"
#include "src/simulation/embedded_stepper.h"
#include "src/simulation/integrator_switch.h"
#include "src/simulation/row_maker.h"
#include "src/simulation/simulator.h"
#include "src/simulation/step_knots.h"
#include "src/simulation/step_stops.h"

namespace shipmotion {

class RunLoop {
 public:
  RunLoop(ShipSystem& ship, const SimulationOptions& options);
  RunLoop(const RunLoop&) = delete;  // the sampler's row function points back here
  RunLoop& operator=(const RunLoop&) = delete;

  // the whole run, once
  SimulationResult run();

 private:
  // the continuous interval from the integrator's time to `end` = min(t_event, duration)
  struct Segment {
    double t_cargo;    // s, the next cargo (or ballast fold) event; +inf: none
    double t_control;  // s, the controllers' next sample or fold; +inf: none
    double t_event;    // s, the earliest of these and the next pause
    double end;        // s
  };

  const std::chrono::steady_clock::time_point wall_start_;
  ShipSystem& ship_;
  const SimulationOptions& options_;
  const VesselModel& model_;
  ControlSystem* control_;  // null without controllers
  const RowMaker row_maker_;
  StepStopCheck step_check_;
  // rows come from our own interpolation between steps (dense output); with record_energy
  // the integrator lands on every output time instead, so the energy is that of an exact
  // state
  const bool dense_;
  const long output_count_;  // output k is at min(k dt, duration), k = 0 .. output_count_

  SimulationResult result_;
  std::optional<ControlSampler> sampler_;
  // Simbody's integrator, unless "auto"
  std::unique_ptr<SimTK::Integrator> integrator_;
  std::optional<IntegratorSwitch> switch_;  // integrator "auto" only
  // "auto"'s method of the moment (merson_stepper.h, rosenbrock_stepper.h), null otherwise
  std::unique_ptr<EmbeddedStepper> stepper_;
  double last_explicit_step_ = 0.0;  // s, "auto"'s last RK-Merson step of full size
  Knot previous_;                    // the state at the last step's end (or after the last event)
  long next_output_ = 1;
  size_t next_event_ = 0;            // into result_.event_times
  double next_pause_;                // s, +inf: none
  const long evaluations_at_start_;  // the ship's force evaluations before this run
  bool running_ = true;

  void start();
  SimTK::State makeStartState();
  // initial_step > 0: the first step to try (s); else the integrator's choice
  void startIntegrator(SimTK::State state, double initial_step = 0.0);
  Segment nextSegment() const;
  void integrate(const Segment& segment);
  void step(const Segment& segment);
  void considerSwitch(const Segment& segment);
  void applyEvent(const Segment& segment);
  bool restartAt(double t_event, bool refold, bool pausing, bool sampling);
  SimulationResult finish();

  void emitRowsBefore(const Knot& current, double limit);
  void observe(const OutputRow& row);
  void pushRow(OutputRow row);
  void recordStop(const StepStop& found, const Knot& current);
  bool pauseAt(SimTK::State& state);
  void stopOnException(const std::exception& error);
  void stop(StopReason reason, const std::string& message);
  void takeStatistics();
  double outputTime(long k) const;
  HullMotion currentMotion() const { return ship_.getMotion(state()); }
  // of the method running: stepper_ while there is one, else integrator_
  const SimTK::State& state() const;
  long stepsTaken() const;
  long realizations() const;
  long errorTestFailures() const;
  double previousStepSize() const;
};

// the message of an InternalError: the force element's exception when one threw, else
// `what` on one line
std::string internalErrorMessage(const ShipSystem& ship, const std::string& what);

}  // namespace shipmotion
