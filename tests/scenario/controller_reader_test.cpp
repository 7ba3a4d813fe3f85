// ctest-labels: unit
// The controllers section: the issue's example keys as spelled, the defaults, and every bad
// input the issue lists: a clear error naming the controller's key (file:line:column), exit 2
// and nothing written.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "tests/support/cli_runner.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

namespace fs = std::filesystem;

// the issue's example, verbatim, on a box barge
const std::string kHead = R"(name: ctl
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.0e7
  centre_of_gravity: [0.0, 0.0, 6.0]
tanks:
  - {name: wing_port, centre: [0.0, 6.0, 2.0], size: [20.0, 3.0, 4.0], initial_volume: 120.0}
  - {name: wing_stbd, centre: [0.0, -6.0, 2.0], size: [20.0, 3.0, 4.0], initial_volume: 120.0}
simulation: {duration: 20.0}
)";
const std::string kExample = R"(controllers:
  - name: anti_heel
    signal: roll_deg          # any column of timeseries.csv, in that column's unit
    setpoint: 0.0             # a time function
    law: {type: pid, kp: 0.5, ki: 0.05, kd: 0.0}   # command per unit of (setpoint - signal)
    actuator: {type: pump, from: wing_port, to: wing_stbd, max_flow: 3.0}   # m^3/s; > 0 pumps from -> to
    sample_period: 0.1        # s
)";

TEST(ControllerReader, ReadsTheIssueExample) {
  const Scenario s = readScenarioFromString(kHead + kExample, "ctl.yaml");
  ASSERT_EQ(s.controllers.size(), 1u);
  const ControllerSpec& c = s.controllers[0];
  EXPECT_EQ(c.definition.name, "anti_heel");
  EXPECT_EQ(c.definition.signal, "roll_deg");
  EXPECT_EQ(c.definition.setpoint->value(3.0), 0.0);
  EXPECT_EQ(c.definition.law.type, ControllerLaw::Type::kPid);
  EXPECT_DOUBLE_EQ(c.definition.law.kp, 0.5);
  EXPECT_DOUBLE_EQ(c.definition.law.ki, 0.05);
  EXPECT_EQ(c.definition.law.anti_windup, ControllerLaw::AntiWindup::kClamping);
  EXPECT_DOUBLE_EQ(c.definition.law.output_max, 3.0);  // default: the actuator's limit
  EXPECT_EQ(c.definition.actuator.type, ActuatorDefinition::Type::kPump);
  EXPECT_EQ(c.from, "wing_port");
  EXPECT_EQ(c.to, "wing_stbd");
  EXPECT_DOUBLE_EQ(c.definition.actuator.max, 3.0);
  EXPECT_DOUBLE_EQ(c.definition.sample_period, 0.1);
  const ScenarioModel model = buildScenarioModel(s);
  ASSERT_TRUE(model.vessel.control);
  EXPECT_EQ(model.vessel.control->getControllers()[0].actuator.from, 0);
  EXPECT_EQ(model.vessel.control->getControllers()[0].actuator.to, 1);
}

// text with `from` replaced by `to` in the example (once)
std::string edited(const std::string& from, const std::string& to) {
  std::string text = kExample;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return kHead + text;
}

struct BadCase {
  const char* name;
  std::string text;
  const char* key;   // the key path the message must name
  const char* says;  // a part of what is allowed
  int line;          // the line of the offending key or value in text
};

// ctest lists a case by its name, not by the struct's bytes
void PrintTo(const BadCase& c, std::ostream* out) { *out << c.name; }

class ControllerReaderBadInput : public ::testing::TestWithParam<BadCase> {};

// file:line:column first, the line that of the offending key (counted in the texts above:
// kHead has 9 lines, the example's keys are on lines 10-16, kSecond's on 17-20)
TEST_P(ControllerReaderBadInput, FailsNamingTheControllerKey) {
  const BadCase& c = GetParam();
  try {
    readScenarioFromString(c.text, "ctl.yaml");
    FAIL() << "accepted: " << c.text;
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    const std::string location = "ctl.yaml:" + std::to_string(c.line) + ":";
    EXPECT_EQ(message.rfind(location, 0), 0u) << message;
    const size_t column = location.size();
    ASSERT_LT(column, message.size()) << message;
    EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(message[column]))) << message;
    EXPECT_NE(message.find(c.key), std::string::npos) << message;
    EXPECT_NE(message.find(c.says), std::string::npos) << message;
  }
}

