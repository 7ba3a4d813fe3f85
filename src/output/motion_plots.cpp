#include "src/output/motion_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>

#include "src/core/conventions.h"
#include "src/output/axis_range.h"

namespace shipmotion {

namespace {

constexpr int kColourFrequencyDomain = 5;  // sky blue (report.h's palette): the BEM data's RAO

// one compared motion: its plot and its channel in the comparison (0 roll, 1 pitch,
// 2 heave)
struct Motion {
  const char* title;
  const char* y_label;
  int channel;
};

// with controllers: the run with every controller off (orange) and, on its channel, model B
// of the closed loop (reddish purple)
template <typename ToPlotUnit>
void addControlCurves(const ControlComparison& control, int c, const ToPlotUnit& toPlotUnit,
                      std::vector<MotionCurve>& curves) {
  MotionCurve free{"uncontrolled run (model C)", {}, false, 3};
  for (const Vector3& m : control.uncontrolled) free.y.push_back(toPlotUnit(m[c]));
  curves.push_back(free);
  if (!control.closed_loop.error.empty() || control.closed_loop_channel != c) return;
  MotionCurve loop{control.closed_loop.label, {}, false, 4};
  for (const Vector3& m : control.closed_loop.motion) loop.y.push_back(toPlotUnit(m[c]));
  curves.push_back(loop);
}

// the simulation's curve and every model's that ran, in the plot's unit: roll and pitch
// absolute (the equilibrium added back), deg; heave as the models see it with compare (the
// hull point at G of t = 0), z of Bo without
std::vector<MotionCurve> motionCurves(const RunRecord& run, int c) {
  const FloatingEquilibrium& eq = run.model.initial_table.equilibrium;
  const Vector3 eq_motion(eq.roll, eq.pitch, 0.0);
  const auto toPlotUnit = [&](double value) {
    return c < 2 ? radToDeg(value + eq_motion[c]) : value;
  };
  std::vector<MotionCurve> curves = {{"simulation (model C)", {}, false}};
  if (run.comparison) {
    for (const Vector3& m : run.comparison->simulation) curves[0].y.push_back(toPlotUnit(m[c]));
    for (const ModelRun& model : run.comparison->models) {
      if (!model.error.empty()) continue;
      MotionCurve curve{model.label, {}, model.name == "paper"};
      if (model.name == "frequency_domain") curve.colour = kColourFrequencyDomain;
      for (const Vector3& m : model.motion) curve.y.push_back(toPlotUnit(m[c]));
      curves.push_back(curve);
    }
    if (run.comparison->control) addControlCurves(*run.comparison->control, c, toPlotUnit, curves);
  } else {
    const int dof = c == 0 ? kRoll : c == 1 ? kPitch : kHeave;
    for (const OutputRow& r : run.result.rows)
      curves[0].y.push_back(dof == kHeave ? r.eta[kHeave] : radToDeg(r.eta[dof]));
  }
  return curves;
}

// the early window where model A can hold: 10 % of the run or three natural periods,
// whichever is shorter; none when it holds fewer than 10 rows
void addEarlyPlot(const RunRecord& run, const Motion& motion, const std::vector<double>& time,
                  const std::vector<MotionCurve>& curves, std::vector<ReportBlock>& plots) {
  const double t_last = time.empty() ? 0.0 : time.back();
  const double period = run.comparison->natural_periods[motion.channel];
  double t_early = 0.1 * t_last;
  std::string why = "10 % of the run";
  if (std::isfinite(period) && 3.0 * period < t_early) {
    t_early = 3.0 * period;
    why = "three natural periods of model B, T = " + formatShort(period) + " s";
  }
  const long early_rows =
      std::count_if(time.begin(), time.end(), [&](double t) { return t <= t_early + 1e-9; });
  if (early_rows < 10) return;
  plots.push_back(makeMotionPlot(
      std::string(motion.title) + ", first " + formatShort(t_early) + " s", motion.y_label, time,
      curves, t_early,
      "The early times (" + why +
          "), where model A can hold: it has no restoring, so it "
          "follows the simulation only for times well below the natural period after a load "
          "change."));
}

// with BEM data and waves: from when the frequency-domain model is drawn
std::string frequencyDomainCaption(const RunRecord& run) {
  if (!run.comparison) return "";
  for (const ModelRun& model : run.comparison->models) {
    if (model.name != "frequency_domain" || !model.error.empty()) continue;
    return "The frequency-domain model (the RAO of the BEM data, summed over the wave "
           "components) is drawn from t = " +
           formatShort(model.applies_from) +
           " s, the steady part where it applies: after the ramp-in and four periods of the "
           "longest wave component.";
  }
  return "";
}

}  // namespace

std::string formatShort(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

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
    // the models dashed over the solid simulation, each in its role's colour
    const bool is_model = &curve != &curves.front();
    const int colour = curve.colour >= 0 ? curve.colour
                       : !is_model       ? kColourSimulation
                       : curve.grows     ? kColourModelA
                                         : kColourModelB;
    plot.series.push_back({curve.name, t, std::vector<double>(curve.y.begin(), curve.y.begin() + n),
                           is_model, colour});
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
    // a 10 % margin, and at least the unit's minimum span about the centre
    const double min_span = calcMinimumSpan(y_label, std::max(std::abs(lo), std::abs(hi)));
    std::tie(lo, hi) = widenToSpan(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo), min_span);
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

std::vector<ReportBlock> makeMotionPlots(const RunRecord& run) {
  const bool compare = run.comparison != nullptr;
  const Motion motions[] = {
      {"Roll (heel)", "roll (deg)", 0},
      {compare ? "Heave of the hull point at G(t = 0), from the equilibrium at t = 0"
               : "Heave: z of Bo (keel at midship)",
       compare ? "heave (m)" : "z (m)", 2},
      {"Pitch (trim)", "pitch (deg)", 1}};
  std::vector<double> time;
  for (const OutputRow& r : run.result.rows) time.push_back(r.time);
  const double t_last = time.empty() ? 0.0 : time.back();
  std::vector<ReportBlock> plots;
  const std::string caption = frequencyDomainCaption(run);
  for (const Motion& motion : motions) {
    const std::vector<MotionCurve> curves = motionCurves(run, motion.channel);
    plots.push_back(makeMotionPlot(motion.title, motion.y_label, time, curves, t_last, caption));
    const bool has_model_a =
        std::any_of(curves.begin(), curves.end(), [](const MotionCurve& m) { return m.grows; });
    if (has_model_a) addEarlyPlot(run, motion, time, curves, plots);
  }
  return plots;
}

}  // namespace shipmotion
