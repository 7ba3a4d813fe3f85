// Parametric studies: a sweep file names a base scenario and lists of values for scenario
// keys; the cases are the cartesian product (the first key varies slowest), run in
// parallel, optionally one shard of a cluster job array, and summarised in one table.
//
//   name: cargo-sweep
//   base: quay_loading.yaml              # relative to the sweep file
//   parameters:
//     cargo[0].mass: [20000, 50000, 80000]
//     simulation.accuracy: [1.0e-6, 1.0e-7]
//   reports: false                        # write report.html per case (default false)
//
// Results in DIR: cases/case_NNNN/ (one run each), and sweep.csv (unsharded or merged) or
// sweep.shard-K-of-N.csv (shard K of N, K = 0 .. N-1, runs cases K, K + N, K + 2N, ...).
// Table columns: case, one per parameter (as written), exit_code, then summaryColumns().
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "src/core/output_files.h"
#include "src/scenario/scenario.h"

namespace shipmotion {

// A parameter value as plain data (a copy of the YAML value of the sweep file). A sweep
// holds no yaml-cpp node: nodes that share a memory holder are not safe across threads,
// and assigning one node into several documents merges their memory (cost and memory
// growing with every case). Each case builds its own document from this data.
struct SweepValue {
  enum class Kind { kNull, kScalar, kSequence, kMap };
  Kind kind = Kind::kNull;
  std::string scalar;  // kScalar: the text as written
  std::string tag;     // "!" for a quoted scalar (not a number), else as parsed
  std::vector<std::pair<SweepValue, SweepValue>> map;  // kMap: key, value
  std::vector<SweepValue> items;                       // kSequence
};

// one step of a scenario key path: a map key, or a list index (key empty)
struct SweepKeyStep {
  std::string key;
  size_t index = 0;
  std::string index_text;  // the index as written (it may exceed size_t)
};

struct SweepParameter {
  std::string key;  // scenario key path as written, e.g. "cargo[0].mass"
  std::vector<SweepKeyStep> steps;
  std::string location;  // "file:line:column" of the key in the sweep file
  std::vector<SweepValue> values;
  std::vector<std::string> cells;  // the values as table cells
};

struct SweepSpec {
  std::string file;  // the sweep file
  std::string name;
  std::string base_file;  // the base scenario, resolved
  std::string base_text;  // its text, parsed afresh by every case
  std::vector<SweepParameter> parameters;
  bool reports = false;
  // FNV-1a 64 of the sweep file's and the base scenario's bytes, 16 hex digits; recorded
  // in every shard table so that --merge refuses shards of other inputs.
  std::string digest;
};

// the largest sweep
constexpr size_t kMaxSweepCases = 100000;

// reads the sweep file and checks that every case is a valid scenario, on jobs threads;
// throws ScenarioError (naming the sweep file, the parameter and the case; of several invalid
// cases the first by index) otherwise.
SweepSpec readSweep(const std::string& path, int jobs = 1);

// the number of cases (the product of the list lengths), saturated at SIZE_MAX.
size_t getCaseCount(const SweepSpec& spec);

// the scenario of case index, with the parameter cells of that case. Reads spec only, so
// several threads may build cases of one spec at once.
Scenario buildSweepCase(const SweepSpec& spec, size_t index, std::vector<std::string>* cells);

// the cases of shard (0-based) of shards: shard, shard + shards, ...
std::vector<size_t> getShardCases(size_t case_count, int shard, int shards);

struct SweepOptions {
  std::string out_dir;
  int jobs = 1;    // parallel runs, >= 1
  int shard = 0;   // 0 .. shards - 1
  int shards = 1;  // 1: unsharded
  bool progress = false;
  const std::atomic<bool>* interrupted = nullptr;
};

std::string getSweepTablePath(const std::string& out_dir, int shard, int shards);
// columns of sweep.csv; a shard table has one more, the last: sweep_digest.
std::vector<std::string> getSweepColumns(const SweepSpec& spec);

// runs this shard's cases and writes its table; returns kExitOk, kExitInterrupted (table
// not written), or kExitFailure when a case could not write its results. A case that stops
// on a physical event is recorded with its exit code and does not fail the sweep.
int runSweep(const SweepSpec& spec, const SweepOptions& options);

// joins DIR/sweep.shard-K-of-N.csv (all K) into DIR/sweep.csv, identical to the
// unsharded table; throws ScenarioError when shards are missing, repeated or disagree, or
// were made from other inputs (their sweep_digest differs from spec.digest).
CsvTable mergeSweepShards(const SweepSpec& spec, const std::string& out_dir);

}  // namespace shipmotion
