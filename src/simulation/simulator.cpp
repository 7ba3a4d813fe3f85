#include "src/simulation/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "src/simulation/control_sampling.h"
#include "src/simulation/row_maker.h"
#include "src/simulation/step_knots.h"

namespace shipmotion {

namespace {

std::unique_ptr<SimTK::Integrator> makeIntegrator(const std::string& name,
                                                  const SimTK::MultibodySystem& system) {
  if (name == "cpodes") return std::make_unique<SimTK::CPodesIntegrator>(system);
  if (name == "rk_merson") return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  if (name == "rk_feldberg") return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
  if (name == "rk3") return std::make_unique<SimTK::RungeKutta3Integrator>(system);
  if (name == "verlet") return std::make_unique<SimTK::VerletIntegrator>(system);
  return nullptr;
}

// whether every vertex of the hull is below the calm water plane (z_W < 0), i.e. the whole
// hull is under water. The vertices are sorted highest first in B, so that a floating hull
// answers after one or a few of them.
class SubmergenceCheck {
 public:
  explicit SubmergenceCheck(const HullMesh& mesh)
      : vertices_(mesh.vertices.begin(), mesh.vertices.end()) {
    std::sort(vertices_.begin(), vertices_.end(),
              [](const Vector3& a, const Vector3& b) { return a.z() > b.z(); });
  }
  bool isSubmerged(const HullMotion& motion) const {
    const Vector3 z_W_in_B = motion.R_WB.row(2).transpose();
    for (const Vector3& p_BoV : vertices_) {
      if (motion.p_WBo.z() + z_W_in_B.dot(p_BoV) > 0.0) return false;
    }
    return true;
  }

