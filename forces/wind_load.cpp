#include "forces/wind_load.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "forces/hull_load_force.h"

namespace shipmotion {
namespace {

void check(bool ok, const std::string& name, double value, const std::string& range) {
  if (ok) return;
  std::ostringstream out;
  out << "wind heeling: " << name << " = " << value << " is invalid; valid range: " << range;
  throw std::invalid_argument(out.str());
}

}  // namespace

WindHeelingLoad::WindHeelingLoad(const WindHeelingParameters& parameters)
    : parameters_(parameters) {
  const WindHeelingParameters& p = parameters_;
  check(p.lateral_area > 0.0 && std::isfinite(p.lateral_area), "lateral area (m^2)", p.lateral_area,
        "> 0, finite");
  check(p.lever > 0.0 && std::isfinite(p.lever), "lever Z (m)", p.lever, "> 0, finite");
  check(p.reference_wind_speed > 0.0 && std::isfinite(p.reference_wind_speed),
        "reference wind speed (m/s)", p.reference_wind_speed, "> 0, finite");
  check(p.reference_pressure > 0.0 && std::isfinite(p.reference_pressure),
        "reference pressure (N/m^2)", p.reference_pressure, "> 0, finite");
}

double WindHeelingLoad::calcUprightMoment(double time) const {
  const WindHeelingParameters& p = parameters_;
  const double ratio = p.wind_speed ? p.wind_speed->value(time) / p.reference_wind_speed : 1.0;
  const double gust = p.gust_factor ? p.gust_factor->value(time) : 1.0;
  const double pressure = p.reference_pressure * ratio * ratio * gust;
  return (p.from_port ? 1.0 : -1.0) * pressure * p.lateral_area * p.lever;
}

double WindHeelingLoad::calcHeelingLever(double time, double displacement_mass,
                                         double gravity) const {
  return calcUprightMoment(time) / (gravity * displacement_mass);
}

Vector6 WindHeelingLoad::calcLoad(const HullMotion& motion) const {
  Vector6 tau = Vector6::Zero();
  double factor = 1.0;
  if (!parameters_.constant_with_heel) {
    // area and lever both projected: cos^2 of the heel
    const double heel = rollPitchYawFromRotation(motion.R_WB)[0];
    factor = std::cos(heel) * std::cos(heel);
  }
  tau[kRoll] = factor * calcUprightMoment(motion.time);
  return tau;
}

SimTK::Force::Custom addWindHeelingForce(SimTK::GeneralForceSubsystem& forces,
                                         const SimTK::MobilizedBody& hull,
                                         const WindHeelingParameters& parameters) {
  return addHullLoadForce(forces, hull, std::make_shared<WindHeelingLoad>(parameters));
}

}  // namespace shipmotion
