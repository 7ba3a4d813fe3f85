#include "src/app/sweep.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "src/app/commands.h"
#include "src/app/sweep_cases.h"
#include "src/app/sweep_table.h"
#include "src/core/output_files.h"
#include "src/output/progress_bar.h"
#include "src/output/run_summary.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion {

namespace {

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

// work(builder, k) for k = 0 .. count - 1 on up to jobs threads (this one among them), each
// thread with a case builder of its own, taking the next k until none is left or work
// returns false; work does not throw
template <typename Work>
void forEachCase(const SweepSpec& spec, size_t count, int jobs, Work work) {
  std::atomic<size_t> next{0};
  const auto worker = [&] {
    const SweepCaseBuilder builder(spec);
    for (size_t k = next++; k < count; k = next++)
      if (!work(builder, k)) return;
  };
  const size_t threads_wanted = std::min(count, static_cast<size_t>(std::max(1, jobs)));
  std::vector<std::thread> threads;
  for (size_t j = 1; j < threads_wanted; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
}

// every case a valid scenario, checked on jobs threads; throws the error of the first
// invalid case by index, as one thread checking them in order would
void checkCases(const SweepSpec& spec, size_t count, int jobs) {
  std::atomic<size_t> first_bad{SIZE_MAX};
  std::exception_ptr error;
  std::mutex error_mutex;
  forEachCase(spec, count, jobs, [&](const SweepCaseBuilder& builder, size_t k) {
    if (k > first_bad) return false;  // only later cases are left to this thread
    try {
      builder.build(k, nullptr);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (k < first_bad) {
        first_bad = k;
        error = std::current_exception();
      }
    }
    return true;
  });
  if (error) std::rethrow_exception(error);
}

}  // namespace

SweepSpec readSweep(const std::string& path, int jobs) {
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
  checkCases(spec, count, jobs);
  return spec;
}

std::vector<size_t> getShardCases(size_t case_count, int shard, int shards) {
  std::vector<size_t> cases;
  for (size_t i = static_cast<size_t>(shard); i < case_count; i += static_cast<size_t>(shards))
    cases.push_back(i);
  return cases;
}

int runSweep(const SweepSpec& spec, const SweepOptions& options) {
  const std::vector<size_t> cases =
      getShardCases(getCaseCount(spec), options.shard, options.shards);
  const bool sharded = options.shards > 1;
  std::vector<std::vector<std::string>> rows(cases.size());
  std::vector<char> done(cases.size(), 0);  // not vector<bool>: threads set neighbours
  std::atomic<size_t> finished{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::string first_error;
  ProgressBar progress("sweep", static_cast<double>(cases.size()), options.progress);

  forEachCase(spec, cases.size(), options.jobs, [&](const SweepCaseBuilder& builder, size_t k) {
    if (options.interrupted && options.interrupted->load()) return false;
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
      outcome = runScenario(builder.build(index, &cells), run);
    } catch (const std::exception& e) {
      outcome.exit_code = kExitFailure;
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (first_error.empty()) first_error = std::string(case_dir) + ": " + e.what();
    }
    if (outcome.exit_code == kExitFailure) failed = true;
    rows[k] =
        makeSweepRow(spec, index, std::move(cells), outcome.exit_code, outcome.summary, sharded);
    done[k] = outcome.exit_code != kExitInterrupted;
    progress.update(static_cast<double>(++finished));
    return true;
  });
  progress.finish();

  if (options.interrupted && options.interrupted->load()) return kExitInterrupted;
  for (const char d : done)
    if (!d) return kExitInterrupted;
  writeSweepTable(spec, options.out_dir, options.shard, options.shards, std::move(rows));
  if (failed) {
    if (!first_error.empty()) std::fprintf(stderr, "shipmotion sweep: %s\n", first_error.c_str());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace shipmotion
