// Froude-Krylov wave load: the undisturbed incident-wave pressure (wave_field.h) integrated
// over the instantaneous wetted hull,
//   tau = [ -int_S p_w n dS ; -int_S (p - p_Bo) x p_w n dS ]   (Faltinsen (1990) ch. 3.1),
// written as the difference to the calm-water hydrostatics (hydrostatic_force.h) so that
// hydrostatics + this load = the total pressure of the incident wave on the hull:
//   total pressure  p_t = rho g (-z) + rho g h_w(z)  below the local surface z < zeta, 0 above;
//   calm water      p_s = rho g (-z)                  below z = 0;
//   this load       = -int_{z < zeta} p_t n dS + int_{z < 0} p_s n dS
//                   = -int_{z < zeta} rho g h_w n dS - [int_{z < zeta} - int_{z < 0}] p_s n dS.
// h_w is the dynamic pressure head of the Airy components (cosh(k (z + h)) / cosh(k h)
// decay); above the mean surface (0 < z < zeta) it is held at its z = 0 value zeta, i.e. the
// pressure is hydrostatic from the local crest, p_t = rho g (zeta - z) ("linear
// extrapolation" stretching; not Wheeler). In a trough the hull between zeta and 0 is dry.
//
// The wetted surface follows the local elevation to first order: the hull mesh is refined
// once into panels no longer than panel_size, each panel is clipped where the linear
// interpolation of z - zeta between its vertices changes sign, and the clipped pieces are
// integrated with a 7-point degree-5 triangle rule (Strang and Fix 1973; Dunavant 1985) for
// the dynamic part and exactly for the hydrostatic band. In calm water (zero amplitude, or
// before the ramp starts) the two clipped surfaces coincide and the load is exactly zero.
//
// Not included: diffraction (the scattering of the waves by the hull) and radiation (the
// waves the moving hull makes, i.e. frequency-dependent added mass and damping). A
// WaveExcitationModel is the place for frequency-dependent excitation coefficients later
// (e.g. diffraction force transfer functions X_j(omega, beta) per component); its load is
// added to the Froude-Krylov load.
//
// Depends only on time and pose (no velocity: the incident pressure at the hull's position).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "forces/hull_load.h"
#include "src/hull_mesh.h"
#include "src/wave_field.h"

namespace shipmotion {

// frequency-dependent wave excitation besides Froude-Krylov (diffraction, later).
class WaveExcitationModel {
 public:
  virtual ~WaveExcitationModel() = default;
  // [F; M about Bo] in B (N, N m) for the sea `field` at motion.time and the hull's pose.
  virtual Vector6 calcExcitation(const WaveField& field, const HullMotion& motion) const = 0;
  virtual std::string name() const = 0;
};

struct WaveLoadOptions {
  // longest panel edge (m) of the refined hull mesh; 0: the shortest wavelength of the
  // field divided by panels_per_wavelength.
  double panel_size = 0.0;
  double panels_per_wavelength = 8.0;  // > 0
};

class FroudeKrylovLoad : public HullLoad {
 public:
  // mesh in B; water_density in kg/m^3 (> 0); gravity from the field. excitation may be
  // null. throws std::invalid_argument naming the bad input.
  FroudeKrylovLoad(std::shared_ptr<const HullMesh> mesh, std::shared_ptr<const WaveField> field,
                   double water_density, const WaveLoadOptions& options = {},
                   std::shared_ptr<const WaveExcitationModel> excitation = nullptr);

  Vector6 calcLoad(const HullMotion& motion) const override;
  std::string name() const override { return "froude_krylov"; }
  // true: reads the time and the pose only.
  bool dependsOnlyOnTimeAndPose() const { return true; }

  const WaveField& getWaveField() const { return *field_; }
  double getPanelSize() const { return panel_size_; }
  size_t getPanelCount() const { return panels_.size(); }

 private:
  struct Panel {
    Vector3 p_B[3];  // vertices in B (m), counter-clockwise seen from outside
  };
  std::shared_ptr<const HullMesh> mesh_;
  std::shared_ptr<const WaveField> field_;
  std::shared_ptr<const WaveExcitationModel> excitation_;
  double rho_g_;  // N/m^3
  double panel_size_;
  std::vector<Panel> panels_;
};

// the incident-wave elevation (m) at the point P of the hull (p_BoP in B), e.g. for output
// at midship or a wave probe: zeta at the horizontal position of P in W.
double calcElevationAtHullPoint(const WaveField& field, const HullMotion& motion,
                                const Vector3& p_BoP);

SimTK::Force::Custom addFroudeKrylovForce(SimTK::GeneralForceSubsystem& forces,
                                          const SimTK::MobilizedBody& hull,
                                          std::shared_ptr<const HullMesh> mesh,
                                          std::shared_ptr<const WaveField> field,
                                          double water_density,
                                          const WaveLoadOptions& options = {});

}  // namespace shipmotion
