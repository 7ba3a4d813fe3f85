#include "src/simulation/crane_body.h"

#include <utility>

namespace shipmotion {

namespace {

// q = p_B_G(t) - pedestal = f L d(slew, luff), the Translation mobilizer's coordinates in
// the hull's frame, with q' and q'' exact (ShipCrane::calcBoomPoint): the blended angles are
// C2 (src/loading/lift_plan_blend.h), so q'' is continuous
class CraneMotion : public SimTK::Motion::Custom::Implementation {
 public:
  explicit CraneMotion(ShipCrane crane) : crane_(std::move(crane)) {}
  Implementation* clone() const override { return new CraneMotion(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override {
    return SimTK::Motion::Position;
  }
  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    copy(point(s).p, nq, q);
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qdot) const override {
    copy(point(s).v, nq, qdot);
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int nq,
                                    SimTK::Real* qdotdot) const override {
    copy(point(s).a, nq, qdotdot);
  }

 private:
  ShipCrane crane_;
  ShipCrane::BoomPoint point(const SimTK::State& s) const {
    return crane_.calcBoomPoint(crane_.cog_fraction, s.getTime());
  }
  static void copy(const Vector3& v, int nq, SimTK::Real* out) {
    for (int i = 0; i < nq && i < 3; ++i) out[i] = v[i];
  }
};

}  // namespace

void addCraneBodies(const LiftPlan& plan, SimTK::SimbodyMatterSubsystem& /*matter*/,
                    const SimTK::MobilizedBody& hull) {
  for (const ShipCrane& crane : plan.cranes) {
    if (!(crane.mass > 0.0)) continue;
    const SimTK::Body::Rigid body(
        SimTK::MassProperties(crane.mass, SimTK::Vec3(0), SimTK::Inertia(0)));
    SimTK::MobilizedBody parent = hull;
    SimTK::MobilizedBody::Translation crane_body(
        parent, SimTK::Transform(toSimTK(crane.p_B_pedestal)), body, SimTK::Transform());
    const SimTK::Motion::Custom crane_motion(crane_body, new CraneMotion(crane));
  }
}

MassProperties addCraneMasses(const LiftPlan& plan, const MassProperties& loading, double t) {
  MassProperties total = loading;
  for (const ShipCrane& crane : plan.cranes) {
    if (!(crane.mass > 0.0)) continue;
    MassProperties point;  // no inertia of its own, as its Simbody body
    point.mass = crane.mass;
    point.p_BG = crane.calcCentreOfGravity(t);
    total = combine(total, point);
  }
  return total;
}

}  // namespace shipmotion
