// Rigid mass properties of a vessel or an item, in the hull frame B.
#pragma once

#include <string>

#include "src/core/conventions.h"

namespace shipmotion {

struct MassProperties {
  double mass = 0.0;                // kg
  Vector3 p_BG = Vector3::Zero();   // centre of gravity in B (m)
  Matrix3 I_G_B = Matrix3::Zero();  // inertia about G, in B axes (kg m^2)
};

// throws std::invalid_argument naming `what` unless mass is finite and > 0, p_BG is finite
// and I_G_B is symmetric positive definite and satisfies the triangle inequalities.
void validateMassProperties(const MassProperties& properties, const std::string& what);

// a + b: total mass, combined G, inertia about the combined G (parallel-axis theorem).
MassProperties combine(const MassProperties& a, const MassProperties& b);

// inertia of a uniform solid block of size [lx, ly, lz] (m) about its centre.
Matrix3 blockInertia(double mass, const Vector3& size);

}  // namespace shipmotion
