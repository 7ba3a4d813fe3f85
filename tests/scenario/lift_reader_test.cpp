// ctest-labels: unit
// cargo[i].lift and the cranes section (src/scenario/lift_reader.cpp, lift_model.cpp): the
// issue's example keys as spelled, and each bad input an error naming file, key and value.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "src/scenario/lift_model.h"
#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "tests/support/reader_scenario.h"

namespace shipmotion {
namespace {

using ::shipmotion::testing::modelErrorOf;
using ::shipmotion::testing::replaced;

// the example of issue 12, keys verbatim, on the box barge
const char* kIssueExample = R"(name: lift
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
cranes:
  - name: deck_crane
    pedestal: [0.0, 7.0, 12.0]
    boom_length: 25.0
    slew_deg: 90.0
    luff_deg: 45.0
    mass: 40000.0
cargo:
  - name: module
    mass: 150000.0
    size: [8.0, 5.0, 4.0]
    centre_of_gravity: [0.0, 0.0, 12.0]
    lift: {crane: deck_crane, wire_length: 12.0, wire_stiffness: 5.0e7, start: 10.0, duration: 20.0, release: 300.0}
simulation:
  duration: 400.0
)";

void expectMentions(const std::string& message, const std::vector<std::string>& words) {
  for (const std::string& word : words) {
    EXPECT_NE(message.find(word), std::string::npos) << "'" << word << "' not in: " << message;
  }
}

TEST(LiftReader, IssueExampleReadsWithItsKeys) {
  const Scenario s = readScenarioFromString(kIssueExample, "case.yaml");
  ASSERT_EQ(s.cranes.size(), 1u);
  const CraneSpec& crane = s.cranes[0];
  EXPECT_EQ(crane.name, "deck_crane");
  EXPECT_EQ(crane.pedestal, Vector3(0.0, 7.0, 12.0));
  EXPECT_EQ(crane.boom_length, 25.0);
  EXPECT_NEAR(crane.slew->value(0.0), kPi / 2, 1e-15);
  EXPECT_NEAR(crane.luff->value(0.0), kPi / 4, 1e-15);
  EXPECT_EQ(crane.mass, 40000.0);
  ASSERT_TRUE(s.cargo[0].lift);
  const LiftSpec& lift = *s.cargo[0].lift;
  EXPECT_EQ(lift.crane, "deck_crane");
  EXPECT_EQ(lift.wire_length->value(50.0), 12.0);
  EXPECT_EQ(lift.wire_stiffness, 5.0e7);
  EXPECT_EQ(lift.start, 10.0);
  EXPECT_EQ(lift.duration, 20.0);
  EXPECT_EQ(lift.release, 300.0);
  // on board from its landing, at once
  EXPECT_EQ(s.cargo[0].load.time, 300.0);
  EXPECT_EQ(s.cargo[0].load.duration, 0.0);
  const auto plan = buildLiftPlan(s);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->lifts.at(0).crane, 0);
}

TEST(LiftReader, QuayHookAndHoistingTimeFunction) {
  const Scenario s = readScenarioFromString(
      replaced(kIssueExample, "{crane: deck_crane, wire_length: 12.0",
               "{crane: quay, hook: [0.0, 40.0, 30.0], wire_damping: 1.0e5, "
               "pick_offset: [0.5, -0.5], wire_length: {type: ramp, start: 40, duration: 10, "
               "from: 12, to: 8}"),
      "case.yaml");
  const LiftSpec& lift = *s.cargo[0].lift;
  EXPECT_EQ(lift.crane, "quay");
  EXPECT_EQ(lift.hook, Vector3(0.0, 40.0, 30.0));
  EXPECT_EQ(lift.wire_damping, 1.0e5);
  EXPECT_EQ(lift.pick_offset, Vector3(0.5, -0.5, 0.0));
  EXPECT_EQ(lift.wire_length->value(50.0), 8.0);
  EXPECT_EQ(buildLiftPlan(s)->lifts.at(0).crane, -1);
}

TEST(LiftReader, WireLengthIsBlendedOverTheCranesBlendTimeUnlessGiven) {
  // the issue's example has no blend_time: the crane's default 5 s blends the wire too; a
  // hoist 12 -> 8 m over [40, 50] s then starts 2.5 s early and is as given between and
  // after the blends (each kink's blend spans +-2.5 s)
  const std::string hoist =
      "{crane: deck_crane, wire_length: {type: ramp, start: 40, duration: 10, from: 12, to: 8}";
  const Scenario s = readScenarioFromString(
      replaced(kIssueExample, "{crane: deck_crane, wire_length: 12.0", hoist), "case.yaml");
  EXPECT_FALSE(s.cargo[0].lift->blend_time);
  const SuspendedLoad lift = buildLiftPlan(s)->lifts.at(0);
  EXPECT_EQ(lift.blend_time, kDefaultBlendTime);
  EXPECT_EQ(lift.calcWireLength(37.5), 12.0);
  EXPECT_GT(lift.calcWireLength(40.0), 12.0 - 0.4 * 2.5 / 2);  // blended: above the kink
  EXPECT_LT(lift.calcWireLength(40.0), 12.0);
  EXPECT_NEAR(lift.calcWireLength(45.0), 10.0, 1e-12);  // between the blends: as given
  EXPECT_NEAR(lift.calcWireLength(52.5), 8.0, 1e-12);
  // an explicit 0 keeps the given length, kink and all
  const Scenario plain = readScenarioFromString(
      replaced(kIssueExample, "{crane: deck_crane, wire_length: 12.0", hoist + ", blend_time: 0"),
      "case.yaml");
  const SuspendedLoad given = buildLiftPlan(plain)->lifts.at(0);
  EXPECT_EQ(given.blend_time, 0.0);
  EXPECT_EQ(given.calcWireLength(40.0), 12.0);
  EXPECT_NEAR(given.calcWireLength(41.0), 11.6, 1e-12);
}

