// Linear hydrostatics about the floating equilibrium, the restoring of the Cummins equation
// as BEM codes write it, (M + A_inf) x'' + ... + C x = F (WEC-Sim's default; Falnes (2002)
// section 5.1), for vessel.hydrodynamics.hydrostatics = linear:
//   tau_H(q) = tau_0 + J (q - q_0),   q = [z of Bo in W, roll, pitch]
// in the heading frame H (W turned by the yaw: buoyancy stays vertical, as it is), with
// tau_0 = [F; M about Bo] of the hull mesh's exact buoyancy at the equilibrium q_0 (it
// balances the weight there) and J = d tau_H / d q there, by central differences of the
// exact mesh integral (HydrostaticLoad), once at construction; the load is then turned
// into B. J holds the pressure part only (C33 = -J(2, 0) = rho g A_wp, C44 = -J(3, 1) =
// rho g (I_wp + V KB) about Bo for an upright hull); gravity stays Simbody's exact weight,
// so the linearised total is WAMIT's C (its eq. 3.15). Surge, sway and yaw change nothing
// in calm water, exactly.
// Potential energy: U(q) = U_0 + g . dq + dq^T H dq / 2, the second-order Taylor expansion
// of the mesh's U = -rho g V z_C, by central differences (consistent with tau to O(h^2)).
// It is a HydrostaticLoad so that the output rows keep the mesh's exact submerged geometry
// (draft, displacement); only the load and its energy are linear. One evaluation: a 6x3
// matrix product and a rotation, independent of the mesh size.
#pragma once

#include <memory>

#include "forces/hydrostatic_force.h"
#include "src/hydrostatics/equilibrium.h"

namespace shipmotion {

class LinearHydrostaticLoad : public HydrostaticLoad {
 public:
  // equilibrium: the loading condition's floating equilibrium in calm water (its pose);
  // water_density in kg/m^3 and gravity in m/s^2, > 0.
  LinearHydrostaticLoad(std::shared_ptr<const HullMesh> mesh, double water_density, double gravity,
                        const FloatingEquilibrium& equilibrium);

  Vector6 calcLoad(const HullMotion& motion) const override;
  double calcPotentialEnergy(const HullMotion& motion) const override;
  std::string name() const override { return "hydrostatics"; }

  // -J(2..4, 0..2): the hydrostatic stiffness of heave, roll and pitch about Bo, in H
  // (N/m, N m/rad), the pressure part (without gravity's -m g z_G)
  Matrix3 getStiffness() const;
  const Vector6& getEquilibriumLoad() const { return tau_0_; }

 private:
  // [z - z_0, roll - roll_0, pitch - pitch_0]; rpy: the motion's [roll, pitch, yaw]
  // (conventions.h)
  Vector3 calcDeviation(const HullMotion& motion, const Vector3& rpy) const;

  Vector3 q_0_ = Vector3::Zero();
  Vector6 tau_0_ = Vector6::Zero();
  Eigen::Matrix<double, 6, 3> J_ = Eigen::Matrix<double, 6, 3>::Zero();
  double U_0_ = 0.0;
  Vector3 U_gradient_ = Vector3::Zero();
  Matrix3 U_hessian_ = Matrix3::Zero();
};

}  // namespace shipmotion
