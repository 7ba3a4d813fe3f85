#include "src/simulation/crane_body.h"

#include <cmath>
#include <utility>

namespace shipmotion {

namespace {

// right-hand rate and acceleration of a time function built by the factories, exactly from
// its terms (piecewise linear plus harmonics; time_function.h)
struct Rates {
  double rate = 0.0, acceleration = 0.0;
};
Rates calcRates(const TimeFunctionTerms& terms, double t) {
  Rates r;
  r.rate = evaluateLinearPart(terms, t).second;
  for (const auto& h : terms.harmonics) {
    const double c = std::cos(h.omega * t), s = std::sin(h.omega * t);
    r.rate += h.omega * (h.sin_coefficient * c - h.cos_coefficient * s);
    r.acceleration -= h.omega * h.omega * (h.sin_coefficient * s + h.cos_coefficient * c);
  }
  return r;
}

// q = p_B_G(t) - pedestal = f L d(slew, luff), d = (cos l cos s, cos l sin s, sin l), the
// Translation mobilizer's coordinates in the hull's frame; q' and q'' by the chain rule with
// the exact right-hand rates of slew and luff
class CraneMotion : public SimTK::Motion::Custom::Implementation {
 public:
  explicit CraneMotion(ShipCrane crane)
      : crane_(std::move(crane)),
        slew_(decompose(*crane_.slew).value()),
        luff_(decompose(*crane_.luff).value()) {}
  Implementation* clone() const override { return new CraneMotion(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override {
    return SimTK::Motion::Position;
  }
  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    copy(crane_.calcCentreOfGravity(s.getTime()) - crane_.p_B_pedestal, nq, q);
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qdot) const override {
    Vector3 rate, acceleration;
    calc(s.getTime(), &rate, &acceleration);
    copy(rate, nq, qdot);
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int nq,
                                    SimTK::Real* qdotdot) const override {
    Vector3 rate, acceleration;
    calc(s.getTime(), &rate, &acceleration);
    copy(acceleration, nq, qdotdot);
  }

 private:
  ShipCrane crane_;
  TimeFunctionTerms slew_, luff_;
  void calc(double t, Vector3* rate, Vector3* acceleration) const {
    const double sl = crane_.slew->value(t), lu = crane_.luff->value(t);
    const Rates a = calcRates(slew_, t), b = calcRates(luff_, t);
    const double cs = std::cos(sl), ss = std::sin(sl), cl = std::cos(lu), sn = std::sin(lu);
    const Vector3 d_s(-cl * ss, cl * cs, 0.0), d_l(-sn * cs, -sn * ss, cl);
    const Vector3 d_ss(-cl * cs, -cl * ss, 0.0), d_ll(-cl * cs, -cl * ss, -sn);
    const Vector3 d_sl(sn * ss, -sn * cs, 0.0);
    const double r = crane_.cog_fraction * crane_.boom_length;
    *rate = r * (d_s * a.rate + d_l * b.rate);
    *acceleration = r * (d_s * a.acceleration + d_l * b.acceleration + d_ss * a.rate * a.rate +
                         2.0 * d_sl * a.rate * b.rate + d_ll * b.rate * b.rate);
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
