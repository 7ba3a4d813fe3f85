#include "src/hydrostatics/equilibrium.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

namespace shipmotion {
namespace {

void requirePositiveFinite(double value, const char* name, const char* unit) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream out;
    out << name << " " << value << " " << unit << " is invalid; it must be finite and > 0";
    throw std::invalid_argument(out.str());
  }
}

// the problem in scaled form: unknowns [heave, roll, pitch], residuals
// [(rho V - m) / m, (y_C - y_G) / length, (x_C - x_G) / length], each angle paired with the
// lever it controls (roll moves B sideways, pitch moves it fore and aft)
struct Balance {
  const HullMesh& mesh;
  double mass;
  Vector3 p_BG;
  double rho;
  double length;  // m, lever scale

  HullPose pose(const Vector3& q) const {
    HullPose p;
    p.R_WB = rotationFromRollPitch(q[1], q[2]);
    p.p_WBo = Vector3(0.0, 0.0, q[0]);
    return p;
  }

  Vector3 residual(const Vector3& q, SubmergedProperties* sub_out = nullptr) const {
    const HullPose p = pose(q);
    // the waterplane's integrals only when the caller asks for them (the volume and centre
    // of buoyancy are the same bit for bit either way)
    SubmergedVolume sub;
    if (sub_out != nullptr) {
      *sub_out = computeSubmerged(mesh, p);
      sub.volume = sub_out->volume, sub.p_WC = sub_out->p_WC;
    } else {
      sub = computeSubmergedVolume(mesh, p);
    }
    const Vector3 p_WG = p.R_WB * p_BG + p.p_WBo;
    Vector3 r;
    r[0] = (rho * sub.volume - mass) / mass;
    // with no volume, p_WC is meaningless: count the levers as zero so that the volume
    // residual alone drives the step back into the water
    r[1] = sub.volume > 0.0 ? (sub.p_WC.y() - p_WG.y()) / length : 0.0;
    r[2] = sub.volume > 0.0 ? (sub.p_WC.x() - p_WG.x()) / length : 0.0;
    return r;
  }
};

