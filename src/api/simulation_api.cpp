// The public API's stepped run (api::Simulation, include/shipmotion/shipmotion.h): the
// simulator runs on a worker thread and waits at each pause (SimulationOptions::pause)
// until advance() names the next pause time, so that the loop's own state (its rows,
// extremes, events, the Simbody State) carries on from pause to pause as in one run.
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include "include/shipmotion/shipmotion.h"
#include "src/api/built_run.h"
#include "src/output/results_writer.h"

namespace shipmotion::api {

struct Simulation::Impl {
  shipmotion::Scenario scenario;
  std::unique_ptr<BuiltRun> built;
  std::thread worker;
  // everything below is shared with the worker, under mutex
  mutable std::mutex mutex;
  std::condition_variable changed;
  long pauses = 0;            // pauses reached so far
  bool resume = false;        // the worker may leave its pause
  bool quit = false;          // the worker is to stop at its pause
  double resume_until = 0.0;  // s, the next pause time
  bool finished = false;
  OutputRow paused_row;  // the exact state at the current pause
  std::vector<std::vector<double>> rows;
  SimulationResult result;
  std::exception_ptr error;

  // the worker's side of a pause: publish the state, wait for advance() or the end
  double pauseAt(const OutputRow& row) {
    std::unique_lock<std::mutex> lock(mutex);
    paused_row = row;
    ++pauses;
    resume = false;
    changed.notify_all();
    changed.wait(lock, [this] { return resume || quit; });
    return quit ? std::numeric_limits<double>::quiet_NaN() : resume_until;
  }

  void run() {
    SimulationOptions& options = built->model.options;
    options.pause = [this](const OutputRow& row) { return pauseAt(row); };
    options.observer = [this](const OutputRow& row) {
      std::vector<double> values = timeSeriesValues(built->model, row);
      const std::lock_guard<std::mutex> lock(mutex);
      rows.push_back(std::move(values));
      return true;
    };
    SimulationResult finished_result;
    std::exception_ptr failure;
    try {
      finished_result = shipmotion::simulate(*built->ship, options);
    } catch (...) {
      failure = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(mutex);
    result = std::move(finished_result);
    error = failure;
    // the row that shows a physical stop is recorded without being shown to the observer
    for (size_t i = rows.size(); i < result.rows.size(); ++i)
      rows.push_back(timeSeriesValues(built->model, result.rows[i]));
    if (!result.rows.empty()) paused_row = result.rows.back();  // the state at the end
    finished = true;
    changed.notify_all();
  }

  // waits until the worker pauses for the (pauses_before + 1)-th time or finishes
  void waitForPause(std::unique_lock<std::mutex>& lock, long pauses_before) {
    changed.wait(lock, [&] { return finished || pauses > pauses_before; });
    if (error) std::rethrow_exception(error);
  }
};

Simulation::Simulation(const Scenario& scenario) : impl_(std::make_unique<Impl>()) {
  impl_->scenario = scenario.getImpl().scenario;
  impl_->built = api::buildRun(impl_->scenario);
  impl_->worker = std::thread([impl = impl_.get()] { impl->run(); });
  try {
    std::unique_lock<std::mutex> lock(impl_->mutex);
    impl_->waitForPause(lock, 0);
  } catch (...) {
    impl_->worker.join();  // it failed before its first pause and has ended
    throw;
  }
}

Simulation::~Simulation() {
  {
    const std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->quit = true;
    impl_->changed.notify_all();
  }
  impl_->worker.join();
}

State Simulation::getState() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  const OutputRow& row = impl_->paused_row;
  State state;
  state.time = row.time;
  state.eta.assign(row.eta.data(), row.eta.data() + 6);
  state.nu.assign(row.nu.data(), row.nu.data() + 6);
  state.mass = row.mass.mass;
  state.p_BG.assign(row.mass.p_BG.data(), row.mass.p_BG.data() + 3);
  state.GM_T = row.GM_T;
  state.GM_L = row.GM_L;
  state.displacement = row.submerged_volume;
  state.names = impl_->built->columns;
  state.values = timeSeriesValues(impl_->built->model, row);
  return state;
}

double Simulation::getTime() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->paused_row.time;
}

bool Simulation::isFinished() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->finished;
}

namespace {

// the names set_input accepts: each external-law controller and its actuator
std::string listInputs(const ControlSystem* control) {
  std::string names;
  if (control) {
    for (const ControllerDefinition& c : control->getControllers()) {
      if (c.law.type != ControllerLaw::Type::kExternal) continue;
      names += (names.empty() ? "" : ", ") + c.name;
      if (c.actuator.name != c.name) names += ", " + c.actuator.name;
    }
  }
  return names.empty() ? "none (an input is a controller with law {type: external}, or its "
                         "actuator)"
                       : names;
}

}  // namespace

void Simulation::setInput(const std::string& name, double value) {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  ControlSystem* control = impl_->built->model.vessel.control.get();
  try {
    if (!control) throw std::invalid_argument("no controllers");
    control->setExternalCommand(name, value);
  } catch (const std::invalid_argument& error) {
    std::ostringstream out;
    out << impl_->scenario.file << ": set_input(" << name << ", " << value << "): " << error.what()
        << "; the inputs: " << listInputs(control);
    throw InputError(out.str());
  }
}

void Simulation::advance(double dt) {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  if (!(dt > 1e-9) || !std::isfinite(dt)) {
    std::ostringstream out;
    out << "advance: dt = " << dt << " s is invalid; allowed: finite and > 1e-9 s";
    throw InputError(out.str());
  }
  if (impl_->finished) throw std::logic_error("advance: the run has ended");
  // a time within 1e-9 s of a whole multiple of dt is that multiple, so that steps of a
  // controller's sample period land on the very instants n T at which the scenario's own
  // controllers sample (repeated sums of dt would drift by rounding)
  double until = impl_->paused_row.time + dt;
  const double multiple = std::round(until / dt) * dt;
  if (std::abs(until - multiple) <= 1e-9) until = multiple;
  impl_->resume_until = until;
  impl_->resume = true;
  impl_->changed.notify_all();
  impl_->waitForPause(lock, impl_->pauses);
}

const std::vector<std::string>& Simulation::getColumns() const { return impl_->built->columns; }

std::vector<std::vector<double>> Simulation::getRows() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->rows;
}

RunResult Simulation::getResult() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->finished) throw std::logic_error("getResult: the run has not ended yet");
  return makeRunResult(impl_->scenario, *impl_->built, impl_->result, impl_->rows);
}

}  // namespace shipmotion::api
