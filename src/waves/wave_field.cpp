#include "src/waves/wave_field.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "src/core/invalid_input.h"

namespace shipmotion {
namespace {

void checkDepthAndGravity(const std::string& where, double depth, double gravity) {
  if (!(depth > 0.0) || std::isnan(depth))
    throwInvalidInput(where, "depth (m)", depth, "> 0 or deep");
  if (!(gravity > 0.0) || !std::isfinite(gravity)) {
    throwInvalidInput(where, "gravity (m/s^2)", gravity, "finite, > 0");
  }
}

void checkSpectrumInput(const std::string& where, double Hs, double Tp) {
  if (!(Hs >= 0.0) || !std::isfinite(Hs)) throwInvalidInput(where, "Hs (m)", Hs, ">= 0, finite");
  if (!(Tp > 0.0) || !std::isfinite(Tp)) throwInvalidInput(where, "Tp (s)", Tp, "> 0, finite");
}

// a platform-independent uniform draw in (0, 1) from mt19937's 32-bit output
double drawUniform(std::mt19937& generator) {
  return (static_cast<double>(generator()) + 0.5) / 4294967296.0;
}

}  // namespace

double solveWaveNumber(double omega, double depth, double gravity) {
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    throwInvalidInput("dispersion", "omega (rad/s)", omega, "finite, > 0");
  }
  checkDepthAndGravity("dispersion", depth, gravity);
  const double k_deep = omega * omega / gravity;
  if (std::isinf(depth)) return k_deep;
  // x tanh x = y with x = k h, y = omega^2 h / g; Eckart's estimate is within 5 %
  const double y = k_deep * depth;
  if (y > 40.0) return k_deep;  // tanh(x) = 1 to round-off
  double x = y / std::sqrt(std::tanh(y));
  for (int i = 0; i < 50; ++i) {
    const double t = std::tanh(x);
    const double f = x * t - y;
    const double df = t + x * (1.0 - t * t);
    const double dx = f / df;
    x -= dx;
    if (std::abs(dx) <= 1e-15 * x) break;
  }
  return x / depth;
}

double waveFrequency(double wave_number, double depth, double gravity) {
  if (!(wave_number > 0.0) || !std::isfinite(wave_number)) {
    throwInvalidInput("dispersion", "wave number (rad/m)", wave_number, "finite, > 0");
  }
  checkDepthAndGravity("dispersion", depth, gravity);
  const double t = std::isinf(depth) ? 1.0 : std::tanh(wave_number * depth);
  return std::sqrt(gravity * wave_number * t);
}

double piersonMoskowitzSpectrum(double omega, double Hs, double Tp) {
  checkSpectrumInput("Pierson-Moskowitz spectrum", Hs, Tp);
  if (!(omega > 0.0)) return 0.0;
  const double wp = 2.0 * kPi / Tp;
  const double r = wp / omega;  // (w / wp)^-1
  const double r4 = r * r * r * r;
  return 5.0 / 16.0 * Hs * Hs * r4 / omega * std::exp(-1.25 * r4);
}

double jonswapSpectrum(double omega, double Hs, double Tp, double gamma) {
  checkSpectrumInput("JONSWAP spectrum", Hs, Tp);
  if (!(gamma >= 1.0) || !std::isfinite(gamma)) {
    throwInvalidInput("JONSWAP spectrum", "gamma", gamma, ">= 1, finite");
  }
  if (!(omega > 0.0)) return 0.0;
  const double wp = 2.0 * kPi / Tp;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double d = (omega - wp) / (sigma * wp);
  const double A_gamma = 1.0 - 0.287 * std::log(gamma);
  return A_gamma * piersonMoskowitzSpectrum(omega, Hs, Tp) *
         std::pow(gamma, std::exp(-0.5 * d * d));
}

WaveField::WaveField(std::vector<WaveComponent> components, double depth, double gravity,
                     double ramp_time)
    : components_(std::move(components)), depth_(depth), gravity_(gravity), ramp_time_(ramp_time) {
  checkDepthAndGravity("wave field", depth_, gravity_);
  if (!(ramp_time_ >= 0.0) || !std::isfinite(ramp_time_)) {
    throwInvalidInput("wave field", "ramp time (s)", ramp_time_, ">= 0, finite");
  }
  for (size_t j = 0; j < components_.size(); ++j) {
    WaveComponent& c = components_[j];
    const std::string name = "component " + std::to_string(j);
    if (!(c.amplitude >= 0.0) || !std::isfinite(c.amplitude)) {
      throwInvalidInput("wave field", name + " amplitude (m)", c.amplitude, ">= 0, finite");
    }
    if (!(c.omega > 0.0) || !std::isfinite(c.omega)) {
      throwInvalidInput("wave field", name + " omega (rad/s)", c.omega, "> 0, finite");
    }
    if (!std::isfinite(c.heading))
      throwInvalidInput("wave field", name + " heading", c.heading, "finite");
    if (!std::isfinite(c.phase))
      throwInvalidInput("wave field", name + " phase", c.phase, "finite");
    c.wave_number = solveWaveNumber(c.omega, depth_, gravity_);
  }
}

double WaveField::calcRampFactor(double time) const {
  if (ramp_time_ <= 0.0 || time >= ramp_time_) return 1.0;
  if (time <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(kPi * time / ramp_time_));
}

double WaveField::calcElevation(double x, double y, double time) const {
  return WaveSnapshot(*this, time).calcElevation(x, y);
}

double WaveField::calcPressureHead(const Vector3& p_W, double time) const {
  return WaveSnapshot(*this, time).calcPressureHead(p_W);
}