 private:
  std::vector<Vector3> vertices_;
};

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

std::vector<std::string> integratorNames() {
  return {"cpodes", "rk_merson", "rk_feldberg", "rk3", "verlet"};
}

void validateSimulationOptions(const SimulationOptions& options) {
  const auto fail = [](const std::string& key, double value, const std::string& allowed) {
    std::ostringstream out;
    out << "simulation: " << key << " = " << value << " is invalid; allowed: " << allowed;
    throw std::invalid_argument(out.str());
  };
  if (!(options.duration > 0.0) || !std::isfinite(options.duration)) {
    fail("duration", options.duration, "finite and > 0 s");
  }
  if (!(options.output_interval > 0.0) || !std::isfinite(options.output_interval)) {
    fail("output_interval", options.output_interval, "finite and > 0 s");
  }
  if (!(options.accuracy > 0.0 && options.accuracy <= 0.1)) {
    fail("accuracy", options.accuracy, "(0, 0.1]");
  }
  if (!(options.ballast_fold_interval > 0.0) || !std::isfinite(options.ballast_fold_interval)) {
    fail("ballast_fold_interval", options.ballast_fold_interval, "finite and > 0 s");
  }
  if (!(options.capsize_heel > 0.0 && options.capsize_heel <= kPi)) {
    fail("capsize_heel", options.capsize_heel, "(0, pi] rad");
  }
  if (!(options.min_mean_step > 0.0) || !std::isfinite(options.min_mean_step)) {
    fail("min_mean_step", options.min_mean_step, "finite and > 0 s");
  }
  if (options.step_window < 1) {
    fail("step_window", static_cast<double>(options.step_window), ">= 1");
  }
  bool known = false;
  for (const auto& name : integratorNames()) known = known || name == options.integrator;
  if (!known) {
    std::ostringstream out;
    out << "simulation: integrator '" << options.integrator << "' is unknown; allowed:";
    for (const auto& name : integratorNames()) out << " " << name;
    throw std::invalid_argument(out.str());
  }
}

namespace {

// a stop found at the end of an integrator step
struct StepStop {
  StopReason reason = StopReason::kCompleted;
  double time = 0.0;
  HullMotion motion;   // the state at `time`
  bool exact = false;  // `time` is the end of the step (the integrator's own state)
  bool record_row = true;
  std::string message;
};

SimulationResult runSimulation(ShipSystem& ship, const SimulationOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const RowMaker row_maker(ship, options.record_energy);
  const HydrostaticLoad& hydrostatics = row_maker.getHydrostatics();
  const HullMesh& mesh = hydrostatics.getMesh();
  const double hull_volume = enclosedVolume(mesh);
  const SubmergenceCheck submergence(mesh);
  const VesselModel& model = ship.getModel();

  SimulationResult result;
  result.event_times = collectEventTimes(model, options);
  // the slots hold what the plan says at t = 0, whatever an earlier run left in them
  SimTK::State state =
      ship.applyCargoPlan(ship.makeState(options.initial_pose, options.initial_nu));
  ControlSystem* control = model.control.get();
  const auto stop = [&](StopReason reason, const std::string& message) {
    result.stop_reason = reason;
    result.stop_message = message;
  };
  // the controllers at t = 0: a fresh start (flows zero); their first sample follows the
  // pause at t = 0
  std::optional<ControlSampler> sampler;
  if (control) {
    sampler.emplace(ship, *control, [&](const SimTK::State& s) {
      const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(&s.getQ()[0], s.getNQ());
      const Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(&s.getU()[0], s.getNU());
      return row_maker.make(ship.getMotion(s), nullptr, &q, &u, control->getSignalParts());
    });
    state = sampler->reset(state);
  }
  // a pause (options.pause) at the exact state s, before the controllers sample there:
  // false when the caller stops the run
  double next_pause = options.pause ? 0.0 : SimTK::Infinity;
  const auto pauseAt = [&](SimTK::State& s) {
    ship.getSystem().realize(s, SimTK::Stage::Velocity);
    next_pause = options.pause(row_maker.make(ship.getMotion(s), &s));
    if (!std::isnan(next_pause)) return true;
    std::ostringstream out;
    out << "stopped by the caller at t = " << s.getTime() << " s";
    stop(StopReason::kStoppedByCaller, out.str());
    return false;
  };
  const bool paused_out = options.pause && !pauseAt(state);
  if (sampler) sampler->sample(state);
  std::unique_ptr<SimTK::Integrator> integrator =
      makeIntegrator(options.integrator, ship.getSystem());
  integrator->setAccuracy(options.accuracy);
  integrator->setFinalTime(options.duration);
  // the integrator returns after every internal step, where the stop conditions and the
  // extremes are checked. Rows come from our own interpolation between steps (dense
  // output); with record_energy the integrator lands on every output time instead, so the
  // energy is that of an exact state
  const bool dense = !options.record_energy;
  integrator->setReturnEveryInternalStep(true);
  if (!dense) integrator->setAllowInterpolation(false);
  integrator->initialize(state);

  const auto isInterrupted = [&]() {
    return options.interrupted != nullptr && options.interrupted->load();
  };
  MotionExtremes& extremes = result.extremes;
  const auto updateExtremes = [&](const OutputRow& row) {
    extremes.heel.update(row.eta[kRoll], row.time);
    extremes.trim.update(row.eta[kPitch], row.time);
    extremes.draft.update(std::max({row.draft_mid, row.draft_fwd, row.draft_aft}), row.time);
    extremes.hook_load.update(row.hook_load, row.time);
  };
  const auto pushRow = [&](const OutputRow& row) {
    result.rows.push_back(row);
    updateExtremes(row);
  };
  // a row is kept, then checked: the row that shows the failure is part of the record
  const auto recordAndCheck = [&](const HullMotion& motion, const SimTK::State* exact,
                                  const Eigen::VectorXd* q = nullptr,
                                  const Eigen::VectorXd* u = nullptr) {
    const OutputRow row = row_maker.make(motion, exact, q, u);
    pushRow(row);
    // the message's stream only when a row stops the run (its construction was 2 % of a
    // row's cost, callgrind)
    const auto stopAt = [&](StopReason reason, const auto& write) {
      std::ostringstream out;
      write(out);
      stop(reason, out.str());
    };
    if (!row.eta.allFinite() || !row.nu.allFinite()) {
      stopAt(StopReason::kNotFinite, [&](std::ostream& out) {
        out << "the state became non-finite (NaN or infinite) at t = " << row.time << " s";
      });
    } else if (row.submerged_volume >= hull_volume * (1.0 - 1e-9)) {
      stopAt(StopReason::kSinking, [&](std::ostream& out) {
        out << "the vessel sank at t = " << row.time << " s: the whole hull (" << hull_volume
            << " m^3) is under water";
      });
    } else if (std::abs(row.eta[kRoll]) > options.capsize_heel) {
      stopAt(StopReason::kCapsize, [&](std::ostream& out) {
        out << "the vessel capsized at t = " << row.time << " s: heel " << radToDeg(row.eta[kRoll])
            << " deg exceeds the capsize limit " << radToDeg(options.capsize_heel) << " deg";
      });
    }
    if (result.stop_reason == StopReason::kCompleted && options.observer &&
        !options.observer(row)) {
      stopAt(StopReason::kStoppedByCaller, [&](std::ostream& out) {
        out << "stopped by the caller at t = " << row.time << " s";
      });
    }
    return result.stop_reason == StopReason::kCompleted;
  };
  // why the hull cannot be followed, when the reason is plain
  const auto collapseHint = [&](const HullMotion& motion) -> std::string {
    if (!motion.p_WBo.allFinite()) return "";
    return hydrostatics.calcSubmerged(motion).volume > 0.0 ? "" : " (the hull is out of the water)";
  };

  // the hull after a failed step: the integrator's state may be realized below Position
  // (after an event's restart), so a realized copy is read, not the state itself
  const auto failedMotion = [&]() {
    SimTK::State failed = integrator->getState();
    ship.getSystem().realize(failed, SimTK::Stage::Position);
    return ship.getMotion(failed);
  };

  // the step-collapse guard's window: total steps and time at its start
  long window_steps = 0;
  double window_time = 0.0;
  // the stop conditions at the end of the step previous -> current, and the extremes there
  const auto checkStep = [&](const Knot& previous, const Knot& current) {
    StepStop found;
    found.time = current.t;
    found.exact = true;
    std::ostringstream out;
    if (!current.q.allFinite() || !current.u.allFinite()) {
      found.motion = knotMotion(current);
      out << "the state became non-finite (NaN or infinite) at t = " << current.t << " s";
      found.reason = StopReason::kNotFinite;
      found.message = out.str();
      return found;
    }
    found.motion = knotMotion(current);
    const HullMotion& motion = found.motion;
    const Vector3 rpy = rollPitchYawFromRotation(toSimTKRotation(motion.R_WB));
    const bool capsized = std::abs(rpy[0]) > options.capsize_heel;
    if (!capsized) {  // a capsize's extremes end at its crossing, with the stop row
      extremes.heel.update(rpy[0], current.t);
      extremes.trim.update(rpy[1], current.t);
      extremes.draft.update(row_maker.deepestDraft(motion), current.t);
      if (model.cargo) {
        extremes.hook_load.update(model.cargo->calcHookLoad(current.t, model.gravity), current.t);
      }
    }
    const long steps = result.steps + integrator->getNumStepsTaken();
    if (capsized) {
      found.time = current.t > previous.t
                       ? findHeelCrossing(previous, current, options.capsize_heel)
                       : current.t;
      found.exact = found.time >= current.t;
      if (!found.exact) found.motion = interpolateMotion(previous, current, found.time);
      out << "the vessel capsized at t = " << found.time << " s: heel "
          << radToDeg(heelOf(found.motion)) << " deg passes the capsize limit "
          << radToDeg(options.capsize_heel) << " deg";
      found.reason = StopReason::kCapsize;
    } else if (submergence.isSubmerged(motion)) {
      out << "the vessel sank at t = " << current.t << " s: the whole hull (" << hull_volume
          << " m^3) is under water";
      found.reason = StopReason::kSinking;
    } else if (steps - window_steps >= options.step_window) {
      const double advanced = current.t - window_time;
      if (advanced < static_cast<double>(steps - window_steps) * options.min_mean_step) {
        out << "the integrator's step collapsed at t = " << current.t
            << " s: " << steps - window_steps << " steps advanced the time by only " << advanced
            << " s (a mean step below " << options.min_mean_step
            << " s); the loads are beyond what the model can follow" << collapseHint(motion);
        found.reason = StopReason::kIntegratorFailure;
      }
      window_steps = steps;
      window_time = current.t;
    }
    if (found.reason == StopReason::kCompleted && isInterrupted()) {
      out << "stopped by the caller at t = " << current.t << " s";
      found.reason = StopReason::kStoppedByCaller;
      found.record_row = false;
    }
    found.message = out.str();
    return found;
  };

  // output k is at min(k dt, duration), k = 0 .. output_count
  constexpr double kTimeTolerance = 1e-9;  // s: an event and an output this close coincide
  const long output_count =
      static_cast<long>(std::ceil(options.duration / options.output_interval - kTimeTolerance));
  // every row at once (k = 0 .. output_count, and a stop row): no copies of the rows as
  // the vector grows
  result.rows.reserve(static_cast<size_t>(output_count) + 2);
  const auto outputTime = [&](long k) {
    return std::min(k * options.output_interval, options.duration);
  };
  long next_output = 1;
  const auto currentMotion = [&]() { return ship.getMotion(integrator->getState()); };
  bool running = recordAndCheck(currentMotion(), &integrator->getState()) && !paused_out;
  Knot previous = makeKnot(ship.getSystem(), integrator->getState());
  // from here on a force evaluation throws while the interrupt flag is up
  ship.setInterruptFlag(options.interrupted);
  // rows at output times in (previous.t, current.t] that lie before `limit`
  const auto emitRowsBefore = [&](const Knot& current, double limit) {
    while (running && next_output <= output_count) {
      const double t = outputTime(next_output);
      if (t > current.t + kTimeTolerance || t >= limit - kTimeTolerance) break;
      const bool exact = std::abs(t - current.t) <= kTimeTolerance;
      Eigen::VectorXd q, u;
      if (!exact) interpolateCoordinates(previous, current, t, &q, &u);
      running = recordAndCheck(exact ? currentMotion() : interpolateMotion(previous, current, t),
                               exact ? &integrator->getState() : nullptr, &q, &u);
      ++next_output;
    }
  };

  size_t next_event = 0;
  while (running) {
    const double t_cargo =
        next_event < result.event_times.size() ? result.event_times[next_event] : SimTK::Infinity;
    const double t_control =
        control ? control->getNextEventTime(integrator->getTime()) : SimTK::Infinity;
    const double t_event = std::min({t_cargo, t_control, next_pause});
    const double segment_end = std::min(t_event, options.duration);
    // integrate the continuous interval up to the next event (or the end)
    try {
      while (running && integrator->getTime() < segment_end - kTimeTolerance) {
        const double target = dense ? segment_end : std::min(outputTime(next_output), segment_end);
        if (integrator->stepTo(target, t_event) == SimTK::Integrator::EndOfSimulation &&
            integrator->getTime() < segment_end - kTimeTolerance) {
          std::ostringstream out;
          out << "the integrator ended the simulation early at t = " << integrator->getTime()
              << " s";
          stop(StopReason::kIntegratorFailure, out.str());
          running = false;
          break;
        }
        // an integrator that recovers from a throwing force element (cpodes retries with
        // ever smaller steps) must not hide the bug
        if (ship.getForceFailure().failed) throw InternalError(internalErrorMessage(ship, ""));
        const Knot current = makeKnot(ship.getSystem(), integrator->getState());
        const StepStop step_stop = checkStep(previous, current);
        const bool stopping = step_stop.reason != StopReason::kCompleted;
        emitRowsBefore(current, stopping ? step_stop.time : segment_end);
        if (running && stopping) {
          if (step_stop.record_row) {
            Eigen::VectorXd q, u;
            if (!step_stop.exact) interpolateCoordinates(previous, current, step_stop.time, &q, &u);
            pushRow(row_maker.make(step_stop.motion,
                                   step_stop.exact ? &integrator->getState() : nullptr, &q, &u));
          }
          stop(step_stop.reason, step_stop.message);
          running = false;
        }
        previous = current;
      }
      if (!running) break;
      // the event is applied before the row at its time is taken
      if (t_event <= options.duration + kTimeTolerance) {
        const bool cargo = t_cargo <= t_event + kTimeTolerance;
        const bool refold = cargo || (control && control->isFoldTime(t_event));
        const bool pausing = next_pause <= t_event + kTimeTolerance;
        const bool sampling = sampler && (cargo || t_control <= t_event + kTimeTolerance);
        // only discrete variables change at a sample or a pause (a pump's water is continuous
        // in time): the integrator goes on in place (control_sampling.h)
        if (!refold && std::abs(integrator->getAdvancedTime() - t_event) <= kTimeTolerance) {
          if (pausing && !pauseAt(integrator->updAdvancedState())) break;
          if (sampling) sampler->sampleInPlace(*integrator);
        } else {
          // initialize() restarts the step count but not the realization count: reset both
          // after taking them, so that each restart adds only its own segment's
          result.steps += integrator->getNumStepsTaken();
          result.force_evaluations += integrator->getNumRealizations();
          integrator->resetAllStatistics();
          SimTK::State at_event = integrator->getState();
          at_event = refold ? ship.applyCargoPlan(at_event) : ship.carryState(at_event);
          if (pausing && !pauseAt(at_event)) break;
          if (sampling) sampler->sample(at_event);
          integrator->initialize(at_event);
        }
        previous = makeKnot(ship.getSystem(), integrator->getState());
        if (cargo) ++next_event;
      }
    } catch (const std::exception& error) {
      // Simbody turns every exception inside a step into Integrator::StepFailed: a force
      // element's own exception is a bug, a collapsing step is the integrator's verdict
      if (ship.getForceFailure().failed)
        throw InternalError(internalErrorMessage(ship, error.what()));
      std::ostringstream out;
      if (isInterrupted()) {
        out << "stopped by the caller at t = " << integrator->getTime() << " s";
        stop(StopReason::kStoppedByCaller, out.str());
        break;
      }
      if (dynamic_cast<const SimTK::Exception::Base*>(&error) == nullptr) {
        throw InternalError(internalErrorMessage(ship, error.what()));
      }
      out << "the integrator failed at t = " << integrator->getTime()
          << " s: " << oneLine(error.what()) << collapseHint(failedMotion());
      stop(StopReason::kIntegratorFailure, out.str());
      break;
    }
    emitRowsBefore(previous, segment_end + 2 * kTimeTolerance);
    if (segment_end >= options.duration) break;
  }
  result.steps += integrator->getNumStepsTaken();
  result.force_evaluations += integrator->getNumRealizations();
  if (control) result.control_events = control->getEvents();
  if (sampler) result.control_samples = sampler->getSampleCount();
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace

SimulationResult simulate(ShipSystem& ship, const SimulationOptions& options) {
  validateSimulationOptions(options);
  // the guard's flag and record belong to this run only
  struct GuardScope {
    ShipSystem& ship;
    ~GuardScope() { ship.setInterruptFlag(nullptr); }
  } scope{ship};
  ship.clearForceFailure();
  try {
    return runSimulation(ship, options);
  } catch (const InternalError&) {
    throw;
  } catch (const std::exception& error) {
    throw InternalError(internalErrorMessage(ship, error.what()));
  }
}

}  // namespace shipmotion
