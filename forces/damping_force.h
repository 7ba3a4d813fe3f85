// Linear and quadratic hydrodynamic damping per degree of freedom, in B.
//
// With the velocity of the reference point R, nu_R = [v_Bo + w x r; w] (r = p_BoR),
//   tau_R,i = -b1_i nu_R,i - b2_i nu_R,i |nu_R,i|   (i = surge .. yaw)
// is applied at R and moved to Bo. Its power is -sum b1 nu^2 - b2 |nu|^3 <= 0.
#pragma once

#include <memory>

#include <Simbody.h>

#include "forces/hull_load.h"

namespace shipmotion {

struct DampingCoefficients {
  Vector6 linear = Vector6::Zero();     // N s/m (surge, sway, heave), N m s/rad (roll..yaw)
  Vector6 quadratic = Vector6::Zero();  // N s^2/m^2, N m s^2/rad^2
  Vector3 p_BR = Vector3::Zero();       // reference point in B (m), e.g. G
};

class DampingLoad : public HullLoad {
 public:
  // throws std::invalid_argument for a negative or non-finite coefficient.
  explicit DampingLoad(const DampingCoefficients& coefficients);
  Vector6 calcLoad(const HullMotion& motion) const override;
  bool variesWithTime(double /*t0*/, double /*t1*/) const override { return false; }
  std::string name() const override { return "damping"; }
  const DampingCoefficients& getCoefficients() const { return coefficients_; }

 private:
  DampingCoefficients coefficients_;
};

SimTK::Force::Custom addDampingForce(SimTK::GeneralForceSubsystem& forces,
                                     const SimTK::MobilizedBody& hull,
                                     const DampingCoefficients& coefficients);

}  // namespace shipmotion
