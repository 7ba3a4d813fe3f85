#include "src/simulation/row_maker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "src/simulation/crane_body.h"

namespace shipmotion {

namespace {

const HydrostaticLoad& findHydrostatics(const ShipSystem& ship) {
  for (const auto& load : ship.getVesselForce().getLoads()) {
    if (const auto* hydrostatics = dynamic_cast<const HydrostaticLoad*>(load.get())) {
      return *hydrostatics;
    }
  }
  throw std::logic_error("ship system without hydrostatics");
}

// draft at x: from the keel point (x, 0, 0) along z_B up to the water plane, the way draft
// marks read (and as in the hydrostatic table)
double draftAt(const HullMotion& motion, double x) {
  return -(motion.p_WBo + motion.R_WB * Vector3(x, 0, 0)).z() / motion.R_WB(2, 2);
}

}  // namespace

RowMaker::RowMaker(const ShipSystem& ship, bool record_energy)
    : ship_(ship), hydrostatics_(findHydrostatics(ship)), record_energy_(record_energy) {
  for (const auto& vertex : hydrostatics_.getMesh().vertices) {
    x_fwd_ = std::max(x_fwd_, vertex.x());
    x_aft_ = std::min(x_aft_, vertex.x());
  }
  const VesselModel& model = ship_.getModel();
  if (model.cargo) plan_events_ = model.cargo->getEventTimes(SimTK::Infinity);
}

// the last row's loading while nothing in the plan happens between its time and t: no
// event (an item placed or lifted at once, a hand-over or transfer starting or ending) and
// no change in between (a hand-over, a transfer, controlled pumps); cranes move, and are
// not kept
const RowMaker::Loading& RowMaker::loadingAt(double t) const {
  const VesselModel& model = ship_.getModel();
  if (last_loading_ && !model.lifts) {
    const double lo = std::min(t, last_loading_->time), hi = std::max(t, last_loading_->time);
    const auto event = std::lower_bound(plan_events_.begin(), plan_events_.end(), lo);
    const bool holds = lo == hi || ((event == plan_events_.end() || *event > hi) &&
                                    !(model.cargo && model.cargo->changesBetween(lo, hi)));
    if (holds) return *last_loading_;
  }
  Loading loading{
      t, model.cargo ? model.cargo->calcMassProperties(model.lightship, t) : model.lightship, 0.0,
      0.0, 0};
  if (model.lifts) loading.mass = addCraneMasses(*model.lifts, loading.mass, t);
  if (model.cargo) {
    loading.free_surface_correction = model.cargo->calcFreeSurfaceMoment(t) / loading.mass.mass;
    loading.hook_load = model.cargo->calcHookLoad(t, model.gravity);
    for (const auto& item : model.cargo->getItems()) {
      loading.items_on_board += CargoPlan::isAttached(item, t) ? 1 : 0;
    }
  }
  return last_loading_.emplace(loading);
}

double RowMaker::deepestDraft(const HullMotion& motion) const {
  return std::max({draftAt(motion, 0.0), draftAt(motion, x_fwd_), draftAt(motion, x_aft_)});
}

OutputRow RowMaker::make(const HullMotion& motion, const SimTK::State* state,
                         const Eigen::VectorXd* q, const Eigen::VectorXd* u, unsigned parts) const {
  const VesselModel& model = ship_.getModel();
  OutputRow row;
  if (const LiftSystem* lifts = ship_.getLifts(); lifts && (parts & kRowWires)) {
    row.wires =
        state != nullptr ? lifts->calcReadings(*state) : lifts->calcReadings(motion, *q, *u);
    row.hanging_mass = lifts->calcHangingMass(motion.time);
  }
  row.time = motion.time;
  const Vector3 rpy = rollPitchYawFromRotation(motion.R_WB);
  row.eta << motion.p_WBo, rpy;
  row.nu = motion.nu;
  if (model.control) row.control = model.control->getRowValues();
  if (!(parts & (kRowLoading | kRowHydrostatics))) return row;
  if (record_energy_ && state != nullptr) row.energy = ship_.calcTotalEnergy(*state);

  const Loading& loading = loadingAt(row.time);
  row.mass = loading.mass;
  row.free_surface_correction = loading.free_surface_correction;
  row.hook_load = loading.hook_load;
  row.items_on_board = loading.items_on_board;
  if (!(parts & kRowHydrostatics)) return row;
  const SubmergedProperties submerged = hydrostatics_.calcSubmerged(motion);
  row.submerged_volume = submerged.volume;
  row.draft_mid = draftAt(motion, 0.0);
  row.draft_fwd = draftAt(motion, x_fwd_);
  row.draft_aft = draftAt(motion, x_aft_);
  if (submerged.volume > 0.0) {
    // second moments of the waterplane about the ship's own horizontal axes (yaw psi)
    const double psi = rpy[2], c = std::cos(psi), s = std::sin(psi);
    const double I_T = c * c * submerged.waterplane_Ixx + s * s * submerged.waterplane_Iyy -
                       2 * s * c * submerged.waterplane_Ixy;
    const double I_L = s * s * submerged.waterplane_Ixx + c * c * submerged.waterplane_Iyy +
                       2 * s * c * submerged.waterplane_Ixy;
    const double z_G = (motion.p_WBo + motion.R_WB * row.mass.p_BG).z();
    row.GM_T = submerged.p_WC.z() + I_T / submerged.volume - z_G;
    row.GM_L = submerged.p_WC.z() + I_L / submerged.volume - z_G;
  }
  return row;
}

}  // namespace shipmotion
