// The public API's scenarios, runs and hydrostatics (include/shipmotion/shipmotion.h).
#include <limits>

#include "include/shipmotion/shipmotion.h"
#include "src/api/built_run.h"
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

std::unique_ptr<BuiltRun> buildRun(const shipmotion::Scenario& scenario) {
  return translateInputErrors([&] {
    auto built = std::make_unique<BuiltRun>();
    built->model = buildScenarioModel(scenario);
    try {
      built->ship = std::make_unique<ShipSystem>(built->model.vessel);
    } catch (const std::invalid_argument& error) {
      throw ScenarioError(scenario.file + ": " + error.what());
    }
    const ScenarioModel& model = built->model;
    built->conditions =
        computeStaticConditions(scenario, *model.vessel.mesh, *model.plan, model.vessel.lightship);
    built->columns = timeSeriesColumns(model);
    return built;
  });
}

namespace {

int exitCodeOf(StopReason reason) {
  if (reason == StopReason::kCompleted) return 0;
  return reason == StopReason::kStoppedByCaller ? 130 : 3;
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
  JsonValue summary = makeRunSummary(record);
  summary.setFirst("complete", !interrupted);
  out.summary_json = summary.dump();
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
  const std::unique_ptr<BuiltRun> built = buildRun(input);
  std::vector<std::vector<double>> rows;
  built->model.options.observer = [&](const OutputRow& row) {
    rows.push_back(timeSeriesValues(built->model, row));
    return !observer || observer(rows.back());
  };
  const SimulationResult result = shipmotion::simulate(*built->ship, built->model.options);
  return makeRunResult(input, *built, result, std::move(rows));
}

std::string computeHydrostaticsJson(const Scenario& scenario) {
  return translateInputErrors([&] {
    const shipmotion::Scenario& input = scenario.getImpl().scenario;
    const HullMesh mesh = buildHullMesh(input);
    const CargoPlan plan = buildCargoPlan(input);
    MassProperties lightship;
    lightship.mass = input.vessel.mass;
    lightship.p_BG = input.vessel.centre_of_gravity;
    lightship.I_G_B = input.vessel.inertia;
    const StaticConditions conditions = computeStaticConditions(input, mesh, plan, lightship);
    // as the command's hydrostatics.json (src/app/commands.cpp computeHydrostatics)
    JsonValue json = *conditions.json.find("before_loading");
    json.setFirst("name", input.name);
    json.set("after_loading", *conditions.json.find("after_loading"));
    return json.dump();
  });
}

}  // namespace shipmotion::api
