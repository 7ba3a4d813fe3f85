// The scenario's loads section: external moments, forces, wind and thrust.
#include "src/scenario/section_readers.h"

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "src/core/time_function.h"
#include "src/scenario/input_checks.h"
#include "src/scenario/time_function_input.h"

namespace shipmotion::scenario_input {

namespace {

bool isDirected(LoadSpec::Type type) {
  return type == LoadSpec::Type::kForce || type == LoadSpec::Type::kMoment ||
         type == LoadSpec::Type::kThrust;
}

// the keys a load of this type may have
std::vector<std::string> loadKeys(LoadSpec::Type type) {
  std::vector<std::string> keys = {"type", "name", "value"};
  if (isDirected(type)) keys.insert(keys.end(), {"direction", "frame"});
  if (type == LoadSpec::Type::kForce || type == LoadSpec::Type::kThrust) keys.push_back("point");
  if (type == LoadSpec::Type::kWind)
    keys.insert(keys.end(), {"wind_speed", "lateral_area", "lever"});
  return keys;
}

// the value's time function, and the value as written for echoes
void readLoadValue(const InputNode& value, LoadSpec* load) {
  load->value = readTimeFunction(value);
  load->value_input = dumpJsonLine(timeFunctionInputToJson(value.getYaml()));
}

// wind: speed, area and lever; the value is an optional gust factor, 1 by default
void readWind(const InputNode& node, LoadSpec* load) {
  load->wind_speed = rangedNumber(node, "wind_speed", nonNegative("m/s"));
  load->lateral_area = rangedNumber(node, "lateral_area", positive("m^2"));
  load->lever = number(node, "lever", "m, centre of the lateral area above half draft");
  if (const auto value = node.optionalChild("value")) {
    readLoadValue(*value, load);
  } else {
    load->value = makeConstant(1.0);
    load->value_input = "1";
  }
}

// forces, moments and thrust: direction (thrust: x_B by default), frame and point
void readDirection(const InputNode& node, LoadSpec* load) {
  if (load->type == LoadSpec::Type::kThrust) load->direction = Vector3::UnitX();
  if (const auto d = node.optionalChild("direction")) {
    const Vector3 direction = d->asVector3("unit vector [x, y, z]");
    d->check(direction.norm() > 1e-12, "must not be the zero vector");
    load->direction = direction.normalized();
  } else if (load->type != LoadSpec::Type::kThrust) {
    node.child("direction", "[x, y, z], normalised by the reader");
  }
  if (const auto f = node.optionalChild("frame"))
    load->world_frame = f->asChoice({"body", "world"}) == "world";
  if (const auto p = node.optionalChild("point")) load->point = p->asVector3("[x, y, z] m in B");
}

LoadSpec readLoad(const InputNode& node) {
  node.requireMap("load {type: ..., value: ...}");
  std::vector<std::string> words;
  for (const auto& t : kLoadTypes) words.push_back(t.word);
  const std::string word = node.child("type", "load type").asChoice(words);
  LoadSpec load;
  for (const auto& t : kLoadTypes)
    if (word == t.word) load.type = t.type;
  node.checkKeys(loadKeys(load.type));
  load.name = word;
  if (const auto name = node.optionalChild("name")) {
    load.name = name->asString();
    checkName(*name, load.name, "a load name");
  }
  if (load.type == LoadSpec::Type::kWind)
    readWind(node, &load);
  else
    readLoadValue(node.child("value", "a number or a time function"), &load);
  if (isDirected(load.type)) readDirection(node, &load);
  return load;
}

}  // namespace

std::vector<LoadSpec> readLoads(const std::optional<InputNode>& node) {
  std::vector<LoadSpec> loads;
  if (!node) return loads;
  node->requireSequence("list of loads");
  std::set<std::string> names;
  for (size_t i = 0; i < node->size(); ++i) {
    const InputNode item = node->element(i);
    LoadSpec load = readLoad(item);
    if (item.has("name")) {
      checkUniqueName(item, load.name, "load", &names);
    } else if (!names.insert(load.name).second) {
      // unnamed loads of the same type are numbered
      int k = 2;
      while (names.count(load.name + "_" + std::to_string(k))) ++k;
      load.name += "_" + std::to_string(k);
      names.insert(load.name);
    }
    loads.push_back(std::move(load));
  }
  return loads;
}

}  // namespace shipmotion::scenario_input
