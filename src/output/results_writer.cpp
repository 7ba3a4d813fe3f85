#include "src/output/results_writer.h"

#include <cctype>

#include "src/output/row_motion.h"

namespace shipmotion {

namespace {

// an item name as part of a column name: letters, digits and '_' only
std::string columnWord(const std::string& name) {
  std::string word;
  for (char c : name) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    word += plain ? c : '_';
  }
  return word;
}

}  // namespace

std::vector<std::string> timeSeriesColumns(const ScenarioModel& model) {
  std::vector<std::string> columns = {"time_s",
                                      "x_m",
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
  if (model.vessel.cargo) {
    for (const CargoItem& item : model.vessel.cargo->getItems())
      columns.push_back("on_board_" + columnWord(item.name));
  }
  for (const LoadChannel& channel : model.load_channels) columns.push_back(channel.column);
  if (model.waves) columns.push_back("wave_elevation_m");
  for (const BallastTank& tank : model.plan->getTanks())
    columns.push_back("tank_" + columnWord(tank.name) + "_m3");
  if (model.vessel.control) {
    for (const ControllerDefinition& c : model.vessel.control->getControllers()) {
      for (const char* suffix : {"_measured", "_setpoint", "_command", "_saturated"})
        columns.push_back(columnWord(c.name) + suffix);
    }
  }
  if (model.vessel.lifts) {  // issue 12: lifts on wires, then the ship's cranes
    for (const SuspendedLoad& lift : model.vessel.lifts->lifts) {
      const std::string item = columnWord(lift.name);
      for (const char* column :
           {"_wire_tension_N", "_swing_deg", "_offset_x_m", "_offset_y_m", "_wire_slack"})
        columns.push_back(item + column);
    }
    for (const ShipCrane& crane : model.vessel.lifts->cranes) {
      for (const char* column : {"_tip_x_m", "_tip_y_m", "_tip_z_m"})
        columns.push_back(columnWord(crane.name) + column);
    }
    if (!model.vessel.lifts->lifts.empty()) columns.push_back("hanging_load_kg");
  }
  for (const auto& line : model.vessel.mooring_lines) {  // issue 12: moorings, then fenders
    columns.push_back(columnWord(line->name()) + "_tension_N");
    columns.push_back(columnWord(line->name()) + "_slack");
  }
  for (const auto& fender : model.vessel.fenders)
    columns.push_back(columnWord(fender->name()) + "_force_N");
  return columns;
}

std::vector<double> timeSeriesValues(const ScenarioModel& model, const OutputRow& row) {
  std::vector<double> values;
  values.push_back(row.time);
  for (int i = 0; i < 3; ++i) values.push_back(row.eta[i]);
  for (int i = 3; i < 6; ++i) values.push_back(radToDeg(row.eta[i]));
  for (int i = 0; i < 3; ++i) values.push_back(row.nu[i]);
  for (int i = 3; i < 6; ++i) values.push_back(radToDeg(row.nu[i]));
  values.push_back(row.mass.mass);
  for (int i = 0; i < 3; ++i) values.push_back(row.mass.p_BG[i]);
  for (int i = 0; i < 3; ++i) values.push_back(row.mass.I_G_B(i, i));
  values.insert(values.end(),
                {row.draft_mid, row.draft_fwd, row.draft_aft, row.GM_T, row.GM_L,
                 row.GM_T - row.free_surface_correction, row.free_surface_correction,
                 row.submerged_volume, row.hook_load, static_cast<double>(row.items_on_board)});
  if (model.vessel.cargo) {
    for (const CargoItem& item : model.vessel.cargo->getItems())
      values.push_back(CargoPlan::isAttached(item, row.time) ? 1.0 : 0.0);
  }
  for (const LoadChannel& channel : model.load_channels)
    values.push_back(channel.value->value(row.time));
  if (model.waves) values.push_back(model.waves->calcElevation(row.eta[0], row.eta[1], row.time));
  for (int i = 0; i < static_cast<int>(model.plan->getTanks().size()); ++i)
    values.push_back(model.plan->getTankVolume(i, row.time));
  if (model.vessel.control) values.insert(values.end(), row.control.begin(), row.control.end());
  if (model.vessel.lifts) {
    const auto& lifts = model.vessel.lifts->lifts;
    for (size_t i = 0; i < lifts.size(); ++i) {
      const WireReading wire = i < row.wires.size() ? row.wires[i] : WireReading();
      values.insert(values.end(), {wire.tension, radToDeg(wire.swing), wire.offsetX(),
                                   wire.offsetY(), wire.slack ? 1.0 : 0.0});
    }
    for (const ShipCrane& crane : model.vessel.lifts->cranes) {
      const Vector3 tip = crane.calcTip(row.time);
      values.insert(values.end(), {tip.x(), tip.y(), tip.z()});
    }
    if (!lifts.empty()) values.push_back(row.hanging_mass);
  }
  if (!model.vessel.mooring_lines.empty() || !model.vessel.fenders.empty()) {
    const HullMotion hull = rowMotion(row);
    for (const auto& line : model.vessel.mooring_lines) {
      const MooringReading reading = line->calcReading(hull);
      values.insert(values.end(), {reading.tension, reading.slack ? 1.0 : 0.0});
    }
    for (const auto& fender : model.vessel.fenders)
      values.push_back(fender->calcReading(hull).normal_force);
  }
  return values;
}

CsvTable makeTimeSeriesTable(const ScenarioModel& model, const std::vector<OutputRow>& rows) {
  CsvTable table(timeSeriesColumns(model));
  for (const OutputRow& row : rows) table.addRow(timeSeriesValues(model, row));
  return table;
}

TimeSeriesWriter::TimeSeriesWriter(const ScenarioModel& model, const std::string& path)
    : model_(model), file_(path) {
  file_.write(csvLine(timeSeriesColumns(model)));
}

void TimeSeriesWriter::addRow(const OutputRow& row) {
  file_.write(csvLine(timeSeriesValues(model_, row)));
  ++row_count_;
}

std::vector<double> gzCurveHeels() {
  std::vector<double> heels;
  for (int deg = 0; deg <= 80; ++deg) heels.push_back(degToRad(deg));
  return heels;
}

std::vector<GzPoint> calcGzCurve(const HullMesh& mesh, const MassProperties& loading, double rho,
                                 double g) {
  return computeGzCurve(mesh, loading.mass, loading.p_BG, gzCurveHeels(), rho, g, true);
}

JsonValue hydrostaticTableToJson(const HydrostaticTable& table, const MassProperties& loading,
                                 const std::vector<GzPoint>& curve) {
  JsonValue out = JsonValue::object();
  out.set("mass_kg", loading.mass)
      .set("xg_m", loading.p_BG.x())
      .set("yg_m", loading.p_BG.y())
      .set("zg_m", loading.p_BG.z())
      .set("displacement_m3", table.volume)
      .set("displacement_t", table.displacement / 1000.0)
      .set("draft_m", table.draft_mid)
      .set("draft_fwd_m", table.draft_fp)
      .set("draft_aft_m", table.draft_ap)
      .set("trim_by_bow_m", table.trim_by_bow)
      .set("heel_deg", radToDeg(table.heel))
      .set("trim_deg", radToDeg(table.trim))
      .set("kb_m", table.KB)
      .set("bm_t_m", table.BM_T)
      .set("bm_l_m", table.BM_L)
      .set("km_t_m", table.KM_T)
      .set("km_l_m", table.KM_L)
      .set("kg_m", table.KG)
      .set("gm_t_m", table.GM_T)
      .set("gm_l_m", table.GM_L)
      .set("gm_t_fluid_m", table.GM_T_fluid)
      .set("tpc_t_cm", table.TPC)
      .set("mct1cm_t_m_cm", table.MCT1cm)
      .set("waterplane_area_m2", table.waterplane_area)
      .set("lcf_m", table.LCF)
      .set("lcb_m", table.LCB)
      .set("wetted_area_m2", table.wetted_area)
      .set("c33_N_m", table.C33)
      .set("c44_N_m_rad", table.C44)
      .set("c55_N_m_rad", table.C55);
  if (!curve.empty()) {
    double max_gz = curve.front().GZ, max_heel = curve.front().heel;
    for (const GzPoint& point : curve) {
      if (point.GZ > max_gz) {
        max_gz = point.GZ;
        max_heel = point.heel;
      }
    }
    out.set("gz_max_m", max_gz).set("gz_max_heel_deg", radToDeg(max_heel));
    JsonValue criteria = JsonValue::array();
    for (const StabilityCriterion& c : evaluateImoIntactStability(curve, table.GM_T_fluid)) {
      JsonValue item = JsonValue::object();
      item.set("name", c.name)
          .set("value", c.value)
          .set("required", c.required)
          .set("pass", c.pass);
      criteria.push(item);
    }
    out.set("imo_criteria", criteria);
  }
  return out;
}

}  // namespace shipmotion
