#include "src/simulation/simulator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "src/simulation/run_loop.h"

namespace shipmotion {

std::vector<std::string> integratorNames() {
  return {"auto", "cpodes", "rk_merson", "rk_feldberg", "rk3", "verlet"};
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

SimulationResult simulate(ShipSystem& ship, const SimulationOptions& options) {
  validateSimulationOptions(options);
  // the guard's flag and record belong to this run only
  struct GuardScope {
    ShipSystem& ship;
    ~GuardScope() { ship.setInterruptFlag(nullptr); }
  } scope{ship};
  ship.clearForceFailure();
  try {
    return RunLoop(ship, options).run();
  } catch (const InternalError&) {
    throw;
  } catch (const std::exception& error) {
    throw InternalError(internalErrorMessage(ship, error.what()));
  }
}

}  // namespace shipmotion
