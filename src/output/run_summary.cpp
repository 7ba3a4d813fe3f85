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

JsonValue rowToJson(const OutputRow& row) {
  JsonValue out = JsonValue::object();
  out.set("time_s", row.time)
      .set("heel_deg", radToDeg(row.eta[kRoll]))
      .set("trim_deg", radToDeg(row.eta[kPitch]))
      .set("yaw_deg", radToDeg(row.eta[kYaw]))
      .set("z_m", row.eta[kHeave])
      .set("mass_kg", row.mass.mass)
      .set("xg_m", row.mass.p_BG.x())
      .set("yg_m", row.mass.p_BG.y())
      .set("zg_m", row.mass.p_BG.z())
      .set("draft_mid_m", row.draft_mid)
      .set("draft_fwd_m", row.draft_fwd)
      .set("draft_aft_m", row.draft_aft)
      .set("gm_t_m", row.GM_T)
      .set("gm_l_m", row.GM_L)
      .set("gm_t_fluid_m", row.GM_T - row.free_surface_correction)
      .set("hook_load_N", row.hook_load)
      .set("items_on_board", row.items_on_board);
  return out;
}

JsonValue extremeToJson(const Extreme& extreme, const char* unit) {
  JsonValue out = JsonValue::object();
  out.set(std::string("value_") + unit, extreme.value).set("time_s", extreme.time);
  return out;
}

JsonValue statusJson(const RunRecord& run) {
  JsonValue status = JsonValue::object();
  status
      .set("stop_reason", run.interrupted ? std::string("interrupted")
                                          : std::string(stopReasonName(run.result.stop_reason)))
      .set("stop_message", run.result.stop_message)
      .set("exit_code", run.exit_code)
      .set("simulated_until_s", lastTime(run.result.rows));
  return status;
}

// the plan's events, and the stop when the run ended early
JsonValue eventsJson(const RunRecord& run) {
  JsonValue events = JsonValue::array();
  for (const PlanEvent& event : listPlanEvents(*run.model.plan)) {
    JsonValue item = JsonValue::object();
    item.set("time_s", event.time).set("event", event.what);
    events.push(item);
  }
  const StopReason reason = run.result.stop_reason;
  if (reason != StopReason::kCompleted) {
    JsonValue item = JsonValue::object();
    const bool by_caller = reason == StopReason::kStoppedByCaller;
    item.set("time_s", lastTime(run.result.rows))
        .set("event",
             by_caller ? "interrupted (Ctrl-C); the run ends here" : run.result.stop_message);
    events.push(item);
  }
  return events;
}

// max heel, trim, draft and hook load (by magnitude) over every integrator step (the
// simulator's extremes) and min GM_T fluid over the rows (it needs the waterplane, which
// only a row computes); rows not empty
JsonValue extremesJson(const SimulationResult& result) {
  const std::vector<OutputRow>& rows = result.rows;
  const Extreme& heel = result.extremes.heel;
  const Extreme& trim = result.extremes.trim;
  const Extreme& draft = result.extremes.draft;
  const Extreme& hook = result.extremes.hook_load;
  Extreme gm{rows.front().GM_T - rows.front().free_surface_correction, rows.front().time};
  for (const OutputRow& r : rows) {
    const double value = r.GM_T - r.free_surface_correction;
    if (value < gm.value) gm = {value, r.time};
  }
  JsonValue extremes = JsonValue::object();
  extremes.set("max_heel", extremeToJson({radToDeg(heel.value), heel.time}, "deg"))
      .set("max_trim", extremeToJson({radToDeg(trim.value), trim.time}, "deg"))
      .set("max_draft", extremeToJson(draft, "m"))
      .set("min_gm_t_fluid", extremeToJson(gm, "m"))
      .set("max_hook_load", extremeToJson(hook, "N"));
  return extremes;
}

JsonValue modelJson(const ScenarioModel& model) {
  const Vector6& linear = model.vessel.damping.linear;
  const double start_heel =
      rollPitchYawFromRotation(toSimTKRotation(model.options.initial_pose.R_WB))[0];
  JsonValue out = JsonValue::object();
  out.set("hull", model.vessel.mesh->source)
      .set("roll_damping_from_ratio_N_m_s_rad", model.roll_damping_from_ratio)
      .set("damping_linear",
           JsonValue::numbers(std::vector<double>(linear.data(), linear.data() + 6)))
      .set("start_heel_deg", radToDeg(start_heel))
      .set("start_z_m", model.options.initial_pose.p_WBo.z());
  return out;
}

JsonValue runInfoJson(const RunRecord& run) {
  JsonValue run_info = JsonValue::object();
  run_info.set("version", SHIPMOTION_VERSION)
      .set("integrator", run.model.options.integrator)
      .set("accuracy", run.model.options.accuracy)
      .set("output_rows", static_cast<long>(run.result.rows.size()))
      .set("event_times_handled", static_cast<long>(run.result.event_times.size()))
      .set("steps", run.result.steps)
      .set("force_evaluations", run.result.force_evaluations)
      .set("wall_time_s", run.result.wall_time);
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

JsonValue makeStartSummary(const Scenario& scenario) {
  JsonValue summary = JsonValue::object();
  summary.set("name", scenario.name);
  summary.set("scenario", scenarioToJson(scenario));
  return summary;
}

JsonValue makeRunSummary(const RunRecord& run) {
  const std::vector<OutputRow>& rows = run.result.rows;
  JsonValue summary = makeStartSummary(run.scenario);
  summary.set("status", statusJson(run));
  summary.set("events", eventsJson(run));
  if (!rows.empty()) {
    summary.set("final", rowToJson(rows.back()));
    summary.set("extremes", extremesJson(run.result));
  }
  summary.set("static_equilibrium", run.conditions.json);
  summary.set("model", modelJson(run.model));
  if (run.comparison) summary.set("comparison", comparisonToJson(*run.comparison));
  JsonValue warnings = JsonValue::array();
  for (const std::string& w : run.model.warnings) warnings.push(w);
  summary.set("warnings", warnings);
  JsonValue control_events = JsonValue::array();
  for (const ControlEvent& event : run.result.control_events) {
    JsonValue item = JsonValue::object();
    item.set("time_s", event.time).set("message", event.message);
    control_events.push(item);
  }
  summary.set("control_events", control_events);
  summary.set("run_info", runInfoJson(run));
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
