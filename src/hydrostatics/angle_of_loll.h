// The angle of loll of a loading condition whose upright equilibrium is unstable (GM_T < 0):
// the heel, on each side, at which the righting lever GZ at constant displacement, which
// first heels the hull further (GZ < 0 at a small starboard heel), returns to zero and
// rights it. For a wall-sided hull tan(phi_loll) = sqrt(-2 GM_T / BM_T) (PHYSICS.md 4).
#pragma once

#include "src/core/conventions.h"
#include "src/geometry/hull_mesh.h"

namespace shipmotion {

struct AngleOfLoll {
  double starboard = 0.0;        // rad, > heel0: the first heel above heel0 where GZ returns to 0
  double port = 0.0;             // rad, < heel0: the same to port
  bool found_starboard = false;  // false: GZ stays negative to heel0 + 90 deg
  bool found_port = false;
};

// mass in kg, p_BG in m in B, heel0 the equilibrium heel (rad) whose GM_T is negative.
// GZ is scanned in 2 deg steps from heel0 to +-90 deg, then the first sign change on each
// side is refined by bisection to 1e-8 rad. throws std::invalid_argument as computeGzCurve.
AngleOfLoll computeAngleOfLoll(const HullMesh& mesh, double mass, const Vector3& p_BG, double heel0,
                               double rho = kDefaultWaterDensity, double g = kDefaultGravity);

}  // namespace shipmotion
