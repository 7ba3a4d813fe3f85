// Test helpers of the scenario reader's tests: a small valid scenario to edit, a text
// edit, and the message of the ScenarioError that reading (or reading and building) a text
// throws.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"

namespace shipmotion::testing {

// a small valid scenario that the bad-input and hull-form cases edit: two cargo items on the
// 100 x 20 x 10 m box
inline const char* const kReaderBase = R"(name: base
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
cargo:
  - name: c1
    mass: 50000.0
    size: [12.2, 2.44, 2.59]
    centre_of_gravity: [10.0, 5.0, 11.3]
    load: {time: 10.0, duration: 20.0}
  - name: c2
    mass: 50000.0
    size: [12.2, 2.44, 2.59]
    centre_of_gravity: [-10.0, 5.0, 11.3]
    load: {time: 40.0, duration: 20.0}
simulation:
  duration: 100.0
)";

// text with the first from replaced by to (a failure if from is not in it)
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// the message of the ScenarioError that reading yaml (as case.yaml) throws, "(no error)" if none
inline std::string readerErrorOf(const std::string& yaml) {
  try {
    readScenarioFromString(yaml, "case.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

// the same for reading and building the model, whose checks (lift_model.cpp,
// mooring_model.cpp) need the whole vessel
inline std::string modelErrorOf(const std::string& yaml) {
  try {
    buildScenarioModel(readScenarioFromString(yaml, "case.yaml"));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace shipmotion::testing
