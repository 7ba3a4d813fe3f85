// Steady wind heeling moment as in the IMO weather criterion (2008 IS Code, Part A 2.3):
//   M(t, phi) = P(t) A Z cos^2(phi),   P(t) = P_ref (U(t) / U_ref)^2 G(t),
// the heeling lever lw1 = P A Z / (g Delta) (m) at phi = 0. P_ref = 504 N/m^2 is the IS
// Code's wind pressure; U_ref the wind speed it stands for (default 26 m/s, about Beaufort
// 10, the value usually quoted with 504 Pa: 1/2 rho_air C U^2 with rho_air C ~ 1.5 kg/m^3);
// the pressure scales with the wind speed squared. G(t) is an optional gust factor on the
// pressure (the IS Code's gust lever lw2 = 1.5 lw1 is G = 1.5). The cos^2(phi) fall-off
// (the projected area times the projected lever) is the default; `constant_with_heel`
// keeps the IS Code's lever constant instead.
//
// The wind blows from port to starboard (heels starboard down: positive roll, +x_B moment)
// when from_port is true, the other way otherwise. Applied as a pure moment about x_B: the
// lateral wind force is taken as balanced by the water's lateral resistance at the lever
// Z below it (as the criterion does), so no drift force is applied.
// Depends on time and the heel (pose) only.
#pragma once

#include <memory>
#include <string>

#include <Simbody.h>

#include "forces/hull_load.h"
#include "src/core/time_function.h"

namespace shipmotion {

constexpr double kImoWindPressure = 504.0;  // N/m^2, IS Code 2008 Part A 2.3

struct WindHeelingParameters {
  double lateral_area = 0.0;           // A: projected lateral area above the waterline (m^2), > 0
  double lever = 0.0;                  // Z: from the centre of A to the centre of the
                                       // underwater lateral area (or T/2) (m), > 0
  TimeFunctionPtr wind_speed;          // U(t) (m/s); null: U_ref
  double reference_wind_speed = 26.0;  // U_ref (m/s), > 0, at which P = P_ref
  double reference_pressure = kImoWindPressure;  // P_ref (N/m^2), > 0
  TimeFunctionPtr gust_factor;                   // G(t) (-), null: 1
  bool from_port = true;                         // true: heels starboard down (positive roll)
  bool constant_with_heel = false;               // true: no cos^2(phi) fall-off
};

class WindHeelingLoad : public HullLoad {
 public:
  // throws std::invalid_argument naming "wind heeling", the bad parameter and its range.
  explicit WindHeelingLoad(const WindHeelingParameters& parameters);

  Vector6 calcLoad(const HullMotion& motion) const override;
  std::string name() const override { return "wind_heeling"; }
  // P(t) A Z (N m): the upright heeling moment, sign as applied.
  double calcUprightMoment(double time) const;
  // lw1 = P A Z / (g Delta) (m) for a displacement mass Delta (kg) and gravity g (m/s^2).
  double calcHeelingLever(double time, double displacement_mass, double gravity) const;

 private:
  WindHeelingParameters parameters_;
};

SimTK::Force::Custom addWindHeelingForce(SimTK::GeneralForceSubsystem& forces,
                                         const SimTK::MobilizedBody& hull,
                                         const WindHeelingParameters& parameters);

}  // namespace shipmotion
