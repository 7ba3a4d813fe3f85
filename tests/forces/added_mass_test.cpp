// ctest-labels: unit
#include "forces/added_mass.h"

#include <gtest/gtest.h>

#include <random>

namespace shipmotion {
namespace {

Matrix6 randomSymmetricPositive(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix6 X;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) X(i, j) = u(rng);
  return X * X.transpose() + Matrix6::Identity();
}

TEST(AddedMass, KirchhoffFormHasZeroPower) {
  // nu . C(nu) nu = 0 for any symmetric M: the Coriolis terms do no work
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Matrix6 M = randomSymmetricPositive(rng);
    Vector6 nu;
    for (int i = 0; i < 6; ++i) nu[i] = u(rng);
    EXPECT_NEAR(nu.dot(calcCoriolisKirchhoff(M, nu)), 0.0, 1e-12);
  }
}

TEST(AddedMass, RigidBodyCoriolisMatchesNewtonEuler) {
  // for a rigid body about Bo with G at r: force = m (w x v + w x (w x r)),
  // moment = m r x (w x v) + w x (I_Bo w)  (Fossen 2011, eq. 3.47)
  MassProperties body;
  body.mass = 3.0;
  body.p_BG = Vector3(0.4, -0.2, 1.1);
  body.I_G_B << 2.0, 0.1, 0.0, 0.1, 3.0, 0.2, 0.0, 0.2, 4.0;
  const Matrix6 M = calcRigidBodyInertia(body);
  const Vector3 v(1.0, -0.5, 0.3), w(0.2, 0.7, -0.4);
  Vector6 nu;
  nu << v, w;
  const Vector3& r = body.p_BG;
  const Matrix3 I_Bo = M.bottomRightCorner<3, 3>();
  const Vector3 force = body.mass * (w.cross(v) + w.cross(w.cross(r)));
  const Vector3 moment = body.mass * r.cross(w.cross(v)) + w.cross(I_Bo * w);
  const Vector6 c = calcCoriolisKirchhoff(M, nu);
  EXPECT_NEAR((c.head<3>() - force).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.tail<3>() - moment).norm(), 0.0, 1e-12);
}

TEST(AddedMass, ShiftPreservesKineticEnergy) {
  // 1/2 nu_P^T A_P nu_P = 1/2 nu^T A_Bo nu with nu_P the velocity of P
  std::mt19937 rng(11);
  const Matrix6 A_P = randomSymmetricPositive(rng);
  const Vector3 p_BP(3.0, -1.0, 6.0);
  const Matrix6 A_Bo = shiftInertiaMatrix(A_P, p_BP);
  Vector6 nu;
  nu << 0.3, -0.1, 0.2, 0.05, -0.02, 0.01;
  Vector6 nu_P = nu;
  nu_P.head<3>() += Vector3(nu.tail<3>()).cross(p_BP);
  EXPECT_NEAR(nu_P.dot(A_P * nu_P), nu.dot(A_Bo * nu), 1e-12 * nu.dot(A_Bo * nu));
}

TEST(AddedMass, CorrectionGivesTheAddedMassAcceleration) {
  // Simbody's M_RB nu' = tau + f_A - C_RB nu must equal (M_RB + A) nu' = tau - C_RB nu - C_A nu
  std::mt19937 rng(3);
  const Matrix6 M_RB = randomSymmetricPositive(rng), A = randomSymmetricPositive(rng);
  Vector6 tau, nu;
  tau << 1, -2, 3, 0.5, -0.1, 0.7;
  nu << 0.2, 0.1, -0.3, 0.05, 0.02, -0.04;
  const Matrix6 inverse = (M_RB + A).inverse();
  const Vector6 f_A = calcAddedMassCorrection(M_RB, A, inverse, tau, nu);
  const Vector6 nu_dot_simbody =
      M_RB.fullPivLu().solve(tau + f_A - calcCoriolisKirchhoff(M_RB, nu));
  const Vector6 nu_dot_exact = (M_RB + A).fullPivLu().solve(tau - calcCoriolisKirchhoff(M_RB, nu) -
                                                            calcCoriolisKirchhoff(A, nu));
  EXPECT_NEAR((nu_dot_simbody - nu_dot_exact).norm(), 0.0, 1e-12 * nu_dot_exact.norm());
}

TEST(AddedMass, RejectsAsymmetricAndIndefiniteMatrices) {
  Matrix6 A = Matrix6::Identity();
  A(0, 1) = 0.5;
  EXPECT_THROW(validateAddedMass(A), std::invalid_argument);
  Matrix6 B = Matrix6::Identity();
  B(2, 2) = -1.0;
  try {
    validateAddedMass(B);
    FAIL() << "an indefinite matrix was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("positive semi-definite"), std::string::npos);
  }
  Matrix6 C = Matrix6::Identity();
  C(4, 4) = std::nan("");
  EXPECT_THROW(validateAddedMass(C), std::invalid_argument);
  EXPECT_NO_THROW(validateAddedMass(Matrix6::Zero()));
}

}  // namespace
}  // namespace shipmotion
