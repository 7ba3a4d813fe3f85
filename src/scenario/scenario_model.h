// Scenario -> model: the vessel model, its cargo plan and loads, and the simulation options
// with the start pose, from the plain input structs (src/scenario/scenario.h). No Simbody here.
//
// - added mass is given about the lightship G in the scenario and moved to Bo
//   (shiftInertiaMatrix);
// - damping acts about the lightship G; a roll damping ratio zeta adds
//   b44 = 2 zeta sqrt(C44 (I_xx + A44)), C44 = rho g V GM_T and I_xx about G of the loading
//   condition at t = 0 (lightship + items attached at t = 0 + tank water);
// - a cargo item's inertia is that of a uniform block of its size unless given; a ship's
//   crane has its hook on the hull vertically above the item's centre of gravity;
// - the start pose is the floating equilibrium of the loading condition at t = 0, then the
//   initial offset: roll and pitch added as a rotation about G, heave added to z;
// - a loading condition at t = 0 with GM_T < 0 (or GM_T fluid < 0) is warned about, with its
//   angle of loll;
// - waves load the hull by Froude-Krylov (forces/wave_load.h); surge_form_factor >= 0 adds
//   the calm-water resistance at half the draft at t = 0.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "src/hydrostatics/angle_of_loll.h"
#include "src/hydrostatics/hydrostatic_table.h"
#include "src/loading/cargo_plan.h"
#include "src/scenario/scenario.h"
#include "src/simulation/simulator.h"
#include "src/simulation/vessel_model.h"
#include "src/waves/wave_field.h"

namespace shipmotion {

// a load's value over time, for its output column (e.g. heeling_moment_N_m).
struct LoadChannel {
  std::string column;     // name with unit
  TimeFunctionPtr value;  // N m or N
};

struct ScenarioModel {
  VesselModel vessel;
  SimulationOptions options;
  std::shared_ptr<const CargoPlan> plan;  // never null, may be empty (vessel.cargo is null then)
  MassProperties initial_loading;         // at t = 0, in B
  MassProperties final_loading;           // every item on board, tanks at the end of the transfers
  double all_on_board_time = 0.0;         // s, when the last item's load hand-over ends
  HydrostaticTable initial_table;         // at t = 0 (free-surface moment of the tanks at t = 0)
  double roll_damping_from_ratio = 0.0;   // N m s/rad added to b44 by roll_damping_ratio
  std::vector<LoadChannel> load_channels;
  std::shared_ptr<const WaveField> waves;  // null in calm water
  std::vector<std::string> warnings;       // parts of the scenario not modelled, said plainly
};

// throws ScenarioError naming the scenario file and the value for combinations that only
// show here: no floating equilibrium, GM_T <= 0 with a roll damping ratio, a cargo plan the
// plan rejects, a load or wave type not available yet, an unreadable hull file.
ScenarioModel buildScenarioModel(const Scenario& scenario);

// the cargo plan of the scenario (items, tanks, transfers); throws ScenarioError.
CargoPlan buildCargoPlan(const Scenario& scenario);

// the weight the hull carries at t as a mass at its centre (statics only): lightship, the
// tank water at tank_time, and each attached item at the share the hull supports (all of
// it on a ship's crane, whose hook is on the hull above the item).
MassProperties calcSupportedLoading(const CargoPlan& plan, const MassProperties& lightship,
                                    double t, double tank_time);

// the loading condition after all cargo is on board: lightship, every item (unloads
// ignored), tank water after the last transfer; *all_on_board_time (s) is when the last
// item's load hand-over ends.
MassProperties calcAllOnBoardLoading(const CargoPlan& plan, const MassProperties& lightship,
                                     double* all_on_board_time);

// the value of a load over time as its output column shows it (N m or N): the value itself,
// or for wind the upright heeling moment P(t) A Z (forces/wind_load.h), which the
// analytical models take as a heeling moment.
TimeFunctionPtr calcLoadValue(const LoadSpec& load);

// warnings for a loading condition (when: "at t = 0") whose equilibrium is unstable: GM_T < 0,
// with the angle of loll on each side (*loll_out when not null), or GM_T fluid < 0.
std::vector<std::string> checkInitialStability(const HullMesh& mesh, const MassProperties& loading,
                                               const HydrostaticTable& table, double rho, double g,
                                               const std::string& when,
                                               AngleOfLoll* loll_out = nullptr);

// the hull mesh of the scenario; throws ScenarioError.
HullMesh buildHullMesh(const Scenario& scenario);

}  // namespace shipmotion
