// A mooring line (issue 12): an elastic, tension-only line from a fairlead on the hull
// (p_B_fairlead, m in B) to a bollard ashore or an anchor (p_W_anchor, m in W), the straight
// line between them (no catenary: a taut synthetic or wire line; PHYSICS.md section 5).
//
//   d = |p_W_anchor - p_W_fairlead|, e_W = (p_W_anchor - p_W_fairlead) / d, x = d - L0
//   T = F(x) + c x'   while x > 0 and that sum is > 0, else T = 0 (slack)
//   force on the hull +T e_W at the fairlead (towards the anchor)
//
// F is the line's elastic law (forces/elastic_curve.h): linear k x or a load-extension
// table. L0 is the unstretched length; a pretension P gives L0 = d_0 - F^-1(P) at the
// start pose (calcUnstretchedLength). The damping c acts on the extension rate
// x' = -e_W . v_W_fairlead and never pushes. Potential energy U = integral_0^x F (the
// damping is not conservative), zero while slack.
#pragma once

#include <memory>
#include <string>

#include <Simbody.h>

#include "forces/elastic_curve.h"
#include "forces/hull_load.h"

namespace shipmotion {

struct MooringLineParameters {
  std::string name;                                // for output columns (<name>_tension_N)
  Vector3 p_B_fairlead = Vector3::Zero();          // m in B
  Vector3 p_W_anchor = Vector3::Zero();            // m in W, a bollard or an anchor
  double length = 0.0;                             // m, unstretched L0, > 0
  ElasticCurve curve = ElasticCurve::linear(1.0);  // F(x), N at x m of extension
  double damping = 0.0;                            // c, N s/m on the extension rate, >= 0
};

struct MooringReading {
  double tension = 0.0;                    // N, >= 0
  double extension = 0.0;                  // m, d - L0 (<= 0: slack)
  double extension_rate = 0.0;             // m/s
  bool slack = true;                       // the line carries nothing
  Vector3 p_W_fairlead = Vector3::Zero();  // m
  Vector3 e_W = Vector3::UnitX();          // unit vector from the fairlead to the anchor
};

// L0 such that a line from p_W_fairlead to p_W_anchor carries `pretension` (N, > 0) at rest:
// d - F^-1(pretension). May be <= 0 when the pretension asks for more stretch than d.
double calcUnstretchedLength(const Vector3& p_W_fairlead, const Vector3& p_W_anchor,
                             const ElasticCurve& curve, double pretension);

class MooringLine : public HullLoad {
 public:
  // throws std::invalid_argument naming the line for a length <= 0 or non-finite, a
  // negative damping or non-finite points.
  explicit MooringLine(MooringLineParameters parameters);

  // the line with the hull moving as `motion`
  MooringReading calcReading(const HullMotion& motion) const;
  Vector6 calcLoad(const HullMotion& motion) const override;
  double calcPotentialEnergy(const HullMotion& motion) const override;
  bool dependsOnlyOnPose() const override { return parameters_.damping == 0.0; }
  bool variesWithTime(double /*t0*/, double /*t1*/) const override { return false; }
  std::string name() const override { return parameters_.name; }
  const MooringLineParameters& getParameters() const { return parameters_; }

 private:
  MooringLineParameters parameters_;
};

// the line as a stand-alone Simbody force element on the hull (hull_load_force.h); in a
// ShipSystem lines are loads of the VesselForce, so that the added-mass correction sees them.
SimTK::Force::Custom addMooringLineForce(SimTK::GeneralForceSubsystem& forces,
                                         const SimTK::MobilizedBody& hull,
                                         MooringLineParameters parameters);

}  // namespace shipmotion
