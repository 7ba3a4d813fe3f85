#include "src/output/built_run.h"

#include <future>
#include <stdexcept>

#include "src/output/lifting_report.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion {

std::unique_ptr<ShipSystem> buildShip(const Scenario& scenario, const ScenarioModel& model) {
  try {
    return std::make_unique<ShipSystem>(model.vessel);
  } catch (const std::invalid_argument& error) {
    throw ScenarioError(scenario.file + ": " + error.what());
  }
}

BuiltRun buildRun(const Scenario& scenario) {
  BuiltRun built;
  built.model = buildScenarioModel(scenario);
  const ScenarioModel& model = built.model;
  // the static conditions (the GZ curves: a thousand hull clippings) on a second thread
  // while Simbody builds the ship, or here when no thread can be started (libstdc++ defers
  // then); the ship's error first when both fail, as one after the other (the future's
  // destructor waits and drops the other)
  std::future<StaticConditions> conditions =
      std::async(std::launch::async | std::launch::deferred, [&] {
        return computeStaticConditions(scenario, *model.vessel.mesh, *model.plan,
                                       model.vessel.lightship);
      });
  built.ship = buildShip(scenario, built.model);
  built.conditions = conditions.get();
  return built;
}

ScenarioHydrostatics computeScenarioHydrostatics(const Scenario& scenario) {
  const HullMesh mesh = buildHullMesh(scenario);
  const CargoPlan plan = buildCargoPlan(scenario);
  MassProperties lightship;
  lightship.mass = scenario.vessel.mass;
  lightship.p_BG = scenario.vessel.centre_of_gravity;
  lightship.I_G_B = scenario.vessel.inertia;
  ScenarioHydrostatics out;
  out.conditions = computeStaticConditions(scenario, mesh, plan, lightship);
  const std::vector<LiftingCriteria> lifting =
      evaluateScenarioLifts(scenario, mesh, plan, lightship);
  out.json = Json::object();
  out.json["name"] = scenario.name;
  out.json.update(out.conditions.json.at("before_loading"));
  out.json["after_loading"] = out.conditions.json.at("after_loading");
  if (!lifting.empty()) out.json["lifting_criteria"] = makeLiftingJson(lifting);
  return out;
}

}  // namespace shipmotion
