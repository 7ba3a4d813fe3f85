#include "src/output/run_report.h"

#include <cmath>
#include <string>

#include "src/core/conventions.h"
#include "src/core/json.h"
#include "src/core/output_files.h"
#include "src/output/lifting_report.h"
#include "src/output/motion_plots.h"
#include "src/output/report_format.h"
#include "src/output/run_report_summary.h"

namespace shipmotion {

namespace {

// a time function echoed as written (its one-line JSON) as a reader writes it: ", " and ": "
// between items, whole numbers without a fraction ({"type": "ramp", "start": 20, ...})
std::string readableInput(const Json& value) {
  if (value.is_object() || value.is_array()) {
    std::string out = value.is_object() ? "{" : "[";
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (it != value.begin()) out += ", ";
      if (value.is_object()) out += dumpJsonLine(it.key()) + ": ";
      out += readableInput(*it);
    }
    return out + (value.is_object() ? "}" : "]");
  }
  if (value.is_number_float()) {
    const double x = value.get<double>();
    if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 1e15)
      return std::to_string(static_cast<long long>(x));
    return formatCsvNumber(x);
  }
  return dumpJsonLine(value);
}

ReportSection resultSection(const RunRecord& run) {
  const SimulationResult& result = run.result;
  // no wall time: identical runs give identical reports (timing is in summary.json run_info)
  std::string text =
      "Simulated " + formatTime(result.rows.empty() ? 0.0 : result.rows.back().time) + " s of " +
      formatTime(run.scenario.simulation.duration) + " s (" + std::to_string(result.steps) +
      " integrator steps, " + run.model.options.integrator + ").";
  if (result.stop_reason != StopReason::kCompleted)
    text += " The run stopped early: " + result.stop_message + ".";
  std::vector<ReportBlock> blocks = {
      ReportText{
          "<span class=\"summary\">" + escapeHtml(describeRun(collectRunFacts(run))) + "</span>",
          true},
      ReportText{text, false}};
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
                 {"lightship mass (t)", formatMassTonnes(scenario.vessel.mass / 1000.0)},
                 {"lightship KG (m)", formatLength(scenario.vessel.centre_of_gravity.z())},
                 {"roll damping from the damping ratio (N m s/rad)",
                  formatSignificant(model.roll_damping_from_ratio)},
                 {"duration (s)", formatTime(scenario.simulation.duration)},
                 {"integrator", model.options.integrator + ", accuracy " +
                                    formatSignificant(model.options.accuracy)}};
  ReportTable cargo{{"name", "mass (t)", "x (m)", "y (m)", "z (m)", "load at (s)", "hand-over (s)",
                     "unload at (s)"},
                    {}};
  for (const CargoSpec& c : scenario.cargo)
    cargo.rows.push_back(
        {c.name, formatMassTonnes(c.mass / 1000.0), formatLength(c.centre_of_gravity.x()),
         formatLength(c.centre_of_gravity.y()), formatLength(c.centre_of_gravity.z()),
         formatTime(c.load.time), formatTime(c.load.duration),
         c.unload ? formatTime(c.unload->time) : "-"});
  std::vector<ReportBlock> blocks = {vessel};
  if (!cargo.rows.empty()) blocks.push_back(cargo);
  if (!scenario.loads.empty()) {
    ReportTable loads{{"load", "value (as written)"}, {}};
    for (const LoadSpec& l : scenario.loads)
      loads.rows.push_back({l.name, readableInput(Json::parse(l.value_input))});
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
  s.x.reserve(rows.size());
  s.y.reserve(rows.size());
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
      "mass (t)",
      {rowSeries(rows, "vessel mass", [](const OutputRow& r) { return r.mass.mass / 1000.0; }),
       rowSeries(rows, "hook load / g (t)",
                 [&](const OutputRow& r) { return r.hook_load / g / 1000.0; })}};
  std::vector<ReportBlock> blocks = makeMotionPlots(run);
  blocks.insert(blocks.end(), {drafts, gm, mass});
  return {"Time histories", blocks};
}

// the run a metric is measured against, as the table names it
const char* againstLabel(const std::string& against) {
  if (against == "uncontrolled_run") return "run without control";
  if (against == "controlled_run") return "run with control";
  return "simulation (model C)";
}