// heave at which rho V = m for the given angles: V decreases monotonically with heave, so
// a bracketed regula falsi (Illinois variant) converges from the fully submerged and the
// fully dry heave
double solveHeave(const Balance& balance, double roll, double pitch, double tolerance) {
  const Matrix3 R_WB = rotationFromRollPitch(roll, pitch);
  double z_top = -HUGE_VAL, z_bottom = HUGE_VAL;
  for (const Vector3& v : balance.mesh.vertices) {
    const double z = R_WB.row(2).dot(v);
    z_top = std::max(z_top, z);
    z_bottom = std::min(z_bottom, z);
  }
  const auto f = [&](double heave) { return balance.residual(Vector3(heave, roll, pitch))[0]; };
  double a = -z_top, fa = f(a);     // fully submerged: fa >= 0
  double b = -z_bottom, fb = f(b);  // dry: fb = -1
  int side = 0;
  double c = a;
  for (int k = 0; k < 200; ++k) {
    c = (a * fb - b * fa) / (fb - fa);
    const double fc = f(c);
    if (std::abs(fc) <= tolerance || std::abs(b - a) <= 1e-15 * (z_top - z_bottom)) break;
    if ((fc > 0.0) == (fa > 0.0)) {
      a = c, fa = fc;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = c, fb = fc;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  return c;
}

}  // namespace

Matrix3 rotationFromRollPitch(double roll, double pitch) {
  return (Eigen::AngleAxisd(pitch, Vector3::UnitY()) * Eigen::AngleAxisd(roll, Vector3::UnitX()))
      .toRotationMatrix();
}

FloatingEquilibrium findEquilibrium(const HullMesh& mesh, double mass, const Vector3& p_BG,
                                    double rho, double g, const EquilibriumOptions& options) {
  requirePositiveFinite(mass, "mass", "kg");
  requirePositiveFinite(rho, "water density rho", "kg/m^3");
  requirePositiveFinite(g, "gravity g", "m/s^2");
  if (!p_BG.allFinite()) {
    std::ostringstream out;
    out << "centre of gravity p_BG (" << p_BG.transpose() << ") m is invalid; it must be finite";
    throw std::invalid_argument(out.str());
  }
  if (!std::isfinite(options.roll) || !std::isfinite(options.pitch)) {
    throw std::invalid_argument("equilibrium start or fixed roll/pitch must be finite");
  }
  const double V_total = enclosedVolume(mesh);
  if (!(V_total > 0.0)) {
    std::ostringstream out;
    out << "hull mesh '" << mesh.source << "' encloses volume " << V_total
        << " m^3; it must be > 0";
    throw std::invalid_argument(out.str());
  }
  if (mass > rho * V_total) {
    std::ostringstream out;
    out << "no floating equilibrium: mass " << mass
        << " kg exceeds the displacement at full immersion " << rho * V_total << " kg (rho " << rho
        << " kg/m^3 times " << V_total << " m^3 of '" << mesh.source << "')";
    throw std::invalid_argument(out.str());
  }
  Vector3 lo = Vector3::Constant(HUGE_VAL), hi = Vector3::Constant(-HUGE_VAL);
  for (const Vector3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Balance balance{mesh, mass, p_BG, rho, hi.x() - lo.x()};

  // start: upright draft from the total volume (exact for a prism), then the heave for the
  // start angles, then Newton on all free unknowns
  Vector3 q(-(lo.z() + (hi.z() - lo.z()) * mass / (rho * V_total)), options.roll, options.pitch);
  q[0] = solveHeave(balance, q[1], q[2], 1e-3 * options.tolerance);

  // free unknowns: heave always, roll and pitch as asked; residual rows pair with them
  int free_index[3];
  int n = 0;
  free_index[n++] = 0;
  if (options.free_roll) free_index[n++] = 1;
  if (options.free_pitch) free_index[n++] = 2;
  const auto reduced = [&](const Vector3& r) {
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) out[i] = r[free_index[i]];
    return out;
  };
  const double step[3] = {1e-6 * std::max(hi.z() - lo.z(), 1e-3), 1e-7, 1e-7};  // m, rad, rad

  Eigen::VectorXd r = reduced(balance.residual(q));
  int iteration = 0;
  for (; iteration < options.max_iterations && r.lpNorm<Eigen::Infinity>() > options.tolerance;
       ++iteration) {
    // central-difference Jacobian of the free residuals
    Eigen::MatrixXd J(n, n);
    for (int j = 0; j < n; ++j) {
      Vector3 dq = Vector3::Zero();
      dq[free_index[j]] = step[free_index[j]];
      J.col(j) = (reduced(balance.residual(q + dq)) - reduced(balance.residual(q - dq))) /
                 (2.0 * step[free_index[j]]);
    }
    const Eigen::VectorXd delta = J.colPivHouseholderQr().solve(-r);
    // backtracking on 0.5 |r|^2 with the Armijo condition
    const double merit = r.squaredNorm();
    double alpha = 1.0;
    bool accepted = false;
    for (int k = 0; k < 40; ++k, alpha *= 0.5) {
      Vector3 trial = q;
      for (int i = 0; i < n; ++i) trial[free_index[i]] += alpha * delta[i];
      const Eigen::VectorXd r_trial = reduced(balance.residual(trial));
      if (r_trial.squaredNorm() <= (1.0 - 1e-4 * alpha) * merit) {
        q = trial;
        r = r_trial;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
  }
  // the brief's bar: 1e-9 in volume and levers; a stalled line search below it is round-off
  if (!(r.lpNorm<Eigen::Infinity>() <= std::max(options.tolerance, 1e-9))) {
    std::ostringstream out;
    out << "equilibrium of '" << mesh.source << "' for mass " << mass
        << " kg did not converge: residual " << r.lpNorm<Eigen::Infinity>() << " after "
        << iteration << " iterations (heave " << q[0] << " m, roll " << q[1] << " rad, pitch "
        << q[2] << " rad)";
    throw std::runtime_error(out.str());
  }

  FloatingEquilibrium eq;
  eq.heave = q[0];
  eq.roll = q[1];
  eq.pitch = q[2];
  eq.pose = balance.pose(q);
  const Vector3 r_full = balance.residual(q, &eq.submerged);
  eq.p_WG = eq.pose.R_WB * p_BG + eq.pose.p_WBo;
  eq.volume_residual = r_full[0];
  eq.lever_residual = Vector3(r_full[2], r_full[1], 0.0);
  eq.iterations = iteration;
  return eq;
}

FloatingEquilibrium findEquilibrium(const HullMesh& mesh, const MassProperties& loading, double rho,
                                    double g, const EquilibriumOptions& options) {
  return findEquilibrium(mesh, loading.mass, loading.p_BG, rho, g, options);
}

}  // namespace shipmotion
