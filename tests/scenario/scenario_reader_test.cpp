// ctest-labels: unit
#include "src/scenario/scenario_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

const std::string kDataDir = SHIPMOTION_TEST_DATA_DIR "/scenarios";
const std::string kScenarioDir = SHIPMOTION_SOURCE_DIR "/scenarios";

// the example of issue 6, verbatim keys
const char* kIssueExample = R"(name: quay-loading
environment:
  water_density: 1025.0
  gravity: 9.81
  waves: {type: regular, amplitude: 0.5, period: 8.0, heading_deg: 90}
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [8.0, 25.0, 25.0]
  added_mass: {surge: 5.0e5, sway: 1.0e7, heave: 1.0e7, roll: 1.6e8, pitch: 6.4e9, yaw: 6.4e9}
  damping:
    linear: {heave: 2.0e6, pitch: 1.0e9, yaw: 1.0e8}
    roll_damping_ratio: 0.05
cargo:
  - name: c1
    mass: 50000.0
    size: [12.2, 2.44, 2.59]
    centre_of_gravity: [10.0, 5.0, 11.3]
    load: {time: 10.0, duration: 0.0}
    unload: {time: 300.0, duration: 20.0}
loads:
  - {type: heeling_moment, value: {type: ramp, start: 0.0, duration: 20.0, to: 5.0e5}}
simulation:
  duration: 600.0
  output_interval: 0.1
  integrator: cpodes
  accuracy: 1.0e-6
  start_at_equilibrium: true
  initial_offset: {roll_deg: 0.0, pitch_deg: 0.0, heave_m: 0.0}
compare: [paper, linear]
)";

// a small valid scenario that the bad-input cases edit: two cargo items
const char* kBase = R"(name: base
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
cargo:
  - name: c1
    mass: 50000.0
    size: [12.2, 2.44, 2.59]
    centre_of_gravity: [10.0, 5.0, 11.3]
    load: {time: 10.0, duration: 20.0}
  - name: c2
    mass: 50000.0
    size: [12.2, 2.44, 2.59]
    centre_of_gravity: [-10.0, 5.0, 11.3]
    load: {time: 40.0, duration: 20.0}
