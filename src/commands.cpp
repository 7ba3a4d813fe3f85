// TEMPORARY implementation (owner: the simulation side). It validates nothing beyond the
// reader, simulates nothing, and writes summary.json (the scenario echoed, "simulated":
// false) and a report.html of the input (cargo mass and loads over time), so that
// `validate`, `run`, `demo` and `sweep` work end to end. Replace runScenario and
// computeHydrostatics with the simulator and the hydrostatics; keep the file protocol
// (summary.json written with "complete": false first, rewritten at the end).
#include "src/commands.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "src/output_files.h"
#include "src/report.h"
#include "src/scenario_reader.h"

namespace shipmotion {

namespace {

// fraction of a cargo item's weight carried by the hull at time t (linear hand-overs)
double onBoardFraction(const CargoSpec& c, double t) {
  auto ramp = [](double time, double duration, double at) {
    if (at < time) return 0.0;
    if (duration <= 0.0 || at >= time + duration) return 1.0;
    return (at - time) / duration;
  };
  double f = ramp(c.load.time, c.load.duration, t);
  if (c.unload) f -= ramp(c.unload->time, c.unload->duration, t);
  return f;
}

double massOnBoard(const Scenario& s, double t) {
  double m = s.vessel.mass;
  for (const auto& c : s.cargo) m += c.mass * onBoardFraction(c, t);
  return m;
}

}  // namespace

std::vector<std::string> summaryColumns() {
  return {"final_mass_kg", "max_heel_deg", "max_heel_time_s", "final_heel_deg",
          "final_draft_mid_m", "final_gm_t_m"};
}

RunOutcome runScenario(const Scenario& scenario, const RunOptions& options) {
  RunOutcome outcome;
  const std::filesystem::path dir(options.out_dir);
  const std::string summary_path = (dir / "summary.json").string();
  JsonValue summary = JsonValue::object();
  summary.set("simulated", false);
  summary.set("note", "temporary runner: the simulation is not connected yet");
  summary.set("scenario", scenarioToJson(scenario));
  writeSummary(summary_path, summary, false);

  const SimulationSpec& sim = scenario.simulation;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  outcome.summary = {massOnBoard(scenario, sim.duration), nan, nan, nan, nan, nan};

  JsonValue run_info = JsonValue::object();
  run_info.set("version", SHIPMOTION_VERSION).set("integrator", sim.integrator);
  summary.set("run_info", run_info);
  writeSummary(summary_path, summary, true);
  outcome.files.push_back(summary_path);

  if (options.report) {
    std::vector<double> time, mass;
    const int n = 400;
    for (int i = 0; i <= n; ++i) {
      const double t = sim.duration * i / n;
      time.push_back(t);
      mass.push_back(massOnBoard(scenario, t) / 1000.0);
    }
    ReportPlot mass_plot{"Mass on board", "time (s)", "mass (t)", {{"vessel + cargo", time, mass}}};
    ReportPlot load_plot{"External loads", "time (s)", "value (N, N m)", {}};
    for (const auto& load : scenario.loads) {
      PlotSeries series{load.name, time, {}};
      for (double t : time) series.y.push_back(load.value->value(t));
      load_plot.series.push_back(series);
    }
    ReportKeyValues vessel;
    vessel.rows = {{"scenario file", scenario.file},
                   {"lightship mass (kg)", formatNumber(scenario.vessel.mass)},
                   {"cargo items", std::to_string(scenario.cargo.size())},
                   {"duration (s)", formatNumber(sim.duration)},
                   {"integrator", sim.integrator}};
    ReportTable cargo{{"name", "mass (kg)", "x (m)", "y (m)", "z (m)", "load at (s)",
                       "load duration (s)"},
                      {}};
    for (const auto& c : scenario.cargo)
      cargo.rows.push_back({c.name, formatNumber(c.mass), formatNumber(c.centre_of_gravity.x()),
                            formatNumber(c.centre_of_gravity.y()),
                            formatNumber(c.centre_of_gravity.z()), formatNumber(c.load.time),
                            formatNumber(c.load.duration)});
    std::vector<ReportSection> sections;
    sections.push_back({"Status",
                        {ReportText{"The simulation is not connected yet: this report shows "
                                    "the scenario input only.",
                                    false}}});
    sections.push_back({"Scenario", {vessel, cargo, mass_plot}});
    if (!load_plot.series.empty()) sections.push_back({"Loads", {load_plot}});
    const std::string report_path = (dir / "report.html").string();
    const ReportStatus status =
        writeReport(report_path, "shipmotion: " + scenario.name, sections);
    outcome.warnings = status.warnings;
    outcome.files.push_back(report_path);
  }
  outcome.message = "not simulated (temporary runner)";
  return outcome;
}

RunOutcome computeHydrostatics(const Scenario&, const RunOptions&) {
  RunOutcome outcome;
  outcome.exit_code = kExitFailure;
  outcome.message = "hydrostatics is not connected yet (src/commands.cpp)";
  return outcome;
}

}  // namespace shipmotion
