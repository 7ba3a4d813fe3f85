// `compare` of a scenario with controllers (comparison.h): the run with every controller off,
// model B of the closed loop (src/analytic/closed_loop_model.h) and the figures of both runs.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "src/analytic/closed_loop_model.h"
#include "src/core/json.h"
#include "src/core/output_files.h"
#include "src/output/comparison.h"
#include "src/scenario/timeseries_sources.h"
#include "src/simulation/control_signal.h"
#include "src/simulation/control_system.h"

namespace shipmotion {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTimeTolerance = 1e-9;  // s: rows of the two runs at the same time

// the share of an interval where a linear d(s) from d0 to d1 exceeds b
double fractionAbove(double d0, double d1, double b) {
  if (d0 == d1) return d0 > b ? 1.0 : 0.0;
  const double lo = std::min(d0, d1), hi = std::max(d0, d1);
  return std::clamp((hi - b) / (hi - lo), 0.0, 1.0);
}

// the uncontrolled motions at the controlled run's times (NaN where it has no row)
std::vector<Vector3> alignMotions(const std::vector<double>& time,
                                  const std::vector<OutputRow>& rows,
                                  const std::vector<Vector3>& motions) {
  std::vector<Vector3> aligned(time.size(), Vector3::Constant(kNaN));
  for (size_t i = 0; i < time.size() && i < rows.size(); ++i) {
    if (std::abs(rows[i].time - time[i]) <= kTimeTolerance) aligned[i] = motions[i];
  }
  return aligned;
}

// why model B of the closed loop does not hold for the scenario's only controller; empty
// when it does (a linear PI law on a pump, never limited over the run)
std::string closedLoopObstacle(const Scenario& scenario, const SimulationResult& run,
                               double equilibrium_deg) {
  if (scenario.controllers.size() != 1)
    return "it models one controller; the scenario has " +
           std::to_string(scenario.controllers.size());
  const ControllerDefinition& c = scenario.controllers.front().definition;
  if (c.signal != "roll_deg" && c.signal != "pitch_deg")
    return "it models a heel or trim loop (signal roll_deg or pitch_deg), not " + c.signal;
  if (c.actuator.type != ActuatorDefinition::Type::kPump &&
      c.actuator.type != ActuatorDefinition::Type::kPumpPair)
    return "it models a pump (or a pump pair) between tanks, not a moment or force actuator";
  if (c.law.type == ControllerLaw::Type::kOnOff)
    return "the on/off law is nonlinear (a relay with a deadband and hysteresis)";
  if (c.law.type != ControllerLaw::Type::kPid) return "it models a PI feedback law only";
  if (c.law.kd != 0.0) return "it has no derivative term (kd = 0 only)";
  if (c.law.feed_forward) return "it has no feed-forward from the cargo plan";
  if (c.signal_lag != 0.0 || c.signal_noise != 0.0) return "it has no measurement lag or noise";
  if (scenario.simulation.initial_offset.head<2>() != Eigen::Vector2d::Zero())
    return "it starts at rest at the equilibrium (no initial offset)";
  std::vector<double> times = c.setpoint->breakpoints();
  times.push_back(0.0);
  for (const double t : times) {
    if (std::abs(c.setpoint->value(t) - equilibrium_deg) > 1e-9)
      return "its setpoint is the equilibrium angle at t = 0 (" + formatNumber(equilibrium_deg) +
             " deg), held over the run";
  }
  const size_t saturated = 3;  // <name>_saturated among the four values of a controller
  for (const OutputRow& row : run.rows) {
    if (row.control.size() > saturated && row.control[saturated] != 0.0)
      return "the command is limited from t = " + formatNumber(row.time) +
             " s (output, rate, pump or tank limit): the loop is nonlinear there";
  }
  return "";
}

// model B of the closed loop at the comparison's times, or the reason it is not drawn
ModelRun runClosedLoop(const ComparisonResult& comparison, const Scenario& scenario,
                       const ScenarioModel& controlled, const SimulationResult& controlled_run,
                       const Scenario& uncontrolled_scenario, const ScenarioModel& uncontrolled,
                       int* channel) {
  ModelRun run;
  run.name = "closed_loop";
  run.label = "model B, closed loop";
  run.validity =
      "Model B of the closed loop (linearised restoring, the pump as an integrator of the "
      "water's moment, the PI law sampled with a zero-order hold) holds for small heel and "
      "trim while the command stays within its limits; its coefficients are open-loop model "
      "B's, rebuilt at each cargo event with the state carried across.";
  const FloatingEquilibrium& eq = controlled.initial_table.equilibrium;
  const bool pitch = !scenario.controllers.empty() &&
                     scenario.controllers.front().definition.signal == "pitch_deg";
  *channel = pitch ? 1 : 0;
  run.error = closedLoopObstacle(scenario, controlled_run, radToDeg(pitch ? eq.pitch : eq.roll));
  if (!run.error.empty()) return run;
  try {
    // the model's definition: the scenario's names the tanks, the model's has their indices
    const ControllerDefinition& c = controlled.vessel.control->getControllers().front();
    const Dof dof = pitch ? kPitch : kRoll;
    // the cargo's and the loads' moments without the pump's water: the uncontrolled model
    const LinearModelInput input = makeLinearModelInput(uncontrolled_scenario, uncontrolled);
    const LinearSegment& start = input.segments.front();
    const auto& tanks = controlled.plan->getTanks();
    // moving water from -> to changes M_x by w (y_from - y_to), M_y by w (x_to - x_from)
    const auto lever = [&](int from_tank, int to_tank) {
      const Vector3& from = tanks.at(from_tank).centre;
      const Vector3& to = tanks.at(to_tank).centre;
      return pitch ? to.x() - from.x() : from.y() - to.y();
    };
    const bool pair = c.actuator.type == ActuatorDefinition::Type::kPumpPair;
    ClosedLoopParameters p;
    p.inertia = start.inertia[dof];
    p.damping = start.damping[dof];
    p.stiffness = start.stiffness[dof];
    for (size_t k = 1; k < input.segments.size(); ++k) {
      const LinearSegment& s = input.segments[k];
      p.changes.push_back({s.start, s.inertia[dof], s.damping[dof], s.stiffness[dof]});
    }
    // a pair: half the flow through each pump
    p.water_moment = tanks.at(c.actuator.from).water_density * scenario.environment.gravity *
                     (pair ? 0.5 * (lever(c.actuator.from, c.actuator.to) +
                                    lever(c.actuator.from2, c.actuator.to2))
                           : lever(c.actuator.from, c.actuator.to));
    // e = setpoint - signal in deg, so q = -(kp 180/pi) x for x in rad
    p.kp = c.law.kp * 180.0 / kPi;
    p.ki = c.law.ki * 180.0 / kPi;
    p.sample_period = c.sample_period;
    const std::vector<double> x = solveClosedLoop(p, *input.forcing[dof], comparison.time);
    for (const double value : x) {
      Vector3 motion = Vector3::Constant(kNaN);
      motion[*channel] = value;
      run.motion.push_back(motion);
    }
  } catch (const std::exception& error) {
    run.error = error.what();
    run.motion.clear();
  }
  return run;
}

// the open-loop models against the run that has no controller, the closed loop against the
// controlled run; the metrics against the scenario's own run are against the controlled run
void addControlMetrics(ComparisonResult& comparison, ControlComparison& control) {
  for (ErrorMetric& m : comparison.metrics) m.against = "controlled_run";
  for (const ModelRun& model : comparison.models) {
    if (!model.error.empty() || model.name == "frequency_domain") continue;
    for (int c = 0; c < kComparedChannels; ++c)
      addWindowMetrics(control.metrics, comparison, control.uncontrolled, "uncontrolled_run", model,
                       c);
  }
  if (control.closed_loop.error.empty())
    addWindowMetrics(control.metrics, comparison, comparison.simulation, "controlled_run",
                     control.closed_loop, control.closed_loop_channel);
}

Json controlRunToJson(const ControlRunFigures& f, bool pump) {
  Json out = Json::object();
  out["peak"] = f.peak.value;
  out["peak_time_s"] = f.peak.time;
  out["final"] = f.final_value;
  out["time_outside_band_s"] = f.time_outside;
  if (pump) {
    out["max_flow_m3_s"] = f.max_flow;
    out["water_moved_m3"] = f.water_moved;
  }
  return out;
}

}  // namespace

