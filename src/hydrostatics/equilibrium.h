// Free-floating equilibrium of a hull in calm water: heave, roll and pitch at which the
// buoyancy balances the weight and the centre of buoyancy lies on the vertical through G.
#pragma once

#include "src/core/conventions.h"
#include "src/core/mass_properties.h"
#include "src/geometry/hull_mesh.h"
#include "src/hydrostatics/hydrostatics.h"

namespace shipmotion {

struct EquilibriumOptions {
  // which angles are solved for; a fixed angle keeps its value below (rad)
  bool free_roll = true;
  bool free_pitch = true;
  double roll = 0.0;   // rad, start value, or the fixed heel when free_roll is false
  double pitch = 0.0;  // rad, start value, or the fixed trim when free_pitch is false
  // convergence: |rho V - m| / m and the horizontal B-G levers over the hull length
  double tolerance = 1e-12;
  int max_iterations = 60;
};

struct FloatingEquilibrium {
  double heave = 0.0;  // z of Bo in W (m); the draft at Bo is -heave for an upright hull
  double roll = 0.0;   // rad, positive starboard down
  double pitch = 0.0;  // rad, positive bow down
  HullPose pose;       // yaw 0, x = y = 0
  SubmergedProperties submerged;
  Vector3 p_WG = Vector3::Zero();            // centre of gravity in W (m)
  double volume_residual = 0.0;              // (rho V - m) / m at the solution
  Vector3 lever_residual = Vector3::Zero();  // (p_WC - p_WG) / length, z component 0
  int iterations = 0;
};

// solves rho V = m and x_C = x_G, y_C = y_G in W (the free angles only) by Newton's method
// with a finite-difference Jacobian and a backtracking line search, starting from the
// upright draft m / (rho V_total) times the hull's height. mass in kg, p_BG in m,
// rho in kg/m^3, g in m/s^2 (the balance does not depend on g, but it must be valid).
// throws std::invalid_argument for a non-positive or NaN mass, rho or g, a non-finite
// p_BG, or a mass above rho V_total ("no floating equilibrium"); std::runtime_error if
// Newton's method fails to converge.
FloatingEquilibrium findEquilibrium(const HullMesh& mesh, double mass, const Vector3& p_BG,
                                    double rho = kDefaultWaterDensity, double g = kDefaultGravity,
                                    const EquilibriumOptions& options = {});

FloatingEquilibrium findEquilibrium(const HullMesh& mesh, const MassProperties& loading,
                                    double rho = kDefaultWaterDensity, double g = kDefaultGravity,
                                    const EquilibriumOptions& options = {});

// R_WB = Ry(pitch) Rx(roll) (yaw 0), as in conventions.h.
Matrix3 rotationFromRollPitch(double roll, double pitch);

}  // namespace shipmotion
