#include "src/output/run_report_summary.h"

#include <algorithm>
#include <cmath>

#include "src/core/conventions.h"
#include "src/hydrostatics/hydrostatic_table.h"
#include "src/output/report_format.h"

namespace shipmotion {

namespace {

// the IMO criteria of one condition that fail, named with the condition
void addImoFailures(const std::vector<GzPoint>& curve, double GM_T_fluid, const std::string& when,
                    RunFacts& facts) {
  if (curve.empty()) return;
  try {
    for (const StabilityCriterion& c : evaluateImoIntactStability(curve, GM_T_fluid))
      if (!c.pass) facts.imo_failures.push_back(c.name + " (" + when + ")");
    facts.imo_evaluated = true;
  } catch (const std::invalid_argument&) {
    // a curve that does not reach 40 deg gives no criteria: the sentence says nothing of them
  }
}

// "0.97 deg to port", "1.20 deg to starboard", "0.000 deg" (upright)
std::string heelText(double deg) {
  const std::string value = formatAngle(std::abs(deg));
  if (formatAngle(deg) == formatAngle(0.0)) return value + " deg";
  return value + " deg to " + (deg > 0.0 ? "starboard" : "port");
}

}  // namespace

RunFacts collectRunFacts(const RunRecord& run) {
  RunFacts facts;
  const std::vector<OutputRow>& rows = run.result.rows;
  if (run.scenario.vessel.hull.type == HullSpec::Type::kBox) facts.vessel = "The box barge";
  facts.completed = run.result.stop_reason == StopReason::kCompleted;
  facts.stop_message = run.result.stop_message;
  const double t_end = rows.empty() ? 0.0 : rows.back().time;
  facts.end_time = t_end;
  for (const CargoItem& item : run.model.plan->getItems()) {
    const bool before = CargoPlan::isAttached(item, 0.0);
    const bool after = CargoPlan::isAttached(item, t_end);
    if (after && !before) facts.cargo_loaded_t += item.properties.mass / 1000.0;
    if (before && !after) facts.cargo_unloaded_t += item.properties.mass / 1000.0;
  }
  addImoFailures(run.conditions.before_curve, run.conditions.before.GM_T_fluid, "at t = 0", facts);
  if (run.conditions.after_error.empty())
    addImoFailures(run.conditions.after_curve, run.conditions.after.GM_T_fluid,
                   "with all cargo on board", facts);
  if (rows.empty()) return facts;
  facts.max_heel_deg = radToDeg(run.result.extremes.heel.value);
  facts.max_heel_time = run.result.extremes.heel.time;
  facts.final_heel_deg = radToDeg(rows.back().eta[kRoll]);
  double lo = rows.back().eta[kRoll], hi = lo;
  facts.min_gm_m = run.result.extremes.min_gm_t_fluid.value;
  facts.min_gm_time = run.result.extremes.min_gm_t_fluid.time;
  for (const OutputRow& r : rows) {
    if (r.time >= 0.9 * t_end) {
      lo = std::min(lo, r.eta[kRoll]);
      hi = std::max(hi, r.eta[kRoll]);
    }
  }
  facts.settled = facts.completed && radToDeg(hi - lo) <= 0.01;
  return facts;
}

std::string describeRun(const RunFacts& f) {
  std::string s = f.vessel;
  if (f.cargo_loaded_t > 0.0 && f.cargo_unloaded_t > 0.0)
    s += " took " + formatMassTonnes(f.cargo_loaded_t) + " t of cargo and gave " +
         formatMassTonnes(f.cargo_unloaded_t) + " t";
  else if (f.cargo_loaded_t > 0.0)
    s += " took " + formatMassTonnes(f.cargo_loaded_t) + " t of cargo";
  else if (f.cargo_unloaded_t > 0.0)
    s += " gave " + formatMassTonnes(f.cargo_unloaded_t) + " t of cargo";
  else
    s += " took and gave no cargo";
  s += "; the heel reached " + heelText(f.max_heel_deg) + " at " + formatTime(f.max_heel_time) +
       " s";
  if (!f.completed)
    s += " and was " + heelText(f.final_heel_deg) + " when the run stopped at " +
         formatTime(f.end_time) + " s (" + f.stop_message + ")";
  else if (f.settled)
    s += " and settled at " + heelText(f.final_heel_deg);
  else
    s += " and was " + heelText(f.final_heel_deg) + " at the end (" + formatTime(f.end_time) +
         " s), still moving";
  s += "; the least GM_T (fluid) was " + formatLength(f.min_gm_m) + " m (at " +
       formatTime(f.min_gm_time) + " s)";
  if (f.imo_evaluated) {
    if (f.imo_failures.empty()) {
      s += "; every IMO 2008 IS Code 2.2 criterion holds";
    } else {
      s += "; IMO 2008 IS Code 2.2 criteria that fail: ";
      for (size_t i = 0; i < f.imo_failures.size(); ++i) s += (i ? ", " : "") + f.imo_failures[i];
    }
  }
  return s + ".";
}

}  // namespace shipmotion
