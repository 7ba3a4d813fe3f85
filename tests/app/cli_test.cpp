// ctest-labels: regression
// end-to-end tests of the built command (run from the build directory: ./shipmotion)
#include "src/app/cli.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <thread>

#include "src/app/commands.h"
#include "src/core/json.h"
#include "src/core/output_files.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

const std::string kScenarios = SHIPMOTION_SOURCE_DIR "/scenarios";
const std::string kData = SHIPMOTION_TEST_DATA_DIR "/scenarios";

std::string freshDir(const std::string& name) { return testing::freshTestDir(name).string(); }

using testing::cli;
using Result = testing::CliResult;

// the built binary, for the process-level checks (exit status of the real program)
int binary(const std::string& args) {
  const int status = std::system(("./shipmotion " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Cli, VersionHelpAndUsage) {
  EXPECT_EQ(cli({"--version"}).out, std::string("shipmotion ") + SHIPMOTION_VERSION + "\n");
  for (const char* command : {"run", "compare", "hydrostatics", "validate", "sweep", "demo"}) {
    const Result r = cli({command, "--help"});
    EXPECT_EQ(r.code, 0) << command;
    EXPECT_NE(r.out.find(std::string("shipmotion ") + command), std::string::npos) << r.out;
  }
  const Result unknown = cli({"rn"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("did you mean 'run'?"), std::string::npos) << unknown.err;
  const Result option = cli({"run", kScenarios + "/quay_loading.yaml", "--ot", "x"});
  EXPECT_EQ(option.code, 2);
  EXPECT_NE(option.err.find("did you mean '--out'?"), std::string::npos) << option.err;
  EXPECT_EQ(cli({}).code, 2);
}

TEST(Cli, ValidateShippedScenarios) {
  for (const char* name : {"quay_loading", "roll_decay", "regular_waves", "jonswap",
                           "ballast_transfer", "cargo_sweep"}) {
    const Result r = cli({"validate", kScenarios + "/" + name + ".yaml"});
    EXPECT_EQ(r.code, 0) << name << ": " << r.err;
  }
}

TEST(Cli, BadInputExitsTwoAndWritesNothing) {
  for (const char* name : {"bad_mass", "syntax_error", "missing_table", "no_such_file"}) {
    const std::string dir = freshDir(std::string("bad_") + name);
    const Result r = cli({"run", kData + "/" + name + ".yaml", "--out", dir});
    EXPECT_EQ(r.code, 2) << name;
    EXPECT_NE(r.err.find(std::string(name) + ".yaml"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir)) << name;
  }
  EXPECT_EQ(binary("run " + kData + "/bad_mass.yaml --out " + freshDir("bad_binary")), 2);
  EXPECT_EQ(binary("validate " + kData + "/bad_mass.yaml"), 2);
}

TEST(Cli, RunWritesCompleteSummaryAndReport) {
  const std::string dir = freshDir("run");
  EXPECT_EQ(binary("run " + kScenarios + "/quay_loading.yaml --out " + dir), 0);
  const std::string summary = readFile(dir + "/summary.json");
  EXPECT_EQ(summary.rfind("{\n  \"complete\": true,", 0), 0u) << summary;
  EXPECT_NE(summary.find("\"name\": \"quay-loading\""), std::string::npos);
  EXPECT_NE(readFile(dir + "/report.html").find("id=\"shipmotion-data\""), std::string::npos);
}

TEST(Cli, DemoPrintsItsReport) {
  const std::string dir = freshDir("demo");
  const Result r = cli({"demo", "--out", dir});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("report: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("report.html"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/report.html"));
}

TEST(Cli, SweepShardedInThreeAndMergedEqualsUnsharded) {
  const std::string sweep = kScenarios + "/cargo_sweep.yaml";
  const std::string whole = freshDir("sweep_whole");
  const std::string sharded = freshDir("sweep_sharded");
  ASSERT_EQ(cli({"sweep", sweep, "--jobs", "2", "--out", whole}).code, 0);
  for (int k = 0; k < 3; ++k)
    ASSERT_EQ(cli({"sweep", sweep, "--shard", std::to_string(k) + "/3", "--out", sharded}).code, 0);
  // merging with a shard missing is bad input
  std::filesystem::rename(sharded + "/sweep.shard-1-of-3.csv", sharded + "/held.csv");
  const Result missing = cli({"sweep", "--merge", sweep, "--out", sharded});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("shard 1 of 3 is missing"), std::string::npos) << missing.err;
  std::filesystem::rename(sharded + "/held.csv", sharded + "/sweep.shard-1-of-3.csv");
  ASSERT_EQ(cli({"sweep", "--merge", sweep, "--out", sharded}).code, 0);
  const std::string table = readFile(whole + "/sweep.csv");
  EXPECT_EQ(readFile(sharded + "/sweep.csv"), table);
  const CsvTable parsed = CsvTable::parse(table, "sweep.csv");
  EXPECT_EQ(parsed.getRowCount(), 6u);
  EXPECT_EQ(parsed.getColumns()[1], "cargo[0].mass");
  EXPECT_EQ(parsed.getRow(5)[1], "80000");
  EXPECT_EQ(cli({"sweep", sweep, "--shard", "3/3", "--out", sharded}).code, 2);
}

const char* kLongDecay = R"(name: long-decay
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  damping: {roll_damping_ratio: 0.01}
simulation:
  duration: 1.0e6
  output_interval: 1.0
  initial_offset: {roll_deg: 5.0}
)";

