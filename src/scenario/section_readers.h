// The scenario file's sections, one reader each (private to src/scenario/; the keys are in the
// README, section "Scenario files"), and the key words scenarioToJson writes back. Every
// reader throws ScenarioError on bad input; a missing optional section gives the defaults.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "src/scenario/scenario.h"
#include "src/scenario/yaml_input.h"
#include "src/simulation/control_signal.h"

namespace shipmotion::scenario_input {

// keys of the per-degree-of-freedom maps, in Vector6 order
inline const std::vector<std::string> kDofNames = {"surge", "sway",  "heave",
                                                   "roll",  "pitch", "yaw"};

// the loads' type words
struct LoadType {
  const char* word;
  LoadSpec::Type type;
  const char* unit;
};
inline constexpr LoadType kLoadTypes[] = {
    {"heeling_moment", LoadSpec::Type::kHeelingMoment, "N m about x_B"},
    {"trimming_moment", LoadSpec::Type::kTrimmingMoment, "N m about y_B"},
    {"yaw_moment", LoadSpec::Type::kYawMoment, "N m about z_B"},
    {"force", LoadSpec::Type::kForce, "N along direction"},
    {"moment", LoadSpec::Type::kMoment, "N m about direction"},
    {"wind", LoadSpec::Type::kWind, "gust factor"},
    {"thrust", LoadSpec::Type::kThrust, "N along direction"},
};

// environment_reader.cpp: environment with its waves
EnvironmentSpec readEnvironment(const std::optional<InputNode>& node);

// vessel_reader.cpp: vessel with its hull, mass properties, added mass and damping
VesselSpec readVessel(const InputNode& node);
// vessel_reader.cpp: an inertia {xx, yy, zz, xy, xz, yz} in kg m^2 about G (vessel, cargo)
Matrix3 readInertia(const InputNode& node);
// vessel.hydrodynamics: the keys, and the BEM file read (its errors at the `file` key)
HydrodynamicsSpec readHydrodynamics(const InputNode& node);

// cargo_reader.cpp: the cargo list; each item's G over the hull, names unique, one crane's
// hand-overs not overlapping
std::vector<CargoSpec> readCargoList(const std::optional<InputNode>& node, const HullSpec& hull);

// lift_reader.cpp: cargo[i].lift, the ship's cranes, and the lifts' cranes (each exists; a
// load within its stated capacity unless allow_overload)
LiftSpec readLift(const InputNode& node);
std::vector<CraneSpec> readCranes(const std::optional<InputNode>& node, const HullSpec& hull);
void checkLiftCranes(const std::optional<InputNode>& cargo_node,
                     const std::vector<CargoSpec>& cargo, const std::vector<CraneSpec>& cranes);

// mooring_reader.cpp: the mooring lines and the fenders, names unique among both (they name
// output columns)
std::vector<MooringSpec> readMoorings(const std::optional<InputNode>& node);
std::vector<FenderSpec> readFenders(const std::optional<InputNode>& node,
                                    const std::vector<MooringSpec>& moorings);

// tank_reader.cpp: the tanks (inside a box hull, names unique) and the transfers between
// them and the sea (no tank running dry or overflowing)
std::vector<TankSpec> readTanks(const std::optional<InputNode>& node, double default_density,
                                const HullSpec& hull);
std::vector<TransferSpec> readTransfers(const std::optional<InputNode>& node,
                                        const std::vector<TankSpec>& tanks);

// load_reader.cpp: the external loads; unnamed loads of one type are numbered
std::vector<LoadSpec> readLoads(const std::optional<InputNode>& node);

// controller_reader.cpp: the controllers in the loop: known signals and tanks, one
// controller per actuator, sample periods from 1 ms to the run's duration, setpoints within
// the signal's physical range
// the names the controllers give themselves, as written (those without a plain name left
// out: readControllers reports them), for the signals that name a controller's column
std::vector<std::string> listControllerNames(const std::optional<InputNode>& node);
std::vector<ControllerSpec> readControllers(const std::optional<InputNode>& node,
                                            const std::vector<TankSpec>& tanks,
                                            const SimulationSpec& simulation,
                                            const SignalSources& sources);

// simulation_reader.cpp: run length, output interval, integrator, start
SimulationSpec readSimulation(const std::optional<InputNode>& node);

}  // namespace shipmotion::scenario_input
