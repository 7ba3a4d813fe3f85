// ctest-labels: unit
// The moorings and fenders sections (src/scenario/mooring_reader.cpp, mooring_model.cpp):
// the keys read into the lines and fenders of the vessel model, a pretension turned into
// the unstretched length at the start pose, and each bad input an error naming file:line:
// column, key and value and what is allowed.
#include <gtest/gtest.h>

#include <ostream>
#include <regex>
#include <string>
#include <vector>

#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "tests/support/reader_scenario.h"

namespace shipmotion {
namespace {

using ::shipmotion::testing::modelErrorOf;
using ::shipmotion::testing::replaced;

// the box barge at a quay to port: a bow line on a table, a breast line by pretension, a
// fender with friction
const char* kMoored = R"(name: moored
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
moorings:
  - name: bow_line
    fairlead: [48.0, 10.0, 10.0]
    anchor: [70.0, 25.0, 5.0]
    length: 26.0
    table: [[0.0, 0.0], [0.5, 1.0e5], [1.0, 3.0e5]]
    damping: 2.0e4
  - name: breast
    fairlead: [0.0, 10.0, 10.0]
    anchor: [0.0, 30.0, 5.0]
    pretension: 5.0e4
    stiffness: 2.0e5
fenders:
  - name: fender_fwd
    position: [25.0, 10.0, 5.0]
    normal: [0.0, -1.0, 0.0]
    hull_point: [25.0, 10.0, 10.0]
    stiffness: 2.0e6
    friction: 0.2
simulation:
  duration: 10.0
)";

TEST(MooringReader, KeysReadIntoLinesAndFenders) {
  const Scenario s = readScenarioFromString(kMoored, "case.yaml");
  ASSERT_EQ(s.moorings.size(), 2u);
  const MooringLineParameters& bow = s.moorings[0].line;
  EXPECT_EQ(bow.name, "bow_line");
  EXPECT_EQ(bow.p_B_fairlead, Vector3(48.0, 10.0, 10.0));
  EXPECT_EQ(bow.p_W_anchor, Vector3(70.0, 25.0, 5.0));
  EXPECT_EQ(bow.length, 26.0);
  EXPECT_FALSE(bow.curve.isLinear());
  EXPECT_EQ(bow.curve.calcForce(0.75), 2.0e5);
  EXPECT_EQ(bow.damping, 2.0e4);
  EXPECT_EQ(s.moorings[1].pretension, 5.0e4);
  EXPECT_EQ(s.moorings[1].line.curve.getStiffness(), 2.0e5);
  ASSERT_EQ(s.fenders.size(), 1u);
  EXPECT_EQ(s.fenders[0].n_W, Vector3(0.0, -1.0, 0.0));
  EXPECT_EQ(s.fenders[0].friction, 0.2);
  EXPECT_EQ(s.fenders[0].friction_speed, 0.01);
}

TEST(MooringReader, PretensionSetsTheLengthAtTheStartPose) {
  const ScenarioModel model = buildScenarioModel(readScenarioFromString(kMoored, "case.yaml"));
  ASSERT_EQ(model.vessel.mooring_lines.size(), 2u);
  ASSERT_EQ(model.vessel.fenders.size(), 1u);
  // the breast line from the deck edge (deck 5 m above the water at draft 5 m) to the bollard
  // 20 m off and 5 m above the water, horizontal: d0 = 20 m, L0 = 20 - 5e4 / 2e5
  const MooringLine& breast = *model.vessel.mooring_lines[1];
  EXPECT_NEAR(breast.getParameters().length, 20.0 - 0.25, 1e-6);
  HullMotion start;
  start.R_WB = model.options.initial_pose.R_WB;
  start.p_WBo = model.options.initial_pose.p_WBo;
  EXPECT_NEAR(breast.calcReading(start).tension, 5.0e4, 1e-6 * 5.0e4);
}

struct BadMooring {
  const char* name;
  const char* from;
  const char* to;
  std::vector<std::string> expected;
};

void PrintTo(const BadMooring& bad, std::ostream* out) { *out << bad.name; }

class MooringBadInput : public ::testing::TestWithParam<BadMooring> {};

TEST_P(MooringBadInput, IsAnErrorNamingFileKeyValueAndWhatIsAllowed) {
  const BadMooring& bad = GetParam();
  const std::string message = modelErrorOf(replaced(kMoored, bad.from, bad.to));
  for (const std::string& word : bad.expected) {
    EXPECT_NE(message.find(word), std::string::npos) << "'" << word << "' not in: " << message;
  }
  // every reader error has file:line:column
  if (std::string(bad.name) != "PretensionBeyondTheDistance") {
    EXPECT_TRUE(std::regex_search(message, std::regex("^case\\.yaml:[0-9]+:[0-9]+: "))) << message;
  }
}

const BadMooring kBadMoorings[] = {
    {"TableNotIncreasingInTension",
     "[0.5, 1.0e5], [1.0, 3.0e5]",
     "[0.5, 1.0e5], [1.0, 0.8e5]",
     {"moorings[0].table[2] = [1.0, 0.8e5]", "increase strictly", "[0.5, 100000]"}},
    {"TableNotIncreasingInExtension",
     "[0.5, 1.0e5], [1.0, 3.0e5]",
     "[0.5, 1.0e5], [0.5, 3.0e5]",
     {"moorings[0].table[2] = [0.5, 3.0e5]", "increase strictly"}},
    {"TableNotStartingAtZero",
     "[[0.0, 0.0], [0.5",
     "[[0.0, 1.0e4], [0.5",
     {"moorings[0].table[0] = [0.0, 1.0e4]", "starts at [0, 0]"}},
    {"ZeroStiffness", "stiffness: 2.0e5", "stiffness: 0.0", {"moorings[1].stiffness = 0.0", "> 0"}},
    {"NegativeStiffness",
     "stiffness: 2.0e5",
     "stiffness: -2.0e5",
     {"moorings[1].stiffness = -2.0e5", "> 0", "N/m"}},
    {"ZeroLength", "length: 26.0", "length: 0.0", {"moorings[0].length = 0.0", "> 0", "m"}},
    {"NegativeLength", "length: 26.0", "length: -26.0", {"moorings[0].length = -26.0", "> 0"}},
    {"LengthAndPretension",
     "length: 26.0",
     "length: 26.0\n    pretension: 1.0e4",
     {"moorings[0].pretension = 1.0e4", "either length or pretension"}},
    {"NeitherLengthNorPretension",
     "    length: 26.0\n",
     "",
     {"moorings[0]", "'length'", "pretension"}},
    {"StiffnessAndTable",
     "    damping: 2.0e4",
     "    damping: 2.0e4\n    stiffness: 1.0e5",
     {"moorings[0].table", "either stiffness or table"}},
    {"NegativeDamping",
     "damping: 2.0e4",
     "damping: -2.0e4",
     {"moorings[0].damping = -2.0e4", ">= 0"}},
    {"UnknownMooringKey",
     "    damping: 2.0e4",
     "    dampign: 2.0e4",
     {"moorings[0]", "dampign", "damping"}},
    {"FenderNegativeStiffness",
     "stiffness: 2.0e6",
     "stiffness: -2.0e6",
     {"fenders[0].stiffness = -2.0e6", "> 0", "N/m"}},
    {"FenderZeroNormal",
     "normal: [0.0, -1.0, 0.0]",
     "normal: [0.0, 0.0, 0.0]",
     {"fenders[0].normal = [0.0, 0.0, 0.0]", "non-zero"}},
    {"FenderNegativeFriction",
     "friction: 0.2",
     "friction: -0.2",
     {"fenders[0].friction = -0.2", ">= 0"}},
    {"UnknownFenderKey",
     "    friction: 0.2",
     "    frictoin: 0.2",
     {"fenders[0]", "frictoin", "friction"}},
    {"FenderNamedLikeALine",
     "name: fender_fwd",
     "name: breast",
     {"fenders[0].name = breast", "duplicate"}},
    {"PretensionBeyondTheDistance",
     "pretension: 5.0e4",
     "pretension: 5.0e6",
     {"case.yaml: moorings[1].pretension = 5000000 N", "stretch by 25 m",
      "fairlead-anchor distance"}},
};

INSTANTIATE_TEST_SUITE_P(Cases, MooringBadInput, ::testing::ValuesIn(kBadMoorings),
                         [](const ::testing::TestParamInfo<BadMooring>& instance) {
                           return std::string(instance.param.name);
                         });

}  // namespace
}  // namespace shipmotion
