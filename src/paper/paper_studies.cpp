#include "src/paper/paper_studies.h"

#include <cmath>
#include <optional>

#include "src/analytic/box_barge.h"
#include "src/analytic/linear_model.h"
#include "src/analytic/paper_model.h"
#include "src/core/time_function.h"

namespace shipmotion {

// How the paper's trends arise in each model (what the implemented equations give):
//
// Fig. 1 (theta vs M_kr, several P). Eq. (3): theta(t*) = t*^2 (M_kr + P x2n) / (2 (L_xx + L_x
// + m_c d^2)) with x2n = -y_n = 10 m: linear in M_kr, and growing with P because the cargo's
// heeling moment P x2n outgrows its added inertia. Model B adds the loss of GM (cargo above G).
//
// Fig. 2 (theta vs V, several rho). As written, V and rho enter eq. (3) only through
// -rho g V x1; with x1 at its upright-equilibrium value 0 they have no effect at all (and with
// inertia_from_displacement = false that is what studyRollVsDisplacement returns). The paper's
// falling curves need a reading: the vessel floats at V before the cargo arrives, so
// m = rho V and L_xx = m k_xx^2, L_x = fraction L_xx; theta then falls as 1/(rho V) through
// the inertia, not through restoring. A constant x1 > 0 adds the restoring term the paper's
// text names (theta falls linearly with rho V). In model B the restoring C44 = rho g V GM_T
// grows with rho V and gives the trend directly.
//
// Fig. 3 (theta vs L_xx, several L_x). L_x appears in eq. (3) only in the denominator
// L_xx + L_x: larger L_x gives smaller roll. The paper's text says the opposite; the studies
// return what eq. (3) gives.

double calcStudyHullLength(const PaperStudyAssumptions& a, double V) { return V / (a.B * a.T); }

namespace {

struct Case {
  double V, rho, cargo_mass;
  std::optional<double> L_xx, L_x;  // overrides of the roll inertias (kg m^2)
};

PaperModelInput modelAInput(const PaperStudyAssumptions& a, const Case& c) {
  PaperModelInput in;
  in.rho = c.rho;
  in.g = a.g;
  in.V = c.V;
  const double L = calcStudyHullLength(a, a.inertia_from_displacement ? c.V : a.V);
  in.m = a.inertia_from_displacement ? c.rho * c.V : a.rho * a.V;  // kg
  in.F_g = c.rho * a.g * c.V;  // the vessel floats at V before the cargo arrives
  in.m_x = 0.05 * in.m;        // surge added mass, a typical 5 %
  in.m_y = in.m_z = a.added_mass_fraction * in.m;
  const double k_xx = a.k_xx_over_B * a.B, k_yy = a.k_yy_over_L * L;
  in.L_xx = c.L_xx.value_or(in.m * k_xx * k_xx);
  in.L_yy = in.L_zz = in.m * k_yy * k_yy;
  in.L_x = c.L_x.value_or(a.added_inertia_fraction * in.L_xx);
  in.L_y = in.L_z = a.added_mass_fraction * in.L_yy;
  in.x1 = a.x1;
  in.M_kr = makeConstant(a.M_kr);
  if (c.cargo_mass > 0.0) {
    PaperCargoItem item;
    item.weight = makeConstant(c.cargo_mass * a.g);  // landed at t = 0
    item.p_GC = a.p_BC - Vector3(0.0, 0.0, a.KG);    // G at midship on the centreline
    item.lever = leverArmsFromPosition(item.p_GC);
    in.cargo.push_back(item);
  }
  return in;
}

BoxBargeInput modelBInput(const PaperStudyAssumptions& a, const Case& c) {
  return makeStudyBoxBargeInput(a, c.V, c.rho, c.cargo_mass, c.L_xx, c.L_x);
}

void addPoint(const PaperStudyAssumptions& a, const Case& c, double x, StudyCurve& curve) {
  curve.x.push_back(x);
  curve.theta_a.push_back(
      PaperModel(modelAInput(a, c)).calcMotion({a.t_star}).history.eta[0][kRoll]);
  const BoxBargeModel barge = buildBoxBarge(modelBInput(a, c));
  curve.theta_b.push_back(LinearModel(barge.input).calcMotion({a.t_star}).eta[0][kRoll]);
}

std::vector<double> linspace(double from, double to, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(from + (to - from) * k / (n - 1));
  return v;
}

}  // namespace

StudyFigure studyRollVsHeelingMoment(const PaperStudyAssumptions& assumptions,
                                     const std::vector<double>& M_kr_values,
                                     const std::vector<double>& cargo_masses) {
  StudyFigure figure{"M_kr (N m)", {}};
  for (double mass : cargo_masses) {
    StudyCurve curve{"P (kg)", mass, {}, {}, {}};
    for (double M : M_kr_values) {
      PaperStudyAssumptions a = assumptions;
      a.M_kr = M;
      addPoint(a, {a.V, a.rho, mass, std::nullopt, std::nullopt}, M, curve);
    }
    figure.curves.push_back(curve);
  }
  return figure;
}

StudyFigure studyRollVsDisplacement(const PaperStudyAssumptions& assumptions,
                                    const std::vector<double>& V_values,
                                    const std::vector<double>& densities) {
  StudyFigure figure{"V (m^3)", {}};
  for (double rho : densities) {
    StudyCurve curve{"rho (kg/m^3)", rho, {}, {}, {}};
    for (double V : V_values) {
      addPoint(assumptions, {V, rho, assumptions.cargo_mass, std::nullopt, std::nullopt}, V, curve);
    }
    figure.curves.push_back(curve);
  }
  return figure;
}

StudyFigure studyRollVsInertia(const PaperStudyAssumptions& assumptions,
                               const std::vector<double>& L_xx_values,
                               const std::vector<double>& L_x_values) {
  StudyFigure figure{"L_xx (kg m^2)", {}};
  for (double L_x : L_x_values) {
    StudyCurve curve{"L_x (kg m^2)", L_x, {}, {}, {}};
    for (double L_xx : L_xx_values) {
      addPoint(assumptions, {assumptions.V, assumptions.rho, assumptions.cargo_mass, L_xx, L_x},
               L_xx, curve);
    }
    figure.curves.push_back(curve);
  }
  return figure;
}

StudyTimeHistories studyTimeHistories(const PaperStudyAssumptions& a,
                                      const std::vector<double>& times) {
  // the paper's Fig. 4 labels the third curve "trim" but plots Phi, by its definitions the
  // rotation about z (yaw); both pitch and yaw are returned, by name, in eta. in model A the
  // yaw stays 0 (M_z = 0, z2n = 0) and the trim psi falls (cargo aft); z falls as
  // -P t^2 / (2 (m + m_z + m_c)) with z up (the paper's rising z suggests z measured down)
  const Case c{a.V, a.rho, a.cargo_mass, std::nullopt, std::nullopt};
  StudyTimeHistories out;
  out.model_a = PaperModel(modelAInput(a, c)).calcMotion(times).history;
  out.model_b = LinearModel(buildBoxBarge(modelBInput(a, c)).input).calcMotion(times);
  return out;
}

std::vector<double> defaultHeelingMoments() { return linspace(0.0, 1.0e6, 11); }
std::vector<double> defaultDisplacements() { return linspace(5.0e4, 2.0e5, 16); }
std::vector<double> defaultCargoMasses() { return {20.0e3, 50.0e3, 80.0e3}; }
std::vector<double> defaultDensities() { return {1000.0, 1025.0, 1050.0}; }

namespace {
double referenceRollInertia(const PaperStudyAssumptions& a) {
  const double k = a.k_xx_over_B * a.B;
  return a.rho * a.V * k * k;
}
}  // namespace

std::vector<double> defaultRollInertias(const PaperStudyAssumptions& assumptions) {
  const double I0 = referenceRollInertia(assumptions);
  return linspace(0.5 * I0, 2.0 * I0, 16);
}

std::vector<double> defaultAddedRollInertias(const PaperStudyAssumptions& assumptions) {
  const double I0 = referenceRollInertia(assumptions);
  return {0.1 * I0, 0.3 * I0, 0.5 * I0};
}

BoxBargeInput makeStudyBoxBargeInput(const PaperStudyAssumptions& a, double V, double rho,
                                     double cargo_mass, std::optional<double> L_xx,
                                     std::optional<double> L_x) {
  const Case c{V, rho, cargo_mass, L_xx, L_x};
  BoxBargeInput in;
  in.L = calcStudyHullLength(a, c.V);
  in.B = a.B;
  in.T = a.T;
  in.KG = a.KG;
  in.rho = c.rho;
  in.g = a.g;
  const double m = c.rho * c.V;
  const double f = a.added_mass_fraction;
  in.radius_of_gyration = Vector3(a.k_xx_over_B * a.B, a.k_yy_over_L * in.L, a.k_yy_over_L * in.L);
  double added_roll = a.added_inertia_fraction;
  if (c.L_xx) {
    in.radius_of_gyration[0] = std::sqrt(*c.L_xx / m);
    added_roll = c.L_x.value_or(a.added_inertia_fraction * *c.L_xx) / *c.L_xx;
  }
  in.added_mass_fraction << 0.05, f, f, added_roll, f, f;
  in.damping_ratio << 0.0, 0.0, a.heave_damping_ratio, a.roll_damping_ratio, a.heave_damping_ratio,
      0.0;
  if (c.cargo_mass > 0.0) {
    BoxBargeCargo item;
    item.mass = c.cargo_mass;
    item.p_BC = a.p_BC;
    in.cargo.push_back(item);
  }
  in.external[kRoll] = makeConstant(a.M_kr);
  return in;
}

}  // namespace shipmotion
