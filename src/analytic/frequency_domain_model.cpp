#include "src/analytic/frequency_domain_model.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace shipmotion {

using ComplexMatrix6 = Eigen::Matrix<std::complex<double>, 6, 6>;

ComplexVector6 solveFrequencyResponse(const Matrix6& M, const Matrix6& A, const Matrix6& B,
                                      const Matrix6& C, const ComplexVector6& F, double omega) {
  const std::complex<double> i_omega(0.0, omega);
  const ComplexMatrix6 H = (C - omega * omega * (M + A)).cast<std::complex<double>>() -
                           i_omega * B.cast<std::complex<double>>();
  const Eigen::FullPivLU<ComplexMatrix6> lu(H);
  if (!lu.isInvertible()) {
    std::ostringstream out;
    out << "the frequency-domain system is singular at omega = " << omega
        << " rad/s (a dof with neither mass, damping nor stiffness)";
    throw std::invalid_argument(out.str());
  }
  return lu.solve(F);
}

Matrix6 calcRestoringMatrix(const SubmergedProperties& submerged, double mass, const Vector3& p_WG,
                            const Vector3& p_WP, double rho, double g) {
  const double A_wp = submerged.waterplane_area;
  // waterplane moments about P from those about F (parallel axes)
  const double xf = submerged.p_WF.x() - p_WP.x(), yf = submerged.p_WF.y() - p_WP.y();
  const double Sx = A_wp * xf, Sy = A_wp * yf;                   // int x' dA, int y' dA
  const double Ixx = submerged.waterplane_Ixx + A_wp * yf * yf;  // int y'^2 dA
  const double Iyy = submerged.waterplane_Iyy + A_wp * xf * xf;  // int x'^2 dA
  const double Ixy = submerged.waterplane_Ixy + A_wp * xf * yf;  // int x' y' dA
  const Vector3 c = submerged.p_WC - p_WP, gc = p_WG - p_WP;
  const double rho_g = rho * g, rho_g_V = rho * g * submerged.volume, m_g = mass * g;
  const double vertical = rho_g_V * c.z() - m_g * gc.z();
  Matrix6 C = Matrix6::Zero();
  C(kHeave, kHeave) = rho_g * A_wp;
  C(kHeave, kRoll) = C(kRoll, kHeave) = rho_g * Sy;
  C(kHeave, kPitch) = C(kPitch, kHeave) = -rho_g * Sx;
  C(kRoll, kRoll) = rho_g * Ixx + vertical;
  C(kRoll, kPitch) = C(kPitch, kRoll) = -rho_g * Ixy;
  C(kPitch, kPitch) = rho_g * Iyy + vertical;
  C(kRoll, kYaw) = -rho_g_V * c.x() + m_g * gc.x();
  C(kPitch, kYaw) = -rho_g_V * c.y() + m_g * gc.y();
  return C;
}

FrequencyDomainModel::FrequencyDomainModel(FrequencyDomainInput input) : input_(std::move(input)) {
  const BemData& data = *input_.data;
  for (const WaveComponent& c : input_.components) {
    if (c.amplitude == 0.0 || data.omega.empty() || c.omega < data.omega.front() ||
        c.omega > data.omega.back()) {
      if (c.amplitude != 0.0) ++skipped_;
      responses_.push_back(ComplexVector6::Zero());
      continue;
    }
    // the incident wave's complex amplitude at O (wave_field.h, e^(-i omega t))
    const double theta = c.wave_number * (input_.p_WO.x() * std::cos(c.heading) +
                                          input_.p_WO.y() * std::sin(c.heading)) +
                         c.phase;
    const ComplexVector6 F =
        interpolateExcitation(data, c.omega, c.heading) * (c.amplitude * std::polar(1.0, theta));
    responses_.push_back(solveFrequencyResponse(
        input_.mass, interpolateAddedMass(data, c.omega),
        interpolateRadiationDamping(data, c.omega) + input_.damping, input_.stiffness, F, c.omega));
  }
}

Vector6 FrequencyDomainModel::calcMotion(double time, const Vector3& drift) const {
  Vector6 eta = Vector6::Zero();
  for (std::size_t j = 0; j < responses_.size(); ++j) {
    const WaveComponent& c = input_.components[j];
    const double shift =
        c.wave_number * (drift.x() * std::cos(c.heading) + drift.y() * std::sin(c.heading));
    const std::complex<double> e = std::polar(1.0, shift - c.omega * time);
    for (int i = 0; i < 6; ++i) eta(i) += (responses_[j](i) * e).real();
  }
  return eta;
}

double FrequencyDomainModel::getLongestPeriod() const {
  double longest = 0.0;
  for (std::size_t j = 0; j < responses_.size(); ++j) {
    if (responses_[j].isZero(0.0)) continue;
    longest = std::max(longest, 2.0 * kPi / input_.components[j].omega);
  }
  return longest;
}

}  // namespace shipmotion
