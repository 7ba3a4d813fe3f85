#include "src/simulation/simulator.h"

#include <algorithm>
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

// the loading-condition part of a row, from the submerged geometry and the plan
struct RowContext {
  const ShipSystem& ship;
  const HydrostaticLoad& hydrostatics;
  double x_fwd, x_aft;  // m, ends of the hull in B
  bool record_energy;
};

// a row from the hull's motion; `state` (may be null) is the exact state at that time,
// needed only for the energy
OutputRow makeRow(const RowContext& context, const HullMotion& motion, const SimTK::State* state) {
  const ShipSystem& ship = context.ship;
  OutputRow row;
  row.time = motion.time;
  const Vector3 rpy = rollPitchYawFromRotation(toSimTKRotation(motion.R_WB));
  row.eta << motion.p_WBo, rpy;
  row.nu = motion.nu;
  const SubmergedProperties submerged = context.hydrostatics.calcSubmerged(motion);
  row.submerged_volume = submerged.volume;
  if (context.record_energy && state != nullptr) row.energy = ship.calcTotalEnergy(*state);

  const VesselModel& model = ship.getModel();
  row.mass =
      model.cargo ? model.cargo->calcMassProperties(model.lightship, row.time) : model.lightship;
  // draft at x: from the keel point (x, 0, 0) along z_B up to the water plane, the way
  // draft marks read (and as in the hydrostatic table)
  const auto draft = [&](double x) {
    return -(motion.p_WBo + motion.R_WB * Vector3(x, 0, 0)).z() / motion.R_WB(2, 2);
  };
  row.draft_mid = draft(0.0);
  row.draft_fwd = draft(context.x_fwd);
  row.draft_aft = draft(context.x_aft);
  if (submerged.volume > 0.0) {
    // second moments of the waterplane about the ship's own horizontal axes (yaw psi)
    const double psi = rpy[2], c = std::cos(psi), s = std::sin(psi);
    const double I_T = c * c * submerged.waterplane_Ixx + s * s * submerged.waterplane_Iyy -
                       2 * s * c * submerged.waterplane_Ixy;
    const double I_L = s * s * submerged.waterplane_Ixx + c * c * submerged.waterplane_Iyy +
                       2 * s * c * submerged.waterplane_Ixy;
    const double z_G = (motion.p_WBo + motion.R_WB * row.mass.p_BG).z();
    row.GM_T = submerged.p_WC.z() + I_T / submerged.volume - z_G;
    row.GM_L = submerged.p_WC.z() + I_L / submerged.volume - z_G;
  }
  if (model.cargo) {
    row.free_surface_correction = model.cargo->calcFreeSurfaceMoment(row.time) / row.mass.mass;
    row.hook_load = model.cargo->calcHookLoad(row.time, model.gravity);
    for (const auto& item : model.cargo->getItems()) {
      row.items_on_board += CargoPlan::isAttached(item, row.time) ? 1 : 0;
    }
  }
  return row;
}

// the hull's generalized coordinates and their rates at the end of an integrator step:
// q = [quaternion of R_WB; p_WBo], u = [w_WB; v_WBo] in W (the Free mobilizer's own).
// Only the hull has mobilities; cargo slots are welds.
struct Knot {
  double t = 0.0;
  Eigen::Matrix<double, 7, 1> q, qdot;
  Vector6 u, udot;
};

Knot makeKnot(const SimTK::MultibodySystem& system, const SimTK::State& state) {
  system.realize(state, SimTK::Stage::Acceleration);
  Knot knot;
  knot.t = state.getTime();
  for (int i = 0; i < 7; ++i) {
    knot.q[i] = state.getQ()[i];
    knot.qdot[i] = state.getQDot()[i];
  }
  for (int i = 0; i < 6; ++i) {
    knot.u[i] = state.getU()[i];
    knot.udot[i] = state.getUDot()[i];
  }
  return knot;
}

// the motion at t in [a.t, b.t] by cubic Hermite interpolation of q and u with their
// rates (fourth-order accurate, like the integrators' own dense output, but without
// copying Simbody States); the quaternion is normalized afterwards
HullMotion interpolateMotion(const Knot& a, const Knot& b, double t) {
  const double h = b.t - a.t;
  const double s = h > 0.0 ? std::clamp((t - a.t) / h, 0.0, 1.0) : 1.0;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  const Eigen::Matrix<double, 7, 1> q = h00 * a.q + h10 * h * a.qdot + h01 * b.q + h11 * h * b.qdot;
  const Vector6 u = h00 * a.u + h10 * h * a.udot + h01 * b.u + h11 * h * b.udot;
  const SimTK::Rotation R_WB(SimTK::Quaternion(SimTK::Vec4(q[0], q[1], q[2], q[3])));
  HullMotion motion;
  motion.time = t;
  motion.R_WB = toEigen(R_WB);
  motion.p_WBo = q.tail<3>();
  motion.nu = nuFromFreeSpeeds(SimTK::Vec3(u[0], u[1], u[2]), SimTK::Vec3(u[3], u[4], u[5]), R_WB);
  return motion;
}

