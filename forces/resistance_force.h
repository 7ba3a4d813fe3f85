// Calm-water surge resistance and a thrust (or towing) force.
//
// Resistance along x_B, opposing the surge speed u (ITTC 1957 friction line with a form
// factor; ITTC Recommended Procedure 7.5-02-02-01):
//   R(u) = 1/2 rho S C_T u |u|,  C_T = (1 + k) C_F(Re) + C_A,
//   C_F  = 0.075 / (log10 Re - 2)^2,  Re = |u| L / nu_water,
// with S the wetted surface of the current pose (computeSubmerged's wetted_area) and L the
// given length or, when none is given, the waterline length of the current pose
// (calcWaterlineLength: the hull's extent along x_B where it cuts z_W = 0). The line
// is used down to Re = 1e5; below it C_F is held at C_F(1e5) (R is then tiny anyway and
// the line's singularity at Re = 100 is avoided). R acts at the point p_BoR in B.
//
// Thrust T(t) along +x_B at the point p_BoT in B (a towing force is the same with its own
// point). Resistance depends on pose and velocity; thrust on time only.
#pragma once

#include <memory>
#include <string>

#include <Simbody.h>

#include "forces/hull_load.h"
#include "src/core/time_function.h"
#include "src/geometry/hull_mesh.h"
#include "src/hydrostatics/hydrostatics.h"

namespace shipmotion {

// C_F = 0.075 / (log10 Re - 2)^2 for Re >= 1e5 (held at 1e5 below).
double ittc1957FrictionCoefficient(double reynolds_number);

// the hull's extent along x_B (m) where its surface cuts the calm water plane z_W = 0: the
// waterline length in the hull's own axes; 0 when the hull does not cut the plane.
double calcWaterlineLength(const HullMesh& mesh, const HullPose& pose);

struct ResistanceParameters {
  double length = 0.0;                          // L for Re (m), >= 0; 0: the waterline length
                                                // of the current pose, from the mesh
  double form_factor = 0.0;                     // k in (1 + k), >= 0
  double correlation_allowance = 0.0;           // C_A, >= 0
  double kinematic_viscosity = 1.188e-6;        // nu (m^2/s), > 0 (sea water, 15 deg C)
  double water_density = kDefaultWaterDensity;  // kg/m^3, > 0
  Vector3 p_BoR = Vector3::Zero();              // point of action in B (m)
};

class ResistanceLoad : public HullLoad {
 public:
  // throws std::invalid_argument naming "resistance", the bad parameter and its range.
  ResistanceLoad(std::shared_ptr<const HullMesh> mesh, const ResistanceParameters& parameters);

  Vector6 calcLoad(const HullMotion& motion) const override;
  bool variesWithTime(double /*t0*/, double /*t1*/) const override { return false; }
  std::string name() const override { return "resistance"; }
  // R (N, >= 0 for u >= 0) at surge speed u (m/s) with wetted surface S (m^2) and the
  // length L (m) of the Reynolds number (default: parameters' length).
  double calcResistance(double u, double wetted_area) const;
  double calcResistance(double u, double wetted_area, double length) const;
  const ResistanceParameters& getParameters() const { return parameters_; }

 private:
  std::shared_ptr<const HullMesh> mesh_;
  ResistanceParameters parameters_;
};

// thrust T(t) (N) along +x_B at p_BoT (B, m); name "thrust" unless given.
class ThrustLoad : public HullLoad {
 public:
  // throws std::invalid_argument for a null thrust or a non-finite point.
  ThrustLoad(TimeFunctionPtr thrust, const Vector3& p_BoT, std::string name = "thrust");
  Vector6 calcLoad(const HullMotion& motion) const override;
  std::string name() const override { return name_; }

 private:
  TimeFunctionPtr thrust_;
  Vector3 p_BoT_;
  std::string name_;
};

SimTK::Force::Custom addResistanceForce(SimTK::GeneralForceSubsystem& forces,
                                        const SimTK::MobilizedBody& hull,
                                        std::shared_ptr<const HullMesh> mesh,
                                        const ResistanceParameters& parameters);
SimTK::Force::Custom addThrustForce(SimTK::GeneralForceSubsystem& forces,
                                    const SimTK::MobilizedBody& hull, TimeFunctionPtr thrust,
                                    const Vector3& p_BoT);

}  // namespace shipmotion
