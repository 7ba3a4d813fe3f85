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
// The wetted surface follows the local elevation to first order and is split in two parts:
// - below the calm plane z = 0: each triangle of the ORIGINAL hull mesh is clipped at z = 0
//   and -int_{z<0} rho g h_w n dS (force and moment) is integrated exactly per component:
//   on a flat triangle e^(k z) e^(i theta) = e^(f) with f complex and linear in position, and
//   int_T e^f dS = 2 A e[f0, f1, f2], int_T lambda_i e^f dS = 2 A e[f_i, f0, f1, f2]
//   (Hermite-Genocchi; e[...] divided differences of exp at the vertex values f_i, lambda_i
//   barycentric), from closed forms when the f_i are well apart, a Taylor series when they
//   are close, and a pivoted recursion in the mixed case. Finite depth: cosh(k (z + h)) /
//   cosh(k h) = (e^(k z) + e^(-k (z + 2 h))) / (1 + e^(-2 k h)), two exponentials.
// - the waterline band, between z = 0 and the local surface z = zeta~: zeta~ is the
//   piecewise-linear interpolation of zeta, on the triangle's own vertices when its
//   horizontal extent is at most panel_size, otherwise on a horizontal grid of cells of at
//   most panel_size (split into triangles) laid over the triangle (a vertical side needs one
//   row of cells only: zeta depends on the horizontal position alone). The band term is
//     -[int_{z < zeta~} - int_{z < 0}] p_t n dS,  p_t = rho g (zeta~ - z)
//   (hydrostatic from the local surface, exact for the linear p_t over each clipped cell).
//   Above z = 0 this is the stretching stated above; in a trough (zeta < z < 0) it differs
//   from rho g (h_w(z) - z) by rho g (h_w(z) - h_w(0)) = O(k zeta z): an O(rho g k zeta^3)
//   force per unit waterline length, third order in the amplitude.
//   Only triangles reaching into |z| < sum_j a_j r(t) (the bound on |zeta|) are visited.
// In calm water (zero amplitude, or before the ramp starts) the load is exactly zero. The
// hull is assumed to stay above the seabed (the cosh form is not clamped there).
//
// Not included: diffraction (the scattering of the waves by the hull) and radiation (the
// waves the moving hull makes, i.e. frequency-dependent added mass and damping). A
// WaveExcitationModel is the place for frequency-dependent excitation coefficients later
// (e.g. diffraction force transfer functions X_j(omega, beta) per component); its load is
// added to the Froude-Krylov load.
//
// Depends only on time and pose (no velocity: the incident pressure at the hull's position).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "forces/hull_load.h"
#include "src/geometry/hull_mesh.h"
#include "src/waves/wave_field.h"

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
  // largest horizontal size (m) of a waterline cell; 0: the shortest wavelength of the
  // field divided by panels_per_wavelength.
  double panel_size = 0.0;
  double panels_per_wavelength = 8.0;  // > 0
  // threads of the fast path: 1 one; 2 the calling thread and a helper thread of this load
  // (created once with it) that share 64 chunks of the triangles, the chunks' sums added in a
  // fixed order, so the load is the same bit for bit with 1 or 2; 0 from the environment variable
  // SHIPMOTION_FK_THREADS (1 or 2) or, unset, 2 for a hull of kFroudeKrylovThreadTriangles
  // triangles or more on a machine with two cores or more
  int threads = 0;
};
constexpr size_t kFroudeKrylovThreadTriangles = 1000;

class FroudeKrylovLoad : public HullLoad {
 public:
  // mesh in B; water_density in kg/m^3 (> 0); gravity from the field. excitation may be
  // null. throws std::invalid_argument naming the bad input.
  FroudeKrylovLoad(std::shared_ptr<const HullMesh> mesh, std::shared_ptr<const WaveField> field,
                   double water_density, const WaveLoadOptions& options = {},
                   std::shared_ptr<const WaveExcitationModel> excitation = nullptr);
  ~FroudeKrylovLoad() override;
  FroudeKrylovLoad(const FroudeKrylovLoad&) = delete;
  FroudeKrylovLoad& operator=(const FroudeKrylovLoad&) = delete;

  // the fast path: the closed-form components summed per vertex (froude_krylov_closed_sum.h)
  // and waterline cells skipped where provably dry or wet throughout.
  Vector6 calcLoad(const HullMotion& motion) const override;
  // with two threads: hands the helper thread its chunks of calcLoad(motion), which the
  // caller's other loads then overlap; calcLoad with the same time and pose collects them
  void prepareLoad(const HullMotion& motion) const override;
  // the same load by the per-triangle, per-component integrals of every component (the code
  // before the fast path, kept as the reference for tests and benchmarks); agrees with
  // calcLoad to round-off (the test asks 1e-9 of rho g a A_wp).
  Vector6 calcLoadReference(const HullMotion& motion) const;
  std::string name() const override { return "froude_krylov"; }

  const WaveField& getWaveField() const { return *field_; }
  double getPanelSize() const { return panel_size_; }
  // triangles of the hull mesh (the panels integrated exactly).
  size_t getPanelCount() const { return mesh_->triangles.size(); }
  // 1 or 2: the threads the fast path uses (WaveLoadOptions::threads resolved)
  int getThreadCount() const { return helper_ ? 2 : 1; }

  class Helper;  // the helper thread and the evaluation it shares (wave_load.cpp)

 private:
  std::shared_ptr<const HullMesh> mesh_;
  std::shared_ptr<const WaveField> field_;
  std::shared_ptr<const WaveExcitationModel> excitation_;
  double rho_g_;  // N/m^3
  double panel_size_;
  std::unique_ptr<Helper> helper_;  // null: one thread
};

// the exact integrals over the flat triangle q (in W, all z <= 0) of the dynamic pressure
// head h_w (m) of the sea at one time, in its z <= 0 form: int h_w dS (m^3) and
// int h_w p dS (m^4, p the position in W). Used by FroudeKrylovLoad; exposed for tests.
struct DynamicHeadIntegral {
  double head = 0.0;
  Vector3 head_moment = Vector3::Zero();
};
DynamicHeadIntegral integrateDynamicHead(const WaveSnapshot& sea, const Vector3 q[3]);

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
