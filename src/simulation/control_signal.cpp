#include "src/simulation/control_signal.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

#include "src/loading/cargo_plan.h"
#include "src/loading/lift_plan.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

namespace {

// the columns of every row, in timeseries.csv's order (after time_s)
const char* const kRowSignals[] = {"x_m",
                                   "y_m",
                                   "z_m",
                                   "roll_deg",
                                   "pitch_deg",
                                   "yaw_deg",
                                   "u_m_s",
                                   "v_m_s",
                                   "w_m_s",
                                   "p_deg_s",
                                   "q_deg_s",
                                   "r_deg_s",
                                   "mass_kg",
                                   "xg_m",
                                   "yg_m",
                                   "zg_m",
                                   "ixx_kg_m2",
                                   "iyy_kg_m2",
                                   "izz_kg_m2",
                                   "draft_mid_m",
                                   "draft_fwd_m",
                                   "draft_aft_m",
                                   "gm_t_m",
                                   "gm_l_m",
                                   "gm_t_fluid_m",
                                   "free_surface_correction_m",
                                   "displacement_m3",
                                   "hook_load_N",
                                   "items_on_board"};
constexpr int kRowSignalCount = sizeof(kRowSignals) / sizeof(kRowSignals[0]);

const char* const kWireSuffixes[] = {"_wire_tension_N", "_swing_deg", "_offset_x_m", "_offset_y_m",
                                     "_wire_slack"};
const char* const kTipSuffixes[] = {"_tip_x_m", "_tip_y_m", "_tip_z_m"};

// a name as part of a column name, as timeseries.csv writes it: letters, digits and '_'
std::string columnWord(const std::string& name) {
  std::string word;
  for (char c : name) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    word += plain ? c : '_';
  }
  return word;
}

// the k-th of kRowSignals in row
double rowSignal(int k, const OutputRow& row) {
  if (k < 3) return row.eta[k];
  if (k < 6) return radToDeg(row.eta[k]);
  if (k < 9) return row.nu[k - 6];
  if (k < 12) return radToDeg(row.nu[k - 6]);
  if (k == 12) return row.mass.mass;
  if (k < 16) return row.mass.p_BG[k - 13];
  if (k < 19) return row.mass.I_G_B(k - 16, k - 16);
  const double values[] = {row.draft_mid,
                           row.draft_fwd,
                           row.draft_aft,
                           row.GM_T,
                           row.GM_L,
                           row.GM_T - row.free_surface_correction,
                           row.free_surface_correction,
                           row.submerged_volume,
                           row.hook_load,
                           static_cast<double>(row.items_on_board)};
  return values[k - 19];
}

// a lift's column j (kWireSuffixes) from its wire reading
double wireSignal(int j, const WireReading& wire) {
  const double values[] = {wire.tension, radToDeg(wire.swing), wire.offsetX(), wire.offsetY(),
                           wire.slack ? 1.0 : 0.0};
  return values[j];
}

}  // namespace

std::vector<std::string> controlSignalNames(const SignalSources& sources) {
  std::vector<std::string> names(std::begin(kRowSignals), std::end(kRowSignals));
  for (const std::string& item : sources.items) names.push_back("on_board_" + columnWord(item));
  for (const std::string& tank : sources.tanks) names.push_back("tank_" + columnWord(tank) + "_m3");
  for (const std::string& lift : sources.lifts) {
    for (const char* suffix : kWireSuffixes) names.push_back(columnWord(lift) + suffix);
  }
  for (const std::string& crane : sources.cranes) {
    for (const char* suffix : kTipSuffixes) names.push_back(columnWord(crane) + suffix);
  }
  return names;
}

void controlSignalRange(const std::string& signal, double* lo, double* hi) {
  const bool angle = signal == "roll_deg" || signal == "pitch_deg";
  *lo = angle ? -90.0 : -HUGE_VAL;
  *hi = angle ? 90.0 : HUGE_VAL;
}

double readControlSignal(const std::string& signal, const OutputRow& row, const CargoPlan* plan,
                         const LiftPlan* lifts) {
  for (int k = 0; k < kRowSignalCount; ++k) {
    if (signal == kRowSignals[k]) return rowSignal(k, row);
  }
  if (plan != nullptr) {
    const auto& tanks = plan->getTanks();
    for (int i = 0; i < static_cast<int>(tanks.size()); ++i) {
      if (signal == "tank_" + columnWord(tanks[i].name) + "_m3")
        return plan->getTankVolume(i, row.time);
    }
    for (const CargoItem& item : plan->getItems()) {
      if (signal == "on_board_" + columnWord(item.name))
        return CargoPlan::isAttached(item, row.time) ? 1.0 : 0.0;
    }
  }
  if (lifts != nullptr) {
    for (size_t i = 0; i < lifts->lifts.size(); ++i) {
      for (int j = 0; j < 5; ++j) {
        if (signal != columnWord(lifts->lifts[i].name) + kWireSuffixes[j]) continue;
        return wireSignal(j, i < row.wires.size() ? row.wires[i] : WireReading());
      }
    }
    for (const ShipCrane& crane : lifts->cranes) {
      for (int j = 0; j < 3; ++j) {
        if (signal == columnWord(crane.name) + kTipSuffixes[j]) return crane.calcTip(row.time)[j];
      }
    }
  }
  throw std::invalid_argument("controller signal '" + signal + "' is not a known signal");
}

}  // namespace shipmotion
