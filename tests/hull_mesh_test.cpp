// ctest-labels: unit
#include "src/hull_mesh.h"

#include <gtest/gtest.h>

namespace shipmotion {
namespace {

TEST(HullMesh, BoxIsClosedAndOutward) {
  for (int divisions : {1, 2, 5}) {
    const HullMesh box = makeBoxHull(100, 20, 10, divisions);
    EXPECT_EQ(box.triangles.size(), 12u * divisions * divisions);
    EXPECT_EQ(box.vertices.size(), 6u * divisions * divisions + 2u);  // Euler: V - E + F = 2
    EXPECT_NO_THROW(validateHullMesh(box));
    EXPECT_NEAR(enclosedVolume(box), 100 * 20 * 10, 1e-9 * 20000);
  }
}

TEST(HullMesh, BoxRejectsBadDimensions) {
  EXPECT_THROW(makeBoxHull(-1, 20, 10), std::invalid_argument);
  EXPECT_THROW(makeBoxHull(100, 20, 10, 0), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
