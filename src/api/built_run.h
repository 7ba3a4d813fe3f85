// What the public API (include/shipmotion/shipmotion.h) builds from a scenario before it
// simulates, and how a finished run becomes an api::RunResult. Private to src/api/.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "include/shipmotion/shipmotion.h"
#include "src/output/built_run.h"
#include "src/scenario/scenario.h"
#include "src/simulation/simulator.h"

namespace shipmotion::api {

struct Scenario::Impl {
  shipmotion::Scenario scenario;
};

// the model, its Simbody system and its static conditions: every check `run` makes
// (shipmotion::buildRun, src/output/built_run.h); throws InputError with the command's
// exit-2 message.
struct BuiltRun : shipmotion::BuiltRun {
  explicit BuiltRun(shipmotion::BuiltRun built);
  std::vector<std::string> columns;  // timeSeriesColumns(model)
};
std::unique_ptr<BuiltRun> buildRun(const shipmotion::Scenario& scenario);

// runs f, turning the library's bad-input exceptions (ScenarioError, std::invalid_argument)
// into InputError with the same message.
template <typename F>
auto translateInputErrors(F f) -> decltype(f());

// the result of a finished run whose rows (columns order) the caller collected.
RunResult makeRunResult(const shipmotion::Scenario& scenario, const BuiltRun& built,
                        const SimulationResult& result, std::vector<std::vector<double>> rows);

}  // namespace shipmotion::api

#include "src/api/built_run_inl.h"
