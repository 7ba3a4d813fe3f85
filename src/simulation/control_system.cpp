#include "src/simulation/control_system.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "forces/external_load.h"
#include "src/simulation/control_signal.h"
#include "src/simulation/simulator.h"
#include "src/simulation/timeseries_columns.h"

namespace shipmotion {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTimeTolerance = 1e-9;  // s, as the simulator's: events this close coincide

// whether t is a whole multiple of period (within the time tolerance)
bool isMultiple(double t, double period) {
  return std::abs(t - std::round(t / period) * period) <= kTimeTolerance;
}

// the first whole multiple of period after t
double nextMultiple(double t, double period) {
  return (std::floor((t + kTimeTolerance) / period) + 1.0) * period;
}

}  // namespace

// a command held between samples, as the value of a load
struct ControlSystem::Hold : TimeFunction {
  double held = 0.0;
  double value(double /*t*/) const override { return held; }
  double integral(double t) const override { return held * t; }
  double secondIntegral(double t) const override { return held * t * t / 2.0; }
};

struct ControlSystem::Signals {
  SignalSources names;
  ColumnReaders readers;
  std::vector<TimeSeriesColumn> columns;  // controller k's signal column
};

ControlSystem::ControlSystem(std::vector<ControllerDefinition> controllers,
                             std::shared_ptr<CargoPlan> plan, double gravity, double fold_interval)
    : controllers_(std::move(controllers)),
      plan_(std::move(plan)),
      schedule_(std::make_shared<PumpSchedule>()),
      signals_(std::make_unique<Signals>()),
      gravity_(gravity),
      fold_interval_(fold_interval),
      pending_stop_(kInf) {
  if (!plan_) throw std::invalid_argument("controllers: no cargo plan");
  const int tanks = static_cast<int>(plan_->getTanks().size());
  for (const ControllerDefinition& c : controllers_) {
    const std::string what = "controller '" + c.name + "': ";
    if (!(c.sample_period > 0.0) || !std::isfinite(c.sample_period))
      throw std::invalid_argument(what + "sample period must be finite and > 0 s");
    if (!(c.actuator.max > 0.0))
      throw std::invalid_argument(what + "the actuator's limit must be > 0");
    if (!c.setpoint) throw std::invalid_argument(what + "no setpoint");
    int pump = -1, second = -1;
    const bool pair = c.actuator.type == ActuatorDefinition::Type::kPumpPair;
    if (c.actuator.type == ActuatorDefinition::Type::kPump || pair) {
      const auto isTank = [&](int i) { return i >= 0 && i < tanks; };
      if (!isTank(c.actuator.from) || !isTank(c.actuator.to) ||
          (pair && (!isTank(c.actuator.from2) || !isTank(c.actuator.to2))))
        throw std::invalid_argument(what + "the pump's tanks are not tanks of the plan");
      pump = schedule_->addPump(c.actuator.from, c.actuator.to);
      if (pair) second = schedule_->addPump(c.actuator.from2, c.actuator.to2);
    }
    pump_of_.push_back(pump);
    pair_of_.push_back(second);
    holds_.push_back(std::make_shared<Hold>());
  }
  if (!schedule_->getPumps().empty()) plan_->setPumpSchedule(schedule_);
  current_.resize(controllers_.size());
  external_.resize(controllers_.size());
  SignalSources& names = signals_->names;
  for (const CargoItem& item : plan_->getItems()) names.items.push_back(item.name);
  for (const BallastTank& tank : plan_->getTanks()) names.tanks.push_back(tank.name);
  signals_->readers.plan = plan_;
  resolveSignals();
  reset();
}

ControlSystem::~ControlSystem() = default;

void ControlSystem::setSignalSources(SignalSources names, ColumnReaders readers) {
  signals_->names = std::move(names);
  signals_->readers = std::move(readers);
  resolveSignals();
}

void ControlSystem::setLifts(std::shared_ptr<const LiftPlan> lifts) {
  SignalSources& names = signals_->names;
  names.lifts.clear();
  names.cranes.clear();
  if (lifts) {
    for (const SuspendedLoad& lift : lifts->lifts) names.lifts.push_back(lift.name);
    for (const ShipCrane& crane : lifts->cranes) names.cranes.push_back(crane.name);
  }
  signals_->readers.lifts = std::move(lifts);
  resolveSignals();
}

