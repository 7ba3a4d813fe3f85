// A load on the hull: one physical effect (hydrostatics, damping, waves, an external
// moment) computed from the hull's motion as a ship 6-vector [force; moment about Bo] in B.
// The vessel force element (vessel_force.h) sums every HullLoad acting on the vessel, as
// the added-mass treatment needs the total; hull_load_force.h wraps a single one as a
// stand-alone Simbody force element.
#pragma once

#include <string>

#include "src/core/conventions.h"
#include "src/hydrostatics/hydrostatics.h"

namespace SimTK {
class State;
}

namespace shipmotion {

// the hull's motion at one evaluation: time, pose and velocity of B.
struct HullMotion {
  double time = 0.0;                    // s
  Matrix3 R_WB = Matrix3::Identity();   // attitude
  Vector3 p_WBo = Vector3::Zero();      // position of Bo in W (m)
  Vector6 nu = Vector6::Zero();         // [u v w p q r] in B (m/s, rad/s)
  const SimTK::State* state = nullptr;  // for loads that own state variables

  // the part of `mesh` below z_W = 0 at this pose (computeSubmergedVolume), computed on the
  // first call and kept while the pose and the mesh stay the same: the loads of one
  // evaluation (hydrostatics, resistance) share one clipping of the mesh. One thread at a time.
  const SubmergedVolume& getSubmerged(const HullMesh& mesh) const;

 private:
  mutable const HullMesh* submerged_mesh_ = nullptr;  // the cache of getSubmerged
  mutable HullPose submerged_pose_;
  mutable SubmergedVolume submerged_;
};

class HullLoad {
 public:
  virtual ~HullLoad() = default;
  // [Fx Fy Fz Mx My Mz] in B, moment about Bo (N, N m).
  virtual Vector6 calcLoad(const HullMotion& motion) const = 0;
  // starts what of calcLoad(motion) can run beside the caller (a helper thread's share),
  // so that the loads evaluated after this call and before calcLoad(motion) overlap it;
  // calcLoad alone is always right. One thread calls both; default: nothing to start.
  virtual void prepareLoad(const HullMotion& /*motion*/) const {}
  // potential energy of a conservative load (J); 0 for the others.
  virtual double calcPotentialEnergy(const HullMotion& /*motion*/) const { return 0.0; }
  // true for loads that read only the pose (no velocity, time or state variables).
  virtual bool dependsOnlyOnPose() const { return false; }
  // false when the load is the same function of the hull's motion and state variables at
  // every time in [t0, t1] (it reads no clock: no waves, schedule or time series there);
  // the integrator "auto" tries its implicit method only where no load varies
  // (src/simulation/integrator_switch.h). The safe default: true.
  virtual bool variesWithTime(double /*t0*/, double /*t1*/) const { return true; }
  // short name for output columns and messages.
  virtual std::string name() const = 0;
};

}  // namespace shipmotion
