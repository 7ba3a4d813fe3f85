#include "src/output/results_writer.h"

#include "src/scenario/timeseries_sources.h"

namespace shipmotion {

namespace {

std::vector<double> valuesOf(const std::vector<TimeSeriesColumn>& columns, const OutputRow& row) {
  std::vector<double> values;
  values.reserve(columns.size());
  for (const TimeSeriesColumn& column : columns) values.push_back(column.value(row));
  return values;
}

std::vector<std::string> namesOf(const std::vector<TimeSeriesColumn>& columns) {
  std::vector<std::string> names;
  names.reserve(columns.size());
  for (const TimeSeriesColumn& column : columns) names.push_back(column.name);
  return names;
}

}  // namespace

std::vector<std::string> timeSeriesColumns(const ScenarioModel& model) {
  return namesOf(makeTimeSeriesColumns(model));
}

std::vector<double> timeSeriesValues(const ScenarioModel& model, const OutputRow& row) {
  return valuesOf(makeTimeSeriesColumns(model), row);
}

CsvTable makeTimeSeriesTable(const ScenarioModel& model, const std::vector<OutputRow>& rows) {
  const std::vector<TimeSeriesColumn> columns = makeTimeSeriesColumns(model);
  CsvTable table(namesOf(columns));
  for (const OutputRow& row : rows) table.addRow(valuesOf(columns, row));
  return table;
}

TimeSeriesWriter::TimeSeriesWriter(const ScenarioModel& model, const std::string& path)
    : columns_(makeTimeSeriesColumns(model)), file_(path) {
  file_.write(csvLine(namesOf(columns_)));
}

void TimeSeriesWriter::addRow(const OutputRow& row) {
  file_.write(csvLine(valuesOf(columns_, row)));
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
