// The scenario file (YAML) -> Scenario: every key checked, degrees turned into radians,
// defaults filled. The key reference is the README, section "Scenario files".
#pragma once

#include <string>

#include "src/core/json.h"
#include "src/scenario/scenario.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion {

// reads and validates a scenario file; throws ScenarioError ("file:line:column: key.path =
// value: what is allowed") on any bad input, including a missing file.
Scenario readScenario(const std::string& path);

// the same from text; file names the text in messages and is the base of relative file
// names (tables, STL hulls).
Scenario readScenarioFromString(const std::string& text, const std::string& file = "<string>");

// the same from a parsed document (sweeps edit the document before reading it).
Scenario readScenarioFromNode(const InputNode& root);

// the scenario with its defaults filled, in the file's units and key names (degrees), for
// summary.json.
Json scenarioToJson(const Scenario& scenario);

}  // namespace shipmotion
