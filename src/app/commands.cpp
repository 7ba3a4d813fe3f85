// run, compare and hydrostatics: scenario -> model (scenario_model.h) -> simulation and the
// analytical models -> result files. Everything a run needs lives on its stack (sweeps run
// cases in parallel).
#include "src/app/commands.h"

#include <csignal>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "src/core/json.h"
#include "src/core/output_files.h"
#include "src/output/built_run.h"
#include "src/output/comparison.h"
#include "src/output/lifting_report.h"
#include "src/output/progress_bar.h"
#include "src/output/report.h"
#include "src/output/report_replay.h"
#include "src/output/results_writer.h"
#include "src/output/run_report.h"
#include "src/output/run_summary.h"
#include "src/output/static_conditions.h"
#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/scenario/yaml_input.h"
#include "src/simulation/ship_system.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

namespace {

struct RunFiles {
  std::string timeseries, comparison, summary, report;
  std::string replay;  // beside report.html, written with it
};

RunFiles runFiles(const std::string& out_dir) {
  const std::filesystem::path dir(out_dir);
  return {(dir / "timeseries.csv").string(), (dir / "comparison.csv").string(),
          (dir / "summary.json").string(), (dir / "report.html").string(),
          (dir / "replay.html").string()};
}

// every file a run owns goes before the run starts, so that none from an earlier run (the
// comparison.csv and report.html of a `compare`) stays beside the new results
void removeRunFiles(const RunFiles& files) {
  for (const std::string* path :
       {&files.timeseries, &files.comparison, &files.summary, &files.report, &files.replay}) {
    std::error_code ec;
    // a folder of that name is nobody's result: left alone, its write fails later
    if (std::filesystem::is_directory(std::filesystem::symlink_status(*path, ec))) continue;
    std::filesystem::remove(*path, ec);
    if (ec)
      throw std::runtime_error("cannot remove '" + *path + "' of an earlier run: " + ec.message());
  }
}

// a folder another live run holds is refused like bad input: nothing is written
std::unique_ptr<OutputFolderLock> lockOutputFolder(const std::string& out_dir) {
  try {
    return std::make_unique<OutputFolderLock>(out_dir);
  } catch (const OutputFolderBusy& busy) {
    throw ScenarioError(busy.what());
  }
}

bool isInterrupted(const RunOptions& options) {
  return options.interrupted && options.interrupted->load();
}

bool isTerminated(const RunOptions& options) {
  return options.interrupt_signal && options.interrupt_signal->load() == SIGTERM;
}

// the rows of timeseries.csv as the run records them, and the first write that failed
struct RowSink {
  TimeSeriesWriter series;
  std::string error;
};

// the progress bar, timeseries.csv and Ctrl-C follow every recorded row (Ctrl-C or a row
// that cannot be written stops the run at that row)
void observeRows(ScenarioModel& model, const RunOptions& options, ProgressBar& bar, RowSink& sink) {
  model.options.observer = [&bar, &options, &sink](const OutputRow& row) {
    bar.update(row.time);
    try {
      sink.series.addRow(row);
    } catch (const std::exception& error) {
      sink.error = error.what();
      return false;
    }
    return !isInterrupted(options);
  };
  model.options.interrupted = options.interrupted;  // checked at every step, too
}

// the rows the observer was not shown (the row that shows a physical stop: the last of the
// result's rows, whether it keeps every row or not), then the rename
void finishTimeSeries(RowSink& sink, const SimulationResult& result) {
  if (!sink.error.empty()) throw std::runtime_error(sink.error);
  const long unseen = result.row_count - static_cast<long>(sink.series.getRowCount());
  if (unseen < 0 || unseen > static_cast<long>(result.rows.size()))
    throw std::logic_error("timeseries.csv: " + std::to_string(unseen) + " rows not written, of " +
                           std::to_string(result.rows.size()) + " kept");
  for (size_t i = result.rows.size() - static_cast<size_t>(unseen); i < result.rows.size(); ++i)
    sink.series.addRow(result.rows[i]);
  sink.series.commit();
}

int exitCode(const SimulationResult& result, const RunOptions& options, bool interrupted) {
  if (interrupted) return isTerminated(options) ? kExitTerminated : kExitInterrupted;
  return result.stop_reason != StopReason::kCompleted ? kExitPhysicalStop : kExitOk;
}

std::string outcomeMessage(const SimulationResult& result, const RunOptions& options,
                           bool interrupted) {
  if (interrupted)
    return std::string(isTerminated(options) ? "terminated (SIGTERM)" : "interrupted") +
           "; the files written are marked incomplete";
  if (result.stop_reason != StopReason::kCompleted) return result.stop_message;
  return "";
}

// runs one write step unless an earlier one failed; keeps the first failure's message
class WriteSteps {
 public:
  // `always`: run even after a failure (summary.json, which records it)
  template <typename Write>
  bool run(Write write, bool always = false) {
    if (!failure_.empty() && !always) return false;
    try {
      write();
      return true;
    } catch (const std::exception& error) {
      if (failure_.empty()) failure_ = error.what();
      return false;
    }
  }
  const std::string& getFailure() const { return failure_; }

