// The report's first section: what the paper states, what the three models are, and every
// value this reproduction assumes.
#include "src/paper/paper_figures_report.h"

#include <string>

#include "src/paper/paper_figures_common.h"

namespace shipmotion {
namespace paper_figures_detail {

namespace {

ReportText assumptionsText(const PaperStudyAssumptions& a, const PaperSimulationAssumptions& s) {
  return ReportText{
      "The paper (section 3, Figs. 1-4) states V = 1.0e5 m^3, rho = 1025 kg/m^3, "
      "M_kr = 5.0e5 N m and P = 20, 50, 80 t, and nothing else. Every other number below is "
      "an assumption of this reproduction. Model A is the paper's eq. (3) as written (a free "
      "body: theta = M t^2 / (2 (L_xx + L_x)) for a constant moment). Model B adds the "
      "linearised restoring C44 = rho g V GM_T and damping on the box barge of the same "
      "displacement. Model C is the Simbody simulation of that barge: exact hydrostatics of "
      "the box below the calm water plane, the cargo as a body placed on deck at t = 0, the "
      "constant heeling moment about x_B, added mass and linear damping about G. Figs. 1-3 "
      "read theta at t* = " +
          secs(a.t_star) + " s; model C is run on every " + std::to_string(s.grid_stride) +
          "th grid point (and the last) of each curve.",
      false};
}

// the vessel: hull, lightship, inertias and the cargo
void addVesselRows(const PaperStudyAssumptions& a, const PaperSimulationAssumptions& s,
                   const LoadedRoll& roll, ReportKeyValues& k) {
  const double L = calcStudyHullLength(a, a.V);
  const double L_xx0 = lightshipRollInertia(a, makeStudyCase(a));
  // GM_T = KB + BM - KG of the box: T / 2 + B^2 / (12 T) - KG
  const double GM_T = a.T / 2 + a.B * a.B / (12 * a.T) - a.KG;
  k.rows.emplace_back("paper: V, rho, M_kr, P", sig(1.0e5) + " m^3, " + sig(1025.0) + " kg/m^3, " +
                                                    sig(5.0e5) + " N m, " + tonnes(20e3) + " / " +
                                                    tonnes(50e3) + " / " + tonnes(80e3) + " t");
  k.rows.emplace_back("t* (Figs. 1-3)", secs(a.t_star) + " s, inside the roll period " +
                                            secs(roll.period) +
                                            " s (model A is the early-time asymptote)");
  k.rows.emplace_back("hull", "box L x B x D = " + len(L) + " x " + len(a.B) + " x " + len(s.D) +
                                  " m at T = " + len(a.T) +
                                  " m (L = V / (B T); Fig. 2 varies L with V)");
  k.rows.emplace_back("lightship",
                      "m = rho V (floats at T before the cargo arrives), KG = " + len(a.KG) +
                          " m, G at midship on the centreline, GM_T = " + len(GM_T) + " m");
  k.rows.emplace_back("radii of gyration", "k_xx = " + sig(a.k_xx_over_B) +
                                               " B, k_yy = k_zz = " + sig(a.k_yy_over_L) +
                                               " L; L_xx0 = " + sig(L_xx0) + " kg m^2");
  k.rows.emplace_back("added inertia",
                      "L_x = " + sig(a.added_inertia_fraction) +
                          " L_xx; m_y = m_z = " + sig(a.added_mass_fraction) +
                          " m, m_x = 0.05 m, L_y = L_z = " + sig(a.added_mass_fraction) +
                          " L_yy (B: fractions of the loaded inertia; C: diagonal about G)");
  k.rows.emplace_back(
      "cargo",
      "P landed at once at t = 0 at (x, y, z) = (" + len(a.p_BC.x()) + ", " + len(a.p_BC.y()) +
          ", " + len(a.p_BC.z()) +
          ") m in B: 10 m to starboard (its heel adds to M_kr), 20 m aft, 15 m above keel; "
          "a point mass in A and B, a " +
          len(s.cargo_size.x()) + " x " + len(s.cargo_size.y()) + " x " + len(s.cargo_size.z()) +
          " m block standing on the deck in C");
}

// the models: restoring, reading of Fig. 2, damping, integration, signs and the runs
void addModelRows(const PaperStudyAssumptions& a, const PaperSimulationAssumptions& s,
                  const PaperFiguresResult& r, ReportKeyValues& k) {
  k.rows.emplace_back("restoring lever x1 in eq. (3)",
                      len(a.x1) + " m (upright start), held constant");
  k.rows.emplace_back("Fig. 2 reading", a.inertia_from_displacement
                                            ? "m = rho V and L_xx = m k_xx^2 grow with V and rho "
                                              "(also shown: A as written with m, L_xx fixed)"
                                            : "m and L_xx fixed");
  k.rows.emplace_back("damping", "roll zeta = " + sig(a.roll_damping_ratio) +
                                     ", heave and pitch zeta = " + sig(a.heave_damping_ratio) +
                                     " (B; C uses the same coefficients b = 2 zeta sqrt(C (M + "
                                     "A)) about G); none in surge, sway, yaw; none in A");
  k.rows.emplace_back("model C integration", s.integrator + ", relative accuracy " +
                                                 sig(s.accuracy) + "; Fig. 4 over " +
                                                 secs(s.fig4_duration) + " s every " +
                                                 secs(s.fig4_output_interval) + " s");
  k.rows.emplace_back("signs (PHYSICS.md 1)",
                      "z up, positive roll starboard down, positive pitch bow down");
  k.rows.emplace_back("model C runs",
                      std::to_string(r.simulations) + " in " + secs(r.wall_time) + " s");
}

}  // namespace

ReportSection makeAssumptionsSection(const PaperStudyAssumptions& a,
                                     const PaperSimulationAssumptions& s,
                                     const PaperFiguresResult& r, const LoadedRoll& roll) {
  ReportSection section{"The case and the assumptions", {}};
  section.blocks.push_back(assumptionsText(a, s));
  ReportKeyValues k;
  addVesselRows(a, s, roll, k);
  addModelRows(a, s, r, k);
  section.blocks.push_back(k);
  return section;
}

}  // namespace paper_figures_detail
}  // namespace shipmotion
