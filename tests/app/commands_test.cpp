// ctest-labels: regression
// run, compare and hydrostatics end to end: the files and their documented headers and
// keys, determinism, physical stops, interruption, and bad input that writes nothing.
#include "src/app/commands.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <thread>

#include "src/app/cli.h"
#include "src/core/json.h"
#include "src/core/output_files.h"
#include "src/scenario/scenario_reader.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

const std::string kScenarios = SHIPMOTION_SOURCE_DIR "/scenarios";
const std::string kGolden = SHIPMOTION_TEST_DATA_DIR "/golden";

std::string freshDir(const std::string& name) { return testing::freshTestDir(name).string(); }

using testing::cli;
using testing::CliResult;

std::vector<std::string> header(const std::string& path) {
  return CsvTable::parse(readFile(path), path).getColumns();
}

// the text without the lines that contain `word` (run-info timing)
std::string without(const std::string& text, const std::string& word) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.find(word) == std::string::npos) out += line + "\n";
  }
  return out;
}

bool has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(Commands, DemoWritesAllFilesWithTheDocumentedHeaders) {
  const std::string dir = freshDir("demo");
  const CliResult r = cli({"demo", "--out", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> documented = {
      "time_s",      "x_m",         "y_m",    "z_m",       "roll_deg",  "pitch_deg", "yaw_deg",
      "u_m_s",       "v_m_s",       "w_m_s",  "p_deg_s",   "q_deg_s",   "r_deg_s",   "mass_kg",
      "xg_m",        "yg_m",        "zg_m",   "ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2", "draft_mid_m",
      "draft_fwd_m", "draft_aft_m", "gm_t_m", "gm_l_m"};
  const std::vector<std::string> columns = header(dir + "/timeseries.csv");
  ASSERT_GE(columns.size(), documented.size());
  EXPECT_EQ(std::vector<std::string>(columns.begin(), columns.begin() + documented.size()),
            documented);
  for (const char* extra : {"gm_t_fluid_m", "hook_load_N", "items_on_board", "on_board_c1"})
    EXPECT_NE(std::find(columns.begin(), columns.end(), extra), columns.end()) << extra;
  // before the first lift only the lightship is on board: its inertia about G is
  // m r^2 from quay_loading.yaml's radii of gyration [7, 25, 25] m, m = 1.025e7 kg
  const CsvTable rows = CsvTable::parse(readFile(dir + "/timeseries.csv"), "timeseries.csv");
  ASSERT_GE(rows.getRowCount(), 1u);
  const double mass = 1.025e7;
  const double radii[3] = {7.0, 25.0, 25.0};
  const size_t ixx =
      static_cast<size_t>(std::find(columns.begin(), columns.end(), "ixx_kg_m2") - columns.begin());
  for (size_t i = 0; i < 3; ++i) {
    const size_t column = ixx + i;
    const double expected = mass * radii[i] * radii[i];
    EXPECT_NEAR(std::stod(rows.getRow(0)[column]), expected, 1e-9 * expected) << columns[column];
  }
  const std::vector<std::string> comparison = header(dir + "/comparison.csv");
  for (const char* column :
       {"time_s", "roll_sim_deg", "roll_paper_deg", "roll_paper_diff_deg", "roll_linear_deg",
        "roll_linear_diff_deg", "pitch_sim_deg", "heave_sim_m", "heave_linear_diff_m"})
    EXPECT_NE(std::find(comparison.begin(), comparison.end(), column), comparison.end()) << column;
  const std::string summary = readFile(dir + "/summary.json");
  EXPECT_EQ(summary.rfind("{\n  \"complete\": true,", 0), 0u);
  for (const char* key :
       {"\"scenario\"", "\"events\"", "\"final\"", "\"extremes\"", "\"max_heel\"",
        "\"static_equilibrium\"", "\"before_loading\"", "\"after_loading\"", "\"error_metrics\"",
        "\"first_10_percent\"", "\"whole_run\"", "\"run_info\"", "\"version\"", "\"integrator\"",
        "\"steps\"", "\"wall_time_s\"", "\"stop_reason\": \"completed\""})
    EXPECT_TRUE(has(summary, key)) << key;
  const std::string report = readFile(dir + "/report.html");
  EXPECT_TRUE(has(report, "id=\"shipmotion-data\""));
  EXPECT_TRUE(has(report, "model B (linear)"));
  EXPECT_TRUE(has(report, "holds for small motions at all times"));
}

TEST(Commands, HydrostaticsWritesTablesAndGzCurve) {
  const std::string dir = freshDir("hydrostatics");
  const CliResult r = cli({"hydrostatics", kScenarios + "/quay_loading.yaml", "--out", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string json = readFile(dir + "/hydrostatics.json");
  for (const char* key : {"displacement_m3", "draft_m", "kb_m", "bm_t_m", "bm_l_m", "gm_t_m",
                          "gm_l_m", "km_t_m", "tpc_t_cm", "mct1cm_t_m_cm", "waterplane_area_m2",
                          "lcf_m", "lcb_m", "imo_criteria", "after_loading"})
    EXPECT_TRUE(has(json, std::string("\"") + key + "\"")) << key;
  // the box of PHYSICS.md section 4: V = 10000 m^3, GM_T = 3.1667 m
  EXPECT_EQ(Json::parse(json)["displacement_m3"].get<double>(), 10000.0) << json;
  // the documented key order: name, then each condition's time first
  const Json parsed = Json::parse(json);
  std::vector<std::string> keys;
  for (const auto& item : parsed.items()) keys.push_back(item.key());
  ASSERT_GE(keys.size(), 3u);
  EXPECT_EQ(std::vector<std::string>(keys.begin(), keys.begin() + 3),
            (std::vector<std::string>{"name", "time_s", "mass_kg"}));
  EXPECT_EQ(parsed["after_loading"].begin().key(), "time_s");
  const CsvTable curve = CsvTable::parse(readFile(dir + "/gz_curve.csv"), "gz_curve.csv");
  EXPECT_EQ(curve.getColumns()[0], "heel_deg");
  EXPECT_EQ(curve.getColumns()[1], "gz_m");
  EXPECT_EQ(curve.getRowCount(), 81u);
  EXPECT_EQ(curve.getRow(80)[0], "80");
  // GZ at 5 deg: wall-sided sin(phi) (GM + BM tan^2(phi) / 2)
  const double phi = degToRad(5.0);
  const double gz =
      std::sin(phi) * (3.0 + 1.0 / 6.0 + 20.0 / 3.0 * std::tan(phi) * std::tan(phi) / 2.0);
  EXPECT_NEAR(std::stod(curve.getRow(5)[1]), gz, 1e-6);
}

TEST(Commands, IdenticalInputsGiveIdenticalFiles) {
  const std::string a = freshDir("determinism_a"), b = freshDir("determinism_b");
  for (const std::string& dir : {a, b})
    ASSERT_EQ(cli({"compare", kGolden + "/short_loading.yaml", "--out", dir}).code, 0);
  for (const char* file : {"timeseries.csv", "comparison.csv"})
    EXPECT_EQ(readFile(a + "/" + file), readFile(b + "/" + file)) << file;
  // the report too, byte for byte: no wall time in its text
  EXPECT_EQ(readFile(a + "/report.html"), readFile(b + "/report.html"));
  EXPECT_FALSE(has(readFile(a + "/report.html"), "wall time"));
  // summary.json apart from the run-info timing
  EXPECT_EQ(without(readFile(a + "/summary.json"), "wall_time_s"),
            without(readFile(b + "/summary.json"), "wall_time_s"));
}

TEST(Commands, PhysicalStopWritesPartialResultsAndExitsThree) {
  // KG 12 m: GM_T = -2.83 m, no angle of loll below the deck edge (26.6 deg): from 5 deg
  // the barge falls over and the run stops at the 30 deg limit
  const std::string file = freshDir("capsize_input") + ".yaml";
  writeFileAtomic(file, R"(name: capsize
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 12.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
simulation:
  duration: 120.0
  output_interval: 0.5
  capsize_heel_deg: 30.0
  initial_offset: {roll_deg: 5.0}
)");
  const std::string dir = freshDir("capsize");
  const CliResult r = cli({"run", file, "--out", dir});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(has(r.err, "capsized")) << r.err;
  const std::string summary = readFile(dir + "/summary.json");
  EXPECT_EQ(summary.rfind("{\n  \"complete\": true,", 0), 0u);
  EXPECT_TRUE(has(summary, "\"stop_reason\": \"capsize\""));
  EXPECT_TRUE(has(summary, "\"exit_code\": 3"));
  const CsvTable rows = CsvTable::parse(readFile(dir + "/timeseries.csv"), "timeseries.csv");
  EXPECT_GT(rows.getRowCount(), 2u);
  EXPECT_LT(rows.getRowCount(), 241u);
  // without the report the run keeps no rows but the first and the last few
  // (SimulationOptions::keep_rows): the same files, the stop row and the summary's
  // extremes and row count included
  const std::string lean = freshDir("capsize_no_report");
  EXPECT_EQ(cli({"run", file, "--out", lean, "--no-report"}).code, 3);
  EXPECT_EQ(readFile(lean + "/timeseries.csv"), readFile(dir + "/timeseries.csv"));
  EXPECT_EQ(without(readFile(lean + "/summary.json"), "wall_time_s"),
            without(summary, "wall_time_s"));
  // the last row is the stop row, at the crossing of the limit
  const std::vector<std::string>& columns = rows.getColumns();
  const size_t roll = std::find(columns.begin(), columns.end(), "roll_deg") - columns.begin();
  ASSERT_LT(roll, columns.size());
  EXPECT_NEAR(std::abs(std::stod(rows.getRow(rows.getRowCount() - 1)[roll])), 30.0, 1e-6);
}

TEST(Commands, TheSummarysSmallestFluidGmIsTheTimeSeriesOwn) {
  // ballast moving to starboard under a free surface: GM_T fluid = gm_t_m -
  // free_surface_correction_m changes with the heel and the fill, read back from the rows
  const std::string file = freshDir("fluid_gm_input") + ".yaml";
  writeFileAtomic(file, R"(name: fluid-gm
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [8.0, 25.0, 26.0]
tanks:
  - {name: port, centre: [0.0, 7.0, 2.0], size: [10.0, 4.0, 4.0], initial_volume: 120.0}
  - {name: starboard, centre: [0.0, -7.0, 2.0], size: [10.0, 4.0, 4.0], initial_volume: 40.0}
transfers:
  - {from: port, to: starboard, start: 5.0, volume: 60.0, flow_rate: 2.0}
simulation:
  duration: 60.0
  output_interval: 0.5
)");
  const std::string dir = freshDir("fluid_gm");
  ASSERT_EQ(cli({"run", file, "--out", dir, "--no-report"}).code, 0);
  const CsvTable rows = CsvTable::parse(readFile(dir + "/timeseries.csv"), "timeseries.csv");
  const std::vector<std::string>& columns = rows.getColumns();
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const size_t time = column("time_s"), gm = column("gm_t_m");
  const size_t correction = column("free_surface_correction_m");
  ASSERT_LT(std::max({time, gm, correction}), columns.size());
  double smallest = std::numeric_limits<double>::infinity(), at = -1.0, largest_correction = 0.0;
  for (size_t i = 0; i < rows.getRowCount(); ++i) {
    const std::vector<std::string>& row = rows.getRow(i);
    const double value = std::stod(row[gm]) - std::stod(row[correction]);
    largest_correction = std::max(largest_correction, std::stod(row[correction]));
    if (value < smallest) {
      smallest = value;
      at = std::stod(row[time]);
    }
  }
  EXPECT_GT(largest_correction, 0.01);  // the free surface counts
  const Json extreme = Json::parse(readFile(dir + "/summary.json"))["extremes"]["min_gm_t_fluid"];
  EXPECT_EQ(extreme["value_m"].get<double>(), smallest);  // the shortest round trip: exact
  EXPECT_EQ(extreme["time_s"].get<double>(), at);
  EXPECT_GT(at, 0.0);
}

TEST(Commands, InterruptedRunStopsAtTheFirstRowAndIsMarkedIncomplete) {
  // the flag is up before the run starts: the observer stops it at the row of t = 0 (of 41)
  const std::atomic<bool> interrupted{true};
  RunOptions options;
  options.out_dir = freshDir("interrupted");
  options.compare = true;
  options.interrupted = &interrupted;
  const RunOutcome outcome = runScenario(readScenario(kGolden + "/short_loading.yaml"), options);
  EXPECT_EQ(outcome.exit_code, kExitInterrupted);
  const std::string summary = readFile(options.out_dir + "/summary.json");
  EXPECT_EQ(summary.rfind("{\n  \"complete\": false,", 0), 0u);
  EXPECT_TRUE(has(summary, "\"stop_reason\": \"interrupted\""));
  EXPECT_EQ(Json::parse(summary)["status"]["simulated_until_s"].get<double>(), 0.0) << summary;
  for (const char* file : {"timeseries.csv", "comparison.csv"}) {
    const std::string path = options.out_dir + "/" + file;
    EXPECT_EQ(CsvTable::parse(readFile(path), path).getRowCount(), 1u) << file;
  }
  EXPECT_FALSE(std::filesystem::exists(options.out_dir + "/report.html"));
}

TEST(Commands, InterruptDuringTheRunCutsItShort) {
  // a 2 h roll decay (7201 rows); the flag goes up once the run has started (summary.json
  // marked incomplete is written just before the simulation)
  const std::string file = freshDir("long_decay_input") + ".yaml";
  writeFileAtomic(file, R"(name: long-decay
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  damping: {roll_damping_ratio: 0.01}
simulation:
  duration: 7200.0
  output_interval: 1.0
  initial_offset: {roll_deg: 5.0}
)");
  std::atomic<bool> interrupted{false};
  RunOptions options;
  options.out_dir = freshDir("interrupted_mid_run");
  options.report = false;
  options.interrupted = &interrupted;
  std::thread user([&] {
    const auto summary = std::filesystem::path(options.out_dir) / "summary.json";
    while (!std::filesystem::exists(summary))
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    interrupted = true;
  });
  const RunOutcome outcome = runScenario(readScenario(file), options);
  user.join();
  EXPECT_EQ(outcome.exit_code, kExitInterrupted);
  const std::string summary = readFile(options.out_dir + "/summary.json");
  EXPECT_EQ(summary.rfind("{\n  \"complete\": false,", 0), 0u);
  const CsvTable rows = CsvTable::parse(readFile(options.out_dir + "/timeseries.csv"), "csv");
  ASSERT_GE(rows.getRowCount(), 1u);
  EXPECT_LT(rows.getRowCount(), 7201u);
  const std::string last_time = rows.getRow(rows.getRowCount() - 1)[0];
  EXPECT_EQ(Json::parse(summary)["status"]["simulated_until_s"].get<double>(), std::stod(last_time))
      << last_time;
}

// the names in dir, sorted
std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Commands, ARunReplacesEveryFileOfAnEarlierCompare) {
  // an interrupted run into the folder of a compare: comparison.csv and report.html of
  // the compare must not stay beside the new, incomplete results
  const std::string dir = freshDir("replaced");
  ASSERT_EQ(cli({"compare", kGolden + "/short_loading.yaml", "--out", dir}).code, 0);
  ASSERT_EQ(listDir(dir), (std::vector<std::string>{"comparison.csv", "replay.html", "report.html",
                                                    "summary.json", "timeseries.csv"}));
  const std::atomic<bool> interrupted{true};
  RunOptions options;
  options.out_dir = dir;
  options.interrupted = &interrupted;
  const RunOutcome outcome = runScenario(readScenario(kGolden + "/short_loading.yaml"), options);
  EXPECT_EQ(outcome.exit_code, kExitInterrupted);
  EXPECT_EQ(listDir(dir), (std::vector<std::string>{"summary.json", "timeseries.csv"}));
  EXPECT_EQ(CsvTable::parse(readFile(dir + "/timeseries.csv"), "csv").getRowCount(), 1u);
  // a whole run with --no-report after a compare: no report of the compare stays either
  ASSERT_EQ(cli({"compare", kGolden + "/short_loading.yaml", "--out", dir}).code, 0);
  ASSERT_EQ(cli({"run", kGolden + "/short_loading.yaml", "--out", dir, "--no-report"}).code, 0);
  EXPECT_EQ(listDir(dir), (std::vector<std::string>{"summary.json", "timeseries.csv"}));
}

TEST(Commands, AReportThatCannotBeWrittenFailsTheRunAndTheSummarySaysSo) {
  // report.html is a folder with a file in it: the report's rename fails (a real failure
  // of the write path, as on a full disk), after timeseries.csv was written
  const std::string dir = freshDir("report_fails");
  std::filesystem::create_directories(dir + "/report.html");
  writeFileAtomic(dir + "/report.html/keep", "x");
  const CliResult r = cli({"run", kGolden + "/short_loading.yaml", "--out", dir});
  EXPECT_EQ(r.code, kExitFailure) << r.err;
  EXPECT_TRUE(has(r.err, "report.html")) << r.err;
  const std::string summary = readFile(dir + "/summary.json");
  EXPECT_EQ(summary.rfind("{\n  \"complete\": false,", 0), 0u) << summary;
  EXPECT_TRUE(has(summary, "\"exit_code\": 1,")) << summary;
  EXPECT_TRUE(has(summary, "\"write_error\": \"cannot ")) << summary;
  // the time series before it is whole: 41 rows of 1 s over 40 s
  EXPECT_EQ(CsvTable::parse(readFile(dir + "/timeseries.csv"), "csv").getRowCount(), 41u);
}

TEST(Commands, AFolderAnotherRunHoldsIsRefusedAndNothingIsWritten) {
  const std::string dir = freshDir("held");
  const OutputFolderLock other_run(dir);
  for (const char* command : {"run", "compare", "hydrostatics"}) {
    const CliResult r = cli({command, kGolden + "/short_loading.yaml", "--out", dir});
    EXPECT_EQ(r.code, kExitBadInput) << command;
    EXPECT_TRUE(has(r.err, "in use by another shipmotion run")) << r.err;
    EXPECT_TRUE(has(r.err, dir)) << r.err;
    EXPECT_EQ(listDir(dir), std::vector<std::string>{OutputFolderLock::fileName()}) << command;
  }
}

TEST(Commands, TheTimeSeriesIsStreamedWhileTheRunGoes) {
  // rows reach the disk as they are produced (under the temporary name) instead of being
  // held as a table until the end: seen here while the run is still going
  const std::string file = freshDir("streamed_input") + ".yaml";
  writeFileAtomic(file, R"(name: streamed
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  damping: {roll_damping_ratio: 0.01}
simulation:
  duration: 5.0e4
  output_interval: 1.0
  initial_offset: {roll_deg: 5.0}
)");
  // 50,001 rows (about 15 MB) if it ran to the end: the watcher below stops it once it has
  // seen 100 kB of them on disk, or gives up when the run ends by itself
  std::atomic<bool> interrupted{false}, done{false};
  RunOptions options;
  options.out_dir = freshDir("streamed");
  options.report = false;
  options.interrupted = &interrupted;
  uintmax_t seen = 0;  // bytes of the growing temporary
  std::thread user([&] {
    while (!done && seen < 100000) {
      std::error_code ec;
      for (const auto& entry : std::filesystem::directory_iterator(options.out_dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(".timeseries.csv.", 0) == 0)
          seen = std::max(seen, std::filesystem::file_size(entry.path(), ec));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    interrupted = true;
  });
  const RunOutcome outcome = runScenario(readScenario(file), options);
  done = true;
  user.join();
  EXPECT_GE(seen, 100000u) << "no rows on disk before the run ended";
  EXPECT_EQ(outcome.exit_code, kExitInterrupted);
  // what was streamed is the file: every row up to the stop, each one whole
  const CsvTable rows = CsvTable::parse(readFile(options.out_dir + "/timeseries.csv"), "csv");
  ASSERT_GT(rows.getRowCount(), 100u);
  // cut short: the rows were on disk while the simulation was still going
  EXPECT_LT(rows.getRowCount(), 50001u);
  for (size_t i = 0; i < rows.getRowCount(); ++i)
    ASSERT_EQ(std::stod(rows.getRow(i)[0]), static_cast<double>(i)) << i;
  EXPECT_EQ(listDir(options.out_dir), (std::vector<std::string>{"summary.json", "timeseries.csv"}));
}

TEST(Commands, ASweepFileIsRunBySweepOnly) {
  const std::string dir = freshDir("sweep_as_scenario");
  for (const char* command : {"run", "compare", "hydrostatics"}) {
    const CliResult r = cli({command, kScenarios + "/cargo_sweep.yaml", "--out", dir});
    EXPECT_EQ(r.code, 2) << command;
    EXPECT_TRUE(has(r.err, "run it with `shipmotion sweep ")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir));
  }
}

TEST(Commands, BadCombinationsExitTwoAndWriteNothing) {
  const std::string base = R"(name: bad
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
)";
  // one triangle: an open surface, which the mesh validation rejects
  const std::string kOpenStl = freshDir("open") + ".stl";
  writeFileAtomic(kOpenStl,
                  "solid open\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                  "vertex 0 1 0\nendloop\nendfacet\nendsolid open\n");
  struct Case {
    std::string name, text, message;
  };
  const std::vector<Case> cases = {
      {"sinks",
       R"(name: bad
vessel:
  hull: {type: wigley, length: 50.0, beam: 5.0, draft: 2.0, depth: 3.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 1.0]
  radii_of_gyration: [2.0, 12.0, 12.0]
)",
       "no floating equilibrium"},
      {"tender_damped",
       base.substr(0, base.find("[0.0, 0.0, 6.0]")) + "[0.0, 0.0, 9.5]\n" +
           "  radii_of_gyration: [7.0, 25.0, 25.0]\n  damping: {roll_damping_ratio: 0.1}\n",
       "roll_damping_ratio = 0.1"},
      {"open_stl",
       base.substr(0, base.find("{type: box")) + "{type: stl, file: " + kOpenStl + "}\n" +
           base.substr(base.find("  mass:")),
       "vessel.hull"},
  };
  for (const Case& c : cases) {
    const std::string file = freshDir("bad_input_" + c.name) + ".yaml";
    writeFileAtomic(file, c.text);
    const std::string dir = freshDir("bad_" + c.name);
    for (const char* command : {"run", "compare"}) {
      const CliResult r = cli({command, file, "--out", dir});
      EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
      EXPECT_TRUE(has(r.err, file)) << r.err;
      EXPECT_TRUE(has(r.err, c.message)) << c.name << ": " << r.err;
      EXPECT_FALSE(std::filesystem::exists(dir)) << c.name;
    }
  }
}

}  // namespace
}  // namespace shipmotion
