#include "src/output/run_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "src/core/conventions.h"
#include "src/scenario/scenario_reader.h"

namespace shipmotion {

namespace {

const char* stopReasonName(StopReason reason) {
  switch (reason) {
    case StopReason::kCompleted: return "completed";
    case StopReason::kNotFinite: return "not_finite";
    case StopReason::kSinking: return "sinking";
    case StopReason::kCapsize: return "capsize";
    case StopReason::kIntegratorFailure: return "integrator_failure";
    case StopReason::kStoppedByCaller: return "interrupted";
  }
  return "unknown";
}

// max |value| of one quantity over the rows, with its signed value and time
template <typename Get>
Extreme findExtreme(const std::vector<OutputRow>& rows, Get get) {
  Extreme extreme;
  for (const OutputRow& row : rows) {
    const double value = get(row);
    if (std::abs(value) > std::abs(extreme.value)) extreme = {value, row.time};
  }
  return extreme;
}

double lastTime(const std::vector<OutputRow>& rows) {
  return rows.empty() ? 0.0 : rows.back().time;
}

Json rowToJson(const OutputRow& row) {
  Json out = Json::object();
  out["time_s"] = row.time;
  out["heel_deg"] = radToDeg(row.eta[kRoll]);
  out["trim_deg"] = radToDeg(row.eta[kPitch]);
  out["yaw_deg"] = radToDeg(row.eta[kYaw]);
  out["z_m"] = row.eta[kHeave];
  out["mass_kg"] = row.mass.mass;
  out["xg_m"] = row.mass.p_BG.x();
  out["yg_m"] = row.mass.p_BG.y();
  out["zg_m"] = row.mass.p_BG.z();
  out["draft_mid_m"] = row.draft_mid;
  out["draft_fwd_m"] = row.draft_fwd;
  out["draft_aft_m"] = row.draft_aft;
  out["gm_t_m"] = row.GM_T;
  out["gm_l_m"] = row.GM_L;
  out["gm_t_fluid_m"] = row.GM_T - row.free_surface_correction;
  out["hook_load_N"] = row.hook_load;
  out["items_on_board"] = row.items_on_board;
  return out;
}

Json extremeToJson(const Extreme& extreme, const char* unit) {
  Json out = Json::object();
  out[std::string("value_") + unit] = extreme.value;
  out["time_s"] = extreme.time;
  return out;
}

Json statusJson(const RunRecord& run) {
  Json status = Json::object();
  status["stop_reason"] = run.interrupted ? std::string("interrupted")
                                          : std::string(stopReasonName(run.result.stop_reason));
  status["stop_message"] = run.result.stop_message;
  status["exit_code"] = run.exit_code;
  status["simulated_until_s"] = lastTime(run.result.rows);
  return status;
}

// the plan's events, and the stop when the run ended early
Json eventsJson(const RunRecord& run) {
  Json events = Json::array();
  for (const PlanEvent& event : listPlanEvents(*run.model.plan)) {
    Json item = Json::object();
    item["time_s"] = event.time;
    item["event"] = event.what;
    events.push_back(item);
  }
  const StopReason reason = run.result.stop_reason;
  if (reason != StopReason::kCompleted) {
    Json item = Json::object();
    const bool by_caller = reason == StopReason::kStoppedByCaller;
    item["time_s"] = lastTime(run.result.rows);
    item["event"] = by_caller ? "interrupted (Ctrl-C); the run ends here" : run.result.stop_message;
    events.push_back(item);
  }
  return events;
}

// max heel, trim, draft and hook load (by magnitude) over every integrator step and min
// GM_T fluid over the rows (the simulator's extremes)
Json extremesJson(const SimulationResult& result) {
  const Extreme& heel = result.extremes.heel;
  const Extreme& trim = result.extremes.trim;
  const Extreme& draft = result.extremes.draft;
  const Extreme& hook = result.extremes.hook_load;
  const Extreme& gm = result.extremes.min_gm_t_fluid;
  Json extremes = Json::object();
  extremes["max_heel"] = extremeToJson({radToDeg(heel.value), heel.time}, "deg");
  extremes["max_trim"] = extremeToJson({radToDeg(trim.value), trim.time}, "deg");
  extremes["max_draft"] = extremeToJson(draft, "m");
  extremes["min_gm_t_fluid"] = extremeToJson(gm, "m");
  extremes["max_hook_load"] = extremeToJson(hook, "N");
  return extremes;
}

Json modelJson(const ScenarioModel& model) {
  const Vector6& linear = model.vessel.damping.linear;
  const double start_heel = rollPitchYawFromRotation(model.options.initial_pose.R_WB)[0];
  Json out = Json::object();
  out["hull"] = model.vessel.mesh->source;
  out["roll_damping_from_ratio_N_m_s_rad"] = model.roll_damping_from_ratio;
  out["damping_linear"] = Json(std::vector<double>(linear.data(), linear.data() + 6));
  out["start_heel_deg"] = radToDeg(start_heel);
  out["start_z_m"] = model.options.initial_pose.p_WBo.z();
  return out;
}

Json runInfoJson(const RunRecord& run) {
  Json run_info = Json::object();
  run_info["version"] = SHIPMOTION_VERSION;
  run_info["integrator"] = run.model.options.integrator;
  run_info["accuracy"] = run.model.options.accuracy;
  run_info["output_rows"] = run.result.row_count;
  run_info["event_times_handled"] = static_cast<long>(run.result.event_times.size());
  run_info["steps"] = run.result.steps;
  run_info["force_evaluations"] = run.result.force_evaluations;
  run_info["integrator_switches"] = run.result.integrator_switches;
  run_info["wall_time_s"] = run.result.wall_time;
  return run_info;
}

}  // namespace

std::vector<PlanEvent> listPlanEvents(const CargoPlan& plan) {
  std::vector<PlanEvent> events;
  for (const CargoItem& item : plan.getItems()) {
    if (item.load.duration > 0.0) {
      events.push_back({item.load.time, item.name + ": crane hand-over onto the hull starts"});
      events.push_back({item.load.end(), item.name + ": fully on board"});
    } else {
      events.push_back({item.load.time, item.name + ": placed on board"});
    }
    if (item.unload) {
      if (item.unload->duration > 0.0) {
        events.push_back({item.unload->time, item.name + ": crane hand-over off the hull starts"});
        events.push_back({item.unload->end(), item.name + ": lifted off"});
      } else {
        events.push_back({item.unload->time, item.name + ": lifted off"});
      }
    }
  }
  for (const BallastTransfer& transfer : plan.getTransfers()) {
    const auto name = [&](int tank) {
      return tank < 0 ? std::string("sea") : plan.getTanks()[tank].name;
    };
    const std::string route = name(transfer.from) + " -> " + name(transfer.to);
    events.push_back({transfer.start, "ballast transfer " + route + " starts"});
    events.push_back({transfer.end(), "ballast transfer " + route + " ends"});
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const PlanEvent& a, const PlanEvent& b) { return a.time < b.time; });
  return events;
}

