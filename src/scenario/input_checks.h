// Checked numbers, names and file names shared by the scenario file's section readers
// (private to src/scenario/). A bad value fails through InputNode::fail, so every message
// reads "file:line:column: key.path = value: what is allowed".
#pragma once

#include <cmath>
#include <set>
#include <string>

#include "src/core/conventions.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion::scenario_input {

// required number; what says what the key holds when it is missing.
double number(const InputNode& node, const std::string& key, const std::string& what);
// optional number, fallback when the key is missing.
double numberOr(const InputNode& node, const std::string& key, double fallback);

// a number with a range check: lo < x (or lo <= x) and x <= hi (or x < hi)
struct Range {
  double lo = -HUGE_VAL;
  double hi = HUGE_VAL;
  bool lo_open = false;
  bool hi_open = false;
  std::string unit;
};

Range positive(const std::string& unit);
Range nonNegative(const std::string& unit);
// sea water and tank contents: 500 to 2000 kg/m^3
Range waterDensityRange();

// the node's number, failing with "must be <range>" outside r.
double checked(const InputNode& node, const Range& r);
// required number in r; the message for a missing key names the range.
double rangedNumber(const InputNode& node, const std::string& key, const Range& r);
// optional number in r, fallback when the key is missing.
double rangedNumberOr(const InputNode& node, const std::string& key, const Range& r,
                      double fallback);

// whole number from lo to hi; lo_note follows lo in the message (" (default)").
long long wholeNumber(const InputNode& node, long long lo, long long hi,
                      const std::string& lo_note = "");

// optional true or false, fallback when the key is missing.
bool boolOr(const InputNode& node, const std::string& key, bool fallback);

// names used in column and directory names: 1-64 of A-Za-z0-9_-. and not "." or ".." (which
// would leave the output folder)
bool isValidName(const std::string& name);
void checkName(const InputNode& node, const std::string& name, const std::string& what);
// fails at the list item's name unless name is new to names (what: "cargo", "tank", ...);
// adds it.
void checkUniqueName(const InputNode& item, const std::string& name, const std::string& what,
                     std::set<std::string>* names);

// the item's required size: [length, width, height] in m, each > 0 (cargo blocks, tanks)
Vector3 readBoxSize(const InputNode& item);

// a file name in the document, relative to the scenario file's directory.
std::string resolvePath(const InputNode& node, const std::string& name);

}  // namespace shipmotion::scenario_input
