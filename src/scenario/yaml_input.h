// Checked access to a YAML document: every value knows its file, line and key path, so a bad
// value is reported as "file:line:column: key.path = value: what is allowed".
#pragma once

#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "src/core/conventions.h"

namespace shipmotion {

// bad user input (scenario or sweep file); the message is complete and self-contained.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(const std::string& message) : std::runtime_error(message) {}
};

// edit distance (insert, delete, substitute, swap of neighbours) between two words.
int editDistance(const std::string& a, const std::string& b);

// the closest candidate within a small edit distance, or "" if none is close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

class InputNode {
 public:
  InputNode(YAML::Node node, std::string file, std::string path);

  // parses a file or text; syntax errors and unreadable files throw ScenarioError with the
  // line and column.
  static InputNode parseFile(const std::string& path);
  static InputNode parseString(const std::string& text, const std::string& file);

  const YAML::Node& getYaml() const { return node_; }
  const std::string& getFile() const { return file_; }
  // key path from the root, e.g. "cargo[1].load.duration"; "" for the root.
  const std::string& getPath() const { return path_; }
  // directory relative file names in the document are resolved against.
  std::string getBaseDirectory() const;
  // "file:line:column" (1-based; line omitted when unknown).
  std::string getLocation() const;
  // the value as written, shortened for messages.
  std::string getValueText() const;

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const;

  // throws "... = value: <problem>".
  [[noreturn]] void fail(const std::string& problem) const;
  // throws unless ok.
  void check(bool ok, const std::string& problem) const {
    if (!ok) fail(problem);
  }

  // require a map whose keys are all in allowed (unknown keys get a "did you mean"), with
  // no key repeated.
  void requireMap(const std::string& what) const;
  void checkKeys(const std::vector<std::string>& allowed) const;
  void requireSequence(const std::string& what) const;

  // required child; missing or empty throws naming the key and what it should hold.
  InputNode child(const std::string& key, const std::string& what) const;
  std::optional<InputNode> optionalChild(const std::string& key) const;
  size_t size() const { return node_.size(); }
  InputNode element(size_t index) const;

  // typed values (plain scalars; quoted strings are not numbers).
  double asDouble() const;  // finite number
  long long asInteger() const;
  bool asBool() const;  // true or false
  std::string asString() const;
  // a sequence of exactly n finite numbers
  std::vector<double> asDoubles(size_t n, const std::string& what) const;
  Vector3 asVector3(const std::string& what) const;
  // one of the allowed words
  std::string asChoice(const std::vector<std::string>& allowed) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  YAML::Mark mark_;  // of the node, or of its parent when the node is missing
};

// the key path "parent.key" ("key" at the root).
std::string joinKeyPath(const std::string& parent, const std::string& key);

}  // namespace shipmotion
