#include "forces/wave_load.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "forces/hull_load_force.h"

namespace shipmotion {
namespace {

// 7-point degree-5 rule on a triangle: barycentric (a, b, b) and permutations, weights sum 1
constexpr double kCentreWeight = 0.225;
constexpr double kA1 = 0.059715871789769820, kB1 = 0.470142064105115090;
constexpr double kW1 = 0.132394152788506181;
constexpr double kA2 = 0.797426985353087322, kB2 = 0.101286507323456339;
constexpr double kW2 = 0.125939180544827153;

// running force and moment about Bo, both in W
struct LoadSum {
  Vector3 F_W = Vector3::Zero();
  Vector3 M_Bo_W = Vector3::Zero();
};

// adds -int p n dS over the flat triangle (q0, q1, q2) (W, counter-clockwise from outside)
// for the pressure p linear over it with vertex values p0, p1, p2: exact.
void addLinearPressure(const Vector3& q0, const Vector3& q1, const Vector3& q2, double p0,
                       double p1, double p2, const Vector3& p_WBo, LoadSum& sum) {
  const Vector3 N = 0.5 * (q1 - q0).cross(q2 - q0);  // A n
  const double A = N.norm();
  if (A == 0.0) return;
  const Vector3 n = N / A;
  // int p dS = A (p0 + p1 + p2) / 3; int p r dS = A/12 (sum p_i r_i + (sum p_i)(sum r_i))
  const Vector3 r0 = q0 - p_WBo, r1 = q1 - p_WBo, r2 = q2 - p_WBo;
  const double sum_p = p0 + p1 + p2;
  const Vector3 int_pr = A / 12.0 * (p0 * r0 + p1 * r1 + p2 * r2 + sum_p * (r0 + r1 + r2));
  sum.F_W -= (A * sum_p / 3.0) * n;
  sum.M_Bo_W -= int_pr.cross(n);
}

// adds -int rho_g h_w n dS over the flat triangle by the 7-point rule.
void addDynamicPressure(const Vector3& q0, const Vector3& q1, const Vector3& q2,
                        const WaveSnapshot& sea, double rho_g, const Vector3& p_WBo,
                        LoadSum& sum) {
  const Vector3 N = 0.5 * (q1 - q0).cross(q2 - q0);  // A n
  double int_p = 0.0;
  Vector3 int_pr = Vector3::Zero();
  auto add = [&](double w, double l0, double l1, double l2) {
    const Vector3 q = l0 * q0 + l1 * q1 + l2 * q2;
    const double p = w * sea.calcPressureHead(q);
    int_p += p;
    int_pr += p * (q - p_WBo);
  };
  add(kCentreWeight, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
  add(kW1, kA1, kB1, kB1);
  add(kW1, kB1, kA1, kB1);
  add(kW1, kB1, kB1, kA1);
  add(kW2, kA2, kB2, kB2);
  add(kW2, kB2, kA2, kB2);
  add(kW2, kB2, kB2, kA2);
  // -int p n dS = -(A n) sum w p; the moment -int r x p n dS = -(sum w p r) x (A n)
  sum.F_W -= rho_g * int_p * N;
  sum.M_Bo_W -= rho_g * int_pr.cross(N);
}

// the part of triangle q with level d < 0 (d linear over it; a vertex at d = 0 counts as
// dry, as in computeSubmerged): 0, 1 or 2 triangles with the orientation kept.
int clipTriangle(const Vector3 q[3], const double d[3], Vector3 out[2][3]) {
  const bool dry[3] = {d[0] >= 0.0, d[1] >= 0.0, d[2] >= 0.0};
  const int n_dry = int(dry[0]) + int(dry[1]) + int(dry[2]);
  if (n_dry == 3) return 0;
  if (n_dry == 0) {
    out[0][0] = q[0];
    out[0][1] = q[1];
    out[0][2] = q[2];
    return 1;
  }
  int i0 = 0;  // the odd one out
  if (n_dry == 1) {
    while (!dry[i0]) ++i0;
  } else {
    while (dry[i0]) ++i0;
  }
  const int i1 = (i0 + 1) % 3, i2 = (i0 + 2) % 3;
  const Vector3 ab = q[i0] + d[i0] / (d[i0] - d[i1]) * (q[i1] - q[i0]);
  const Vector3 ac = q[i0] + d[i0] / (d[i0] - d[i2]) * (q[i2] - q[i0]);
  if (n_dry == 1) {
    out[0][0] = ab, out[0][1] = q[i1], out[0][2] = q[i2];
    out[1][0] = ab, out[1][1] = q[i2], out[1][2] = ac;
    return 2;
  }
  out[0][0] = q[i0], out[0][1] = ab, out[0][2] = ac;
  return 1;
}

}  // namespace

FroudeKrylovLoad::FroudeKrylovLoad(std::shared_ptr<const HullMesh> mesh,
                                   std::shared_ptr<const WaveField> field, double water_density,
                                   const WaveLoadOptions& options,
                                   std::shared_ptr<const WaveExcitationModel> excitation)
    : mesh_(std::move(mesh)), field_(std::move(field)), excitation_(std::move(excitation)) {
  if (!mesh_) throw std::invalid_argument("froude_krylov: no hull mesh given");
  if (!field_) throw std::invalid_argument("froude_krylov: no wave field given");
  if (!(water_density > 0.0) || !std::isfinite(water_density)) {
    std::ostringstream out;
    out << "froude_krylov: water density " << water_density
        << " kg/m^3 is invalid; valid range: finite, > 0";
    throw std::invalid_argument(out.str());
  }
  if (!(options.panel_size >= 0.0) || !std::isfinite(options.panel_size) ||
      !(options.panels_per_wavelength > 0.0) || !std::isfinite(options.panels_per_wavelength)) {
    std::ostringstream out;
    out << "froude_krylov: panel_size " << options.panel_size << " m (valid: >= 0, 0 = auto) and "
        << "panels_per_wavelength " << options.panels_per_wavelength << " (valid: > 0)";
    throw std::invalid_argument(out.str());
  }
  rho_g_ = water_density * field_->getGravity();
  panel_size_ = options.panel_size > 0.0
                    ? options.panel_size
                    : field_->calcShortestWavelength() / options.panels_per_wavelength;
  // refine each hull triangle into m^2 congruent panels with edges <= panel_size
  for (const auto& t : mesh_->triangles) {
    const Vector3& a = mesh_->vertices[t[0]];
    const Vector3& b = mesh_->vertices[t[1]];
    const Vector3& c = mesh_->vertices[t[2]];
    const double edge = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int m = std::isfinite(panel_size_) ? std::max(1, int(std::ceil(edge / panel_size_))) : 1;
    const Vector3 u = (b - a) / m, v = (c - a) / m;
    for (int i = 0; i < m; ++i) {
      for (int j = 0; i + j < m; ++j) {
        const Vector3 p = a + double(i) * u + double(j) * v;
        panels_.push_back({{p, p + u, p + v}});
        if (i + j + 1 < m) panels_.push_back({{p + u, p + u + v, p + v}});
      }
    }
  }
}

Vector6 FroudeKrylovLoad::calcLoad(const HullMotion& motion) const {
  const WaveSnapshot sea(*field_, motion.time);
  const double bound = sea.getAmplitudeBound();  // |zeta| <= bound everywhere
  LoadSum sum;
  for (const Panel& panel : panels_) {
    const Vector3 q[3] = {motion.R_WB * panel.p_B[0] + motion.p_WBo,
                          motion.R_WB * panel.p_B[1] + motion.p_WBo,
                          motion.R_WB * panel.p_B[2] + motion.p_WBo};
    const double z_min = std::min({q[0].z(), q[1].z(), q[2].z()});
    const double z_max = std::max({q[0].z(), q[1].z(), q[2].z()});
    if (z_min >= bound) continue;  // above every crest: dry
    if (z_max < -bound) {
      // below every trough: wet in both seas, the hydrostatic band is empty
      if (bound > 0.0) addDynamicPressure(q[0], q[1], q[2], sea, rho_g_, motion.p_WBo, sum);
      continue;
    }
    // near the surface: clip at the local elevation and at z = 0
    const double zeta[3] = {sea.calcElevation(q[0].x(), q[0].y()),
                            sea.calcElevation(q[1].x(), q[1].y()),
                            sea.calcElevation(q[2].x(), q[2].y())};
    const double d_wave[3] = {q[0].z() - zeta[0], q[1].z() - zeta[1], q[2].z() - zeta[2]};
    const double d_calm[3] = {q[0].z(), q[1].z(), q[2].z()};
    Vector3 wet[2][3];
    // the hydrostatic pressure rho g (-z) on the part wet in the wave minus the same on the
    // part wet in calm water (the hydrostatic element's share); both summed alike, so
    // that they cancel exactly when the surfaces coincide
    LoadSum band_wave, band_calm;
    const int n_wave = clipTriangle(q, d_wave, wet);
    for (int i = 0; i < n_wave; ++i) {
      const Vector3* w = wet[i];
      if (bound > 0.0) addDynamicPressure(w[0], w[1], w[2], sea, rho_g_, motion.p_WBo, sum);
      addLinearPressure(w[0], w[1], w[2], -rho_g_ * w[0].z(), -rho_g_ * w[1].z(),
                        -rho_g_ * w[2].z(), motion.p_WBo, band_wave);
    }
    const int n_calm = clipTriangle(q, d_calm, wet);
    for (int i = 0; i < n_calm; ++i) {
      const Vector3* w = wet[i];
      addLinearPressure(w[0], w[1], w[2], -rho_g_ * w[0].z(), -rho_g_ * w[1].z(),
                        -rho_g_ * w[2].z(), motion.p_WBo, band_calm);
    }
    sum.F_W += band_wave.F_W - band_calm.F_W;
    sum.M_Bo_W += band_wave.M_Bo_W - band_calm.M_Bo_W;
  }
  Vector6 tau;
  tau << motion.R_WB.transpose() * sum.F_W, motion.R_WB.transpose() * sum.M_Bo_W;
  if (excitation_) tau += excitation_->calcExcitation(*field_, motion);
  return tau;
}

double calcElevationAtHullPoint(const WaveField& field, const HullMotion& motion,
                                const Vector3& p_BoP) {
  const Vector3 p_WP = motion.R_WB * p_BoP + motion.p_WBo;
  return field.calcElevation(p_WP.x(), p_WP.y(), motion.time);
}

SimTK::Force::Custom addFroudeKrylovForce(SimTK::GeneralForceSubsystem& forces,
                                          const SimTK::MobilizedBody& hull,
                                          std::shared_ptr<const HullMesh> mesh,
                                          std::shared_ptr<const WaveField> field,
                                          double water_density, const WaveLoadOptions& options) {
  return addHullLoadForce(forces, hull,
                          std::make_shared<FroudeKrylovLoad>(std::move(mesh), std::move(field),
                                                             water_density, options));
}

}  // namespace shipmotion
