// The crane wire of a lift (issue 12): a tension-only axial spring-damper between the hook
// and the load body's centre of mass.
//
//   d = |p_load - p_hook|, e = (p_load - p_hook) / d, L = unstretched length at t
//   T = k (d - L) + c (d' - L')  while d > L and that sum is > 0, else T = 0 (slack)
//   force on the load -T e (towards the hook), on the hook +T e
//
// L' (hoisting) enters the damping so that a wire hauled in at constant tension is not
// damped. The hook is a point fixed in W (a quay crane) or the boom tip of a ship's crane,
// a point of the hull moving in B with slew and luff (src/loading/lift_plan.h). The hull's
// side is a HullLoad, so that the added-mass correction sees it (forces/added_mass.h); the
// load's side is its own Simbody force element.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <Simbody.h>

#include "forces/hull_load.h"
#include "src/loading/lift_plan.h"

namespace shipmotion {

struct WireReading {
  double tension = 0.0;                // N, >= 0
  double stretch = 0.0;                // m, d - L; <= 0 when slack
  bool slack = true;                   // the wire carries nothing
  double swing = 0.0;                  // rad, angle of the wire from the downward vertical
  Vector3 p_W_hook = Vector3::Zero();  // m
  Vector3 p_W_load = Vector3::Zero();  // m
  Vector3 e_W = -Vector3::UnitZ();     // unit vector from the hook to the load
  Vector3 p_B_hook = Vector3::Zero();  // m in B (a ship's crane only)
  // horizontal offset of the load from the hook in W, m (x, y)
  double offsetX() const { return p_W_load.x() - p_W_hook.x(); }
  double offsetY() const { return p_W_load.y() - p_W_hook.y(); }
};

// the law above for given hook and load points (m, m/s in W), L (m), L' (m/s), k (N/m) and
// c (N s/m); tension only, so the damping never pushes.
WireReading calcWireReading(const Vector3& p_W_hook, const Vector3& v_W_hook,
                            const Vector3& p_W_load, const Vector3& v_W_load, double L,
                            double L_dot, double k, double c);

// one lift's wire between the hull (or the ground) and its load body
class WireLink {
 public:
  WireLink(SuspendedLoad lift, std::optional<ShipCrane> crane, double gravity,
           SimTK::MobilizedBody hull, SimTK::MobilizedBody load);

  // the wire at t with the hull moving as `hull` and the load at p, v (W); zero after landing
  // or a load drop
  WireReading calcReading(const HullMotion& hull, const Vector3& p_W_load,
                          const Vector3& v_W_load) const;
  // the same from a Simbody state (Velocity stage)
  WireReading calcReading(const SimTK::State& state) const;
  // where the load rests at pick-up with the wire just taut and unloaded: at the
  // unstretched length at t = 0 (wire_length + m g / k) from the hook, moved horizontally by
  // pick_offset
  Vector3 calcPickUpPoint(const HullMotion& hull) const;

  const SuspendedLoad& getLift() const { return lift_; }
  const SimTK::MobilizedBody& getLoadBody() const { return load_; }
  const SimTK::MobilizedBody& getHull() const { return hull_; }

 private:
  SuspendedLoad lift_;
  std::optional<ShipCrane> crane_;
  double gravity_;
  SimTK::MobilizedBody hull_;
  SimTK::MobilizedBody load_;
};

// the load's side: -T e on the load body; potential energy 1/2 k (d - L)^2 while taut
class WireLoadForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit WireLoadForce(std::shared_ptr<const WireLink> link) : link_(std::move(link)) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

 private:
  std::shared_ptr<const WireLink> link_;
};

// the hull's side: +T e at the boom tip, [F; M about Bo] in B. Needs the state (the load
// body's motion): zero in an evaluation without one. A quay hook puts nothing on the hull.
class WireHullLoad : public HullLoad {
 public:
  explicit WireHullLoad(std::shared_ptr<const WireLink> link) : link_(std::move(link)) {}
  Vector6 calcLoad(const HullMotion& motion) const override;
  std::string name() const override { return "wire_" + link_->getLift().name; }

 private:
  std::shared_ptr<const WireLink> link_;
};

}  // namespace shipmotion