// the same input through the command: exit 2, the message on stderr, no output folder
TEST_P(ControllerReaderBadInput, ExitsWithCode2AndWritesNothing) {
  const BadCase& c = GetParam();
  const fs::path dir = testing::freshTestDir(std::string("controller_reader_") + c.name);
  fs::create_directories(dir);
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << c.text;
  const fs::path out = dir / "out";
  for (const char* command : {"run", "compare"}) {
    const auto r = testing::cli({command, file.string(), "--out", out.string()});
    EXPECT_EQ(r.code, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find(file.string() + ":" + std::to_string(c.line) + ":"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << command;
  }
}

const std::string kSecond = R"(  - name: second
    signal: roll_deg
    law: {type: pid, kp: 1.0}
    actuator: {type: pump, from: wing_stbd, to: wing_port, max_flow: 1.0}
)";

INSTANTIATE_TEST_SUITE_P(
    Issue, ControllerReaderBadInput,
    ::testing::Values(
        BadCase{"UnknownSignal", edited("signal: roll_deg", "signal: rol_deg"),
                "controllers[0].signal", "roll_deg", 12},
        BadCase{"UnknownTank", edited("to: wing_stbd", "to: wing_stb"),
                "controllers[0].actuator.to", "wing_stbd", 15},
        BadCase{"UnknownActuator", edited("type: pump", "type: pupm"),
                "controllers[0].actuator.type", "pump", 15},
        BadCase{"TwoControllersOnePump", kHead + kExample + kSecond, "controllers[1].actuator",
                "one actuator takes one controller", 20},
        BadCase{"NegativeMaxFlow", edited("max_flow: 3.0", "max_flow: -3.0"),
                "controllers[0].actuator.max_flow", "> 0", 15},
        BadCase{"ZeroMaxFlow", edited("max_flow: 3.0", "max_flow: 0"),
                "controllers[0].actuator.max_flow", "> 0", 15},
        BadCase{"SamplePeriodBelow1ms", edited("sample_period: 0.1", "sample_period: 0.0005"),
                "controllers[0].sample_period", "from 1 ms", 16},
        BadCase{"SamplePeriodAboveTheRun", edited("sample_period: 0.1", "sample_period: 30"),
                "controllers[0].sample_period", "duration 20", 16},
        BadCase{"NanKp", edited("kp: 0.5", "kp: .nan"), "controllers[0].law.kp", "finite", 14},
        BadCase{"NanKi", edited("ki: 0.05", "ki: .nan"), "controllers[0].law.ki", "finite", 14},
        BadCase{"NanKd", edited("kd: 0.0", "kd: .nan"), "controllers[0].law.kd", "finite", 14},
        BadCase{"SetpointBeyond90Deg", edited("setpoint: 0.0", "setpoint: 95.0"),
                "controllers[0].setpoint", "-90 .. 90", 13},
        BadCase{"SetpointRampBeyond90Deg",
                edited("setpoint: 0.0", "setpoint: {type: ramp, duration: 10.0, to: -120.0}"),
                "controllers[0].setpoint", "-90 .. 90", 13},
        BadCase{"PumpBetweenATankAndItself", edited("to: wing_stbd", "to: wing_port"),
                "controllers[0].actuator.to", "a tank and itself", 15},
        BadCase{"PumpPairOfOneTank",
                edited("{type: pump, from: wing_port, to: wing_stbd,",
                       "{type: pump_pair, from: [wing_port], to: [wing_stbd, wing_port],"),
                "controllers[0].actuator.from", "two tanks", 15},
        BadCase{"PumpPairBetweenATankAndItself",
                edited("{type: pump, from: wing_port, to: wing_stbd,",
                       "{type: pump_pair, from: [wing_port, wing_stbd], to: [wing_port, "
                       "wing_port],"),
                "controllers[0].actuator.to[0]", "a tank and itself", 15},
        BadCase{"ZeroBand", edited("sample_period: 0.1", "sample_period: 0.1\n    band: 0"),
                "controllers[0].band", "> 0", 17}),
    [](const ::testing::TestParamInfo<BadCase>& p) { return std::string(p.param.name); });

// compare's band: the on/off deadband unless given, 0.5 in the signal's unit for other laws
TEST(ControllerReader, TheBandDefaultsToTheDeadband) {
  EXPECT_EQ(readScenarioFromString(kHead + kExample, "ctl.yaml").controllers[0].band, 0.5);
  const std::string on_off = edited("{type: pid, kp: 0.5, ki: 0.05, kd: 0.0}",
                                    "{type: on_off, deadband: 0.3, hysteresis: 0.1}");
  EXPECT_EQ(readScenarioFromString(on_off, "ctl.yaml").controllers[0].band, 0.3);
  const std::string given = edited("sample_period: 0.1", "sample_period: 0.1\n    band: 0.25");
  EXPECT_EQ(readScenarioFromString(given, "ctl.yaml").controllers[0].band, 0.25);
}

}  // namespace
}  // namespace shipmotion
