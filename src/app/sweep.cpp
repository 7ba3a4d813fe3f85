#include "src/app/sweep.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include "src/app/commands.h"
#include "src/core/output_files.h"
#include "src/output/progress_bar.h"
#include "src/output/run_summary.h"
#include "src/scenario/scenario_reader.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion {

namespace {

constexpr const char* kDigestColumn = "sweep_digest";

// "cargo[0].load.time" -> cargo, [0], load, time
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

// the path in one spelling ("cargo[00].mass" -> "cargo[0].mass"), up to step count
std::string pathText(const std::vector<SweepKeyStep>& steps, size_t count) {
  std::string text;
  for (size_t i = 0; i < count && i < steps.size(); ++i)
    text += steps[i].key.empty() ? "[" + steps[i].index_text + "]"
                                 : (text.empty() ? "" : ".") + steps[i].key;
  return text;
}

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

// a file's bytes; unreadable is bad input
std::string readInputText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) InputNode::parseFile(path);  // throws the reader's message for an unreadable file
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string computeDigest(const std::string& sweep_text, const std::string& base_text) {
  uint64_t hash = 14695981039346656037ull;  // FNV-1a 64 offset basis
  const auto add = [&hash](const std::string& bytes) {
    for (const unsigned char c : bytes) {
      hash ^= c;
      hash *= 1099511628211ull;  // FNV-1a 64 prime
    }
  };
  // lengths first, so that no other split of the same bytes gives the same digest
  add(std::to_string(sweep_text.size()) + ":" + std::to_string(base_text.size()) + ":");
  add(sweep_text);
  add(base_text);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

// an output folder name: 1-64 of A-Za-z0-9_-. and not only dots (".", ".." leave out/)
bool isFolderName(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  bool only_dots = true;
  for (const char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
    only_dots = only_dots && c == '.';
  }
  return !only_dots;
}

const char* const kNameRule = "1-64 characters of letters, digits, '_', '-' or '.', not only dots";

std::string readSweepName(const InputNode& root, const std::string& path) {
  if (const auto name = root.optionalChild("name")) {
    const std::string text = name->asString();
    name->check(isFolderName(text),
                std::string("the sweep's results go to out/<name>/: ") + kNameRule);
    return text;
  }
  const std::string stem = std::filesystem::path(path).stem().string();
  if (!isFolderName(stem))
    throw ScenarioError(path + ": the file name's stem '" + stem +
                        "' cannot name the output folder out/<name>/ (" + kNameRule +
                        "): give the sweep a name key");
  return stem;
}

// a number in a shard table's file name; -1 if beyond int
int shardNumber(const std::string& digits) {
  long long n = 0;
  for (const char c : digits) {
    n = n * 10 + (c - '0');
    if (n > 1000000000) return -1;
  }
  return static_cast<int>(n);
}

// the value index of each parameter in case index (the first parameter varies slowest)
std::vector<size_t> caseChoice(const SweepSpec& spec, size_t index) {
  std::vector<size_t> choice(spec.parameters.size());
  size_t rest = index;
  for (size_t k = spec.parameters.size(); k-- > 0;) {
    choice[k] = rest % spec.parameters[k].values.size();
    rest /= spec.parameters[k].values.size();
  }
  return choice;
}

}  // namespace

size_t getCaseCount(const SweepSpec& spec) {
  size_t n = 1;
  for (const auto& p : spec.parameters) {
    const size_t m = p.values.size();
    n = m != 0 && n > SIZE_MAX / m ? SIZE_MAX : n * m;
  }
  return n;
}

