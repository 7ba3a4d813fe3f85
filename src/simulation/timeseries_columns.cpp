#include "src/simulation/timeseries_columns.h"

#include <cctype>
#include <utility>

#include "src/simulation/row_motion.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

namespace {

using Value = std::function<double(const OutputRow&)>;

WireReading wireOf(const OutputRow& row, size_t i) {
  return i < row.wires.size() ? row.wires[i] : WireReading();
}

class Table {
 public:
  explicit Table(bool values) : values_(values) {}
  void add(std::string name, std::string unit, unsigned parts, Value value) {
    TimeSeriesColumn column;
    column.name = std::move(name);
    column.unit = std::move(unit);
    column.parts = parts | kRowMotion;
    if (values_) column.value = std::move(value);
    columns_.push_back(std::move(column));
  }
  std::vector<TimeSeriesColumn> take() { return std::move(columns_); }
  std::vector<TimeSeriesColumn>& columns() { return columns_; }

 private:
  bool values_;
  std::vector<TimeSeriesColumn> columns_;
};

// time, motions and the loading condition: every row has them
void addRowColumns(Table& t) {
  t.add("time_s", "s", kRowMotion, [](const OutputRow& r) { return r.time; });
  const char* const positions[] = {"x_m", "y_m", "z_m"};
  const char* const angles[] = {"roll_deg", "pitch_deg", "yaw_deg"};
  const char* const speeds[] = {"u_m_s", "v_m_s", "w_m_s"};
  const char* const rates[] = {"p_deg_s", "q_deg_s", "r_deg_s"};
  for (int i = 0; i < 3; ++i)
    t.add(positions[i], "m", kRowMotion, [i](const OutputRow& r) { return r.eta[i]; });
  for (int i = 3; i < 6; ++i)
    t.add(angles[i - 3], "deg", kRowMotion, [i](const OutputRow& r) { return radToDeg(r.eta[i]); });
  for (int i = 0; i < 3; ++i)
    t.add(speeds[i], "m/s", kRowMotion, [i](const OutputRow& r) { return r.nu[i]; });
  for (int i = 3; i < 6; ++i)
    t.add(rates[i - 3], "deg/s", kRowMotion, [i](const OutputRow& r) { return radToDeg(r.nu[i]); });
  t.add("mass_kg", "kg", kRowLoading, [](const OutputRow& r) { return r.mass.mass; });
  const char* const centre[] = {"xg_m", "yg_m", "zg_m"};
  for (int i = 0; i < 3; ++i)
    t.add(centre[i], "m", kRowLoading, [i](const OutputRow& r) { return r.mass.p_BG[i]; });
  const char* const inertia[] = {"ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2"};
  for (int i = 0; i < 3; ++i)
    t.add(inertia[i], "kg m^2", kRowLoading,
          [i](const OutputRow& r) { return r.mass.I_G_B(i, i); });
  const unsigned hydro = kRowHydrostatics, gm = kRowHydrostatics | kRowLoading;
  t.add("draft_mid_m", "m", hydro, [](const OutputRow& r) { return r.draft_mid; });
  t.add("draft_fwd_m", "m", hydro, [](const OutputRow& r) { return r.draft_fwd; });
  t.add("draft_aft_m", "m", hydro, [](const OutputRow& r) { return r.draft_aft; });
  t.add("gm_t_m", "m", gm, [](const OutputRow& r) { return r.GM_T; });
  t.add("gm_l_m", "m", gm, [](const OutputRow& r) { return r.GM_L; });
  t.add("gm_t_fluid_m", "m", gm,
        [](const OutputRow& r) { return r.GM_T - r.free_surface_correction; });
  t.add("free_surface_correction_m", "m", kRowLoading,
        [](const OutputRow& r) { return r.free_surface_correction; });
  t.add("displacement_m3", "m^3", hydro, [](const OutputRow& r) { return r.submerged_volume; });
  t.add("hook_load_N", "N", kRowLoading, [](const OutputRow& r) { return r.hook_load; });
  t.add("items_on_board", "1", kRowLoading,
        [](const OutputRow& r) { return static_cast<double>(r.items_on_board); });
}

// the items on board, the loads' values, the wave and the tanks: functions of time and
// position, from the plans
void addPlanColumns(Table& t, const SignalSources& names, const ColumnReaders& readers) {
  const CargoPlan* plan = readers.plan.get();
  for (size_t i = 0; i < names.items.size(); ++i) {
    t.add("on_board_" + columnWord(names.items[i]), "0/1", kRowMotion,
          [plan, i](const OutputRow& r) {
            if (plan == nullptr || i >= plan->getItems().size()) return 0.0;
            return CargoPlan::isAttached(plan->getItems()[i], r.time) ? 1.0 : 0.0;
          });
  }
  for (size_t i = 0; i < names.loads.size(); ++i) {
    const TimeFunctionPtr load = i < readers.loads.size() ? readers.loads[i] : nullptr;
    const std::string& name = names.loads[i];
    const bool force = name.size() > 2 && name.compare(name.size() - 2, 2, "_N") == 0;
    t.add(name, force ? "N" : "N m", kRowMotion,
          [load](const OutputRow& r) { return load ? load->value(r.time) : 0.0; });
  }
  if (names.waves) {
    const WaveField* waves = readers.waves.get();
    t.add("wave_elevation_m", "m", kRowMotion, [waves](const OutputRow& r) {
      return waves ? waves->calcElevation(r.eta[0], r.eta[1], r.time) : 0.0;
    });
  }
  for (size_t i = 0; i < names.tanks.size(); ++i) {
    t.add("tank_" + columnWord(names.tanks[i]) + "_m3", "m^3", kRowMotion,
          [plan, i](const OutputRow& r) {
            return plan ? plan->getTankVolume(static_cast<int>(i), r.time) : 0.0;
          });
  }
}

// the controllers' held values: measured, setpoint, command, saturated per controller
void addControllerColumns(Table& t, const SignalSources& names) {
  const char* const suffixes[] = {"_measured", "_setpoint", "_command", "_saturated"};
  for (size_t k = 0; k < names.controllers.size(); ++k) {
    for (size_t j = 0; j < 4; ++j) {
      const size_t at = 4 * k + j;
      t.add(columnWord(names.controllers[k]) + suffixes[j], j == 3 ? "0/1" : "", kRowControl,
            [at](const OutputRow& r) { return at < r.control.size() ? r.control[at] : 0.0; });
      t.columns().back().controller_output = true;
    }
  }
}

// the lifts' wires, the ship's cranes' tips, the load on the wires
void addLiftColumns(Table& t, const SignalSources& names, const ColumnReaders& readers) {
  for (size_t i = 0; i < names.lifts.size(); ++i) {
    const std::string item = columnWord(names.lifts[i]);
    t.add(item + "_wire_tension_N", "N", kRowWires,
          [i](const OutputRow& r) { return wireOf(r, i).tension; });
    t.add(item + "_swing_deg", "deg", kRowWires,
          [i](const OutputRow& r) { return radToDeg(wireOf(r, i).swing); });
    t.add(item + "_offset_x_m", "m", kRowWires,
          [i](const OutputRow& r) { return wireOf(r, i).offsetX(); });
    t.add(item + "_offset_y_m", "m", kRowWires,
          [i](const OutputRow& r) { return wireOf(r, i).offsetY(); });
    t.add(item + "_wire_slack", "0/1", kRowWires,
          [i](const OutputRow& r) { return wireOf(r, i).slack ? 1.0 : 0.0; });
  }
  const LiftPlan* lifts = readers.lifts.get();
  const char* const tips[] = {"_tip_x_m", "_tip_y_m", "_tip_z_m"};
  for (size_t c = 0; c < names.cranes.size(); ++c) {
    for (int j = 0; j < 3; ++j) {
      t.add(columnWord(names.cranes[c]) + tips[j], "m", kRowMotion,
            [lifts, c, j](const OutputRow& r) {
              if (lifts == nullptr || c >= lifts->cranes.size()) return 0.0;
              return lifts->cranes[c].calcTip(r.time)[j];
            });
    }
  }
  if (!names.lifts.empty())
    t.add("hanging_load_kg", "kg", kRowWires, [](const OutputRow& r) { return r.hanging_mass; });
}

// the mooring lines' tensions and the fenders' forces at the row's pose
void addMooringColumns(Table& t, const SignalSources& names, const ColumnReaders& readers) {
  for (size_t i = 0; i < names.moorings.size(); ++i) {
    const MooringLine* line = i < readers.moorings.size() ? readers.moorings[i].get() : nullptr;
    const std::string word = columnWord(names.moorings[i]);
    t.add(word + "_tension_N", "N", kRowMotion, [line](const OutputRow& r) {
      return line ? line->calcReading(rowMotion(r)).tension : 0.0;
    });
    t.add(word + "_slack", "0/1", kRowMotion, [line](const OutputRow& r) {
      return line ? (line->calcReading(rowMotion(r)).slack ? 1.0 : 0.0) : 0.0;
    });
  }
  for (size_t i = 0; i < names.fenders.size(); ++i) {
    const Fender* fender = i < readers.fenders.size() ? readers.fenders[i].get() : nullptr;
    t.add(columnWord(names.fenders[i]) + "_force_N", "N", kRowMotion, [fender](const OutputRow& r) {
      return fender ? fender->calcReading(rowMotion(r)).normal_force : 0.0;
    });
  }
}

}  // namespace

std::string columnWord(const std::string& name) {
  std::string word;
  for (char c : name) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    word += plain ? c : '_';
  }
  return word;
}

std::vector<TimeSeriesColumn> makeTimeSeriesColumns(const SignalSources& names,
                                                    const ColumnReaders* readers) {
  const ColumnReaders none;
  const ColumnReaders& from = readers ? *readers : none;
  Table table(readers != nullptr);
  addRowColumns(table);
  addPlanColumns(table, names, from);
  addControllerColumns(table, names);
  addLiftColumns(table, names, from);
  addMooringColumns(table, names, from);
  return table.take();
}

}  // namespace shipmotion
