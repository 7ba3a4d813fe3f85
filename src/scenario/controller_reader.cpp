// The scenario's controllers section: controllers in the loop, each a signal, a setpoint, a
// law, an actuator and a sample period (README "controllers[i]").
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "src/core/output_files.h"
#include "src/scenario/input_checks.h"
#include "src/scenario/section_readers.h"
#include "src/scenario/time_function_input.h"
#include "src/simulation/control_signal.h"

namespace shipmotion::scenario_input {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// a gain: any finite number (NaN and infinities are refused by asDouble)
double gainOr(const InputNode& law, const std::string& key, double fallback) {
  const auto node = law.optionalChild(key);
  return node ? node->asDouble() : fallback;
}

void readPidKeys(const InputNode& law, ControllerLaw* l, double limit) {
  l->kp = gainOr(law, "kp", 0.0);
  l->ki = gainOr(law, "ki", 0.0);
  l->kd = gainOr(law, "kd", 0.0);
  l->output_min = gainOr(law, "output_min", -limit);
  l->output_max = gainOr(law, "output_max", limit);
  if (const auto max = law.optionalChild("output_max"))
    max->check(l->output_max > l->output_min,
               "must be > output_min = " + formatNumber(l->output_min));
  l->rate_limit =
      rangedNumberOr(law, "rate_limit", {0.0, kInf, true, false, "command unit/s"}, kInf);
  if (const auto aw = law.optionalChild("anti_windup"))
    l->anti_windup = aw->asChoice({"clamping", "none"}) == "none"
                         ? ControllerLaw::AntiWindup::kNone
                         : ControllerLaw::AntiWindup::kClamping;
}

ControllerLaw readLaw(const InputNode& law, double limit) {
  law.requireMap("law: {type: pid | on_off | feed_forward | external, ...}");
  const std::string type =
      law.child("type", "law type").asChoice({"pid", "on_off", "feed_forward", "external"});
  ControllerLaw l;
  if (type == "pid") {
    law.checkKeys({"type", "kp", "ki", "kd", "output_min", "output_max", "rate_limit",
                   "anti_windup", "feed_forward", "feed_forward_gain"});
    l.type = ControllerLaw::Type::kPid;
    readPidKeys(law, &l, limit);
  } else if (type == "on_off") {
    law.checkKeys(
        {"type", "deadband", "hysteresis", "output", "feed_forward", "feed_forward_gain"});
    l.type = ControllerLaw::Type::kOnOff;
    l.deadband = rangedNumber(law, "deadband", positive("signal unit"));
    l.hysteresis = rangedNumberOr(law, "hysteresis",
                                  {0.0, l.deadband, false, false,
                                   "signal unit, at most the deadband " + formatNumber(l.deadband)},
                                  l.deadband / 2.0);
    l.output =
        rangedNumberOr(law, "output",
                       {0.0, limit, true, false,
                        "actuator unit, at most the actuator's limit " + formatNumber(limit)},
                       limit);
  } else if (type == "feed_forward") {
    law.checkKeys({"type", "feed_forward_gain"});
    l.type = ControllerLaw::Type::kFeedForward;
    l.feed_forward = true;
  } else {
    law.checkKeys({"type", "initial"});
    l.type = ControllerLaw::Type::kExternal;
    l.initial_command = gainOr(law, "initial", 0.0);
  }
  if (type == "pid" || type == "on_off") l.feed_forward = boolOr(law, "feed_forward", false);
  l.feed_forward_gain = gainOr(law, "feed_forward_gain", 1.0);
  return l;
}

// a pump pair's `from` or `to`: two tank names, one per pump
void readTankPair(const InputNode& node, const std::string& key,
                  const std::vector<std::string>& names, std::string* first, std::string* second) {
  const InputNode list = node.child(key, "[tank, tank], one per pump");
  list.requireSequence("[tank, tank], one tank per pump");
  list.check(list.size() == 2, "must name two tanks, one per pump");
  *first = list.element(0).asChoice(names);
  *second = list.element(1).asChoice(names);
}

// the actuator; spec's from, to (from2, to2) get the pump's (pair's) tank names
ActuatorDefinition readActuator(const InputNode& node, const std::vector<TankSpec>& tanks,
                                const std::string& controller, ControllerSpec* spec) {
  std::string* from = &spec->from;
  std::string* to = &spec->to;
  node.requireMap("actuator: {type: pump | pump_pair | moment | force, ...}");
  const std::string type =
      node.child("type", "actuator type").asChoice({"pump", "pump_pair", "moment", "force"});
  ActuatorDefinition a;
  a.name = controller;
  if (type == "pump_pair") {
    node.checkKeys({"type", "name", "from", "to", "max_flow"});
    a.type = ActuatorDefinition::Type::kPumpPair;
    std::vector<std::string> names;
    for (const TankSpec& t : tanks) names.push_back(t.name);
    if (names.empty())
      node.child("from", "").fail("a pump pair needs tanks: the scenario has none");
    readTankPair(node, "from", names, from, &spec->from2);
    readTankPair(node, "to", names, to, &spec->to2);
    const InputNode to_node = node.child("to", "");
    to_node.element(0).check(*to != *from, "a pump between a tank and itself ('from'[0])");
    to_node.element(1).check(spec->to2 != spec->from2,
                             "a pump between a tank and itself ('from'[1])");
    to_node.check(*from != spec->from2 || *to != spec->to2, "the pair's two pumps are one pump");
    a.max = rangedNumber(node, "max_flow", positive("m^3/s, the pair's total"));
  } else if (type == "pump") {
    node.checkKeys({"type", "name", "from", "to", "max_flow"});
    a.type = ActuatorDefinition::Type::kPump;
    std::vector<std::string> names;
    for (const TankSpec& t : tanks) names.push_back(t.name);
    if (names.empty()) node.child("from", "").fail("a pump needs tanks: the scenario has none");
    *from = node.child("from", "tank the pump takes water from").asChoice(names);
    const InputNode to_node = node.child("to", "tank the pump puts water into");
    *to = to_node.asChoice(names);
    to_node.check(*to != *from, "a pump between a tank and itself; 'from' and 'to' must differ");
    a.max = rangedNumber(node, "max_flow", positive("m^3/s"));
  } else if (type == "moment") {
    node.checkKeys({"type", "name", "axis", "max_moment"});
    a.type = ActuatorDefinition::Type::kMoment;
    const std::string axis =
        node.child("axis", "roll, pitch or yaw").asChoice({"roll", "pitch", "yaw"});
    a.axis = axis == "roll" ? kRoll : axis == "pitch" ? kPitch : kYaw;
    a.max = rangedNumber(node, "max_moment", positive("N m"));
  } else {
    node.checkKeys({"type", "name", "direction", "point", "max_force"});
    a.type = ActuatorDefinition::Type::kForce;
    const InputNode d = node.child("direction", "[x, y, z] unit vector in B");
    const Vector3 direction = d.asVector3("[x, y, z] in B");
    d.check(direction.norm() > 0.0, "must not be zero");
    a.direction = direction.normalized();
    if (const auto p = node.optionalChild("point")) a.point = p->asVector3("[x, y, z] m in B");
    a.max = rangedNumber(node, "max_force", positive("N"));
  }
  if (const auto name = node.optionalChild("name")) {
    a.name = name->asString();
    checkName(*name, a.name, "an actuator name");
  }
  return a;
}

// the setpoint within the signal's physical range at t = 0, at its breakpoints and at 1,000
// times over the run
void checkSetpoint(const InputNode& node, const TimeFunction& setpoint, const std::string& signal,
                   double duration) {
  double lo, hi;
  controlSignalRange(signal, &lo, &hi);
  if (!std::isfinite(lo) && !std::isfinite(hi)) return;
  std::vector<double> times = setpoint.breakpoints();
  for (int i = 0; i <= 1000; ++i) times.push_back(duration * i / 1000.0);
  for (const double t : times) {
    const double value = setpoint.value(t);
    if (!(value >= lo && value <= hi))
      node.fail("is " + formatNumber(value) + " at t = " + formatNumber(t) + " s, outside the " +
                "physical range of " + signal + ": " + formatNumber(lo) + " .. " +
                formatNumber(hi));
  }
}

ControllerSpec readController(const InputNode& node, const std::vector<TankSpec>& tanks,
                              const SimulationSpec& simulation, const SignalSources& sources) {
  node.requireMap("controller");
  node.checkKeys({"name", "signal", "setpoint", "law", "actuator", "sample_period", "signal_lag",
                  "signal_noise", "seed", "band"});
  ControllerSpec spec;
  ControllerDefinition& c = spec.definition;
  const InputNode name = node.child("name", "controller name");
  c.name = name.asString();
  checkName(name, c.name, "a controller name");
  const InputNode signal = node.child("signal", "a column of timeseries.csv, e.g. roll_deg");
  std::string loop;
  if (signal.isScalar() && isControllerColumn(sources, signal.asString(), &loop)) signal.fail(loop);
  c.signal = signal.asChoice(controlSignalNames(sources));
  if (const auto sp = node.optionalChild("setpoint")) {
    c.setpoint = readTimeFunction(*sp);
    spec.setpoint_input = dumpJsonLine(timeFunctionInputToJson(sp->getYaml()));
    checkSetpoint(*sp, *c.setpoint, c.signal, simulation.duration);
  } else {
    c.setpoint = makeConstant(0.0);
    spec.setpoint_input = "0";
  }
  c.actuator =
      readActuator(node.child("actuator", "actuator: {type: pump, ...}"), tanks, c.name, &spec);
  c.law = readLaw(node.child("law", "law: {type: pid, kp, ki, kd}"), c.actuator.max);
  const InputNode law = node.child("law", "");
  if (c.law.feed_forward && c.signal != "roll_deg" && c.signal != "pitch_deg")
    law.fail(
        "feed-forward from the cargo plan counters heel or trim: the signal must be "
        "roll_deg or pitch_deg, not " +
        c.signal);
  if (c.law.feed_forward && c.actuator.type == ActuatorDefinition::Type::kForce)
    law.fail("feed-forward needs a pump or a moment actuator, not a force actuator");
  c.sample_period =
      rangedNumberOr(node, "sample_period",
                     {1e-3, simulation.duration, false, false,
                      "s, from 1 ms to the run's duration " + formatNumber(simulation.duration) +
                          " s (continuous laws, 0, are not supported)"},
                     std::min(0.1, simulation.duration));
  spec.band = rangedNumberOr(node, "band", positive("signal unit"),
                             c.law.type == ControllerLaw::Type::kOnOff ? c.law.deadband : 0.5);
  c.signal_lag = rangedNumberOr(node, "signal_lag", nonNegative("s"), 0.0);
  c.signal_noise = rangedNumberOr(node, "signal_noise", nonNegative("signal unit"), 0.0);
  if (const auto seed = node.optionalChild("seed"))
    c.seed = static_cast<unsigned>(wholeNumber(*seed, 0, 4294967295LL));
  return spec;
}

}  // namespace

