#include "src/simulation/control_signal.h"

#include <cmath>
#include <stdexcept>

#include "src/loading/cargo_plan.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

namespace {

const char* const kRowSignals[] = {"x_m",        "y_m",         "z_m",          "roll_deg",
                                   "pitch_deg",  "yaw_deg",     "u_m_s",        "v_m_s",
                                   "w_m_s",      "p_deg_s",     "q_deg_s",      "r_deg_s",
                                   "mass_kg",    "draft_mid_m", "draft_fwd_m",  "draft_aft_m",
                                   "gm_t_m",     "gm_l_m",      "gm_t_fluid_m", "displacement_m3",
                                   "hook_load_N"};

}  // namespace

std::vector<std::string> controlSignalNames(const std::vector<std::string>& tank_names) {
  std::vector<std::string> names(std::begin(kRowSignals), std::end(kRowSignals));
  for (const std::string& tank : tank_names) names.push_back("tank_" + tank + "_m3");
  return names;
}

void controlSignalRange(const std::string& signal, double* lo, double* hi) {
  const bool angle = signal == "roll_deg" || signal == "pitch_deg";
  *lo = angle ? -90.0 : -HUGE_VAL;
  *hi = angle ? 90.0 : HUGE_VAL;
}

double readControlSignal(const std::string& signal, const OutputRow& row, const CargoPlan* plan) {
  for (int i = 0; i < 3; ++i) {
    if (signal == kRowSignals[i]) return row.eta[i];
    if (signal == kRowSignals[i + 3]) return radToDeg(row.eta[i + 3]);
    if (signal == kRowSignals[i + 6]) return row.nu[i];
    if (signal == kRowSignals[i + 9]) return radToDeg(row.nu[i + 3]);
  }
  if (signal == "mass_kg") return row.mass.mass;
  if (signal == "draft_mid_m") return row.draft_mid;
  if (signal == "draft_fwd_m") return row.draft_fwd;
  if (signal == "draft_aft_m") return row.draft_aft;
  if (signal == "gm_t_m") return row.GM_T;
  if (signal == "gm_l_m") return row.GM_L;
  if (signal == "gm_t_fluid_m") return row.GM_T - row.free_surface_correction;
  if (signal == "displacement_m3") return row.submerged_volume;
  if (signal == "hook_load_N") return row.hook_load;
  if (plan != nullptr) {
    const auto& tanks = plan->getTanks();
    for (int i = 0; i < static_cast<int>(tanks.size()); ++i) {
      if (signal == "tank_" + tanks[i].name + "_m3") return plan->getTankVolume(i, row.time);
    }
  }
  throw std::invalid_argument("controller signal '" + signal + "' is not a known signal");
}

}  // namespace shipmotion
