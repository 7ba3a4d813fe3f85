// ctest-labels: unit
// combine(): the composite inertia about the combined G (parallel-axis theorem), against a
// case worked by hand and against an independent sum over point masses; blockInertia().
#include "src/core/mass_properties.h"

#include <gtest/gtest.h>

#include <vector>

namespace shipmotion {
namespace {

struct PointMass {
  double mass;
  Vector3 p_B;
};

// inertia of point masses about their own centre of mass: sum m (|r|^2 1 - r r^T), r from G;
// computed here from the points only, without combine()
MassProperties fromPoints(const std::vector<PointMass>& points) {
  MassProperties out;
  for (const PointMass& point : points) {
    out.mass += point.mass;
    out.p_BG += point.mass * point.p_B;
  }
  out.p_BG /= out.mass;
  for (const PointMass& point : points) {
    const Vector3 r = point.p_B - out.p_BG;
    out.I_G_B += point.mass * (r.dot(r) * Matrix3::Identity() - r * r.transpose());
  }
  return out;
}

// a uniform block as eight equal point masses at the centre +- R (size / (2 sqrt 3)) on each
// axis: the second moment of a uniform segment of length l about its middle is l^2 / 12 =
// (l / (2 sqrt 3))^2, so the eight points have the block's exact mass, centre and inertia
std::vector<PointMass> blockAsPoints(double mass, const Vector3& size, const Vector3& centre,
                                     const Matrix3& R = Matrix3::Identity()) {
  std::vector<PointMass> points;
  const Vector3 half = size / (2.0 * std::sqrt(3.0));
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      for (int sz : {-1, 1}) {
        const Vector3 offset(sx * half.x(), sy * half.y(), sz * half.z());
        points.push_back({mass / 8.0, centre + R * offset});
      }
    }
  }
  return points;
}

void expectMatrixNear(const Matrix3& actual, const Matrix3& expected, double tolerance) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(actual(i, j), expected(i, j), tolerance) << "entry (" << i << ", " << j << ")";
  }
}

TEST(MassProperties, CombineMatchesACaseWorkedByHand) {
  // a: 3 kg at (1, 0, 0), I_a = diag(1, 2, 3); b: 1 kg at (-3, 4, 2) with products of inertia.
  // G = (3 (1, 0, 0) + (-3, 4, 2)) / 4 = (0, 1, 0.5); d_a = (1, -1, -0.5), d_b = -3 d_a.
  // m_a (|d_a|^2 1 - d_a d_a^T) + m_b (|d_b|^2 1 - d_b d_b^T) = 12 (2.25 1 - d_a d_a^T)
  //   = [[15, 12, 6], [12, 15, -6], [6, -6, 24]]
  MassProperties a, b;
  a.mass = 3.0;
  a.p_BG = Vector3(1, 0, 0);
  a.I_G_B = Vector3(1, 2, 3).asDiagonal();
  b.mass = 1.0;
  b.p_BG = Vector3(-3, 4, 2);
  b.I_G_B << 2.0, 0.5, 0.0, 0.5, 3.0, 0.0, 0.0, 0.0, 4.0;
  Matrix3 expected;
  expected << 18.0, 12.5, 6.0, 12.5, 20.0, -6.0, 6.0, -6.0, 31.0;
  for (const MassProperties& sum : {combine(a, b), combine(b, a)}) {
    EXPECT_DOUBLE_EQ(sum.mass, 4.0);
    EXPECT_NEAR((sum.p_BG - Vector3(0, 1, 0.5)).norm(), 0.0, 1e-15);
    // exact binary fractions: round-off only
    expectMatrixNear(sum.I_G_B, expected, 1e-13);
  }
}

TEST(MassProperties, ThreeBlocksMatchTheirPointMassesAboutTheNewG) {
  // hull-like block, a deck container off the centreline and a rotated block low to port:
  // offsets in all three axes, so every product of inertia is non-zero
  const Matrix3 R = Eigen::AngleAxisd(0.4, Vector3(1, 2, -1).normalized()).toRotationMatrix();
  struct Block {
    double mass;
    Vector3 size, centre;
    Matrix3 R;
  };
  const std::vector<Block> blocks = {
      {1.0e7, Vector3(100, 20, 6), Vector3(0.5, 0, 4), Matrix3::Identity()},
      {3.0e4, Vector3(12.2, 2.44, 2.59), Vector3(20, -6, 11.3), Matrix3::Identity()},
      {2.0e5, Vector3(8, 3, 2), Vector3(-30, 7, 2), R}};
  MassProperties sum;
  std::vector<PointMass> points;
  for (const Block& block : blocks) {
    MassProperties part;
    part.mass = block.mass;
    part.p_BG = block.centre;
    part.I_G_B = block.R * blockInertia(block.mass, block.size) * block.R.transpose();
    sum = sum.mass == 0.0 ? part : combine(sum, part);
    const auto block_points = blockAsPoints(block.mass, block.size, block.centre, block.R);
    points.insert(points.end(), block_points.begin(), block_points.end());
  }
  const MassProperties expected = fromPoints(points);
  EXPECT_NEAR(sum.mass, expected.mass, 1e-12 * expected.mass);
  EXPECT_NEAR((sum.p_BG - expected.p_BG).norm(), 0.0, 1e-12 * 100);
  // the products are of order 1e8 kg m^2 against diagonals of 1e10: round-off of 1e-13 of
  // the largest entry leaves them checked to better than 1e-4 relative
  const double scale = expected.I_G_B.cwiseAbs().maxCoeff();
  expectMatrixNear(sum.I_G_B, expected.I_G_B, 1e-12 * scale);
  EXPECT_GT(std::abs(expected.I_G_B(0, 1)), 1e6);
  EXPECT_GT(std::abs(expected.I_G_B(0, 2)), 1e6);
  EXPECT_GT(std::abs(expected.I_G_B(1, 2)), 1e6);
}

TEST(MassProperties, BlockInertiaIsThatOfItsEightPoints) {
  const Vector3 size(12.2, 2.44, 2.59);
  const MassProperties points = fromPoints(blockAsPoints(3.0e4, size, Vector3(1, 2, 3)));
  // m (ly^2 + lz^2) / 12 etc. by hand for the 40 ft container
  const Vector3 hand(3.0e4 * (2.44 * 2.44 + 2.59 * 2.59) / 12.0,
                     3.0e4 * (12.2 * 12.2 + 2.59 * 2.59) / 12.0,
                     3.0e4 * (12.2 * 12.2 + 2.44 * 2.44) / 12.0);
  expectMatrixNear(blockInertia(3.0e4, size), Matrix3(hand.asDiagonal()), 1e-9);
  expectMatrixNear(points.I_G_B, Matrix3(hand.asDiagonal()), 1e-9);
}

}  // namespace
}  // namespace shipmotion
