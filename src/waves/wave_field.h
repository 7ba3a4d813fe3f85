// The undisturbed incident sea: long-crested Airy (linear) waves, regular or irregular.
//
// Each component j (amplitude a_j, frequency omega_j, wave number k_j, heading beta_j
// (PHYSICS.md section 1: the direction the waves travel to, counter-clockwise from x_W),
// phase eps_j) contributes, at the point (x, y, z) of W and time t,
//   theta_j = k_j (x cos beta_j + y sin beta_j) - omega_j t + eps_j
//   zeta_j  = a_j cos(theta_j)                                      elevation (m)
//   p_j     = rho g a_j Z_j(z) cos(theta_j)                          dynamic pressure (Pa)
//   Z_j(z)  = cosh(k_j (z + h)) / cosh(k_j h)   (depth h),  e^(k_j z)  (deep water)
// with the dispersion relation omega^2 = g k tanh(k h) (deep: omega^2 = g k).
// Newman, Marine Hydrodynamics (1977) ch. 6; Faltinsen (1990) ch. 2, table 2.1.
//
// A ramp-in factor r(t) = (1 - cos(pi t / t_r)) / 2 for 0 < t < t_r (0 before, 1 after)
// multiplies every amplitude, so a simulation starting at t = 0 sees no jump; t_r = 0 means
// the full sea at all times.
//
// Irregular seas (Pierson-Moskowitz or JONSWAP, PHYSICS.md section 4): the frequency range
// [omega_min, omega_max] (default [0.5, 3] omega_p; components outside it are dropped, the
// energy lost is 1.5 % of m0 above 3 omega_p for PM and negligible below 0.5 omega_p) is cut
// into N equal bins of width d_omega; component j takes a random frequency inside bin j
// (no common period: the record does not repeat), amplitude a_j = sqrt(2 S(omega_j) d_omega)
// and a random phase. Random numbers: std::mt19937 seeded with `seed`; each draw u =
// (mt() + 0.5) / 2^32 in (0, 1) (platform independent, unlike std::uniform_real_distribution);
// for j = 0 .. N-1 in order of increasing frequency, first the frequency draw
// omega_j = omega_min + (j + u) d_omega, then the phase draw eps_j = 2 pi u.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "src/core/conventions.h"

namespace shipmotion {

constexpr double kDeepWater = std::numeric_limits<double>::infinity();

// wave number k (rad/m) solving omega^2 = g k tanh(k h) for omega (rad/s) > 0, depth h (m)
// > 0 or kDeepWater, g (m/s^2) > 0; Newton's method on x tanh x = omega^2 h / g from
// Eckart's estimate, to round-off. throws std::invalid_argument naming the bad value.
double solveWaveNumber(double omega, double depth = kDeepWater, double gravity = kDefaultGravity);
// omega (rad/s) = sqrt(g k tanh(k h)) for k (rad/m) > 0.
double waveFrequency(double wave_number, double depth = kDeepWater,
                     double gravity = kDefaultGravity);

// Pierson-Moskowitz S(omega) (m^2 s/rad) = (5/16) Hs^2 wp^4 w^-5 exp(-1.25 (w/wp)^-4),
// wp = 2 pi / Tp; its m0 = Hs^2 / 16 exactly. Hs (m) >= 0, Tp (s) > 0, omega (rad/s).
double piersonMoskowitzSpectrum(double omega, double Hs, double Tp);
// JONSWAP S_J = A_gamma S_PM gamma^exp(-(w - wp)^2 / (2 sigma^2 wp^2)), sigma = 0.07 for
// w <= wp else 0.09, A_gamma = 1 - 0.287 ln(gamma) (DNV-RP-C205 eq. 3.5.5.4). With this
// normalisation m0 = Hs^2 / 16 only approximately: within 0.5 % for 1 <= gamma <= 5 and
// 1.8 % low at gamma = 7 (the top of the DNV range), as the test checks; not renormalised.
// gamma >= 1 (gamma = 1 is PM).
double jonswapSpectrum(double omega, double Hs, double Tp, double gamma);

struct WaveComponent {
  double amplitude = 0.0;    // m, >= 0
  double omega = 0.0;        // rad/s, > 0
  double wave_number = 0.0;  // rad/m, from the dispersion relation
  double heading = 0.0;      // rad, direction of travel from x_W (counter-clockwise)
  double phase = 0.0;        // rad
};

// a regular wave: give the period, or the length (period <= 0 then).
struct RegularWave {
  double amplitude = 0.0;  // m, >= 0
  double period = 0.0;     // s, > 0 (or 0 when length is given)
  double length = 0.0;     // m, > 0 when period is 0
  double heading = kPi;    // rad (pi: head seas for a ship heading along x_W)
  double phase = 0.0;      // rad
};

enum class SpectrumType { kPiersonMoskowitz, kJonswap };

struct IrregularSea {
  SpectrumType spectrum = SpectrumType::kJonswap;
  double Hs = 0.0;                // significant wave height (m), >= 0
  double Tp = 10.0;               // peak period (s), > 0
  double gamma = 3.3;             // JONSWAP peak enhancement, >= 1 (unused for PM)
  double heading = kPi;           // rad, long-crested
  int components = 100;           // N >= 1
  std::uint32_t seed = 1;         // std::mt19937 seed
  double omega_min_factor = 0.5;  // omega_min / omega_p, > 0
  double omega_max_factor = 3.0;  // omega_max / omega_p, > omega_min_factor
};

class WaveField {
 public:
  // depth (m) > 0 or kDeepWater, gravity (m/s^2) > 0, ramp_time (s) >= 0. components'
  // amplitudes >= 0 and omega > 0 (wave numbers are recomputed from the dispersion relation).
  // throws std::invalid_argument naming the bad value and its range.
  explicit WaveField(std::vector<WaveComponent> components, double depth = kDeepWater,
                     double gravity = kDefaultGravity, double ramp_time = 0.0);

