// The report's section on Fig. 4: the time histories of roll, heave, pitch and yaw of the
// study case in models A, B and C, against model B's static values.
#include "src/paper/paper_figures_report.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "src/paper/paper_figures_common.h"

namespace shipmotion {
namespace paper_figures_detail {

namespace {

constexpr double kDegPerRad = radToDeg(1.0);

// mean of channel dof of history over [t0, t1]
double windowMean(const MotionHistory& h, int dof, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < h.time.size(); ++i) {
    if (h.time[i] < t0 - 1e-12 || h.time[i] > t1 + 1e-12) continue;
    sum += h.eta[i][dof];
    ++n;
  }
  return n > 0 ? sum / n : kNaN;
}

double maxAbs(const MotionHistory& h, int dof) {
  double m = 0.0;
  for (const Vector6& eta : h.eta) m = std::max(m, std::abs(eta[dof]));
  return m;
}

// model A, unbounded without restoring, is drawn up to 3 times the largest |value| of B and C
double modelALimit(const PaperFigure4& f, int dof) {
  return 3.0 * std::max(maxAbs(f.model_b, dof), maxAbs(f.model_c, dof));
}

// "A .., B .., C ..": value(history) of each model
template <class Value>
std::string byModel(const PaperFigure4& f, Value value) {
  return "A " + value(f.model_a) + ", B " + value(f.model_b) + ", C " + value(f.model_c);
}

// channel dof of the three models up to t_max, scaled; model A only while |value| < a_limit
// (a_limit NaN: always)
ReportPlot historyPlot(const std::string& title, const std::string& y_label, double scale,
                       const PaperFigure4& f, int dof, double t_max, double a_limit) {
  ReportPlot plot;
  plot.title = title;
  plot.x_label = "time (s)";
  plot.y_label = y_label;
  const std::string a_name = std::isfinite(a_limit)
                                 ? "model A (drawn while |value| < " + sig(a_limit * scale) + ")"
                                 : "model A";
  PlotSeries a{a_name, {}, {}}, b{"model B", {}, {}}, c{"model C (Simbody)", {}, {}};
  for (size_t i = 0; i < f.model_c.time.size(); ++i) {
    const double t = f.model_c.time[i];
    if (t > t_max + 1e-9) break;
    const double value_a = f.model_a.eta[i][dof];
    a.x.push_back(t);
    a.y.push_back(std::abs(value_a) < a_limit || !std::isfinite(a_limit) ? value_a * scale : kNaN);
    b.x.push_back(t);
    b.y.push_back(f.model_b.eta[i][dof] * scale);
    c.x.push_back(t);
    c.y.push_back(f.model_c.eta[i][dof] * scale);
  }
  // the report's roles: simulation solid, model A, model B dashed
  a.colour = kColourModelA;
  b.colour = kColourModelB;
  b.dashed = true;
  c.colour = kColourSimulation;
  plot.series = {a, b, c};
  return plot;
}

void addFig4Plots(const PaperFigure4& f, ReportSection& section) {
  const double t_end = f.model_c.time.back();
  const double early = std::min(t_end, 10.0);
  section.blocks.push_back(historyPlot("Roll, first " + secs(early) + " s", "roll (deg)",
                                       kDegPerRad, f, kRoll, early, kNaN));
  section.blocks.push_back(
      historyPlot("Roll", "roll (deg)", kDegPerRad, f, kRoll, t_end, modelALimit(f, kRoll)));
  section.blocks.push_back(
      historyPlot("Heave of G (z up)", "z (m)", 1.0, f, kHeave, t_end, modelALimit(f, kHeave)));
  section.blocks.push_back(historyPlot("Pitch (the paper's falling 'trim'; positive bow down)",
                                       "pitch (deg)", kDegPerRad, f, kPitch, t_end,
                                       modelALimit(f, kPitch)));
  section.blocks.push_back(historyPlot("Yaw (the paper's phi, rotation about z)", "yaw (deg)",
                                       kDegPerRad, f, kYaw, t_end, kNaN));
}

// the final values against model B's static ones, and the means over the last roll period
ReportKeyValues fig4Values(const PaperFigure4& f, const LoadedRoll& roll) {
  const double t_end = f.model_c.time.back();
  const double t_window = std::max(0.0, t_end - roll.period);
  const std::string at_end = " at " + secs(t_end) + " s";
  const auto final_deg = [](int dof) {
    return [dof](const MotionHistory& h) { return deg(h.eta.back()[dof]); };
  };
  const auto final_heave = [](const MotionHistory& h) { return len(h.eta.back()[kHeave]) + " m"; };
  const auto largest_yaw = [](const MotionHistory& h) { return deg(maxAbs(h, kYaw)); };
  ReportKeyValues k;
  k.rows.emplace_back("static heel (M_kr + P y) / (rho g V' GM_T')",
                      deg(roll.static_heel) + " (GM_T' = " + len(roll.GM_T) + " m)");
  k.rows.emplace_back(
      "mean roll over the last roll period (" + secs(t_window) + " - " + secs(t_end) + " s)",
      "B " + deg(windowMean(f.model_b, kRoll, t_window, t_end)) + ", C " +
          deg(windowMean(f.model_c, kRoll, t_window, t_end)));
  k.rows.emplace_back("roll" + at_end, byModel(f, final_deg(kRoll)));
  k.rows.emplace_back("roll period (B)", secs(roll.period) + " s");
  k.rows.emplace_back("static sinkage P / (rho g A_wp)", len(roll.sinkage) + " m");
  k.rows.emplace_back("heave" + at_end, byModel(f, final_heave));
  k.rows.emplace_back("static pitch P x / C55", deg(roll.static_pitch));
  k.rows.emplace_back("pitch" + at_end, byModel(f, final_deg(kPitch)));
  k.rows.emplace_back("largest |yaw|", byModel(f, largest_yaw));
  return k;
}

ReportText fig4Text(const PaperStudyAssumptions& a, const PaperFigure4& f, const LoadedRoll& roll) {
  const double t_end = f.model_c.time.back();
  return ReportText{
      "Roll: model A grows without bound, theta = M t^2 / (2 I) with M = M_kr + P y (" +
          deg(f.model_a.eta.back()[kRoll]) + " at " + secs(t_end) +
          " s, a capsize that no floating barge with GM > 0 shows); that is the paper's "
          "'monotonic increase', and it is the absence of restoring in eq. (3), not a property "
          "of the ship. B and C oscillate about the static heel " +
          deg(roll.static_heel) + " with the roll period " + secs(roll.period) +
          " s, decaying with zeta = " + sig(roll.zeta) +
          "; their means over the last period agree with the static heel. A agrees with B and "
          "C only for t much shorter than the period (first plot). The third angle: the paper "
          "labels it trim but plots phi, by its own definitions the rotation about z. A "
          "vertical cargo weight has no moment about z (z2n = 0) and M_z = 0, so phi = yaw "
          "stays 0 in A and B; in C it stays below " +
          deg(maxAbs(f.model_c, kYaw)) +
          " (products of inertia of the off-centre cargo couple it to roll and pitch). The "
          "paper's falling 'trim' matches the pitch with the cargo " +
          len(std::abs(a.p_BC.x())) +
          " m aft: the pitch goes negative (bow up, by the stern), without bound in A and "
          "about the static trim in B and C. Heave: z is up here (PHYSICS.md), so the cargo "
          "weight makes z fall (A: -P t^2 / (2 (m + m_z + m_c)), without bound; B and C: "
          "about the static sinkage); the paper's rising z suggests z measured downward.",
      false};
}

}  // namespace

ReportSection makeFig4Section(const PaperStudyAssumptions& a, const PaperFigure4& f,
                              const LoadedRoll& roll) {
  ReportSection section{"Fig. 4: time histories of roll, heave and the third angle", {}};
  addFig4Plots(f, section);
  section.blocks.push_back(fig4Values(f, roll));
  section.blocks.push_back(fig4Text(a, f, roll));
  return section;
}

}  // namespace paper_figures_detail
}  // namespace shipmotion
