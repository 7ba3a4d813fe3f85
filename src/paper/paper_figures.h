// The paper's Figs. 1-4 (section 3) with the three models side by side: model A
// (the paper's eqs. 2-3 as written) and model B (linearised restoring on the
// box barge) from src/paper/paper_studies.h, and model C, the Simbody simulation of
// the same box barge: 250 x 32 m at T = 12.5 m (V = 1.0e5 m^3), the same KG,
// radii of gyration, added mass and damping, the cargo placed at t = 0 at
// PaperStudyAssumptions::p_BC and the constant heeling moment M_kr about x_B.
// Figs. 1-3 read theta at t* on a reduced grid for model C; Fig. 4 gives the
// time histories of roll, pitch, yaw and heave of all three models.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "src/analytic/box_barge.h"
#include "src/analytic/motion_history.h"
#include "src/hydrostatics/hydrostatics.h"
#include "src/output/report.h"
#include "src/paper/paper_studies.h"
#include "src/simulation/vessel_model.h"

namespace shipmotion {

// what model C adds to PaperStudyAssumptions (the paper states none of it).
struct PaperSimulationAssumptions {
  // box depth D (m): the deck; the cargo's centre 15 m above keel is a 2.59 m
  // high container standing on it (D + 2.59 / 2 = 15 m)
  double D = 13.705;
  // the cargo as a 20 ft container block (m) for its own inertia (models A and
  // B: a point mass; the block's own roll inertia is ~4e-6 of the vessel's)
  Vector3 cargo_size = Vector3(6.06, 2.44, 2.59);
  std::string integrator = "rk_merson";
  double accuracy = 1e-9;        // integrator relative accuracy
  int grid_stride = 5;           // Figs. 1-3: model C at every grid_stride-th point (and the last)
  double fig4_duration = 120.0;  // s
  double fig4_output_interval = 0.25;  // s
};

// one case of the studies: the values a figure varies.
struct PaperCase {
  double V = 1.0e5;            // m^3
  double rho = 1025.0;         // kg/m^3
  double cargo_mass = 5e4;     // kg, placed at t = 0
  double M_kr = 5.0e5;         // N m, constant from t = 0
  std::optional<double> L_xx;  // lightship roll inertia about G (kg m^2); unset: m (k_xx/B B)^2
  std::optional<double> L_x;   // added roll inertia (kg m^2); unset: added_inertia_fraction L_xx
};

// the study case of the assumptions (V, rho, P, M_kr).
PaperCase makeStudyCase(const PaperStudyAssumptions& assumptions);

// the box barge of model B for a case, as paper_studies.cpp builds it
// (lightship floating at T with mass rho V, L = V / (B T), cargo landed at t =
// 0, M_kr on roll).
BoxBargeInput makePaperBoxBargeInput(const PaperStudyAssumptions& assumptions, const PaperCase& c);

// model C's vessel for a case: box hull L x B x D, lightship mass rho V at G =
// (0, 0, KG), inertia diag(L_xx, m k_yy^2, m k_yy^2), added mass diag(0.05 m, f
// m, f m, L_x, f L_yy, f L_zz) about G (f = added_mass_fraction), linear
// damping about G equal to model B's coefficients after loading (heave, roll,
// pitch; none in surge, sway, yaw), the cargo item "P" placed at t = 0 and the
// heeling moment M_kr.
VesselModel makePaperVesselModel(const PaperStudyAssumptions& assumptions, const PaperCase& c,
                                 const PaperSimulationAssumptions& simulation);

// the lightship's equilibrium, the start of every run: upright, Bo a draft T
// below the water.
HullPose makePaperInitialPose(const PaperStudyAssumptions& assumptions);

// model C's time history at 0, dt, 2 dt, .. duration: eta[kHeave] is the heave
// of the hull point at the lightship G, from its position at t = 0 (as models A
// and B report G); the angles are those of the hull; x and y are those of Bo.
// throws std::runtime_error if the run stops early.
MotionHistory simulatePaperCase(const PaperStudyAssumptions& assumptions, const PaperCase& c,
                                const PaperSimulationAssumptions& simulation, double duration,
                                double output_interval);

// model C's roll (rad) at t* for a case.
double simulateRollAtTStar(const PaperStudyAssumptions& assumptions, const PaperCase& c,
                           const PaperSimulationAssumptions& simulation);

// a figure of Figs. 1-3: A and B at every grid point; C where simulated (NaN
// elsewhere).
struct PaperFigure {
  StudyFigure study;
  std::vector<std::vector<double>> theta_c;  // [curve][point] (rad)
  // Fig. 2 only: model A with m and L_xx held at the study values (eq. 3 as
  // written)
  std::vector<std::vector<double>> theta_a_as_written;  // [curve][point] (rad), may be empty
};

struct PaperFigure4 {
  MotionHistory model_a, model_b,
      model_c;  // heave of G (A, B) and of the hull point at G (C)
};

struct PaperFiguresResult {
  PaperFigure fig1, fig2, fig3;
  PaperFigure4 fig4;
  int simulations = 0;     // model C runs
  double wall_time = 0.0;  // s, of model C
};

PaperFiguresResult computePaperFigures(const PaperStudyAssumptions& assumptions,
                                       const PaperSimulationAssumptions& simulation);

// the report's sections: assumptions, the four figures with their paragraphs.
std::vector<ReportSection> makePaperFiguresReport(const PaperStudyAssumptions& assumptions,
                                                  const PaperSimulationAssumptions& simulation,
                                                  const PaperFiguresResult& result);

// the CSV file names written into the output directory, in order.
std::vector<std::string> paperFigureCsvNames();

// writes the CSVs (one per figure) and report.html into dir (created if
// missing); returns the report's path. Warnings about plots gnuplot could not
// draw go to `status`.
std::string writePaperFigures(const std::string& dir, const PaperStudyAssumptions& assumptions,
                              const PaperSimulationAssumptions& simulation,
                              const PaperFiguresResult& result, ReportStatus* status);

}  // namespace shipmotion
