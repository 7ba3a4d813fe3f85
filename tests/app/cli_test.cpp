// ctest-labels: regression
// end-to-end tests of the built command (run from the build directory: ./shipmotion)
#include "src/app/cli.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "src/core/output_files.h"

namespace shipmotion {
namespace {

const std::string kScenarios = SHIPMOTION_SOURCE_DIR "/scenarios";
const std::string kData = SHIPMOTION_TEST_DATA_DIR "/scenarios";

std::string freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("shipmotion_cli_test_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

struct Result {
  int code;
  std::string out, err;
};

Result cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = runCli(args, out, err);
  return {code, out.str(), err.str()};
}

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
  EXPECT_NE(readFile(dir + "/report.html").find("<svg"), std::string::npos);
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

}  // namespace
}  // namespace shipmotion
