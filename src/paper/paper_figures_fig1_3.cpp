// The report's sections on Figs. 1-3: theta at t* against M_kr, V and L_xx, one curve per
// value of the second variable, models A and B on the full grid and C on its reduced grid.
#include "src/paper/paper_figures_report.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "src/paper/paper_figures_common.h"

namespace shipmotion {
namespace paper_figures_detail {

namespace {

size_t nearestIndex(const std::vector<double>& x, double value) {
  size_t best = 0;
  for (size_t k = 1; k < x.size(); ++k)
    if (std::abs(x[k] - value) < std::abs(x[best] - value)) best = k;
  return best;
}

// the curve the figure's reading point lies on: the middle one of three
size_t middleCurve(const PaperFigure& f) { return 1 < f.study.curves.size() ? 1 : 0; }

// 100 (value / reference - 1), the relative difference in percent
double percentAbove(double value, double reference) { return 100.0 * (value / reference - 1.0); }

// the figure's curves as plot series: A and B on the full grid, C on its reduced grid
ReportPlot figurePlot(const std::string& title, const std::string& x_label,
                      const PaperFigure& figure, const std::string& curve_label,
                      std::string (*parameter)(double)) {
  ReportPlot plot;
  plot.title = title;
  plot.x_label = x_label;
  plot.y_label = "theta at t* (deg)";
  for (size_t i = 0; i < figure.study.curves.size(); ++i) {
    const StudyCurve& curve = figure.study.curves[i];
    const std::string tag = curve_label + " = " + parameter(curve.parameter);
    PlotSeries a{"A, " + tag, {}, {}}, b{"B, " + tag, {}, {}}, c{"C, " + tag, {}, {}};
    PlotSeries written{"A as written, " + tag, {}, {}};
    for (size_t k = 0; k < curve.x.size(); ++k) {
      const double x = curve.x[k];
      a.x.push_back(x);
      a.y.push_back(radToDeg(curve.theta_a[k]));
      b.x.push_back(x);
      b.y.push_back(radToDeg(curve.theta_b[k]));
      if (std::isfinite(figure.theta_c[i][k])) {
        c.x.push_back(x);
        c.y.push_back(radToDeg(figure.theta_c[i][k]));
      }
      if (!figure.theta_a_as_written.empty()) {
        written.x.push_back(x);
        written.y.push_back(radToDeg(figure.theta_a_as_written[i][k]));
      }
    }
    plot.series.push_back(a);
    if (!written.x.empty()) plot.series.push_back(written);
    plot.series.push_back(b);
    plot.series.push_back(c);
  }
  return plot;
}

// the three models at one grid point, as a table row
std::vector<std::string> pointRow(const std::string& label, const PaperFigure& figure, size_t i,
                                  size_t k) {
  const StudyCurve& curve = figure.study.curves[i];
  const double c = figure.theta_c[i][k];
  return {label,
          formatAngle(radToDeg(curve.theta_a[k])),
          formatAngle(radToDeg(curve.theta_b[k])),
          formatAngle(radToDeg(c)),
          sig(percentAbove(c, curve.theta_a[k])),
          sig(percentAbove(c, curve.theta_b[k]))};
}

// the three models at point k of every curve; label(i) names curve i's row
template <class Label>
ReportTable pointTable(const PaperFigure& figure, size_t k, Label label) {
  ReportTable table;
  table.columns = {"case",          "model A (deg)", "model B (deg)",
                   "model C (deg)", "C/A - 1 (%)",   "C/B - 1 (%)"};
  for (size_t i = 0; i < figure.study.curves.size(); ++i)
    table.rows.push_back(pointRow(label(i), figure, i, k));
  return table;
}

ReportText fig1Text(const PaperStudyAssumptions& a, const LoadedRoll& roll) {
  // the heeling moment of the cargo's weight at y_C
  const double cargo_moment = -a.cargo_mass * a.g * a.p_BC.y();
  // early-time deficit of a damped oscillator's step response against the free body:
  // theta = theta_A (1 - omega^2 t^2 / 12 - 2 zeta omega t / 3 + ...)
  const double w_t = roll.omega_n * a.t_star;
  const double deficit = w_t * w_t / 12.0 + 2.0 * roll.zeta * w_t / 3.0;
  return ReportText{
      "What agrees: all three models give theta(t*) linear in M_kr and rising with the "
      "cargo mass, as the paper's Fig. 1 shows. Why it rises: the paper gives no lever arm "
      "for the cargo, and the trend needs one. The reproduction assumes the cargo stands " +
          len(std::abs(a.p_BC.y())) +
          " m to starboard, on the side M_kr heels to; then P = 50 t puts P y = " +
          sig(cargo_moment) + " N m on the roll axis, " + sig(cargo_moment / a.M_kr) +
          " times M_kr = " + sig(a.M_kr) +
          " N m. The cargo, not the external moment, dominates the roll, and the curves for "
          "different P are further apart than M_kr moves them over its whole range. On the "
          "centreline (y = 0) the cargo would add no moment: in A theta would then fall "
          "slightly with P (more inertia), in B and C change by a fraction of a percent "
          "(inertia, sinkage and the loss of GM nearly cancel). What differs: B and C lie "
          "about " +
          sig(100.0 * deficit) +
          " % below A, the share that the restoring moment C44 theta and the roll damping, "
          "which eq. (3) lacks, have built up by t* (omega_n^2 t*^2 / 12 + 2 zeta omega_n t* "
          "/ 3 for omega_n = " +
          sig(roll.omega_n) + " rad/s, zeta = " + sig(roll.zeta) +
          "). B and C agree to about 2e-4: the same stiffness, inertia and damping; C's exact "
          "hydrostatics differ from B's linear ones only at second order in the angle, and "
          "the remaining difference is the moment arm: A and B take the cargo's lever about "
          "the lightship G, while C turns about the combined G, P / (m + P) 10 m = 4.9 mm "
          "nearer the cargo.",
      false};
}

ReportText fig2Text(const PaperStudyAssumptions& a, const PaperFigure& f, size_t i, size_t k) {
  const StudyCurve& low = f.study.curves.front();
  const StudyCurve& high = f.study.curves.back();
  return ReportText{
      "As written, V and rho enter eq. (3) only through the restoring term -rho g V x1, and x1 "
      "(the B-G lever) is zero for an upright start: model A as written gives the same "
      "theta(t*) = " +
          deg(f.theta_a_as_written[i][k]) +
          " for every V and rho (the flat 'A as written' lines). The paper's falling curves "
          "appear in A only through a reading the paper does not state: the vessel floats at V "
          "before the cargo arrives, so m = rho V and L_xx = m k_xx^2 grow with V and rho, and "
          "theta falls as 1/(rho V) through the inertia, not through buoyancy restoring as the "
          "paper's text says. In B and C the restoring enters as C44 = rho g V GM_T (GM_T is "
          "the same for every V here: B, T and KG are fixed and L = V / (B T)), so the static "
          "heel falls as 1/(rho V) too; at t* = " +
          secs(a.t_star) +
          " s, well inside the roll period, B and C still follow A's inertia trend, a few "
          "percent below it. Density: rho from " +
          sig(low.parameter) + " to " + sig(high.parameter) +
          " kg/m^3 changes theta(t*) at V = " + sig(f.study.curves[i].x[k]) + " m^3 by " +
          sig(percentAbove(high.theta_a[k], low.theta_a[k])) + " % in A and " +
          sig(percentAbove(high.theta_b[k], low.theta_b[k])) +
          " % in B: rho scales the mass and the stiffness alike, so the curves lie close "
          "together.",
      false};
}

ReportText fig3Text() {
  return ReportText{
      "What agrees: roll falls with L_xx in all three models, as the paper shows. What does "
      "not: the paper's text says larger added inertia L_x gives larger roll. In eq. (3) L_x "
      "appears only in the denominator L_xx + L_x, so larger L_x gives smaller roll; model A "
      "gives that, and so do B and C, where L_x is part of the roll inertia of the oscillator "
      "and of the added-mass matrix. None of the three models reproduces the paper's statement; "
      "the figure shows what eq. (3) gives (the curves for larger L_x lie lower). The paper's "
      "other remark holds: the gap between the L_x curves narrows as L_xx grows, because "
      "theta ~ 1 / (L_xx + L_x).",
      false};
}

}  // namespace

ReportSection makeFig1Section(const PaperStudyAssumptions& a, const PaperFigure& f,
                              const LoadedRoll& roll) {
  const size_t k = nearestIndex(f.study.curves[middleCurve(f)].x, a.M_kr);
  ReportSection section{"Fig. 1: roll vs heeling moment, P = 20, 50, 80 t", {}};
  section.blocks.push_back(figurePlot("theta(t*) vs M_kr", "M_kr (N m)", f, "P",
                                      [](double kg) { return tonnes(kg) + " t"; }));
  section.blocks.push_back(pointTable(f, k, [&](size_t c) {
    return "P = " + tonnes(f.study.curves[c].parameter) +
           " t, M_kr = " + sig(f.study.curves[c].x[k]) + " N m";
  }));
  section.blocks.push_back(fig1Text(a, roll));
  return section;
}

ReportSection makeFig2Section(const PaperStudyAssumptions& a, const PaperFigure& f) {
  const size_t i = middleCurve(f);
  const size_t k = nearestIndex(f.study.curves[i].x, a.V);
  const size_t last = f.study.curves[i].x.size() - 1;
  const auto label = [&](size_t c, size_t point) {
    return "rho = " + sig(f.study.curves[c].parameter) +
           " kg/m^3, V = " + sig(f.study.curves[c].x[point]) + " m^3";
  };
  ReportSection section{"Fig. 2: roll vs displacement, rho = 1000, 1025, 1050 kg/m^3", {}};
  section.blocks.push_back(figurePlot("theta(t*) vs V", "V (m^3)", f, "rho",
                                      [](double rho) { return sig(rho) + " kg/m^3"; }));
  ReportTable table = pointTable(f, k, [&](size_t c) { return label(c, k); });
  // the middle curve at the largest V as well
  table.rows.push_back(pointRow(label(i, last), f, i, last));
  section.blocks.push_back(table);
  section.blocks.push_back(fig2Text(a, f, i, k));
  return section;
}

ReportSection makeFig3Section(const PaperStudyAssumptions& a, const PaperFigure& f) {
  const double L_xx0 = lightshipRollInertia(a, makeStudyCase(a));
  const size_t k = nearestIndex(f.study.curves[0].x, L_xx0);
  ReportSection section{"Fig. 3: roll vs central moment of inertia, three L_x", {}};
  section.blocks.push_back(figurePlot("theta(t*) vs L_xx", "L_xx (kg m^2)", f, "L_x",
                                      [](double L_x) { return sig(L_x) + " kg m^2"; }));
  section.blocks.push_back(pointTable(f, k, [&](size_t c) {
    return "L_x = " + sig(f.study.curves[c].parameter) +
           " kg m^2, L_xx = " + sig(f.study.curves[c].x[k]) + " kg m^2";
  }));
  section.blocks.push_back(fig3Text());
  return section;
}

}  // namespace paper_figures_detail
}  // namespace shipmotion
