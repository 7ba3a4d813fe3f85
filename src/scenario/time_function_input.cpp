#include "src/scenario/time_function_input.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "src/core/json.h"
#include "src/core/output_files.h"

namespace shipmotion {

namespace {

constexpr double kMinLoadPeriod = 1e-3;  // s, shortest sine or cosine period of a load

// calls a time-function factory, turning its std::invalid_argument into a located error.
template <typename Make>
TimeFunctionPtr located(const InputNode& node, Make make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
}

double optionalNumber(const InputNode& node, const std::string& key, double fallback) {
  const auto child = node.optionalChild(key);
  return child ? child->asDouble() : fallback;
}

double requiredNumber(const InputNode& node, const std::string& key, const std::string& what) {
  return node.child(key, what).asDouble();
}

}  // namespace

TimeFunctionPtr readTimeFunction(const InputNode& node) {
  if (node.isScalar()) {
    const double value = node.asDouble();
    return makeConstant(value);
  }
  if (!node.isMap())
    node.fail(
        "expected a number or a time function {type: constant|step|ramp|sine|cosine|"
        "table|sum|scale, ...}");
  const std::string type =
      node.child("type", "time function type")
          .asChoice({"constant", "step", "ramp", "sine", "cosine", "table", "sum", "scale"});
  if (type == "constant") {
    node.checkKeys({"type", "value"});
    return makeConstant(requiredNumber(node, "value", "the constant value"));
  }
  if (type == "step") {
    node.checkKeys({"type", "time", "value", "before"});
    const InputNode time = node.child("time", "step time in s");
    const double t = time.asDouble();
    const double value = requiredNumber(node, "value", "value from the step time on");
    const double before = optionalNumber(node, "before", 0.0);
    return located(time, [&] { return makeStep(t, value, before); });
  }
  if (type == "ramp") {
    node.checkKeys({"type", "start", "duration", "from", "to"});
    const double start = optionalNumber(node, "start", 0.0);
    const InputNode duration_node = node.child("duration", "ramp duration in s, >= 0");
    const double duration = duration_node.asDouble();
    duration_node.check(duration >= 0.0, "must be >= 0 (ramp duration in s)");
    const double from = optionalNumber(node, "from", 0.0);
    const double to = requiredNumber(node, "to", "value at the end of the ramp");
    return located(duration_node, [&] { return makeRamp(start, duration, from, to); });
  }
  if (type == "sine" || type == "cosine") {
    node.checkKeys({"type", "amplitude", "period", "phase_deg", "mean"});
    const double amplitude = requiredNumber(node, "amplitude", "amplitude");
    const InputNode period_node = node.child("period", "period in s, > 0");
    const double period = period_node.asDouble();
    // a shorter period is aliased to nothing by the integrator's steps and excites no
    // rigid-body motion (ship natural periods are seconds)
    period_node.check(period >= kMinLoadPeriod,
                      "must be >= " + formatNumber(kMinLoadPeriod) +
                          " s (a faster load is aliased by the integrator's steps)");
    const double phase = degToRad(optionalNumber(node, "phase_deg", 0.0));
    const double mean = optionalNumber(node, "mean", 0.0);
    return located(period_node, [&] {
      return type == "sine" ? makeSine(amplitude, period, phase, mean)
                            : makeCosine(amplitude, period, phase, mean);
    });
  }
  if (type == "table") {
    node.checkKeys({"type", "points", "file", "column"});
    const bool has_points = node.has("points"), has_file = node.has("file");
    if (has_points == has_file)
      node.fail("a table needs exactly one of 'points: [[t, v], ...]' or 'file: NAME.csv'");
    if (has_points) {
      node.check(!node.has("column"), "'column' only goes with 'file'");
      const InputNode points = node.child("points", "[[t, v], ...]");
      points.requireSequence("[[time s, value], ...]");
      points.check(points.size() >= 1, "needs at least one point");
      std::vector<std::pair<double, double>> table;
      for (size_t i = 0; i < points.size(); ++i) {
        const auto p = points.element(i).asDoubles(2, "[time s, value]");
        if (i > 0 && !(p[0] > table.back().first))
          points.element(i).fail("times must be strictly increasing");
        table.emplace_back(p[0], p[1]);
      }
      return located(points, [&] { return makeTable(table); });
    }
    const InputNode file = node.child("file", "CSV file name, relative to the scenario file");
    std::filesystem::path path(file.asString());
    if (path.is_relative()) path = std::filesystem::path(node.getBaseDirectory()) / path;
    if (!std::filesystem::is_regular_file(path)) file.fail("no such file: " + path.string());
    const std::string column = node.has("column") ? node.child("column", "").asString() : "";
    return located(file, [&] { return makeTableFromCsv(path.string(), column); });
  }
  if (type == "sum") {
    node.checkKeys({"type", "terms"});
    const InputNode terms = node.child("terms", "list of time functions");
    terms.requireSequence("list of time functions");
    std::vector<TimeFunctionPtr> parts;
    for (size_t i = 0; i < terms.size(); ++i) parts.push_back(readTimeFunction(terms.element(i)));
    return makeSum(std::move(parts));
  }
  node.checkKeys({"type", "factor", "function"});
  const double factor = requiredNumber(node, "factor", "scale factor");
  return makeScaled(factor, readTimeFunction(node.child("function", "a time function")));
}

Json timeFunctionInputToJson(const YAML::Node& node) {
  if (node.IsMap()) {
    Json out = Json::object();
    for (auto it = node.begin(); it != node.end(); ++it)
      out[it->first.Scalar()] = timeFunctionInputToJson(it->second);
    return out;
  }
  if (node.IsSequence()) {
    Json out = Json::array();
    for (auto it = node.begin(); it != node.end(); ++it)
      out.push_back(timeFunctionInputToJson(*it));
    return out;
  }
  if (!node.IsScalar()) return Json();
  const std::string& text = node.Scalar();
  if (node.Tag() != "!") {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (!text.empty() && end == text.c_str() + text.size()) return value;
  }
  return text;
}

}  // namespace shipmotion