Scenario buildSweepCase(const SweepSpec& spec, size_t index, std::vector<std::string>* cells) {
  // everything below is this call's own: the base parsed afresh, the values built from
  // plain data; nothing is shared with another case or thread
  YAML::Node doc = InputNode::parseString(spec.base_text, spec.base_file).getYaml();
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

SweepSpec readSweep(const std::string& path) {
  const std::string sweep_text = readInputText(path);
  const InputNode root = InputNode::parseString(sweep_text, path);
  root.requireMap("sweep file {name, base, parameters}");
  root.checkKeys({"name", "base", "parameters", "reports"});
  SweepSpec spec;
  spec.file = path;
  spec.name = readSweepName(root, path);
  const InputNode base = root.child("base", "base scenario file, relative to the sweep file");
  std::filesystem::path base_path(base.asString());
  if (base_path.is_relative())
    base_path = std::filesystem::path(root.getBaseDirectory()) / base_path;
  spec.base_file = base_path.lexically_normal().string();
  if (!std::filesystem::is_regular_file(spec.base_file))
    base.fail("no such file: " + spec.base_file);
  spec.base_text = readInputText(spec.base_file);
  InputNode::parseString(spec.base_text, spec.base_file);  // a syntax error names the base
  spec.digest = computeDigest(sweep_text, spec.base_text);
  if (const auto reports = root.optionalChild("reports")) spec.reports = reports->asBool();

  const InputNode parameters = root.child("parameters", "map of scenario key: [values]");
  parameters.requireMap("map of scenario key: [values]");
  for (auto it = parameters.getYaml().begin(); it != parameters.getYaml().end(); ++it) {
    SweepParameter p;
    p.key = it->first.Scalar();
    p.location = InputNode(it->first, path, "").getLocation();
    const InputNode values(it->second, path, "parameters." + p.key);
    values.requireSequence("list of values for " + p.key);
    values.check(values.size() >= 1, "needs at least one value");
    p.steps = parseKeyPath(values, p.key);
    for (const auto& other : spec.parameters)
      values.check(pathText(other.steps, other.steps.size()) != pathText(p.steps, p.steps.size()),
                   "parameter given twice (as " + other.key + " too)");
    for (size_t i = 0; i < values.size(); ++i) {
      p.values.push_back(toValue(values.element(i).getYaml()));
      p.cells.push_back(cellText(p.values.back()));
    }
    spec.parameters.push_back(std::move(p));
  }
  parameters.check(!spec.parameters.empty(), "needs at least one parameter");
  const size_t count = getCaseCount(spec);
  parameters.check(count <= kMaxSweepCases,
                   (count == SIZE_MAX ? "gives " + std::to_string(SIZE_MAX) + " or more"
                                      : "gives " + std::to_string(count)) +
                       " cases (the product of the list lengths); allowed: at most " +
                       std::to_string(kMaxSweepCases));
  for (size_t i = 0; i < count; ++i) buildSweepCase(spec, i, nullptr);
  return spec;
}

std::vector<size_t> getShardCases(size_t case_count, int shard, int shards) {
  std::vector<size_t> cases;
  for (size_t i = static_cast<size_t>(shard); i < case_count; i += static_cast<size_t>(shards))
    cases.push_back(i);
  return cases;
}

std::string getSweepTablePath(const std::string& out_dir, int shard, int shards) {
  const std::string name = shards == 1 ? std::string("sweep.csv")
                                       : "sweep.shard-" + std::to_string(shard) + "-of-" +
                                             std::to_string(shards) + ".csv";
  return (std::filesystem::path(out_dir) / name).string();
}

std::vector<std::string> getSweepColumns(const SweepSpec& spec) {
  std::vector<std::string> columns = {"case"};
  for (const auto& p : spec.parameters) columns.push_back(p.key);
  columns.push_back("exit_code");
  for (const auto& c : summaryColumns()) columns.push_back(c);
  return columns;
}

int runSweep(const SweepSpec& spec, const SweepOptions& options) {
  const std::vector<size_t> cases =
      getShardCases(getCaseCount(spec), options.shard, options.shards);
  const bool sharded = options.shards > 1;
  std::vector<std::vector<std::string>> rows(cases.size());
  std::vector<char> done(cases.size(), 0);  // not vector<bool>: threads set neighbours
  std::atomic<size_t> next{0};
  std::atomic<size_t> finished{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::string first_error;
  ProgressBar progress("sweep", static_cast<double>(cases.size()), options.progress);

  auto worker = [&] {
    while (true) {
      if (options.interrupted && options.interrupted->load()) return;
      const size_t k = next.fetch_add(1);
      if (k >= cases.size()) return;
      const size_t index = cases[k];
      std::vector<std::string> cells;
      char case_dir[32];
      std::snprintf(case_dir, sizeof case_dir, "case_%04zu", index);
      RunOptions run;
      run.out_dir = (std::filesystem::path(options.out_dir) / "cases" / case_dir).string();
      run.report = spec.reports;
      run.interrupted = options.interrupted;
      RunOutcome outcome;
      try {
        outcome = runScenario(buildSweepCase(spec, index, &cells), run);
      } catch (const std::exception& e) {
        outcome.exit_code = kExitFailure;
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (first_error.empty()) first_error = std::string(case_dir) + ": " + e.what();
      }
      if (outcome.exit_code == kExitFailure) failed = true;
      std::vector<std::string> row = {std::to_string(index)};
      cells.resize(spec.parameters.size());
      row.insert(row.end(), cells.begin(), cells.end());
      row.push_back(std::to_string(outcome.exit_code));
      const size_t n = summaryColumns().size();
      for (size_t i = 0; i < n; ++i)
        row.push_back(i < outcome.summary.size() ? formatCsvNumber(outcome.summary[i]) : "nan");
      if (sharded) row.push_back(spec.digest);
      rows[k] = std::move(row);
      done[k] = outcome.exit_code != kExitInterrupted;
      progress.update(static_cast<double>(++finished));
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(cases.size())));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  progress.finish();

  if (options.interrupted && options.interrupted->load()) return kExitInterrupted;
  for (const char d : done)
    if (!d) return kExitInterrupted;
  std::vector<std::string> columns = getSweepColumns(spec);
  if (sharded) columns.push_back(kDigestColumn);
  CsvTable table(columns);
  for (auto& row : rows) table.addTextRow(std::move(row));
  table.write(getSweepTablePath(options.out_dir, options.shard, options.shards));
  if (failed) {
    if (!first_error.empty()) std::fprintf(stderr, "shipmotion sweep: %s\n", first_error.c_str());
    return kExitFailure;
  }
  return kExitOk;
}

CsvTable mergeSweepShards(const SweepSpec& spec, const std::string& out_dir) {
  namespace fs = std::filesystem;
  static const std::regex name(R"(sweep\.shard-([0-9]+)-of-([0-9]+)\.csv)");
  std::map<int, std::string> shards;
  int shard_count = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out_dir, ec)) {
    const std::string file = entry.path().filename().string();
    std::smatch m;
    if (!std::regex_match(file, m, name)) continue;
    const int k = shardNumber(m[1].str()), n = shardNumber(m[2].str());
    if (k < 0 || n < 0)
      throw ScenarioError(entry.path().string() + ": not a shard table of this program " +
                          "(shard numbers up to 1000000000); remove it");
    if (shard_count != 0 && n != shard_count)
      throw ScenarioError(out_dir + ": shard tables of different counts (" +
                          std::to_string(shard_count) + " and " + std::to_string(n) +
                          "); remove the stale ones");
    shard_count = n;
    shards[k] = entry.path().string();
  }
  if (ec) throw ScenarioError(out_dir + ": cannot read the directory: " + ec.message());
  if (shard_count == 0)
    throw ScenarioError(out_dir + ": no shard tables sweep.shard-K-of-N.csv to merge");
  for (int k = 0; k < shard_count; ++k)
    if (!shards.count(k))
      throw ScenarioError(out_dir + ": shard " + std::to_string(k) + " of " +
                          std::to_string(shard_count) + " is missing (sweep.shard-" +
                          std::to_string(k) + "-of-" + std::to_string(shard_count) + ".csv)");
  const std::vector<std::string> columns = getSweepColumns(spec);
  std::vector<std::string> shard_columns = columns;
  shard_columns.push_back(kDigestColumn);
  const size_t count = getCaseCount(spec);
  std::vector<std::vector<std::string>> rows(count);
  std::vector<bool> seen(count, false);
  for (const auto& shard : shards) {
    const std::string& file = shard.second;  // C++17 lambdas cannot capture a binding
    CsvTable part = [&] {
      try {
        return CsvTable::parse(readFile(file), file);
      } catch (const std::runtime_error& e) {
        throw ScenarioError(e.what());
      }
    }();
    if (part.getColumns() != shard_columns)
      throw ScenarioError(file + ": its columns differ from this sweep file's" +
                          (part.getColumns() == columns ? " (no sweep_digest column)" : "") +
                          ": rerun this shard");
    for (size_t r = 0; r < part.getRowCount(); ++r) {
      std::vector<std::string> row = part.getRow(r);
      size_t index = 0;
      try {
        index = std::stoul(row[0]);
      } catch (const std::exception&) {
        index = count;
      }
      if (index >= count || seen[index])
        throw ScenarioError(file + ": case '" + row[0] + "' is out of range or repeated");
      if (row.back() != spec.digest)
        throw ScenarioError(file + ": made from another sweep file or base scenario than " +
                            spec.file + " and " + spec.base_file + " are now (" + kDigestColumn +
                            " " + row.back() + ", now " + spec.digest +
                            "); rerun this shard, nothing was merged");
      const std::vector<size_t> choice = caseChoice(spec, index);
      for (size_t k = 0; k < spec.parameters.size(); ++k)
        if (row[1 + k] != spec.parameters[k].cells[choice[k]])
          throw ScenarioError(file + ": case " + row[0] + " has " + spec.parameters[k].key + " = " +
                              row[1 + k] + ", the sweep file " +
                              spec.parameters[k].cells[choice[k]] +
                              "; rerun this shard, nothing was merged");
      row.pop_back();
      seen[index] = true;
      rows[index] = std::move(row);
    }
  }
  for (size_t i = 0; i < count; ++i)
    if (!seen[i])
      throw ScenarioError(out_dir + ": case " + std::to_string(i) + " is in no shard table");
  CsvTable merged(columns);
  for (auto& row : rows) merged.addTextRow(std::move(row));
  merged.write(getSweepTablePath(out_dir, 0, 1));
  return merged;
}

}  // namespace shipmotion
