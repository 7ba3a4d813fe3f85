#include "src/scenario/scenario_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "forces/added_mass.h"
#include "forces/external_load.h"
#include "forces/resistance_force.h"
#include "forces/wave_load.h"
#include "forces/wind_load.h"
#include "src/core/output_files.h"
#include "src/hydrostatics/equilibrium.h"
#include "src/scenario/hydrodynamics_model.h"
#include "src/scenario/lift_model.h"
#include "src/scenario/mooring_model.h"
#include "src/scenario/timeseries_sources.h"
#include "src/scenario/yaml_input.h"
#include "src/simulation/crane_body.h"

namespace shipmotion {

namespace {

std::string fileOf(const Scenario& scenario) {
  return scenario.file.empty() ? "<scenario>" : scenario.file;
}

[[noreturn]] void fail(const Scenario& scenario, const std::string& message) {
  throw ScenarioError(fileOf(scenario) + ": " + message);
}

std::string waveTypeName(WaveSpec::Type type) {
  switch (type) {
    case WaveSpec::Type::kNone: return "none";
    case WaveSpec::Type::kRegular: return "regular";
    case WaveSpec::Type::kJonswap: return "jonswap";
    case WaveSpec::Type::kPiersonMoskowitz: return "pierson_moskowitz";
  }
  return "unknown";
}

std::string describe(const MassProperties& loading) {
  std::ostringstream out;
  out << "mass " << loading.mass << " kg, G = [" << loading.p_BG.x() << ", " << loading.p_BG.y()
      << ", " << loading.p_BG.z() << "] m";
  return out.str();
}

// a number the hydrostatics derive from the input that overflowed (a hull of 1e300 m)
void checkInitialTable(const Scenario& scenario, const ScenarioModel& model) {
  const HydrostaticTable& t = model.initial_table;
  const std::pair<const char*, double> values[] = {
      {"volume (m^3)", t.volume}, {"draft (m)", t.draft_mid},
      {"BM_T (m)", t.BM_T},       {"BM_L (m)", t.BM_L},
      {"C33 (N/m)", t.C33},       {"C44 (N m/rad)", t.C44},
      {"C55 (N m/rad)", t.C55},   {"wetted area (m^2)", t.wetted_area}};
  for (const auto& [name, value] : values) {
    if (std::isfinite(value)) continue;
    fail(scenario, "vessel.hull: the hydrostatics of the loading condition at t = 0 (" +
                       describe(model.initial_loading) + ") give " + name + " = " +
                       formatNumber(value) +
                       ": not a finite number; the hull's dimensions or the masses are too large");
  }
}

// STL hulls: each tank's box within the mesh's bounding box (box and Wigley hulls are
// checked exactly by the reader)
void checkTanksInMesh(const Scenario& scenario, const HullMesh& mesh) {
  if (scenario.vessel.hull.type != HullSpec::Type::kStl || mesh.vertices.empty()) return;
  Vector3 lo = mesh.vertices.front(), hi = lo;
  for (const Vector3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  for (size_t i = 0; i < scenario.tanks.size(); ++i) {
    const TankSpec& tank = scenario.tanks[i];
    const Vector3 t_lo = tank.centre - tank.size / 2, t_hi = tank.centre + tank.size / 2;
    if ((t_lo.array() >= lo.array()).all() && (t_hi.array() <= hi.array()).all()) continue;
    std::ostringstream out;
    out << "tanks[" << i << "].centre = [" << tank.centre.x() << ", " << tank.centre.y() << ", "
        << tank.centre.z() << "]: the tank box (size [" << tank.size.x() << ", " << tank.size.y()
        << ", " << tank.size.z() << "] m) must lie inside the hull, but it "
        << "leaves the hull mesh's bounding box [" << lo.x() << ", " << lo.y() << ", " << lo.z()
        << "] .. [" << hi.x() << ", " << hi.y() << ", " << hi.z() << "] m";
    fail(scenario, out.str());
  }
}

// the control system of the scenario's controllers (none: vessel.control stays null), its
// moment and force actuators among the vessel's loads
void addControllers(const Scenario& scenario, const std::shared_ptr<CargoPlan>& plan,
                    ScenarioModel* model) {
  if (scenario.controllers.empty()) return;
  const auto tankIndex = [&](const std::string& name) {
    for (size_t i = 0; i < scenario.tanks.size(); ++i)
      if (scenario.tanks[i].name == name) return static_cast<int>(i);
    fail(scenario, "controllers: tank '" + name + "' is not a tank of the scenario");
  };
  std::vector<ControllerDefinition> definitions;
  for (const ControllerSpec& spec : scenario.controllers) {
    ControllerDefinition definition = spec.definition;
    const ActuatorDefinition::Type type = definition.actuator.type;
    if (type == ActuatorDefinition::Type::kPump || type == ActuatorDefinition::Type::kPumpPair) {
      definition.actuator.from = tankIndex(spec.from);
      definition.actuator.to = tankIndex(spec.to);
    }
    if (type == ActuatorDefinition::Type::kPumpPair) {
      definition.actuator.from2 = tankIndex(spec.from2);
      definition.actuator.to2 = tankIndex(spec.to2);
    }
    definitions.push_back(definition);
  }
  VesselModel& vm = model->vessel;
  try {
    vm.control = std::make_shared<ControlSystem>(std::move(definitions), plan, vm.gravity,
                                                 model->options.ballast_fold_interval);
  } catch (const std::invalid_argument& error) {
    fail(scenario, std::string("controllers: ") + error.what());
  }
  for (auto& load : vm.control->makeActuatorLoads()) vm.loads.push_back(load);
}

}  // namespace

std::vector<std::string> checkInitialStability(const HullMesh& mesh, const MassProperties& loading,
                                               const HydrostaticTable& table, double rho, double g,
                                               const std::string& when, AngleOfLoll* loll_out) {
  std::vector<std::string> warnings;
  if (table.GM_T < 0.0) {
    const AngleOfLoll loll =
        computeAngleOfLoll(mesh, loading.mass, loading.p_BG, table.heel, rho, g);
    if (loll_out) *loll_out = loll;
    const auto side = [](bool found, double heel, const char* name) {
      return found ? formatNumber(radToDeg(heel)) + " deg to " + name
                   : std::string("none to ") + name + " within 90 deg";
    };
    warnings.push_back("GM_T = " + formatNumber(table.GM_T) + " m < 0 " + when +
                       ": the equilibrium at heel " + formatNumber(radToDeg(table.heel)) +
                       " deg is unstable and the hull lolls; the angle of loll, where GZ "
                       "returns to zero, is " +
                       side(loll.found_starboard, loll.starboard, "starboard") + " and " +
                       side(loll.found_port, loll.port, "port") +
                       " (the linear model B needs GM_T > 0)");
  } else if (table.GM_T_fluid < 0.0) {
    warnings.push_back("GM_T fluid = " + formatNumber(table.GM_T_fluid) + " m < 0 " + when +
                       " (GM_T solid = " + formatNumber(table.GM_T) +
                       " m): with the free surfaces of the slack tanks the equilibrium is "
                       "unstable, but the simulation moves tank water as a solid block");
  }
  return warnings;
}

MassProperties calcSupportedLoading(const CargoPlan& plan, const MassProperties& lightship,
                                    double t, double tank_time) {
  MassProperties total = lightship;
  for (int i = 0; i < static_cast<int>(plan.getTanks().size()); ++i) {
    const MassProperties water = plan.calcTankWater(i, plan.getTankVolume(i, tank_time));
    if (water.mass > 0.0) total = combine(total, water);
  }
  for (const CargoItem& item : plan.getItems()) {
    if (!CargoPlan::isAttached(item, t)) continue;
    const double share =
        item.crane == CargoItem::Crane::kShip ? 1.0 : CargoPlan::supportedFraction(item, t);
    if (share <= 0.0) continue;
    MassProperties part = item.properties;
    part.mass *= share;
    part.I_G_B *= share;
    total = combine(total, part);
  }
  return total;
}

MassProperties calcAllOnBoardLoading(const CargoPlan& plan, const MassProperties& lightship,
                                     double* all_on_board_time) {
  double t_items = 0.0;
  for (const CargoItem& item : plan.getItems()) t_items = std::max(t_items, item.load.end());
  double t_tanks = t_items;
  for (const BallastTransfer& transfer : plan.getTransfers())
    t_tanks = std::max(t_tanks, transfer.end());
  if (all_on_board_time) *all_on_board_time = t_items;
  MassProperties loading = lightship;
  for (int i = 0; i < static_cast<int>(plan.getTanks().size()); ++i) {
    const MassProperties water = plan.calcTankWater(i, plan.getTankVolume(i, t_tanks));
    if (water.mass > 0.0) loading = combine(loading, water);
  }
  for (const CargoItem& item : plan.getItems()) loading = combine(loading, item.properties);
  return loading;
}

TimeFunctionPtr calcLoadValue(const LoadSpec& load) {
  if (load.type != LoadSpec::Type::kWind) return load.value;
  // P_ref (U / U_ref)^2 G(t) A Z, with the defaults of WindHeelingParameters
  const WindHeelingParameters defaults;
  const double ratio = load.wind_speed / defaults.reference_wind_speed;
  return makeScaled(defaults.reference_pressure * ratio * ratio * load.lateral_area * load.lever,
                    load.value);
}

HullMesh buildHullMesh(const Scenario& scenario) {
  const HullSpec& hull = scenario.vessel.hull;
  try {
    switch (hull.type) {
      case HullSpec::Type::kBox:
        return makeBoxHull(hull.length, hull.beam, hull.depth, std::max(1, hull.resolution));
      case HullSpec::Type::kWigley:
        return makeWigleyHull(hull.length, hull.beam, hull.draft, hull.depth,
                              hull.resolution > 0 ? hull.resolution : 40);
      case HullSpec::Type::kSphere:
        return makeSphereHull(hull.radius, hull.resolution > 0 ? 2 * hull.resolution : 64,
                              hull.resolution > 0 ? hull.resolution : 32);
      case HullSpec::Type::kStl: break;
    }
  } catch (const std::exception& error) {
    fail(scenario, std::string("vessel.hull: ") + error.what());
  }
  if (hull.type == HullSpec::Type::kStl) {
    try {
      return readStl(hull.file);
    } catch (const std::exception& error) {
      fail(scenario, "vessel.hull.file = " + hull.file + ": " + error.what());
    }
  }
  fail(scenario, "vessel.hull: unknown hull type");
}

CargoPlan buildCargoPlan(const Scenario& scenario) {
  std::vector<CargoItem> items;
  for (const CargoSpec& spec : scenario.cargo) {
    CargoItem item;
    item.name = spec.name;
    item.properties.mass = spec.mass;
    item.properties.p_BG = spec.centre_of_gravity;
    item.properties.I_G_B = spec.inertia ? *spec.inertia : blockInertia(spec.mass, spec.size);
    item.load = {spec.load.time, spec.load.duration};
    if (spec.unload) item.unload = HandOver{spec.unload->time, spec.unload->duration};
    // a load whose wire breaks (lift.load_drop) never comes on board: landed and gone at
    // the same instant, so it is attached at no time (CargoPlan::isAttached)
    if (spec.lift && spec.lift->load_drop) item.unload = HandOver{item.load.end(), 0.0};
    if (spec.ship_crane) {
      item.crane = CargoItem::Crane::kShip;
      item.p_B_hook = spec.centre_of_gravity;
    }
    items.push_back(item);
  }
  std::vector<BallastTank> tanks;
  for (const TankSpec& spec : scenario.tanks) {
    BallastTank tank;
    tank.name = spec.name;
    tank.centre = spec.centre;
    tank.size = spec.size;
    tank.initial_volume = spec.initial_fill;
    tank.water_density = spec.water_density;
    tanks.push_back(tank);
  }
  const auto tankIndex = [&](const std::string& name, size_t transfer) {
    if (name == "sea") return -1;
    for (size_t i = 0; i < tanks.size(); ++i) {
      if (tanks[i].name == name) return static_cast<int>(i);
    }
    fail(scenario, "transfers[" + std::to_string(transfer) + "]: tank '" + name +
                       "' is not a tank of the scenario (or 'sea')");
  };
  std::vector<BallastTransfer> transfers;
  for (size_t i = 0; i < scenario.transfers.size(); ++i) {
    const TransferSpec& spec = scenario.transfers[i];
    BallastTransfer transfer;
    transfer.from = tankIndex(spec.from, i);
    transfer.to = tankIndex(spec.to, i);
    transfer.start = spec.start;
    transfer.volume = spec.volume;
    transfer.flow_rate = spec.flow_rate;
    transfers.push_back(transfer);
  }
  try {
    return CargoPlan(std::move(items), std::move(tanks), std::move(transfers));
  } catch (const std::exception& error) {
    fail(scenario, std::string("cargo plan: ") + error.what());
  }
}

ScenarioModel buildScenarioModel(const Scenario& scenario) {
  ScenarioModel model;
  const VesselSpec& vessel = scenario.vessel;
  const double rho = scenario.environment.water_density;
  const double g = scenario.environment.gravity;

  VesselModel& vm = model.vessel;
  vm.mesh = std::make_shared<HullMesh>(buildHullMesh(scenario));
  vm.lightship.mass = vessel.mass;
  vm.lightship.p_BG = vessel.centre_of_gravity;
  vm.lightship.I_G_B = vessel.inertia;
  try {
    validateMassProperties(vm.lightship, "vessel");
  } catch (const std::exception& error) {
    fail(scenario, error.what());
  }
  vm.water_density = rho;
  vm.gravity = g;
  // added mass is given about the lightship G, in B axes
  vm.added_mass_Bo = shiftInertiaMatrix(Matrix6(vessel.added_mass.asDiagonal()), vm.lightship.p_BG);
  vm.damping.linear = vessel.damping.linear;
  vm.damping.quadratic = vessel.damping.quadratic;
  vm.damping.p_BR = vm.lightship.p_BG;

  checkTanksInMesh(scenario, *vm.mesh);
  auto plan = std::make_shared<CargoPlan>(buildCargoPlan(scenario));
  if (!plan->empty()) vm.cargo = plan;
  model.plan = plan;
  vm.lifts = buildLiftPlan(scenario);

  // the loading condition at t = 0 and after all cargo is on board
  model.initial_loading = calcSupportedLoading(*plan, vm.lightship, 0.0, 0.0);
  model.final_loading = calcAllOnBoardLoading(*plan, vm.lightship, &model.all_on_board_time);
  if (vm.lifts) {  // the cranes at their G at t = 0 and when the last item is on board
    model.initial_loading = addCraneMasses(*vm.lifts, model.initial_loading, 0.0);
    model.final_loading = addCraneMasses(*vm.lifts, model.final_loading, model.all_on_board_time);
  }

  try {
    model.initial_table = computeHydrostaticTable(*vm.mesh, model.initial_loading, rho, g,
                                                  plan->calcFreeSurfaceMoment(0.0));
  } catch (const std::exception& error) {
    fail(scenario, "the loading condition at t = 0 (" + describe(model.initial_loading) +
                       "): " + error.what());
  }

  checkInitialTable(scenario, model);
  const std::vector<std::string> unstable = checkInitialStability(
      *vm.mesh, model.initial_loading, model.initial_table, rho, g, "at t = 0");
  model.warnings.insert(model.warnings.end(), unstable.begin(), unstable.end());

  if (vessel.damping.roll_damping_ratio) {
    const double zeta = *vessel.damping.roll_damping_ratio;
    const double C44 = model.initial_table.C44;
    if (zeta > 0.0 && !(C44 > 0.0)) {
      std::ostringstream out;
      out << "vessel.damping.roll_damping_ratio = " << zeta
          << " needs a positive roll stiffness at t = 0, but GM_T = " << model.initial_table.GM_T
          << " m (C44 = " << C44 << " N m/rad)";
      fail(scenario, out.str());
    }
    // I_xx of the rigid loading at t = 0 (items attached, whatever the hoist carries)
    const MassProperties rigid = plan->calcMassProperties(vm.lightship, 0.0);
    const double I_total = rigid.I_G_B(0, 0) + vessel.added_mass[kRoll];
    model.roll_damping_from_ratio = zeta > 0.0 ? 2.0 * zeta * std::sqrt(C44 * I_total) : 0.0;
    vm.damping.linear[kRoll] += model.roll_damping_from_ratio;
  }

  for (const LoadSpec& load : scenario.loads) {
    const auto component = [&](int i) { return makeScaled(load.direction[i], load.value); };
    const TimeVector3 along = {component(0), component(1), component(2)};
    const LoadFrame frame = load.world_frame ? LoadFrame::kWorld : LoadFrame::kBody;
    std::shared_ptr<const HullLoad> element;
    switch (load.type) {
      case LoadSpec::Type::kHeelingMoment:
        element = std::make_shared<AxisMomentLoad>(kRoll, load.value, load.name);
        break;
      case LoadSpec::Type::kTrimmingMoment:
        element = std::make_shared<AxisMomentLoad>(kPitch, load.value, load.name);
        break;
      case LoadSpec::Type::kYawMoment:
        element = std::make_shared<AxisMomentLoad>(kYaw, load.value, load.name);
        break;
      case LoadSpec::Type::kForce:
      case LoadSpec::Type::kThrust:
        element = std::make_shared<PointLoad>(load.name, frame, load.point, along);
        break;
      case LoadSpec::Type::kMoment:
        element = std::make_shared<PointLoad>(load.name, frame, load.point, TimeVector3{}, along);
        break;
      case LoadSpec::Type::kWind: {
        WindHeelingParameters wind;
        wind.lateral_area = load.lateral_area;
        wind.lever = load.lever;
        wind.wind_speed = makeConstant(load.wind_speed);
        wind.gust_factor = load.value;
        try {
          element = std::make_shared<WindHeelingLoad>(wind);
        } catch (const std::exception& error) {
          fail(scenario, "loads: '" + load.name + "': " + error.what());
        }
        break;
      }
    }
    vm.loads.push_back(element);
    model.load_channels.push_back({loadColumnName(load), calcLoadValue(load)});
  }
  const WaveSpec& waves = scenario.environment.waves;
  if (waves.type != WaveSpec::Type::kNone) {
    const double depth = waves.water_depth > 0.0 ? waves.water_depth : kDeepWater;
    try {
      if (waves.type == WaveSpec::Type::kRegular) {
        RegularWave wave;
        wave.amplitude = waves.amplitude;
        wave.period = waves.period;
        wave.heading = waves.heading;
        wave.phase = waves.phase;
        model.waves =
            std::make_shared<WaveField>(makeRegularWaveField(wave, depth, g, waves.ramp_time));
      } else {
        IrregularSea sea;
        sea.spectrum = waves.type == WaveSpec::Type::kJonswap ? SpectrumType::kJonswap
                                                              : SpectrumType::kPiersonMoskowitz;
        sea.Hs = waves.significant_height;
        sea.Tp = waves.peak_period;
        sea.gamma = waves.gamma;
        sea.heading = waves.heading;
        sea.components = waves.components;
        sea.seed = waves.seed;
        model.waves =
            std::make_shared<WaveField>(makeIrregularWaveField(sea, depth, g, waves.ramp_time));
      }
      // linear BEM excitation includes Froude-Krylov (hydrodynamics_model.h)
      const bool linear_bem = vessel.hydrodynamics && vessel.hydrodynamics->excitation ==
                                                          HydrodynamicsSpec::Excitation::kLinear;
      if (!linear_bem)
        vm.loads.push_back(std::make_shared<FroudeKrylovLoad>(vm.mesh, model.waves, rho));
    } catch (const std::invalid_argument& error) {
      fail(scenario, "environment.waves (" + waveTypeName(waves.type) + "): " + error.what());
    }
  }
  if (vessel.hydrodynamics) addHydrodynamics(scenario, model);
  if (vessel.surge_form_factor >= 0.0) {
    ResistanceParameters resistance;
    // box and Wigley: L; STL: the `length` key, else 0, the waterline length from the mesh
    // at the current pose
    resistance.length = vessel.hull.length;
    resistance.form_factor = vessel.surge_form_factor;
    resistance.water_density = rho;
    // acting at half the draft at t = 0, below midship
    resistance.p_BoR = Vector3(0.0, 0.0, 0.5 * model.initial_table.draft_mid);
    try {
      vm.loads.push_back(std::make_shared<ResistanceLoad>(vm.mesh, resistance));
    } catch (const std::invalid_argument& error) {
      fail(scenario, std::string("vessel.surge_form_factor: ") + error.what());
    }
  }

  SimulationOptions& options = model.options;
  const SimulationSpec& sim = scenario.simulation;
  options.duration = sim.duration;
  options.output_interval = sim.output_interval;
  options.integrator = sim.integrator;
  options.accuracy = sim.accuracy;
  options.capsize_heel = sim.capsize_heel;
  try {
    validateSimulationOptions(options);
  } catch (const std::exception& error) {
    fail(scenario, error.what());
  }

  // start: the equilibrium at t = 0 (upright at the balanced draft if not requested), then
  // the offset as a rotation about G and a heave
  FloatingEquilibrium start = model.initial_table.equilibrium;
  if (!sim.start_at_equilibrium) {
    EquilibriumOptions upright;
    upright.free_roll = false;
    upright.free_pitch = false;
    try {
      start = findEquilibrium(*vm.mesh, model.initial_loading, rho, g, upright);
    } catch (const std::exception& error) {
      fail(scenario,
           "the upright start (" + describe(model.initial_loading) + "): " + error.what());
    }
  }
  const Vector3& p_BG = model.initial_loading.p_BG;
  const Vector3 p_WG = start.pose.p_WBo + start.pose.R_WB * p_BG;
  options.initial_pose.R_WB = rotationFromRollPitch(start.roll + sim.initial_offset[0],
                                                    start.pitch + sim.initial_offset[1]);
  options.initial_pose.p_WBo = p_WG - options.initial_pose.R_WB * p_BG;
  options.initial_pose.p_WBo.z() += sim.initial_offset[2];
  addControllers(scenario, plan, &model);
  if (vm.lifts) checkHooksOutsideHull(scenario, *vm.lifts, *vm.mesh, options.initial_pose);
  addMooring(scenario, options.initial_pose, &vm);
  // the controllers' signals read the columns of timeseries.csv
  if (vm.control) vm.control->setSignalSources(signalSourcesOf(model), columnReadersOf(model));
  return model;
}

}  // namespace shipmotion
