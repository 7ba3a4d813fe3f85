#include "src/app/sweep_cases.h"

#include <algorithm>
#include <cstdint>
#include <regex>

#include "src/scenario/scenario_reader.h"

namespace shipmotion {

namespace {

[[noreturn]] void failAt(const SweepParameter& p, const std::string& problem) {
  throw ScenarioError(p.location + ": parameters." + p.key + ": " + problem);
}

// sets the value at the parameter's path in root; map keys are created as needed, list
// elements must exist. value is a node of its own (its memory is merged into root's).
void setAtPath(YAML::Node root, const SweepParameter& p, const YAML::Node& value) {
  YAML::Node node = root;
  for (size_t i = 0; i < p.steps.size(); ++i) {
    const bool last = i + 1 == p.steps.size();
    const SweepKeyStep& step = p.steps[i];
    if (step.key.empty()) {
      const std::string list = pathText(p.steps, i);
      if (!node.IsSequence())
        failAt(p, "the base scenario has no list at '" + list + "'; allowed: a path to an " +
                      "existing element of a list of the base scenario");
      if (step.index >= node.size())
        failAt(p, "the base scenario has no element [" + step.index_text + "] in '" + list +
                      "'; allowed: " +
                      (node.size() == 0 ? std::string("none (the list is empty)")
                                        : "0 .. " + std::to_string(node.size() - 1) + " (" +
                                              std::to_string(node.size()) +
                                              (node.size() == 1 ? " element)" : " elements)")));
      if (last) {
        node[step.index] = value;
        return;
      }
      YAML::Node next = node[step.index];
      node.reset(next);
    } else {
      if (node.IsDefined() && !node.IsNull() && !node.IsMap())
        failAt(p, "the base scenario has no map at '" + pathText(p.steps, i) + "'");
      if (last) {
        node[step.key] = value;
        return;
      }
      YAML::Node next = node[step.key];
      node.reset(next);
    }
  }
}

// a new node (in memory of its own) from the plain data
YAML::Node toNode(const SweepValue& v) {
  switch (v.kind) {
    case SweepValue::Kind::kScalar: {
      YAML::Node node(v.scalar);
      node.SetTag(v.tag);
      return node;
    }
    case SweepValue::Kind::kSequence: {
      YAML::Node node(YAML::NodeType::Sequence);
      for (const auto& item : v.items) node.push_back(toNode(item));
      return node;
    }
    case SweepValue::Kind::kMap: {
      YAML::Node node(YAML::NodeType::Map);
      for (const auto& pair : v.map) node.force_insert(toNode(pair.first), toNode(pair.second));
      return node;
    }
    default: return YAML::Node(YAML::NodeType::Null);
  }
}

}  // namespace

std::vector<SweepKeyStep> parseKeyPath(const InputNode& where, const std::string& path) {
  static const std::regex part(R"(([A-Za-z_][A-Za-z0-9_]*)((\[[0-9]+\])*))");
  static const std::regex index(R"(\[([0-9]+)\])");
  std::vector<SweepKeyStep> steps;
  size_t begin = 0;
  while (begin <= path.size()) {
    const size_t dot = path.find('.', begin);
    const std::string word = path.substr(begin, dot == std::string::npos ? dot : dot - begin);
    std::smatch m;
    if (!std::regex_match(word, m, part))
      where.fail("not a scenario key path (like cargo[0].mass or simulation.duration)");
    steps.push_back({m[1].str(), 0, ""});
    const std::string indices = m[2].str();
    for (std::sregex_iterator it(indices.begin(), indices.end(), index), end; it != end; ++it) {
      SweepKeyStep step;
      step.index_text = (*it)[1].str();
      step.index_text.erase(
          0, std::min(step.index_text.find_first_not_of('0'), step.index_text.size() - 1));
      // an index beyond size_t is beyond every list: SIZE_MAX fails the element check
      for (char c : step.index_text) {
        const size_t digit = static_cast<size_t>(c - '0');
        step.index = step.index > (SIZE_MAX - digit) / 10 ? SIZE_MAX : step.index * 10 + digit;
      }
      steps.push_back(std::move(step));
    }
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  return steps;
}

std::string pathText(const std::vector<SweepKeyStep>& steps, size_t count) {
  std::string text;
  for (size_t i = 0; i < count && i < steps.size(); ++i)
    text += steps[i].key.empty() ? "[" + steps[i].index_text + "]"
                                 : (text.empty() ? "" : ".") + steps[i].key;
  return text;
}

SweepValue toValue(const YAML::Node& node) {
  SweepValue v;
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      v.kind = SweepValue::Kind::kScalar;
      v.scalar = node.Scalar();
      v.tag = node.Tag();
      break;
    case YAML::NodeType::Sequence:
      v.kind = SweepValue::Kind::kSequence;
      for (const auto& item : node) v.items.push_back(toValue(item));
      break;
    case YAML::NodeType::Map:
      v.kind = SweepValue::Kind::kMap;
      for (const auto& pair : node) v.map.emplace_back(toValue(pair.first), toValue(pair.second));
      break;
    default: break;
  }
  return v;
}

std::string cellText(const SweepValue& value) {
  std::string text;
  if (value.kind == SweepValue::Kind::kScalar) {
    text = value.scalar;
  } else {
    YAML::Emitter emitter;
    emitter.SetMapFormat(YAML::Flow);
    emitter.SetSeqFormat(YAML::Flow);
    emitter << toNode(value);
    text = emitter.c_str();
  }
  for (char& c : text)
    if (c == ',' || c == '\n' || c == '"') c = c == ',' ? ';' : ' ';
  return text;
}

std::vector<size_t> caseChoice(const SweepSpec& spec, size_t index) {
  std::vector<size_t> choice(spec.parameters.size());
  size_t rest = index;
  for (size_t k = spec.parameters.size(); k-- > 0;) {
    choice[k] = rest % spec.parameters[k].values.size();
    rest /= spec.parameters[k].values.size();
  }
  return choice;
}

size_t getCaseCount(const SweepSpec& spec) {
  size_t n = 1;
  for (const auto& p : spec.parameters) {
    const size_t m = p.values.size();
    n = m != 0 && n > SIZE_MAX / m ? SIZE_MAX : n * m;
  }
  return n;
}

namespace {

// the case of index from doc, a document of the base of its own (its nodes are changed)
Scenario readCase(const SweepSpec& spec, YAML::Node doc, size_t index,
                  std::vector<std::string>* cells) {
  const std::vector<size_t> choice = caseChoice(spec, index);
  std::string label;
  if (cells) cells->clear();
  for (size_t k = 0; k < spec.parameters.size(); ++k) {
    const SweepParameter& p = spec.parameters[k];
    setAtPath(doc, p, toNode(p.values[choice[k]]));
    if (cells) cells->push_back(p.cells[choice[k]]);
    label += (k ? ", " : "") + p.key + " = " + p.cells[choice[k]];
  }
  try {
    return readScenarioFromNode(InputNode(doc, spec.base_file, ""));
  } catch (const ScenarioError& e) {
    throw ScenarioError(spec.file + ": case " + std::to_string(index) + " (" + label +
                        ") is not a valid scenario: " + e.what());
  }
}

}  // namespace

Scenario buildSweepCase(const SweepSpec& spec, size_t index, std::vector<std::string>* cells) {
  // everything below is this call's own: the base parsed afresh, the values built from
  // plain data; nothing is shared with another case or thread
  return readCase(spec, InputNode::parseString(spec.base_text, spec.base_file).getYaml(), index,
                  cells);
}

SweepCaseBuilder::SweepCaseBuilder(const SweepSpec& spec)
    : spec_(spec), base_(InputNode::parseString(spec.base_text, spec.base_file).getYaml()) {}

Scenario SweepCaseBuilder::build(size_t index, std::vector<std::string>* cells) const {
  try {
    return readCase(spec_, YAML::Clone(base_), index, cells);
  } catch (const std::exception&) {
    // a copy has no line numbers: the message comes from the base's text, as written
    return buildSweepCase(spec_, index, cells);
  }
}

}  // namespace shipmotion
