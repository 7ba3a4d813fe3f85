#include "src/output/static_conditions.h"

#include <algorithm>
#include <exception>

#include "src/core/conventions.h"
#include "src/output/report_format.h"
#include "src/output/results_writer.h"
#include "src/scenario/scenario_model.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion {

namespace {

// an unstable condition (GM_T < 0): its warning, and angle_of_loll_deg [starboard, port]
// (null where GZ does not return to zero within 90 deg) in its JSON block
void addAngleOfLoll(const HullMesh& mesh, const MassProperties& loading,
                    const HydrostaticTable& table, double rho, double g, const std::string& when,
                    Json* json, std::vector<std::string>* warnings, AngleOfLoll* loll_out) {
  AngleOfLoll& loll = *loll_out;
  const std::vector<std::string> found =
      checkInitialStability(mesh, loading, table, rho, g, when, &loll);
  warnings->insert(warnings->end(), found.begin(), found.end());
  if (!(table.GM_T < 0.0)) return;
  Json angles = Json::array();
  angles.push_back(loll.found_starboard ? Json(radToDeg(loll.starboard)) : Json());
  angles.push_back(loll.found_port ? Json(radToDeg(loll.port)) : Json());
  (*json)["angle_of_loll_deg"] = angles;
}

}  // namespace

StaticConditions computeStaticConditions(const Scenario& scenario, const HullMesh& mesh,
                                         const CargoPlan& plan, const MassProperties& lightship) {
  const double rho = scenario.environment.water_density;
  const double g = scenario.environment.gravity;
  StaticConditions out;
  const MassProperties before = calcSupportedLoading(plan, lightship, 0.0, 0.0);
  try {
    out.before = computeHydrostaticTable(mesh, before, rho, g, plan.calcFreeSurfaceMoment(0.0));
    out.before_curve = calcGzCurve(mesh, before, rho, g);
  } catch (const std::exception& error) {
    throw ScenarioError(scenario.file + ": the loading condition at t = 0: " + error.what());
  }
  out.after_loading = calcAllOnBoardLoading(plan, lightship, &out.after_time);
  double t_tanks = out.after_time;
  for (const BallastTransfer& transfer : plan.getTransfers())
    t_tanks = std::max(t_tanks, transfer.end());
  try {
    out.after = computeHydrostaticTable(mesh, out.after_loading, rho, g,
                                        plan.calcFreeSurfaceMoment(t_tanks));
    out.after_curve = calcGzCurve(mesh, out.after_loading, rho, g);
  } catch (const std::exception& error) {
    out.after_error = error.what();
  }
  // time_s first, then the condition's hydrostatics
  Json before_json = Json::object();
  before_json["time_s"] = 0.0;
  before_json.update(hydrostaticTableToJson(out.before, before, out.before_curve));
  addAngleOfLoll(mesh, before, out.before, rho, g, "at t = 0", &before_json, &out.warnings,
                 &out.before_loll);
  Json after_json = Json::object();
  after_json["time_s"] = std::max(out.after_time, t_tanks);
  if (out.after_error.empty()) {
    after_json.update(hydrostaticTableToJson(out.after, out.after_loading, out.after_curve));
    addAngleOfLoll(mesh, out.after_loading, out.after, rho, g, "with all cargo on board",
                   &after_json, &out.warnings, &out.after_loll);
  } else {
    after_json["error"] = out.after_error;
  }
  after_json["note"] =
      "every cargo item on board (unloads ignored), tank water after the last transfer";
  out.json = Json::object();
  out.json["before_loading"] = before_json;
  out.json["after_loading"] = after_json;
  return out;
}

ReportPlot makeGzPlot(const StaticConditions& conditions) {
  ReportPlot plot{"Righting lever (GZ) at constant displacement", "heel (deg)", "GZ (m)", {}};
  PlotSeries before{"t = 0", {}, {}};
  for (const GzPoint& p : conditions.before_curve) {
    before.x.push_back(radToDeg(p.heel));
    before.y.push_back(p.GZ);
  }
  plot.series.push_back(before);
  if (!conditions.after_curve.empty()) {
    PlotSeries after{"all cargo on board", {}, {}};
    for (const GzPoint& p : conditions.after_curve) {
      after.x.push_back(radToDeg(p.heel));
      after.y.push_back(p.GZ);
    }
    plot.series.push_back(after);
  }
  return plot;
}

ReportTable makeLoadingTable(const StaticConditions& conditions) {
  ReportTable table{{"quantity (unit)", "t = 0", "all cargo on board"}, {}};
  using Format = std::string (*)(double);
  const auto row = [&](const std::string& name, double before, double after, Format format) {
    table.rows.push_back(
        {name, format(before), conditions.after_error.empty() ? format(after) : "-"});
  };
  const HydrostaticTable& b = conditions.before;
  const HydrostaticTable& a = conditions.after;
  row("displacement (t)", b.displacement / 1000.0, a.displacement / 1000.0, formatMassTonnes);
  row("draft at midship (m)", b.draft_mid, a.draft_mid, formatLength);
  row("heel (deg)", radToDeg(b.heel), radToDeg(a.heel), formatAngle);
  row("trim (deg)", radToDeg(b.trim), radToDeg(a.trim), formatAngle);
  row("KG (m)", b.KG, a.KG, formatLength);
  row("KB (m)", b.KB, a.KB, formatLength);
  row("BM_T (m)", b.BM_T, a.BM_T, formatLength);
  row("GM_T solid (m)", b.GM_T, a.GM_T, formatLength);
  row("GM_T fluid (m)", b.GM_T_fluid, a.GM_T_fluid, formatLength);
  row("GM_L (m)", b.GM_L, a.GM_L, formatLength);
  const auto loll = [](const AngleOfLoll& l) {
    if (!l.found_starboard && !l.found_port) return std::string("-");
    const auto one = [](bool found, double heel) {
      return found ? formatAngle(radToDeg(heel)) : std::string("none");
    };
    return one(l.found_starboard, l.starboard) + " / " + one(l.found_port, l.port);
  };
  // only for an unstable condition (GM_T < 0)
  if (b.GM_T < 0.0 || (conditions.after_error.empty() && a.GM_T < 0.0))
    table.rows.push_back({"angle of loll, starboard / port (deg)", loll(conditions.before_loll),
                          conditions.after_error.empty() ? loll(conditions.after_loll) : "-"});
  row("TPC (t/cm)", b.TPC, a.TPC, formatSignificant);
  row("MCT1cm (t m/cm)", b.MCT1cm, a.MCT1cm, formatSignificant);
  return table;
}

}  // namespace shipmotion