void ControlSystem::resolveSignals() {
  SignalSources& names = signals_->names;
  names.controllers.clear();
  for (const ControllerDefinition& c : controllers_) names.controllers.push_back(c.name);
  const std::vector<TimeSeriesColumn> columns = makeTimeSeriesColumns(names, &signals_->readers);
  std::vector<TimeSeriesColumn>& signals = signals_->columns;
  signals.clear();
  signal_problem_.clear();
  try {
    for (const ControllerDefinition& c : controllers_)
      signals.push_back(findControlSignal(columns, c.signal));
  } catch (const std::invalid_argument& error) {
    signal_problem_ = error.what();
    signals.clear();
  }
}

unsigned ControlSystem::getSignalParts() const {
  if (!signal_problem_.empty()) return kRowAll;
  unsigned parts = kRowMotion;
  for (const TimeSeriesColumn& column : signals_->columns) parts |= column.parts;
  return parts;
}

std::vector<std::shared_ptr<const HullLoad>> ControlSystem::makeActuatorLoads() const {
  std::vector<std::shared_ptr<const HullLoad>> loads;
  for (size_t k = 0; k < controllers_.size(); ++k) {
    const ActuatorDefinition& a = controllers_[k].actuator;
    const TimeFunctionPtr held = holds_[k];
    if (a.type == ActuatorDefinition::Type::kMoment) {
      loads.push_back(std::make_shared<AxisMomentLoad>(a.axis, held, a.name));
    } else if (a.type == ActuatorDefinition::Type::kForce) {
      const TimeVector3 force = {makeScaled(a.direction.x(), held),
                                 makeScaled(a.direction.y(), held),
                                 makeScaled(a.direction.z(), held)};
      loads.push_back(std::make_shared<PointLoad>(a.name, LoadFrame::kBody, a.point, force));
    }
  }
  return loads;
}

int ControlSystem::getStateSize() const {
  return static_cast<int>(controllers_.size()) * ControllerState::kSize;
}

std::vector<double> ControlSystem::reset() {
  schedule_->reset();
  events_.clear();
  pending_stop_ = kInf;
  std::vector<double> states(getStateSize(), 0.0);
  for (size_t k = 0; k < controllers_.size(); ++k) {
    const ControllerLaw& law = controllers_[k].law;
    current_[k] = ControllerState();
    external_[k] = law.initial_command;
    holds_[k]->held = 0.0;
    current_[k].toVector(&states[k * ControllerState::kSize]);
  }
  return states;
}

double ControlSystem::getNextEventTime(double t) const {
  double next = pending_stop_ > t + kTimeTolerance ? pending_stop_ : kInf;
  for (const ControllerDefinition& c : controllers_)
    next = std::min(next, nextMultiple(t, c.sample_period));
  if (hasPumps()) next = std::min(next, nextMultiple(t, fold_interval_));
  return next;
}

bool ControlSystem::isFoldTime(double t) const {
  return hasPumps() && t > kTimeTolerance && isMultiple(t, fold_interval_);
}

double ControlSystem::calcCargoMoment(Dof axis, double t) const {
  double moment = 0.0;
  for (const CargoItem& item : plan_->getItems()) {
    const bool ship = item.crane == CargoItem::Crane::kShip;
    const double share =
        ship ? (CargoPlan::isAttached(item, t) ? 1.0 : 0.0) : CargoPlan::supportedFraction(item, t);
    const double weight = share * item.properties.mass * gravity_;
    const Vector3& p = item.properties.p_BG;
    // r x F of the weight (0, 0, -w) at p: (-w y, w x, 0)
    if (axis == kRoll) moment -= weight * p.y();
    if (axis == kPitch) moment += weight * p.x();
  }
  return moment;
}

