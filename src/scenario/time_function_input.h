// Time functions in scenario files: a plain number (constant) or
//   {type: constant, value: V}
//   {type: step, time: T, value: V, before: 0}
//   {type: ramp, start: 0, duration: D, from: 0, to: V}
//   {type: sine | cosine, amplitude: A, period: P, phase_deg: 0, mean: 0}
//   {type: table, points: [[t, v], ...]}  or  {type: table, file: F.csv, column: NAME}
//   {type: sum, terms: [f, ...]}
//   {type: scale, factor: K, function: f}
// Times in s; values in the unit of the quantity they give. Table files are relative to
// the scenario file.
#pragma once

#include "src/core/json.h"
#include "src/core/time_function.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion {

// throws ScenarioError naming the key, value and what is allowed.
TimeFunctionPtr readTimeFunction(const InputNode& node);

// the time function as written, as JSON (for echoing the scenario in summary.json).
Json timeFunctionInputToJson(const YAML::Node& node);

}  // namespace shipmotion
