#include "src/scenario/scenario_reader.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "src/core/output_files.h"
#include "src/scenario/input_checks.h"
#include "src/scenario/section_readers.h"
#include "src/scenario/timeseries_sources.h"

namespace shipmotion {

namespace {

using scenario_input::checkLiftCranes;
using scenario_input::checkName;
using scenario_input::listControllerNames;
using scenario_input::readCargoList;
using scenario_input::readControllers;
using scenario_input::readCranes;
using scenario_input::readEnvironment;
using scenario_input::readFenders;
using scenario_input::readLoads;
using scenario_input::readMoorings;
using scenario_input::readSimulation;
using scenario_input::readTanks;
using scenario_input::readTransfers;
using scenario_input::readVessel;

// the name key, else the file's stem ("scenario" for text without a file name)
std::string readScenarioName(const InputNode& root, const std::string& file) {
  if (const auto name = root.optionalChild("name")) {
    const std::string out = name->asString();
    checkName(*name, out, "a scenario name");
    return out;
  }
  const std::string stem = std::filesystem::path(file).stem().string();
  if (stem.empty() || stem == "<string>") return "scenario";
  // the stem names the output folder out/<name>/: it must be a valid name as well
  if (!scenario_input::isValidName(stem))
    throw ScenarioError(file + ": name = '" + stem +
                        "' (the file name's stem, as the scenario has no 'name' key): must be "
                        "1-64 characters of letters, digits, '_', '-' or '.', and not '.' or "
                        "'..'; add a 'name' key");
  return stem;
}

std::vector<std::string> readCompare(const std::optional<InputNode>& node) {
  std::vector<std::string> models;
  if (!node) return models;
  node->requireSequence("list of analytical models: paper, linear");
  for (size_t i = 0; i < node->size(); ++i) {
    const std::string model = node->element(i).asChoice({"paper", "linear"});
    if (std::find(models.begin(), models.end(), model) != models.end())
      node->element(i).fail("model listed twice");
    models.push_back(model);
  }
  return models;
}

// the hull must be able to float the heaviest loading condition
void checkBoxHullFloats(const InputNode& root, const Scenario& s) {
  if (s.vessel.hull.type != HullSpec::Type::kBox) return;
  double mass = s.vessel.mass;
  for (const auto& c : s.cargo) mass += c.mass;
  for (const auto& c : s.cranes) mass += c.mass;
  for (const auto& t : s.tanks) {
    double most = t.initial_fill;
    for (const auto& tr : s.transfers)
      if (tr.to == t.name && tr.from == "sea") most += tr.volume;
    mass += std::min(most, t.size.prod()) * t.water_density;
  }
  const HullSpec& h = s.vessel.hull;
  const double capacity = s.environment.water_density * h.length * h.beam * h.depth;
  if (mass >= capacity)
    root.child("vessel", "")
        .child("mass", "")
        .fail("lightship + all cargo + ballast = " + formatNumber(mass) +
              " kg, but the box hull displaces at most rho L B D = " + formatNumber(capacity) +
              " kg: it would sink");
}

}  // namespace

Scenario readScenarioFromNode(const InputNode& root) {
  if (!root.isMap()) root.fail("a scenario file must be a map of keys (name, vessel, ...)");
  root.checkKeys({"name", "description", "environment", "vessel", "cargo", "tanks", "transfers",
                  "loads", "simulation", "compare", "controllers", "cranes", "moorings",
                  "fenders"});
  Scenario s;
  s.file = root.getFile();
  s.name = readScenarioName(root, s.file);
  if (const auto d = root.optionalChild("description")) s.description = d->asString();
  s.environment = readEnvironment(root.optionalChild("environment"));
  s.vessel = readVessel(root.child("vessel", "vessel: {hull, mass, centre_of_gravity, ...}"));
  s.simulation = readSimulation(root.optionalChild("simulation"));
  s.cargo = readCargoList(root.optionalChild("cargo"), s.vessel.hull);
  s.cranes = readCranes(root.optionalChild("cranes"), s.vessel.hull);
  checkLiftCranes(root.optionalChild("cargo"), s.cargo, s.cranes);
  s.tanks = readTanks(root.optionalChild("tanks"), s.environment.water_density, s.vessel.hull);
  s.transfers = readTransfers(root.optionalChild("transfers"), s.tanks);
  s.loads = readLoads(root.optionalChild("loads"));
  s.compare = readCompare(root.optionalChild("compare"));
  s.moorings = readMoorings(root.optionalChild("moorings"));
  s.fenders = readFenders(root.optionalChild("fenders"), s.moorings);
  const std::optional<InputNode> controllers = root.optionalChild("controllers");
  s.controllers = readControllers(controllers, s.tanks, s.simulation,
                                  signalSourcesOf(s, listControllerNames(controllers)));
  checkBoxHullFloats(root, s);
  return s;
}

Scenario readScenario(const std::string& path) {
  return readScenarioFromNode(InputNode::parseFile(path));
}

Scenario readScenarioFromString(const std::string& text, const std::string& file) {
  return readScenarioFromNode(InputNode::parseString(text, file));
}

}  // namespace shipmotion