Json controlComparisonToJson(const ControlComparison& control) {
  Json out = Json::object();
  Json closed_loop = Json::object();
  closed_loop["holds"] = control.closed_loop.validity;
  if (!control.closed_loop.error.empty()) closed_loop["not_drawn"] = control.closed_loop.error;
  out["closed_loop"] = closed_loop;
  if (!control.uncontrolled_stop.empty()) out["uncontrolled_stop"] = control.uncontrolled_stop;
  Json figures = Json::array();
  for (const ControlFigures& f : control.figures) {
    Json item = Json::object();
    item["controller"] = f.controller;
    item["signal"] = f.signal;
    item["band"] = f.band;
    item["controlled"] = controlRunToJson(f.controlled, f.pump);
    item["uncontrolled"] = controlRunToJson(f.uncontrolled, f.pump);
    figures.push_back(item);
  }
  out["figures"] = figures;
  out["error_metrics"] = errorMetricsToJson(control.metrics);
  return out;
}

ControlRunFigures calcControlRunFigures(const ControllerSpec& controller,
                                        const std::vector<OutputRow>& rows,
                                        const ScenarioModel& model, const PumpSchedule* schedule,
                                        int pump) {
  const ControllerDefinition& c = controller.definition;
  const std::vector<TimeSeriesColumn> columns = makeTimeSeriesColumns(model);
  const TimeSeriesColumn& signal = findControlSignal(columns, c.signal);
  ControlRunFigures figures;
  double previous_time = 0.0, previous_offset = 0.0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const double t = rows[i].time;
    const double value = signal.value(rows[i]);
    const double offset = value - c.setpoint->value(t);
    figures.peak.update(value, t);
    figures.final_value = value;
    if (i > 0) {
      const double dt = t - previous_time;
      figures.time_outside += dt * (fractionAbove(previous_offset, offset, controller.band) +
                                    fractionAbove(-previous_offset, -offset, controller.band));
    }
    previous_time = t;
    previous_offset = offset;
  }
  if (schedule != nullptr && pump >= 0 && !rows.empty()) {
    figures.max_flow = schedule->getMaxFlow(pump, rows.back().time);
    figures.water_moved = schedule->getPumped(pump, rows.back().time);
  }
  return figures;
}