std::vector<std::string> listControllerNames(const std::optional<InputNode>& node) {
  std::vector<std::string> names;
  if (!node || !node->isSequence()) return names;
  for (size_t i = 0; i < node->size(); ++i) {
    const InputNode item = node->element(i);
    if (!item.isMap()) continue;
    const std::optional<InputNode> name = item.optionalChild("name");
    if (name && name->isScalar()) names.push_back(name->asString());
  }
  return names;
}

std::vector<ControllerSpec> readControllers(const std::optional<InputNode>& node,
                                            const std::vector<TankSpec>& tanks,
                                            const SimulationSpec& simulation,
                                            const SignalSources& sources) {
  std::vector<ControllerSpec> controllers;
  if (!node) return controllers;
  node->requireSequence("list of controllers");
  std::set<std::string> names, actuators, pumps;
  for (size_t i = 0; i < node->size(); ++i) {
    const InputNode item = node->element(i);
    controllers.push_back(readController(item, tanks, simulation, sources));
    const ControllerSpec& spec = controllers.back();
    checkUniqueName(item, spec.definition.name, "controller", &names);
    const InputNode actuator = item.child("actuator", "");
    if (!actuators.insert(spec.definition.actuator.name).second)
      actuator.fail("two controllers drive the actuator '" + spec.definition.actuator.name +
                    "'; one actuator takes one controller");
    const auto checkPump = [&](const std::string& from, const std::string& to) {
      const std::string pair = from < to ? from + "|" + to : to + "|" + from;
      if (!pumps.insert(pair).second)
        actuator.fail("two controllers drive the pump between '" + from + "' and '" + to +
                      "'; one actuator takes one controller");
    };
    const ActuatorDefinition::Type type = spec.definition.actuator.type;
    if (type == ActuatorDefinition::Type::kPump || type == ActuatorDefinition::Type::kPumpPair)
      checkPump(spec.from, spec.to);
    if (type == ActuatorDefinition::Type::kPumpPair) checkPump(spec.from2, spec.to2);
  }
  return controllers;
}

}  // namespace shipmotion::scenario_input
