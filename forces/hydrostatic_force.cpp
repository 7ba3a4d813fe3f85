#include "forces/hydrostatic_force.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "forces/hull_load_force.h"

namespace shipmotion {

HydrostaticLoad::HydrostaticLoad(std::shared_ptr<const HullMesh> mesh, double water_density,
                                 double gravity)
    : mesh_(std::move(mesh)), rho_g_(water_density * gravity) {
  if (!mesh_) throw std::invalid_argument("hydrostatics: no hull mesh given");
  if (!(water_density > 0.0) || !std::isfinite(water_density) || !(gravity > 0.0) ||
      !std::isfinite(gravity)) {
    std::ostringstream out;
    out << "hydrostatics: water density " << water_density << " kg/m^3 and gravity " << gravity
        << " m/s^2 must both be finite and > 0";
    throw std::invalid_argument(out.str());
  }
}

SubmergedProperties HydrostaticLoad::calcSubmerged(const HullMotion& motion) const {
  HullPose pose;
  pose.R_WB = motion.R_WB;
  pose.p_WBo = motion.p_WBo;
  return computeSubmerged(*mesh_, pose);
}

Vector6 HydrostaticLoad::calcLoad(const HullMotion& motion) const {
  const SubmergedVolume& submerged = motion.getSubmerged(*mesh_);
  // buoyancy is vertical in W, through the centre of buoyancy
  const Vector3 F_W(0.0, 0.0, rho_g_ * submerged.volume);
  const Vector3 M_Bo_W = (submerged.p_WC - motion.p_WBo).cross(F_W);
  Vector6 tau;
  tau << motion.R_WB.transpose() * F_W, motion.R_WB.transpose() * M_Bo_W;
  return tau;
}

double HydrostaticLoad::calcPotentialEnergy(const HullMotion& motion) const {
  const SubmergedVolume& submerged = motion.getSubmerged(*mesh_);
  return -rho_g_ * submerged.volume * submerged.p_WC.z();
}

SimTK::Force::Custom addHydrostaticForce(SimTK::GeneralForceSubsystem& forces,
                                         const SimTK::MobilizedBody& hull,
                                         std::shared_ptr<const HullMesh> mesh, double water_density,
                                         double gravity) {
  return addHullLoadForce(
      forces, hull, std::make_shared<HydrostaticLoad>(std::move(mesh), water_density, gravity));
}

}  // namespace shipmotion