double ControlSystem::calcFeedForward(int k, double t) const {
  const ControllerDefinition& c = controllers_[k];
  const Dof axis = c.signal == "pitch_deg" ? kPitch : kRoll;
  if (c.signal != "roll_deg" && c.signal != "pitch_deg") return 0.0;
  const double T = c.sample_period;
  const double M0 = calcCargoMoment(axis, t), M1 = calcCargoMoment(axis, t + T);
  const ActuatorDefinition& a = c.actuator;
  if (a.type == ActuatorDefinition::Type::kMoment) {
    // the mean of -M_c over the coming hold (exact for the plan's linear hand-overs)
    return a.axis == axis ? -(M0 + M1) / 2.0 : 0.0;
  }
  const bool pair = a.type == ActuatorDefinition::Type::kPumpPair;
  if (a.type != ActuatorDefinition::Type::kPump && !pair) return 0.0;
  // moving dV from -> to changes the water's moment by -rho g (y_to - y_from) dV about x_B
  // and by +rho g (x_to - x_from) dV about y_B; the flow that cancels the plan's change
  // of moment over the coming hold (a pair: each pump carries half of the command)
  const auto leverOf = [&](int from_tank, int to_tank) {
    const Vector3& from = plan_->getTanks()[from_tank].centre;
    const Vector3& to = plan_->getTanks()[to_tank].centre;
    return axis == kRoll ? -(to.y() - from.y()) : (to.x() - from.x());
  };
  const double rho_g = plan_->getTanks()[a.from].water_density * gravity_;
  const double lever =
      pair ? 0.5 * (leverOf(a.from, a.to) + leverOf(a.from2, a.to2)) : leverOf(a.from, a.to);
  if (lever == 0.0) return 0.0;
  return -(M1 - M0) / (rho_g * lever * T);
}

void ControlSystem::limitsOfPump(int pump, double t, double* lower, double* upper) const {
  const PumpSchedule::Pump& p = schedule_->getPumps()[pump];
  const auto state = [&](int tank, bool* empty, bool* full) {
    const double capacity = plan_->getTanks()[tank].capacity();
    const double volume = plan_->getTankVolume(tank, t);
    *empty = volume <= 1e-9 * capacity;
    *full = volume >= capacity * (1.0 - 1e-9);
  };
  bool from_empty, from_full, to_empty, to_full;
  state(p.from, &from_empty, &from_full);
  state(p.to, &to_empty, &to_full);
  *upper = from_empty || to_full ? 0.0 : kInf;
  *lower = to_empty || from_full ? 0.0 : -kInf;
}

// what controller k's actuator can do at t: a pump pair stops when either pump must
void ControlSystem::limitsOfActuator(int k, double t, double* lower, double* upper) const {
  *lower = -kInf;
  *upper = kInf;
  for (const int pump : {pump_of_[k], pair_of_[k]}) {
    if (pump < 0) continue;
    double lo, hi;
    limitsOfPump(pump, t, &lo, &hi);
    *lower = std::max(*lower, lo);
    *upper = std::min(*upper, hi);
  }
}

void ControlSystem::applyCommand(int k, double t) {
  if (pump_of_[k] >= 0) {
    const int second = pair_of_[k];
    const double share = second >= 0 ? 0.5 : 1.0;  // a pair: half the command each
    schedule_->setFlow(pump_of_[k], t, share * current_[k].command);
    if (second >= 0) schedule_->setFlow(second, t, share * current_[k].command);
  } else {
    holds_[k]->held = current_[k].command;
  }
}

void ControlSystem::stopPumpsAtLimits(double t) {
  for (int k = 0; k < static_cast<int>(controllers_.size()); ++k) {
    for (const int pump : {pump_of_[k], pair_of_[k]}) {
      if (pump >= 0) stopPumpAtLimits(k, pump, t);
    }
  }
}

// stops controller k's actuator (both pumps of a pair) when its pump `pump` runs against an
// empty or a full tank, with a warning
void ControlSystem::stopPumpAtLimits(int k, int pump, double t) {
  const double flow = schedule_->getFlow(pump, t);
  double lower, upper;
  limitsOfPump(pump, t, &lower, &upper);
  if (flow == 0.0 || (flow <= upper && flow >= lower)) return;
  const PumpSchedule::Pump& p = schedule_->getPumps()[pump];
  const std::string& from = plan_->getTanks()[flow > 0.0 ? p.from : p.to].name;
  const std::string& to = plan_->getTanks()[flow > 0.0 ? p.to : p.from].name;
  const bool dry = flow > 0.0 ? upper == 0.0 && plan_->getTankVolume(p.from, t) <=
                                                    1e-9 * plan_->getTanks()[p.from].capacity()
                              : lower == 0.0 && plan_->getTankVolume(p.to, t) <=
                                                    1e-9 * plan_->getTanks()[p.to].capacity();
  std::ostringstream out;
  out << "controller '" << controllers_[k].name << "': the pump from '" << from << "' to '" << to
      << "' stopped at t = " << t
      << " s: " << (dry ? "tank '" + from + "' is empty" : "tank '" + to + "' is full");
  events_.push_back({t, out.str()});
  current_[k].command = 0.0;
  current_[k].saturated = 1.0;
  applyCommand(k, t);
}

