// The scenario's environment section: water, gravity and waves.
#include "src/scenario/section_readers.h"

#include <string>
#include <vector>

#include "src/scenario/input_checks.h"

namespace shipmotion::scenario_input {

namespace {

// the spectrum keys of jonswap and pierson_moskowitz waves
void readSpectrum(const InputNode& node, const std::string& type, WaveSpec* waves) {
  waves->type = type == "jonswap" ? WaveSpec::Type::kJonswap : WaveSpec::Type::kPiersonMoskowitz;
  waves->significant_height = rangedNumber(node, "significant_height", positive("m"));
  waves->peak_period = rangedNumber(node, "peak_period", positive("s"));
  waves->gamma =
      type == "jonswap" ? rangedNumberOr(node, "gamma", {1.0, 10.0, false, false, ""}, 3.3) : 1.0;
  if (const auto c = node.optionalChild("components"))
    waves->components = static_cast<int>(wholeNumber(*c, 1, 10000));
  if (const auto s = node.optionalChild("seed"))
    waves->seed = static_cast<unsigned>(wholeNumber(*s, 0, 4294967295LL));
}

WaveSpec readWaves(const InputNode& node) {
  node.requireMap("wave description");
  WaveSpec waves;
  const std::string type =
      node.child("type", "wave type").asChoice({"none", "regular", "jonswap", "pierson_moskowitz"});
  std::vector<std::string> common = {"type", "heading_deg", "water_depth", "ramp_time"};
  if (type == "none") {
    node.checkKeys({"type"});
    return waves;
  }
  if (type == "regular") {
    common.insert(common.end(), {"amplitude", "period", "phase_deg"});
    node.checkKeys(common);
    waves.type = WaveSpec::Type::kRegular;
    waves.amplitude = rangedNumber(node, "amplitude", nonNegative("m"));
    waves.period = rangedNumber(node, "period", positive("s"));
    waves.phase = degToRad(numberOr(node, "phase_deg", 0.0));
  } else {
    common.insert(common.end(), {"significant_height", "peak_period", "components", "seed"});
    if (type == "jonswap") common.push_back("gamma");
    node.checkKeys(common);
    readSpectrum(node, type, &waves);
  }
  waves.heading =
      degToRad(rangedNumberOr(node, "heading_deg", {-360.0, 360.0, false, false, "deg"}, 180.0));
  waves.water_depth = rangedNumberOr(node, "water_depth", nonNegative("m; 0 = deep water"), 0.0);
  waves.ramp_time = rangedNumberOr(node, "ramp_time", nonNegative("s"), 0.0);
  return waves;
}

}  // namespace

EnvironmentSpec readEnvironment(const std::optional<InputNode>& node) {
  EnvironmentSpec env;
  if (!node) return env;
  node->requireMap("environment");
  node->checkKeys({"water_density", "gravity", "waves"});
  env.water_density =
      rangedNumberOr(*node, "water_density", waterDensityRange(), kDefaultWaterDensity);
  env.gravity =
      rangedNumberOr(*node, "gravity", {0.0, 30.0, true, false, "m/s^2"}, kDefaultGravity);
  if (const auto waves = node->optionalChild("waves")) env.waves = readWaves(*waves);
  return env;
}

}  // namespace shipmotion::scenario_input
