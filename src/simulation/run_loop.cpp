#include "src/simulation/run_loop.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "src/core/prefault.h"
#include "src/simulation/merson_stepper.h"
#include "src/simulation/rosenbrock_stepper.h"

namespace shipmotion {

namespace {

constexpr double kTimeTolerance = 1e-9;  // s: an event and an output this close coincide

std::unique_ptr<SimTK::Integrator> makeIntegrator(const std::string& name,
                                                  const SimTK::MultibodySystem& system) {
  if (name == "cpodes") return std::make_unique<SimTK::CPodesIntegrator>(system);
  if (name == "rk_merson") return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  if (name == "rk_feldberg") return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
  if (name == "rk3") return std::make_unique<SimTK::RungeKutta3Integrator>(system);
  if (name == "verlet") return std::make_unique<SimTK::VerletIntegrator>(system);
  return nullptr;
}

// one line from a (multi-line) Simbody message
std::string oneLine(const std::string& text) {
  std::string line;
  for (const char c : text) {
    if (c == '\n') {
      if (!line.empty() && line.back() != ' ') line += ' ';
    } else {
      line += c;
    }
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

// cargo events, and folds of the ballast water while it flows
std::vector<double> collectEventTimes(const VesselModel& model, const SimulationOptions& options) {
  if (!model.cargo) return {};
  std::vector<double> times = model.cargo->getEventTimes(options.duration);
  if (model.lifts) {
    const std::vector<double> lift_times = model.lifts->getEventTimes(options.duration);
    times.insert(times.end(), lift_times.begin(), lift_times.end());
  }
  for (const auto& transfer : model.cargo->getTransfers()) {
    for (double t = transfer.start + options.ballast_fold_interval; t < transfer.end();
         t += options.ballast_fold_interval) {
      if (t <= options.duration) times.push_back(t);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace

std::string internalErrorMessage(const ShipSystem& ship, const std::string& what) {
  std::ostringstream out;
  const ForceFailure& failure = ship.getForceFailure();
  if (failure.failed) {
    out << "internal error: a force element threw at t = " << failure.time
        << " s: " << failure.what;
  } else {
    out << "internal error in the simulation: " << oneLine(what);
  }
  return out.str();
}

RunLoop::RunLoop(ShipSystem& ship, const SimulationOptions& options)
    : wall_start_(std::chrono::steady_clock::now()),
      ship_(ship),
      options_(options),
      model_(ship.getModel()),
      control_(model_.control.get()),
      row_maker_(ship, options.record_energy),
      step_check_(row_maker_, model_, options),
      dense_(!options.record_energy),
      output_count_(static_cast<long>(
          std::ceil(options.duration / options.output_interval - kTimeTolerance))),
      next_pause_(options.pause ? 0.0 : SimTK::Infinity),
      evaluations_at_start_(ship.getForceEvaluations()) {
  if (options.integrator == "auto") switch_.emplace();
}

SimulationResult RunLoop::run() {
  start();
  while (running_) {
    const Segment segment = nextSegment();
    try {
      integrate(segment);
      if (running_) applyEvent(segment);
    } catch (const std::exception& error) {
      stopOnException(error);
    }
    if (!running_) break;
    emitRowsBefore(previous_, segment.end + 2 * kTimeTolerance);
    if (segment.end >= options_.duration) break;
  }
  return finish();
}

// the state at t = 0 (the plan applied, the controllers reset), the pause and the
// controllers' first sample there, and its row
void RunLoop::start() {
  result_.event_times = collectEventTimes(model_, options_);
  SimTK::State start_state = makeStartState();
  if (options_.pause) pauseAt(start_state);
  if (sampler_) sampler_->sample(start_state);
  startIntegrator(std::move(start_state));
  if (options_.keep_rows) {
    // every row at once (k = 0 .. output_count_, and a stop row): no copies as it grows
    result_.rows.reserve(static_cast<size_t>(output_count_) + 2);
    // the first 16 MiB of them faulted in at once (a run that stops early, or a long one
    // at fine output, need not make the whole block resident at t = 0)
    prefaultForWriting(result_.rows.data(),
                       std::min<size_t>(result_.rows.capacity() * sizeof(OutputRow), 16u << 20));
  } else {
    result_.rows.reserve(3);  // the first, the last observed, a stop row
  }
  previous_ = makeKnot(ship_.getSystem(), state());
  pushRow(row_maker_.make(currentMotion(), &state()));
  const StepStop found = step_check_.checkStart(previous_);
  if (found.reason != StopReason::kCompleted) stop(found.reason, found.message);
  observe(result_.rows.back());
  // from here on a force evaluation throws while the interrupt flag is up
  ship_.setInterruptFlag(options_.interrupted);
}

SimTK::State RunLoop::makeStartState() {
  // the slots hold what the plan says at t = 0, whatever an earlier run left in them
  const SimTK::State state =
      ship_.applyCargoPlan(ship_.makeState(options_.initial_pose, options_.initial_nu));
  if (!control_) return state;
  sampler_.emplace(ship_, *control_, [this](const SimTK::State& s) {
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(&s.getQ()[0], s.getNQ());
    const Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(&s.getU()[0], s.getNU());
    return row_maker_.make(ship_.getMotion(s), nullptr, &q, &u, control_->getSignalParts());
  });
  return sampler_->reset(state);  // a fresh start: flows zero
}

void RunLoop::startIntegrator(SimTK::State state, double initial_step) {
  if (switch_) {
    if (switch_->getMethod() == IntegratorSwitch::Method::kImplicit) {
      stepper_ = std::make_unique<RosenbrockStepper>(ship_.getSystem(), options_.accuracy);
    } else {
      stepper_ = std::make_unique<MersonStepper>(ship_.getSystem(), options_.accuracy);
    }
    stepper_->initialize(std::move(state), initial_step);
    return;
  }
  integrator_ = makeIntegrator(options_.integrator, ship_.getSystem());
  integrator_->setAccuracy(options_.accuracy);
  // without interpolation every step ends on its target, the last at the duration, so no
  // final time is needed; CPodes must not have one: it keeps the previous target as its stop
  // time and, at the final time, ends the run one target early (Simbody 3.7
  // CPodesIntegratorRep::stepTo resets its "fake tstop" only below the final time)
  const bool cpodes = options_.integrator == "cpodes";
  if (dense_ || !cpodes) integrator_->setFinalTime(options_.duration);
  // the integrator returns after every internal step, where the stops and the extremes are
  // checked
  integrator_->setReturnEveryInternalStep(true);
  if (!dense_) integrator_->setAllowInterpolation(false);
  if (initial_step > 0.0) integrator_->setInitialStepSize(initial_step);
  integrator_->initialize(state);
}

RunLoop::Segment RunLoop::nextSegment() const {
  Segment segment;
  segment.t_cargo =
      next_event_ < result_.event_times.size() ? result_.event_times[next_event_] : SimTK::Infinity;
  segment.t_control = control_ ? control_->getNextEventTime(state().getTime()) : SimTK::Infinity;
  segment.t_event = std::min({segment.t_cargo, segment.t_control, next_pause_});
  segment.end = std::min(segment.t_event, options_.duration);
  return segment;
}

void RunLoop::integrate(const Segment& segment) {
  while (running_ && state().getTime() < segment.end - kTimeTolerance) step(segment);
}

// one integrator step: its stops, then the rows due within it
void RunLoop::step(const Segment& segment) {
  const double target = dense_ ? segment.end : std::min(outputTime(next_output_), segment.end);
  if (stepper_) {
    stepper_->step(target);
  } else if (integrator_->stepTo(target, segment.t_event) == SimTK::Integrator::EndOfSimulation &&
             integrator_->getTime() < segment.end - kTimeTolerance) {
    std::ostringstream out;
    out << "the integrator ended the simulation early at t = " << integrator_->getTime() << " s";
    stop(StopReason::kIntegratorFailure, out.str());
    return;
  }
  // an integrator that recovers from a throwing force element (cpodes retries with ever
  // smaller steps) must not hide the bug
  if (ship_.getForceFailure().failed) throw InternalError(internalErrorMessage(ship_, ""));
  Knot current = makeKnot(ship_.getSystem(), state());
  const long steps = result_.steps + stepsTaken();
  const StepStop found = step_check_.check(previous_, current, steps, &result_.extremes);
  const bool stopping = found.reason != StopReason::kCompleted;
  emitRowsBefore(current, stopping ? found.rows_until : segment.end);
  if (running_ && stopping) recordStop(found, current);
  previous_ = std::move(current);
  if (switch_ && running_) {
    // a step of the size RK-Merson chose, not one cut short to land on the target
    if (switch_->getMethod() == IntegratorSwitch::Method::kExplicit &&
        state().getTime() < target - kTimeTolerance) {
      last_explicit_step_ = previousStepSize();
    }
    considerSwitch(segment);
  }
}

// integrator "auto": the other method from here when the switch says so
void RunLoop::considerSwitch(const Segment& segment) {
  const IntegratorSwitch::Method before = switch_->getMethod();
  const double t = state().getTime();
  const bool steady =
      !control_ && !model_.lifts && !ship_.getVesselForce().variesWithTime(t, segment.end);
  const auto spectral_radius = [this] {
    return estimateSpectralRadius(ship_.getSystem(), state(), IntegratorSwitch::kRadiusIterations);
  };
  const IntegratorSwitch::Method after = switch_->afterStep(
      {t, previousStepSize(), errorTestFailures(), realizations(), segment.end - t, steady},
      spectral_radius);
  if (after == before) return;
  takeStatistics();
  // either method starts with the step RK-Merson last reached
  startIntegrator(ship_.carryState(state()), last_explicit_step_);
  ++result_.integrator_switches;
  previous_ = makeKnot(ship_.getSystem(), state());
}

// the event at the segment's end, applied before the row at its time is taken
void RunLoop::applyEvent(const Segment& segment) {
  const double t_event = segment.t_event;
  if (t_event > options_.duration + kTimeTolerance) return;
  const bool cargo = segment.t_cargo <= t_event + kTimeTolerance;
  const bool refold = cargo || (control_ && control_->isFoldTime(t_event));
  const bool pausing = next_pause_ <= t_event + kTimeTolerance;
  const bool sampling = sampler_ && (cargo || segment.t_control <= t_event + kTimeTolerance);
  // only discrete variables change at a sample or a pause (a pump's water is continuous in
  // time): Simbody's integrator goes on in place (control_sampling.h); "auto"'s methods
  // restart there instead, with RK-Merson, as at any event (a restart costs them one
  // realization)
  if (!refold && integrator_ &&
      std::abs(integrator_->getAdvancedTime() - t_event) <= kTimeTolerance) {
    if (pausing && !pauseAt(integrator_->updAdvancedState())) return;
    if (sampling) sampler_->sampleInPlace(*integrator_);
  } else if (!restartAt(t_event, refold, pausing, sampling)) {
    return;
  }
  previous_ = makeKnot(ship_.getSystem(), state());
  if (cargo) ++next_event_;
}

// the integrator restarted from its state at the event, with the cargo plan applied anew
// (refold) or the state carried over; false when a pause there stops the run
bool RunLoop::restartAt(double t_event, bool refold, bool pausing, bool sampling) {
  // Simbody's initialize() restarts the step count but not its other counters: all reset
  // after the steps are taken, so that each restart adds only its own segment's
  takeStatistics();
  if (integrator_) integrator_->resetAllStatistics();
  // the integrator may return a hair before the event, within kTimeTolerance of the
  // segment's end (9.7e-10 s at accuracy 1e-11): the event happens at its own time, where
  // the plan is read (an item due then would otherwise stay off the hull's bodies until the
  // next event, while its hook load already holds it up: event_time_test.cpp)
  SimTK::State at_event =
      refold ? ship_.applyCargoPlan(state(), t_event) : ship_.carryState(state(), t_event);
  if (pausing && !pauseAt(at_event)) return false;
  if (sampling) sampler_->sample(at_event);
  if (!switch_) {
    integrator_->initialize(at_event);
    return true;
  }
  // "auto" goes on with the step RK-Merson had reached (its error control shrinks it where
  // the event needs): most events are ballast folds, which barely move the vessel, and a
  // restart from the first guess (a tenth of the system's time scale) costs four short steps
  // each
  if (switch_->restart()) ++result_.integrator_switches;
  startIntegrator(std::move(at_event), last_explicit_step_);
  return true;
}

SimulationResult RunLoop::finish() {
  takeStatistics();
  result_.force_evaluations = ship_.getForceEvaluations() - evaluations_at_start_;
  if (control_) result_.control_events = control_->getEvents();
  if (sampler_) result_.control_samples = sampler_->getSampleCount();
  result_.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  return std::move(result_);
}

// rows at the output times in (previous_.t, current.t] that lie before `limit`
void RunLoop::emitRowsBefore(const Knot& current, double limit) {
  while (running_ && next_output_ <= output_count_) {
    const double t = outputTime(next_output_);
    if (t > current.t + kTimeTolerance || t >= limit - kTimeTolerance) break;
    if (std::abs(t - current.t) <= kTimeTolerance) {
      pushRow(row_maker_.make(currentMotion(), &state()));
    } else {
      Eigen::VectorXd q, u;
      interpolateCoordinates(previous_, current, t, &q, &u);
      pushRow(row_maker_.make(interpolateMotion(previous_, current, t), nullptr, &q, &u));
    }
    observe(result_.rows.back());
    ++next_output_;
  }
}

// the caller's observer sees each row once it is kept; false from it stops the run
void RunLoop::observe(const OutputRow& row) {
  if (result_.stop_reason != StopReason::kCompleted || !options_.observer) return;
  if (options_.observer(row)) {
    // the caller has the row: the loop keeps the first and this one
    std::vector<OutputRow>& rows = result_.rows;
    if (!options_.keep_rows && rows.size() > 2) {
      rows[1] = std::move(rows.back());
      rows.pop_back();
    }
    return;
  }
  std::ostringstream out;
  out << "stopped by the caller at t = " << row.time << " s";
  stop(StopReason::kStoppedByCaller, out.str());
}

void RunLoop::pushRow(OutputRow row) {
  MotionExtremes& extremes = result_.extremes;
  extremes.heel.update(row.eta[kRoll], row.time);
  extremes.trim.update(row.eta[kPitch], row.time);
  extremes.draft.update(std::max({row.draft_mid, row.draft_fwd, row.draft_aft}), row.time);
  extremes.hook_load.update(row.hook_load, row.time);
  const double gm_fluid = row.GM_T - row.free_surface_correction;
  if (result_.row_count == 0 || gm_fluid < extremes.min_gm_t_fluid.value)
    extremes.min_gm_t_fluid = {gm_fluid, row.time};
  ++result_.row_count;
  result_.rows.emplace_back(std::move(row));
}

// the stop row (at the crossing, for a capsize) and the reason
void RunLoop::recordStop(const StepStop& found, const Knot& current) {
  if (found.record_row) {
    Eigen::VectorXd q, u;
    if (!found.exact) interpolateCoordinates(previous_, current, found.time, &q, &u);
    pushRow(row_maker_.make(found.motion, found.exact ? &state() : nullptr, &q, &u));
  }
  stop(found.reason, found.message);
}

// a pause (options_.pause) at the exact state, before the controllers sample there: false
// when the caller stops the run
bool RunLoop::pauseAt(SimTK::State& state) {
  ship_.getSystem().realize(state, SimTK::Stage::Velocity);
  next_pause_ = options_.pause(row_maker_.make(ship_.getMotion(state), &state));
  if (!std::isnan(next_pause_)) return true;
  std::ostringstream out;
  out << "stopped by the caller at t = " << state.getTime() << " s";
  stop(StopReason::kStoppedByCaller, out.str());
  return false;
}

// Simbody turns every exception inside a step into Integrator::StepFailed: a force
// element's own exception is a bug, a collapsing step is the integrator's verdict
void RunLoop::stopOnException(const std::exception& error) {
  if (ship_.getForceFailure().failed)
    throw InternalError(internalErrorMessage(ship_, error.what()));
  std::ostringstream out;
  if (isInterrupted(options_)) {
    out << "stopped by the caller at t = " << state().getTime() << " s";
    stop(StopReason::kStoppedByCaller, out.str());
    return;
  }
  if (dynamic_cast<const SimTK::Exception::Base*>(&error) == nullptr) {
    throw InternalError(internalErrorMessage(ship_, error.what()));
  }
  // the hull after the failed step: the integrator's state may be realized below Position
  // (after an event's restart), so a realized copy is read, not the state itself
  SimTK::State failed = state();
  ship_.getSystem().realize(failed, SimTK::Stage::Position);
  out << "the integrator failed at t = " << failed.getTime() << " s: " << oneLine(error.what())
      << step_check_.collapseHint(ship_.getMotion(failed));
  stop(StopReason::kIntegratorFailure, out.str());
}

// every stop ends the run
void RunLoop::stop(StopReason reason, const std::string& message) {
  result_.stop_reason = reason;
  result_.stop_message = message;
  running_ = false;
}

void RunLoop::takeStatistics() { result_.steps += stepsTaken(); }

const SimTK::State& RunLoop::state() const {
  return stepper_ ? stepper_->getState() : integrator_->getState();
}
long RunLoop::stepsTaken() const {
  return stepper_ ? stepper_->getNumStepsTaken() : integrator_->getNumStepsTaken();
}
long RunLoop::realizations() const {
  return stepper_ ? stepper_->getNumRealizations() : integrator_->getNumRealizations();
}
long RunLoop::errorTestFailures() const {
  return stepper_ ? stepper_->getNumErrorTestFailures() : integrator_->getNumErrorTestFailures();
}
double RunLoop::previousStepSize() const {
  return stepper_ ? stepper_->getPreviousStepSizeTaken() : integrator_->getPreviousStepSizeTaken();
}

double RunLoop::outputTime(long k) const {
  return std::min(k * options_.output_interval, options_.duration);
}

}  // namespace shipmotion
