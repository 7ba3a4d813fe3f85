// Lifting operations as plain data (issue 12): ship's cranes whose boom slews and luffs in
// time, and cargo items lifted on an elastic wire from a hook (ashore or at a boom tip).
// No Simbody here; the ship system turns a lift into a load body and a wire force
// (src/simulation/lift_system.h, forces/wire_force.h).
//
// Crane geometry (PHYSICS.md section 5): slew 0 = boom along +x_B, 90 deg = along +y_B
// (port); luff = boom angle above the deck plane. Boom tip in B:
//   p_B_tip = pedestal + L_boom (cos luff cos slew, cos luff sin slew, sin luff).
// The crane's own mass sits on the boom at cog_fraction of its length from the heel (0 =
// on the slew axis at the pedestal, 0.5 = a uniform boom), so its G moves with slew and luff.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "src/core/conventions.h"
#include "src/core/time_function.h"
#include "src/loading/lift_plan_blend.h"

namespace shipmotion {

// s, the default blend time of a crane's angles and of a lift's wire length (README)
constexpr double kDefaultBlendTime = 5.0;

struct ShipCrane {
  std::string name;
  Vector3 p_B_pedestal = Vector3::Zero();  // m in B, the boom's heel on the slew axis
  double boom_length = 0.0;                // m, > 0
  TimeFunctionPtr slew;                    // rad, from +x_B towards +y_B, as given
  TimeFunctionPtr luff;                    // rad, above the deck plane, as given
  double blend_time = 0.0;                 // s, >= 0: kinks of slew and luff blended over it
  double mass = 0.0;                       // kg, the crane's own mass, >= 0
  double cog_fraction = 0.5;               // its G along the boom, 0 .. 1
  double capacity = 0.0;                   // kg safe working load; 0 = not stated
  BlendedAngle slew_motion, luff_motion;   // the angles the boom follows (lift_plan_blend.h)

  // builds slew_motion and luff_motion from slew, luff and blend_time; call once after
  // setting them (the calc methods abort before)
  void prepareMotion();
  // boom direction (unit vector in B) at t
  Vector3 calcBoomDirection(double t) const;
  // p_B_tip above, m in B
  Vector3 calcTip(double t) const;
  // d/dt p_B_tip (m/s in B), exact
  Vector3 calcTipVelocity(double t) const;
  // p_B_G(t) - pedestal of a point a fraction f along the boom, and its first and second
  // time derivatives (m, m/s, m/s^2 in B), exact by the chain rule
  struct BoomPoint {
    Vector3 p, v, a;
  };
  BoomPoint calcBoomPoint(double f, double t) const;
  // the crane's G in B at t
  Vector3 calcCentreOfGravity(double t) const;
};

// a cargo item lifted on a wire. Phases in time:
//   t < start + duration : the load rests on the quay (or deck) where it was picked up,
//                          held; over [start, start + duration] the hoist takes in the
//                          wire's static stretch m g / k, so the tension rises linearly to
//                          the load's weight (the hand-over)
//   start + duration <= t < release : the load hangs free on the wire and swings
//   t >= release : landed: the item is on board at its centre_of_gravity (the cargo plan
//                  attaches it; the ship system's weld slot of the item, frame at that
//                  point, carries its mass), the wire carries nothing
//   t >= load_drop (before release): the wire has broken; the load has left the system
//                  (it falls away: in no mass of the vessel, never landed), the wire
//                  carries nothing
struct SuspendedLoad {
  int item = -1;                          // index of the cargo item in the cargo plan
  std::string name;                       // the item's name
  double mass = 0.0;                      // kg
  int crane = -1;                         // index into LiftPlan::cranes; -1 = a fixed hook ashore
  Vector3 p_W_hook = Vector3::Zero();     // m in W, the hook ashore (crane == -1)
  TimeFunctionPtr wire_length;            // m, unstretched length over time (hoisting), > 0
  double blend_time = 0.0;                // s, >= 0: kinks of wire_length blended over it
  double wire_stiffness = 0.0;            // N/m, axial, > 0
  double wire_damping = 0.0;              // N s/m, axial, >= 0
  double start = 0.0;                     // s, the hand-over starts
  double duration = 0.0;                  // s, >= 0
  double release = 0.0;                   // s, > start + duration: landed on board
  double load_drop = HUGE_VAL;            // s, the wire breaks; HUGE_VAL = never
  Vector3 pick_offset = Vector3::Zero();  // m in W, horizontal offset of the load from below
                                          // the hook when picked up (side lead); z unused
  // the length the hoist follows (prepareMotion)
  std::optional<BlendedAngle> wire_motion;
  double end() const { return start + duration; }
  // builds wire_motion from wire_length and blend_time (lift_plan_blend.h: C2, with exact
  // rates); without it (blend_time 0, or never called) the hoist follows wire_length as given
  void prepareMotion();
  // the hoist's wire length at t (m): wire_motion, else wire_length
  double calcWireLength(double t) const;
  // share of the weight the hoist has taken in at t: 0 -> 1 over the hand-over
  double calcHoistShare(double t) const;
  // the wire's unstretched length at t including the stretch not yet taken in:
  // calcWireLength(t) + (1 - share(t)) m g / k (m)
  double calcUnstretchedLength(double t, double gravity) const;
  // its rate (m/s): exact when blended, else by central difference
  double calcUnstretchedLengthRate(double t, double gravity) const;
  bool isHeld(double t) const { return t < end(); }
  bool isDropped(double t) const { return t >= load_drop && load_drop < release; }
  bool isLanded(double t) const { return t >= release && !(load_drop < release); }
  // the wire carries nothing any more: landed or dropped
  bool isDone(double t) const { return isLanded(t) || isDropped(t); }
};

struct LiftPlan {
  std::vector<ShipCrane> cranes;
  std::vector<SuspendedLoad> lifts;
  bool empty() const { return cranes.empty() && lifts.empty(); }
  // event times of the lifts (hand-over start and end, load drop, release) in (0, duration],
  // sorted
  std::vector<double> getEventTimes(double duration) const;
};

}  // namespace shipmotion
