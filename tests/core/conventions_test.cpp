// ctest-labels: unit
#include "src/core/conventions.h"

#include <gtest/gtest.h>

namespace shipmotion {
namespace {

TEST(Conventions, PositiveRollPutsStarboardDown) {
  const SimTK::Rotation R_WB = rotationFromRollPitchYaw(degToRad(10.0), 0.0, 0.0);
  const SimTK::Vec3 p_W_starboard = R_WB * SimTK::Vec3(0, -1, 0);  // y_B to port
  EXPECT_LT(p_W_starboard[2], 0.0);
}

TEST(Conventions, PositivePitchPutsBowDown) {
  const SimTK::Rotation R_WB = rotationFromRollPitchYaw(0.0, degToRad(5.0), 0.0);
  EXPECT_LT((R_WB * SimTK::Vec3(1, 0, 0))[2], 0.0);
}

TEST(Conventions, PositiveYawTurnsBowToPort) {
  const SimTK::Rotation R_WB = rotationFromRollPitchYaw(0.0, 0.0, degToRad(30.0));
  EXPECT_GT((R_WB * SimTK::Vec3(1, 0, 0))[1], 0.0);
}

TEST(Conventions, RollPitchYawRoundTrip) {
  const double roll = 0.3, pitch = -0.2, yaw = 1.1;
  const SimTK::Rotation R_WB = rotationFromRollPitchYaw(roll, pitch, yaw);
  // R_WB = Rz(yaw) Ry(pitch) Rx(roll), composed by hand.
  const SimTK::Rotation Rz(yaw, SimTK::ZAxis), Ry(pitch, SimTK::YAxis), Rx(roll, SimTK::XAxis);
  const SimTK::Rotation R_expected = Rz * Ry * Rx;
  EXPECT_NEAR((R_WB.asMat33() - R_expected.asMat33()).norm(), 0.0, 1e-14);
  const Vector3 rpy = rollPitchYawFromRotation(R_WB);
  EXPECT_NEAR(rpy[0], roll, 1e-14);
  EXPECT_NEAR(rpy[1], pitch, 1e-14);
  EXPECT_NEAR(rpy[2], yaw, 1e-14);
}

TEST(Conventions, RollPitchYawOfAnEigenRotationMatchesThatOfSimbodys) {
  // the angles straight from an orthonormal R_WB (no re-orthonormalisation) against the
  // angles that built it, over heels beyond a capsize and every heading
  for (const double roll : {-2.5, -0.7, 0.0, 0.05, 1.2, 3.0}) {
    for (const double pitch : {-1.4, -0.1, 0.0, 0.3, 1.5}) {
      for (const double yaw : {-3.1, -1.0, 0.0, 0.4, 2.9}) {
        const Matrix3 R_WB = toEigen(rotationFromRollPitchYaw(roll, pitch, yaw));
        const Vector3 rpy = rollPitchYawFromRotation(R_WB);
        EXPECT_NEAR(rpy[0], roll, 1e-13) << roll << " " << pitch << " " << yaw;
        EXPECT_NEAR(rpy[1], pitch, 1e-13) << roll << " " << pitch << " " << yaw;
        EXPECT_NEAR(rpy[2], yaw, 1e-13) << roll << " " << pitch << " " << yaw;
      }
    }
  }
}

TEST(Conventions, LoadAndSpeedConversionsInvert) {
  const SimTK::Rotation R_WB = rotationFromRollPitchYaw(0.1, 0.2, 0.3);
  Vector6 tau;
  tau << 1, 2, 3, 4, 5, 6;
  const SimTK::SpatialVec F = spatialForceInGround(tau, R_WB);
  // torque first in Simbody's order
  EXPECT_NEAR((F[0] - R_WB * SimTK::Vec3(4, 5, 6)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((shipLoadInBody(F, R_WB) - tau).norm(), 0.0, 1e-14);
  const SimTK::SpatialVec u = freeSpeedsFromNu(tau, R_WB);
  EXPECT_NEAR((u[0] - R_WB * SimTK::Vec3(4, 5, 6)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((nuFromFreeSpeeds(u[0], u[1], R_WB) - tau).norm(), 0.0, 1e-14);
}

TEST(Conventions, SkewIsCrossProduct) {
  const Vector3 a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_NEAR((skew(a) * b - a.cross(b)).norm(), 0.0, 1e-14);
}

TEST(Conventions, VectorConversionsCopyEveryElementOfContiguousAndStridedVectors) {
  SimTK::Matrix m(2, 3);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = 10 * i + j;
  const SimTK::Vector column = m.col(2);  // contiguous
  EXPECT_EQ(toEigenVector(column), Eigen::Vector2d(2, 12));
  SimTK::VectorView row = m.updRow(1).updTranspose();  // a stride of 2
  ASSERT_FALSE(row.hasContiguousData());
  EXPECT_EQ(toEigenVector(row), Eigen::Vector3d(10, 11, 12));
  copyToSimTKVector(Eigen::Vector3d(-1, -2, -3), row);
  EXPECT_EQ(m(1, 0), -1);
  EXPECT_EQ(m(1, 2), -3);
  EXPECT_EQ(m(0, 1), 1);  // the other row untouched
  const SimTK::Vector back = toSimTKVector(Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(back[0], 4);
  EXPECT_EQ(back[2], 6);
}

}  // namespace
}  // namespace shipmotion
