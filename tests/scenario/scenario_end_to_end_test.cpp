// ctest-labels: regression
// End to end through the command line, with the defaults: every shipped scenario, and an STL
// variant of each hull type (the box and the Wigley hull written as STL from their meshes),
// which must run as the same hull given by its dimensions does. And `validate` builds the
// model as `run` does: what one refuses, the other refuses too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "src/app/cli.h"
#include "src/core/output_files.h"
#include "src/geometry/hull_mesh.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

namespace fs = std::filesystem;

using testing::cli;
using testing::CliResult;

// a fresh folder under the temporary directory
fs::path freshDir(const std::string& name) {
  const fs::path dir = testing::freshTestDir(name);
  fs::create_directories(dir);
  return dir;
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// the last row's value of a timeseries.csv column
double lastValue(const fs::path& csv, const std::string& column) {
  std::ifstream in(csv);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<std::string> names, values;
  std::stringstream h(header), v(last);
  for (std::string cell; std::getline(h, cell, ',');) names.push_back(cell);
  for (std::string cell; std::getline(v, cell, ',');) values.push_back(cell);
  for (size_t i = 0; i < names.size() && i < values.size(); ++i)
    if (names[i] == column) return std::stod(values[i]);
  ADD_FAILURE() << "no column " << column << " in " << csv;
  return NAN;
}

TEST(EndToEnd, EveryShippedScenarioValidatesAndRunsWithTheDefaults) {
  const fs::path out = freshDir("shipped");
  int scenarios = 0;
  for (const auto& entry : fs::directory_iterator(SHIPMOTION_SOURCE_DIR "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string file = entry.path().string();
    const CliResult validate = cli({"validate", file});
    EXPECT_EQ(validate.code, 0) << file << ": " << validate.err;
    if (validate.out.find("sweep of") != std::string::npos) continue;  // run by `sweep`
    ++scenarios;
    const fs::path dir = out / entry.path().stem();
    const CliResult run = cli({"compare", file, "--out", dir.string(), "--no-report"});
    EXPECT_EQ(run.code, 0) << file << ": " << run.err;
    EXPECT_TRUE(fs::exists(dir / "timeseries.csv")) << file;
    EXPECT_TRUE(fs::exists(dir / "summary.json")) << file;
  }
  EXPECT_GE(scenarios, 5);
  fs::remove_all(out);
}

struct HullCase {
  const char* name;
  const char* hull;  // the hull given by its dimensions
  HullMesh mesh;     // the same hull's mesh, as the program builds it
};

// a scenario around a hull: defaults everywhere (calm-water resistance on, with
// surge_form_factor 0) and a thrust, so that the resistance matters
std::string scenarioWith(const std::string& name, const std::string& hull, double mass) {
  return "name: " + name + "\nvessel:\n  hull: " + hull + "\n  mass: " + formatNumber(mass) +
         "\n  centre_of_gravity: [0.0, 0.0, 3.0]\n  radii_of_gyration: [3.5, 25.0, 25.0]\n"
         "loads:\n  - {type: thrust, value: 2.0e5, point: [0.0, 0.0, 3.0]}\n"
         "simulation: {duration: 60.0, output_interval: 1.0}\ncompare: [paper, linear]\n";
}

TEST(EndToEnd, AnStlVariantOfEachHullTypeRunsAsTheHullItMeshes) {
  const fs::path dir = freshDir("stl");
  // 100 x 10 x 8 box at draft 4 m; Wigley of the same main dimensions at its design draft
  // (V = 4 L B T / 9)
  const std::vector<HullCase> cases = {
      {"box", "{type: box, length: 100.0, beam: 10.0, depth: 8.0}", makeBoxHull(100.0, 10.0, 8.0)},
      {"wigley", "{type: wigley, length: 100.0, beam: 10.0, draft: 4.0, depth: 8.0}",
       makeWigleyHull(100.0, 10.0, 4.0, 8.0, 40)}};
  const std::vector<double> masses = {1025.0 * 100.0 * 10.0 * 4.0,
                                      1025.0 * 4.0 * 100.0 * 10.0 * 4.0 / 9.0};
  for (size_t i = 0; i < cases.size(); ++i) {
    const HullCase& c = cases[i];
    const fs::path stl = dir / (std::string(c.name) + ".stl");
    writeStlAscii(c.mesh, stl.string());
    // the runs go to <hull>_given/ and <hull>_stl/ beside the files
    const fs::path given = dir / (std::string(c.name) + "_given.yaml");
    const fs::path meshed = dir / (std::string(c.name) + "_stl.yaml");
    writeText(given, scenarioWith("given", c.hull, masses[i]));
    writeText(meshed, scenarioWith("meshed", "{type: stl, file: " + stl.string() + "}", masses[i]));
    for (const fs::path& file : {given, meshed}) {
      const CliResult validate = cli({"validate", file.string()});
      EXPECT_EQ(validate.code, 0) << c.name << ": " << validate.err;
      const CliResult run = cli({"run", file.string(), "--out", (dir / "run").string()});
      EXPECT_EQ(run.code, 0) << c.name << ": " << run.err;
      const fs::path out = dir / file.stem();
      const CliResult compare = cli({"compare", file.string(), "--out", out.string()});
      EXPECT_EQ(compare.code, 0) << c.name << ": " << compare.err;
      EXPECT_TRUE(fs::exists(out / "report.html")) << c.name;
    }
    // the same hull, the same motion: the STL's resistance takes the waterline length from
    // the mesh, L for both forms (their ends lie on the waterline), and the same wetted
    // surface; the STL's coordinates are written to 17 digits, so only the integrator's
    // tolerance (1e-6) separates the runs
    const fs::path given_csv = dir / given.stem() / "timeseries.csv";
    const fs::path meshed_csv = dir / meshed.stem() / "timeseries.csv";
    const double u = lastValue(given_csv, "u_m_s");
    EXPECT_GT(u, 0.5) << c.name;  // the thrust has the hull moving: the resistance acts
    EXPECT_NEAR(lastValue(meshed_csv, "u_m_s"), u, 1e-5 * u) << c.name;
    EXPECT_NEAR(lastValue(meshed_csv, "x_m"), lastValue(given_csv, "x_m"),
                1e-5 * lastValue(given_csv, "x_m"))
        << c.name;
  }
  fs::remove_all(dir);
}

TEST(EndToEnd, ValidateRefusesWhatRunRefuses) {
  const fs::path dir = freshDir("validate");
  // a binary STL hull with a NaN vertex: the mesh is read when the model is built
  HullMesh broken = makeBoxHull(100.0, 10.0, 8.0);
  broken.vertices[0].x() = NAN;
  writeStlBinary(broken, (dir / "nan.stl").string());
  // a tank 500 m outside an STL hull's mesh
  writeStlAscii(makeBoxHull(100.0, 10.0, 8.0), (dir / "box.stl").string());
  const std::string stl_nan = scenarioWith("nan", "{type: stl, file: nan.stl}", 4.1e6);
  const std::string stl_tank = scenarioWith("tank", "{type: stl, file: box.stl}", 4.1e6) +
                               "tanks:\n  - {name: t1, centre: [500, 0, 3], size: [4, 2, 2]}\n";
  struct Case {
    const char* file;
    std::string text;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {"nan.yaml", stl_nan, {"vessel.hull.file", "nan.stl", "NaN"}},
      {"tank.yaml", stl_tank, {"tanks[0].centre = [500, 0, 3]", "inside the hull"}}};
  for (const Case& c : cases) {
    const fs::path file = dir / c.file;
    writeText(file, c.text);
    const fs::path out = dir / "out";
    const CliResult validate = cli({"validate", file.string()});
    const CliResult run = cli({"run", file.string(), "--out", out.string()});
    EXPECT_EQ(validate.code, 2) << c.file << ": " << validate.out;
    EXPECT_EQ(run.code, 2) << c.file << ": " << run.err;
    for (const std::string& word : c.expected) {
      EXPECT_NE(validate.err.find(word), std::string::npos) << word << " in " << validate.err;
      EXPECT_NE(run.err.find(word), std::string::npos) << word << " in " << run.err;
    }
    EXPECT_FALSE(fs::exists(out)) << c.file << ": nothing written";
  }
  fs::remove_all(dir);
}

TEST(EndToEnd, NegativeGmWarnsOnStderrAndInTheReportWithTheAngleOfLoll) {
  const fs::path dir = freshDir("loll");
  // the 100 x 20 x 10 box at draft 5 m with KG = 9.5 m: GM_T = 2.5 + 6.667 - 9.5 = -0.333 m;
  // wall-sided, tan^2(phi) = -2 GM / BM = 0.1: the angle of loll is 17.548 deg
  const std::string text =
      "name: loll\nvessel:\n  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}\n"
      "  mass: 1.025e7\n  centre_of_gravity: [0.0, 0.0, 9.5]\n"
      "simulation: {duration: 10.0, output_interval: 1.0}\ncompare: [paper, linear]\n";
  const fs::path file = dir / "loll.yaml";
  writeText(file, text);
  const double angle = 180.0 / M_PI * std::atan(std::sqrt(0.1));
  // the starboard and port angles of the warning, e.g. "is 17.5 deg to starboard and -17.5"
  const auto angles = [](const std::string& err) {
    const size_t at = err.find("returns to zero, is ");
    if (at == std::string::npos) return std::pair<double, double>(NAN, NAN);
    const char* figures = err.c_str() + at + 20;
    char* end = nullptr;
    const double starboard = std::strtod(figures, &end);
    const size_t and_at = err.find(" and ", at);
    return std::pair<double, double>(starboard, std::strtod(err.c_str() + and_at + 5, nullptr));
  };
  for (const char* command : {"validate", "compare", "hydrostatics"}) {
    std::vector<std::string> args = {command, file.string()};
    if (std::string(command) != "validate")
      args.insert(args.end(), {"--out", (dir / command).string()});
    const CliResult r = cli(args);
    EXPECT_EQ(r.code, 0) << command << ": " << r.err;
    EXPECT_NE(r.err.find("warning: GM_T = -0.3333333333 m < 0 at t = 0"), std::string::npos)
        << command << ": " << r.err;
    // the warning's figures have 10 digits; the bisection stops at 1e-8 rad (6e-7 deg)
    const auto [starboard, port] = angles(r.err);
    EXPECT_NEAR(starboard, angle, 1e-5) << command << ": " << r.err;
    EXPECT_NEAR(port, -angle, 1e-5) << command << ": " << r.err;
  }
  std::ifstream report(dir / "compare" / "report.html");
  const std::string html((std::istreambuf_iterator<char>(report)),
                         std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("angle of loll"), std::string::npos);
  std::ifstream json(dir / "hydrostatics" / "hydrostatics.json");
  const std::string text_json((std::istreambuf_iterator<char>(json)),
                              std::istreambuf_iterator<char>());
  const size_t at = text_json.find("\"angle_of_loll_deg\": [");
  ASSERT_NE(at, std::string::npos) << text_json;
  EXPECT_NEAR(std::strtod(text_json.c_str() + at + 22, nullptr), angle, 1e-5);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shipmotion
