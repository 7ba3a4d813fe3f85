// ctest-labels: unit
// The sphere hull generator: a closed, outward mesh (validateHullMesh) inscribed in the
// sphere of radius R with its bottom pole at Bo and its centre at z_B = R, so its volume is
// below 4/3 pi R^3 (a convex polyhedron with its vertices on the sphere) and within 1 % of
// it at the default 64 x 32 panels (the chordal error is O((pi / n)^2) ~ 1 %).
#include <gtest/gtest.h>

#include <algorithm>

#include "src/geometry/hull_mesh.h"

namespace shipmotion {
namespace {

TEST(SphereHull, ClosedOutwardInscribedAndCentredAboveTheKeel) {
  const double R = 5.0;
  const HullMesh mesh = makeSphereHull(R);
  EXPECT_NO_THROW(validateHullMesh(mesh));
  const double exact = 4.0 / 3.0 * kPi * R * R * R;
  const double volume = enclosedVolume(mesh);
  EXPECT_LT(volume, exact);
  EXPECT_GT(volume, 0.99 * exact);
  double z_min = 1e9, z_max = -1e9;
  for (const Vector3& v : mesh.vertices) {
    z_min = std::min(z_min, v.z());
    z_max = std::max(z_max, v.z());
    EXPECT_NEAR((v - Vector3(0.0, 0.0, R)).norm(), R, 1e-12);
  }
  EXPECT_DOUBLE_EQ(z_min, 0.0);
  EXPECT_DOUBLE_EQ(z_max, 2.0 * R);
}

TEST(SphereHull, RejectsABadRadiusOrTooFewPanels) {
  EXPECT_THROW(makeSphereHull(0.0), std::invalid_argument);
  EXPECT_THROW(makeSphereHull(5.0, 2, 8), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
