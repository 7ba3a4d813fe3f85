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
    : columns_(makeTimeSeriesColumns(model)),
      values_(columns_.size()),
      writer_(
          std::make_unique<CsvNumberWriter>(path, csvLine(namesOf(columns_)), columns_.size())) {}

void TimeSeriesWriter::addRow(const OutputRow& row) {
  for (size_t i = 0; i < columns_.size(); ++i) values_[i] = columns_[i].value(row);
  writer_->add(values_);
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

Json hydrostaticTableToJson(const HydrostaticTable& table, const MassProperties& loading,
                            const std::vector<GzPoint>& curve) {
  Json out = Json::object();
  out["mass_kg"] = loading.mass;
  out["xg_m"] = loading.p_BG.x();
  out["yg_m"] = loading.p_BG.y();
  out["zg_m"] = loading.p_BG.z();
  out["displacement_m3"] = table.volume;
  out["displacement_t"] = table.displacement / 1000.0;
  out["draft_m"] = table.draft_mid;
  out["draft_fwd_m"] = table.draft_fp;
  out["draft_aft_m"] = table.draft_ap;
  out["trim_by_bow_m"] = table.trim_by_bow;
  out["heel_deg"] = radToDeg(table.heel);
  out["trim_deg"] = radToDeg(table.trim);
  out["kb_m"] = table.KB;
  out["bm_t_m"] = table.BM_T;
  out["bm_l_m"] = table.BM_L;
  out["km_t_m"] = table.KM_T;
  out["km_l_m"] = table.KM_L;
  out["kg_m"] = table.KG;
  out["gm_t_m"] = table.GM_T;
  out["gm_l_m"] = table.GM_L;
  out["gm_t_fluid_m"] = table.GM_T_fluid;
  out["tpc_t_cm"] = table.TPC;
  out["mct1cm_t_m_cm"] = table.MCT1cm;
  out["waterplane_area_m2"] = table.waterplane_area;
  out["lcf_m"] = table.LCF;
  out["lcb_m"] = table.LCB;
  out["wetted_area_m2"] = table.wetted_area;
  out["c33_N_m"] = table.C33;
  out["c44_N_m_rad"] = table.C44;
  out["c55_N_m_rad"] = table.C55;
  if (!curve.empty()) {
    double max_gz = curve.front().GZ, max_heel = curve.front().heel;
    for (const GzPoint& point : curve) {
      if (point.GZ > max_gz) {
        max_gz = point.GZ;
        max_heel = point.heel;
      }
    }
    out["gz_max_m"] = max_gz;
    out["gz_max_heel_deg"] = radToDeg(max_heel);
    out["imo_criteria"] =
        stabilityCriteriaToJson(evaluateImoIntactStability(curve, table.GM_T_fluid));
  }
  return out;
}

Json stabilityCriteriaToJson(const std::vector<StabilityCriterion>& criteria) {
  Json out = Json::array();
  for (const StabilityCriterion& c : criteria) {
    Json item = Json::object();
    item["name"] = c.name;
    item["value"] = c.value;
    item["required"] = c.required;
    item["pass"] = c.pass;
    out.push_back(item);
  }
  return out;
}

}  // namespace shipmotion
