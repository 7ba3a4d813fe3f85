#include "src/hydrodynamics/bem_data.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace shipmotion {

namespace {

Matrix6 pointShift(const Vector3& r) {
  Matrix6 H = Matrix6::Identity();
  Matrix3 S;
  S << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  H.block<3, 3>(0, 3) = -S;
  return H;
}

[[noreturn]] void fail(const BemData& data, const std::string& variable, const std::string& what) {
  throw std::invalid_argument(data.file + ": " + variable + ": " + what);
}

void checkFinite(const BemData& data, const std::string& variable, const Matrix6& m,
                 std::size_t row) {
  if (!m.allFinite()) {
    std::ostringstream out;
    out << "not a finite number at frequency index " << row << " (omega = " << data.omega[row]
        << " rad/s)";
    fail(data, variable, out.str());
  }
}

void checkFiniteTable(const BemData& data, const std::string& variable,
                      const std::vector<std::vector<ComplexVector6>>& table) {
  if (table.empty()) return;
  if (table.size() != data.headings.size()) fail(data, variable, "one row per heading expected");
  for (std::size_t h = 0; h < table.size(); ++h) {
    if (table[h].size() != data.omega.size())
      fail(data, variable, "one value per frequency expected");
    for (std::size_t i = 0; i < table[h].size(); ++i) {
      for (int k = 0; k < 6; ++k) {
        if (!std::isfinite(table[h][i](k).real()) || !std::isfinite(table[h][i](k).imag())) {
          std::ostringstream out;
          out << "not a finite number at heading index " << h << ", frequency index " << i
              << " (omega = " << data.omega[i] << " rad/s), dof " << k + 1;
          fail(data, variable, out.str());
        }
      }
    }
  }
}

// index i and weight w with x = (1 - w) x_i + w x_(i+1); x inside [x_0, x_n-1]
std::pair<std::size_t, double> bracket(const std::vector<double>& xs, double x) {
  if (xs.size() == 1) return {0, 0.0};
  const auto upper = std::upper_bound(xs.begin(), xs.end(), x);
  std::size_t i = upper == xs.begin() ? 0 : static_cast<std::size_t>(upper - xs.begin()) - 1;
  i = std::min(i, xs.size() - 2);
  return {i, (x - xs[i]) / (xs[i + 1] - xs[i])};
}

void checkInside(const BemData& data, const std::string& name, double value,
                 const std::vector<double>& range, double slack) {
  if (!(value >= range.front() - slack && value <= range.back() + slack)) {
    std::ostringstream out;
    out.precision(10);
    out << data.file << ": " << name << " = " << value << " is outside the data's range ["
        << range.front() << ", " << range.back() << "]";
    throw std::invalid_argument(out.str());
  }
}

}  // namespace

void shiftReferencePoint(BemData& data, const Vector3& p_new) {
  const Matrix6 H = pointShift(data.reference_point - p_new);
  const Matrix6 Ht = H.transpose();
  for (auto& m : data.added_mass) m = Ht * m * H;
  for (auto& m : data.radiation_damping) m = Ht * m * H;
  if (data.added_mass_infinite) *data.added_mass_infinite = Ht * *data.added_mass_infinite * H;
  if (data.added_mass_zero) *data.added_mass_zero = Ht * *data.added_mass_zero * H;
  const Eigen::Matrix<std::complex<double>, 6, 6> Hc = Ht.cast<std::complex<double>>();
  for (auto* table : {&data.excitation, &data.froude_krylov, &data.diffraction}) {
    for (auto& row : *table) {
      for (auto& x : row) x = Hc * x;
    }
  }
  // H^T C H keeps C33 and the heave-rotation coupling right; C44 and C55 of a floating body
  // (rho g V GM) change with the point in a way no congruence gives (the weight's lever).
  // shipmotion takes its restoring from the hull's exact hydrostatics, not from this matrix.
  if (data.hydrostatic_stiffness)
    *data.hydrostatic_stiffness = Ht * *data.hydrostatic_stiffness * H;
  data.reference_point = p_new;
}

