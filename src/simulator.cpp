#include "src/simulator.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "forces/hydrostatic_force.h"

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

const HydrostaticLoad& findHydrostatics(const ShipSystem& ship) {
  for (const auto& load : ship.getVesselForce().getLoads()) {
    if (const auto* hydrostatics = dynamic_cast<const HydrostaticLoad*>(load.get())) {
      return *hydrostatics;
    }
  }
  throw std::logic_error("ship system without hydrostatics");
}

OutputRow makeRow(const ShipSystem& ship, const HydrostaticLoad& hydrostatics,
                  const SimTK::State& state) {
  const HullMotion motion = ship.getMotion(state);
  OutputRow row;
  row.time = state.getTime();
  const Vector3 rpy = rollPitchYawFromRotation(ship.getHull().getBodyRotation(state));
  row.eta << motion.p_WBo, rpy;
  row.nu = motion.nu;
  row.submerged_volume = hydrostatics.calcSubmerged(motion).volume;
  row.energy = ship.calcTotalEnergy(state);
  return row;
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
  if (!(options.capsize_heel > 0.0 && options.capsize_heel <= kPi)) {
    fail("capsize_heel", options.capsize_heel, "(0, pi] rad");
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
  const auto wall_start = std::chrono::steady_clock::now();
  const HydrostaticLoad& hydrostatics = findHydrostatics(ship);
  const double hull_volume = enclosedVolume(hydrostatics.getMesh());

  SimTK::State state = ship.makeState(options.initial_pose, options.initial_nu);
  std::unique_ptr<SimTK::Integrator> integrator =
      makeIntegrator(options.integrator, ship.getSystem());
  integrator->setAccuracy(options.accuracy);
  integrator->setFinalTime(options.duration);
  integrator->initialize(state);

  SimulationResult result;
  const auto stop = [&](StopReason reason, const std::string& message) {
    result.stop_reason = reason;
    result.stop_message = message;
  };
  // a row is kept, then checked: the row that shows the failure is part of the record
  const auto recordAndCheck = [&](const SimTK::State& current) {
    const OutputRow row = makeRow(ship, hydrostatics, current);
    result.rows.push_back(row);
    std::ostringstream out;
    if (!row.eta.allFinite() || !row.nu.allFinite()) {
      out << "the state became non-finite (NaN or infinite) at t = " << row.time << " s";
      stop(StopReason::kNotFinite, out.str());
    } else if (row.submerged_volume >= hull_volume * (1.0 - 1e-9)) {
      out << "the vessel sank at t = " << row.time << " s: the whole hull ("
          << hull_volume << " m^3) is under water";
      stop(StopReason::kSinking, out.str());
    } else if (std::abs(row.eta[kRoll]) > options.capsize_heel) {
      out << "the vessel capsized at t = " << row.time << " s: heel "
          << radToDeg(row.eta[kRoll]) << " deg exceeds the capsize limit "
          << radToDeg(options.capsize_heel) << " deg";
      stop(StopReason::kCapsize, out.str());
    }
    return result.stop_reason == StopReason::kCompleted;
  };

  bool running = recordAndCheck(integrator->getState());
  for (long k = 1; running; ++k) {
    const double t_report = std::min(k * options.output_interval, options.duration);
    try {
      integrator->stepTo(t_report);
    } catch (const std::exception& error) {
      stop(StopReason::kIntegratorFailure,
           std::string("the integrator failed: ") + error.what());
      break;
    }
    running = recordAndCheck(integrator->getState());
    if (t_report >= options.duration) break;
  }
  result.steps = integrator->getNumStepsTaken();
  result.force_evaluations = integrator->getNumRealizations();
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace shipmotion
