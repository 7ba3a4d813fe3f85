#include "src/loading/cargo_plan.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace shipmotion {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& message) {
  throw std::invalid_argument(what + ": " + message);
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void checkHandOver(const std::string& what, const HandOver& hand_over) {
  if (!std::isfinite(hand_over.time) || hand_over.time < 0.0) {
    fail(what, "time " + number(hand_over.time) + " s must be finite and >= 0");
  }
  if (!std::isfinite(hand_over.duration) || hand_over.duration < 0.0) {
    fail(what, "duration " + number(hand_over.duration) + " s must be finite and >= 0");
  }
}

// volume pumped by a transfer by time t (m^3)
double pumped(const BallastTransfer& transfer, double t) {
  return std::clamp((t - transfer.start) * transfer.flow_rate, 0.0, transfer.volume);
}

}  // namespace

CargoPlan::CargoPlan(std::vector<CargoItem> items, std::vector<BallastTank> tanks,
                     std::vector<BallastTransfer> transfers)
    : items_(std::move(items)), tanks_(std::move(tanks)), transfers_(std::move(transfers)) {
  std::set<std::string> names;
  for (const auto& item : items_) {
    const std::string what = "cargo item '" + item.name + "'";
    if (!names.insert(item.name).second) fail(what, "the name is used twice");
    validateMassProperties(item.properties, what);
    checkHandOver(what + " load", item.load);
    if (item.unload) {
      checkHandOver(what + " unload", *item.unload);
      if (item.unload->time < item.load.end()) {
        fail(what, "unload time " + number(item.unload->time) +
                       " s is before the end of its load hand-over at " + number(item.load.end()) +
                       " s");
      }
    }
  }
  for (const auto& tank : tanks_) {
    const std::string what = "tank '" + tank.name + "'";
    if (!names.insert(tank.name).second) fail(what, "the name is used twice");
    if (!(tank.size.minCoeff() > 0.0) || !tank.size.allFinite()) {
      fail(what, "every size must be finite and > 0 m");
    }
    if (!tank.centre.allFinite()) fail(what, "centre has a non-finite coordinate");
    if (!(tank.water_density > 0.0)) {
      fail(what, "water density " + number(tank.water_density) + " kg/m^3 must be > 0");
    }
    if (!(tank.initial_volume >= 0.0 && tank.initial_volume <= tank.capacity())) {
      fail(what, "initial fill " + number(tank.initial_volume) + " m^3 is outside [0, " +
                     number(tank.capacity()) + "] m^3");
    }
  }
  const int tank_count = static_cast<int>(tanks_.size());
  for (size_t k = 0; k < transfers_.size(); ++k) {
    const auto& transfer = transfers_[k];
    const std::string what = "transfer " + std::to_string(k);
    for (const int tank : {transfer.from, transfer.to}) {
      if (tank < -1 || tank >= tank_count)
        fail(what, "tank index " + std::to_string(tank) + " is unknown");
    }
    if (transfer.from == transfer.to) fail(what, "goes from a tank to the same tank");
    if (!(transfer.volume > 0.0) || !std::isfinite(transfer.volume)) {
      fail(what, "volume " + number(transfer.volume) + " m^3 must be finite and > 0");
    }
    if (!(transfer.flow_rate > 0.0) || !std::isfinite(transfer.flow_rate)) {
      fail(what, "flow rate " + number(transfer.flow_rate) + " m^3/s must be finite and > 0");
    }
    if (!(transfer.start >= 0.0) || !std::isfinite(transfer.start)) {
      fail(what, "start " + number(transfer.start) + " s must be finite and >= 0");
    }
  }
  // the volumes are piecewise linear: their extremes are at transfer starts and ends
  for (int i = 0; i < tank_count; ++i) {
    for (const auto& transfer : transfers_) {
      for (const double t : {transfer.start, transfer.end()}) {
        const double volume = getTankVolume(i, t);
        const double capacity = tanks_[i].capacity();
        if (volume < -1e-9 * capacity || volume > capacity * (1 + 1e-9)) {
          fail("tank '" + tanks_[i].name + "'",
               "the transfers take its water to " + number(volume) + " m^3 at t = " + number(t) +
                   " s, outside [0, " + number(capacity) + "] m^3");
        }
      }
    }
  }
}

bool CargoPlan::isAttached(const CargoItem& item, double t) {
  if (t < item.load.time) return false;
  return !item.unload || t < item.unload->end();
}

