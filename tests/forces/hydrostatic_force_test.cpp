// ctest-labels: unit
#include "forces/hydrostatic_force.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "tests/support/box_barge.h"
#include "tests/support/environment.h"

namespace shipmotion {
namespace {

HullMotion poseToMotion(const Matrix3& R_WB, const Vector3& p_WBo) {
  HullMotion motion;
  motion.R_WB = R_WB;
  motion.p_WBo = p_WBo;
  return motion;
}

Matrix3 rotationRpy(double roll, double pitch, double yaw) {
  return toEigen(rotationFromRollPitchYaw(roll, pitch, yaw));
}

class HydrostaticForceTest : public ::testing::Test {
 protected:
  testing::BoxBarge box;
  std::shared_ptr<const HullMesh> mesh = std::make_shared<HullMesh>(makeBoxHull(100, 20, 10));
  HydrostaticLoad load{mesh, box.rho, box.g};
};

TEST_F(HydrostaticForceTest, UprightBoxCarriesItsDisplacement) {
  const Vector6 tau = load.calcLoad(poseToMotion(Matrix3::Identity(), Vector3(0, 0, -5)));
  EXPECT_NEAR(tau[kHeave], box.rho * box.g * box.volume(), 1e-9 * box.rho * box.g * box.volume());
  EXPECT_NEAR(tau.head<2>().norm(), 0.0, 1e-6);
  EXPECT_NEAR(tau.tail<3>().norm(), 0.0, 1e-3);
}

TEST_F(HydrostaticForceTest, SmallHeelGivesTheMetacentricMomentAboutG) {
  // roll moment about G = -rho g V GM sin(phi) (1 + BM tan^2 / (2 GM)) for the wall-sided box
  const double phi = degToRad(3.0);
  const Matrix3 R_WB = rotationRpy(phi, 0, 0);
  // keep the displacement: for a wall-sided box, heeling about the waterline centre keeps V
  const Vector3 p_WBo = -(R_WB * Vector3(0, 0, box.T));
  const HullMotion motion = poseToMotion(R_WB, p_WBo);
  const Vector6 tau = load.calcLoad(motion);
  const Vector3 F_B = tau.head<3>();
  const Vector3 M_G_B = Vector3(tau.tail<3>()) - Vector3(0, 0, box.KG).cross(F_B);
  const double GZ = std::sin(phi) * (box.GM_T() + box.BM_T() * std::pow(std::tan(phi), 2) / 2);
  const double weight = box.rho * box.g * box.volume();
  EXPECT_NEAR(F_B.norm(), weight, 1e-9 * weight);
  EXPECT_NEAR(M_G_B.x(), -weight * GZ, 1e-9 * weight * GZ);
}

TEST_F(HydrostaticForceTest, BuoyancyIsVerticalAndBoundedForRandomPoses) {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> angle(-kPi, kPi), height(-15.0, 15.0);
  const double full = box.rho * box.g * enclosedVolume(*mesh);
  for (int trial = 0; trial < 200; ++trial) {
    const Matrix3 R_WB = rotationRpy(angle(rng), angle(rng) / 2, angle(rng));
    const HullMotion motion = poseToMotion(R_WB, Vector3(1.0, -2.0, height(rng)));
    const Vector3 F_W = R_WB * Vector3(load.calcLoad(motion).head<3>());
    EXPECT_NEAR(F_W.head<2>().norm(), 0.0, 1e-9 * full);
    EXPECT_GE(F_W.z(), -1e-9 * full);
    EXPECT_LE(F_W.z(), full * (1 + 1e-12));
  }
}

TEST_F(HydrostaticForceTest, LoadIsMinusTheGradientOfThePotentialEnergy) {
  // central differences of U in W: translations give the force, small rotations about W
  // axes through Bo give the moment about Bo
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-0.4, 0.4), height(-9.0, -1.0);
  const double h_translation = 1e-4, h_rotation = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Matrix3 R_WB = rotationRpy(angle(rng), angle(rng), angle(rng));
    const Vector3 p_WBo(0.5, 0.3, height(rng));
    const Vector6 tau = load.calcLoad(poseToMotion(R_WB, p_WBo));
    const Vector3 F_W = R_WB * Vector3(tau.head<3>());
    const Vector3 M_W = R_WB * Vector3(tau.tail<3>());
    for (int i = 0; i < 3; ++i) {
      const Vector3 e = Vector3::Unit(i);
      const double dU_dx =
          (load.calcPotentialEnergy(poseToMotion(R_WB, p_WBo + h_translation * e)) -
           load.calcPotentialEnergy(poseToMotion(R_WB, p_WBo - h_translation * e))) /
          (2 * h_translation);
      const Matrix3 R_plus = Eigen::AngleAxisd(h_rotation, e).toRotationMatrix() * R_WB;
      const Matrix3 R_minus = Eigen::AngleAxisd(-h_rotation, e).toRotationMatrix() * R_WB;
      const double dU_da = (load.calcPotentialEnergy(poseToMotion(R_plus, p_WBo)) -
                            load.calcPotentialEnergy(poseToMotion(R_minus, p_WBo))) /
                           (2 * h_rotation);
      // scale: the weight times the hull's size; differences are accurate to ~1e-7 of it
      const double force_scale = box.rho * box.g * box.volume();
      EXPECT_NEAR(F_W[i], -dU_dx, 1e-6 * force_scale) << "trial " << trial << " axis " << i;
      EXPECT_NEAR(M_W[i], -dU_da, 1e-6 * force_scale * box.L) << "trial " << trial << " axis " << i;
    }
  }
}

