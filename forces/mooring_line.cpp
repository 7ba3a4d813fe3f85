#include "forces/mooring_line.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "forces/hull_load_force.h"

namespace shipmotion {

namespace {

// the velocity in W of the hull point p_B: R_WB (v_B + w_B x p_B), nu = [v_B; w_B]
Vector3 pointVelocity(const HullMotion& motion, const Vector3& p_B) {
  return motion.R_WB * (motion.nu.head<3>() + motion.nu.tail<3>().cross(p_B));
}

}  // namespace

double calcUnstretchedLength(const Vector3& p_W_fairlead, const Vector3& p_W_anchor,
                             const ElasticCurve& curve, double pretension) {
  return (p_W_anchor - p_W_fairlead).norm() - curve.calcExtension(pretension);
}

MooringLine::MooringLine(MooringLineParameters parameters) : parameters_(std::move(parameters)) {
  const MooringLineParameters& p = parameters_;
  std::ostringstream out;
  out << "mooring line '" << p.name << "': ";
  if (!(p.length > 0.0 && std::isfinite(p.length))) {
    out << "unstretched length = " << p.length << " m: must be > 0 and finite";
  } else if (!(p.damping >= 0.0 && std::isfinite(p.damping))) {
    out << "damping = " << p.damping << " N s/m: must be >= 0 and finite";
  } else if (!p.p_B_fairlead.allFinite() || !p.p_W_anchor.allFinite()) {
    out << "fairlead and anchor must be finite points";
  } else {
    return;
  }
  throw std::invalid_argument(out.str());
}

MooringReading MooringLine::calcReading(const HullMotion& motion) const {
  const MooringLineParameters& p = parameters_;
  MooringReading reading;
  reading.p_W_fairlead = motion.p_WBo + motion.R_WB * p.p_B_fairlead;
  const Vector3 r = p.p_W_anchor - reading.p_W_fairlead;
  const double d = r.norm();
  if (d > 0.0) reading.e_W = r / d;
  reading.extension = d - p.length;
  // the line lengthens as the fairlead moves away from the anchor
  reading.extension_rate = -reading.e_W.dot(pointVelocity(motion, p.p_B_fairlead));
  if (!(reading.extension > 0.0)) return reading;
  const double tension = p.curve.calcForce(reading.extension) + p.damping * reading.extension_rate;
  if (tension > 0.0) {
    reading.tension = tension;
    reading.slack = false;
  }
  return reading;
}

Vector6 MooringLine::calcLoad(const HullMotion& motion) const {
  Vector6 tau = Vector6::Zero();
  const MooringReading line = calcReading(motion);
  if (line.slack) return tau;
  const Vector3 F_B = motion.R_WB.transpose() * (line.tension * line.e_W);
  tau << F_B, parameters_.p_B_fairlead.cross(F_B);
  return tau;
}

double MooringLine::calcPotentialEnergy(const HullMotion& motion) const {
  const Vector3 p_W_fairlead = motion.p_WBo + motion.R_WB * parameters_.p_B_fairlead;
  const double d = (parameters_.p_W_anchor - p_W_fairlead).norm();
  return parameters_.curve.calcEnergy(d - parameters_.length);
}

SimTK::Force::Custom addMooringLineForce(SimTK::GeneralForceSubsystem& forces,
                                         const SimTK::MobilizedBody& hull,
                                         MooringLineParameters parameters) {
  return addHullLoadForce(forces, hull, std::make_shared<MooringLine>(std::move(parameters)));
}

}  // namespace shipmotion
