// ctest-labels: analytic
#include "src/hydrodynamics/radiation_kernel.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "src/hydrodynamics/capytaine_reader.h"
#include "tests/support/deliberate_skip.h"

namespace shipmotion {
namespace {

const std::string kSphereFile =
    SHIPMOTION_SOURCE_DIR "/../shared/reference/bem/capytaine-sphere/sphere_hydrodynamics.nc";

// heave-only data with B33(omega) = b omega^2 exp(-omega^2 / w^2) on omega = h .. n h
BemData gaussianDamping(double b, double w, double h, int n) {
  BemData data;
  data.file = "synthetic";
  for (int k = 1; k <= n; ++k) {
    const double omega = h * k;
    data.omega.push_back(omega);
    data.added_mass.push_back(Matrix6::Zero());
    Matrix6 damping = Matrix6::Zero();
    damping(2, 2) = b * omega * omega * std::exp(-omega * omega / (w * w));
    data.radiation_damping.push_back(damping);
  }
  return data;
}

// (2/pi) int_0^inf b w^2 e^(-w^2/W^2) cos(w t) dw = b W^3 / (2 sqrt(pi)) e^(-W^2 t^2 / 4)
// (1 - W^2 t^2 / 2): the derivative in a = 1/W^2 of int e^(-a w^2) cos(w t) dw =
// (1/2) sqrt(pi/a) e^(-t^2/(4a)) (Abramowitz & Stegun 7.4.6).
double gaussianKernel(double b, double w, double t) {
  return b * w * w * w / (2.0 * std::sqrt(kPi)) * std::exp(-w * w * t * t / 4.0) *
         (1.0 - w * w * t * t / 2.0);
}

TEST(RadiationKernel, GaussianDampingGivesTheAnalyticKernel) {
  const double b = 3.0e5, w = 1.5;
  // omega to 12 rad/s = 8 w: the tail beyond is e^(-64), nothing; step 0.01 rad/s: the
  // linear interpolant's error (h^2 / 12) B'' integrated against cos is below 1e-5 of the
  // peak here, so 1e-4 of the peak (the bar) is met with margin by the method
  const BemData data = gaussianDamping(b, w, 0.01, 1200);
  const RadiationKernel kernel = computeRadiationKernel(data, 20.0, 0.05);
  ASSERT_EQ(kernel.K.size(), 401u);
  const double peak = gaussianKernel(b, w, 0.0);
  double worst = 0.0;
  for (std::size_t k = 0; k < kernel.K.size(); ++k) {
    const double t = kernel.dt * static_cast<double>(k);
    worst = std::max(worst, std::abs(kernel.K[k](2, 2) - gaussianKernel(b, w, t)));
  }
  EXPECT_LT(worst, 1e-4 * peak);
  EXPECT_EQ(kernel.K[10](2, 3), 0.0);  // no damping, no kernel
  EXPECT_NEAR(impulseResponse(data, 2, 2, 1.3), gaussianKernel(b, w, 1.3), 1e-4 * peak);
}

// B33 a triangle: 0 at omega = 0, b at a, 0 again at 2 a, tabulated at a, 1.5 a and 2 a
// only, so half of its area lies in [0, omega_1], the segment the quadrature adds from
// B(0) = 0. Its transform: the triangle is b a (1 - |u| / a) shifted to centre a, so
// (2 / pi) int B cos(omega t) d omega = (2 / pi) b a cos(a t) (sin(a t / 2) / (a t / 2))^2.
TEST(RadiationKernel, FirstSegmentFromZeroFrequencyCounts) {
  const double b = 2.0e4, a = 0.8;
  BemData data;
  data.file = "triangle";
  const std::vector<std::pair<double, double>> table = {{a, b}, {1.5 * a, 0.5 * b}, {2.0 * a, 0.0}};
  for (const auto& [omega, value] : table) {
    data.omega.push_back(omega);
    data.added_mass.push_back(Matrix6::Zero());
    Matrix6 damping = Matrix6::Zero();
    damping(2, 2) = value;
    data.radiation_damping.push_back(damping);
  }
  const auto triangleKernel = [&](double t) {
    const double x = a * t / 2.0;
    const double sinc = x == 0.0 ? 1.0 : std::sin(x) / x;
    return 2.0 / kPi * b * a * std::cos(a * t) * sinc * sinc;
  };
  const RadiationKernel kernel = computeRadiationKernel(data, 30.0, 0.1);
  const double peak = triangleKernel(0.0);
  // B is exactly the quadrature's interpolant, so only rounding (and the Filon weights'
  // cancellation at small omega t) separates the two: 1e-9 of the peak
  for (std::size_t k = 0; k < kernel.K.size(); ++k) {
    const double t = kernel.dt * static_cast<double>(k);
    EXPECT_NEAR(kernel.K[k](2, 2), triangleKernel(t), 1e-9 * peak) << "t = " << t;
  }
  EXPECT_NEAR(impulseResponse(data, 2, 2, 2.7), triangleKernel(2.7), 1e-9 * peak);
}

TEST(RadiationKernel, FilonRuleIsExactForLinearFunctionsAtAnyFrequency) {
  // int_0^2 (1 + 3x) cos(t x) dx and sin, in closed form, at small and large t
  const std::vector<double> x = {0.0, 0.5, 2.0};
  const std::vector<double> f = {1.0, 2.5, 7.0};
  for (double t : {1e-3, 0.02, 1.0, 37.0, 500.0}) {
    const double c = (7.0 * std::sin(2 * t)) / t + 3.0 * (std::cos(2 * t) - 1.0) / (t * t);
    const double s = (-7.0 * std::cos(2 * t) + 1.0) / t + 3.0 * std::sin(2 * t) / (t * t);
    EXPECT_NEAR(integrateLinearTimesCos(x, f, t), c, 1e-9 * (1.0 + std::abs(c))) << t;
    EXPECT_NEAR(integrateLinearTimesSin(x, f, t), s, 1e-9 * (1.0 + std::abs(s))) << t;
  }
}

// Kramers-Kronig on the sphere: A(omega) rebuilt from K (itself from Capytaine's B) by
// Ogilvie's relation matches Capytaine's own A(omega) within 2 % of A_inf where B is
// resolved. A_inf (not in the file) is Ogilvie's relation solved at each frequency and
// averaged; a wrong K (sign, factor, time scale) makes the rebuilt A(omega) take another
// shape than the file's and fails. K to 40 s (|K| < 1e-3 of its peak after 25 s).
TEST(RadiationKernel, SphereKramersKronigWithinTwoPercentOfAinf) {
  if (!std::filesystem::exists(kSphereFile)) {
    SHIPMOTION_SKIP() << kSphereFile << " is absent";
  }
  CapytaineReadOptions options;
  options.reference_point = Vector3(0.0, 0.0, -2.0);
  const BemData data = readCapytaine(kSphereFile, options);
  const RadiationKernel kernel = computeRadiationKernel(data, 40.0, 0.05);
  const Matrix6 a_inf = infiniteFrequencyAddedMass(data, kernel, 0.2, 6.0);
  const double a33_inf = a_inf(2, 2);
  // the hemisphere's A33(infinity) is 0.5 rho V (Hulme 1982): 1.3e5 kg for V = 261.4 m^3
  EXPECT_NEAR(a33_inf, 0.5 * 1000.0 * 261.364, 0.02 * a33_inf);
  double worst = 0.0;
  for (std::size_t k = 0; k < data.omega.size(); ++k) {
    const double w = data.omega[k];
    if (w < 0.2 || w > 6.0) continue;
    const double rebuilt = a33_inf + ogilvieAddedMassDeficit(kernel, w)(2, 2);
    worst = std::max(worst, std::abs(rebuilt - data.added_mass[k](2, 2)));
  }
  EXPECT_LT(worst, 0.02 * a33_inf);
  double late = 0.0;
  for (std::size_t k = 500; k < kernel.K.size(); ++k)
    late = std::max(late, std::abs(kernel.K[k](2, 2)));
  EXPECT_LT(late, 1e-3 * kernel.K[0](2, 2));
}

}  // namespace
}  // namespace shipmotion
