// ctest-labels: unit
// the scenario reader: every key mapped to the Scenario (issue 6's example), defaults, time
// functions, relative table files, the shipped scenarios, the echo (bad input:
// scenario_reader_errors_test.cpp; the hull-form checks: scenario_reader_hull_test.cpp)
#include "src/scenario/scenario_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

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

}  // namespace
}  // namespace shipmotion
