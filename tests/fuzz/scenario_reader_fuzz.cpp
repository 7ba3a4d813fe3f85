// libFuzzer target for the scenario reader: any byte string must either give a valid
// Scenario or a ScenarioError, never a crash, hang or another exception.
// Built by -DSHIPMOTION_FUZZ=ON with clang; run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "src/scenario/scenario_reader.h"
#include "src/scenario/yaml_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    shipmotion::readScenarioFromString(text, "fuzz.yaml");
  } catch (const shipmotion::ScenarioError&) {
    // bad input, reported as such: the expected outcome for most inputs
  }
  return 0;
}
