#include "src/simulation/lift_system.h"

#include "forces/hull_load_force.h"

namespace shipmotion {

LiftSystem::LiftSystem(const LiftPlan& plan, double gravity, SimTK::SimbodyMatterSubsystem& matter,
                       SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& hull,
                       VesselForce& vessel_force) {
  for (const SuspendedLoad& lift : plan.lifts) {
    // a point mass: the inertia about its G does not enter (see the header)
    const SimTK::Body::Rigid body(
        SimTK::MassProperties(lift.mass, SimTK::Vec3(0), SimTK::Inertia(0)));
    bodies_.emplace_back(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
    std::optional<ShipCrane> crane;
    if (lift.crane >= 0) crane = plan.cranes.at(static_cast<size_t>(lift.crane));
    auto link = std::make_shared<WireLink>(lift, crane, gravity, hull, bodies_.back());
    links_.push_back(link);
    wire_forces_.emplace_back(forces, new WireLoadForce(link));
    vessel_force.addLoad(std::make_shared<WireHullLoad>(link));
  }
}

void LiftSystem::placeLoads(const SimTK::MultibodySystem& system, SimTK::State& state) const {
  system.realize(state, SimTK::Stage::Position);
  // every pick-up point first: setting a load's q invalidates the hull's pose in the cache
  std::vector<Vector3> pick_up;
  for (const auto& link : links_)
    pick_up.push_back(link->calcPickUpPoint(calcHullMotion(state, link->getHull())));
  for (size_t i = 0; i < bodies_.size(); ++i) {
    bodies_[i].setQToFitTranslation(state, toSimTK(pick_up[i]));
    bodies_[i].setUToFitLinearVelocity(state, SimTK::Vec3(0));
  }
}

void LiftSystem::applyPhase(SimTK::State& state) {
  first_q_.clear();
  first_u_.clear();
  const double t = state.getTime();
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const SuspendedLoad& lift = links_[i]->getLift();
    const SimTK::SimbodyMatterSubsystem& matter = bodies_[i].getMatterSubsystem();
    first_q_.push_back(state.getQStart(matter.getMySubsystemIndex()) +
                       bodies_[i].getFirstQIndex(state));
    first_u_.push_back(state.getUStart(matter.getMySubsystemIndex()) +
                       bodies_[i].getFirstUIndex(state));
    const bool lock = lift.isHeld(t) || lift.isDone(t);
    if (lock == bodies_[i].isLocked(state)) continue;
    if (lock) {
      bodies_[i].lock(state, SimTK::Motion::Position);
    } else {
      bodies_[i].unlock(state);
    }
    // a lock changes the Instance stage: realize again so that the next body's lock sees a
    // current state (two loads may change phase at one event: a drop and a landing at once)
    matter.getSystem().realize(state, SimTK::Stage::Time);
  }
}

std::vector<WireReading> LiftSystem::calcReadings(const SimTK::State& state) const {
  std::vector<WireReading> readings;
  for (const auto& link : links_) readings.push_back(link->calcReading(state));
  return readings;
}

std::vector<WireReading> LiftSystem::calcReadings(const HullMotion& hull, const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& u) const {
  std::vector<WireReading> readings;
  for (size_t i = 0; i < links_.size(); ++i) {
    // a Translation mobilizer from Ground: q = p_W of the body origin, u = its velocity in W
    const Vector3 p_W = q.segment<3>(first_q_.at(i));
    const Vector3 v_W = u.segment<3>(first_u_.at(i));
    readings.push_back(links_[i]->calcReading(hull, p_W, v_W));
  }
  return readings;
}

double LiftSystem::calcHangingMass(double t) const {
  double mass = 0.0;
  for (const auto& link : links_) {
    const SuspendedLoad& lift = link->getLift();
    if (t >= lift.start && !lift.isDone(t)) mass += lift.mass;
  }
  return mass;
}

}  // namespace shipmotion