void checkBemData(const BemData& data) {
  if (data.omega.empty()) fail(data, "omega", "no frequencies");
  for (std::size_t i = 0; i < data.omega.size(); ++i) {
    if (!std::isfinite(data.omega[i]) || data.omega[i] <= 0.0) {
      std::ostringstream out;
      out << "frequency index " << i << " is " << data.omega[i] << "; allowed: finite, > 0";
      fail(data, "omega", out.str());
    }
    if (i > 0 && !(data.omega[i] > data.omega[i - 1])) {
      std::ostringstream out;
      out << "frequencies not strictly increasing: omega[" << i - 1 << "] = " << data.omega[i - 1]
          << ", omega[" << i << "] = " << data.omega[i];
      fail(data, "omega", out.str());
    }
  }
  if (data.added_mass.size() != data.omega.size())
    fail(data, "added_mass", "one matrix per frequency expected");
  if (data.radiation_damping.size() != data.omega.size())
    fail(data, "radiation_damping", "one matrix per frequency expected");
  for (std::size_t i = 0; i < data.omega.size(); ++i) {
    checkFinite(data, "added_mass", data.added_mass[i], i);
    checkFinite(data, "radiation_damping", data.radiation_damping[i], i);
  }
  for (std::size_t h = 0; h < data.headings.size(); ++h) {
    if (!std::isfinite(data.headings[h])) fail(data, "wave_direction", "not a finite number");
    if (h > 0 && !(data.headings[h] > data.headings[h - 1]))
      fail(data, "wave_direction", "headings not strictly increasing");
  }
  checkFiniteTable(data, "excitation_force", data.excitation);
  checkFiniteTable(data, "Froude_Krylov_force", data.froude_krylov);
  checkFiniteTable(data, "diffraction_force", data.diffraction);
  if (data.added_mass_infinite && !data.added_mass_infinite->allFinite())
    fail(data, "added_mass (infinite frequency)", "not a finite number");
  if (data.hydrostatic_stiffness && !data.hydrostatic_stiffness->allFinite())
    fail(data, "hydrostatic_stiffness", "not a finite number");
  if (!(data.water_density > 0.0) || !std::isfinite(data.water_density))
    fail(data, "rho", "must be finite and > 0");
  if (!(data.gravity > 0.0) || !std::isfinite(data.gravity))
    fail(data, "g", "must be finite and > 0");
  if (!(data.water_depth > 0.0)) fail(data, "water_depth", "must be > 0 (infinity: deep water)");
}

ComplexVector6 interpolateExcitation(const BemData& data, double omega, double heading,
                                     ExcitationPart part) {
  const auto& table = part == ExcitationPart::kTotal ? data.excitation : data.diffraction;
  if (table.empty()) {
    throw std::invalid_argument(
        data.file + ": has no " +
        (part == ExcitationPart::kTotal ? std::string("excitation") : std::string("diffraction")) +
        " force");
  }
  checkInside(data, "wave frequency omega (rad/s)", omega, data.omega, 0.0);
  const auto [i, w] = bracket(data.omega, omega);
  const auto atHeading = [&](std::size_t hh) {
    if (data.omega.size() == 1) return table[hh][0];
    return ComplexVector6((1.0 - w) * table[hh][i] + w * table[hh][i + 1]);
  };
  // headings that differ by 2 pi are the same wave: heading into [h_0 - 1e-9, h_0 + 2 pi)
  const std::vector<double>& hs = data.headings;
  const double slack = 1e-9;
  double d = std::fmod(heading - hs.front(), 2.0 * kPi);
  if (d < -slack) d += 2.0 * kPi;
  if (d >= 2.0 * kPi - slack) d -= 2.0 * kPi;
  const double wrapped = hs.front() + d;
  if (wrapped <= hs.back() + slack) {
    if (hs.size() == 1) return atHeading(0);
    const auto [h, v] = bracket(hs, wrapped);
    return (1.0 - v) * atHeading(h) + v * atHeading(h + 1);
  }
  // between the last heading and the first + 2 pi: interpolated across only when the table
  // goes round the circle (that gap no wider than its widest step); otherwise the data do
  // not cover the heading (e.g. a half table of a symmetric body) and it is an error
  double widest = 0.0;
  for (std::size_t k = 1; k < hs.size(); ++k) widest = std::max(widest, hs[k] - hs[k - 1]);
  const double gap = hs.front() + 2.0 * kPi - hs.back();
  if (hs.size() < 2 || gap > widest + slack) {
    std::ostringstream out;
    out.precision(10);
    out << data.file << ": wave heading (rad) = " << heading << " (" << wrapped
        << " modulo 2 pi) is outside the data's range [" << hs.front() << ", " << hs.back()
        << "], which does not go round the circle";
    throw std::invalid_argument(out.str());
  }
  const double v = (wrapped - hs.back()) / gap;
  return (1.0 - v) * atHeading(hs.size() - 1) + v * atHeading(0);
}

Matrix6 interpolateAddedMass(const BemData& data, double omega) {
  checkInside(data, "omega (rad/s)", omega, data.omega, 0.0);
  if (data.omega.size() == 1) return data.added_mass[0];
  const auto [i, w] = bracket(data.omega, omega);
  return (1.0 - w) * data.added_mass[i] + w * data.added_mass[i + 1];
}

Matrix6 interpolateRadiationDamping(const BemData& data, double omega) {
  checkInside(data, "omega (rad/s)", omega, data.omega, 0.0);
  if (data.omega.size() == 1) return data.radiation_damping[0];
  const auto [i, w] = bracket(data.omega, omega);
  return (1.0 - w) * data.radiation_damping[i] + w * data.radiation_damping[i + 1];
}

}  // namespace shipmotion
