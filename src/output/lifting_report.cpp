#include "src/output/lifting_report.h"

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "src/output/report_format.h"
#include "src/output/results_writer.h"
#include "src/scenario/lift_model.h"
#include "src/scenario/yaml_input.h"
#include "src/simulation/row_motion.h"

namespace shipmotion {

std::vector<LiftingCriteria> evaluateScenarioLifts(const Scenario& scenario, const HullMesh& mesh,
                                                   const CargoPlan& plan,
                                                   const MassProperties& lightship) {
  std::vector<LiftingCriteria> out;
  const std::shared_ptr<const LiftPlan> lifts = buildLiftPlan(scenario);
  if (!lifts) return out;
  const double rho = scenario.environment.water_density, g = scenario.environment.gravity;
  for (const LiftingCase& c : buildLiftingCases(*lifts, plan, lightship)) {
    try {
      out.push_back(evaluateLiftingCriteria(mesh, c, rho, g));
    } catch (const std::exception& e) {
      const std::string file = scenario.file.empty() ? "<scenario>" : scenario.file;
      throw ScenarioError(file + ": the lift of '" + c.name + "' at t = " + formatTime(c.time) +
                          " s has no floating equilibrium for the lifting criteria: " + e.what());
    }
  }
  return out;
}

Json makeLiftingJson(const std::vector<LiftingCriteria>& lifts) {
  Json out = Json::array();
  for (const LiftingCriteria& c : lifts) {
    Json item = Json::object();
    item["item"] = c.name;
    item["time_s"] = c.time;
    item["heel_deg"] = radToDeg(c.heel);
    item["trim_deg"] = radToDeg(c.trim);
    item["residual_freeboard_m"] = c.residual_freeboard;
    item["residual_area_m_rad"] = c.residual_area;
    item["heel_after_drop_deg"] = radToDeg(c.heel_after_drop);
    item["roll_back_deg"] = radToDeg(c.roll_back);
    item["area_A1_m_rad"] = c.area_A1;
    item["area_A2_m_rad"] = c.area_A2;
    item["pass"] = c.pass();
    item["criteria"] = stabilityCriteriaToJson(c.criteria);
    out.push_back(item);
  }
  return out;
}

namespace {

PlotSeries series(const std::vector<OutputRow>& rows, const std::string& name,
                  const std::function<double(const OutputRow&)>& get) {
  PlotSeries s{name, {}, {}};
  for (const OutputRow& r : rows) {
    s.x.push_back(r.time);
    s.y.push_back(get(r));
  }
  return s;
}

ReportTable criteriaTable(const std::vector<LiftingCriteria>& lifts) {
  ReportTable table{{"item", "at (s)", "criterion", "value", "required", "holds"}, {}};
  for (const LiftingCriteria& c : lifts) {
    for (size_t i = 0; i < c.criteria.size(); ++i) {
      const StabilityCriterion& s = c.criteria[i];
      const bool at_most = i == 0 || i == 3;  // the heels are upper limits
      table.rows.push_back({c.name, formatTime(c.time), s.name, formatSignificant(s.value),
                            std::string(at_most ? "<= " : ">= ") + formatSignificant(s.required),
                            s.pass ? "yes" : "NO"});
    }
  }
  return table;
}

}  // namespace

std::optional<ReportSection> makeLiftingSection(const RunRecord& run) {
  const auto& lifts = run.model.vessel.lifts;
  if (!lifts || lifts->lifts.empty()) return std::nullopt;
  const std::vector<OutputRow>& rows = run.result.rows;
  ReportPlot heel{
      "Heel and trim during the lift",
      "time (s)",
      "angle (deg)",
      {series(rows, "heel", [](const OutputRow& r) { return radToDeg(r.eta[kRoll]); }),
       series(rows, "trim", [](const OutputRow& r) { return radToDeg(r.eta[kPitch]); })}};
  ReportPlot swing{"Swing of the loads (wire from the vertical)", "time (s)", "swing (deg)", {}};
  ReportPlot tension{"Wire tension", "time (s)", "tension (kN)", {}};
  for (size_t i = 0; i < lifts->lifts.size(); ++i) {
    const std::string& name = lifts->lifts[i].name;
    const auto wire = [i](const OutputRow& r) {
      return i < r.wires.size() ? r.wires[i] : WireReading();
    };
    swing.series.push_back(
        series(rows, name, [&](const OutputRow& r) { return radToDeg(wire(r).swing); }));
    tension.series.push_back(
        series(rows, name, [&](const OutputRow& r) { return wire(r).tension / 1000.0; }));
  }
  std::vector<ReportBlock> blocks = {heel, swing, tension};
  const auto& lines = run.model.vessel.mooring_lines;
  if (!lines.empty()) {  // the lines that hold the vessel at the quay while it lifts
    ReportPlot moorings{"Mooring line tensions", "time (s)", "tension (kN)", {}};
    for (const auto& line : lines) {
      moorings.series.push_back(series(rows, line->name(), [&](const OutputRow& r) {
        return line->calcReading(rowMotion(r)).tension / 1000.0;
      }));
    }
    ReportPlot offset{
        "Surge, sway and yaw at the quay",
        "time (s)",
        "offset (m), yaw (deg)",
        {series(rows, "surge (m)", [](const OutputRow& r) { return r.eta[kSurge]; }),
         series(rows, "sway (m)", [](const OutputRow& r) { return r.eta[kSway]; }),
         series(rows, "yaw (deg)", [](const OutputRow& r) { return radToDeg(r.eta[kYaw]); })}};
    blocks.push_back(moorings);
    blocks.push_back(offset);
  }
  std::vector<LiftingCriteria> criteria;
  try {
    criteria = evaluateScenarioLifts(run.scenario, *run.model.vessel.mesh, *run.model.plan,
                                     run.model.vessel.lightship);
  } catch (const std::exception& e) {
    blocks.push_back(ReportText{std::string("No lifting criteria: ") + e.what(), false});
  }
  if (!criteria.empty()) {
    blocks.push_back(ReportText{
        "IMO 2008 IS Code Part B 2.9 (lifting), quasi-static: the load's weight at the boom "
        "tip at the most unfavourable instant of its lift, with the tank water as this run "
        "had it (the transfers and any controller's pumping); limits as in the README.",
        false});
    blocks.push_back(criteriaTable(criteria));
  }
  return ReportSection{"Lifting", blocks};
}

}  // namespace shipmotion
