// The box barge of PHYSICS.md section 4 (L = 100, B = 20, D = 10, T = 5, KG = 6) and its
// closed-form hydrostatics, shared by the dynamics tests.
#pragma once

#include <cmath>
#include <memory>

#include "forces/added_mass.h"
#include "src/core/conventions.h"
#include "src/geometry/hull_mesh.h"
#include "src/hydrostatics/hydrostatics.h"
#include "src/simulation/vessel_model.h"

namespace shipmotion::testing {

struct BoxBarge {
  double L = 100.0, B = 20.0, D = 10.0, T = 5.0, KG = 6.0;
  double rho = 1025.0, g = 9.81;
  double k_xx = 8.0, k_yy = 25.0, k_zz = 26.0;  // radii of gyration about G (m)

  double volume() const { return L * B * T; }
  double mass() const { return rho * volume(); }
  double BM_T() const { return B * B / (12.0 * T); }
  double BM_L() const { return L * L / (12.0 * T); }
  double GM_T() const { return T / 2.0 + BM_T() - KG; }
  double GM_L() const { return T / 2.0 + BM_L() - KG; }
  double C33() const { return rho * g * L * B; }
  double C44() const { return rho * g * volume() * GM_T(); }
  double C55() const { return rho * g * volume() * GM_L(); }
  double Ixx() const { return mass() * k_xx * k_xx; }
  double Iyy() const { return mass() * k_yy * k_yy; }
  double Izz() const { return mass() * k_zz * k_zz; }

  // the upright equilibrium pose: Bo a draft T below the surface
  HullPose equilibrium() const {
    HullPose pose;
    pose.p_WBo = Vector3(0.0, 0.0, -T);
    return pose;
  }

  // A given as diagonal about G, shifted to Bo.
  VesselModel model(const Vector6& added_mass_G = Vector6::Zero()) const {
    VesselModel model;
    model.mesh = std::make_shared<HullMesh>(makeBoxHull(L, B, D));
    model.lightship.mass = mass();
    model.lightship.p_BG = Vector3(0.0, 0.0, KG);
    model.lightship.I_G_B = Vector3(Ixx(), Iyy(), Izz()).asDiagonal();
    model.added_mass_Bo =
        shiftInertiaMatrix(Matrix6(added_mass_G.asDiagonal()), model.lightship.p_BG);
    model.damping.p_BR = model.lightship.p_BG;
    model.water_density = rho;
    model.gravity = g;
    return model;
  }
};

}  // namespace shipmotion::testing
