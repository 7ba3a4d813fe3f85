// The scenario's simulation section: run length, output, integrator and start.
#include "src/scenario/section_readers.h"

#include <algorithm>
#include <string>
#include <vector>

#include "src/core/output_files.h"
#include "src/scenario/input_checks.h"

namespace shipmotion::scenario_input {

namespace {

const std::vector<std::string> kIntegrators = {"auto",        "cpodes", "rk_merson",
                                               "rk_feldberg", "rk3",    "verlet"};

// the output interval: at most the duration, and at most 1e7 rows
double readOutputInterval(const InputNode& node, const SimulationSpec& sim) {
  const auto dt = node.optionalChild("output_interval");
  const double interval =
      dt ? checked(*dt, {0.0, sim.duration, true, false, "s, at most the duration"})
         : std::min(sim.output_interval, sim.duration);
  const double rows = sim.duration / interval;
  if (rows > 1e7)
    node.child("output_interval", "")
        .fail("gives " + formatNumber(rows) + " output rows; at most 1e7");
  return interval;
}

// [roll rad, pitch rad, heave m] from {roll_deg, pitch_deg, heave_m}
Vector3 readInitialOffset(const InputNode& node) {
  node.requireMap("{roll_deg, pitch_deg, heave_m}");
  node.checkKeys({"roll_deg", "pitch_deg", "heave_m"});
  const Range angle{-89.0, 89.0, false, false, "deg"};
  return {degToRad(rangedNumberOr(node, "roll_deg", angle, 0.0)),
          degToRad(rangedNumberOr(node, "pitch_deg", angle, 0.0)), numberOr(node, "heave_m", 0.0)};
}

}  // namespace

SimulationSpec readSimulation(const std::optional<InputNode>& node) {
  SimulationSpec sim;
  if (!node) return sim;
  node->requireMap("simulation");
  node->checkKeys({"duration", "output_interval", "integrator", "accuracy", "start_at_equilibrium",
                   "initial_offset", "capsize_heel_deg"});
  sim.duration = rangedNumberOr(*node, "duration", {0.0, 1e7, true, false, "s"}, sim.duration);
  sim.output_interval = readOutputInterval(*node, sim);
  if (const auto i = node->optionalChild("integrator")) sim.integrator = i->asChoice(kIntegrators);
  sim.accuracy =
      rangedNumberOr(*node, "accuracy", {0.0, 0.1, true, false, "relative"}, sim.accuracy);
  sim.start_at_equilibrium = boolOr(*node, "start_at_equilibrium", sim.start_at_equilibrium);
  if (const auto off = node->optionalChild("initial_offset"))
    sim.initial_offset = readInitialOffset(*off);
  sim.capsize_heel =
      degToRad(rangedNumberOr(*node, "capsize_heel_deg", {0.0, 180.0, true, false, "deg"}, 90.0));
  return sim;
}

}  // namespace shipmotion::scenario_input
