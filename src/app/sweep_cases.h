// The parameter grid of a sweep (src/app/sweep.h): scenario key paths, parameter values as
// plain data, and the case of an index (the first parameter varies slowest). Shared by the
// sweep's reader, runner and table; not an interface outside src/app/sweep*.
#pragma once

#include <string>
#include <vector>

#include "src/app/sweep.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion {

// "cargo[0].load.time" -> cargo, [0], load, time; a path that is not one fails at where
std::vector<SweepKeyStep> parseKeyPath(const InputNode& where, const std::string& path);

// the path in one spelling ("cargo[00].mass" -> "cargo[0].mass"), up to step count
std::string pathText(const std::vector<SweepKeyStep>& steps, size_t count);

// a copy of a YAML value as plain data
SweepValue toValue(const YAML::Node& node);

// the value as a table cell: scalars as written, lists and maps in flow style; ',' -> ';'
std::string cellText(const SweepValue& value);

// the value index of each parameter in case index (the first parameter varies slowest)
std::vector<size_t> caseChoice(const SweepSpec& spec, size_t index);

// builds the cases of one sweep on one thread (one builder per thread: not shared): the
// base scenario parsed once, each case from a copy of it (a document of its own), which costs
// a fraction of parsing the base's text again. A case that is not valid is built again by
// buildSweepCase, whose message names the base's lines (a copy has none). The scenario is
// buildSweepCase's.
class SweepCaseBuilder {
 public:
  explicit SweepCaseBuilder(const SweepSpec& spec);
  Scenario build(size_t index, std::vector<std::string>* cells) const;

 private:
  const SweepSpec& spec_;
  YAML::Node base_;
};

}  // namespace shipmotion
