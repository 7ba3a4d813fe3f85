#include "src/paper/paper_figures.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "forces/added_mass.h"
#include "forces/external_load.h"
#include "src/loading/cargo_plan.h"
#include "src/analytic/linear_model.h"
#include "src/core/mass_properties.h"
#include "src/core/output_files.h"
#include "src/analytic/paper_model.h"
#include "src/simulation/simulator.h"
#include "src/core/time_function.h"

namespace shipmotion {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double hullLength(const PaperStudyAssumptions &a, double V) {
  return V / (a.B * a.T);
}

// lightship mass (kg) and roll inertia about G (kg m^2) of a case
double lightshipMass(const PaperCase &c) { return c.rho * c.V; }
double lightshipRollInertia(const PaperStudyAssumptions &a,
                            const PaperCase &c) {
  const double k_xx = a.k_xx_over_B * a.B;
  return c.L_xx.value_or(lightshipMass(c) * k_xx * k_xx);
}

std::string fmt(double value, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

} // namespace

PaperCase makeStudyCase(const PaperStudyAssumptions &a) {
  PaperCase c;
  c.V = a.V;
  c.rho = a.rho;
  c.cargo_mass = a.cargo_mass;
  c.M_kr = a.M_kr;
  return c;
}

BoxBargeInput makePaperBoxBargeInput(const PaperStudyAssumptions &a,
                                     const PaperCase &c) {
  PaperStudyAssumptions with_moment = a;
  with_moment.M_kr = c.M_kr;
  return makeStudyBoxBargeInput(with_moment, c.V, c.rho, c.cargo_mass, c.L_xx, c.L_x);
}

VesselModel makePaperVesselModel(const PaperStudyAssumptions &a,
                                 const PaperCase &c,
                                 const PaperSimulationAssumptions &s) {
  const double L = hullLength(a, c.V);
  const double m = lightshipMass(c);
  const double k_yy = a.k_yy_over_L * L;
  const double L_xx = lightshipRollInertia(a, c);
  const double L_yy = m * k_yy * k_yy;
  const double f = a.added_mass_fraction;

  VesselModel model;
  model.mesh = std::make_shared<HullMesh>(makeBoxHull(L, a.B, s.D));
  model.water_density = c.rho;
  model.gravity = a.g;
  model.lightship.mass = m;
  model.lightship.p_BG = Vector3(0.0, 0.0, a.KG);
  model.lightship.I_G_B = Vector3(L_xx, L_yy, L_yy).asDiagonal();
  // added mass diagonal about the lightship G, as models A and B take it
  Vector6 A_G;
  A_G << 0.05 * m, f * m, f * m,
      c.L_x.value_or(a.added_inertia_fraction * L_xx), f * L_yy, f * L_yy;
  model.added_mass_Bo =
      shiftInertiaMatrix(Matrix6(A_G.asDiagonal()), model.lightship.p_BG);
  // model B's damping after loading, b = 2 zeta sqrt(C (M + A)), about G
  const BoxBargeModel barge = buildBoxBarge(makePaperBoxBargeInput(a, c));
  const LinearSegment &loaded = barge.conditions.back().segment;
  model.damping.p_BR = model.lightship.p_BG;
  for (const int dof : {kHeave, kRoll, kPitch})
    model.damping.linear[dof] = loaded.damping[dof];
  model.loads.push_back(makeHeelingMoment(makeConstant(c.M_kr)));
  if (c.cargo_mass > 0.0) {
    CargoItem item;
    item.name = "P";
    item.properties.mass = c.cargo_mass;
    item.properties.p_BG = a.p_BC;
    item.properties.I_G_B = blockInertia(c.cargo_mass, s.cargo_size);
    item.load = {0.0, 0.0}; // placed at t = 0
    model.cargo = std::make_shared<CargoPlan>(std::vector<CargoItem>{item},
                                              std::vector<BallastTank>{},
                                              std::vector<BallastTransfer>{});
  }
  return model;
}

HullPose makePaperInitialPose(const PaperStudyAssumptions &a) {
  HullPose pose;
  pose.p_WBo = Vector3(0.0, 0.0, -a.T);
  return pose;
}

MotionHistory simulatePaperCase(const PaperStudyAssumptions &a,
                                const PaperCase &c,
                                const PaperSimulationAssumptions &s,
                                double duration, double output_interval) {
  const VesselModel model = makePaperVesselModel(a, c, s);
  ShipSystem ship(model);
  SimulationOptions options;
  options.duration = duration;
  options.output_interval = output_interval;
  options.integrator = s.integrator;
  options.accuracy = s.accuracy;
  options.initial_pose = makePaperInitialPose(a);
  const SimulationResult result = simulate(ship, options);
  if (result.stop_reason != StopReason::kCompleted) {
    throw std::runtime_error("paper figures: model C stopped early: " +
                             result.stop_message);
  }
  const Vector3 &p_BG0 = model.lightship.p_BG;
  const double z_G0 = -a.T + a.KG;
  MotionHistory history;
  for (const OutputRow &row : result.rows) {
    const SimTK::Rotation R_WB = rotationFromRollPitchYaw(
        row.eta[kRoll], row.eta[kPitch], row.eta[kYaw]);
    Vector6 eta = row.eta;
    eta[kHeave] = row.eta[kHeave] + toEigen(R_WB).row(2).dot(p_BG0) - z_G0;
    history.time.push_back(row.time);
    history.eta.push_back(eta);
    history.rates.push_back(row.nu); // in B (small angles: the rates of eta)
  }
  return history;
}

double simulateRollAtTStar(const PaperStudyAssumptions &a, const PaperCase &c,
                           const PaperSimulationAssumptions &s) {
  const MotionHistory history = simulatePaperCase(a, c, s, a.t_star, a.t_star);
  if (history.time.empty() ||
      std::abs(history.time.back() - a.t_star) > 1e-9 * a.t_star) {
    throw std::runtime_error("paper figures: model C has no row at t*");
  }
  return history.eta.back()[kRoll];
}

namespace {

bool simulatedPoint(size_t k, size_t n, int stride) {
  return k % static_cast<size_t>(stride) == 0 || k + 1 == n;
}

// model C at the reduced grid of a figure; case_at(curve, point) gives the case
template <class CaseAt>
std::vector<std::vector<double>>
simulateGrid(const PaperStudyAssumptions &a,
             const PaperSimulationAssumptions &s, const StudyFigure &figure,
             CaseAt case_at, int &runs) {
  std::vector<std::vector<double>> theta(figure.curves.size());
  for (size_t i = 0; i < figure.curves.size(); ++i) {
    const size_t n = figure.curves[i].x.size();
    theta[i].assign(n, kNaN);
    for (size_t k = 0; k < n; ++k) {
      if (!simulatedPoint(k, n, s.grid_stride))
        continue;
      theta[i][k] = simulateRollAtTStar(a, case_at(i, k), s);
      ++runs;
    }
  }
  return theta;
}

} // namespace

PaperFiguresResult computePaperFigures(const PaperStudyAssumptions &a,
                                       const PaperSimulationAssumptions &s) {
  if (s.grid_stride < 1) {
    throw std::invalid_argument(
        "paper figures: grid_stride = " + std::to_string(s.grid_stride) +
        " is invalid; valid range: >= 1");
  }
  if (!(s.fig4_duration > 0.0) || !(s.fig4_output_interval > 0.0)) {
    throw std::invalid_argument(
        "paper figures: fig4_duration = " + fmt(s.fig4_duration) +
        " s and fig4_output_interval = " + fmt(s.fig4_output_interval) +
        " s must both be > 0");
  }
  const auto start = std::chrono::steady_clock::now();
  PaperFiguresResult result;
  const PaperCase study = makeStudyCase(a);

  // Fig. 1: theta(t*) vs M_kr for P = 20, 50, 80 t
  result.fig1.study = studyRollVsHeelingMoment(a, defaultHeelingMoments(),
                                               defaultCargoMasses());
  result.fig1.theta_c = simulateGrid(
      a, s, result.fig1.study,
      [&](size_t i, size_t k) {
        PaperCase c = study;
        c.cargo_mass = result.fig1.study.curves[i].parameter;
        c.M_kr = result.fig1.study.curves[i].x[k];
        return c;
      },
      result.simulations);

  // Fig. 2: theta(t*) vs V for rho = 1000, 1025, 1050; A also as written
  // (inertia fixed)
  result.fig2.study =
      studyRollVsDisplacement(a, defaultDisplacements(), defaultDensities());
  PaperStudyAssumptions as_written = a;
  as_written.inertia_from_displacement = false;
  for (const StudyCurve &curve :
       studyRollVsDisplacement(as_written, defaultDisplacements(),
                               defaultDensities())
           .curves) {
    result.fig2.theta_a_as_written.push_back(curve.theta_a);
  }
  result.fig2.theta_c = simulateGrid(
      a, s, result.fig2.study,
      [&](size_t i, size_t k) {
        PaperCase c = study;
        c.rho = result.fig2.study.curves[i].parameter;
        c.V = result.fig2.study.curves[i].x[k];
        return c;
      },
      result.simulations);

  // Fig. 3: theta(t*) vs L_xx for three L_x
  result.fig3.study = studyRollVsInertia(a, defaultRollInertias(a),
                                         defaultAddedRollInertias(a));
  result.fig3.theta_c = simulateGrid(
      a, s, result.fig3.study,
      [&](size_t i, size_t k) {
        PaperCase c = study;
        c.L_x = result.fig3.study.curves[i].parameter;
        c.L_xx = result.fig3.study.curves[i].x[k];
        return c;
      },
      result.simulations);

  // Fig. 4: time histories of the study case
  result.fig4.model_c =
      simulatePaperCase(a, study, s, s.fig4_duration, s.fig4_output_interval);
  ++result.simulations;
  const StudyTimeHistories histories =
      studyTimeHistories(a, result.fig4.model_c.time);
  result.fig4.model_a = histories.model_a;
  result.fig4.model_b = histories.model_b;
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return result;
}

namespace {

size_t nearestIndex(const std::vector<double> &x, double value) {
  size_t best = 0;
  for (size_t k = 1; k < x.size(); ++k)
    if (std::abs(x[k] - value) < std::abs(x[best] - value))
      best = k;
  return best;
}

std::string deg(double rad, int digits = 4) {
  return fmt(radToDeg(rad), digits) + " deg";
}

// the figure's curves as plot series: A and B on the full grid, C on its
// reduced grid
ReportPlot figurePlot(const std::string &title, const std::string &x_label,
                      double x_scale, const PaperFigure &figure,
                      const std::string &curve_label, double parameter_scale,
                      const std::string &parameter_unit) {
  ReportPlot plot;
  plot.title = title;
  plot.x_label = x_label;
  plot.y_label = "theta at t* (deg)";
  for (size_t i = 0; i < figure.study.curves.size(); ++i) {
    const StudyCurve &curve = figure.study.curves[i];
    const std::string tag = curve_label + " = " +
                            fmt(curve.parameter * parameter_scale, 4) +
                            parameter_unit;
    PlotSeries a{"A, " + tag, {}, {}}, b{"B, " + tag, {}, {}},
        c{"C, " + tag, {}, {}};
    PlotSeries written{"A as written, " + tag, {}, {}};
    for (size_t k = 0; k < curve.x.size(); ++k) {
      const double x = curve.x[k] * x_scale;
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
    if (!written.x.empty())
      plot.series.push_back(written);
    plot.series.push_back(b);
    plot.series.push_back(c);
  }
  return plot;
}

// the three models at one grid point, as a table row
std::vector<std::string> pointRow(const std::string &label,
                                  const PaperFigure &figure, size_t i,
                                  size_t k) {
  const StudyCurve &curve = figure.study.curves[i];
  const double c = figure.theta_c[i][k];
  return {label,
          deg(curve.theta_a[k]),
          deg(curve.theta_b[k]),
          deg(c),
          fmt(100.0 * (c / curve.theta_a[k] - 1.0), 3) + " %",
          fmt(100.0 * (c / curve.theta_b[k] - 1.0), 3) + " %"};
}

ReportTable pointTable() {
  ReportTable table;
  table.columns = {"case",    "model A", "model B",
                   "model C", "C/A - 1", "C/B - 1"};
  return table;
}

// the loaded condition of the study case by model B: omega_n (rad/s), zeta,
// static heel (rad)
struct LoadedRoll {
  double omega_n = 0.0, zeta = 0.0, static_heel = 0.0, period = 0.0, GM_T = 0.0,
         C44 = 0.0;
  double sinkage = 0.0;      // static sinkage of G (m), C33 only
  double static_pitch = 0.0; // rad
};
LoadedRoll loadedRoll(const PaperStudyAssumptions &a, const PaperCase &c) {
  const BoxBargeInput input = makePaperBoxBargeInput(a, c);
  const BoxBargeModel barge = buildBoxBarge(input);
  const BoxBargeCondition &loaded = barge.conditions.back();
  LoadedRoll r;
  r.C44 = loaded.segment.stiffness[kRoll];
  r.omega_n = std::sqrt(r.C44 / loaded.segment.inertia[kRoll]);
  r.zeta = loaded.segment.damping[kRoll] /
           (2.0 * std::sqrt(r.C44 * loaded.segment.inertia[kRoll]));
  r.period = 2.0 * kPi / r.omega_n;
  r.GM_T = loaded.GM_T;
  const double moment = c.M_kr - c.cargo_mass * a.g * a.p_BC.y();
  r.static_heel = moment / r.C44;
  r.sinkage = -c.cargo_mass * a.g / loaded.segment.stiffness[kHeave];
  r.static_pitch =
      c.cargo_mass * a.g * a.p_BC.x() / loaded.segment.stiffness[kPitch];
  return r;
}

// mean of channel dof of history over [t0, t1]
double windowMean(const MotionHistory &h, int dof, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < h.time.size(); ++i) {
    if (h.time[i] < t0 - 1e-12 || h.time[i] > t1 + 1e-12)
      continue;
    sum += h.eta[i][dof];
    ++n;
  }
  return n > 0 ? sum / n : kNaN;
}

double maxAbs(const MotionHistory &h, int dof) {
  double m = 0.0;
  for (const Vector6 &eta : h.eta)
    m = std::max(m, std::abs(eta[dof]));
  return m;
}

ReportPlot historyPlot(const std::string &title, const std::string &y_label,
                       double scale, const PaperFigure4 &f, int dof,
                       double t_max, double a_limit) {
  ReportPlot plot;
  plot.title = title;
  plot.x_label = "time (s)";
  plot.y_label = y_label;
  const std::string a_name =
      std::isfinite(a_limit)
          ? "model A (drawn while |value| < " + fmt(a_limit * scale) + ")"
          : "model A";
  PlotSeries a{a_name, {}, {}}, b{"model B", {}, {}},
      c{"model C (Simbody)", {}, {}};
  for (size_t i = 0; i < f.model_c.time.size(); ++i) {
    const double t = f.model_c.time[i];
    if (t > t_max + 1e-9)
      break;
    const double value_a = f.model_a.eta[i][dof];
    a.x.push_back(t);
    a.y.push_back(std::abs(value_a) < a_limit || !std::isfinite(a_limit)
                      ? value_a * scale
                      : kNaN);
    b.x.push_back(t);
    b.y.push_back(f.model_b.eta[i][dof] * scale);
    c.x.push_back(t);
    c.y.push_back(f.model_c.eta[i][dof] * scale);
  }
  plot.series = {a, b, c};
  return plot;
}

} // namespace

std::vector<std::string> paperFigureCsvNames() {
  return {"fig1_roll_vs_heeling_moment.csv", "fig2_roll_vs_displacement.csv",
          "fig3_roll_vs_inertia.csv", "fig4_time_histories.csv"};
}

std::vector<ReportSection>
makePaperFiguresReport(const PaperStudyAssumptions &a,
                       const PaperSimulationAssumptions &s,
                       const PaperFiguresResult &r) {
  const PaperCase study = makeStudyCase(a);
  const LoadedRoll roll = loadedRoll(a, study);
  const double L = hullLength(a, a.V);
  const double L_xx0 = lightshipRollInertia(a, study);
  const double cargo_moment = -study.cargo_mass * a.g * a.p_BC.y();
  // early-time deficit of a damped oscillator's step response against the free
  // body: theta = theta_A (1 - omega^2 t^2 / 12 - 2 zeta omega t / 3 + ...)
  const double w_t = roll.omega_n * a.t_star;
  const double deficit = w_t * w_t / 12.0 + 2.0 * roll.zeta * w_t / 3.0;
  std::vector<ReportSection> sections;

  {
    ReportSection intro{"The case and the assumptions", {}};
    intro.blocks.push_back(
        ReportText{"The paper (section 3, Figs. 1-4) states V = 1.0e5 m^3, rho "
                   "= 1025 kg/m^3, "
                   "M_kr = 5.0e5 N m and P = 20, 50, 80 t, and nothing else. "
                   "Every other number below is "
                   "an assumption of this reproduction. Model A is the paper's "
                   "eq. (3) as written (a free "
                   "body: theta = M t^2 / (2 (L_xx + L_x)) for a constant "
                   "moment). Model B adds the "
                   "linearised restoring C44 = rho g V GM_T and damping on the "
                   "box barge of the same "
                   "displacement. Model C is the Simbody simulation of that "
                   "barge: exact hydrostatics of "
                   "the box below the calm water plane, the cargo as a body "
                   "placed on deck at t = 0, the "
                   "constant heeling moment about x_B, added mass and linear "
                   "damping about G. Figs. 1-3 "
                   "read theta at t* = " +
                       fmt(a.t_star) + " s; model C is run on every " +
                       std::to_string(s.grid_stride) +
                       "th grid point (and the last) of each curve.",
                   false});
    ReportKeyValues k;
    const auto add = [&](const std::string &name, const std::string &value) {
      k.rows.emplace_back(name, value);
    };
    add("paper: V, rho, M_kr, P",
        "1.0e5 m^3, 1025 kg/m^3, 5.0e5 N m, 20 / 50 / 80 t");
    add("t* (Figs. 1-3)", fmt(a.t_star) + " s, inside the roll period " +
                              fmt(roll.period) +
                              " s (model A is the early-time asymptote)");
    add("hull", "box L x B x D = " + fmt(L, 4) + " x " + fmt(a.B) + " x " +
                    fmt(s.D, 5) + " m at T = " + fmt(a.T) +
                    " m (L = V / (B T); Fig. 2 varies L with V)");
    add("lightship",
        "m = rho V (floats at T before the cargo arrives), KG = " + fmt(a.KG) +
            " m, G at midship on the centreline, GM_T = " +
            fmt(a.T / 2 + a.B * a.B / (12 * a.T) - a.KG, 3) + " m");
    add("radii of gyration", "k_xx = " + fmt(a.k_xx_over_B) +
                                 " B, k_yy = k_zz = " + fmt(a.k_yy_over_L) +
                                 " L; L_xx0 = " + fmt(L_xx0) + " kg m^2");
    add("added inertia",
        "L_x = " + fmt(a.added_inertia_fraction) +
            " L_xx; m_y = m_z = " + fmt(a.added_mass_fraction) +
            " m, m_x = 0.05 m, L_y = L_z = " + fmt(a.added_mass_fraction) +
            " L_yy (B: fractions of the loaded inertia; C: diagonal about G)");
    add("cargo",
        "P landed at once at t = 0 at (x, y, z) = (" + fmt(a.p_BC.x()) + ", " +
            fmt(a.p_BC.y()) + ", " + fmt(a.p_BC.z()) +
            ") m in B: 10 m to starboard (its heel adds to M_kr), 20 m aft, 15 "
            "m "
            "above keel; a point mass in A and B, a " +
            fmt(s.cargo_size.x()) + " x " + fmt(s.cargo_size.y()) + " x " +
            fmt(s.cargo_size.z()) + " m block standing on the deck in C");
    add("restoring lever x1 in eq. (3)",
        fmt(a.x1) + " m (upright start), held constant");
    add("Fig. 2 reading",
        a.inertia_from_displacement
            ? "m = rho V and L_xx = m k_xx^2 grow with V and rho (also shown: "
              "A as written with m, L_xx fixed)"
            : "m and L_xx fixed");
    add("damping",
        "roll zeta = " + fmt(a.roll_damping_ratio) +
            ", heave and pitch zeta = " + fmt(a.heave_damping_ratio) +
            " (B; C uses the same coefficients b = 2 zeta sqrt(C (M + A)) "
            "about G); "
            "none in surge, sway, yaw; none in A");
    add("model C integration", s.integrator + ", relative accuracy " +
                                   fmt(s.accuracy) + "; Fig. 4 over " +
                                   fmt(s.fig4_duration) + " s every " +
                                   fmt(s.fig4_output_interval) + " s");
    add("signs (PHYSICS.md 1)",
        "z up, positive roll starboard down, positive pitch bow down");
    add("model C runs",
        std::to_string(r.simulations) + " in " + fmt(r.wall_time, 3) + " s");
    intro.blocks.push_back(k);
    sections.push_back(intro);
  }

  {
    const PaperFigure &f = r.fig1;
    const size_t i = 1 < f.study.curves.size() ? 1 : 0;
    const size_t k = nearestIndex(f.study.curves[i].x, a.M_kr);
    ReportSection sec{"Fig. 1: roll vs heeling moment, P = 20, 50, 80 t", {}};
    sec.blocks.push_back(
        figurePlot("theta(t*) vs M_kr", "M_kr (N m)", 1.0, f, "P", 1e-3, " t"));
    ReportTable t = pointTable();
    for (size_t c = 0; c < f.study.curves.size(); ++c) {
      t.rows.push_back(
          pointRow("P = " + fmt(f.study.curves[c].parameter * 1e-3) +
                       " t, M_kr = " + fmt(f.study.curves[c].x[k]) + " N m",
                   f, c, k));
    }
    sec.blocks.push_back(t);
    sec.blocks.push_back(ReportText{
        "What agrees: all three models give theta(t*) linear in M_kr and "
        "rising with the "
        "cargo mass, as the paper's Fig. 1 shows. Why it rises: the paper "
        "gives no lever arm "
        "for the cargo, and the trend needs one. The reproduction assumes the "
        "cargo stands " +
            fmt(std::abs(a.p_BC.y())) +
            " m to starboard, on the side M_kr heels to; then P = 50 t puts P "
            "y = " +
            fmt(cargo_moment) + " N m on the roll axis, " +
            fmt(cargo_moment / a.M_kr, 3) + " times M_kr = " + fmt(a.M_kr) +
            " N m. The cargo, not the external moment, dominates the roll, and "
            "the curves for "
            "different P are further apart than M_kr moves them over its whole "
            "range. On the "
            "centreline (y = 0) the cargo would add no moment: in A theta "
            "would then fall "
            "slightly with P (more inertia), in B and C change by a fraction "
            "of a percent "
            "(inertia, sinkage and the loss of GM nearly cancel). What "
            "differs: B and C lie about " +
            fmt(100.0 * deficit, 2) +
            " % below A, the share that the restoring moment C44 theta and the "
            "roll damping, "
            "which eq. (3) lacks, have built up by t* (omega_n^2 t*^2 / 12 + 2 "
            "zeta omega_n t* "
            "/ 3 for omega_n = " +
            fmt(roll.omega_n, 3) + " rad/s, zeta = " + fmt(roll.zeta, 2) +
            "). B and C agree to about 2e-4: the same stiffness, inertia and "
            "damping; C's exact "
            "hydrostatics differ from B's linear ones only at second order in "
            "the angle, and "
            "the remaining difference is the moment arm: A and B take the "
            "cargo's lever about "
            "the lightship G, while C turns about the combined G, P / (m + P) "
            "10 m = 4.9 mm "
            "nearer the cargo.",
        false});
    sections.push_back(sec);
  }

  {
    const PaperFigure &f = r.fig2;
    const size_t i = 1 < f.study.curves.size() ? 1 : 0;
    const size_t k = nearestIndex(f.study.curves[i].x, a.V);
    const StudyCurve &mid = f.study.curves[i];
    const size_t last = mid.x.size() - 1;
    ReportSection sec{
        "Fig. 2: roll vs displacement, rho = 1000, 1025, 1050 kg/m^3", {}};
    sec.blocks.push_back(
        figurePlot("theta(t*) vs V", "V (m^3)", 1.0, f, "rho", 1.0, " kg/m^3"));
    ReportTable t = pointTable();
    for (size_t c = 0; c < f.study.curves.size(); ++c) {
      t.rows.push_back(pointRow(
          "rho = " + fmt(f.study.curves[c].parameter, 6) +
              " kg/m^3, V = " + fmt(f.study.curves[c].x[k], 6) + " m^3",
          f, c, k));
    }
    t.rows.push_back(pointRow("rho = " + fmt(mid.parameter, 6) +
                                  " kg/m^3, V = " + fmt(mid.x[last], 6) +
                                  " m^3",
                              f, i, last));
    sec.blocks.push_back(t);
    sec.blocks.push_back(
        ReportText{"As written, V and rho enter eq. (3) only through the "
                   "restoring term -rho g V x1, and x1 "
                   "(the B-G lever) is zero for an upright start: model A as "
                   "written gives the same "
                   "theta(t*) = " +
                       deg(f.theta_a_as_written[i][k]) +
                       " for every V and rho (the flat 'A as written' lines). "
                       "The paper's falling curves "
                       "appear in A only through a reading the paper does not "
                       "state: the vessel floats at V "
                       "before the cargo arrives, so m = rho V and L_xx = m "
                       "k_xx^2 grow with V and rho, and "
                       "theta falls as 1/(rho V) through the inertia, not "
                       "through buoyancy restoring as the "
                       "paper's text says. In B and C the restoring enters as "
                       "C44 = rho g V GM_T (GM_T is "
                       "the same for every V here: B, T and KG are fixed and L "
                       "= V / (B T)), so the static "
                       "heel falls as 1/(rho V) too; at t* = " +
                       fmt(a.t_star) +
                       " s, well inside the roll period, B and C still follow "
                       "A's inertia trend, a few "
                       "percent below it. Density: rho from " +
                       fmt(f.study.curves.front().parameter, 6) + " to " +
                       fmt(f.study.curves.back().parameter, 6) +
                       " kg/m^3 changes theta(t*) at V = " + fmt(mid.x[k], 6) +
                       " m^3 by " +
                       fmt(100.0 * (f.study.curves.back().theta_a[k] /
                                        f.study.curves.front().theta_a[k] -
                                    1.0),
                           2) +
                       " % in A and " +
                       fmt(100.0 * (f.study.curves.back().theta_b[k] /
                                        f.study.curves.front().theta_b[k] -
                                    1.0),
                           2) +
                       " % in B: rho scales the mass and the stiffness alike, "
                       "so the curves lie close "
                       "together.",
                   false});
    sections.push_back(sec);
  }

  {
    const PaperFigure &f = r.fig3;
    const size_t k = nearestIndex(f.study.curves[0].x, L_xx0);
    ReportSection sec{"Fig. 3: roll vs central moment of inertia, three L_x",
                      {}};
    sec.blocks.push_back(figurePlot("theta(t*) vs L_xx", "L_xx (kg m^2)", 1.0,
                                    f, "L_x", 1.0, " kg m^2"));
    ReportTable t = pointTable();
    for (size_t c = 0; c < f.study.curves.size(); ++c) {
      t.rows.push_back(pointRow(
          "L_x = " + fmt(f.study.curves[c].parameter) +
              " kg m^2, L_xx = " + fmt(f.study.curves[c].x[k]) + " kg m^2",
          f, c, k));
    }
    sec.blocks.push_back(t);
    sec.blocks.push_back(
        ReportText{"What agrees: roll falls with L_xx in all three models, as "
                   "the paper shows. What does "
                   "not: the paper's text says larger added inertia L_x gives "
                   "larger roll. In eq. (3) L_x "
                   "appears only in the denominator L_xx + L_x, so larger L_x "
                   "gives smaller roll; model A "
                   "gives that, and so do B and C, where L_x is part of the "
                   "roll inertia of the oscillator "
                   "and of the added-mass matrix. None of the three models "
                   "reproduces the paper's statement; "
                   "the figure shows what eq. (3) gives (the curves for larger "
                   "L_x lie lower). The paper's "
                   "other remark holds: the gap between the L_x curves narrows "
                   "as L_xx grows, because "
                   "theta ~ 1 / (L_xx + L_x).",
                   false});
    sections.push_back(sec);
  }

  {
    const PaperFigure4 &f = r.fig4;
    const double t_end = f.model_c.time.back();
    const double t_window = std::max(0.0, t_end - roll.period);
    const double mean_b = windowMean(f.model_b, kRoll, t_window, t_end);
    const double mean_c = windowMean(f.model_c, kRoll, t_window, t_end);
    const double theta_a_end = f.model_a.eta.back()[kRoll];
    const double roll_limit =
        3.0 * std::max(maxAbs(f.model_b, kRoll), maxAbs(f.model_c, kRoll));
    const double heave_limit =
        3.0 * std::max(maxAbs(f.model_b, kHeave), maxAbs(f.model_c, kHeave));
    const double pitch_limit =
        3.0 * std::max(maxAbs(f.model_b, kPitch), maxAbs(f.model_c, kPitch));
    ReportSection sec{
        "Fig. 4: time histories of roll, heave and the third angle", {}};
    const double early = std::min(t_end, 10.0);
    sec.blocks.push_back(historyPlot("Roll, first " + fmt(early) + " s",
                                     "roll (deg)", radToDeg(1.0), f, kRoll,
                                     early, kNaN));
    sec.blocks.push_back(historyPlot("Roll", "roll (deg)", radToDeg(1.0), f,
                                     kRoll, t_end, roll_limit));
    sec.blocks.push_back(historyPlot("Heave of G (z up)", "z (m)", 1.0, f,
                                     kHeave, t_end, heave_limit));
    sec.blocks.push_back(historyPlot(
        "Pitch (the paper's falling 'trim'; positive bow down)", "pitch (deg)",
        radToDeg(1.0), f, kPitch, t_end, pitch_limit));
    sec.blocks.push_back(historyPlot("Yaw (the paper's phi, rotation about z)",
                                     "yaw (deg)", radToDeg(1.0), f, kYaw, t_end,
                                     kNaN));
    ReportKeyValues k;
    k.rows.emplace_back("static heel (M_kr + P y) / (rho g V' GM_T')",
                        deg(roll.static_heel) +
                            " (GM_T' = " + fmt(roll.GM_T, 4) + " m)");
    k.rows.emplace_back("mean roll over the last roll period (" +
                            fmt(t_window, 4) + " - " + fmt(t_end, 4) + " s)",
                        "B " + deg(mean_b) + ", C " + deg(mean_c));
    k.rows.emplace_back("roll at " + fmt(t_end, 4) + " s",
                        "A " + deg(theta_a_end) + ", B " +
                            deg(f.model_b.eta.back()[kRoll]) + ", C " +
                            deg(f.model_c.eta.back()[kRoll]));
    k.rows.emplace_back("roll period (B)", fmt(roll.period, 4) + " s");
    k.rows.emplace_back("static sinkage P / (rho g A_wp)",
                        fmt(roll.sinkage, 4) + " m");
    k.rows.emplace_back("heave at " + fmt(t_end, 4) + " s",
                        "A " + fmt(f.model_a.eta.back()[kHeave], 4) + " m, B " +
                            fmt(f.model_b.eta.back()[kHeave], 4) + " m, C " +
                            fmt(f.model_c.eta.back()[kHeave], 4) + " m");
    k.rows.emplace_back("static pitch P x / C55", deg(roll.static_pitch));
    k.rows.emplace_back("pitch at " + fmt(t_end, 4) + " s",
                        "A " + deg(f.model_a.eta.back()[kPitch]) + ", B " +
                            deg(f.model_b.eta.back()[kPitch]) + ", C " +
                            deg(f.model_c.eta.back()[kPitch]));
    k.rows.emplace_back("largest |yaw|",
                        "A " + deg(maxAbs(f.model_a, kYaw)) + ", B " +
                            deg(maxAbs(f.model_b, kYaw)) + ", C " +
                            deg(maxAbs(f.model_c, kYaw)));
    sec.blocks.push_back(k);
    sec.blocks.push_back(ReportText{
        "Roll: model A grows without bound, theta = M t^2 / (2 I) with M = "
        "M_kr + P y (" +
            deg(theta_a_end, 3) + " at " + fmt(t_end) +
            " s, a capsize that no floating barge with GM > 0 shows); that is "
            "the paper's "
            "'monotonic increase', and it is the absence of restoring in eq. "
            "(3), not a property "
            "of the ship. B and C oscillate about the static heel " +
            deg(roll.static_heel, 3) + " with the roll period " +
            fmt(roll.period, 3) +
            " s, decaying with zeta = " + fmt(roll.zeta, 2) +
            "; their means over the last period "
            "agree with the static heel. A agrees with B and C only for t much "
            "shorter than the "
            "period (first plot). The third angle: the paper labels it trim "
            "but plots phi, by "
            "its own definitions the rotation about z. A vertical cargo weight "
            "has no moment "
            "about z (z2n = 0) and M_z = 0, so phi = yaw stays 0 in A and B; "
            "in C it stays "
            "below " +
            deg(maxAbs(f.model_c, kYaw), 2) +
            " (products of inertia of the off-centre cargo couple it to roll "
            "and pitch). The "
            "paper's falling 'trim' matches the pitch with the cargo " +
            fmt(std::abs(a.p_BC.x())) +
            " m aft: the pitch goes negative (bow up, by the stern), without "
            "bound in A and "
            "about the static trim in B and C. Heave: z is up here "
            "(PHYSICS.md), so the cargo "
            "weight makes z fall (A: -P t^2 / (2 (m + m_z + m_c)), without "
            "bound; B and C: "
            "about the static sinkage); the paper's rising z suggests z "
            "measured downward.",
        false});
    sections.push_back(sec);
  }
  return sections;
}

std::string writePaperFigures(const std::string &dir,
                              const PaperStudyAssumptions &a,
                              const PaperSimulationAssumptions &s,
                              const PaperFiguresResult &r,
                              ReportStatus *status) {
  const std::vector<std::string> names = paperFigureCsvNames();
  const auto path = [&](const std::string &name) { return dir + "/" + name; };
  {
    CsvTable t(
        {"P_t", "M_kr_N_m", "theta_a_deg", "theta_b_deg", "theta_c_deg"});
    const PaperFigure &f = r.fig1;
    for (size_t i = 0; i < f.study.curves.size(); ++i) {
      const StudyCurve &c = f.study.curves[i];
      for (size_t k = 0; k < c.x.size(); ++k) {
        t.addRow({c.parameter * 1e-3, c.x[k], radToDeg(c.theta_a[k]),
                  radToDeg(c.theta_b[k]), radToDeg(f.theta_c[i][k])});
      }
    }
    t.write(path(names[0]));
  }
  {
    CsvTable t({"rho_kg_m3", "V_m3", "theta_a_deg", "theta_a_as_written_deg",
                "theta_b_deg", "theta_c_deg"});
    const PaperFigure &f = r.fig2;
    for (size_t i = 0; i < f.study.curves.size(); ++i) {
      const StudyCurve &c = f.study.curves[i];
      for (size_t k = 0; k < c.x.size(); ++k) {
        t.addRow({c.parameter, c.x[k], radToDeg(c.theta_a[k]),
                  radToDeg(f.theta_a_as_written[i][k]), radToDeg(c.theta_b[k]),
                  radToDeg(f.theta_c[i][k])});
      }
    }
    t.write(path(names[1]));
  }
  {
    CsvTable t({"L_x_kg_m2", "L_xx_kg_m2", "theta_a_deg", "theta_b_deg",
                "theta_c_deg"});
    const PaperFigure &f = r.fig3;
    for (size_t i = 0; i < f.study.curves.size(); ++i) {
      const StudyCurve &c = f.study.curves[i];
      for (size_t k = 0; k < c.x.size(); ++k) {
        t.addRow({c.parameter, c.x[k], radToDeg(c.theta_a[k]),
                  radToDeg(c.theta_b[k]), radToDeg(f.theta_c[i][k])});
      }
    }
    t.write(path(names[2]));
  }
  {
    CsvTable t({"time_s", "roll_a_deg", "roll_b_deg", "roll_c_deg", "heave_a_m",
                "heave_b_m", "heave_c_m", "pitch_a_deg", "pitch_b_deg",
                "pitch_c_deg", "yaw_a_deg", "yaw_b_deg", "yaw_c_deg"});
    const PaperFigure4 &f = r.fig4;
    for (size_t i = 0; i < f.model_c.time.size(); ++i) {
      const Vector6 &A = f.model_a.eta[i];
      const Vector6 &B = f.model_b.eta[i];
      const Vector6 &C = f.model_c.eta[i];
      t.addRow({f.model_c.time[i], radToDeg(A[kRoll]), radToDeg(B[kRoll]),
                radToDeg(C[kRoll]), A[kHeave], B[kHeave], C[kHeave],
                radToDeg(A[kPitch]), radToDeg(B[kPitch]), radToDeg(C[kPitch]),
                radToDeg(A[kYaw]), radToDeg(B[kYaw]), radToDeg(C[kYaw])});
    }
    t.write(path(names[3]));
  }
  const std::string report = path("report.html");
  const ReportStatus written = writeReport(
      report, "shipmotion: the paper's Figs. 1-4 with models A, B and C",
      makePaperFiguresReport(a, s, r));
  if (status)
    *status = written;
  return report;
}

} // namespace shipmotion
