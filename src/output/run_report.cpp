#include "src/output/run_report.h"

#include <string>

#include "src/core/conventions.h"
#include "src/output/motion_plots.h"

namespace shipmotion {

namespace {

ReportSection resultSection(const RunRecord& run) {
  const SimulationResult& result = run.result;
  // no wall time: identical runs give identical reports (timing is in summary.json run_info)
  std::string text =
      "Simulated " + formatNumber(result.rows.empty() ? 0.0 : result.rows.back().time) + " s of " +
      formatNumber(run.scenario.simulation.duration) + " s (" + std::to_string(result.steps) +
      " integrator steps, " + run.model.options.integrator + ").";
  if (result.stop_reason != StopReason::kCompleted)
    text += " The run stopped early: " + result.stop_message + ".";
  std::vector<ReportBlock> blocks = {ReportText{text, false}};
  for (const std::string& w : run.model.warnings) blocks.push_back(ReportText{"Note: " + w, false});
  return {"Result", blocks};
}

ReportSection scenarioSection(const RunRecord& run) {
  const Scenario& scenario = run.scenario;
  const ScenarioModel& model = run.model;
  ReportKeyValues vessel;
  vessel.rows = {{"scenario file", scenario.file},
                 {"description", scenario.description},
                 {"hull", model.vessel.mesh->source},
                 {"lightship mass (kg)", formatNumber(scenario.vessel.mass)},
                 {"lightship KG (m)", formatNumber(scenario.vessel.centre_of_gravity.z())},
                 {"roll damping from the damping ratio (N m s/rad)",
                  formatNumber(model.roll_damping_from_ratio)},
                 {"duration (s)", formatNumber(scenario.simulation.duration)},
                 {"integrator",
                  model.options.integrator + ", accuracy " + formatNumber(model.options.accuracy)}};
  ReportTable cargo{{"name", "mass (kg)", "x (m)", "y (m)", "z (m)", "load at (s)", "hand-over (s)",
                     "unload at (s)"},
                    {}};
  for (const CargoSpec& c : scenario.cargo)
    cargo.rows.push_back({c.name, formatNumber(c.mass), formatNumber(c.centre_of_gravity.x()),
                          formatNumber(c.centre_of_gravity.y()),
                          formatNumber(c.centre_of_gravity.z()), formatNumber(c.load.time),
                          formatNumber(c.load.duration),
                          c.unload ? formatNumber(c.unload->time) : "-"});
  std::vector<ReportBlock> blocks = {vessel};
  if (!cargo.rows.empty()) blocks.push_back(cargo);
  if (!scenario.loads.empty()) {
    ReportTable loads{{"load", "value (as written)"}, {}};
    for (const LoadSpec& l : scenario.loads) loads.rows.push_back({l.name, l.value_input});
    blocks.push_back(loads);
  }
  return {"Scenario", blocks};
}

ReportSection loadingSection(const StaticConditions& conditions) {
  std::vector<ReportBlock> blocks = {makeLoadingTable(conditions), makeGzPlot(conditions)};
  if (!conditions.after_error.empty())
    blocks.push_back(
        ReportText{"No equilibrium with all cargo on board: " + conditions.after_error, false});
  return {"Loading condition", blocks};
}

// one series of a row quantity against time
template <typename Get>
PlotSeries rowSeries(const std::vector<OutputRow>& rows, const std::string& name, Get get) {
  PlotSeries s{name, {}, {}};
  for (const OutputRow& r : rows) {
    s.x.push_back(r.time);
    s.y.push_back(get(r));
  }
  return s;
}

// motions, drafts, GM, mass and hook load against time
ReportSection historySection(const RunRecord& run) {
  const std::vector<OutputRow>& rows = run.result.rows;
  const double g = run.scenario.environment.gravity;
  ReportPlot drafts{"Drafts",
                    "time (s)",
                    "draft (m)",
                    {rowSeries(rows, "midship", [](const OutputRow& r) { return r.draft_mid; }),
                     rowSeries(rows, "forward", [](const OutputRow& r) { return r.draft_fwd; }),
                     rowSeries(rows, "aft", [](const OutputRow& r) { return r.draft_aft; })}};
  ReportPlot gm{"Metacentric height",
                "time (s)",
                "GM (m)",
                {rowSeries(rows, "GM_T solid", [](const OutputRow& r) { return r.GM_T; }),
                 rowSeries(rows, "GM_T fluid",
                           [](const OutputRow& r) { return r.GM_T - r.free_surface_correction; })}};
  ReportPlot mass{
      "Mass on board and crane hook load",
      "time (s)",
      "t",
      {rowSeries(rows, "vessel mass", [](const OutputRow& r) { return r.mass.mass / 1000.0; }),
       rowSeries(rows, "hook load / g",
                 [&](const OutputRow& r) { return r.hook_load / g / 1000.0; })}};
  std::vector<ReportBlock> blocks = makeMotionPlots(run);
  blocks.insert(blocks.end(), {drafts, gm, mass});
  return {"Time histories", blocks};
}

ReportSection comparisonSection(const ComparisonResult& comparison) {
  ReportTable errors{
      {"model", "channel", "window", "t (s)", "max |model - sim|", "RMS", "max |sim|"}, {}};
  for (const ErrorMetric& m : comparison.metrics)
    errors.rows.push_back(
        {m.model, m.channel, m.window, formatNumber(m.t_start) + " - " + formatNumber(m.t_end),
         formatNumber(m.max_abs), formatNumber(m.rms), formatNumber(m.sim_max_abs)});
  std::vector<ReportBlock> blocks = {
      ReportText{"Motions relative to the equilibrium at t = 0; errors in deg (roll, "
                 "pitch) and m (heave).",
                 false},
      errors, ReportText{comparison.validity, false}};
  for (const ModelRun& run : comparison.models) {
    blocks.push_back(ReportText{run.validity, false});
    if (!run.error.empty())
      blocks.push_back(ReportText{run.label + " could not be run: " + run.error, false});
  }
  return {"Comparison with the analytical models", blocks};
}

}  // namespace

std::vector<ReportSection> makeRunReport(const RunRecord& run) {
  std::vector<ReportSection> sections = {resultSection(run), scenarioSection(run),
                                         loadingSection(run.conditions), historySection(run)};
  if (run.comparison) sections.push_back(comparisonSection(*run.comparison));
  ReportTable event_table{{"time (s)", "event"}, {}};
  for (const PlanEvent& e : listPlanEvents(*run.model.plan))
    event_table.rows.push_back({formatNumber(e.time), e.what});
  if (!event_table.rows.empty()) sections.push_back({"Events", {event_table}});
  return sections;
}

}  // namespace shipmotion