// starts ./shipmotion with args (output to /dev/null); returns its pid
pid_t spawnBinary(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"./shipmotion"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

struct SignalCase {
  const char* name;
  int signal;
  int exit_code;
};

void PrintTo(const SignalCase& c, std::ostream* os) { *os << c.name; }

class CliSignal : public ::testing::TestWithParam<SignalCase> {};

TEST_P(CliSignal, StopsTheRunAndKeepsTheRowsSoFarMarkedIncomplete) {
  // SIGTERM (Slurm's scancel and time limit) like SIGINT: the run stops at the next row,
  // writes its rows so far and exits 143 (130 for SIGINT)
  const SignalCase c = GetParam();
  const std::string file = freshDir(std::string("signal_input_") + c.name) + ".yaml";
  writeFileAtomic(file, kLongDecay);
  const std::string dir = freshDir(std::string("signal_") + c.name);
  const pid_t pid = spawnBinary({"run", file, "--out", dir});
  ASSERT_GT(pid, 0);
  // signalled once some rows have reached the disk (the streamed temporary has grown; a row
  // of exact, shortest round-trip numbers is about 460 bytes here: some 85 rows)
  for (uintmax_t bytes = 0; bytes < 40000;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    int early = 0;
    ASSERT_EQ(waitpid(pid, &early, WNOHANG), 0) << "the run ended before it was signalled";
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (entry.path().filename().string().rfind(".timeseries.csv.", 0) == 0)
        bytes = std::max(bytes, std::filesystem::file_size(entry.path(), ec));
    }
  }
  ASSERT_EQ(kill(pid, c.signal), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), c.exit_code);
  const std::string summary = readFile(dir + "/summary.json");
  EXPECT_EQ(summary.rfind("{\n  \"complete\": false,", 0), 0u) << summary;
  EXPECT_NE(summary.find("\"exit_code\": " + std::to_string(c.exit_code) + ","), std::string::npos)
      << summary;
  const CsvTable rows = CsvTable::parse(readFile(dir + "/timeseries.csv"), "timeseries.csv");
  ASSERT_GE(rows.getRowCount(), 50u);
  const std::string last_time = rows.getRow(rows.getRowCount() - 1)[0];
  EXPECT_EQ(Json::parse(summary)["status"]["simulated_until_s"].get<double>(), std::stod(last_time))
      << last_time;
}

INSTANTIATE_TEST_SUITE_P(Signals, CliSignal,
                         ::testing::Values(SignalCase{"Sigint", SIGINT, kExitInterrupted},
                                           SignalCase{"Sigterm", SIGTERM, kExitTerminated}),
                         [](const ::testing::TestParamInfo<SignalCase>& instance) {
                           return std::string(instance.param.name);
                         });

