// Added mass and added inertia of water, and the rigid-body inertia it combines with.
//
// The vessel's equations of motion in B about Bo (Fossen, Handbook of Marine Craft
// Hydrodynamics and Motion Control (2011), eqs. 3.48, 6.43-6.46):
//   (M_RB + A) nu' + C_RB(nu) nu + C_A(nu) nu = tau
// with the Kirchhoff form, valid for any constant symmetric 6x6 inertia M:
//   C(nu) nu = [w x p; v x p + w x h],  [p; h] = M nu,  nu = [v; w].
// Simbody integrates M_RB nu' + C_RB nu = tau + f_A. Choosing
//   f_A = -A (M_RB + A)^-1 (tau - C_RB nu - C_A nu) - C_A nu
// makes the two identical, exactly and explicitly (no previous-step acceleration), so
// it stays stable for any A, e.g. A22 > m. The price: tau must hold every load on the
// vessel, so one element (vessel_force.h) sums them. A is constant in B (frequency
// independent); the added mass does not weigh anything.
#pragma once

#include "src/core/conventions.h"
#include "src/core/mass_properties.h"

namespace shipmotion {

// C(nu) nu in the Kirchhoff form for the symmetric 6x6 inertia M (any reference point).
Vector6 calcCoriolisKirchhoff(const Matrix6& M, const Vector6& nu);

// M_RB about Bo in B for a rigid body with the given mass properties:
// [m 1, -m S(r_G); m S(r_G), I_G + m (|r_G|^2 1 - r_G r_G^T)].
Matrix6 calcRigidBodyInertia(const MassProperties& properties);

// an added-mass matrix given about point P (p_BP in B, axes of B) expressed about Bo:
// A_Bo = H^T A_P H with H = [1, -S(r); 0, 1], r = p_BoP, the velocity of P being H nu.
Matrix6 shiftInertiaMatrix(const Matrix6& A_P, const Vector3& p_BP);

// throws std::invalid_argument unless A is finite, symmetric and positive semi-definite.
void validateAddedMass(const Matrix6& A);

// f_A above: the load that, added to tau on the rigid composite, makes Simbody's
// accelerations those of the vessel with added mass. inverse_total_inertia is
// (M_RB + A)^-1, passed in because it only changes when the mass does.
Vector6 calcAddedMassCorrection(const Matrix6& M_RB, const Matrix6& A,
                                const Matrix6& inverse_total_inertia, const Vector6& tau,
                                const Vector6& nu);

}  // namespace shipmotion
