// The lifting operations of a scenario in the outputs (issue 12): the IS Code Part B 2.9
// criteria of each load on a ship's crane (src/hydrostatics/lifting_criteria.h) for
// hydrostatics.json and the run report, and the run report's lifting section (heel, swing,
// wire tension, the criteria).
#pragma once

#include <optional>
#include <vector>

#include "src/core/json.h"
#include "src/hydrostatics/lifting_criteria.h"
#include "src/loading/cargo_plan.h"
#include "src/output/report.h"
#include "src/output/run_summary.h"
#include "src/scenario/scenario.h"

namespace shipmotion {

// one entry per load on a ship's crane (empty without); throws ScenarioError naming the item
// when a condition has no equilibrium
std::vector<LiftingCriteria> evaluateScenarioLifts(const Scenario& scenario, const HullMesh& mesh,
                                                   const CargoPlan& plan,
                                                   const MassProperties& lightship);

// [{item, time_s, heel_deg, trim_deg, residual_freeboard_m, residual_area_m_rad,
//   heel_after_drop_deg, roll_back_deg, area_A1_m_rad, area_A2_m_rad, pass,
//   criteria: [{name, value, required, pass}]}]
Json makeLiftingJson(const std::vector<LiftingCriteria>& lifts);

// plots of heel, swing, wire tension (and, when moored, line tensions and the surge, sway and
// yaw at the quay) against time and the criteria table; nullopt for a
// run without lifts
std::optional<ReportSection> makeLiftingSection(const RunRecord& run);

}  // namespace shipmotion
