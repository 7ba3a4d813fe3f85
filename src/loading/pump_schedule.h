// Flows that controllers command while a run goes on: per pump (between two tanks of a
// cargo plan) a piecewise-constant flow, so that the water moved is an exact piecewise-linear
// function of time, like the prescribed transfers (cargo_plan.h). The cargo plan reads it in
// getTankVolume, so the weight is exact at every instant and the slots' inertia is folded at
// the same events as for the transfers.
#pragma once

#include <vector>

namespace shipmotion {

class PumpSchedule {
 public:
  // a pump moves water from tank `from` to tank `to` (indices into the plan's tanks) for a
  // positive flow, back for a negative one.
  struct Pump {
    int from = 0;
    int to = 0;
  };

  // the index of the new pump; throws std::invalid_argument for from == to or an index < 0.
  int addPump(int from, int to);
  const std::vector<Pump>& getPumps() const { return pumps_; }

  // every flow zero from t = 0 on, the history forgotten (a new run).
  void reset();
  // flow (m^3/s, > 0 from -> to) from time t (s) on; t at or after the last change (a change
  // before it forgets the later history).
  void setFlow(int pump, double t, double flow);
  // the flow at t (m^3/s): that of the last change at or before t.
  double getFlow(int pump, double t) const;
  // water moved from -> to by time t (m^3; negative when it went back), exact.
  double getMoved(int pump, double t) const;
  // water through the pump by time t in either direction (m^3, the integral of |flow|).
  double getPumped(int pump, double t) const;
  // the largest |flow| held at any time in [0, t) (m^3/s), exact (the flows are piecewise
  // constant).
  double getMaxFlow(int pump, double t) const;

 private:
  struct Segment {
    double t;       // s, start of the segment
    double moved;   // m^3 moved from -> to by t
    double pumped;  // m^3 through the pump by t, either direction
    double flow;    // m^3/s from t on
  };
  std::vector<Pump> pumps_;
  std::vector<std::vector<Segment>> segments_;  // per pump, by time; the first at t = 0

  const Segment* segmentAt(int pump, double t) const;
};

}  // namespace shipmotion
