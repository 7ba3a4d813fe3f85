#include "forces/cargo_load.h"

#include <utility>

namespace shipmotion {

namespace {

// [F; M about Bo] in B of a vertical force `up` (N, + up) at p_B in B
Vector6 verticalForceAt(double up, const Vector3& p_B, const Matrix3& R_WB) {
  const Vector3 F_B = R_WB.transpose() * Vector3(0.0, 0.0, up);
  Vector6 tau;
  tau << F_B, p_B.cross(F_B);
  return tau;
}

}  // namespace

CargoLoad::CargoLoad(std::shared_ptr<const CargoPlan> plan, double gravity)
    : plan_(std::move(plan)),
      gravity_(gravity),
      folded_water_(plan_->getTanks().size()),
      items_in_slots_(plan_->getItems().size(), false) {}

Vector6 CargoLoad::calcLoad(const HullMotion& motion) const {
  Vector6 tau = Vector6::Zero();
  const double t = motion.time;
  const std::vector<CargoItem>& items = plan_->getItems();
  for (size_t i = 0; i < items.size(); ++i) {
    const CargoItem& item = items[i];
    // an item leaving at t is still in its slot, the crane holding all of it (s(t) = 0)
    if (!items_in_slots_[i]) continue;
    const double hoist =
        (1.0 - CargoPlan::supportedFraction(item, t)) * item.properties.mass * gravity_;
    if (hoist == 0.0) continue;
    tau += verticalForceAt(hoist, item.properties.p_BG, motion.R_WB);
    if (item.crane == CargoItem::Crane::kShip) {
      tau += verticalForceAt(-hoist, item.p_B_hook, motion.R_WB);
    }
  }
  for (int i = 0; i < static_cast<int>(plan_->getTanks().size()); ++i) {
    const MassProperties now = plan_->calcTankWater(i, plan_->getTankVolume(i, t));
    const MassProperties& folded = folded_water_[i];
    tau += verticalForceAt(-now.mass * gravity_, now.p_BG, motion.R_WB);
    tau -= verticalForceAt(-folded.mass * gravity_, folded.p_BG, motion.R_WB);
  }
  return tau;
}

}  // namespace shipmotion
