// ctest-labels: unit
// the scenario reader's bad input: every message names the file, line, key, value and what
// is allowed (scenario_reader_hull_test.cpp: cargo and tanks against the hull's form)
#include "src/scenario/scenario_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/reader_scenario.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

const std::string kDataDir = SHIPMOTION_TEST_DATA_DIR "/scenarios";

using testing::kReaderBase;
using testing::readerErrorOf;
using testing::replaced;

std::string errorOfFile(const std::string& path) {
  try {
    readScenario(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

struct BadCase {
  const char* from;  // text of kReaderBase to replace
  const char* to;
  std::vector<std::string> expected;  // substrings of the message
};

TEST(ScenarioReader, BaseIsValid) {
  EXPECT_NO_THROW(readScenarioFromString(kReaderBase, "case.yaml"));
}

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
       {"simulation.integrator = rk4", "allowed: auto, cpodes"}},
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
    const std::string message = readerErrorOf(replaced(kReaderBase, c.from, c.to));
    for (const auto& part : c.expected)
      EXPECT_NE(message.find(part), std::string::npos)
          << "expected '" << part << "' in: " << message << "\n(case: " << c.to << ")";
  }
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

TEST(ScenarioReader, AFileStemThatWouldLeaveTheOutputFolderIsRefused) {
  // "...yaml" has the stem "..": without a name key, results would go to out/../
  const auto dir = ::shipmotion::testing::testTempRoot() / "shipmotion_reader_test_stem";
  std::filesystem::create_directories(dir);
  const std::string body = replaced(kReaderBase, "name: base\n", "");
  for (const char* file : {"...yaml", "..yaml"}) {
    const auto path = dir / file;
    std::ofstream(path) << body;
    const std::string message = errorOfFile(path.string());
    EXPECT_NE(message.find(path.string() + ": name = '"), std::string::npos) << message;
    EXPECT_NE(message.find("file name's stem"), std::string::npos) << message;
    EXPECT_NE(message.find("add a 'name' key"), std::string::npos) << message;
  }
  // with a name key the file name does not matter
  std::ofstream(dir / "...yaml") << kReaderBase;
  EXPECT_EQ(readScenario((dir / "...yaml").string()).name, "base");
  std::filesystem::remove_all(dir);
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
