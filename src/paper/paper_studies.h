// The parametric studies of the paper's section 3 (Figs. 1-4), for model A (the paper's
// eqs. 2-3 as written) and model B (linearised restoring on a box barge of the same
// displacement). The paper gives V = 1.0e5 m^3, rho = 1025 kg/m^3, M_kr = 5.0e5 N m and
// P = 20, 50, 80 t, and nothing else; every other number is an assumption stated in
// PaperStudyAssumptions.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "src/analytic/box_barge.h"
#include "src/analytic/motion_history.h"
#include "src/core/conventions.h"

namespace shipmotion {

struct PaperStudyAssumptions {
  // paper values
  double V = 1.0e5;            // volumetric displacement (m^3)
  double rho = 1025.0;         // water density (kg/m^3)
  double M_kr = 5.0e5;         // heeling moment of external forces (N m), constant from t = 0
  double cargo_mass = 50.0e3;  // P = 50 t unless the study varies it (kg)
  double g = kDefaultGravity;  // m/s^2
  // assumptions
  double t_star = 2.0;  // s: time at which Figs. 1-3 read theta, well inside the roll period
                        // (model A is the early-time asymptote of the motion)
  // box hull of the given V: B and T fixed, L = V/(B T) (250 m at V = 1e5 m^3)
  double B = 32.0, T = 12.5;            // m
  double KG = 11.0;                     // lightship centre of gravity above keel (m): GM_T = 2.08 m
  double k_xx_over_B = 0.35;            // lightship roll radius of gyration / B
  double k_yy_over_L = 0.25;            // pitch and yaw radii of gyration / L
  double added_inertia_fraction = 0.2;  // L_x / L_xx, and A44 / I44 for model B
  double added_mass_fraction = 0.8;     // m_z / m, and heave, pitch, yaw added fractions
  // cargo landed at t = 0 on deck: 10 m to starboard (so its heel adds to M_kr), 20 m aft of
  // G (the paper's Fig. 4 shows a falling trim), 15 m above keel; a point mass
  Vector3 p_BC = Vector3(-20.0, -10.0, 15.0);  // m, in B (x from midship, y to port)
  // Fig. 2 reading of the paper (see paper_studies.cpp): the vessel floats at V before the
  // cargo arrives, so m = rho V and L_xx = m k_xx^2 grow with V and rho
  bool inertia_from_displacement = true;
  // the restoring lever x1 (m) of eq. (3), held at its initial value; 0 for an upright start
  double x1 = 0.0;
  double roll_damping_ratio = 0.05;  // model B
  double heave_damping_ratio = 0.2;  // model B, also pitch
};

// one curve of a figure: theta(t*) (rad) of models A and B at each x value.
struct StudyCurve {
  std::string parameter_name;   // e.g. "P (kg)"
  double parameter = 0.0;       // the curve's parameter value (SI)
  std::vector<double> x;        // abscissa (SI)
  std::vector<double> theta_a;  // roll at t* by model A (rad)
  std::vector<double> theta_b;  // roll at t* by model B (rad)
};

struct StudyFigure {
  std::string x_name;  // abscissa, e.g. "M_kr (N m)"
  std::vector<StudyCurve> curves;
};

// Fig. 1: theta(t*) vs M_kr (N m) for cargo masses (kg).
StudyFigure studyRollVsHeelingMoment(const PaperStudyAssumptions& assumptions,
                                     const std::vector<double>& M_kr_values,
                                     const std::vector<double>& cargo_masses);

// Fig. 2: theta(t*) vs V (m^3) for water densities (kg/m^3).
StudyFigure studyRollVsDisplacement(const PaperStudyAssumptions& assumptions,
                                    const std::vector<double>& V_values,
                                    const std::vector<double>& densities);

// Fig. 3: theta(t*) vs L_xx (kg m^2) for added moments of inertia L_x (kg m^2).
StudyFigure studyRollVsInertia(const PaperStudyAssumptions& assumptions,
                               const std::vector<double>& L_xx_values,
                               const std::vector<double>& L_x_values);

// Fig. 4: time histories of roll, heave and the third angle (eta = [x y z roll pitch yaw]).
struct StudyTimeHistories {
  MotionHistory model_a;
  MotionHistory model_b;
};
StudyTimeHistories studyTimeHistories(const PaperStudyAssumptions& assumptions,
                                      const std::vector<double>& times);

// the box barge of model B for one point of a study: the assumptions' hull at volume V (m^3)
// in water of density rho (kg/m^3), cargo_mass (kg) landed at t = 0 at p_BC, the roll
// inertias L_xx, L_x (kg m^2) when given, and the constant heeling moment M_kr.
BoxBargeInput makeStudyBoxBargeInput(const PaperStudyAssumptions& assumptions, double V, double rho,
                                     double cargo_mass, std::optional<double> L_xx = std::nullopt,
                                     std::optional<double> L_x = std::nullopt);

// the default grids of the figures.
// the box barge's length (m) for displacement V at the assumptions' B and T: L = V / (B T)
double calcStudyHullLength(const PaperStudyAssumptions& assumptions, double V);

std::vector<double> defaultHeelingMoments();  // 0 .. 1e6 N m
std::vector<double> defaultDisplacements();   // 5e4 .. 2e5 m^3
std::vector<double> defaultCargoMasses();     // 20, 50, 80 t (kg)
std::vector<double> defaultDensities();       // 1000, 1025, 1050 kg/m^3
// 0.5 .. 2 times the reference L_xx0 = rho V (k_xx_over_B B)^2 (kg m^2)
std::vector<double> defaultRollInertias(const PaperStudyAssumptions& assumptions);
// 0.1, 0.3, 0.5 times L_xx0 (kg m^2)
std::vector<double> defaultAddedRollInertias(const PaperStudyAssumptions& assumptions);

}  // namespace shipmotion
