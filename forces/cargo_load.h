// The loads of the cargo plan on the hull that the rigid slots do not carry:
// - the hoist during a crane hand-over: an upward force (1 - s(t)) m g at the item's centre
//   of gravity, s the share the hull supports (CargoPlan::supportedFraction), on the items
//   the slots carry; for a ship's crane the reaction, the same force downward, acts at the
//   hook on the hull. Which items the slots carry is set at each fold, not read from the
//   plan at t: at an event's time the integrator still steps on the bodies of before it
//   (an item due then is not in its slot yet, and its hoist would hold up nothing), and the
//   loads there must be those of the limit from before;
// - ballast water between folds: the slots carry the water folded at the last fold; this
//   load adds the weight of the water now, at its centroid now, minus that folded weight,
//   so the statics are exact at every instant (PHYSICS.md section 2; issue 4).
#pragma once

#include <memory>
#include <vector>

#include "forces/hull_load.h"
#include "src/loading/cargo_plan.h"

namespace shipmotion {

class CargoLoad : public HullLoad {
 public:
  CargoLoad(std::shared_ptr<const CargoPlan> plan, double gravity);

  Vector6 calcLoad(const HullMotion& motion) const override;
  std::string name() const override { return "cargo"; }
  // while a hand-over or a transfer runs
  bool variesWithTime(double t0, double t1) const override { return plan_->changesBetween(t0, t1); }

  // the water of each tank that the ballast slot carries from now on (mass properties in B).
  void setFoldedWater(std::vector<MassProperties> folded) { folded_water_ = std::move(folded); }
  // whether each item's slot carries it from now on (in the plan's order)
  void setItemsInSlots(std::vector<bool> in_slots) { items_in_slots_ = std::move(in_slots); }

 private:
  std::shared_ptr<const CargoPlan> plan_;
  double gravity_;
  std::vector<MassProperties> folded_water_;
  std::vector<bool> items_in_slots_;
};

}  // namespace shipmotion