struct BadLift {
  const char* name;
  const char* from;
  const char* to;
  std::vector<std::string> expected;
};

// how ctest lists the parameter
void PrintTo(const BadLift& bad, std::ostream* out) { *out << bad.name; }

class LiftBadInput : public ::testing::TestWithParam<BadLift> {};

TEST_P(LiftBadInput, IsAnErrorNamingFileKeyAndValue) {
  const BadLift& bad = GetParam();
  expectMentions(modelErrorOf(replaced(kIssueExample, bad.from, bad.to)), bad.expected);
}

const BadLift kBadLifts[] = {
    {"ZeroWireLength",
     "wire_length: 12.0",
     "wire_length: 0.0",
     {"case.yaml:", "cargo[0].lift.wire_length = 0", "longer than 0 m"}},
    {"WireHauledInToNothing",
     "wire_length: 12.0",
     "wire_length: {type: ramp, start: 50, duration: 10, from: 12, to: -1}",
     {"case.yaml:", "cargo[0].lift.wire_length", "falls to -1 m"}},
    {"ZeroStiffness",
     "wire_stiffness: 5.0e7",
     "wire_stiffness: 0",
     {"case.yaml:", "cargo[0].lift.wire_stiffness = 0", "> 0"}},
    {"NegativeStiffness",
     "wire_stiffness: 5.0e7",
     "wire_stiffness: -5.0e7",
     {"cargo[0].lift.wire_stiffness = -5.0e7", "> 0"}},
    {"NegativeWireBlendTime",
     "wire_length: 12.0",
     "wire_length: 12.0, blend_time: -1",
     {"case.yaml:", "cargo[0].lift.blend_time = -1", ">= 0"}},
    {"UnknownCrane",
     "crane: deck_crane",
     "crane: jib",
     {"case.yaml:", "cargo[0].lift.crane = jib", "no crane of that name", "deck_crane"}},
    {"PedestalOutsideHull",
     "pedestal: [0.0, 7.0, 12.0]",
     "pedestal: [0.0, 12.0, 12.0]",
     {"case.yaml:", "cranes[0].pedestal = [0.0, 12.0, 12.0]", "outside the hull", "|y| <= 10"}},
    {"Overload",
     "    mass: 40000.0\n",
     "    mass: 40000.0\n    capacity: 100000.0\n",
     {"case.yaml:", "cargo[0].mass = 150000.0", "heavier than the capacity", "allow_overload"}},
    {"ReleaseBeforeHandOverEnds",
     "release: 300.0",
     "release: 25.0",
     {"cargo[0].lift.release = 25.0", "> start + duration = 30 s"}},
    {"LoadKeyWithLift",
     "    lift: {",
     "    load: {time: 1.0}\n    lift: {",
     {"cargo[0].load", "a lifted item takes no 'load'"}},
    {"HookInsideTheHull",
     "{crane: deck_crane,",
     "{crane: quay, hook: [10.0, 2.0, 1.0],",
     {"case.yaml", "cargo[0].lift.hook = [10, 2, 1]", "inside the hull"}},
    {"LoadDropBeforeTheLoadHangsFree",
     "release: 300.0",
     "release: 300.0, load_drop: 20.0",
     {"case.yaml:", "cargo[0].lift.load_drop = 20.0", "start + duration = 30 s", "< release"}},
    {"LoadDropAfterRelease",
     "release: 300.0",
     "release: 300.0, load_drop: 300.0",
     {"case.yaml:", "cargo[0].lift.load_drop = 300.0", "< release = 300 s"}},
    {"ZeroBlendTime",
     "    mass: 40000.0\n",
     "    mass: 40000.0\n    blend_time: 0\n",
     {"case.yaml:", "cranes[0].blend_time = 0", "> 0"}},
    {"HookMissingOnTheQuay",
     "{crane: deck_crane,",
     "{crane: quay,",
     {"case.yaml:", "cargo[0].lift", "missing required key 'hook'", "the quay's hook"}},
};

INSTANTIATE_TEST_SUITE_P(Cases, LiftBadInput, ::testing::ValuesIn(kBadLifts),
                         [](const ::testing::TestParamInfo<BadLift>& instance) {
                           return std::string(instance.param.name);
                         });

TEST(LiftReader, ASlewingAndLuffingCraneCarriesALoad) {
  // refused before the boom's kinks were blended (lift_plan_blend.h); now read as given
  std::string yaml = replaced(kIssueExample, "slew_deg: 90.0",
                              "slew_deg: {type: ramp, start: 100, duration: 60, from: 0, to: 90}");
  yaml = replaced(yaml, "luff_deg: 45.0",
                  "luff_deg: {type: ramp, start: 100, duration: 60, from: 45, to: 60}");
  EXPECT_EQ(modelErrorOf(yaml), "(no error)");
}

TEST(LiftReader, OverloadIsAllowedWhenSaid) {
  const std::string yaml = replaced(
      replaced(kIssueExample, "    mass: 40000.0\n", "    mass: 40000.0\n    capacity: 1.0e5\n"),
      "release: 300.0", "release: 300.0, allow_overload: true");
  EXPECT_EQ(modelErrorOf(yaml), "(no error)");
}

}  // namespace
}  // namespace shipmotion
