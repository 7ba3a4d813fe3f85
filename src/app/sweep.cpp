#include "src/app/sweep.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <regex>
#include <thread>

#include "src/app/commands.h"
#include "src/output/progress_bar.h"
#include "src/output/run_summary.h"
#include "src/scenario/scenario_reader.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion {

namespace {

struct KeyStep {
  std::string key;  // map key, or empty for a list index
  size_t index = 0;
};

// "cargo[0].load.time" -> cargo, [0], load, time
std::vector<KeyStep> parseKeyPath(const InputNode& where, const std::string& path) {
  static const std::regex part(R"(([A-Za-z_][A-Za-z0-9_]*)((\[[0-9]+\])*))");
  std::vector<KeyStep> steps;
  size_t begin = 0;
  while (begin <= path.size()) {
    const size_t dot = path.find('.', begin);
    const std::string word = path.substr(begin, dot == std::string::npos ? dot : dot - begin);
    std::smatch m;
    if (!std::regex_match(word, m, part))
      where.fail("not a scenario key path (like cargo[0].mass or simulation.duration)");
    steps.push_back({m[1].str(), 0});
    const std::string indices = m[2].str();
    static const std::regex index(R"(\[([0-9]+)\])");
    for (std::sregex_iterator it(indices.begin(), indices.end(), index), end; it != end; ++it)
      steps.push_back({"", std::stoul((*it)[1].str())});
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  return steps;
}

// sets the value at path in root (a deep copy); map keys are created as needed, list
// elements must exist.
void setAtPath(YAML::Node root, const std::vector<KeyStep>& steps, const YAML::Node& value,
               const InputNode& where) {
  YAML::Node node = root;
  for (size_t i = 0; i < steps.size(); ++i) {
    const bool last = i + 1 == steps.size();
    const KeyStep& step = steps[i];
    if (step.key.empty()) {
      if (!node.IsSequence() || step.index >= node.size())
        where.fail("the base scenario has no list element [" + std::to_string(step.index) +
                   "] here");
      if (last) {
        node[step.index] = value;
        return;
      }
      YAML::Node next = node[step.index];
      node.reset(next);
    } else {
      if (node.IsDefined() && !node.IsNull() && !node.IsMap())
        where.fail("the base scenario has no map at '" + step.key + "'s parent");
      if (last) {
        node[step.key] = value;
        return;
      }
      YAML::Node next = node[step.key];
      node.reset(next);
    }
  }
}

std::string cellText(const YAML::Node& value) {
  std::string text;
  if (value.IsScalar()) {
    text = value.Scalar();
  } else {
    YAML::Emitter emitter;
    emitter.SetMapFormat(YAML::Flow);
    emitter.SetSeqFormat(YAML::Flow);
    emitter << value;
    text = emitter.c_str();
  }
  for (char& c : text)
    if (c == ',' || c == '\n' || c == '"') c = c == ',' ? ';' : ' ';
  return text;
}

}  // namespace

size_t getCaseCount(const SweepSpec& spec) {
  size_t n = 1;
  for (const auto& p : spec.parameters) n *= p.values.size();
  return n;
}

Scenario buildSweepCase(const SweepSpec& spec, size_t index, std::vector<std::string>* cells) {
  YAML::Node doc = YAML::Clone(spec.base);
  std::vector<size_t> choice(spec.parameters.size());
  size_t rest = index;
  for (size_t k = spec.parameters.size(); k-- > 0;) {
    choice[k] = rest % spec.parameters[k].values.size();
    rest /= spec.parameters[k].values.size();
  }
  std::string label;
  if (cells) cells->clear();
  for (size_t k = 0; k < spec.parameters.size(); ++k) {
    const SweepParameter& p = spec.parameters[k];
    const InputNode where(YAML::Node(p.key), spec.file, "parameters." + p.key);
    setAtPath(doc, parseKeyPath(where, p.key), p.values[choice[k]], where);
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
  const InputNode root = InputNode::parseFile(path);
  root.requireMap("sweep file {name, base, parameters}");
  root.checkKeys({"name", "base", "parameters", "reports"});
  SweepSpec spec;
  spec.file = path;
  spec.name = std::filesystem::path(path).stem().string();
  if (const auto name = root.optionalChild("name")) spec.name = name->asString();
  const InputNode base = root.child("base", "base scenario file, relative to the sweep file");
  std::filesystem::path base_path(base.asString());
  if (base_path.is_relative())
    base_path = std::filesystem::path(root.getBaseDirectory()) / base_path;
  spec.base_file = base_path.lexically_normal().string();
  if (!std::filesystem::is_regular_file(spec.base_file))
    base.fail("no such file: " + spec.base_file);
  spec.base = InputNode::parseFile(spec.base_file).getYaml();
  if (const auto reports = root.optionalChild("reports")) spec.reports = reports->asBool();

  const InputNode parameters = root.child("parameters", "map of scenario key: [values]");
  parameters.requireMap("map of scenario key: [values]");
  for (auto it = parameters.getYaml().begin(); it != parameters.getYaml().end(); ++it) {
    SweepParameter p;
    p.key = it->first.Scalar();
    const InputNode values(it->second, path, "parameters." + p.key);
    values.requireSequence("list of values for " + p.key);
    values.check(values.size() >= 1, "needs at least one value");
    parseKeyPath(values, p.key);
    for (const auto& duplicate : spec.parameters)
      values.check(duplicate.key != p.key, "parameter given twice");
    for (size_t i = 0; i < values.size(); ++i) {
      p.values.push_back(YAML::Clone(values.element(i).getYaml()));
      p.cells.push_back(cellText(p.values.back()));
    }
    spec.parameters.push_back(std::move(p));
  }
  parameters.check(!spec.parameters.empty(), "needs at least one parameter");
  const size_t count = getCaseCount(spec);
  parameters.check(count <= 100000, "gives " + std::to_string(count) + " cases; at most 100000");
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
  std::vector<std::vector<std::string>> rows(cases.size());
  std::vector<bool> done(cases.size(), false);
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
        row.push_back(i < outcome.summary.size() ? formatNumber(outcome.summary[i]) : "nan");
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
  for (bool d : done)
    if (!d) return kExitInterrupted;
  CsvTable table(getSweepColumns(spec));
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
    const int k = std::stoi(m[1].str()), n = std::stoi(m[2].str());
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
    if (part.getColumns() != columns)
      throw ScenarioError(file + ": its columns differ from this sweep file's");
    for (size_t r = 0; r < part.getRowCount(); ++r) {
      const auto& row = part.getRow(r);
      size_t index = 0;
      try {
        index = std::stoul(row[0]);
      } catch (const std::exception&) {
        index = count;
      }
      if (index >= count || seen[index])
        throw ScenarioError(file + ": case '" + row[0] + "' is out of range or repeated");
      seen[index] = true;
      rows[index] = row;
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