ReportSection comparisonSection(const ComparisonResult& comparison) {
  ReportTable errors{{"model", "compared with", "channel (unit)", "window", "t (s)",
                      "max |model - run| (deg or m)", "RMS (deg or m)", "max |run| (deg or m)"},
                     {}};
  // with controllers: the open-loop models against the run without control, which they
  // model, the closed loop against the run with control (the frequency-domain model, open
  // loop in waves, stays against the run as written)
  std::vector<ErrorMetric> metrics;
  for (const ErrorMetric& m : comparison.metrics) {
    if (!comparison.control || m.model == "frequency_domain") metrics.push_back(m);
  }
  if (comparison.control)
    metrics.insert(metrics.end(), comparison.control->metrics.begin(),
                   comparison.control->metrics.end());
  for (const ErrorMetric& m : metrics) {
    // roll and pitch in deg, heave in m: the channel's name ends with its unit
    const bool metres =
        m.channel.size() > 2 && m.channel.compare(m.channel.size() - 2, 2, "_m") == 0;
    const auto value = [&](double v) { return metres ? formatLength(v) : formatAngle(v); };
    errors.rows.push_back({m.model, againstLabel(m.against), m.channel, m.window,
                           formatTime(m.t_start) + " - " + formatTime(m.t_end), value(m.max_abs),
                           value(m.rms), value(m.sim_max_abs)});
  }
  std::vector<ReportBlock> blocks = {
      ReportText{"Motions relative to the equilibrium at t = 0; errors in deg (roll_deg, "
                 "pitch_deg) and m (heave_m).",
                 false},
      errors, ReportText{comparison.validity, false}};
  for (const ModelRun& run : comparison.models) {
    blocks.push_back(ReportText{run.validity, false});
    if (!run.error.empty())
      blocks.push_back(ReportText{run.label + " could not be run: " + run.error, false});
  }
  return {"Comparison with the analytical models", blocks};
}

// a signal's value in its unit (the column's name ends with it)
std::string formatSignal(const std::string& signal, double value) {
  const bool angle = signal.size() > 4 && signal.compare(signal.size() - 4, 4, "_deg") == 0;
  return angle ? formatAngle(value) : formatSignificant(value);
}

// the run with every controller off beside the controlled one: a row per controller and run
ReportSection controlSection(const ControlComparison& control) {
  ReportTable table{{"controller", "signal", "run", "max |signal| (at t, s)", "final",
                     "max pump flow (m^3/s)", "water moved (m^3)", "time outside the band (s)"},
                    {}};
  std::string bands;
  for (const ControlFigures& f : control.figures) {
    const auto row = [&](const char* run, const ControlRunFigures& r) {
      table.rows.push_back(
          {f.controller, f.signal, run,
           formatSignal(f.signal, r.peak.value) + " (" + formatTime(r.peak.time) + ")",
           formatSignal(f.signal, r.final_value), f.pump ? formatSignificant(r.max_flow) : "-",
           f.pump ? formatSignificant(r.water_moved) : "-", formatTime(r.time_outside)});
    };
    row("with control", f.controlled);
    row("without control", f.uncontrolled);
    bands += (bands.empty() ? "" : "; ") + f.controller + ": |" + f.signal + " - setpoint| > " +
             formatSignal(f.signal, f.band);
  }
  std::vector<ReportBlock> blocks = {
      ReportText{"The same scenario run a second time with every controller off (the motion "
                 "plots above show both runs: \"simulation (model C)\" is the run with "
                 "control). The band (each controller's band key; by default the on/off "
                 "deadband): " +
                     bands +
                     ". Models A and B leave the controllers out: the comparison table above "
                     "measures them against the run without control, which they model, and "
                     "model B of the closed loop against the run with control (comparison.json "
                     "keeps the open-loop models' errors against the run with control too, "
                     "mostly what the controllers change).",
                 false},
      table, ReportText{control.closed_loop.validity, false}};
  if (!control.closed_loop.error.empty())
    blocks.push_back(ReportText{
        "Model B of the closed loop is not drawn: " + control.closed_loop.error + ".", false});
  if (!control.uncontrolled_stop.empty())
    blocks.push_back(ReportText{
        "The run without control stopped early: " + control.uncontrolled_stop + ".", false});
  return {"Control: with and without", blocks};
}

}  // namespace

std::vector<ReportSection> makeRunReport(const RunRecord& run) {
  std::vector<ReportSection> sections = {resultSection(run), scenarioSection(run),
                                         loadingSection(run.conditions), historySection(run)};
  if (auto lifting = makeLiftingSection(run)) sections.push_back(*lifting);
  if (run.comparison) sections.push_back(comparisonSection(*run.comparison));
  if (run.comparison && run.comparison->control)
    sections.push_back(controlSection(*run.comparison->control));
  ReportTable event_table{{"time (s)", "event"}, {}};
  for (const PlanEvent& e : listPlanEvents(*run.model.plan))
    event_table.rows.push_back({formatTime(e.time), e.what});
  if (!event_table.rows.empty()) sections.push_back({"Events", {event_table}});
  return sections;
}

}  // namespace shipmotion