simulation:
  duration: 100.0
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string errorOf(const std::string& yaml) {
  try {
    readScenarioFromString(yaml, "case.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string errorOfFile(const std::string& path) {
  try {
    readScenario(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

struct BadCase {
  const char* from;  // text of kBase to replace
  const char* to;
  std::vector<std::string> expected;  // substrings of the message
};

TEST(ScenarioReader, BaseIsValid) { EXPECT_NO_THROW(readScenarioFromString(kBase, "case.yaml")); }

TEST(ScenarioReader, BadInputsNameFileLineKeyValueAndWhatIsAllowed) {
  const std::vector<BadCase> cases = {
      {"  mass: 1.025e7",
       "  mas: 1.025e7",
       {"case.yaml:4:3:", "vessel.mas", "unknown key", "did you mean 'mass'?"}},
      {"vessel:", "vesel:", {"case.yaml:2:1:", "vesel", "did you mean 'vessel'?"}},
      {"  mass: 1.025e7", "  mass: heavy", {"case.yaml:4:9:", "vessel.mass = heavy", "number"}},
      {"  mass: 1.025e7", "  mass: \"1.0e7\"", {"vessel.mass = \"1.0e7\"", "number"}},
      {"  mass: 1.025e7", "  mass: -1", {"vessel.mass = -1", "must be > 0 (kg"}},
      {"  mass: 1.025e7", "  mass: 0", {"vessel.mass = 0", "must be > 0"}},
      {"  mass: 1.025e7\n", "", {"case.yaml:3:", "vessel", "missing required key 'mass'"}},
      {"  mass: 1.025e7", "  mass: 1.025e9", {"vessel.mass = 1.025e9", "would sink", "20500000"}},
      {"    load: {time: 40.0, duration: 20.0}",
       "    load: {time: 40.0, duration: -3}",
       {"case.yaml:16:34:", "cargo[1].load.duration = -3", "must be >= 0"}},
      {"  - name: c2", "  - name: c1", {"cargo[1].name = c1", "duplicate cargo name"}},
      {"    load: {time: 40.0, duration: 20.0}",
       "    load: {time: 40.0, duration: 20.0}\n    unload: {time: 50.0}",
       {"cargo[1].unload.time = 50", "after the load ends", "60 s"}},
      {"    load: {time: 40.0, duration: 20.0}",
       "    load: {time: 25.0, duration: 20.0}",
       {"cargo[1].load", "overlaps the load of 'c1'", "crane 'quay'"}},
      {"    size: [12.2, 2.44, 2.59]\n    centre_of_gravity: [-10.0",
       "    size: [12.2, 2.44]\n    centre_of_gravity: [-10.0",
       {"cargo[1].size = [12.2, 2.44]", "list of 3 numbers"}},
      {"  duration: 100.0",
       "  duration: 100.0\n  output_interval: 0",
       {"simulation.output_interval = 0", "> 0"}},
      {"  duration: 100.0",
       "  duration: 100.0\n  output_interval: 200",
       {"simulation.output_interval = 200", "<= 100"}},
      {"  duration: 100.0", "  duration: -5", {"simulation.duration = -5", "> 0"}},
      {"  duration: 100.0",
       "  duration: 100.0\n  accuracy: 0.5",
       {"simulation.accuracy = 0.5", "> 0 and <= 0.1"}},
      {"  duration: 100.0",
       "  duration: 100.0\n  integrator: rk4",
       {"simulation.integrator = rk4", "allowed: cpodes"}},
      {"  duration: 100.0", "  duration: 100.0\n  integrator: cpode", {"did you mean 'cpodes'?"}},
      {"  duration: 100.0",
       "  duration: 100.0\n  start_at_equilibrium: maybe",
       {"simulation.start_at_equilibrium = maybe", "true or false"}},
      {"  duration: 100.0", "  duration: 100.0\n  duration: 50.0", {"key given twice"}},
      {"name: base",
       "name: base\nenvironment:\n  waves: {type: regular, amplitude: 1, period: 8, heading_deg: "
       "400}",
       {"environment.waves.heading_deg = 400", "<= 360"}},
      {"name: base",
       "name: base\nenvironment:\n  waves: {type: jonswap, significant_height: 2}",
       {"environment.waves", "missing required key 'peak_period'"}},
      {"name: base",
       "name: base\nenvironment:\n  water_density: 10",
       {"environment.water_density = 10", ">= 500"}},
      {"name: base",
       "name: base\nloads:\n  - {type: heeling_moment, value: {type: ramp, duration: -1, to: 5}}",
       {"loads[0].value.duration = -1", ">= 0"}},
      {"name: base",
       "name: base\nloads:\n  - {type: heeling_moment, value: {type: sinus, period: 8}}",
       {"loads[0].value.type = sinus", "did you mean 'sine'?"}},
      {"name: base",
       "name: base\nloads:\n  - {type: heeling_moment, value: {type: sine, amplitude: 1, period: "
       "0}}",
       {"loads[0].value.period = 0", ">= 0.001 s"}},
      {"name: base",
       "name: base\nloads:\n  - {type: heeling, value: 5}",
       {"loads[0].type = heeling", "did you mean 'heeling_moment'?"}},
      {"name: base",
       "name: base\nloads:\n  - {type: force, value: 5}",
       {"loads[0]", "missing required key 'direction'"}},
      {"name: base",
       "name: base\nloads:\n  - {type: heeling_moment, value: {type: table, points: [[0, 1], [0, "
       "2]]}}",
       {"loads[0].value.points[1]", "strictly increasing"}},
      {"name: base",
       "name: base\ncompare: [paper, exact]",
       {"compare[1] = exact", "allowed: paper, linear"}},
      {"name: base",
       "name: base\ntanks:\n  - {name: t1, centre: [0, 5, 2], size: [10, 4, 4], initial_volume: "
       "100}\n"
       "transfers:\n  - {from: t1, to: t2, volume: 10, flow_rate: 1}",
       {"transfers[0].to = t2", "allowed: sea, t1"}},
      {"name: base",
       "name: base\ntanks:\n  - {name: t1, centre: [0, 5, 2], size: [10, 4, 4], initial_volume: "
       "100}\n"
       "transfers:\n  - {from: sea, to: t1, start: 5, volume: 100, flow_rate: 1}",
       {"transfers[0]", "tank 't1' would overflow at t = 105 s", "capacity 160"}},
      {"name: base",
       "name: base\ntanks:\n  - {name: t1, centre: [0, 5, 2], size: [10, 4, 4], initial_volume: "
       "200}",
       {"tanks[0].initial_volume = 200", "<= 160"}},
      {"name: base",
       "name: base\ntanks:\n  - {name: t1, centre: [0, 9, 2], size: [10, 4, 4]}",
       {"tanks[0].centre", "inside the hull"}},
      {"  centre_of_gravity: [0.0, 0.0, 6.0]",
       "  centre_of_gravity: [0.0, 0.0, 6.0]\n  radii_of_gyration: [30, 5, 5]",
       {"vessel.radii_of_gyration", "triangle inequality"}},
      {"  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}",
       "  hull: {type: barge, length: 100.0, beam: 20.0, depth: 10.0}",
       {"vessel.hull.type = barge", "allowed: box, wigley, stl"}},
      {"  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}",
       "  hull: {type: stl, file: nowhere.stl}",
       {"vessel.hull.file = nowhere.stl", "no such file"}},
      {"name: base", "name: base/../x", {"name = base/../x", "letters, digits"}},
      // names that would write into the output folder's parent or the folder itself
      {"name: base", "name: \"..\"", {"case.yaml:1:7: name = \"..\"", "not '.' or '..'"}},
      {"name: base", "name: \".\"", {"case.yaml:1:7: name = \".\"", "not '.' or '..'"}},
      {"name: base", "name: ..", {"name = ..", "not '.' or '..'"}},
      // derived quantities that overflow fail at the key that caused them
      {"  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}",
       "  hull: {type: box, length: 1e300, beam: 20.0, depth: 10.0}",
       {"case.yaml:3:", "vessel.hull.length = 1e300", "must be finite numbers"}},
      {"  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}",
       "  hull: {type: box, length: 100.0, beam: 1e200, depth: 10.0}",
       {"vessel.hull.beam = 1e200", "must be finite numbers"}},
      {"  centre_of_gravity: [0.0, 0.0, 6.0]",
       "  centre_of_gravity: [0.0, 0.0, 6.0]\n  radii_of_gyration: [1e160, 1e160, 1e160]",
       {"case.yaml:6:", "vessel.radii_of_gyration", "not a finite number"}},
      // a load faster than anything the integrator resolves
      {"name: base",
       "name: base\nloads:\n  - {type: heeling_moment, value: {type: sine, amplitude: 1e6, "
       "period: 1e-300}}",
       {"case.yaml:3:", "loads[0].value.period = 1e-300", "must be >= 0.001 s"}},
      {"name: base",
       "name: base\nloads:\n  - {type: heeling_moment, value: {type: cosine, amplitude: 1e6, "
       "period: 0.0005}}",
       {"loads[0].value.period = 0.0005", "must be >= 0.001 s"}},
      {"    centre_of_gravity: [10.0, 5.0, 11.3]",
       "    centre_of_gravity: [10.0, 12.0, 11.3]",
       {"case.yaml:10:24: cargo[0].centre_of_gravity = [10.0, 12.0, 11.3]: ",
        "'c1' lies outside the hull's footprint (|x| <= 50 m, |y| <= 10 m)",
        "set cargo[0].allow_outside_footprint: true for an item that overhangs on purpose"}},
      {"    centre_of_gravity: [-10.0, 5.0, 11.3]",
       "    centre_of_gravity: [-50.5, 5.0, 11.3]",
       {"case.yaml:15:", "cargo[1].centre_of_gravity = [-50.5, 5.0, 11.3]",
        "outside the hull's footprint (|x| <= 50 m", "cargo[1].allow_outside_footprint: true"}},
      {"    load: {time: 10.0, duration: 20.0}",
       "    load: {time: 10.0, duration: 20.0}\n    allow_outside_footprint: maybe",
       {"cargo[0].allow_outside_footprint = maybe", "true or false"}},
  };
  for (const auto& c : cases) {
    const std::string message = errorOf(replaced(kBase, c.from, c.to));
    for (const auto& part : c.expected)
      EXPECT_NE(message.find(part), std::string::npos)
          << "expected '" << part << "' in: " << message << "\n(case: " << c.to << ")";
  }
}

TEST(ScenarioReader, CargoOutsideTheFootprintNeedsTheOverride) {
  // on the 100 x 20 box: y = 12 overhangs the side by 2 m, x = 51 the bow by 1 m
  for (const char* cog : {"[10.0, 12.0, 11.3]", "[51.0, 0.0, 11.3]", "[-10.0, -10.5, 11.3]"}) {
    const std::string moved = replaced(kBase, "[10.0, 5.0, 11.3]", cog);
    EXPECT_NE(errorOf(moved).find("outside the hull's footprint"), std::string::npos) << cog;
    const Scenario s = readScenarioFromString(
        replaced(moved, "    load: {time: 10.0, duration: 20.0}",
                 "    load: {time: 10.0, duration: 20.0}\n    allow_outside_footprint: true"),
        "case.yaml");
    EXPECT_TRUE(s.cargo[0].allow_outside_footprint) << cog;
    EXPECT_FALSE(s.cargo[1].allow_outside_footprint) << cog;
  }
  // on the edge is inside
  EXPECT_NO_THROW(readScenarioFromString(
      replaced(kBase, "[10.0, 5.0, 11.3]", "[50.0, -10.0, 11.3]"), "case.yaml"));
}

TEST(ScenarioReader, CargoOverAWigleyHullIsCheckedAgainstTheHalfBreadthAtItsX) {
  // L = 100, B = 10: at x = 25 the deck half-breadth is 5 (1 - 0.5^2) = 3.75 m
  const std::string wigley = replaced(
      replaced(replaced(kBase, "{type: box, length: 100.0, beam: 20.0, depth: 10.0}",
                        "{type: wigley, length: 100.0, beam: 10.0, draft: 4.0, depth: 6.0}"),
               "  mass: 1.025e7", "  mass: 1.0e6"),
      "[-10.0, 5.0, 11.3]", "[-10.0, 2.0, 8.0]");
  const std::string outside = replaced(wigley, "[10.0, 5.0, 11.3]", "[25.0, 3.8, 8.0]");
  const std::string message = errorOf(outside);
  EXPECT_NE(message.find("case.yaml:10:24: cargo[0].centre_of_gravity = [25.0, 3.8, 8.0]: "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("(|x| <= 50 m, |y| <= (B/2)(1 - (2x/L)^2) = 3.75 m at this x)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("cargo[0].allow_outside_footprint: true"), std::string::npos) << message;
  EXPECT_NO_THROW(readScenarioFromString(replaced(wigley, "[10.0, 5.0, 11.3]", "[25.0, -3.7, 8.0]"),
                                         "case.yaml"));
  EXPECT_NO_THROW(readScenarioFromString(
      replaced(outside, "    load: {time: 10.0, duration: 20.0}",
               "    load: {time: 10.0, duration: 20.0}\n    allow_outside_footprint: true"),
      "case.yaml"));
}

TEST(ScenarioReader, TanksInAWigleyHullAreCheckedAgainstItsForm) {
  // L = 100, B = 10, T = 4, D = 6: half-breadth (B/2)(1 - (2x/L)^2)(1 - ((T - z)/T)^2) below
  // the draft, wall-sided above it
  const std::string wigley = replaced(
      replaced(replaced(kBase, "{type: box, length: 100.0, beam: 20.0, depth: 10.0}",
                        "{type: wigley, length: 100.0, beam: 10.0, draft: 4.0, depth: 6.0}"),
               "  mass: 1.025e7", "  mass: 1.0e6"),
      "[-10.0, 5.0, 11.3]", "[-10.0, 2.0, 8.0]");
  const auto withTank = [&](const std::string& centre, const std::string& size) {
    return replaced(
        replaced(wigley, "[10.0, 5.0, 11.3]", "[10.0, 2.0, 8.0]"), "simulation:",
        "tanks:\n  - {name: t1, centre: " + centre + ", size: " + size + "}\nsimulation:");
  };
  // the issue's example: 500 m outside the hull
  EXPECT_NE(errorOf(withTank("[500, 0, 3]", "[4, 2, 2]")).find("tanks[0].centre = [500, 0, 3]"),
            std::string::npos);
  // inside the 100 x 10 x 6 box around the hull, but outside its form: at x from -2 to 2 and
  // z from 2 to 4 the least half-breadth is 5 (1 - (4/100)^2)(1 - (2/4)^2) = 3.744 m (x = 2,
  // z = 2); a tank to |y| = 4 leaves it
  const std::string message = errorOf(withTank("[0, 3, 3]", "[4, 2, 2]"));
  EXPECT_NE(message.find("tanks[0].centre = [0, 3, 3]"), std::string::npos) << message;
  EXPECT_NE(message.find("inside the Wigley hull"), std::string::npos) << message;
  EXPECT_NE(message.find("|y| = 4 m"), std::string::npos) << message;
  EXPECT_NE(message.find("only 3.744 m"), std::string::npos) << message;
  // to |y| = 3.7 it is inside; at x from 23 to 27 the breadth falls by (1 - 0.54^2) = 0.7084:
  // 3.75 x 0.7084 = 2.66 m < 3.7 m
  EXPECT_NO_THROW(readScenarioFromString(withTank("[0, 2.7, 3]", "[4, 2, 2]"), "case.yaml"));
  EXPECT_NE(errorOf(withTank("[25, 2.7, 3]", "[4, 2, 2]")).find("inside the Wigley hull"),
            std::string::npos);
  // above the draft the hull is wall-sided: the waterline half-breadth 5 m at midship
  EXPECT_NO_THROW(readScenarioFromString(withTank("[0, 3.9, 5]", "[4, 2, 2]"), "case.yaml"));
}

TEST(ScenarioReader, AFileStemThatWouldLeaveTheOutputFolderIsRefused) {
  // "...yaml" has the stem "..": without a name key, results would go to out/../
  const auto dir = ::shipmotion::testing::testTempRoot() / "shipmotion_reader_test_stem";
  std::filesystem::create_directories(dir);
  const std::string body = replaced(kBase, "name: base\n", "");
  for (const char* file : {"...yaml", "..yaml"}) {
    const auto path = dir / file;
    std::ofstream(path) << body;
    const std::string message = errorOfFile(path.string());
    EXPECT_NE(message.find(path.string() + ": name = '"), std::string::npos) << message;
    EXPECT_NE(message.find("file name's stem"), std::string::npos) << message;
    EXPECT_NE(message.find("add a 'name' key"), std::string::npos) << message;
  }
  // with a name key the file name does not matter
  std::ofstream(dir / "...yaml") << kBase;
  EXPECT_EQ(readScenario((dir / "...yaml").string()).name, "base");
  std::filesystem::remove_all(dir);
}

TEST(ScenarioReader, CargoOverAnStlHullIsNotChecked) {
  // the reader does not know an STL hull's plan: any (x, y) is accepted
  const auto stl = ::shipmotion::testing::testTempRoot() / "shipmotion_reader_test_cube.stl";
  {
    std::ofstream out(stl);
    out << "solid cube\n";
    // the unit cube's 12 triangles, outward normals
    const int faces[6][4][3] = {
        {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
        {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
        {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
    const int triangles[2][3] = {{0, 1, 2}, {0, 2, 3}};  // of each face's quad
    for (const auto& f : faces) {
      for (const auto& tri : triangles) {
        out << "facet normal 0 0 0\nouter loop\n";
        for (int k : tri) out << "vertex " << f[k][0] << " " << f[k][1] << " " << f[k][2] << "\n";
        out << "endloop\nendfacet\n";
      }
    }
    out << "endsolid cube\n";
  }
  const std::string text =
      replaced(replaced(kBase, "{type: box, length: 100.0, beam: 20.0, depth: 10.0}",
                        "{type: stl, file: " + stl.string() + "}"),
               "  centre_of_gravity: [0.0, 0.0, 6.0]",
               "  centre_of_gravity: [0.0, 0.0, 6.0]\n  radii_of_gyration: [7.0, 25.0, 25.0]");
  const Scenario s = readScenarioFromString(
      replaced(text, "[10.0, 5.0, 11.3]", "[10.0, 40.0, 11.3]"), "case.yaml");
  EXPECT_EQ(s.cargo[0].centre_of_gravity.y(), 40.0);
  EXPECT_FALSE(s.cargo[0].allow_outside_footprint);
  std::filesystem::remove(stl);
}

TEST(ScenarioReader, SyntaxErrorHasLineAndColumn) {
  const std::string message = errorOfFile(kDataDir + "/syntax_error.yaml");
  EXPECT_NE(message.find("syntax_error.yaml:4:"), std::string::npos) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
}

TEST(ScenarioReader, MissingFiles) {
  const std::string missing = errorOfFile(kDataDir + "/no_such_scenario.yaml");
  EXPECT_NE(missing.find("no_such_scenario.yaml: cannot read the file (no such file)"),
            std::string::npos)
      << missing;
  const std::string table = errorOfFile(kDataDir + "/missing_table.yaml");
  EXPECT_NE(table.find("missing_table.yaml:7:"), std::string::npos) << table;
  EXPECT_NE(table.find("loads[0].value.file = no_such_table.csv: no such file"), std::string::npos)
      << table;
}

TEST(ScenarioReader, BadValueInFileNamesFileLineAndKey) {
  const std::string message = errorOfFile(kDataDir + "/bad_mass.yaml");
  EXPECT_NE(message.find("bad_mass.yaml:4:9: vessel.mass = -5.0: must be > 0 (kg"),
            std::string::npos)
      << message;
}

TEST(ScenarioReader, TableFileIsRelativeToTheScenario) {
  const Scenario s = readScenario(kDataDir + "/table_load.yaml");
  ASSERT_EQ(s.loads.size(), 1u);
  EXPECT_DOUBLE_EQ(s.loads[0].value->value(5.0), 5.0e4);
  EXPECT_DOUBLE_EQ(s.loads[0].value->value(30.0), 1.0e5);
}

TEST(ScenarioReader, IssueExampleMapsEveryKey) {
  const Scenario s = readScenarioFromString(kIssueExample, "example.yaml");
  EXPECT_EQ(s.name, "quay-loading");
  EXPECT_EQ(s.environment.water_density, 1025.0);
  EXPECT_EQ(s.environment.gravity, 9.81);
  const WaveSpec& w = s.environment.waves;
  EXPECT_EQ(w.type, WaveSpec::Type::kRegular);
  EXPECT_EQ(w.amplitude, 0.5);
  EXPECT_EQ(w.period, 8.0);
  EXPECT_NEAR(w.heading, kPi / 2, 1e-15);
  const VesselSpec& v = s.vessel;
  EXPECT_EQ(v.hull.type, HullSpec::Type::kBox);
  EXPECT_EQ(v.hull.length, 100.0);
  EXPECT_EQ(v.hull.beam, 20.0);
  EXPECT_EQ(v.hull.depth, 10.0);
  EXPECT_EQ(v.mass, 1.025e7);
  EXPECT_EQ(v.centre_of_gravity, Vector3(0.0, 0.0, 6.0));
  // inertia = m r^2 on the diagonal
  EXPECT_DOUBLE_EQ(v.inertia(0, 0), 1.025e7 * 64.0);
  EXPECT_DOUBLE_EQ(v.inertia(1, 1), 1.025e7 * 625.0);
  EXPECT_DOUBLE_EQ(v.inertia(2, 2), 1.025e7 * 625.0);
  EXPECT_EQ(v.inertia(0, 1), 0.0);
  Vector6 added;
  added << 5.0e5, 1.0e7, 1.0e7, 1.6e8, 6.4e9, 6.4e9;
  EXPECT_EQ(v.added_mass, added);
  Vector6 linear;
  linear << 0.0, 0.0, 2.0e6, 0.0, 1.0e9, 1.0e8;
  EXPECT_EQ(v.damping.linear, linear);
  EXPECT_EQ(v.damping.quadratic, Vector6::Zero());
  ASSERT_TRUE(v.damping.roll_damping_ratio.has_value());
  EXPECT_EQ(*v.damping.roll_damping_ratio, 0.05);
  ASSERT_EQ(s.cargo.size(), 1u);
  const CargoSpec& c = s.cargo[0];
  EXPECT_EQ(c.name, "c1");
  EXPECT_EQ(c.mass, 50000.0);
  EXPECT_EQ(c.size, Vector3(12.2, 2.44, 2.59));
  EXPECT_EQ(c.centre_of_gravity, Vector3(10.0, 5.0, 11.3));
  EXPECT_EQ(c.load.time, 10.0);
  EXPECT_EQ(c.load.duration, 0.0);
  ASSERT_TRUE(c.unload.has_value());
  EXPECT_EQ(c.unload->time, 300.0);
  EXPECT_EQ(c.unload->duration, 20.0);
  EXPECT_FALSE(c.ship_crane);
  EXPECT_EQ(c.crane, "quay");
  EXPECT_FALSE(c.allow_outside_footprint);
  ASSERT_EQ(s.loads.size(), 1u);
  EXPECT_EQ(s.loads[0].type, LoadSpec::Type::kHeelingMoment);
  EXPECT_EQ(s.loads[0].name, "heeling_moment");
  EXPECT_DOUBLE_EQ(s.loads[0].value->value(10.0), 2.5e5);  // ramp from 0 (default) to 5e5
  EXPECT_DOUBLE_EQ(s.loads[0].value->value(30.0), 5.0e5);
  EXPECT_EQ(s.simulation.duration, 600.0);
  EXPECT_EQ(s.simulation.output_interval, 0.1);
  EXPECT_EQ(s.simulation.integrator, "cpodes");
  EXPECT_EQ(s.simulation.accuracy, 1e-6);
  EXPECT_TRUE(s.simulation.start_at_equilibrium);
  EXPECT_EQ(s.simulation.initial_offset, Vector3::Zero());
  EXPECT_EQ(s.compare, (std::vector<std::string>{"paper", "linear"}));
}

TEST(ScenarioReader, DefaultsAreFilled) {
  const Scenario s = readScenarioFromString(R"(vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.0e7
  centre_of_gravity: [0.0, 0.0, 6.0]
simulation:
  initial_offset: {roll_deg: 5.0}
)",
                                            "dir/defaults.yaml");
  EXPECT_EQ(s.name, "defaults");  // the file stem
  EXPECT_EQ(s.environment.water_density, 1025.0);
  EXPECT_EQ(s.environment.waves.type, WaveSpec::Type::kNone);
  EXPECT_DOUBLE_EQ(s.vessel.inertia(0, 0), 1.0e7 * 7.0 * 7.0);    // 0.35 B
  EXPECT_DOUBLE_EQ(s.vessel.inertia(1, 1), 1.0e7 * 25.0 * 25.0);  // 0.25 L
  EXPECT_EQ(s.vessel.added_mass, Vector6::Zero());
  EXPECT_FALSE(s.vessel.damping.roll_damping_ratio.has_value());
  EXPECT_EQ(s.simulation.duration, 60.0);
  EXPECT_EQ(s.simulation.output_interval, 0.1);
  EXPECT_NEAR(s.simulation.initial_offset[0], 5.0 * kPi / 180.0, 1e-15);
  EXPECT_NEAR(s.simulation.capsize_heel, kPi / 2, 1e-15);
  EXPECT_TRUE(s.compare.empty());
}

TEST(ScenarioReader, TimeFunctionsOfEveryType) {
  const Scenario s = readScenarioFromString(R"(vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.0e7
  centre_of_gravity: [0.0, 0.0, 6.0]
loads:
  - {type: heeling_moment, value: 3.0}
  - {type: heeling_moment, value: {type: step, time: 10.0, value: 5.0, before: 1.0}}
  - {type: trimming_moment, value: {type: sine, amplitude: 2.0, period: 8.0, phase_deg: 90}}
  - {type: yaw_moment, value: {type: cosine, amplitude: 2.0, period: 8.0, mean: 1.0}}
  - {type: moment, direction: [0, 0, 2], value: {type: table, points: [[0, 0], [10, 10]]}}
  - {type: force, direction: [0, 1, 0], point: [0, 0, 8], frame: world,
     value: {type: sum, terms: [1.0, {type: scale, factor: 2.0, function: {type: constant, value: 3.0}}]}}
  - {type: thrust, value: 1.0e5, point: [-50, 0, 2]}
  - {type: wind, wind_speed: 20.0, lateral_area: 500.0, lever: 6.0}
)",
                                            "tf.yaml");
  ASSERT_EQ(s.loads.size(), 8u);
  EXPECT_EQ(s.loads[1].name, "heeling_moment_2");  // unnamed loads of one type are numbered
  EXPECT_EQ(s.loads[0].value->value(100.0), 3.0);
  EXPECT_EQ(s.loads[1].value->value(5.0), 1.0);
  EXPECT_EQ(s.loads[1].value->value(15.0), 5.0);
  EXPECT_NEAR(s.loads[2].value->value(0.0), 2.0, 1e-12);  // sin(90 deg)
  EXPECT_NEAR(s.loads[3].value->value(0.0), 3.0, 1e-12);
  EXPECT_EQ(s.loads[4].direction, Vector3::UnitZ());
  EXPECT_NEAR(s.loads[4].value->value(5.0), 5.0, 1e-12);
  EXPECT_TRUE(s.loads[5].world_frame);
  EXPECT_EQ(s.loads[5].point, Vector3(0, 0, 8));
  EXPECT_EQ(s.loads[5].value->value(0.0), 7.0);
  EXPECT_EQ(s.loads[6].direction, Vector3::UnitX());
  EXPECT_EQ(s.loads[7].type, LoadSpec::Type::kWind);
  EXPECT_EQ(s.loads[7].value->value(0.0), 1.0);
  EXPECT_EQ(s.loads[7].lateral_area, 500.0);
}

TEST(ScenarioReader, ShippedScenariosAreValid) {
  for (const char* name :
       {"quay_loading", "roll_decay", "regular_waves", "jonswap", "ballast_transfer"})
    EXPECT_NO_THROW(readScenario(kScenarioDir + "/" + name + ".yaml")) << name;
}

TEST(ScenarioReader, EchoIsDeterministicAndInFileUnits) {
  const Scenario a = readScenarioFromString(kIssueExample, "example.yaml");
  const Scenario b = readScenarioFromString(kIssueExample, "example.yaml");
  const Json echo = scenarioToJson(a);
  EXPECT_EQ(dumpJson(echo), dumpJson(scenarioToJson(b)));
  EXPECT_EQ(echo["environment"]["waves"]["heading_deg"].get<double>(), 90.0) << echo;
  // the time function as written, its numbers read as doubles
  EXPECT_EQ(dumpJsonLine(echo["loads"][0]["value"]),
            R"({"type":"ramp","start":0.0,"duration":20.0,"to":500000.0})");
}

TEST(EditDistance, SuggestsCloseWords) {
  EXPECT_EQ(editDistance("mass", "mass"), 0);
  EXPECT_EQ(editDistance("mas", "mass"), 1);
  EXPECT_EQ(editDistance("msas", "mass"), 1);  // swapped neighbours
  EXPECT_EQ(closestMatch("duraton", {"duration", "output_interval"}), "duration");
  EXPECT_EQ(closestMatch("zzzz", {"duration", "output_interval"}), "");
}

}  // namespace
}  // namespace shipmotion
