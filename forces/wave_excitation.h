// Linear wave excitation from BEM coefficients (the first-order Froude-Krylov +
// diffraction force of linear theory; Newman, Marine Hydrodynamics (1977) ch. 6.18):
//   tau_exc(t) = r(t) sum_j Re( X(omega_j, beta_j - psi) a_j e^(i (k_j . p_O + eps_j)) e^(-i
//   omega_j t) )
// for the sea's components j (wave_field.h: zeta_j = a_j cos(k_j . p - omega_j t + eps_j),
// i.e. the complex amplitude a_j e^(i (k_j . p + eps_j)) in the e^(-i omega t) form that
// bem_data.h uses), with p_O the horizontal position in W of the BEM frame's origin O
// (where the data's phase is referred to) at the hull's current pose, psi the hull's yaw
// (the data's headings are relative to the body's x axis) and X interpolated in frequency
// and heading (interpolateExcitation). X is about Bo in B axes (the data shifted at
// model building). Linear theory: the load is that on the body at its mean position,
// expressed in B; a component outside the data's frequencies is left out (its frequency
// is reported once at model building, never thrown here).
//
// part kTotal: Froude-Krylov + diffraction, for a hull whose only other wave load is the
// calm-water hydrostatics; kDiffraction: the diffraction part only, beside the exact
// nonlinear Froude-Krylov load (wave_load.h), so that Froude-Krylov is counted once.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "forces/hull_load.h"
#include "src/hydrodynamics/bem_data.h"
#include "src/waves/wave_field.h"

namespace shipmotion {

class LinearWaveExcitationLoad : public HullLoad {
 public:
  // data about Bo in B; p_BO: the BEM frame's origin in B (m). The coefficients are
  // tabulated per component at construction (interpolated at each component's frequency
  // and at the headings relative to yaw 0); a yawing hull re-interpolates in heading.
  LinearWaveExcitationLoad(std::shared_ptr<const BemData> data,
                           std::shared_ptr<const WaveField> field, ExcitationPart part,
                           const Vector3& p_BO);

  Vector6 calcLoad(const HullMotion& motion) const override;
  std::string name() const override {
    return part_ == ExcitationPart::kTotal ? "wave_excitation" : "diffraction";
  }
  // frequencies (rad/s) of the components outside the data, which get no load
  const std::vector<double>& getSkippedFrequencies() const { return skipped_; }

 private:
  std::shared_ptr<const BemData> data_;
  std::shared_ptr<const WaveField> field_;
  ExcitationPart part_;
  Vector3 p_BO_;
  std::vector<ComplexVector6> X_;  // per component at yaw 0 (zero when outside the data)
  std::vector<double> skipped_;

  ComplexVector6 excitationAtHeading(std::size_t j, double heading) const;
};

}  // namespace shipmotion
