// A fender on the quay (issue 12): compression-only, between the quay's fender face (a plane
// through p_W_face with unit normal n_W pointing from the quay towards the ship) and one
// point of the hull's side that bears on it (p_B_contact, m in B).
//
//   delta = (p_W_face - p_W_contact) . n_W           deflection, > 0 when compressed
//   N = F(delta) for delta > 0, else 0                normal force, pushes the hull along +n_W
//   friction (optional, coefficient mu >= 0): -mu N v_t / sqrt(|v_t|^2 + v_s^2)
//
// F is the fender's load-deflection law (forces/elastic_curve.h): linear k delta or a table.
// v_t is the contact point's velocity along the face (in W, the normal part removed); the
// Coulomb law is regularised over the speed v_s (default 0.01 m/s) so that the force is
// smooth for the integrator: it opposes sliding and its size never exceeds mu N. The face is
// taken as unbounded (a fender panel wide against the hull's motions). Potential energy
// U = integral_0^delta F (friction is not conservative).
#pragma once

#include <memory>
#include <string>

#include <Simbody.h>

#include "forces/elastic_curve.h"
#include "forces/hull_load.h"

namespace shipmotion {

struct FenderParameters {
  std::string name;                                // for output columns (<name>_force_N)
  Vector3 p_W_face = Vector3::Zero();              // m in W, on the uncompressed face
  Vector3 n_W = Vector3::UnitY();                  // unit, from the quay towards the ship
  Vector3 p_B_contact = Vector3::Zero();           // m in B, the hull's bearing point
  ElasticCurve curve = ElasticCurve::linear(1.0);  // F(delta), N at delta m
  double friction = 0.0;                           // mu, >= 0
  double friction_speed = 0.01;                    // v_s, m/s, > 0
};

struct FenderReading {
  double deflection = 0.0;                // m, > 0 when compressed
  double normal_force = 0.0;              // N, >= 0
  Vector3 friction_W = Vector3::Zero();   // N, friction on the hull
  Vector3 p_W_contact = Vector3::Zero();  // m
  bool isInContact() const { return normal_force > 0.0; }
};

class Fender : public HullLoad {
 public:
  // n_W is normalised. Throws std::invalid_argument naming the fender for a zero or
  // non-finite normal, a negative friction, a non-positive friction speed or non-finite
  // points.
  explicit Fender(FenderParameters parameters);

  FenderReading calcReading(const HullMotion& motion) const;
  Vector6 calcLoad(const HullMotion& motion) const override;
  double calcPotentialEnergy(const HullMotion& motion) const override;
  bool dependsOnlyOnPose() const override { return parameters_.friction == 0.0; }
  bool variesWithTime(double /*t0*/, double /*t1*/) const override { return false; }
  std::string name() const override { return parameters_.name; }
  const FenderParameters& getParameters() const { return parameters_; }

 private:
  FenderParameters parameters_;
};

// the fender as a stand-alone Simbody force element on the hull (hull_load_force.h).
SimTK::Force::Custom addFenderForce(SimTK::GeneralForceSubsystem& forces,
                                    const SimTK::MobilizedBody& hull, FenderParameters parameters);

}  // namespace shipmotion
