#include "forces/fender.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "forces/hull_load_force.h"

namespace shipmotion {

Fender::Fender(FenderParameters parameters) : parameters_(std::move(parameters)) {
  FenderParameters& p = parameters_;
  std::ostringstream out;
  out << "fender '" << p.name << "': ";
  const double n = p.n_W.norm();
  if (!(n > 0.0 && std::isfinite(n))) {
    out << "normal = [" << p.n_W.transpose() << "]: must be a non-zero finite vector";
  } else if (!(p.friction >= 0.0 && std::isfinite(p.friction))) {
    out << "friction = " << p.friction << ": must be >= 0 and finite";
  } else if (!(p.friction_speed > 0.0 && std::isfinite(p.friction_speed))) {
    out << "friction speed = " << p.friction_speed << " m/s: must be > 0 and finite";
  } else if (!p.p_W_face.allFinite() || !p.p_B_contact.allFinite()) {
    out << "face and contact points must be finite";
  } else {
    p.n_W /= n;
    return;
  }
  throw std::invalid_argument(out.str());
}

FenderReading Fender::calcReading(const HullMotion& motion) const {
  const FenderParameters& p = parameters_;
  FenderReading reading;
  reading.p_W_contact = motion.p_WBo + motion.R_WB * p.p_B_contact;
  reading.deflection = (p.p_W_face - reading.p_W_contact).dot(p.n_W);
  reading.normal_force = p.curve.calcForce(reading.deflection);
  if (reading.normal_force > 0.0 && p.friction > 0.0) {
    const Vector3 v_W =
        motion.R_WB * (motion.nu.head<3>() + motion.nu.tail<3>().cross(p.p_B_contact));
    const Vector3 v_t = v_W - v_W.dot(p.n_W) * p.n_W;
    const double scale = std::sqrt(v_t.squaredNorm() + p.friction_speed * p.friction_speed);
    reading.friction_W = -p.friction * reading.normal_force * v_t / scale;
  }
  return reading;
}

Vector6 Fender::calcLoad(const HullMotion& motion) const {
  Vector6 tau = Vector6::Zero();
  const FenderReading fender = calcReading(motion);
  if (!fender.isInContact()) return tau;
  const Vector3 F_W = fender.normal_force * parameters_.n_W + fender.friction_W;
  const Vector3 F_B = motion.R_WB.transpose() * F_W;
  tau << F_B, parameters_.p_B_contact.cross(F_B);
  return tau;
}

double Fender::calcPotentialEnergy(const HullMotion& motion) const {
  const Vector3 p_W_contact = motion.p_WBo + motion.R_WB * parameters_.p_B_contact;
  return parameters_.curve.calcEnergy((parameters_.p_W_face - p_W_contact).dot(parameters_.n_W));
}

SimTK::Force::Custom addFenderForce(SimTK::GeneralForceSubsystem& forces,
                                    const SimTK::MobilizedBody& hull, FenderParameters parameters) {
  return addHullLoadForce(forces, hull, std::make_shared<Fender>(std::move(parameters)));
}

}  // namespace shipmotion
