// What a run builds from a scenario before it writes or simulates anything: the model, its
// Simbody system and its static conditions, i.e. every input check a run makes. One
// function for the command (src/app/commands.cpp: run, compare, validate) and the public API
// (src/api/), so that the two can never disagree; and the same for hydrostatics.json.
#pragma once

#include <memory>

#include "src/core/json.h"
#include "src/output/static_conditions.h"
#include "src/scenario/scenario.h"
#include "src/scenario/scenario_model.h"
#include "src/simulation/ship_system.h"

namespace shipmotion {

struct BuiltRun {
  ScenarioModel model;
  std::unique_ptr<ShipSystem> ship;
  StaticConditions conditions;
};

// throws ScenarioError (the command's exit 2) on bad input.
BuiltRun buildRun(const Scenario& scenario);

// the Simbody system of a model; its std::invalid_argument becomes a ScenarioError naming
// the scenario file.
std::unique_ptr<ShipSystem> buildShip(const Scenario& scenario, const ScenarioModel& model);

// the static conditions of a scenario without its Simbody model, and hydrostatics.json:
// "name", the condition at t = 0 at the top level, the one after loading under
// "after_loading", and "lifting_criteria" when the scenario lifts with a ship's crane.
struct ScenarioHydrostatics {
  StaticConditions conditions;
  Json json;
};
// throws ScenarioError on bad input.
ScenarioHydrostatics computeScenarioHydrostatics(const Scenario& scenario);

}  // namespace shipmotion