WaveSnapshot::WaveSnapshot(const WaveField& field, double time) : depth_(field.getDepth()) {
  const double ramp = field.calcRampFactor(time);
  if (ramp == 0.0) return;
  terms_.reserve(field.getComponents().size());
  for (const WaveComponent& c : field.getComponents()) {
    if (c.amplitude == 0.0) continue;
    const double k = c.wave_number;
    terms_.push_back({ramp * c.amplitude, k * std::cos(c.heading), k * std::sin(c.heading), k,
                      c.phase - c.omega * time});
    amplitude_bound_ += ramp * c.amplitude;
  }
}

double WaveSnapshot::calcElevation(double x, double y) const {
  double zeta = 0.0;
  for (const Term& c : terms_) zeta += c.amplitude * std::cos(c.kx * x + c.ky * y + c.phase);
  return zeta;
}

double WaveSnapshot::calcPressureHead(const Vector3& p_W) const {
  // above the mean surface: the value at z = 0; below the seabed: the value at the seabed
  double z = std::min(p_W.z(), 0.0);
  const bool deep = std::isinf(depth_);
  if (!deep) z = std::max(z, -depth_);
  double head = 0.0;
  for (const Term& c : terms_) {
    // cosh(k (z + h)) / cosh(k h) written with decaying exponentials only
    double Z = std::exp(c.k * z);
    if (!deep)
      Z *= (1.0 + std::exp(-2.0 * c.k * (z + depth_))) / (1.0 + std::exp(-2.0 * c.k * depth_));
    head += c.amplitude * Z * std::cos(c.kx * p_W.x() + c.ky * p_W.y() + c.phase);
  }
  return head;
}

double WaveField::calcAmplitudeBound() const {
  double sum = 0.0;
  for (const WaveComponent& c : components_) sum += c.amplitude;
  return sum;
}

double WaveField::calcShortestWavelength() const {
  double k_max = 0.0;
  for (const WaveComponent& c : components_) k_max = std::max(k_max, c.wave_number);
  return k_max > 0.0 ? 2.0 * kPi / k_max : std::numeric_limits<double>::infinity();
}

bool WaveField::isCalm() const { return calcAmplitudeBound() == 0.0; }

WaveField makeRegularWaveField(const RegularWave& wave, double depth, double gravity,
                               double ramp_time) {
  const std::string where = "regular wave";
  checkDepthAndGravity(where, depth, gravity);
  if (!(wave.amplitude >= 0.0) || !std::isfinite(wave.amplitude)) {
    throwInvalidInput(where, "amplitude (m)", wave.amplitude, ">= 0, finite");
  }
  WaveComponent c;
  c.amplitude = wave.amplitude;
  c.heading = wave.heading;
  c.phase = wave.phase;
  if (wave.period != 0.0) {
    if (!(wave.period > 0.0) || !std::isfinite(wave.period)) {
      throwInvalidInput(where, "period (s)", wave.period, "> 0, finite (or 0 with a length)");
    }
    c.omega = 2.0 * kPi / wave.period;
  } else {
    if (!(wave.length > 0.0) || !std::isfinite(wave.length)) {
      throwInvalidInput(where, "length (m)", wave.length, "> 0, finite (when the period is 0)");
    }
    c.omega = waveFrequency(2.0 * kPi / wave.length, depth, gravity);
  }
  return WaveField({c}, depth, gravity, ramp_time);
}

WaveField makeIrregularWaveField(const IrregularSea& sea, double depth, double gravity,
                                 double ramp_time) {
  const std::string where =
      sea.spectrum == SpectrumType::kJonswap ? "JONSWAP sea" : "Pierson-Moskowitz sea";
  checkSpectrumInput(where, sea.Hs, sea.Tp);
  if (sea.spectrum == SpectrumType::kJonswap &&
      (!(sea.gamma >= 1.0) || !std::isfinite(sea.gamma))) {
    throwInvalidInput(where, "gamma", sea.gamma, ">= 1, finite");
  }
  if (sea.components < 1) throwInvalidInput(where, "components", sea.components, ">= 1");
  if (!(sea.omega_min_factor > 0.0) || !std::isfinite(sea.omega_min_factor)) {
    throwInvalidInput(where, "omega_min_factor", sea.omega_min_factor, "> 0, finite");
  }
  if (!(sea.omega_max_factor > sea.omega_min_factor) || !std::isfinite(sea.omega_max_factor)) {
    throwInvalidInput(where, "omega_max_factor", sea.omega_max_factor,
                      "> omega_min_factor (" + std::to_string(sea.omega_min_factor) + "), finite");
  }
  const double wp = 2.0 * kPi / sea.Tp;
  const double w_min = sea.omega_min_factor * wp;
  const double d_omega = (sea.omega_max_factor - sea.omega_min_factor) * wp / sea.components;
  std::mt19937 generator(sea.seed);
  std::vector<WaveComponent> components;
  components.reserve(static_cast<size_t>(sea.components));
  for (int j = 0; j < sea.components; ++j) {
    WaveComponent c;
    // a random frequency inside bin j, then a random phase
    c.omega = w_min + (j + drawUniform(generator)) * d_omega;
    c.phase = 2.0 * kPi * drawUniform(generator);
    const double S = sea.spectrum == SpectrumType::kJonswap
                         ? jonswapSpectrum(c.omega, sea.Hs, sea.Tp, sea.gamma)
                         : piersonMoskowitzSpectrum(c.omega, sea.Hs, sea.Tp);
    c.amplitude = std::sqrt(2.0 * S * d_omega);
    c.heading = sea.heading;
    components.push_back(c);
  }
  return WaveField(std::move(components), depth, gravity, ramp_time);
}

}  // namespace shipmotion
