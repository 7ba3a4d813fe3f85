// The study cases and model C (the Simbody run of the box barge). The figures are computed in
// paper_figures_compute.cpp, the report is built in paper_figures_report.cpp and the files are
// written in paper_figures_csv.cpp.
#include "src/paper/paper_figures.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "forces/added_mass.h"
#include "forces/external_load.h"
#include "src/analytic/linear_model.h"
#include "src/core/mass_properties.h"
#include "src/core/time_function.h"
#include "src/loading/cargo_plan.h"
#include "src/paper/paper_figures_common.h"
#include "src/simulation/simulator.h"

namespace shipmotion {

using paper_figures_detail::lightshipMass;
using paper_figures_detail::lightshipRollInertia;

PaperCase makeStudyCase(const PaperStudyAssumptions& a) {
  PaperCase c;
  c.V = a.V;
  c.rho = a.rho;
  c.cargo_mass = a.cargo_mass;
  c.M_kr = a.M_kr;
  return c;
}

BoxBargeInput makePaperBoxBargeInput(const PaperStudyAssumptions& a, const PaperCase& c) {
  PaperStudyAssumptions with_moment = a;
  with_moment.M_kr = c.M_kr;
  return makeStudyBoxBargeInput(with_moment, c.V, c.rho, c.cargo_mass, c.L_xx, c.L_x);
}

VesselModel makePaperVesselModel(const PaperStudyAssumptions& a, const PaperCase& c,
                                 const PaperSimulationAssumptions& s) {
  const double L = calcStudyHullLength(a, c.V);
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
  A_G << 0.05 * m, f * m, f * m, c.L_x.value_or(a.added_inertia_fraction * L_xx), f * L_yy,
      f * L_yy;
  model.added_mass_Bo = shiftInertiaMatrix(Matrix6(A_G.asDiagonal()), model.lightship.p_BG);
  // model B's damping after loading, b = 2 zeta sqrt(C (M + A)), about G
  const BoxBargeModel barge = buildBoxBarge(makePaperBoxBargeInput(a, c));
  const LinearSegment& loaded = barge.conditions.back().segment;
  model.damping.p_BR = model.lightship.p_BG;
  for (const int dof : {kHeave, kRoll, kPitch}) model.damping.linear[dof] = loaded.damping[dof];
  model.loads.push_back(makeHeelingMoment(makeConstant(c.M_kr)));
  if (c.cargo_mass > 0.0) {
    CargoItem item;
    item.name = "P";
    item.properties.mass = c.cargo_mass;
    item.properties.p_BG = a.p_BC;
    item.properties.I_G_B = blockInertia(c.cargo_mass, s.cargo_size);
    item.load = {0.0, 0.0};  // placed at t = 0
    model.cargo = std::make_shared<CargoPlan>(
        std::vector<CargoItem>{item}, std::vector<BallastTank>{}, std::vector<BallastTransfer>{});
  }
  return model;
}

HullPose makePaperInitialPose(const PaperStudyAssumptions& a) {
  HullPose pose;
  pose.p_WBo = Vector3(0.0, 0.0, -a.T);
  return pose;
}

MotionHistory simulatePaperCase(const PaperStudyAssumptions& a, const PaperCase& c,
                                const PaperSimulationAssumptions& s, double duration,
                                double output_interval) {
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
    throw std::runtime_error("paper figures: model C stopped early: " + result.stop_message);
  }
  const Vector3& p_BG0 = model.lightship.p_BG;
  const double z_G0 = -a.T + a.KG;
  MotionHistory history;
  for (const OutputRow& row : result.rows) {
    const SimTK::Rotation R_WB =
        rotationFromRollPitchYaw(row.eta[kRoll], row.eta[kPitch], row.eta[kYaw]);
    Vector6 eta = row.eta;
    eta[kHeave] = row.eta[kHeave] + toEigen(R_WB).row(2).dot(p_BG0) - z_G0;
    history.time.push_back(row.time);
    history.eta.push_back(eta);
    history.rates.push_back(row.nu);  // in B (small angles: the rates of eta)
  }
  return history;
}

double simulateRollAtTStar(const PaperStudyAssumptions& a, const PaperCase& c,
                           const PaperSimulationAssumptions& s) {
  const MotionHistory history = simulatePaperCase(a, c, s, a.t_star, a.t_star);
  if (history.time.empty() || std::abs(history.time.back() - a.t_star) > 1e-9 * a.t_star) {
    throw std::runtime_error("paper figures: model C has no row at t*");
  }
  return history.eta.back()[kRoll];
}

}  // namespace shipmotion
