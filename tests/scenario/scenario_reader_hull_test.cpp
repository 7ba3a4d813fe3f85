// ctest-labels: unit
// the scenario reader's checks of cargo and tanks against the hull's form: the box's and the
// Wigley hull's footprint and sections, none for an STL hull
#include "src/scenario/scenario_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/reader_scenario.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

using testing::kReaderBase;
using testing::readerErrorOf;
using testing::replaced;

// the base on a Wigley hull, L = 100 m, B = 10 m, T = 4 m, D = 6 m, its second item moved
// inside it
std::string wigleyBase() {
  return replaced(
      replaced(replaced(kReaderBase, "{type: box, length: 100.0, beam: 20.0, depth: 10.0}",
                        "{type: wigley, length: 100.0, beam: 10.0, draft: 4.0, depth: 6.0}"),
               "  mass: 1.025e7", "  mass: 1.0e6"),
      "[-10.0, 5.0, 11.3]", "[-10.0, 2.0, 8.0]");
}

TEST(ScenarioReader, CargoOutsideTheFootprintNeedsTheOverride) {
  // on the 100 x 20 box: y = 12 overhangs the side by 2 m, x = 51 the bow by 1 m
  for (const char* cog : {"[10.0, 12.0, 11.3]", "[51.0, 0.0, 11.3]", "[-10.0, -10.5, 11.3]"}) {
    const std::string moved = replaced(kReaderBase, "[10.0, 5.0, 11.3]", cog);
    EXPECT_NE(readerErrorOf(moved).find("outside the hull's footprint"), std::string::npos) << cog;
    const Scenario s = readScenarioFromString(
        replaced(moved, "    load: {time: 10.0, duration: 20.0}",
                 "    load: {time: 10.0, duration: 20.0}\n    allow_outside_footprint: true"),
        "case.yaml");
    EXPECT_TRUE(s.cargo[0].allow_outside_footprint) << cog;
    EXPECT_FALSE(s.cargo[1].allow_outside_footprint) << cog;
  }
  // on the edge is inside
  EXPECT_NO_THROW(readScenarioFromString(
      replaced(kReaderBase, "[10.0, 5.0, 11.3]", "[50.0, -10.0, 11.3]"), "case.yaml"));
}

TEST(ScenarioReader, CargoOverAWigleyHullIsCheckedAgainstTheHalfBreadthAtItsX) {
  // L = 100, B = 10: at x = 25 the deck half-breadth is 5 (1 - 0.5^2) = 3.75 m
  const std::string wigley = wigleyBase();
  const std::string outside = replaced(wigley, "[10.0, 5.0, 11.3]", "[25.0, 3.8, 8.0]");
  const std::string message = readerErrorOf(outside);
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
  const std::string wigley = wigleyBase();
  const auto withTank = [&](const std::string& centre, const std::string& size) {
    return replaced(
        replaced(wigley, "[10.0, 5.0, 11.3]", "[10.0, 2.0, 8.0]"), "simulation:",
        "tanks:\n  - {name: t1, centre: " + centre + ", size: " + size + "}\nsimulation:");
  };
  // the example: 500 m outside the hull
  EXPECT_NE(
      readerErrorOf(withTank("[500, 0, 3]", "[4, 2, 2]")).find("tanks[0].centre = [500, 0, 3]"),
      std::string::npos);
  // inside the 100 x 10 x 6 box around the hull, but outside its form: at x from -2 to 2 and
  // z from 2 to 4 the least half-breadth is 5 (1 - (4/100)^2)(1 - (2/4)^2) = 3.744 m (x = 2,
  // z = 2); a tank to |y| = 4 leaves it
  const std::string message = readerErrorOf(withTank("[0, 3, 3]", "[4, 2, 2]"));
  EXPECT_NE(message.find("tanks[0].centre = [0, 3, 3]"), std::string::npos) << message;
  EXPECT_NE(message.find("inside the Wigley hull"), std::string::npos) << message;
  EXPECT_NE(message.find("|y| = 4 m"), std::string::npos) << message;
  EXPECT_NE(message.find("only 3.744 m"), std::string::npos) << message;
  // to |y| = 3.7 it is inside; at x from 23 to 27 the breadth falls by (1 - 0.54^2) = 0.7084:
  // 3.75 x 0.7084 = 2.66 m < 3.7 m
  EXPECT_NO_THROW(readScenarioFromString(withTank("[0, 2.7, 3]", "[4, 2, 2]"), "case.yaml"));
  EXPECT_NE(readerErrorOf(withTank("[25, 2.7, 3]", "[4, 2, 2]")).find("inside the Wigley hull"),
            std::string::npos);
  // above the draft the hull is wall-sided: the waterline half-breadth 5 m at midship
  EXPECT_NO_THROW(readScenarioFromString(withTank("[0, 3.9, 5]", "[4, 2, 2]"), "case.yaml"));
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
      replaced(replaced(kReaderBase, "{type: box, length: 100.0, beam: 20.0, depth: 10.0}",
                        "{type: stl, file: " + stl.string() + "}"),
               "  centre_of_gravity: [0.0, 0.0, 6.0]",
               "  centre_of_gravity: [0.0, 0.0, 6.0]\n  radii_of_gyration: [7.0, 25.0, 25.0]");
  const Scenario s = readScenarioFromString(
      replaced(text, "[10.0, 5.0, 11.3]", "[10.0, 40.0, 11.3]"), "case.yaml");
  EXPECT_EQ(s.cargo[0].centre_of_gravity.y(), 40.0);
  EXPECT_FALSE(s.cargo[0].allow_outside_footprint);
  std::filesystem::remove(stl);
}

}  // namespace
}  // namespace shipmotion
