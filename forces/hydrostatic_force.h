// Hydrostatic pressure on the hull in calm water: buoyancy and the restoring moments in
// heave, roll and pitch, emerging from the exact submerged geometry of the hull mesh.
//
// The pressure p = -rho g z (z < 0) integrated over the wetted surface gives
//   F_W = rho g V z_W  acting through the centre of buoyancy C,
// so with V and C from computeSubmerged (exact for the polyhedron),
//   tau = [F; (p_C - p_Bo) x F] in B, and the potential energy U = -rho g V z_C
// (F = -dU/dx; U grows as the hull is pushed down). Archimedes; e.g. Faltinsen, Sea Loads
// on Ships and Offshore Structures (1990), ch. 2.
#pragma once

#include <memory>

#include <Simbody.h>

#include "forces/hull_load.h"
#include "src/geometry/hull_mesh.h"
#include "src/hydrostatics/hydrostatics.h"

namespace shipmotion {

class HydrostaticLoad : public HullLoad {
 public:
  // water_density in kg/m^3 (> 0), gravity in m/s^2 (> 0).
  HydrostaticLoad(std::shared_ptr<const HullMesh> mesh, double water_density, double gravity);

  Vector6 calcLoad(const HullMotion& motion) const override;
  double calcPotentialEnergy(const HullMotion& motion) const override;
  bool dependsOnlyOnPose() const override { return true; }
  bool variesWithTime(double /*t0*/, double /*t1*/) const override { return false; }
  std::string name() const override { return "hydrostatics"; }

  SubmergedProperties calcSubmerged(const HullMotion& motion) const;
  const HullMesh& getMesh() const { return *mesh_; }

 private:
  std::shared_ptr<const HullMesh> mesh_;
  double rho_g_;  // N/m^3
};

SimTK::Force::Custom addHydrostaticForce(SimTK::GeneralForceSubsystem& forces,
                                         const SimTK::MobilizedBody& hull,
                                         std::shared_ptr<const HullMesh> mesh, double water_density,
                                         double gravity);

}  // namespace shipmotion
