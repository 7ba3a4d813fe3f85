// summary.json of a run, assembled key by key in the order the README documents: name,
// scenario, status, events, final, extremes, static_equilibrium, model, comparison,
// warnings, run_info (and "complete" first, added by writeSummary). Also the one-line
// summary of a run that a sweep table holds.
#pragma once

#include <string>
#include <vector>

#include "src/core/json.h"
#include "src/loading/cargo_plan.h"
#include "src/output/comparison.h"
#include "src/output/static_conditions.h"
#include "src/scenario/scenario.h"
#include "src/scenario/scenario_model.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

// an event of the cargo plan (hand-overs, placements, ballast transfers)
struct PlanEvent {
  double time;  // s
  std::string what;
};

// the cargo plan's events, in time order
std::vector<PlanEvent> listPlanEvents(const CargoPlan& plan);

// what a finished (or stopped) run has to say about itself
struct RunRecord {
  const Scenario& scenario;
  const ScenarioModel& model;
  const SimulationResult& result;
  const StaticConditions& conditions;
  const ComparisonResult* comparison;  // null without compare
  bool interrupted;                    // stopped by the caller (Ctrl-C)
  int exit_code;
};

// the summary written before the run starts: name and scenario
Json makeStartSummary(const Scenario& scenario);

// the whole summary of a run, every documented key
Json makeRunSummary(const RunRecord& run);

// names (with units) of summaryValues(): the columns of a sweep table. Fixed, so that
// sweep shards always have the same columns.
std::vector<std::string> summaryColumns();

// one value per summaryColumns() entry, in that order (NaN when there are no rows); the
// max heel is over every integrator step
std::vector<double> summaryValues(const SimulationResult& result);

}  // namespace shipmotion
