// run, compare and hydrostatics: scenario -> model (scenario_model.h) -> simulation and the
// analytical models -> result files. Everything a run needs lives on its stack (sweeps run
// cases in parallel).
#include "src/app/commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

#include "src/output/comparison.h"
#include "src/core/output_files.h"
#include "src/output/progress_bar.h"
#include "src/output/report.h"
#include "src/output/results_writer.h"
#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

namespace {

std::string stopReasonName(StopReason reason) {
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

struct Event {
  double time;  // s
  std::string what;
};

// the cargo plan's events, in time order
std::vector<Event> listEvents(const CargoPlan& plan) {
  std::vector<Event> events;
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
                   [](const Event& a, const Event& b) { return a.time < b.time; });
  return events;
}

// max |value| of one quantity over the rows, with its signed value and time
struct Extreme {
  double value = 0.0, time = 0.0;
};

template <typename Get>
Extreme findExtreme(const std::vector<OutputRow>& rows, Get get) {
  Extreme extreme;
  for (const OutputRow& row : rows) {
    const double value = get(row);
    if (std::abs(value) > std::abs(extreme.value)) extreme = {value, row.time};
  }
  return extreme;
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

// the loading conditions before and after loading: tables, curves, JSON
struct StaticConditions {
  HydrostaticTable before;
  std::vector<GzPoint> before_curve;
  MassProperties after_loading;
  double after_time = 0.0;  // s
  HydrostaticTable after;
  std::vector<GzPoint> after_curve;
  std::string after_error;  // no equilibrium after loading (the run may still show why)
  JsonValue json;
};

StaticConditions computeStaticConditions(const Scenario& scenario, const HullMesh& mesh,
                                         const CargoPlan& plan, const MassProperties& lightship) {
  const double rho = scenario.environment.water_density;
  const double g = scenario.environment.gravity;
  StaticConditions out;
  const MassProperties before = calcSupportedLoading(plan, lightship, 0.0, 0.0);
  try {
    out.before = computeHydrostaticTable(mesh, before, rho, g, plan.calcFreeSurfaceMoment(0.0));
    out.before_curve = calcGzCurve(mesh, before, rho, g);
  } catch (const std::exception& error) {
    throw ScenarioError(scenario.file + ": the loading condition at t = 0: " + error.what());
  }
  out.after_loading = calcAllOnBoardLoading(plan, lightship, &out.after_time);
  double t_tanks = out.after_time;
  for (const BallastTransfer& transfer : plan.getTransfers())
    t_tanks = std::max(t_tanks, transfer.end());
  try {
    out.after = computeHydrostaticTable(mesh, out.after_loading, rho, g,
                                        plan.calcFreeSurfaceMoment(t_tanks));
    out.after_curve = calcGzCurve(mesh, out.after_loading, rho, g);
  } catch (const std::exception& error) {
    out.after_error = error.what();
  }
  JsonValue before_json = hydrostaticTableToJson(out.before, before, out.before_curve);
  before_json.setFirst("time_s", 0.0);
  JsonValue after_json = JsonValue::object();
  if (out.after_error.empty()) {
    after_json = hydrostaticTableToJson(out.after, out.after_loading, out.after_curve);
  } else {
    after_json.set("error", out.after_error);
  }
  after_json.setFirst("time_s", std::max(out.after_time, t_tanks));
  after_json.set("note",
                 "every cargo item on board (unloads ignored), tank water after the last "
                 "transfer");
  out.json = JsonValue::object();
  out.json.set("before_loading", before_json).set("after_loading", after_json);
  return out;
}

ReportPlot makeGzPlot(const StaticConditions& conditions) {
  ReportPlot plot{"Righting lever (GZ) at constant displacement", "heel (deg)", "GZ (m)", {}};
  PlotSeries before{"t = 0", {}, {}};
  for (const GzPoint& p : conditions.before_curve) {
    before.x.push_back(radToDeg(p.heel));
    before.y.push_back(p.GZ);
  }
  plot.series.push_back(before);
  if (!conditions.after_curve.empty()) {
    PlotSeries after{"all cargo on board", {}, {}};
    for (const GzPoint& p : conditions.after_curve) {
      after.x.push_back(radToDeg(p.heel));
      after.y.push_back(p.GZ);
    }
    plot.series.push_back(after);
  }
  return plot;
}

ReportTable makeLoadingTable(const StaticConditions& conditions) {
  ReportTable table{{"quantity", "t = 0", "all cargo on board"}, {}};
  const auto row = [&](const std::string& name, double before, double after) {
    table.rows.push_back({name, formatNumber(before),
                          conditions.after_error.empty() ? formatNumber(after) : "-"});
  };
  const HydrostaticTable& b = conditions.before;
  const HydrostaticTable& a = conditions.after;
  row("displacement (t)", b.displacement / 1000.0, a.displacement / 1000.0);
  row("draft at midship (m)", b.draft_mid, a.draft_mid);
  row("heel (deg)", radToDeg(b.heel), radToDeg(a.heel));
  row("trim (deg)", radToDeg(b.trim), radToDeg(a.trim));
  row("KG (m)", b.KG, a.KG);
  row("KB (m)", b.KB, a.KB);
  row("BM_T (m)", b.BM_T, a.BM_T);
  row("GM_T solid (m)", b.GM_T, a.GM_T);
  row("GM_T fluid (m)", b.GM_T_fluid, a.GM_T_fluid);
  row("GM_L (m)", b.GM_L, a.GM_L);
  row("TPC (t/cm)", b.TPC, a.TPC);
  row("MCT1cm (t m/cm)", b.MCT1cm, a.MCT1cm);
  return table;
}

// a number for a sentence: three significant digits
std::string formatShort(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

// one curve of a motion plot, at the plot's times
struct MotionCurve {
  std::string name;
  std::vector<double> y;
  bool grows = false;  // model A: no restoring, grows without bound; does not set the y-range
};

// a time history of one motion over t <= t_to (the whole run when t_to is the last time).
// With model A among the curves, the y-range is that of the others (the simulation, model
// B) with a 10 % margin, model A is clipped to it, and the caption says when it leaves.
ReportPlot makeMotionPlot(const std::string& title, const std::string& y_label,
                          const std::vector<double>& time, const std::vector<MotionCurve>& curves,
                          double t_to, std::string caption) {
  ReportPlot plot{title, "time (s)", y_label, {}};
  size_t n = 0;
  while (n < time.size() && time[n] <= t_to + 1e-9) ++n;
  const std::vector<double> t(time.begin(), time.begin() + n);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::string scale_names;
  bool any_grows = false;
  for (const MotionCurve& curve : curves) {
    // the models dashed over the solid simulation
    const bool is_model = &curve != &curves.front();
    plot.series.push_back(
        {curve.name, t, std::vector<double>(curve.y.begin(), curve.y.begin() + n), is_model});
    if (curve.grows) {
      any_grows = true;
      continue;
    }
    scale_names += (scale_names.empty() ? "" : " and ") + curve.name;
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(curve.y[i])) continue;
      lo = std::min(lo, curve.y[i]);
      hi = std::max(hi, curve.y[i]);
    }
  }
  if (n > 0 && n < time.size()) plot.x_range = AxisRange(t.front(), t.back());
  if (any_grows && lo <= hi) {
    const double margin =
        std::max(0.1 * (hi - lo), 1e-3 * std::max({1.0, std::abs(lo), std::abs(hi)}));
    lo -= margin;
    hi += margin;
    plot.y_range = AxisRange(lo, hi);
    std::string clip_text;
    for (const MotionCurve& curve : curves) {
      if (!curve.grows) continue;
      size_t i = 0;
      while (i < n && curve.y[i] >= lo && curve.y[i] <= hi) ++i;
      const std::string who = curve.name.substr(0, curve.name.find(" ("));
      clip_text += (clip_text.empty() ? "" : "; ") + who +
                   (i < n ? " leaves the plot at t = " + formatShort(t[i]) + " s"
                          : " stays within the plot");
    }
    caption += (caption.empty() ? "" : " ") + std::string("The y-range is that of the ") +
               scale_names + "; " + clip_text + ".";
  }
  plot.caption = caption;
  return plot;
}

struct RunFiles {
  std::string timeseries, comparison, summary, report;
};

}  // namespace