// cargo events, and folds of the ballast water while it flows
std::vector<double> collectEventTimes(const VesselModel& model, const SimulationOptions& options) {
  if (!model.cargo) return {};
  std::vector<double> times = model.cargo->getEventTimes(options.duration);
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
  const HullMesh& mesh = hydrostatics.getMesh();
  const double hull_volume = enclosedVolume(mesh);
  RowContext context{ship, hydrostatics, -1e300, 1e300, options.record_energy};
  for (const auto& vertex : mesh.vertices) {
    context.x_fwd = std::max(context.x_fwd, vertex.x());
    context.x_aft = std::min(context.x_aft, vertex.x());
  }

  SimulationResult result;
  result.event_times = collectEventTimes(ship.getModel(), options);
  // the slots hold what the plan says at t = 0, whatever an earlier run left in them
  SimTK::State state =
      ship.applyCargoPlan(ship.makeState(options.initial_pose, options.initial_nu));
  std::unique_ptr<SimTK::Integrator> integrator =
      makeIntegrator(options.integrator, ship.getSystem());
  integrator->setAccuracy(options.accuracy);
  integrator->setFinalTime(options.duration);
  // rows come from our own interpolation between internal steps (dense output); with
  // record_energy the integrator lands on every output time instead, so the energy is
  // that of an exact state
  const bool dense = !options.record_energy;
  if (dense) {
    integrator->setReturnEveryInternalStep(true);
  } else {
    integrator->setAllowInterpolation(false);
  }
  integrator->initialize(state);

  const auto stop = [&](StopReason reason, const std::string& message) {
    result.stop_reason = reason;
    result.stop_message = message;
  };
  // a row is kept, then checked: the row that shows the failure is part of the record
  const auto recordAndCheck = [&](const HullMotion& motion, const SimTK::State* exact) {
    const OutputRow row = makeRow(context, motion, exact);
    result.rows.push_back(row);
    std::ostringstream out;
    if (!row.eta.allFinite() || !row.nu.allFinite()) {
      out << "the state became non-finite (NaN or infinite) at t = " << row.time << " s";
      stop(StopReason::kNotFinite, out.str());
    } else if (row.submerged_volume >= hull_volume * (1.0 - 1e-9)) {
      out << "the vessel sank at t = " << row.time << " s: the whole hull (" << hull_volume
          << " m^3) is under water";
      stop(StopReason::kSinking, out.str());
    } else if (std::abs(row.eta[kRoll]) > options.capsize_heel) {
      out << "the vessel capsized at t = " << row.time << " s: heel " << radToDeg(row.eta[kRoll])
          << " deg exceeds the capsize limit " << radToDeg(options.capsize_heel) << " deg";
      stop(StopReason::kCapsize, out.str());
    }
    if (result.stop_reason == StopReason::kCompleted && options.observer &&
        !options.observer(row)) {
      out << "stopped by the caller at t = " << row.time << " s";
      stop(StopReason::kStoppedByCaller, out.str());
    }
    return result.stop_reason == StopReason::kCompleted;
  };

  // output k is at min(k dt, duration), k = 0 .. output_count
  constexpr double kTimeTolerance = 1e-9;  // s: an event and an output this close coincide
  const long output_count =
      static_cast<long>(std::ceil(options.duration / options.output_interval - kTimeTolerance));
  const auto outputTime = [&](long k) {
    return std::min(k * options.output_interval, options.duration);
  };
  long next_output = 1;
  const auto currentMotion = [&]() { return ship.getMotion(integrator->getState()); };
  bool running = recordAndCheck(currentMotion(), &integrator->getState());
  Knot previous = makeKnot(ship.getSystem(), integrator->getState());
  // rows at output times in (previous.t, current.t] that lie before `limit`
  const auto emitRowsBefore = [&](const Knot& current, double limit) {
    while (running && next_output <= output_count) {
      const double t = outputTime(next_output);
      if (t > current.t + kTimeTolerance || t >= limit - kTimeTolerance) break;
      const bool exact = std::abs(t - current.t) <= kTimeTolerance;
      running = recordAndCheck(exact ? currentMotion() : interpolateMotion(previous, current, t),
                               exact ? &integrator->getState() : nullptr);
      ++next_output;
    }
  };

  size_t next_event = 0;
  while (running) {
    const double t_event =
        next_event < result.event_times.size() ? result.event_times[next_event] : SimTK::Infinity;
    const double segment_end = std::min(t_event, options.duration);
    // integrate the continuous interval up to the next event (or the end)
    try {
      while (running && integrator->getTime() < segment_end - kTimeTolerance) {
        const double target = dense ? segment_end : std::min(outputTime(next_output), segment_end);
        if (integrator->stepTo(target, t_event) == SimTK::Integrator::EndOfSimulation &&
            integrator->getTime() < segment_end - kTimeTolerance) {
          throw std::runtime_error("the integrator ended the simulation early");
        }
        const Knot current = makeKnot(ship.getSystem(), integrator->getState());
        emitRowsBefore(current, segment_end);
        previous = current;
      }
      if (!running) break;
      // the event is applied before the row at its time is taken
      if (t_event <= options.duration + kTimeTolerance) {
        result.steps += integrator->getNumStepsTaken();  // initialize() restarts the counts
        result.force_evaluations += integrator->getNumRealizations();
        integrator->initialize(ship.applyCargoPlan(integrator->getState()));
        previous = makeKnot(ship.getSystem(), integrator->getState());
        ++next_event;
      }
    } catch (const std::exception& error) {
      stop(StopReason::kIntegratorFailure, std::string("the integrator failed: ") + error.what());
      break;
    }
    emitRowsBefore(previous, segment_end + 2 * kTimeTolerance);
    if (segment_end >= options.duration) break;
  }
  result.steps += integrator->getNumStepsTaken();
  result.force_evaluations += integrator->getNumRealizations();
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace shipmotion