TEST_F(HydrostaticForceTest, OutOfTheWaterHasNoLoadAndNoEnergy) {
  const HullMotion motion = poseToMotion(Matrix3::Identity(), Vector3(0, 0, 0.5));
  EXPECT_EQ(load.calcLoad(motion).norm(), 0.0);
  EXPECT_EQ(load.calcPotentialEnergy(motion), 0.0);
}

TEST_F(HydrostaticForceTest, OneMotionKeepsItsClippingOnlyForItsPoseAndMesh) {
  // HullMotion::getSubmerged: the loads of one evaluation share one clipping of the mesh;
  // a motion moved to another pose, or asked about another mesh, clips again
  HullMotion motion = poseToMotion(rotationRpy(0.1, 0.02, 0.3), Vector3(1, 0, -5));
  const Vector6 first = load.calcLoad(motion);
  EXPECT_EQ(load.calcLoad(motion), first);
  motion.p_WBo.z() = -6.0;
  EXPECT_EQ(load.calcLoad(motion), load.calcLoad(poseToMotion(motion.R_WB, motion.p_WBo)));
  EXPECT_GT(load.calcLoad(motion)[kHeave], first[kHeave]);  // deeper: more buoyancy
  motion.R_WB = rotationRpy(-0.1, 0.02, 0.3);
  EXPECT_EQ(load.calcLoad(motion), load.calcLoad(poseToMotion(motion.R_WB, motion.p_WBo)));
  const auto shorter = std::make_shared<HullMesh>(makeBoxHull(50, 20, 10));
  const HydrostaticLoad other{shorter, box.rho, box.g};
  const Vector6 on_shorter = other.calcLoad(motion);
  EXPECT_EQ(on_shorter, other.calcLoad(poseToMotion(motion.R_WB, motion.p_WBo)));
  EXPECT_NEAR(on_shorter[kHeave], 0.5 * load.calcLoad(motion)[kHeave],
              1e-9 * on_shorter[kHeave]);  // half the length: half the displacement
}

TEST_F(HydrostaticForceTest, RejectsBadWaterDensity) {
  EXPECT_THROW(HydrostaticLoad(mesh, -1.0, 9.81), std::invalid_argument);
  EXPECT_THROW(HydrostaticLoad(mesh, 1025.0, std::nan("")), std::invalid_argument);
}

// the closed forms again with another gravity and water density: g and rho enter only as
// their product rho g, and neither may be fixed inside the force element
using testing::Environment;

class HydrostaticForceEnvironmentTest : public ::testing::TestWithParam<Environment> {};

TEST_P(HydrostaticForceEnvironmentTest, BuoyancyAndMetacentricMomentScaleWithRhoG) {
  testing::BoxBarge box;
  box.rho = GetParam().rho;
  box.g = GetParam().g;
  const auto mesh = std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D));
  const HydrostaticLoad load(mesh, box.rho, box.g);
  const double weight = box.rho * box.g * box.volume();
  const Vector6 upright = load.calcLoad(poseToMotion(Matrix3::Identity(), Vector3(0, 0, -box.T)));
  EXPECT_NEAR(upright[kHeave], weight, 1e-9 * weight);
  const double phi = degToRad(3.0);
  const Matrix3 R_WB = rotationRpy(phi, 0, 0);
  const Vector6 tau = load.calcLoad(poseToMotion(R_WB, -(R_WB * Vector3(0, 0, box.T))));
  const Vector3 M_G_B =
      Vector3(tau.tail<3>()) - Vector3(0, 0, box.KG).cross(Vector3(tau.head<3>()));
  const double GZ = std::sin(phi) * (box.GM_T() + box.BM_T() * std::pow(std::tan(phi), 2) / 2);
  EXPECT_NEAR(M_G_B.x(), -weight * GZ, 1e-9 * weight * GZ);
  // U = -rho g V z_C, z_C = -T/2 upright
  EXPECT_NEAR(load.calcPotentialEnergy(poseToMotion(Matrix3::Identity(), Vector3(0, 0, -box.T))),
              weight * box.T / 2, 1e-9 * weight * box.T);
}

INSTANTIATE_TEST_SUITE_P(OtherGravityAndDensity, HydrostaticForceEnvironmentTest,
                         testing::otherEnvironments(), testing::environmentName);

}  // namespace
}  // namespace shipmotion
