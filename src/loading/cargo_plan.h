// The cargo plan: items that come on board and go off, ballast tanks and transfers between
// them, as plain data with exact time laws. No Simbody here; the ship system turns it into
// weld slots and loads (src/simulation/ship_system.h, forces/cargo_load.h).
//
// Placed cargo moves with the hull: an item arrives with the hull's velocity, so
// m(t) dv/dt = F holds, not d(m v)/dt = F (PHYSICS.md section 2). Pumped water likewise
// carries no momentum in or out of the hull.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "src/core/mass_properties.h"
#include "src/loading/pump_schedule.h"

namespace shipmotion {

struct HandOver {
  double time = 0.0;      // s, start
  double duration = 0.0;  // s, >= 0; 0 = placed or lifted off at once
  double end() const { return time + duration; }
};

struct CargoItem {
  enum class Crane { kQuay, kShip };
  std::string name;
  MassProperties properties;  // mass (kg), p_BG: its centre of gravity on board in B (m),
                              // I_G_B about its own G (kg m^2)
  HandOver load;
  std::optional<HandOver> unload;
  // the hook: ashore (its reaction leaves the vessel) or on the hull at p_B_hook (the
  // reaction acts on the hull)
  Crane crane = Crane::kQuay;
  Vector3 p_B_hook = Vector3::Zero();
};

// a box-shaped tank; the water level is taken as the upright level in the tank (a heeled
// tank's water is placed as if upright: the error is second order in the heel)
struct BallastTank {
  std::string name;
  Vector3 centre = Vector3::Zero();  // m in B
  Vector3 size = Vector3::Zero();    // m (length, breadth, height), each > 0
  double initial_volume = 0.0;       // m^3, in [0, capacity]
  double water_density = 1025.0;     // kg/m^3
  double capacity() const { return size.x() * size.y() * size.z(); }
};

// `volume` m^3 pumped at `flow_rate` m^3/s from tank `from` to tank `to` starting at
// `start`; an index of -1 is the sea.
struct BallastTransfer {
  int from = -1;
  int to = -1;
  double start = 0.0;      // s
  double volume = 0.0;     // m^3, > 0
  double flow_rate = 0.0;  // m^3/s, > 0
  double end() const { return start + volume / flow_rate; }
};

class CargoPlan {
 public:
  CargoPlan() = default;
  // throws std::invalid_argument naming the item or tank and the value: mass <= 0,
  // duplicate names, negative durations, unload before the load ends, a tank filled above
  // its capacity or emptied below zero by the transfers (an error, not a clamp).
  CargoPlan(std::vector<CargoItem> items, std::vector<BallastTank> tanks,
            std::vector<BallastTransfer> transfers);

  const std::vector<CargoItem>& getItems() const { return items_; }
  const std::vector<BallastTank>& getTanks() const { return tanks_; }
  const std::vector<BallastTransfer>& getTransfers() const { return transfers_; }
  bool empty() const { return items_.empty() && tanks_.empty(); }

  // the item's mass is part of the vessel from the start of its load hand-over until the
  // end of its unload hand-over.
  static bool isAttached(const CargoItem& item, double t);
  // the share of the item's weight the hull carries (the hoist the rest): ramps 0 -> 1 over
  // the load hand-over and 1 -> 0 over the unload hand-over.
  static double supportedFraction(const CargoItem& item, double t);

  // water in tank i at time t (m^3), exact (piecewise linear in t): the initial fill, the
  // transfers and the controlled pumps of the pump schedule, if any.
  double getTankVolume(int tank, double t) const;
  // the flows that controllers command during a run (may be null: none); the plan reads it
  // in getTankVolume, its owner sets the flows.
  void setPumpSchedule(std::shared_ptr<const PumpSchedule> pumps) { pumps_ = std::move(pumps); }
  const PumpSchedule* getPumpSchedule() const { return pumps_.get(); }
  // the water of tank i holding `volume` m^3: its mass, centroid in B and inertia as a
  // solid block (the free-surface effect enters the stability figures, not the dynamics).
  MassProperties calcTankWater(int tank, double volume) const;
  // sum over slack tanks of rho_w i_t (kg m): i_t = l b^3 / 12 of the free surface.
  double calcFreeSurfaceMoment(double t) const;

  // the rigid mass of the vessel at t: lightship + attached items + tank water.
  MassProperties calcMassProperties(const MassProperties& lightship, double t) const;
  // weight (N) that the hooks carry at t.
  double calcHookLoad(double t, double gravity) const;

  // true when a hand-over, a transfer or a controlled pump (any pump schedule) runs somewhere
  // in (t0, t1), i.e. the hook loads or the water change there.
  bool changesBetween(double t0, double t1) const;

  // times at which the mass changes discontinuously (attach, detach) or a law has a kink
  // (hand-over and transfer ends), sorted, unique, in (0, duration].
  std::vector<double> getEventTimes(double duration) const;

 private:
  std::vector<CargoItem> items_;
  std::vector<BallastTank> tanks_;
  std::vector<BallastTransfer> transfers_;
  std::shared_ptr<const PumpSchedule> pumps_;
};

}  // namespace shipmotion
