#include "src/scenario/yaml_input.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace shipmotion {

int editDistance(const std::string& a, const std::string& b) {
  // optimal string alignment distance
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_distance = 0;
  const int limit = std::max(2, static_cast<int>(word.size()) / 3);
  for (const auto& candidate : candidates) {
    int distance = editDistance(word, candidate);
    // a word that starts the candidate ("heeling" for "heeling_moment") is close too
    if (word.size() >= 3 && candidate.compare(0, word.size(), word) == 0)
      distance = std::min(distance, limit);
    if (distance <= limit && (best.empty() || distance < best_distance)) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string joinKeyPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

namespace {

std::string joinWords(const std::vector<std::string>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) out += (i ? ", " : "") + words[i];
  return out;
}

std::string locationText(const std::string& file, const YAML::Mark& mark) {
  std::string out = file.empty() ? "<input>" : file;
  if (!mark.is_null() && mark.line >= 0)
    out += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  return out;
}

InputNode parseText(const std::string& text, const std::string& file) {
  try {
    return InputNode(YAML::Load(text), file, "");
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(locationText(file, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

}  // namespace

InputNode::InputNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_.IsDefined()) mark_ = node_.Mark();
}

InputNode InputNode::parseFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const bool exists = std::filesystem::exists(path);
    throw ScenarioError(
        path + ": cannot read the file (" +
        (exists ? std::string("permission denied or not a file") : std::string("no such file")) +
        ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseText(text.str(), path);
}

InputNode InputNode::parseString(const std::string& text, const std::string& file) {
  return parseText(text, file);
}

std::string InputNode::getBaseDirectory() const {
  const std::filesystem::path parent = std::filesystem::path(file_).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

std::string InputNode::getLocation() const { return locationText(file_, mark_); }

std::string InputNode::getValueText() const {
  if (!node_.IsDefined() || node_.IsNull()) return "(empty)";
  std::string text;
  if (node_.IsScalar()) {
    text = node_.Scalar();
    if (node_.Tag() == "!") text = "\"" + text + "\"";
  } else {
    YAML::Emitter emitter;
    emitter.SetMapFormat(YAML::Flow);
    emitter.SetSeqFormat(YAML::Flow);
    emitter << node_;
    text = emitter.c_str();
  }
  if (text.size() > 80) text = text.substr(0, 77) + "...";
  return text;
}

bool InputNode::has(const std::string& key) const {
  if (!node_.IsMap()) return false;
  const YAML::Node& node = node_;
  return static_cast<bool>(node[key]);
}

void InputNode::fail(const std::string& problem) const {
  const std::string key = path_.empty() ? "(top level)" : path_;
  throw ScenarioError(getLocation() + ": " + key + " = " + getValueText() + ": " + problem);
}

void InputNode::requireMap(const std::string& what) const {
  if (!node_.IsMap()) fail("expected a map {key: value, ...} (" + what + ")");
}

void InputNode::checkKeys(const std::vector<std::string>& allowed) const {
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YAML::Mark key_mark = it->first.Mark();
    if (!it->first.IsScalar())
      throw ScenarioError(locationText(file_, key_mark) + ": " +
                          (path_.empty() ? std::string("(top level)") : path_) +
                          ": a key must be a plain word");
    const std::string key = it->first.Scalar();
    const std::string full = joinKeyPath(path_, key);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      const std::string suggestion = closestMatch(key, allowed);
      throw ScenarioError(locationText(file_, key_mark) + ": " + full + ": unknown key" +
                          (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?") +
                          " (allowed here: " + joinWords(allowed) + ")");
    }
    if (!seen.insert(key).second)
      throw ScenarioError(locationText(file_, key_mark) + ": " + full +
                          ": key given twice (each key at most once)");
  }
}

void InputNode::requireSequence(const std::string& what) const {
  if (!node_.IsSequence()) fail("expected a list [...] (" + what + ")");
}

InputNode InputNode::child(const std::string& key, const std::string& what) const {
  auto found = optionalChild(key);
  if (!found) {
    const std::string where = path_.empty() ? std::string("(top level)") : path_;
    throw ScenarioError(getLocation() + ": " + where + ": missing required key '" + key + "' (" +
                        what + ")");
  }
  if (found->node_.IsNull()) found->fail("empty value; expected " + what);
  return *found;
}

std::optional<InputNode> InputNode::optionalChild(const std::string& key) const {
  if (!node_.IsMap()) return std::nullopt;
  const YAML::Node& node = node_;
  YAML::Node value = node[key];
  if (!value) return std::nullopt;
  InputNode out(value, file_, joinKeyPath(path_, key));
  if (out.mark_.is_null()) out.mark_ = mark_;
  return out;
}

InputNode InputNode::element(size_t index) const {
  const YAML::Node& node = node_;
  InputNode out(node[index], file_, path_ + "[" + std::to_string(index) + "]");
  if (out.mark_.is_null()) out.mark_ = mark_;
  return out;
}

double InputNode::asDouble() const {
  if (!node_.IsScalar() || node_.Tag() == "!") fail("expected a number");
  const std::string& text = node_.Scalar();
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    fail("expected a finite number");
  // strtod takes hex and "inf"/"nan" spellings; YAML readers should not
  for (char c : text)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' ||
          c == '+' || c == '-'))
      fail("expected a decimal number");
  return value;
}

long long InputNode::asInteger() const {
  if (!node_.IsScalar() || node_.Tag() == "!") fail("expected a whole number");
  const std::string& text = node_.Scalar();
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    fail("expected a whole number");
  return value;
}

bool InputNode::asBool() const {
  if (node_.IsScalar() && node_.Tag() != "!") {
    if (node_.Scalar() == "true") return true;
    if (node_.Scalar() == "false") return false;
  }
  fail("expected true or false");
}

std::string InputNode::asString() const {
  if (!node_.IsScalar()) fail("expected a text value");
  return node_.Scalar();
}

std::vector<double> InputNode::asDoubles(size_t n, const std::string& what) const {
  if (!node_.IsSequence() || node_.size() != n)
    fail("expected a list of " + std::to_string(n) + " numbers (" + what + ")");
  std::vector<double> out;
  for (size_t i = 0; i < n; ++i) out.push_back(element(i).asDouble());
  return out;
}

Vector3 InputNode::asVector3(const std::string& what) const {
  const auto v = asDoubles(3, what);
  return {v[0], v[1], v[2]};
}

std::string InputNode::asChoice(const std::vector<std::string>& allowed) const {
  if (!node_.IsScalar()) fail("expected one of: " + joinWords(allowed));
  const std::string word = node_.Scalar();
  if (std::find(allowed.begin(), allowed.end(), word) != allowed.end()) return word;
  const std::string suggestion = closestMatch(word, allowed);
  fail((suggestion.empty() ? std::string() : "did you mean '" + suggestion + "'? ") +
       "allowed: " + joinWords(allowed));
}

}  // namespace shipmotion
