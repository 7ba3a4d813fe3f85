#include "src/loading/pump_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shipmotion {

int PumpSchedule::addPump(int from, int to) {
  if (from < 0 || to < 0 || from == to)
    throw std::invalid_argument("pump: tanks " + std::to_string(from) + " and " +
                                std::to_string(to) + " must be two different tanks");
  pumps_.push_back({from, to});
  segments_.push_back({{0.0, 0.0, 0.0, 0.0}});
  return static_cast<int>(pumps_.size()) - 1;
}

void PumpSchedule::reset() {
  for (auto& segments : segments_) segments.assign(1, {0.0, 0.0, 0.0, 0.0});
}

const PumpSchedule::Segment* PumpSchedule::segmentAt(int pump, double t) const {
  const auto& segments = segments_.at(pump);
  // the last segment starting at or before t
  auto it = std::upper_bound(segments.begin(), segments.end(), t,
                             [](double time, const Segment& s) { return time < s.t; });
  if (it == segments.begin()) return nullptr;
  return &*(it - 1);
}

void PumpSchedule::setFlow(int pump, double t, double flow) {
  auto& segments = segments_.at(pump);
  while (segments.size() > 1 && segments.back().t > t) segments.pop_back();
  const Segment& last = segments.back();
  if (t < last.t) throw std::logic_error("pump schedule: a flow set before t = 0");
  const double dt = t - last.t;
  const Segment next{t, last.moved + last.flow * dt, last.pumped + std::abs(last.flow) * dt, flow};
  if (dt == 0.0) {
    segments.back().flow = flow;
  } else {
    segments.push_back(next);
  }
}

double PumpSchedule::getFlow(int pump, double t) const {
  const Segment* s = segmentAt(pump, t);
  return s ? s->flow : 0.0;
}

double PumpSchedule::getMoved(int pump, double t) const {
  const Segment* s = segmentAt(pump, t);
  return s ? s->moved + s->flow * (t - s->t) : 0.0;
}

double PumpSchedule::getPumped(int pump, double t) const {
  const Segment* s = segmentAt(pump, t);
  return s ? s->pumped + std::abs(s->flow) * (t - s->t) : 0.0;
}

double PumpSchedule::getMaxFlow(int pump, double t) const {
  double max_flow = 0.0;
  for (const Segment& s : segments_.at(pump)) {
    if (s.t >= t) break;  // a flow set at t itself is held for no time
    max_flow = std::max(max_flow, std::abs(s.flow));
  }
  return max_flow;
}

}  // namespace shipmotion