std::vector<std::string> summaryColumns() {
  return {"final_mass_kg", "max_heel_deg", "max_heel_time_s", "final_heel_deg",
          "final_draft_mid_m", "final_gm_t_m"};
}

RunOutcome runScenario(const Scenario& scenario, const RunOptions& options) {
  // every input check before anything is written
  ScenarioModel model = buildScenarioModel(scenario);
  ProgressBar bar("simulating " + scenario.name, scenario.simulation.duration, options.progress);
  // every recorded row: the progress bar, and Ctrl-C stops the run at that row
  model.options.observer = [&bar, &options](const OutputRow& row) {
    bar.update(row.time);
    return !(options.interrupted && options.interrupted->load());
  };
  std::unique_ptr<ShipSystem> ship;
  try {
    ship = std::make_unique<ShipSystem>(model.vessel);
  } catch (const std::invalid_argument& error) {
    throw ScenarioError(scenario.file + ": " + error.what());
  }
  const StaticConditions conditions =
      computeStaticConditions(scenario, *model.vessel.mesh, *model.plan, model.vessel.lightship);

  RunOutcome outcome;
  outcome.warnings = model.warnings;
  const std::filesystem::path dir(options.out_dir);
  RunFiles files{(dir / "timeseries.csv").string(), (dir / "comparison.csv").string(),
                 (dir / "summary.json").string(), (dir / "report.html").string()};
  JsonValue summary = JsonValue::object();
  summary.set("name", scenario.name);
  summary.set("scenario", scenarioToJson(scenario));
  writeSummary(files.summary, summary, false);

  const SimulationResult result = simulate(*ship, model.options);
  bar.finish();
  const bool interrupted = options.interrupted && options.interrupted->load();
  const std::vector<OutputRow>& rows = result.rows;

  makeTimeSeriesTable(model, rows).write(files.timeseries);
  outcome.files.push_back(files.timeseries);

  ComparisonResult comparison;
  const bool compare = options.compare && !scenario.compare.empty() && !rows.empty();
  if (compare) {
    comparison = compareWithModels(scenario, model, rows);
    makeComparisonTable(comparison).write(files.comparison);
    outcome.files.push_back(files.comparison);
  }

  // status, events, final and extreme values
  const bool stopped = result.stop_reason != StopReason::kCompleted;
  outcome.exit_code = interrupted ? kExitInterrupted : stopped ? kExitPhysicalStop : kExitOk;
  if (interrupted) {
    outcome.message = "interrupted; the files written are marked incomplete";
  } else if (stopped) {
    outcome.message = result.stop_message;
  }
  JsonValue status = JsonValue::object();
  status.set("stop_reason", interrupted ? std::string("interrupted")
                                        : stopReasonName(result.stop_reason))
      .set("stop_message", result.stop_message)
      .set("exit_code", outcome.exit_code)
      .set("simulated_until_s", rows.empty() ? 0.0 : rows.back().time);
  summary.set("status", status);

  JsonValue events = JsonValue::array();
  for (const Event& event : listEvents(*model.plan)) {
    JsonValue item = JsonValue::object();
    item.set("time_s", event.time).set("event", event.what);
    events.push(item);
  }
  if (stopped) {
    JsonValue item = JsonValue::object();
    const bool by_caller = result.stop_reason == StopReason::kStoppedByCaller;
    item.set("time_s", rows.empty() ? 0.0 : rows.back().time)
        .set("event", by_caller ? "interrupted (Ctrl-C); the run ends here" : result.stop_message);
    events.push(item);
  }
  summary.set("events", events);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  outcome.summary.assign(summaryColumns().size(), nan);
  if (!rows.empty()) {
    const OutputRow& last = rows.back();
    summary.set("final", rowToJson(last));
    const Extreme heel = findExtreme(rows, [](const OutputRow& r) { return r.eta[kRoll]; });
    const Extreme trim = findExtreme(rows, [](const OutputRow& r) { return r.eta[kPitch]; });
    const Extreme draft = findExtreme(rows, [](const OutputRow& r) {
      return std::max({r.draft_mid, r.draft_fwd, r.draft_aft});
    });
    const Extreme hook = findExtreme(rows, [](const OutputRow& r) { return r.hook_load; });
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
    summary.set("extremes", extremes);
    outcome.summary = {last.mass.mass, radToDeg(heel.value), heel.time,
                       radToDeg(last.eta[kRoll]), last.draft_mid, last.GM_T};
  }
  summary.set("static_equilibrium", conditions.json);

  JsonValue model_json = JsonValue::object();
  model_json.set("hull", model.vessel.mesh->source)
      .set("roll_damping_from_ratio_N_m_s_rad", model.roll_damping_from_ratio)
      .set("damping_linear", JsonValue::numbers(std::vector<double>(
                                 model.vessel.damping.linear.data(),
                                 model.vessel.damping.linear.data() + 6)))
      .set("start_heel_deg", radToDeg(rollPitchYawFromRotation(toSimTKRotation(
                                 model.options.initial_pose.R_WB))[0]))
      .set("start_z_m", model.options.initial_pose.p_WBo.z());
  summary.set("model", model_json);
  if (compare) summary.set("comparison", comparisonToJson(comparison));
  JsonValue warnings = JsonValue::array();
  for (const std::string& w : model.warnings) warnings.push(w);
  summary.set("warnings", warnings);

  JsonValue run_info = JsonValue::object();
  run_info.set("version", SHIPMOTION_VERSION)
      .set("integrator", model.options.integrator)
      .set("accuracy", model.options.accuracy)
      .set("output_rows", static_cast<long>(rows.size()))
      .set("event_times_handled", static_cast<long>(result.event_times.size()))
      .set("steps", result.steps)
      .set("force_evaluations", result.force_evaluations)
      .set("wall_time_s", result.wall_time);
  summary.set("run_info", run_info);
  writeSummary(files.summary, summary, !interrupted);
  outcome.files.push_back(files.summary);

  if (options.report && !interrupted) {
    const FloatingEquilibrium& eq = model.initial_table.equilibrium;
    std::vector<double> time;
    for (const OutputRow& r : rows) time.push_back(r.time);
    const auto series = [&](const std::string& name, auto get) {
      PlotSeries s{name, time, {}};
      for (const OutputRow& r : rows) s.y.push_back(get(r));
      return s;
    };
    // roll, heave and pitch of the simulation and the models over the whole run and, with
    // model A, over the early times where model A holds
    const Vector3 eq_motion(eq.roll, eq.pitch, 0.0);
    struct Motion {
      const char* title;
      const char* y_label;
      int channel;  // compared channel: 0 roll, 1 pitch, 2 heave
    };
    const Motion motions[] = {
        {"Roll (heel)", "roll (deg)", 0},
        {compare ? "Heave of the hull point at G(t = 0), from the equilibrium at t = 0"
                 : "Heave: z of Bo (keel at midship)",
         compare ? "heave (m)" : "z (m)", 2},
        {"Pitch (trim)", "pitch (deg)", 1}};
    std::vector<ReportBlock> motion_plots;
    for (const Motion& motion : motions) {
      const int c = motion.channel;
      // roll and pitch absolute (the equilibrium added back), deg; heave as the models see
      // it with compare (the hull point at G of t = 0), z of Bo without
      const auto toPlotUnit = [&](double value) {
        return c < 2 ? radToDeg(value + eq_motion[c]) : value;
      };
      std::vector<MotionCurve> curves = {{"simulation (model C)", {}, false}};
      if (compare) {
        for (const Vector3& m : comparison.simulation) curves[0].y.push_back(toPlotUnit(m[c]));
      } else {
        const int dof = c == 0 ? kRoll : c == 1 ? kPitch : kHeave;
        for (const OutputRow& r : rows)
          curves[0].y.push_back(dof == kHeave ? r.eta[kHeave] : radToDeg(r.eta[dof]));
      }
      for (const ModelRun& run : comparison.models) {
        if (!run.error.empty()) continue;
        MotionCurve curve{run.label, {}, run.name == "paper"};
        for (const Vector3& m : run.motion) curve.y.push_back(toPlotUnit(m[c]));
        curves.push_back(curve);
      }
      const double t_last = time.empty() ? 0.0 : time.back();
      motion_plots.push_back(
          makeMotionPlot(motion.title, motion.y_label, time, curves, t_last, ""));
      const bool has_model_a = std::any_of(curves.begin(), curves.end(),
                                           [](const MotionCurve& m) { return m.grows; });
      if (!has_model_a) continue;
      // the early window: 10 % of the run or three natural periods, whichever is shorter
      const double period = comparison.natural_periods[c];
      double t_early = 0.1 * t_last;
      std::string why = "10 % of the run";
      if (std::isfinite(period) && 3.0 * period < t_early) {
        t_early = 3.0 * period;
        why = "three natural periods of model B, T = " + formatShort(period) + " s";
      }
      const long early_rows = std::count_if(time.begin(), time.end(),
                                            [&](double t) { return t <= t_early + 1e-9; });
      if (early_rows < 10) continue;
      motion_plots.push_back(makeMotionPlot(
          std::string(motion.title) + ", first " + formatShort(t_early) + " s", motion.y_label,
          time, curves, t_early,
          "The early times (" + why + "), where model A can hold: it has no restoring, so it "
          "follows the simulation only for times well below the natural period after a load "
          "change."));
    }
    ReportPlot drafts{"Drafts", "time (s)", "draft (m)",
                      {series("midship", [](const OutputRow& r) { return r.draft_mid; }),
                       series("forward", [](const OutputRow& r) { return r.draft_fwd; }),
                       series("aft", [](const OutputRow& r) { return r.draft_aft; })}};
    ReportPlot gm{"Metacentric height", "time (s)", "GM (m)",
                  {series("GM_T solid", [](const OutputRow& r) { return r.GM_T; }),
                   series("GM_T fluid", [](const OutputRow& r) {
                     return r.GM_T - r.free_surface_correction;
                   })}};
    ReportPlot mass{"Mass on board and crane hook load", "time (s)", "t",
                    {series("vessel mass", [](const OutputRow& r) { return r.mass.mass / 1000.0; }),
                     series("hook load / g", [&](const OutputRow& r) {
                       return r.hook_load / scenario.environment.gravity / 1000.0;
                     })}};

    std::vector<ReportSection> sections;
    std::string status_text =
        "Simulated " + formatNumber(rows.empty() ? 0.0 : rows.back().time) + " s of " +
        formatNumber(scenario.simulation.duration) + " s in " + formatNumber(result.wall_time) +
        " s of wall time (" + std::to_string(result.steps) + " integrator steps, " +
        model.options.integrator + ").";
    if (stopped) status_text += " The run stopped early: " + result.stop_message + ".";
    std::vector<ReportBlock> status_blocks = {ReportText{status_text, false}};
    for (const std::string& w : model.warnings) status_blocks.push_back(ReportText{"Note: " + w, false});
    sections.push_back({"Result", status_blocks});

    ReportKeyValues vessel;
    vessel.rows = {{"scenario file", scenario.file},
                   {"description", scenario.description},
                   {"hull", model.vessel.mesh->source},
                   {"lightship mass (kg)", formatNumber(scenario.vessel.mass)},
                   {"lightship KG (m)", formatNumber(scenario.vessel.centre_of_gravity.z())},
                   {"roll damping from the damping ratio (N m s/rad)",
                    formatNumber(model.roll_damping_from_ratio)},
                   {"duration (s)", formatNumber(scenario.simulation.duration)},
                   {"integrator", model.options.integrator + ", accuracy " +
                                      formatNumber(model.options.accuracy)}};
    ReportTable cargo{{"name", "mass (kg)", "x (m)", "y (m)", "z (m)", "load at (s)",
                       "hand-over (s)", "unload at (s)"},
                      {}};
    for (const CargoSpec& c : scenario.cargo)
      cargo.rows.push_back({c.name, formatNumber(c.mass), formatNumber(c.centre_of_gravity.x()),
                            formatNumber(c.centre_of_gravity.y()),
                            formatNumber(c.centre_of_gravity.z()), formatNumber(c.load.time),
                            formatNumber(c.load.duration),
                            c.unload ? formatNumber(c.unload->time) : "-"});
    std::vector<ReportBlock> scenario_blocks = {vessel};
    if (!cargo.rows.empty()) scenario_blocks.push_back(cargo);
    if (!scenario.loads.empty()) {
      ReportTable loads{{"load", "value (as written)"}, {}};
      for (const LoadSpec& l : scenario.loads) loads.rows.push_back({l.name, l.value_input});
      scenario_blocks.push_back(loads);
    }
    sections.push_back({"Scenario", scenario_blocks});
    std::vector<ReportBlock> loading_blocks = {makeLoadingTable(conditions), makeGzPlot(conditions)};
    if (!conditions.after_error.empty())
      loading_blocks.push_back(
          ReportText{"No equilibrium with all cargo on board: " + conditions.after_error, false});
    sections.push_back({"Loading condition", loading_blocks});
    std::vector<ReportBlock> history_blocks = motion_plots;
    history_blocks.insert(history_blocks.end(), {drafts, gm, mass});
    sections.push_back({"Time histories", history_blocks});

    if (compare) {
      ReportTable errors{{"model", "channel", "window", "t (s)", "max |model - sim|", "RMS",
                          "max |sim|"},
                         {}};
      for (const ErrorMetric& m : comparison.metrics)
        errors.rows.push_back({m.model, m.channel, m.window,
                               formatNumber(m.t_start) + " - " + formatNumber(m.t_end),
                               formatNumber(m.max_abs), formatNumber(m.rms),
                               formatNumber(m.sim_max_abs)});
      std::vector<ReportBlock> blocks = {
          ReportText{"Motions relative to the equilibrium at t = 0; errors in deg (roll, "
                     "pitch) and m (heave).",
                     false},
          errors, ReportText{comparison.validity, false}};
      for (const ModelRun& run : comparison.models) {
        blocks.push_back(ReportText{run.validity, false});
        if (!run.error.empty())
          blocks.push_back(ReportText{run.label + " could not be run: " + run.error, false});
      }
      sections.push_back({"Comparison with the analytical models", blocks});
    }
    ReportTable event_table{{"time (s)", "event"}, {}};
    for (const Event& e : listEvents(*model.plan))
      event_table.rows.push_back({formatNumber(e.time), e.what});
    if (!event_table.rows.empty()) sections.push_back({"Events", {event_table}});

    const ReportStatus report_status =
        writeReport(files.report, "shipmotion: " + scenario.name, sections);
    outcome.warnings.insert(outcome.warnings.end(), report_status.warnings.begin(),
                            report_status.warnings.end());
    outcome.files.push_back(files.report);
  }
  return outcome;
}

