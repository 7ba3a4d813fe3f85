// The static loading conditions of a scenario, at t = 0 and with all cargo on board:
// hydrostatic tables, GZ curves, their JSON block (summary.json "static_equilibrium",
// hydrostatics.json) and their report blocks.
#pragma once

#include <string>
#include <vector>

#include "src/core/json.h"
#include "src/core/mass_properties.h"
#include "src/geometry/hull_mesh.h"
#include "src/hydrostatics/angle_of_loll.h"
#include "src/hydrostatics/hydrostatic_table.h"
#include "src/loading/cargo_plan.h"
#include "src/output/report.h"
#include "src/scenario/scenario.h"

namespace shipmotion {

struct StaticConditions {
  HydrostaticTable before;
  std::vector<GzPoint> before_curve;
  MassProperties after_loading;
  double after_time = 0.0;  // s
  HydrostaticTable after;
  std::vector<GzPoint> after_curve;
  std::string after_error;              // no equilibrium after loading (the run may still show why)
  std::vector<std::string> warnings;    // unstable conditions (GM_T < 0) with their angle of loll
  AngleOfLoll before_loll, after_loll;  // found_* false unless GM_T < 0 and GZ returns to 0
  Json json;                            // {"before_loading": ..., "after_loading": ...}
};

// throws ScenarioError when the condition at t = 0 has no equilibrium; the condition after
// loading only records its error.
StaticConditions computeStaticConditions(const Scenario& scenario, const HullMesh& mesh,
                                         const CargoPlan& plan, const MassProperties& lightship);

// GZ against heel for both conditions.
ReportPlot makeGzPlot(const StaticConditions& conditions);

// displacement, drafts, KG, KB, BM, GM, TPC, MCT1cm for both conditions.
ReportTable makeLoadingTable(const StaticConditions& conditions);

}  // namespace shipmotion
