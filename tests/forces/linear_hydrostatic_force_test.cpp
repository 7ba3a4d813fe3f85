// ctest-labels: analytic
#include "forces/linear_hydrostatic_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace shipmotion {
namespace {

constexpr double kRho = 1000.0, kG = 9.81, kR = 5.0;

HullMotion motionAt(double z, double roll, double pitch, double yaw = 0.0,
                    const Vector3& horizontal = Vector3::Zero()) {
  HullMotion motion;
  motion.R_WB = toEigen(rotationFromRollPitchYaw(roll, pitch, yaw));
  motion.p_WBo = horizontal + Vector3(0.0, 0.0, z);
  return motion;
}

// the sphere of radius 5 m (64 x 32 panels) floating with its centre near the waterline,
// G 2 m below the centre (as the Capytaine sphere)
class LinearHydrostaticsSphere : public ::testing::Test {
 protected:
  std::shared_ptr<const HullMesh> mesh = std::make_shared<HullMesh>(makeSphereHull(kR));
  FloatingEquilibrium eq = findEquilibrium(*mesh, 2.618e5, Vector3(0.0, 0.0, 3.0), kRho, kG);
  LinearHydrostaticLoad linear{mesh, kRho, kG, eq};
  HydrostaticLoad exact{mesh, kRho, kG};
};

// C33 = rho g A_wp and C44 = C55 = rho g (I_wp + V KB) about Bo (the pressure part; gravity
// is Simbody's): against the waterplane and volume of computeSubmerged at the equilibrium
// (another computation than the load's central differences; 1e-4: the differences' O(h^2)
// and the kink of A_wp(z) at the equator ring), and against the smooth sphere's closed forms
// rho g pi R^2 and rho g (2/3 pi R^3) R (the metacentre at the centre, R above Bo) within
// 0.5 % and 1 % (the inscribed 64-gon's area is 0.16 % low, its volume 0.3 %)
TEST_F(LinearHydrostaticsSphere, StiffnessIsTheWaterplaneAndTheMetacentre) {
  const SubmergedProperties s = eq.submerged;
  const Matrix3 C = linear.getStiffness();
  const double C33 = kRho * kG * s.waterplane_area;
  const double KB = s.p_WC.z() - eq.heave;
  const double C44 = kRho * kG * (s.waterplane_Ixx + s.volume * KB);
  const double C55 = kRho * kG * (s.waterplane_Iyy + s.volume * KB);
  EXPECT_NEAR(C(0, 0), C33, 1e-4 * C33);
  EXPECT_NEAR(C(1, 1), C44, 1e-4 * C44);
  EXPECT_NEAR(C(2, 2), C55, 1e-4 * C55);
  EXPECT_NEAR(C(0, 0), kRho * kG * kPi * kR * kR, 0.005 * C33);
  EXPECT_NEAR(C(1, 1), kRho * kG * (2.0 / 3.0) * kPi * std::pow(kR, 4), 0.01 * C44);
  // an upright symmetric hull: no heave-roll or roll-pitch coupling
  EXPECT_NEAR(C(0, 1), 0.0, 1e-6 * C(1, 1));
  EXPECT_NEAR(C(1, 2), 0.0, 1e-6 * C(1, 1));
}

// at the equilibrium the exact load; close to it the exact load to first order (the
// remainder shrinks 4x when the offset halves); surge, sway and yaw change nothing
TEST_F(LinearHydrostaticsSphere, IsTheExactLoadToFirstOrder) {
  const Vector6 at_eq = exact.calcLoad(motionAt(eq.heave, 0.0, 0.0));
  EXPECT_LE((linear.calcLoad(motionAt(eq.heave, 0.0, 0.0)) - at_eq).norm(), 1e-9 * at_eq.norm());
  const auto remainder = [&](double d) {
    const HullMotion m = motionAt(eq.heave + d, 0.2 * d, -0.1 * d);
    return (linear.calcLoad(m) - exact.calcLoad(m)).norm();
  };
  const double r1 = remainder(0.02), r2 = remainder(0.01);
  EXPECT_GT(r1 / r2, 3.0);
  EXPECT_LT(r1 / r2, 5.0);
  const Vector6 moved =
      linear.calcLoad(motionAt(eq.heave + 0.1, 0.01, 0.0, 1.3, Vector3(40.0, -7.0, 0.0)));
  const Vector6 still = linear.calcLoad(motionAt(eq.heave + 0.1, 0.01, 0.0));
  EXPECT_LE((moved - still).norm(), 1e-9 * still.norm());
}

// F = -dU/dq: the heave force and the roll moment from central differences of the energy
TEST_F(LinearHydrostaticsSphere, LoadIsMinusTheGradientOfItsEnergy) {
  const double h = 1e-4;
  for (double dz : {-0.3, 0.0, 0.25}) {
    const double z = eq.heave + dz;
    const double dU = (linear.calcPotentialEnergy(motionAt(z + h, 0.0, 0.0)) -
                       linear.calcPotentialEnergy(motionAt(z - h, 0.0, 0.0))) /
                      (2.0 * h);
    const double F = linear.calcLoad(motionAt(z, 0.0, 0.0))[kHeave];
    // the energy's Hessian and the load's Jacobian are separate differences: O(h^2) apart
    EXPECT_NEAR(-dU, F, 1e-6 * std::abs(F)) << dz;
  }
  // small roll about Bo: the moment about x_B is -dU/droll (to the first order in roll)
  const double roll = 0.01, hr = 1e-5;
  const double dU = (linear.calcPotentialEnergy(motionAt(eq.heave, roll + hr, 0.0)) -
                     linear.calcPotentialEnergy(motionAt(eq.heave, roll - hr, 0.0))) /
                    (2.0 * hr);
  const double M = linear.calcLoad(motionAt(eq.heave, roll, 0.0))[kRoll];
  EXPECT_NEAR(-dU, M, 1e-3 * std::abs(M));
}

}  // namespace
}  // namespace shipmotion
