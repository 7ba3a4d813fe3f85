// ctest-labels: unit
// Airy wave field: dispersion, spectra, the irregular realisation and its statistics.
#include "src/waves/wave_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <set>

namespace shipmotion {
namespace {

constexpr double g = 9.81;

// k solving omega^2 = g k tanh(k h) by bisection, independent of the library's Newton
double bisectWaveNumber(double omega, double h) {
  double lo = 1e-12, hi = 10.0 * omega * omega / g + 10.0 * omega / std::sqrt(g * h);
  for (int i = 0; i < 300; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g * mid * std::tanh(mid * h) < omega * omega ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// PM and JONSWAP written out from PHYSICS.md section 4
double pm(double w, double Hs, double Tp) {
  const double wp = 2 * kPi / Tp;
  return 5.0 / 16.0 * Hs * Hs * std::pow(wp, 4) * std::pow(w, -5) *
         std::exp(-1.25 * std::pow(w / wp, -4));
}
double jonswap(double w, double Hs, double Tp, double gamma) {
  const double wp = 2 * kPi / Tp;
  const double sigma = w <= wp ? 0.07 : 0.09;
  return (1 - 0.287 * std::log(gamma)) * pm(w, Hs, Tp) *
         std::pow(gamma, std::exp(-std::pow(w - wp, 2) / (2 * sigma * sigma * wp * wp)));
}

// composite Simpson of f over [a, b] with n (even) intervals
template <class F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

TEST(Dispersion, DeepWaterIsOmegaSquaredOverG) {
  for (double T : {3.0, 8.0, 15.0}) {
    const double omega = 2 * kPi / T;
    EXPECT_NEAR(solveWaveNumber(omega), omega * omega / g, 1e-14 * omega * omega / g);
    // the wavelength g T^2 / (2 pi)
    EXPECT_NEAR(2 * kPi / solveWaveNumber(omega), g * T * T / (2 * kPi), 1e-9);
  }
}

TEST(Dispersion, FiniteDepthMatchesBisection) {
  for (double h : {2.0, 10.0, 50.0, 500.0}) {
    for (double T : {4.0, 10.0, 20.0}) {
      const double omega = 2 * kPi / T;
      const double k = bisectWaveNumber(omega, h);
      EXPECT_NEAR(solveWaveNumber(omega, h, g), k, 1e-12 * k) << "h " << h << " T " << T;
      EXPECT_NEAR(waveFrequency(k, h, g), omega, 1e-12 * omega);
    }
  }
  // shallow-water limit: omega = k sqrt(g h)
  const double h = 1.0, omega = 0.05;
  EXPECT_NEAR(solveWaveNumber(omega, h, g), omega / std::sqrt(g * h),
              1e-4 * omega / std::sqrt(g * h));
}

TEST(Dispersion, RejectsBadInput) {
  EXPECT_THROW(solveWaveNumber(0.0), std::invalid_argument);
  EXPECT_THROW(solveWaveNumber(1.0, -5.0), std::invalid_argument);
  EXPECT_THROW(waveFrequency(-1.0), std::invalid_argument);
}

TEST(Spectrum, PiersonMoskowitzMatchesTheFormulaAndHasM0HsSquaredOver16) {
  const double Hs = 4.0, Tp = 9.0;
  for (double w : {0.4, 0.7, 1.0, 2.0})
    EXPECT_NEAR(piersonMoskowitzSpectrum(w, Hs, Tp), pm(w, Hs, Tp), 1e-12);
  const double m0 =
      simpson([&](double w) { return piersonMoskowitzSpectrum(w, Hs, Tp); }, 1e-3, 40.0, 200000);
  EXPECT_NEAR(m0, Hs * Hs / 16, 0.005 * Hs * Hs / 16);
}

TEST(Spectrum, JonswapMatchesTheFormulaAndItsNormalisationIsAsDocumented) {
  const double Hs = 3.0, Tp = 11.0;
  for (double gamma : {1.0, 2.0, 3.3, 5.0, 7.0}) {
    for (double w : {0.4, 0.57, 0.7, 1.5}) {
      EXPECT_NEAR(jonswapSpectrum(w, Hs, Tp, gamma), jonswap(w, Hs, Tp, gamma), 1e-12);
    }
    const double m0 =
        simpson([&](double w) { return jonswapSpectrum(w, Hs, Tp, gamma); }, 1e-3, 40.0, 200000);
    // A_gamma = 1 - 0.287 ln(gamma): m0 within 0.5 % up to gamma = 5, within 2 % at 7
    const double tolerance = gamma <= 5.0 ? 0.005 : 0.02;
    EXPECT_NEAR(m0, Hs * Hs / 16, tolerance * Hs * Hs / 16) << "gamma " << gamma;
  }
  // gamma = 1 is Pierson-Moskowitz
  EXPECT_DOUBLE_EQ(jonswapSpectrum(0.8, Hs, Tp, 1.0), piersonMoskowitzSpectrum(0.8, Hs, Tp));
}

TEST(RegularWave, ElevationAndPressureFollowAiry) {
  RegularWave wave;
  wave.amplitude = 1.5;
  wave.period = 8.0;
  wave.heading = degToRad(30.0);
  wave.phase = 0.4;
  const double h = 30.0;
  const WaveField field = makeRegularWaveField(wave, h, g);
  const double omega = 2 * kPi / 8.0, k = bisectWaveNumber(omega, h);
  const double x = 12.0, y = -7.0, t = 3.3, z = -6.0;
  const double theta =
      k * (x * std::cos(wave.heading) + y * std::sin(wave.heading)) - omega * t + 0.4;
  EXPECT_NEAR(field.calcElevation(x, y, t), 1.5 * std::cos(theta), 1e-12);
  EXPECT_NEAR(field.calcPressureHead(Vector3(x, y, z), t),
              1.5 * std::cosh(k * (z + h)) / std::cosh(k * h) * std::cos(theta), 1e-12);
  // above z = 0: the head at the surface (= zeta); below the seabed: the seabed value
  EXPECT_NEAR(field.calcPressureHead(Vector3(x, y, 0.7), t), field.calcElevation(x, y, t), 1e-12);
  EXPECT_NEAR(field.calcPressureHead(Vector3(x, y, -h - 5), t),
              field.calcPressureHead(Vector3(x, y, -h), t), 1e-12);
  // the crest travels towards the heading: zeta(x + c dt cos b, y + c dt sin b, t + dt) the same
  const double c = omega / k, dt = 1.7;
  EXPECT_NEAR(field.calcElevation(x + c * dt * std::cos(wave.heading),
                                  y + c * dt * std::sin(wave.heading), t + dt),
              field.calcElevation(x, y, t), 1e-9);
  // given by its length instead: the same wave
  RegularWave by_length = wave;
  by_length.period = 0.0;
  by_length.length = 2 * kPi / k;
  EXPECT_NEAR(makeRegularWaveField(by_length, h, g).getComponents()[0].omega, omega, 1e-12);
}

TEST(RegularWave, RampStartsAtZeroAndReachesOne) {
  RegularWave wave;
  wave.amplitude = 1.0;
  wave.period = 10.0;
  const WaveField field = makeRegularWaveField(wave, kDeepWater, g, 20.0);
  EXPECT_EQ(field.calcRampFactor(-1.0), 0.0);
  EXPECT_EQ(field.calcRampFactor(0.0), 0.0);
  EXPECT_NEAR(field.calcRampFactor(10.0), 0.5, 1e-15);
  EXPECT_EQ(field.calcRampFactor(20.0), 1.0);
  EXPECT_EQ(field.calcElevation(0, 0, 0.0), 0.0);
  EXPECT_NEAR(field.calcElevation(0, 0, 30.0), std::cos(-2 * kPi / 10.0 * 30.0), 1e-12);
}

TEST(IrregularSea, ComponentsAreDistinctInsideTheirBinsAndReproducible) {
  IrregularSea sea;
  sea.Hs = 4.0;
  sea.Tp = 10.0;
  sea.components = 50;
  sea.seed = 7;
  const WaveField a = makeIrregularWaveField(sea), b = makeIrregularWaveField(sea);
  const double wp = 2 * kPi / sea.Tp, dw = (3.0 - 0.5) * wp / 50;
  std::set<double> omegas;
  for (int j = 0; j < 50; ++j) {
    const WaveComponent& c = a.getComponents()[j];
    EXPECT_GT(c.omega, 0.5 * wp + j * dw);
    EXPECT_LT(c.omega, 0.5 * wp + (j + 1) * dw);
    EXPECT_NEAR(c.amplitude, std::sqrt(2 * jonswap(c.omega, 4.0, 10.0, 3.3) * dw), 1e-12);
    EXPECT_EQ(c.omega, b.getComponents()[j].omega);
    EXPECT_EQ(c.phase, b.getComponents()[j].phase);
    omegas.insert(c.omega);
  }
  EXPECT_EQ(omegas.size(), 50u);
  sea.seed = 8;
  EXPECT_NE(makeIrregularWaveField(sea).getComponents()[0].phase, a.getComponents()[0].phase);
}

TEST(IrregularSea, ThreeHourRecordHasTheSignificantHeightAndFollowsTheSpectrum) {
  IrregularSea sea;
  sea.spectrum = SpectrumType::kPiersonMoskowitz;
  sea.Hs = 5.0;
  sea.Tp = 10.0;
  sea.components = 200;
  sea.omega_max_factor = 5.0;
  const WaveField field = makeIrregularWaveField(sea);
  const double dt = 0.5, duration = 3 * 3600.0;
  const int n = static_cast<int>(duration / dt);
  std::vector<double> zeta(n);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    zeta[i] = field.calcElevation(3.0, -2.0, i * dt);
    sum += zeta[i];
    sum2 += zeta[i] * zeta[i];
  }
  const double mean = sum / n, std_dev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(4 * std_dev, sea.Hs, 0.05 * sea.Hs);
  // periodogram I(w) = |sum zeta e^(-i w t) dt|^2 / (pi T) (one-sided, rad/s) summed over
  // bands of the Fourier grid dw = 2 pi / T, against int S over the band
  const double wp = 2 * kPi / sea.Tp, dw = 2 * kPi / duration;
  const double edges[] = {0.7 * wp, 0.9 * wp, 1.1 * wp, 1.4 * wp, 2.0 * wp};
  for (int band = 0; band + 1 < 5; ++band) {
    double energy = 0;
    for (double w = std::ceil(edges[band] / dw) * dw; w < edges[band + 1]; w += dw) {
      std::complex<double> dft = 0, rot = std::polar(1.0, -w * dt), phasor = 1;
      for (int i = 0; i < n; ++i) {
        dft += zeta[i] * phasor;
        phasor *= rot;
      }
      energy += std::norm(dft * dt) / (kPi * duration) * dw;
    }
    const double expected = simpson([&](double w) { return pm(w, sea.Hs, sea.Tp); }, edges[band],
                                    edges[band + 1], 2000);
    EXPECT_NEAR(energy, expected, 0.15 * expected) << "band " << band;
  }
}

TEST(WaveField, RejectsBadInput) {
  RegularWave wave;
  wave.amplitude = 1.0;
  wave.period = -2.0;
  try {
    makeRegularWaveField(wave);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("regular wave"), std::string::npos);
    EXPECT_NE(what.find("period"), std::string::npos);
    EXPECT_NE(what.find("-2"), std::string::npos);
    EXPECT_NE(what.find("> 0"), std::string::npos);
  }
  wave.period = 0.0;
  wave.length = 0.0;
  EXPECT_THROW(makeRegularWaveField(wave), std::invalid_argument);
  wave.period = 5.0;
  wave.amplitude = -0.1;
  EXPECT_THROW(makeRegularWaveField(wave), std::invalid_argument);
  IrregularSea sea;
  sea.Hs = -1.0;
  EXPECT_THROW(makeIrregularWaveField(sea), std::invalid_argument);
  sea.Hs = 2.0;
  sea.gamma = 0.9;
  EXPECT_THROW(makeIrregularWaveField(sea), std::invalid_argument);
  sea.gamma = 3.3;
  sea.components = 0;
  EXPECT_THROW(makeIrregularWaveField(sea), std::invalid_argument);
  sea.components = 10;
  sea.Tp = 0.0;
  EXPECT_THROW(makeIrregularWaveField(sea), std::invalid_argument);
  sea.Tp = 10.0;
  sea.omega_max_factor = 0.4;
  EXPECT_THROW(makeIrregularWaveField(sea), std::invalid_argument);
  EXPECT_THROW(WaveField({WaveComponent{1.0, 0.0, 0.0, 0.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(WaveField({}, kDeepWater, g, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