TEST(Cli, ASecondRunIntoTheFolderOfALiveRunIsRefused) {
  const std::string file = freshDir("held_input") + ".yaml";
  writeFileAtomic(file, kLongDecay);
  const std::string dir = freshDir("held");
  const pid_t pid = spawnBinary({"run", file, "--out", dir});
  ASSERT_GT(pid, 0);
  while (!std::filesystem::exists(dir + "/summary.json")) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    int early = 0;
    ASSERT_EQ(waitpid(pid, &early, WNOHANG), 0) << "the run ended before the second one";
  }
  const std::string before = readFile(dir + "/summary.json");
  // a short run, which would end with 0 if it were let in
  EXPECT_EQ(binary("run " + kScenarios + "/roll_decay.yaml --no-report --out " + dir),
            kExitBadInput);
  EXPECT_EQ(readFile(dir + "/summary.json"), before);  // the live run's, untouched
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == kExitInterrupted) << status;
  // once it has ended the folder is free again
  EXPECT_EQ(binary("run " + kScenarios + "/roll_decay.yaml --no-report --out " + dir), 0);
}

TEST(Cli, AnEmptyOutIsAnError) {
  // `--out=` or `--out ''` would write into the current folder
  const auto cwd = std::filesystem::current_path();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", kScenarios + "/roll_decay.yaml", "--out="},
        std::vector<std::string>{"compare", kScenarios + "/roll_decay.yaml", "--out", ""},
        std::vector<std::string>{"hydrostatics", kScenarios + "/roll_decay.yaml", "--out="},
        std::vector<std::string>{"sweep", kScenarios + "/cargo_sweep.yaml", "--out="}}) {
    const Result r = cli(args);
    EXPECT_EQ(r.code, kExitBadInput) << args[0];
    EXPECT_NE(r.err.find("--out is empty"), std::string::npos) << r.err;
  }
  for (const char* name : {"timeseries.csv", "summary.json", "hydrostatics.json", "sweep.csv"})
    EXPECT_FALSE(std::filesystem::exists(cwd / name)) << name;
}

TEST(Cli, ABadFroudeKrylovThreadsVariableIsAnError) {
  const std::string dir = freshDir("fk_threads");
  setenv("SHIPMOTION_FK_THREADS", "4", 1);
  const Result r = cli({"run", kScenarios + "/jonswap.yaml", "--no-report", "--out", dir});
  unsetenv("SHIPMOTION_FK_THREADS");
  EXPECT_EQ(r.code, kExitBadInput);
  for (const char* word : {"jonswap.yaml", "environment.waves", "SHIPMOTION_FK_THREADS", "'4'",
                           "allowed: 1 (one thread), 2"}) {
    EXPECT_NE(r.err.find(word), std::string::npos) << word << " in: " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
}

// ./shipmotion under a file size limit of limit_kib (bash's ulimit -f, KiB; SIGXFSZ
// ignored so that write(2) fails with EFBIG as it would with ENOSPC on a full disk)
int binaryWithFileSizeLimit(int limit_kib, const std::string& args) {
  const std::string command = "bash -c \"trap '' XFSZ; ulimit -f " + std::to_string(limit_kib) +
                              "; exec ./shipmotion " + args + "\" >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Cli, AFullDiskFailsTheRunAndTheSummarySaysSo) {
  // short_loading: timeseries.csv 14 KiB, summary.json 8 KiB, report.html about 100 KiB
  const std::string scenario = SHIPMOTION_TEST_DATA_DIR "/golden/short_loading.yaml";
  struct Case {
    int limit_kib;
    const char* failed_file;
  };
  for (const Case c : {Case{64, "report.html"}, Case{10, "timeseries.csv"}}) {
    const std::string dir = freshDir("full_disk_" + std::to_string(c.limit_kib));
    EXPECT_EQ(binaryWithFileSizeLimit(c.limit_kib, "run " + scenario + " --out " + dir),
              kExitFailure)
        << c.failed_file;
    const std::string summary = readFile(dir + "/summary.json");
    EXPECT_EQ(summary.rfind("{\n  \"complete\": false,", 0), 0u) << summary;
    EXPECT_NE(summary.find("\"exit_code\": 1,"), std::string::npos) << summary;
    EXPECT_NE(summary.find("\"write_error\": \"cannot write '" + dir + "/" + c.failed_file),
              std::string::npos)
        << summary;
    // no temporaries left behind
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      EXPECT_NE(entry.path().filename().string()[0], '.') << entry.path();
  }
}

}  // namespace
}  // namespace shipmotion
