// run, compare and hydrostatics: scenario -> model (scenario_model.h) -> simulation and the
// analytical models -> result files. Everything a run needs lives on its stack (sweeps run
// cases in parallel).
#include "src/app/commands.h"

#include <filesystem>
#include <limits>
#include <memory>

#include "src/core/output_files.h"
#include "src/output/comparison.h"
#include "src/output/progress_bar.h"
#include "src/output/report.h"
#include "src/output/results_writer.h"
#include "src/output/run_report.h"
#include "src/output/run_summary.h"
#include "src/output/static_conditions.h"
#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

namespace {

struct RunFiles {
  std::string timeseries, comparison, summary, report;
};

RunFiles runFiles(const std::string& out_dir) {
  const std::filesystem::path dir(out_dir);
  return {(dir / "timeseries.csv").string(), (dir / "comparison.csv").string(),
          (dir / "summary.json").string(), (dir / "report.html").string()};
}

bool isInterrupted(const RunOptions& options) {
  return options.interrupted && options.interrupted->load();
}

// the progress bar and Ctrl-C follow every recorded row (Ctrl-C stops the run at that row)
void observeRows(ScenarioModel& model, const RunOptions& options, ProgressBar& bar) {
  model.options.observer = [&bar, &options](const OutputRow& row) {
    bar.update(row.time);
    return !isInterrupted(options);
  };
}

std::unique_ptr<ShipSystem> buildShip(const Scenario& scenario, const ScenarioModel& model) {
  try {
    return std::make_unique<ShipSystem>(model.vessel);
  } catch (const std::invalid_argument& error) {
    throw ScenarioError(scenario.file + ": " + error.what());
  }
}

int exitCode(const SimulationResult& result, bool interrupted) {
  if (interrupted) return kExitInterrupted;
  return result.stop_reason != StopReason::kCompleted ? kExitPhysicalStop : kExitOk;
}

std::string outcomeMessage(const SimulationResult& result, bool interrupted) {
  if (interrupted) return "interrupted; the files written are marked incomplete";
  if (result.stop_reason != StopReason::kCompleted) return result.stop_message;
  return "";
}

// what a run builds before it writes anything: every input check (`validate` builds it too)
struct BuiltRun {
  ScenarioModel model;
  std::unique_ptr<ShipSystem> ship;
  StaticConditions conditions;
};

BuiltRun buildRun(const Scenario& scenario) {
  BuiltRun built;
  built.model = buildScenarioModel(scenario);
  built.ship = buildShip(scenario, built.model);
  const ScenarioModel& model = built.model;
  built.conditions =
      computeStaticConditions(scenario, *model.vessel.mesh, *model.plan, model.vessel.lightship);
  return built;
}

}  // namespace

std::vector<std::string> checkScenario(const Scenario& scenario) {
  return buildRun(scenario).model.warnings;
}

RunOutcome runScenario(const Scenario& scenario, const RunOptions& options) {
  // build: every input check before anything is written
  BuiltRun built = buildRun(scenario);
  ScenarioModel& model = built.model;
  ProgressBar bar("simulating " + scenario.name, scenario.simulation.duration, options.progress);
  observeRows(model, options, bar);
  const std::unique_ptr<ShipSystem>& ship = built.ship;
  const StaticConditions& conditions = built.conditions;
  const RunFiles files = runFiles(options.out_dir);
  writeSummary(files.summary, makeStartSummary(scenario), false);

  // simulate
  const SimulationResult result = simulate(*ship, model.options);
  bar.finish();
  const bool interrupted = isInterrupted(options);
  RunOutcome outcome;
  outcome.warnings = model.warnings;
  makeTimeSeriesTable(model, result.rows).write(files.timeseries);
  outcome.files.push_back(files.timeseries);

  // compare
  ComparisonResult comparison;
  const bool compare = options.compare && !scenario.compare.empty() && !result.rows.empty();
  if (compare) {
    comparison = compareWithModels(scenario, model, result.rows);
    makeComparisonTable(comparison).write(files.comparison);
    outcome.files.push_back(files.comparison);
  }

  // summarise
  outcome.exit_code = exitCode(result, interrupted);
  outcome.message = outcomeMessage(result, interrupted);
  outcome.summary = summaryValues(result.rows);
  const RunRecord record{
      scenario,         model, result, conditions, compare ? &comparison : nullptr, interrupted,
      outcome.exit_code};
  writeSummary(files.summary, makeRunSummary(record), !interrupted);
  outcome.files.push_back(files.summary);

  // report
  if (options.report && !interrupted) {
    const ReportStatus status =
        writeReport(files.report, "shipmotion: " + scenario.name, makeRunReport(record));
    outcome.warnings.insert(outcome.warnings.end(), status.warnings.begin(), status.warnings.end());
    outcome.files.push_back(files.report);
  }
  return outcome;
}

RunOutcome computeHydrostatics(const Scenario& scenario, const RunOptions& options) {
  const HullMesh mesh = buildHullMesh(scenario);
  const CargoPlan plan = buildCargoPlan(scenario);
  MassProperties lightship;
  lightship.mass = scenario.vessel.mass;
  lightship.p_BG = scenario.vessel.centre_of_gravity;
  lightship.I_G_B = scenario.vessel.inertia;
  const StaticConditions conditions = computeStaticConditions(scenario, mesh, plan, lightship);

  RunOutcome outcome;
  const std::filesystem::path dir(options.out_dir);
  const std::string json_path = (dir / "hydrostatics.json").string();
  const std::string curve_path = (dir / "gz_curve.csv").string();
  // the condition at t = 0 at the top level, the one after loading under after_loading
  JsonValue json = *conditions.json.find("before_loading");
  json.setFirst("name", scenario.name);
  json.set("after_loading", *conditions.json.find("after_loading"));
  writeJsonFile(json_path, json);

  CsvTable curve({"heel_deg", "gz_m", "gz_after_loading_m"});
  for (size_t i = 0; i < conditions.before_curve.size(); ++i) {
    const double after = i < conditions.after_curve.size()
                             ? conditions.after_curve[i].GZ
                             : std::numeric_limits<double>::quiet_NaN();
    curve.addRow({radToDeg(conditions.before_curve[i].heel), conditions.before_curve[i].GZ, after});
  }
  curve.write(curve_path);
  outcome.files = {json_path, curve_path};
  outcome.warnings = conditions.warnings;
  if (!conditions.after_error.empty())
    outcome.warnings.push_back("no equilibrium with all cargo on board: " + conditions.after_error);
  return outcome;
}

}  // namespace shipmotion
