// The public API's scenarios, runs and hydrostatics (include/shipmotion/shipmotion.h).
#include <limits>
#include <utility>

#include "include/shipmotion/shipmotion.h"
#include "src/api/built_run.h"
#include "src/app/commands.h"
#include "src/output/results_writer.h"
#include "src/output/run_summary.h"
#include "src/scenario/scenario_reader.h"

namespace shipmotion::api {

std::string version() { return SHIPMOTION_VERSION; }

Scenario Scenario::fromFile(const std::string& path) {
  return translateInputErrors(
      [&] { return Scenario(std::make_shared<const Impl>(Impl{readScenario(path)})); });
}

Scenario Scenario::fromYaml(const std::string& text, const std::string& name) {
  return translateInputErrors([&] {
    return Scenario(std::make_shared<const Impl>(Impl{readScenarioFromString(text, name)}));
  });
}

std::string Scenario::getName() const { return impl_->scenario.name; }

BuiltRun::BuiltRun(shipmotion::BuiltRun built)
    : shipmotion::BuiltRun(std::move(built)), columns(timeSeriesColumns(model)) {}

std::unique_ptr<BuiltRun> buildRun(const shipmotion::Scenario& scenario) {
  return translateInputErrors(
      [&] { return std::make_unique<BuiltRun>(shipmotion::buildRun(scenario)); });
}

namespace {

int exitCodeOf(StopReason reason) {
  if (reason == StopReason::kCompleted) return kExitOk;
  return reason == StopReason::kStoppedByCaller ? kExitInterrupted : kExitPhysicalStop;
}

}  // namespace

RunResult makeRunResult(const shipmotion::Scenario& scenario, const BuiltRun& built,
                        const SimulationResult& result, std::vector<std::vector<double>> rows) {
  RunResult out;
  out.columns = built.columns;
  out.rows = std::move(rows);
  // the row that shows a physical stop is recorded without being shown to the observer
  for (size_t i = out.rows.size(); i < result.rows.size(); ++i)
    out.rows.push_back(timeSeriesValues(built.model, result.rows[i]));
  out.exit_code = exitCodeOf(result.stop_reason);
  out.stop_message = result.stop_message;
  out.summary_columns = summaryColumns();
  out.summary = summaryValues(result);
  const bool interrupted = result.stop_reason == StopReason::kStoppedByCaller;
  const RunRecord record{scenario, built.model, result,       built.conditions,
                         nullptr,  interrupted, out.exit_code};
  out.summary_json = dumpJson(markComplete(makeRunSummary(record), !interrupted));
  out.warnings = built.model.warnings;
  for (const ControlEvent& event : result.control_events) out.warnings.push_back(event.message);
  return out;
}

std::vector<std::string> getColumns(const Scenario& scenario) {
  return translateInputErrors(
      [&] { return timeSeriesColumns(buildScenarioModel(scenario.getImpl().scenario)); });
}

RunResult simulate(const Scenario& scenario, const RowObserver& observer) {
  const shipmotion::Scenario& input = scenario.getImpl().scenario;
  const std::unique_ptr<BuiltRun> built = api::buildRun(input);
  std::vector<std::vector<double>> rows;
  built->model.options.observer = [&](const OutputRow& row) {
    rows.push_back(timeSeriesValues(built->model, row));
    return !observer || observer(rows.back());
  };
  const SimulationResult result = shipmotion::simulate(*built->ship, built->model.options);
  return makeRunResult(input, *built, result, std::move(rows));
}

std::string computeHydrostaticsJson(const Scenario& scenario) {
  return translateInputErrors(
      [&] { return dumpJson(computeScenarioHydrostatics(scenario.getImpl().scenario).json); });
}

}  // namespace shipmotion::api
