// The lifts of a vessel model in Simbody (issue 12): each suspended load is a body of its
// own on a Translation mobilizer from Ground (3 DOF: the position of its centre of mass in
// W), hung on its wire (forces/wire_force.h).
//
// Why a translating body and not a spherical pendulum: the wire is elastic and may go
// slack, and its length changes in time (hoisting); a pendulum joint would make the wire
// rigid and always taut. The load's rotation (about the wire and its tilt) is ignored: the
// wire acts at the load's centre of mass, so it does not turn the load, and its inertia
// about its own G does not enter the swing (a point mass on an elastic wire).
//
// Phases (src/loading/lift_plan.h): held at the pick-up point until the hand-over ends (the
// mobilizer locked, the quay or deck carries what the wire does not), free until release,
// then landed: the body is locked where it is (its weight goes to the ground through the
// lock, never to the hull), its wire goes slack, and the cargo plan puts the item on board
// in its weld slot. As with every cargo event the item arrives moving with the hull: the
// load's own momentum relative to the hull is dropped (m dv/dt = F, PHYSICS.md section 2).
// A load drop (lift.load_drop: the wire breaks) locks the body likewise: the load has left
// the system (it falls away into the water; its weight is no longer on the hull or the
// wire), and it never lands.
#pragma once

#include <memory>
#include <vector>

#include <Simbody.h>
#include <Eigen/Core>

#include "forces/vessel_force.h"
#include "forces/wire_force.h"
#include "src/loading/lift_plan.h"

namespace shipmotion {

class LiftSystem {
 public:
  LiftSystem(const LiftPlan& plan, double gravity, SimTK::SimbodyMatterSubsystem& matter,
             SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& hull,
             VesselForce& vessel_force);

  // puts every load at its pick-up point under its hook for the hull pose in `state`
  // (Position stage); done once, at the start of a run.
  void placeLoads(const SimTK::MultibodySystem& system, SimTK::State& state) const;
  // locks the held and landed loads, frees the hanging ones, for state's time. Changes the
  // Instance stage: realize again afterwards.
  void applyPhase(SimTK::State& state);

  // the wires at an exact state, or at interpolated coordinates q, u (the whole system's,
  // as State::getQ() and getU()) with the hull at `hull`.
  std::vector<WireReading> calcReadings(const SimTK::State& state) const;
  std::vector<WireReading> calcReadings(const HullMotion& hull, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& u) const;

  const std::vector<std::shared_ptr<const WireLink>>& getLinks() const { return links_; }
  // total mass of the loads hanging at t (kg): lifted off (hand-over begun), not yet landed
  // or dropped
  double calcHangingMass(double t) const;

 private:
  std::vector<SimTK::MobilizedBody::Translation> bodies_;
  std::vector<std::shared_ptr<const WireLink>> links_;
  std::vector<SimTK::Force::Custom> wire_forces_;
  std::vector<int> first_q_, first_u_;  // of each body in the system's q and u
};

}  // namespace shipmotion