void addControlComparison(ComparisonResult& comparison, const Scenario& scenario,
                          const ScenarioModel& controlled, const SimulationResult& controlled_run,
                          const Scenario& uncontrolled_scenario, const ScenarioModel& uncontrolled,
                          const SimulationResult& uncontrolled_run) {
  ControlComparison control;
  control.uncontrolled = alignMotions(comparison.time, uncontrolled_run.rows,
                                      calcRelativeMotions(uncontrolled, uncontrolled_run.rows));
  if (uncontrolled_run.stop_reason != StopReason::kCompleted)
    control.uncontrolled_stop = uncontrolled_run.stop_message;
  control.closed_loop =
      runClosedLoop(comparison, scenario, controlled, controlled_run, uncontrolled_scenario,
                    uncontrolled, &control.closed_loop_channel);
  addControlMetrics(comparison, control);
  const ControlSystem* system = controlled.vessel.control.get();
  for (size_t k = 0; k < scenario.controllers.size(); ++k) {
    const ControllerSpec& spec = scenario.controllers[k];
    ControlFigures figures;
    figures.controller = spec.definition.name;
    figures.signal = spec.definition.signal;
    figures.band = spec.band;
    const ActuatorDefinition::Type type = spec.definition.actuator.type;
    figures.pump =
        type == ActuatorDefinition::Type::kPump || type == ActuatorDefinition::Type::kPumpPair;
    const int pump = system ? system->getPump(static_cast<int>(k)) : -1;
    const PumpSchedule* schedule = system ? &system->getPumpSchedule() : nullptr;
    figures.controlled =
        calcControlRunFigures(spec, controlled_run.rows, controlled, schedule, pump);
    const int second = system ? system->getSecondPump(static_cast<int>(k)) : -1;
    if (second >= 0 && !controlled_run.rows.empty()) {  // a pair: the flows of both pumps
      const double t_end = controlled_run.rows.back().time;
      figures.controlled.max_flow += schedule->getMaxFlow(second, t_end);
      figures.controlled.water_moved += schedule->getPumped(second, t_end);
    }
    figures.uncontrolled =
        calcControlRunFigures(spec, uncontrolled_run.rows, uncontrolled, nullptr, -1);
    control.figures.push_back(figures);
  }
  comparison.control = control;
}

}  // namespace shipmotion
