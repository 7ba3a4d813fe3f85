#include "forces/damping_force.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "forces/hull_load_force.h"

namespace shipmotion {

DampingLoad::DampingLoad(const DampingCoefficients& coefficients) : coefficients_(coefficients) {
  static const char* kDofNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i) {
    for (const auto& [kind, value] : {std::pair{"linear", coefficients.linear[i]},
                                      std::pair{"quadratic", coefficients.quadratic[i]}}) {
      if (!std::isfinite(value) || value < 0.0) {
        std::ostringstream out;
        out << "damping: " << kind << " " << kDofNames[i] << " coefficient " << value
            << " is invalid; it must be finite and >= 0";
        throw std::invalid_argument(out.str());
      }
    }
  }
  if (!coefficients.p_BR.allFinite()) {
    throw std::invalid_argument("damping: reference point has a non-finite coordinate");
  }
}

Vector6 DampingLoad::calcLoad(const HullMotion& motion) const {
  const Vector3& r = coefficients_.p_BR;
  const Vector3 w = motion.nu.tail<3>();
  Vector6 nu_R;
  nu_R << motion.nu.head<3>() + w.cross(r), w;
  const Vector6 tau_R = -(coefficients_.linear.cwiseProduct(nu_R) +
                          coefficients_.quadratic.cwiseProduct(nu_R.cwiseProduct(nu_R.cwiseAbs())));
  // move the moment from R to Bo
  Vector6 tau_Bo = tau_R;
  tau_Bo.tail<3>() += r.cross(Vector3(tau_R.head<3>()));
  return tau_Bo;
}

SimTK::Force::Custom addDampingForce(SimTK::GeneralForceSubsystem& forces,
                                     const SimTK::MobilizedBody& hull,
                                     const DampingCoefficients& coefficients) {
  return addHullLoadForce(forces, hull, std::make_shared<DampingLoad>(coefficients));
}

}  // namespace shipmotion
