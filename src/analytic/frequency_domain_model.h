// The frequency-domain model of a floating body with BEM data (issue 13): the steady
// response to each wave component by the body's coupled 6-DOF transfer function, summed by
// linear superposition (Newman, Marine Hydrodynamics (1977) ch. 6.19; Faltinsen (1990)
// ch. 3). With the time factor e^(-i omega t) of bem_data.h (x(t) = Re(X e^(-i omega t)),
// so x' = -i omega x),
//   [C - omega^2 (M + A(omega)) - i omega (B(omega) + D)] X(omega) = F_ex(omega) zeta_hat
// per component j of the sea (wave_field.h: zeta_hat_j = a_j e^(i (k_j . p_O + eps_j)),
// p_O the horizontal position of the BEM frame's origin at the mean pose), and
//   eta(t) = sum_j Re(X_j e^(-i omega_j t)).
// (The e^(+i omega t) form of the same equation has + i omega B.) The ramp-in is not
// modelled: this is the steady state the simulation tends to after its transient.
// Every matrix and vector is about one reference point P (G in `compare`), forces first,
// in the ship's dof order, motions the translations of P and small rotations.
#pragma once

#include <memory>
#include <vector>

#include "src/core/conventions.h"
#include "src/hydrodynamics/bem_data.h"
#include "src/hydrostatics/hydrostatics.h"
#include "src/waves/wave_field.h"

namespace shipmotion {

// X solving [C - omega^2 (M + A) - i omega B] X = F (omega rad/s > 0; M, A kg.., B kg/s..,
// C N/m.., F N..). throws std::invalid_argument when the matrix is singular (e.g. a dof
// with no mass, damping or stiffness).
ComplexVector6 solveFrequencyResponse(const Matrix6& M, const Matrix6& A, const Matrix6& B,
                                      const Matrix6& C, const ComplexVector6& F, double omega);

// the linear restoring of hydrostatics and gravity about the point p_WP (W, the hull at its
// equilibrium pose, the waterplane's moments of `submerged` about F) for a body of mass m
// (kg) with its centre of gravity at p_WG (m): with primes relative to P,
//   C33 = rho g A_wp,  C34 = rho g int y' dA,  C35 = -rho g int x' dA,
//   C44 = rho g int y'^2 dA + (rho g V z'_C - m g z'_G),  C45 = -rho g int x' y' dA,
//   C55 = rho g int x'^2 dA + (rho g V z'_C - m g z'_G),
//   C46 = -rho g V x'_C + m g x'_G,  C56 = -rho g V y'_C + m g y'_G
// (C43, C53, C54 by symmetry; WAMIT manual eq. 3.15). About G at equilibrium C44 is
// rho g V GM_T and C55 rho g V GM_L.
Matrix6 calcRestoringMatrix(const SubmergedProperties& submerged, double mass, const Vector3& p_WG,
                            const Vector3& p_WP, double rho, double g);

struct FrequencyDomainInput {
  std::shared_ptr<const BemData> data;  // A, B, F_ex about P (shiftReferencePoint), B axes
  Matrix6 mass = Matrix6::Zero();       // rigid-body mass matrix about P (kg, kg m, kg m^2)
  Matrix6 stiffness = Matrix6::Zero();  // restoring about P (calcRestoringMatrix)
  Matrix6 damping = Matrix6::Zero();    // linear damping besides B(omega), about P
  std::vector<WaveComponent> components;
  Vector3 p_WO = Vector3::Zero();  // the BEM frame's origin in W at the mean pose (m)
};

class FrequencyDomainModel {
 public:
  // solves every component; a component outside the data's frequencies is left out, as the
  // simulation's excitation leaves it out (getSkipped counts them). throws
  // std::invalid_argument for a heading outside the data or a singular system.
  explicit FrequencyDomainModel(FrequencyDomainInput input);

  // eta of P (translations m, small rotations rad) at time t (s), every component summed;
  // drift: a horizontal displacement (m, W) of the mean position from p_WO, which shifts the
  // phase of each component's incident wave by k_j . drift (a drifting free body)
  Vector6 calcMotion(double time, const Vector3& drift = Vector3::Zero()) const;
  // X_j per unit of nothing: the complex motion of component j (zero for a skipped one)
  const std::vector<ComplexVector6>& getResponses() const { return responses_; }
  int getSkipped() const { return skipped_; }
  // the longest period 2 pi / omega_j among the solved components (s); 0 without any
  double getLongestPeriod() const;

 private:
  FrequencyDomainInput input_;
  std::vector<ComplexVector6> responses_;
  int skipped_ = 0;
};

}  // namespace shipmotion
