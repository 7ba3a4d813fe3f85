// Stability of a vessel engaged in lifting (IMO 2008 IS Code, Part B, 2.9, as amended by
// MSC.415(97); README "Lifting criteria" says which numbers are used and where they come
// from). The lift is quasi-static: the suspended weight acts at the boom tip.
//
//   lift:      the vessel (with its counter-ballast and the crane at its G) plus the load's
//              mass at the tip; its equilibrium heel phi_1 (the heel from the lift), the
//              residual freeboard there (the lowest deck-edge point above the water) and the
//              residual righting area int r dphi from phi_1 to the lesser of the second
//              intercept and 40 deg, r the righting lever of the full G (heeling included)
//              taken positive towards upright
//   load drop: the load is lost at phi_1: the vessel without it (the counter-ballast now
//              unopposed) rolls from phi_1 through its new equilibrium phi_2 to the other
//              side. A1 = int |GZ_2| from phi_1 to phi_2 (the energy it gains), A2 = the
//              residual area beyond phi_2 to the lesser of the second intercept and 40 deg;
//              the dynamic roll-back phi_r is where the area beyond phi_2 equals A1 (energy,
//              no damping)
// GZ at each heel at constant displacement with free trim (computeGzCurve), so heel and
// trim are exact for the hull; a wall-sided box gives the closed forms of PHYSICS.md
// section 4. Angles signed as roll (positive = starboard down).
#pragma once

#include <string>
#include <vector>

#include "src/core/conventions.h"
#include "src/core/mass_properties.h"
#include "src/geometry/hull_mesh.h"
#include "src/hydrostatics/hydrostatic_table.h"

namespace shipmotion {

struct LiftingCase {
  std::string name;                   // the lifted item
  double time = 0.0;                  // s, the moment of the run the case stands for
  MassProperties vessel;              // everything but the load (counter-ballast included)
  double load_mass = 0.0;             // kg, > 0
  Vector3 p_B_tip = Vector3::Zero();  // m in B, where the load's weight acts
};

// the limits the criteria compare with (README "Lifting criteria")
struct LiftingLimits {
  double max_heel = degToRad(10.0);             // rad, heel from the lift
  double min_freeboard = 0.5;                   // m, residual freeboard
  double min_residual_area = 0.03;              // m rad, residual righting area
  double max_heel_after_drop = degToRad(15.0);  // rad, equilibrium after the load is lost
  double min_area_ratio = 1.4;                  // A2 / A1 after the load is lost
  double end_angle = degToRad(40.0);            // rad, where the areas end at the latest
};

struct LiftingCriteria {
  std::string name;
  double time = 0.0;                         // s, as the case
  double heel = 0.0;                         // rad, phi_1
  double trim = 0.0;                         // rad, pitch at phi_1
  double residual_freeboard = 0.0;           // m
  double residual_area = 0.0;                // m rad
  double heel_after_drop = 0.0;              // rad, phi_2
  double roll_back = 0.0;                    // rad, phi_r (NaN: A1 exceeds the area available)
  double area_A1 = 0.0, area_A2 = 0.0;       // m rad
  std::vector<StabilityCriterion> criteria;  // in the order above; all must pass
  bool pass() const;
};

// throws std::invalid_argument (from the equilibrium solver) when a condition does not float
LiftingCriteria evaluateLiftingCriteria(const HullMesh& mesh, const LiftingCase& lift,
                                        double rho = kDefaultWaterDensity,
                                        double g = kDefaultGravity,
                                        const LiftingLimits& limits = {});

}  // namespace shipmotion