double CargoPlan::supportedFraction(const CargoItem& item, double t) {
  const auto ramp = [](const HandOver& h, double time) {
    if (time >= h.end()) return 1.0;
    if (time < h.time) return 0.0;
    return (time - h.time) / h.duration;
  };
  if (!isAttached(item, t)) return 0.0;
  double fraction = ramp(item.load, t);
  if (item.unload) fraction -= ramp(*item.unload, t);
  return std::clamp(fraction, 0.0, 1.0);
}

double CargoPlan::getTankVolume(int tank, double t) const {
  double volume = tanks_.at(tank).initial_volume;
  for (const auto& transfer : transfers_) {
    if (transfer.to == tank) volume += pumped(transfer, t);
    if (transfer.from == tank) volume -= pumped(transfer, t);
  }
  if (pumps_) {
    const auto& pumps = pumps_->getPumps();
    for (int k = 0; k < static_cast<int>(pumps.size()); ++k) {
      if (pumps[k].to == tank) volume += pumps_->getMoved(k, t);
      if (pumps[k].from == tank) volume -= pumps_->getMoved(k, t);
    }
  }
  return volume;
}

MassProperties CargoPlan::calcTankWater(int tank_index, double volume) const {
  const BallastTank& tank = tanks_.at(tank_index);
  const double level = std::max(volume, 0.0) / (tank.size.x() * tank.size.y());
  MassProperties water;
  water.mass = tank.water_density * std::max(volume, 0.0);
  water.p_BG = tank.centre + Vector3(0.0, 0.0, (level - tank.size.z()) / 2.0);
  water.I_G_B = blockInertia(water.mass, Vector3(tank.size.x(), tank.size.y(), level));
  return water;
}

double CargoPlan::calcFreeSurfaceMoment(double t) const {
  double sum = 0.0;
  for (int i = 0; i < static_cast<int>(tanks_.size()); ++i) {
    const double volume = getTankVolume(i, t);
    const BallastTank& tank = tanks_[i];
    const bool slack = volume > 1e-9 * tank.capacity() && volume < tank.capacity() * (1 - 1e-9);
    if (slack) sum += tank.water_density * tank.size.x() * std::pow(tank.size.y(), 3) / 12.0;
  }
  return sum;
}

MassProperties CargoPlan::calcMassProperties(const MassProperties& lightship, double t) const {
  MassProperties total = lightship;
  for (const auto& item : items_) {
    if (isAttached(item, t)) total = combine(total, item.properties);
  }
  for (int i = 0; i < static_cast<int>(tanks_.size()); ++i) {
    const MassProperties water = calcTankWater(i, getTankVolume(i, t));
    if (water.mass > 0.0) total = combine(total, water);
  }
  return total;
}

double CargoPlan::calcHookLoad(double t, double gravity) const {
  double load = 0.0;
  for (const auto& item : items_) {
    if (isAttached(item, t))
      load += (1.0 - supportedFraction(item, t)) * item.properties.mass * gravity;
  }
  return load;
}

bool CargoPlan::changesBetween(double t0, double t1) const {
  const auto overlaps = [&](double start, double end) { return start < t1 && end > t0; };
  // an item placed or lifted off at once is an event, not a change in between
  const auto handing = [&](const HandOver& hand_over) {
    return hand_over.duration > 0.0 && overlaps(hand_over.time, hand_over.end());
  };
  return pumps_ != nullptr ||
         std::any_of(items_.begin(), items_.end(),
                     [&](const CargoItem& item) {
                       return handing(item.load) || (item.unload && handing(*item.unload));
                     }) ||
         std::any_of(transfers_.begin(), transfers_.end(), [&](const BallastTransfer& transfer) {
           return overlaps(transfer.start, transfer.end());
         });
}

std::vector<double> CargoPlan::getEventTimes(double duration) const {
  std::vector<double> times;
  for (const auto& item : items_) {
    times.push_back(item.load.time);
    times.push_back(item.load.end());
    if (item.unload) {
      times.push_back(item.unload->time);
      times.push_back(item.unload->end());
    }
  }
  for (const auto& transfer : transfers_) {
    times.push_back(transfer.start);
    times.push_back(transfer.end());
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  times.erase(std::remove_if(times.begin(), times.end(),
                             [&](double t) { return t <= 0.0 || t > duration; }),
              times.end());
  return times;
}

}  // namespace shipmotion