  // ramp-in factor r(t) in [0, 1].
  double calcRampFactor(double time) const;
  // free-surface elevation zeta (m) at (x, y) in W at time t (s), ramp included.
  double calcElevation(double x, double y, double time) const;
  // dynamic pressure p / (rho g) (m of water) at p_W and time t, ramp included; below the
  // seabed the value at the seabed; above z = 0 the value at z = 0, which is zeta: with the
  // hydrostatic head -z the total head there is zeta - z (linear extrapolation to the crest).
  double calcPressureHead(const Vector3& p_W, double time) const;

  const std::vector<WaveComponent>& getComponents() const { return components_; }
  double getDepth() const { return depth_; }
  double getGravity() const { return gravity_; }
  double getRampTime() const { return ramp_time_; }
  // sum of |a_j| (m): a bound on |zeta|.
  double calcAmplitudeBound() const;
  // the shortest wavelength 2 pi / k_j (m) among the components; infinity without any.
  double calcShortestWavelength() const;
  bool isCalm() const;

 private:
  std::vector<WaveComponent> components_;
  double depth_;
  double gravity_;
  double ramp_time_;
};

// the sea frozen at one time: the per-component constants (ramp included) computed once, for
// evaluation at many points (the wave load's quadrature). Same formulas as WaveField's.
class WaveSnapshot {
 public:
  WaveSnapshot(const WaveField& field, double time);
  double calcElevation(double x, double y) const;
  // as WaveField::calcPressureHead
  double calcPressureHead(const Vector3& p_W) const;
  // sum of |a_j| r(t) (m): a bound on |zeta| at this time.
  double getAmplitudeBound() const { return amplitude_bound_; }

  // one component at this time: zeta_j = amplitude cos(kx x + ky y + phase); components of
  // zero amplitude (or all of them before the ramp starts) are left out.
  struct Term {
    double amplitude;  // a_j r(t) (m)
    double kx, ky;     // k_j cos beta_j, k_j sin beta_j (rad/m)
    double k;          // rad/m
    double phase;      // eps_j - omega_j t (rad)
  };
  const std::vector<Term>& getTerms() const { return terms_; }
  // m, > 0, or kDeepWater
  double getDepth() const { return depth_; }

 private:
  std::vector<Term> terms_;
  double depth_;
  double amplitude_bound_ = 0.0;
};

// throws std::invalid_argument for a negative amplitude, non-positive period or length.
WaveField makeRegularWaveField(const RegularWave& wave, double depth = kDeepWater,
                               double gravity = kDefaultGravity, double ramp_time = 0.0);
// throws std::invalid_argument for a negative Hs, non-positive Tp, gamma < 1, N < 1 or a bad
// frequency range.
WaveField makeIrregularWaveField(const IrregularSea& sea, double depth = kDeepWater,
                                 double gravity = kDefaultGravity, double ramp_time = 0.0);

}  // namespace shipmotion