RunOutcome computeHydrostatics(const Scenario& scenario, const RunOptions& options) {
  const HullMesh mesh = buildHullMesh(scenario);
  const CargoPlan plan = buildCargoPlan(scenario);
  MassProperties lightship;
  lightship.mass = scenario.vessel.mass;
  lightship.p_BG = scenario.vessel.centre_of_gravity;
  lightship.I_G_B = scenario.vessel.inertia;
  const StaticConditions conditions = computeStaticConditions(scenario, mesh, plan, lightship);

  RunOutcome outcome;
  const std::filesystem::path dir(options.out_dir);
  const std::string json_path = (dir / "hydrostatics.json").string();
  const std::string curve_path = (dir / "gz_curve.csv").string();
  // the condition at t = 0 at the top level, the one after loading under after_loading
  JsonValue json = *conditions.json.find("before_loading");
  json.setFirst("name", scenario.name);
  json.set("after_loading", *conditions.json.find("after_loading"));
  writeJsonFile(json_path, json);

  CsvTable curve({"heel_deg", "gz_m", "gz_after_loading_m"});
  for (size_t i = 0; i < conditions.before_curve.size(); ++i) {
    const double after = i < conditions.after_curve.size()
                             ? conditions.after_curve[i].GZ
                             : std::numeric_limits<double>::quiet_NaN();
    curve.addRow({radToDeg(conditions.before_curve[i].heel), conditions.before_curve[i].GZ, after});
  }
  curve.write(curve_path);
  outcome.files = {json_path, curve_path};
  if (!conditions.after_error.empty())
    outcome.warnings.push_back("no equilibrium with all cargo on board: " + conditions.after_error);
  return outcome;
}

}  // namespace shipmotion
