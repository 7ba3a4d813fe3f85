#include "src/scenario/input_checks.h"

#include <cctype>
#include <filesystem>

#include "src/core/output_files.h"

namespace shipmotion::scenario_input {

namespace {

std::string rangeText(const Range& r) {
  std::string lo = r.lo_open ? "> " : ">= ";
  std::string hi = r.hi_open ? "< " : "<= ";
  std::string text;
  if (r.lo != -HUGE_VAL) text += lo + formatNumber(r.lo);
  if (r.hi != HUGE_VAL) text += (text.empty() ? "" : " and ") + hi + formatNumber(r.hi);
  if (!r.unit.empty()) text += " (" + r.unit + ")";
  return text;
}

}  // namespace

double number(const InputNode& node, const std::string& key, const std::string& what) {
  return node.child(key, what).asDouble();
}

double numberOr(const InputNode& node, const std::string& key, double fallback) {
  const auto child = node.optionalChild(key);
  return child ? child->asDouble() : fallback;
}

Range positive(const std::string& unit) { return {0.0, HUGE_VAL, true, false, unit}; }
Range nonNegative(const std::string& unit) { return {0.0, HUGE_VAL, false, false, unit}; }
Range waterDensityRange() { return {500.0, 2000.0, false, false, "kg/m^3"}; }

double checked(const InputNode& node, const Range& r) {
  const double x = node.asDouble();
  const bool ok_lo = r.lo_open ? x > r.lo : x >= r.lo;
  const bool ok_hi = r.hi_open ? x < r.hi : x <= r.hi;
  if (!ok_lo || !ok_hi) node.fail("must be " + rangeText(r));
  return x;
}

double rangedNumber(const InputNode& node, const std::string& key, const Range& r) {
  return checked(node.child(key, rangeText(r)), r);
}

double rangedNumberOr(const InputNode& node, const std::string& key, const Range& r,
                      double fallback) {
  const auto child = node.optionalChild(key);
  return child ? checked(*child, r) : fallback;
}

long long wholeNumber(const InputNode& node, long long lo, long long hi,
                      const std::string& lo_note) {
  const long long n = node.asInteger();
  if (n < lo || n > hi)
    node.fail("must be a whole number from " + std::to_string(lo) + lo_note + " to " +
              std::to_string(hi));
  return n;
}

bool boolOr(const InputNode& node, const std::string& key, bool fallback) {
  const auto child = node.optionalChild(key);
  return child ? child->asBool() : fallback;
}

bool isValidName(const std::string& name) {
  bool ok = !name.empty() && name.size() <= 64;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      ok = false;
  // "." and ".." would name the output folder itself or its parent
  return ok && name != "." && name != "..";
}

void checkName(const InputNode& node, const std::string& name, const std::string& what) {
  if (!isValidName(name))
    node.fail(what +
              " must be 1-64 characters of letters, digits, '_', '-' or '.', and not '.' or '..'");
}

void checkUniqueName(const InputNode& item, const std::string& name, const std::string& what,
                     std::set<std::string>* names) {
  if (!names->insert(name).second)
    item.child("name", "").fail("duplicate " + what + " name (names must be unique)");
}

Vector3 readBoxSize(const InputNode& item) {
  const InputNode size = item.child("size", "[length, width, height] in m");
  const Vector3 out = size.asVector3("[length, width, height] m");
  size.check(out.minCoeff() > 0.0, "sizes must be > 0 (m)");
  return out;
}

std::string resolvePath(const InputNode& node, const std::string& name) {
  std::filesystem::path path(name);
  if (path.is_relative()) path = std::filesystem::path(node.getBaseDirectory()) / path;
  return path.lexically_normal().string();
}

}  // namespace shipmotion::scenario_input