Json makeStartSummary(const Scenario& scenario) {
  Json summary = Json::object();
  summary["name"] = scenario.name;
  summary["scenario"] = scenarioToJson(scenario);
  return summary;
}

Json makeRunSummary(const RunRecord& run) {
  const std::vector<OutputRow>& rows = run.result.rows;
  Json summary = makeStartSummary(run.scenario);
  summary["status"] = statusJson(run);
  summary["events"] = eventsJson(run);
  if (!rows.empty()) {
    summary["final"] = rowToJson(rows.back());
    summary["extremes"] = extremesJson(run.result);
  }
  summary["static_equilibrium"] = run.conditions.json;
  summary["model"] = modelJson(run.model);
  if (run.comparison) summary["comparison"] = comparisonToJson(*run.comparison);
  Json warnings = Json::array();
  for (const std::string& w : run.model.warnings) warnings.push_back(w);
  summary["warnings"] = warnings;
  Json control_events = Json::array();
  for (const ControlEvent& event : run.result.control_events) {
    Json item = Json::object();
    item["time_s"] = event.time;
    item["message"] = event.message;
    control_events.push_back(item);
  }
  summary["control_events"] = control_events;
  summary["run_info"] = runInfoJson(run);
  return summary;
}

std::vector<std::string> summaryColumns() {
  return {"final_mass_kg",  "max_heel_deg",      "max_heel_time_s",
          "final_heel_deg", "final_draft_mid_m", "final_gm_t_m"};
}

std::vector<double> summaryValues(const SimulationResult& result) {
  const std::vector<OutputRow>& rows = result.rows;
  if (rows.empty())
    return std::vector<double>(summaryColumns().size(), std::numeric_limits<double>::quiet_NaN());
  const OutputRow& last = rows.back();
  const Extreme& heel = result.extremes.heel;
  return {last.mass.mass, radToDeg(heel.value),
          heel.time,      radToDeg(last.eta[kRoll]),
          last.draft_mid, last.GM_T};
}

}  // namespace shipmotion
