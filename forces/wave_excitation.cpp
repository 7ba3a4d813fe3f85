#include "forces/wave_excitation.h"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <utility>

namespace shipmotion {

namespace {

bool insideFrequencies(const BemData& data, double omega) {
  return !data.omega.empty() && omega >= data.omega.front() && omega <= data.omega.back();
}

}  // namespace

LinearWaveExcitationLoad::LinearWaveExcitationLoad(std::shared_ptr<const BemData> data,
                                                   std::shared_ptr<const WaveField> field,
                                                   ExcitationPart part, const Vector3& p_BO)
    : data_(std::move(data)), field_(std::move(field)), part_(part), p_BO_(p_BO) {
  for (const WaveComponent& c : field_->getComponents()) {
    if (!insideFrequencies(*data_, c.omega)) {
      X_.push_back(ComplexVector6::Zero());
      skipped_.push_back(c.omega);
      continue;
    }
    // throws std::invalid_argument for a heading outside the data (model building reports it)
    X_.push_back(interpolateExcitation(*data_, c.omega, c.heading, part_));
  }
}

// a heading outside the data keeps the coefficients at yaw 0 (a force never throws)
ComplexVector6 LinearWaveExcitationLoad::excitationAtHeading(std::size_t j, double heading) const {
  try {
    return interpolateExcitation(*data_, field_->getComponents()[j].omega, heading, part_);
  } catch (const std::invalid_argument&) {
    return X_[j];
  }
}

Vector6 LinearWaveExcitationLoad::calcLoad(const HullMotion& motion) const {
  const double ramp = field_->calcRampFactor(motion.time);
  Vector6 load = Vector6::Zero();
  if (ramp == 0.0) return load;
  const Vector3 p_WO = motion.p_WBo + motion.R_WB * p_BO_;
  const double yaw = std::atan2(motion.R_WB(1, 0), motion.R_WB(0, 0));
  // one heading in the data (e.g. an axisymmetric body): no heading to interpolate in
  const bool yawed = std::abs(yaw) > 1e-6 && data_->headings.size() > 1;
  const auto& components = field_->getComponents();
  for (std::size_t j = 0; j < components.size(); ++j) {
    const WaveComponent& c = components[j];
    if (c.amplitude == 0.0 || X_[j].isZero(0.0)) continue;
    const double theta =
        c.wave_number * (p_WO.x() * std::cos(c.heading) + p_WO.y() * std::sin(c.heading)) +
        c.phase - c.omega * motion.time;
    const std::complex<double> zeta = c.amplitude * std::polar(1.0, theta);
    const ComplexVector6 X = yawed ? excitationAtHeading(j, c.heading - yaw) : X_[j];
    for (int i = 0; i < 6; ++i) load(i) += (X(i) * zeta).real();
  }
  return ramp * load;
}

}  // namespace shipmotion
