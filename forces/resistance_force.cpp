#include "forces/resistance_force.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "forces/hull_load_force.h"

namespace shipmotion {
namespace {

constexpr double kMinReynolds = 1e5;  // lower end of the friction line's use here

void check(bool ok, const std::string& name, double value, const std::string& range) {
  if (ok) return;
  std::ostringstream out;
  out << "resistance: " << name << " = " << value << " is invalid; valid range: " << range;
  throw std::invalid_argument(out.str());
}

}  // namespace

double calcWaterlineLength(const HullMesh& mesh, const HullPose& pose) {
  const Vector3 r_z = pose.R_WB.row(2).transpose();  // z_W = r_z . p_BoV + z_WBo
  const double z0 = pose.p_WBo.z();
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  // every edge that reaches or crosses z_W = 0: the x_B of its crossing point
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Vector3& a = mesh.vertices[t[k]];
      const Vector3& b = mesh.vertices[t[(k + 1) % 3]];
      const double za = r_z.dot(a) + z0, zb = r_z.dot(b) + z0;
      if ((za > 0.0 && zb > 0.0) || (za < 0.0 && zb < 0.0)) continue;
      const double x = za == zb ? std::max(a.x(), b.x()) : a.x() + za / (za - zb) * (b.x() - a.x());
      const double x_other = za == zb ? std::min(a.x(), b.x()) : x;
      lo = std::min(lo, x_other);
      hi = std::max(hi, x);
    }
  }
  return hi >= lo ? hi - lo : 0.0;
}

double ittc1957FrictionCoefficient(double reynolds_number) {
  const double log_re = std::log10(std::max(reynolds_number, kMinReynolds));
  return 0.075 / ((log_re - 2.0) * (log_re - 2.0));
}

ResistanceLoad::ResistanceLoad(std::shared_ptr<const HullMesh> mesh,
                               const ResistanceParameters& parameters)
    : mesh_(std::move(mesh)), parameters_(parameters) {
  if (!mesh_) throw std::invalid_argument("resistance: no hull mesh given");
  const ResistanceParameters& p = parameters_;
  check(p.length >= 0.0 && std::isfinite(p.length), "length (m)", p.length,
        ">= 0, finite (0: the waterline length from the mesh)");
  check(p.form_factor >= 0.0 && std::isfinite(p.form_factor), "form factor k", p.form_factor,
        ">= 0, finite");
  check(p.correlation_allowance >= 0.0 && std::isfinite(p.correlation_allowance),
        "correlation allowance C_A", p.correlation_allowance, ">= 0, finite");
  check(p.kinematic_viscosity > 0.0 && std::isfinite(p.kinematic_viscosity),
        "kinematic viscosity (m^2/s)", p.kinematic_viscosity, "> 0, finite");
  check(p.water_density > 0.0 && std::isfinite(p.water_density), "water density (kg/m^3)",
        p.water_density, "> 0, finite");
  if (!p.p_BoR.allFinite()) throw std::invalid_argument("resistance: p_BoR must be finite");
}

double ResistanceLoad::calcResistance(double u, double wetted_area) const {
  return calcResistance(u, wetted_area, parameters_.length);
}

double ResistanceLoad::calcResistance(double u, double wetted_area, double length) const {
  const ResistanceParameters& p = parameters_;
  const double reynolds = std::abs(u) * length / p.kinematic_viscosity;
  const double C_T =
      (1.0 + p.form_factor) * ittc1957FrictionCoefficient(reynolds) + p.correlation_allowance;
  return 0.5 * p.water_density * wetted_area * C_T * u * std::abs(u);
}

Vector6 ResistanceLoad::calcLoad(const HullMotion& motion) const {
  Vector6 tau = Vector6::Zero();
  const double u = motion.nu[kSurge];
  if (u == 0.0) return tau;
  const double S = motion.getSubmerged(*mesh_).wetted_area;  // shared with the hydrostatics
  double L = parameters_.length;
  if (!(L > 0.0)) {
    HullPose pose;
    pose.R_WB = motion.R_WB;
    pose.p_WBo = motion.p_WBo;
    L = calcWaterlineLength(*mesh_, pose);
  }
  // against the surge speed, along x_B at R
  const Vector3 F_B(-calcResistance(u, S, L), 0.0, 0.0);
  tau << F_B, parameters_.p_BoR.cross(F_B);
  return tau;
}

ThrustLoad::ThrustLoad(TimeFunctionPtr thrust, const Vector3& p_BoT, std::string name)
    : thrust_(std::move(thrust)), p_BoT_(p_BoT), name_(std::move(name)) {
  if (!thrust_) throw std::invalid_argument(name_ + ": thrust is null; valid: a TimeFunctionPtr");
  if (!p_BoT_.allFinite()) throw std::invalid_argument(name_ + ": p_BoT must be finite");
}

Vector6 ThrustLoad::calcLoad(const HullMotion& motion) const {
  const Vector3 F_B(thrust_->value(motion.time), 0.0, 0.0);
  Vector6 tau;
  tau << F_B, p_BoT_.cross(F_B);
  return tau;
}

SimTK::Force::Custom addResistanceForce(SimTK::GeneralForceSubsystem& forces,
                                        const SimTK::MobilizedBody& hull,
                                        std::shared_ptr<const HullMesh> mesh,
                                        const ResistanceParameters& parameters) {
  return addHullLoadForce(forces, hull,
                          std::make_shared<ResistanceLoad>(std::move(mesh), parameters));
}

SimTK::Force::Custom addThrustForce(SimTK::GeneralForceSubsystem& forces,
                                    const SimTK::MobilizedBody& hull, TimeFunctionPtr thrust,
                                    const Vector3& p_BoT) {
  return addHullLoadForce(forces, hull, std::make_shared<ThrustLoad>(std::move(thrust), p_BoT));
}

}  // namespace shipmotion