void ControlSystem::predictPumpStop(double t) {
  pending_stop_ = kInf;
  const auto& tanks = plan_->getTanks();
  std::vector<double> rate(tanks.size(), 0.0);
  std::vector<bool> pumped(tanks.size(), false);
  for (const BallastTransfer& tr : plan_->getTransfers()) {
    if (!(tr.start <= t && t < tr.end())) continue;
    if (tr.from >= 0) rate[tr.from] -= tr.flow_rate;
    if (tr.to >= 0) rate[tr.to] += tr.flow_rate;
  }
  const auto& pumps = schedule_->getPumps();
  for (int p = 0; p < static_cast<int>(pumps.size()); ++p) {
    const double flow = schedule_->getFlow(p, t);
    if (flow == 0.0) continue;
    rate[pumps[p].from] -= flow;
    rate[pumps[p].to] += flow;
    pumped[pumps[p].from] = pumped[pumps[p].to] = true;
  }
  for (size_t i = 0; i < tanks.size(); ++i) {
    if (!pumped[i] || rate[i] == 0.0) continue;
    const double volume = plan_->getTankVolume(static_cast<int>(i), t);
    const double room = rate[i] < 0.0 ? volume : tanks[i].capacity() - volume;
    if (room <= 1e-9 * tanks[i].capacity()) continue;
    pending_stop_ = std::min(pending_stop_, t + room / std::abs(rate[i]));
  }
}

void ControlSystem::handleEvent(double t, const OutputRow& row, std::vector<double>* states) {
  const int n = static_cast<int>(controllers_.size());
  if (static_cast<int>(states->size()) != getStateSize())
    throw std::logic_error("control system: the State's controller vector has a wrong size");
  if (!signal_problem_.empty()) throw std::invalid_argument(signal_problem_);
  for (int k = 0; k < n; ++k)
    current_[k] = ControllerState::fromVector(&(*states)[k * ControllerState::kSize]);
  stopPumpsAtLimits(t);
  for (int k = 0; k < n; ++k) {
    const ControllerDefinition& c = controllers_[k];
    if (!isMultiple(t, c.sample_period)) continue;
    ControllerState& s = current_[k];
    double raw = signals_->columns[k].value(row);
    if (c.signal_noise > 0.0)
      raw += c.signal_noise * noiseSample(c.seed, static_cast<long long>(s.samples));
    double filtered = raw;
    if (c.signal_lag > 0.0 && s.samples > 0.0) {
      // the first-order lag tau y' + y = x with x held over the sample period (exact for
      // a held x): y += (1 - exp(-T / tau)) (x - y)
      filtered =
          s.filtered + (1.0 - std::exp(-c.sample_period / c.signal_lag)) * (raw - s.filtered);
    }
    LawInput input;
    input.measured = filtered;
    input.setpoint = c.setpoint->value(t);
    input.dt = c.sample_period;
    const bool ff = c.law.feed_forward || c.law.type == ControllerLaw::Type::kFeedForward;
    input.feed_forward = ff ? c.law.feed_forward_gain * calcFeedForward(k, t) : 0.0;
    input.limit = c.actuator.max;
    input.lower = -kInf;
    input.upper = kInf;
    limitsOfActuator(k, t, &input.lower, &input.upper);
    input.external = external_[k];
    s = stepLaw(c.law, s, input);
    s.filtered = filtered;
    applyCommand(k, t);
  }
  predictPumpStop(t);
  for (int k = 0; k < n; ++k) current_[k].toVector(&(*states)[k * ControllerState::kSize]);
}

std::vector<double> ControlSystem::getRowValues() const {
  std::vector<double> values;
  for (const ControllerState& s : current_)
    values.insert(values.end(), {s.measured, s.setpoint, s.command, s.saturated});
  return values;
}

void ControlSystem::setExternalCommand(const std::string& name, double value) {
  for (size_t k = 0; k < controllers_.size(); ++k) {
    const ControllerDefinition& c = controllers_[k];
    if (c.name != name && c.actuator.name != name) continue;
    if (c.law.type != ControllerLaw::Type::kExternal)
      throw std::invalid_argument("controller '" + c.name + "' has no external law");
    if (!std::isfinite(value))
      throw std::invalid_argument("controller '" + c.name + "': a non-finite command");
    external_[k] = value;
    return;
  }
  throw std::invalid_argument("no controller or actuator named '" + name + "'");
}

}  // namespace shipmotion
