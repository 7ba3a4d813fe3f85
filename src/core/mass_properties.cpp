#include "src/core/mass_properties.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace shipmotion {

void validateMassProperties(const MassProperties& properties, const std::string& what) {
  const auto fail = [&](const std::string& message) {
    throw std::invalid_argument(what + ": " + message);
  };
  if (!std::isfinite(properties.mass) || properties.mass <= 0.0) {
    std::ostringstream out;
    out << "mass " << properties.mass << " kg is invalid; it must be finite and > 0";
    fail(out.str());
  }
  if (!properties.p_BG.allFinite()) fail("centre of gravity has a non-finite coordinate");
  const Matrix3& I = properties.I_G_B;
  if (!I.allFinite()) fail("inertia has a non-finite entry");
  if ((I - I.transpose()).norm() > 1e-9 * std::max(1.0, I.norm())) fail("inertia is not symmetric");
  const Eigen::SelfAdjointEigenSolver<Matrix3> solver(I);
  const Vector3 principal = solver.eigenvalues();
  if (principal.minCoeff() <= 0.0) {
    std::ostringstream out;
    out << "inertia is not positive definite (principal moments " << principal.transpose()
        << " kg m^2; all must be > 0)";
    fail(out.str());
  }
  const double slack = 1e-9 * principal.sum();
  if (principal[0] + principal[1] < principal[2] - slack) {
    std::ostringstream out;
    out << "inertia violates the triangle inequality (principal moments " << principal.transpose()
        << " kg m^2): no rigid body has it";
    fail(out.str());
  }
}

MassProperties combine(const MassProperties& a, const MassProperties& b) {
  MassProperties sum;
  sum.mass = a.mass + b.mass;
  sum.p_BG = (a.mass * a.p_BG + b.mass * b.p_BG) / sum.mass;
  // parallel axis: I_G = I_Gi + m_i (|d|^2 1 - d d^T), d = G_i - G
  const auto shifted = [&](const MassProperties& part) {
    const Vector3 d = part.p_BG - sum.p_BG;
    return Matrix3(part.I_G_B +
                   part.mass * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose()));
  };
  sum.I_G_B = shifted(a) + shifted(b);
  return sum;
}

Matrix3 blockInertia(double mass, const Vector3& size) {
  const Vector3 s2 = size.cwiseProduct(size);
  return (mass / 12.0 * Vector3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y())).asDiagonal();
}

}  // namespace shipmotion