 private:
  std::string failure_;
};

// report.html unless the run was interrupted or a file is already missing
bool writeRunReport(const RunRecord& record, const RunFiles& files, WriteSteps& steps,
                    RunOutcome& outcome) {
  if (record.interrupted || !steps.getFailure().empty()) return false;
  return steps.run([&] {
    const ReportStatus status =
        writeReport(files.report, "shipmotion: " + record.scenario.name, makeRunReport(record));
    outcome.warnings.insert(outcome.warnings.end(), status.warnings.begin(), status.warnings.end());
    writeReplay(files.replay, record);
  });
}

// summary.json, written last with the exit code the command ends with: complete only when
// the run was neither interrupted nor short of a file; sets the outcome's code and message
void writeRunSummary(RunRecord& record, const RunOptions& options, const RunFiles& files,
                     WriteSteps& steps, RunOutcome& outcome) {
  record.interrupted = record.interrupted || isInterrupted(options);
  record.exit_code = steps.getFailure().empty()
                         ? exitCode(record.result, options, record.interrupted)
                         : kExitFailure;
  Json summary = makeRunSummary(record);
  if (!steps.getFailure().empty()) summary["status"]["write_error"] = steps.getFailure();
  const bool complete = !record.interrupted && steps.getFailure().empty();
  if (steps.run([&] { writeSummary(files.summary, summary, complete); }, true))
    outcome.files.push_back(files.summary);
  outcome.exit_code = steps.getFailure().empty() ? record.exit_code : kExitFailure;
  outcome.message = steps.getFailure().empty()
                        ? outcomeMessage(record.result, options, record.interrupted)
                        : "could not write the results: " + steps.getFailure() +
                              "; summary.json is marked incomplete";
}

// the scenario again with every controller off, beside the controlled run in comparison
void compareWithoutControl(const Scenario& scenario, const ScenarioModel& model,
                           const SimulationResult& result, const RunOptions& options,
                           ComparisonResult& comparison) {
  Scenario free = scenario;
  free.controllers.clear();
  ScenarioModel free_model = buildScenarioModel(free);
  const std::unique_ptr<ShipSystem> free_ship = buildShip(free, free_model);
  free_model.options.interrupted = options.interrupted;
  ProgressBar bar("simulating " + scenario.name + " without control", free.simulation.duration,
                  options.progress);
  free_model.options.observer = [&bar](const OutputRow& row) {
    bar.update(row.time);
    return true;
  };
  const SimulationResult free_result = simulate(*free_ship, free_model.options);
  bar.finish();
  addControlComparison(comparison, scenario, model, result, free, free_model, free_result);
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
  const std::unique_ptr<ShipSystem>& ship = built.ship;
  const StaticConditions& conditions = built.conditions;
  const RunFiles files = runFiles(options.out_dir);
  const std::unique_ptr<OutputFolderLock> lock = lockOutputFolder(options.out_dir);
  removeRunFiles(files);
  writeSummary(files.summary, makeStartSummary(scenario), false);

  // simulate, the rows streamed to timeseries.csv as they come, and kept for what reads
  // them all afterwards
  const bool compare =
      options.compare && (!scenario.compare.empty() || !scenario.controllers.empty() ||
                          hasFrequencyDomainModel(scenario));
  model.options.keep_rows = options.report || compare;
  RowSink sink{TimeSeriesWriter(model, files.timeseries), ""};
  observeRows(model, options, bar, sink);
  const SimulationResult result = simulate(*ship, model.options);
  bar.finish();
  const bool interrupted = isInterrupted(options);
  RunOutcome outcome;
  outcome.warnings = model.warnings;
  for (const ControlEvent& event : result.control_events) outcome.warnings.push_back(event.message);
  WriteSteps steps;
  if (steps.run([&] { finishTimeSeries(sink, result); })) outcome.files.push_back(files.timeseries);

  // compare: the models, and with controllers the run with every controller off
  ComparisonResult comparison;
  const bool compared = compare && !result.rows.empty();
  if (compared) {
    comparison = compareWithModels(scenario, model, result.rows);
    if (!scenario.controllers.empty() && !isInterrupted(options))
      compareWithoutControl(scenario, model, result, options, comparison);
    if (steps.run([&] { makeComparisonTable(comparison).write(files.comparison); }))
      outcome.files.push_back(files.comparison);
  }

  // report (a signal that comes after the simulation still stops the run here), then
  // summarise last, with the exit code the command ends with
  RunRecord record{scenario,
                   model,
                   result,
                   conditions,
                   compared ? &comparison : nullptr,
                   interrupted || isInterrupted(options),
                   kExitOk};
  record.exit_code = exitCode(result, options, record.interrupted);
  const bool report = options.report && writeRunReport(record, files, steps, outcome);
  writeRunSummary(record, options, files, steps, outcome);
  if (report) outcome.files.insert(outcome.files.end(), {files.report, files.replay});
  outcome.summary = summaryValues(result);
  return outcome;
}

RunOutcome computeHydrostatics(const Scenario& scenario, const RunOptions& options) {
  const ScenarioHydrostatics hydrostatics = computeScenarioHydrostatics(scenario);
  const StaticConditions& conditions = hydrostatics.conditions;

  RunOutcome outcome;
  const std::unique_ptr<OutputFolderLock> lock = lockOutputFolder(options.out_dir);
  const std::filesystem::path dir(options.out_dir);
  const std::string json_path = (dir / "hydrostatics.json").string();
  const std::string curve_path = (dir / "gz_curve.csv").string();
  writeJsonFile(json_path, hydrostatics.json);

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
