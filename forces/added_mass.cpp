#include "forces/added_mass.h"

#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace shipmotion {

Vector6 calcCoriolisKirchhoff(const Matrix6& M, const Vector6& nu) {
  const Vector6 momentum = M * nu;  // [p; h]
  const Vector3 v = nu.head<3>(), w = nu.tail<3>();
  const Vector3 p = momentum.head<3>(), h = momentum.tail<3>();
  Vector6 c;
  c << w.cross(p), v.cross(p) + w.cross(h);
  return c;
}

Matrix6 calcRigidBodyInertia(const MassProperties& properties) {
  const double m = properties.mass;
  const Vector3& r = properties.p_BG;
  Matrix6 M = Matrix6::Zero();
  M.topLeftCorner<3, 3>() = m * Matrix3::Identity();
  M.topRightCorner<3, 3>() = -m * skew(r);
  M.bottomLeftCorner<3, 3>() = m * skew(r);
  M.bottomRightCorner<3, 3>() =
      properties.I_G_B + m * (r.squaredNorm() * Matrix3::Identity() - r * r.transpose());
  return M;
}

Matrix6 shiftInertiaMatrix(const Matrix6& A_P, const Vector3& p_BP) {
  // velocity of P: v_P = v + w x r = v - S(r) w
  Matrix6 H = Matrix6::Identity();
  H.topRightCorner<3, 3>() = -skew(p_BP);
  return H.transpose() * A_P * H;
}

void validateAddedMass(const Matrix6& A) {
  if (!A.allFinite()) throw std::invalid_argument("added mass matrix has a non-finite entry");
  const double scale = std::max(1.0, A.cwiseAbs().maxCoeff());
  if ((A - A.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    throw std::invalid_argument("added mass matrix is not symmetric");
  }
  const Eigen::SelfAdjointEigenSolver<Matrix6> solver(A);
  const double smallest = solver.eigenvalues().minCoeff();
  if (smallest < -1e-12 * scale) {
    std::ostringstream out;
    out << "added mass matrix is not positive semi-definite (smallest eigenvalue " << smallest
        << "; all must be >= 0)";
    throw std::invalid_argument(out.str());
  }
}

Vector6 calcAddedMassCorrection(const Matrix6& M_RB, const Matrix6& A,
                                const Matrix6& inverse_total_inertia, const Vector6& tau,
                                const Vector6& nu) {
  const Vector6 coriolis_A = calcCoriolisKirchhoff(A, nu);
  const Vector6 nu_dot =
      inverse_total_inertia * (tau - calcCoriolisKirchhoff(M_RB, nu) - coriolis_A);
  return -A * nu_dot - coriolis_A;
}

}  // namespace shipmotion
