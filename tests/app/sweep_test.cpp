// ctest-labels: regression
// sweeps: cases built independently (thread safety, cost linear in the number of cases,
// nothing kept from one case to the next), bad sweep input, output folder names, merging
// of shards made from other inputs.
#include "src/app/sweep.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>
#include <thread>

#include "src/app/cli.h"
#include "src/app/sweep_cases.h"
#include "src/core/output_files.h"
#include "src/scenario/scenario_reader.h"
#include "src/scenario/yaml_input.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

// Every allocation of this test program is counted (operator new replaced): the cost and
// the memory of building cases are measured in allocations, not in wall time.
namespace {
std::atomic<long long> g_allocations{0};
std::atomic<long long> g_frees{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept {
  if (!p) return;
  ++g_frees;
  std::free(p);
}
void operator delete[](void* p) noexcept { operator delete(p); }
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }
void operator delete[](void* p, std::size_t) noexcept { operator delete(p); }
// the nothrow forms too (std::stable_sort's buffer), or they would pair ASan's new with our free
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return operator new(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { operator delete(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { operator delete(p); }

namespace shipmotion {
namespace {

long long liveAllocations() { return g_allocations.load() - g_frees.load(); }

std::string freshDir(const std::string& name) {
  const auto dir = testing::freshTestDir(name);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// a short run of the box barge with one cargo item and one load, so that cargo[0].*,
// loads[0].* and simulation.* exist
const char* const kBase = R"(name: sweep-base
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  damping: {roll_damping_ratio: 0.1}
cargo:
  - {name: box1, mass: 30000.0, size: [12.0, 2.4, 2.6], centre_of_gravity: [0.0, 6.0, 11.3],
     load: {time: 0.5, duration: 0.0}}
loads:
  - {type: heeling_moment, value: 1.0e6}
simulation: {duration: 2.0, output_interval: 0.5}
)";

// n values a0, a0 + step, ... as a YAML flow list
std::string values(int n, double a0, double step) {
  std::ostringstream out;
  out << "[";
  for (int i = 0; i < n; ++i) out << (i ? ", " : "") << a0 + step * i;
  out << "]";
  return out.str();
}

// a sweep file over the base in dir with parameters cargo[0].mass (na values),
// loads[0].value (nb), simulation.duration (nc); returns its path
std::string writeSweep(const std::string& dir, int na, int nb, int nc,
                       const std::string& extra = "") {
  writeText(dir + "/base.yaml", kBase);
  const std::string path = dir + "/sweep.yaml";
  writeText(path, "name: test-sweep\nbase: base.yaml\n" + extra + "parameters:\n" +
                      "  cargo[0].mass: " + values(na, 21000, 1000) + "\n" +
                      "  loads[0].value: " + values(nb, 1.1e6, 1e5) + "\n" +
                      "  simulation.duration: " + values(nc, 1.25, 0.25) + "\n");
  return path;
}

std::string caseJson(const SweepSpec& spec, size_t index) {
  return scenarioToJson(buildSweepCase(spec, index, nullptr)).dump();
}

// the message of the ScenarioError that call throws ("" and a failure if none)
template <typename Call>
std::string scenarioErrorOf(Call call) {
  try {
    call();
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ScenarioError (exit 2): " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error";
  return "";
}

void expectMentions(const std::string& message, const std::vector<std::string>& words) {
  for (const auto& word : words)
    EXPECT_NE(message.find(word), std::string::npos) << "'" << word << "' not in: " << message;
}

using testing::cli;
using testing::CliResult;

TEST(SweepCases, CaseValuesAreThoseOfTheirIndex) {
  // the first parameter varies slowest: case i = (a, b, c) with i = (a nb + b) nc + c
  const SweepSpec spec = readSweep(writeSweep(freshDir("values"), 3, 2, 2));
  ASSERT_EQ(getCaseCount(spec), 12u);
  for (size_t a = 0; a < 3; ++a)
    for (size_t b = 0; b < 2; ++b)
      for (size_t c = 0; c < 2; ++c) {
        std::vector<std::string> cells;
        const Scenario s = buildSweepCase(spec, (a * 2 + b) * 2 + c, &cells);
        EXPECT_DOUBLE_EQ(s.cargo.at(0).mass, 21000.0 + 1000.0 * a);
        EXPECT_DOUBLE_EQ(s.loads.at(0).value->value(0.0), 1.1e6 + 1e5 * b);
        EXPECT_DOUBLE_EQ(s.simulation.duration, 1.25 + 0.25 * c);
        ASSERT_EQ(cells.size(), 3u);
        EXPECT_EQ(cells[0], std::to_string(21 + a) + "000");
      }
}

TEST(SweepCases, CostIsLinearInTheNumberOfCases) {
  // readSweep builds (validates) every case. Counted in allocations: a 10 x 10 x 10 sweep
  // must cost 10 times a 10 x 10 x 1 one (fixed costs only lower the ratio; a few more
  // values to copy add < 1 %), where cases sharing the parameter nodes made it ~100 times
  // (every case merged the memory of all cases before it).
  const std::string dir = freshDir("linear");
  const std::string small = writeSweep(dir, 10, 10, 1);
  long long before = g_allocations;
  const SweepSpec spec_small = readSweep(small);
  const long long cost_small = g_allocations - before;
  const std::string large = writeSweep(dir, 10, 10, 10);
  before = g_allocations;
  const SweepSpec spec_large = readSweep(large);
  const long long cost_large = g_allocations - before;
  ASSERT_EQ(getCaseCount(spec_small), 100u);
  ASSERT_EQ(getCaseCount(spec_large), 1000u);
  EXPECT_LT(static_cast<double>(cost_large), 10.1 * static_cast<double>(cost_small))
      << cost_small << " allocations for 100 cases, " << cost_large << " for 1000";
  // and one case costs the same whether it is built first or after 999 others
  before = g_allocations;
  buildSweepCase(spec_large, 0, nullptr);
  const long long first = g_allocations - before;
  before = g_allocations;
  buildSweepCase(spec_large, 999, nullptr);
  const long long last = g_allocations - before;
  EXPECT_LT(std::abs(static_cast<double>(last - first)), 0.01 * static_cast<double>(first))
      << first << " allocations for case 0, " << last << " for case 999";
}

TEST(SweepCases, NothingOutlivesACase) {
  // memory per job bounded: building cases leaves no allocation behind, however many
  const SweepSpec spec = readSweep(writeSweep(freshDir("bounded"), 5, 5, 4));
  buildSweepCase(spec, 0, nullptr);  // function-local statics are made once
  const long long live = liveAllocations();
  for (size_t i = 0; i < getCaseCount(spec); ++i) buildSweepCase(spec, i, nullptr);
  EXPECT_EQ(liveAllocations(), live) << "allocations kept after " << getCaseCount(spec) << " cases";
}

TEST(SweepCases, ThreadsBuildTheCasesOneThreadBuilds) {
  // --jobs N builds cases of one spec on N threads at once: each must be the scenario
  // built alone (cases sharing yaml-cpp nodes crashed or mixed here)
  const SweepSpec spec = readSweep(writeSweep(freshDir("threads"), 6, 6, 1));
  const size_t n = getCaseCount(spec);
  std::vector<std::string> expected;
  for (size_t i = 0; i < n; ++i) expected.push_back(caseJson(spec, i));
  std::atomic<int> wrong{0}, failed{0};
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (size_t round = 0; round < 3; ++round)
        for (size_t j = 0; j < n; ++j) {
          const size_t i = (j * (2 * t + 1) + round) % n;  // each thread its own order
          try {
            if (caseJson(spec, i) != expected[i]) ++wrong;
          } catch (const std::exception&) {
            ++failed;
          }
        }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(failed, 0);
}

TEST(SweepCases, ABuilderBuildsTheCasesOfBuildSweepCase) {
  // runs and checks take each case from a copy of the base parsed once: the same scenario as
  // parsing the base's text again, and for an invalid case the same message, with the base's
  // line and column (a copy has none)
  const std::string dir = freshDir("builder");
  const SweepSpec spec = readSweep(writeSweep(dir, 3, 2, 2));
  const SweepCaseBuilder builder(spec);
  for (size_t i = 0; i < getCaseCount(spec); ++i) {
    std::vector<std::string> cells, built_cells;
    const std::string expected = scenarioToJson(buildSweepCase(spec, i, &cells)).dump();
    EXPECT_EQ(scenarioToJson(builder.build(i, &built_cells)).dump(), expected) << "case " << i;
    EXPECT_EQ(built_cells, cells) << "case " << i;
  }
  // an output interval of 0.5 s is longer than a run of 0.25 s: named at its line in the base
  SweepSpec bad = spec;
  bad.parameters[2].values[1].scalar = "0.25";
  bad.parameters[2].cells[1] = "0.25";
  const std::string message = scenarioErrorOf([&] { buildSweepCase(bad, 1, nullptr); });
  expectMentions(message, {"case 1 (", "simulation.duration = 0.25",
                           "base.yaml:12:", "simulation.output_interval = 0.5"});
  EXPECT_EQ(scenarioErrorOf([&] { SweepCaseBuilder(bad).build(1, nullptr); }), message);
}

TEST(SweepInput, CheckedOnSeveralThreadsTheFirstInvalidCaseIsReported) {
  // cases 5, 7 and 10 run shorter than the output interval (0.5 s); on any number of threads
  // the message is that of case 5, as one thread checking them in order gives
  const std::string dir = freshDir("first_bad");
  writeText(dir + "/base.yaml", kBase);
  const std::string path = dir + "/sweep.yaml";
  writeText(path,
            "base: base.yaml\nparameters:\n  simulation.duration: "
            "[1.0, 1.25, 1.5, 1.75, 2.0, 0.25, 1.0, 0.3, 1.5, 2.0, 0.4, 1.0]\n");
  const std::string one = scenarioErrorOf([&] { readSweep(path, 1); });
  expectMentions(one, {"case 5 (simulation.duration = 0.25)", "base.yaml:12:"});
  for (int jobs : {2, 3, 4, 16})
    for (int round = 0; round < 5; ++round)
      EXPECT_EQ(scenarioErrorOf([&] { readSweep(path, jobs); }), one) << jobs << " jobs";
  const CliResult r = cli({"sweep", path, "--jobs", "2", "--out", dir + "/out"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("case 5 ("), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(SweepRun, TwoJobsWriteTheTableOfOneJob) {
  const std::string dir = freshDir("jobs");
  const SweepSpec spec = readSweep(writeSweep(dir, 3, 2, 2));
  SweepOptions one;
  one.out_dir = dir + "/one";
  SweepOptions two = one;
  two.out_dir = dir + "/two";
  two.jobs = 2;
  ASSERT_EQ(runSweep(spec, one), 0);
  ASSERT_EQ(runSweep(spec, two), 0);
  const std::string table = readFile(one.out_dir + "/sweep.csv");
  EXPECT_EQ(readFile(two.out_dir + "/sweep.csv"), table);
  const CsvTable parsed = CsvTable::parse(table, "sweep.csv");
  ASSERT_EQ(parsed.getRowCount(), 12u);
  for (size_t r = 0; r < 12; ++r) {
    EXPECT_EQ(parsed.getRow(r)[0], std::to_string(r));
    EXPECT_EQ(parsed.getRow(r)[4], "0") << "exit_code of case " << r;
  }
}

TEST(SweepInput, AListIndexBeyondTheBaseIsBadInputNamingIt) {
  const std::string dir = freshDir("index");
  writeText(dir + "/base.yaml", kBase);
  const std::string path = dir + "/huge.yaml";
  writeText(path, "base: base.yaml\nparameters:\n  loads[99999999999999999999].value: [1.0]\n");
  expectMentions(scenarioErrorOf([&] { readSweep(path); }),
                 {path + ":3:3", "parameters.loads[99999999999999999999]",
                  "no element [99999999999999999999] in 'loads'", "allowed: 0 .. 0 (1 element)"});
  const CliResult r = cli({"validate", path});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.find("failed"), std::string::npos) << r.err;
  writeText(path, "base: base.yaml\nparameters:\n  cargo[2].mass: [1.0]\n");
  expectMentions(scenarioErrorOf([&] { readSweep(path); }), {"no element [2] in 'cargo'"});
  writeText(path, "base: base.yaml\nparameters:\n  vessel[0].mass: [1.0]\n");
  expectMentions(scenarioErrorOf([&] { readSweep(path); }), {"no list at 'vessel'"});
  // one key in two spellings is one parameter given twice
  writeText(path,
            "base: base.yaml\nparameters:\n  cargo[0].mass: [1.0]\n  cargo[00].mass: [2.0]\n");
  expectMentions(scenarioErrorOf([&] { readSweep(path); }), {"given twice"});
}

TEST(SweepInput, ACaseCountBeyondSizeTIsBadInput) {
  // 8 lists of 256 values: 256^8 = 2^64 cases, which wrapped to 0 (an empty sweep passed)
  const std::string dir = freshDir("count");
  writeText(dir + "/base.yaml", kBase);
  std::string text =
      "base: base.yaml\nparameters:\n  cargo[0].mass: &v " + values(256, 1, 1) + "\n";
  for (const char* key :
       {"loads[0].value", "simulation.duration", "simulation.output_interval", "vessel.mass",
        "environment.gravity", "environment.water_density", "simulation.accuracy"})
    text += std::string("  ") + key + ": *v\n";
  const std::string path = dir + "/wrap.yaml";
  writeText(path, text);
  expectMentions(
      scenarioErrorOf([&] { readSweep(path); }),
      {path + ":", "parameters", "gives 18446744073709551615 or more cases", "at most 100000"});
  // 317^2 = 100489, just above the maximum
  writeText(path, "base: base.yaml\nparameters:\n  cargo[0].mass: " + values(317, 1, 1) +
                      "\n  loads[0].value: " + values(317, 1, 1) + "\n");
  expectMentions(scenarioErrorOf([&] { readSweep(path); }), {"gives 100489 cases"});
}

TEST(SweepInput, NamesCannotLeaveTheOutputFolder) {
  const std::string dir = freshDir("names");
  writeText(dir + "/base.yaml", kBase);
  const std::string parameters = "base: base.yaml\nparameters:\n  cargo[0].mass: [25000.0]\n";
  const std::string path = dir + "/named.yaml";
  for (const char* name :
       {"../../x", "/tmp/shipmotion_sweep_test_abs", "..", ".", "a/b", "...", "a b"}) {
    writeText(path, std::string("name: ") + name + "\n" + parameters);
    expectMentions(scenarioErrorOf([&] { readSweep(path); }),
                   {path + ":1:7", "name", "not only dots"});
    const CliResult r = cli({"sweep", path, "--out", dir + "/out"});
    EXPECT_EQ(r.code, 2) << name << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out")) << name;
  }
  writeText(path, "name: v1.2_b-3\n" + parameters);
  EXPECT_EQ(readSweep(path).name, "v1.2_b-3");
  // without a name the file's stem names the folder: "...yaml" has the stem ".."
  const std::string dots = dir + "/...yaml";
  writeText(dots, parameters);
  expectMentions(scenarioErrorOf([&] { readSweep(dots); }),
                 {dots, "stem '..'", "give the sweep a name key"});
}

TEST(SweepMerge, RefusesShardsOfAnotherSweepFileOrBase) {
  const std::string dir = freshDir("stale");
  const std::string out = dir + "/out";
  const std::string sweep = writeSweep(dir, 2, 2, 1);
  const auto shard = [&](int k) {
    return cli({"sweep", sweep, "--jobs", "1", "--shard", std::to_string(k) + "/2", "--out", out})
        .code;
  };
  const auto merge = [&] { return cli({"sweep", "--merge", sweep, "--out", out}); };
  ASSERT_EQ(shard(0), 0);
  ASSERT_EQ(shard(1), 0);
  ASSERT_EQ(merge().code, 0);
  std::filesystem::remove(out + "/sweep.csv");

  // the sweep file changes (one value), and only shard 0 is rerun
  std::string text = readFile(sweep);
  text.replace(text.find("22000"), 5, "23000");
  writeText(sweep, text);
  ASSERT_EQ(shard(0), 0);
  CliResult r = merge();
  EXPECT_EQ(r.code, 2);
  expectMentions(
      r.err, {"sweep.shard-1-of-2.csv", "another sweep file or base scenario", "rerun this shard"});
  EXPECT_FALSE(std::filesystem::exists(out + "/sweep.csv"));
  ASSERT_EQ(shard(1), 0);
  ASSERT_EQ(merge().code, 0);
  std::filesystem::remove(out + "/sweep.csv");

  // the base changes where no parameter shows it, and only shard 1 is rerun
  std::string base = readFile(dir + "/base.yaml");
  base.replace(base.find("roll_damping_ratio: 0.1"), 23, "roll_damping_ratio: 0.2");
  writeText(dir + "/base.yaml", base);
  ASSERT_EQ(shard(1), 0);
  r = merge();
  EXPECT_EQ(r.code, 2);
  expectMentions(r.err, {"sweep.shard-0-of-2.csv", "another sweep file or base scenario"});
  EXPECT_FALSE(std::filesystem::exists(out + "/sweep.csv"));
}

}  // namespace
}  // namespace shipmotion
