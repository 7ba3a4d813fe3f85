// ctest-labels: analytic
#include "src/hydrodynamics/radiation_state_space.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "src/hydrodynamics/capytaine_reader.h"
#include "tests/support/deliberate_skip.h"

namespace shipmotion {
namespace {

const std::string kSphereFile =
    SHIPMOTION_SOURCE_DIR "/../shared/reference/bem/capytaine-sphere/sphere_hydrodynamics.nc";

void expectStable(const ScalarStateSpace& fit) {
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(fit.A, false);
  for (Eigen::Index k = 0; k < fit.A.rows(); ++k) EXPECT_LT(eig.eigenvalues()(k).real(), 0.0);
}

// K = 2 e^(-0.3 t) cos(1.2 t) + 0.5 e^(-1.5 t): exactly order 3; the fit finds those poles
TEST(RadiationStateSpace, RecoversAnExactThirdOrderKernel) {
  const double dt = 0.05;
  std::vector<double> K;
  for (int k = 0; k <= 800; ++k) {
    const double t = dt * k;
    K.push_back(2.0 * std::exp(-0.3 * t) * std::cos(1.2 * t) + 0.5 * std::exp(-1.5 * t));
  }
  StateSpaceFitOptions options;
  options.tolerance = 1e-6;
  const ScalarStateSpace fit = fitScalarStateSpace(K, dt, options);
  EXPECT_EQ(fit.order(), 3);
  expectStable(fit);
  EXPECT_LE(fit.relative_error, 1e-6);
  for (double t : {0.0, 0.37, 5.0, 39.9})
    EXPECT_NEAR(fit.evaluate(t),
                2.0 * std::exp(-0.3 * t) * std::cos(1.2 * t) + 0.5 * std::exp(-1.5 * t), 3e-6);
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(fit.A, false);
  std::vector<double> decay;
  for (Eigen::Index k = 0; k < 3; ++k) decay.push_back(eig.eigenvalues()(k).real());
  std::sort(decay.begin(), decay.end());
  EXPECT_NEAR(decay[0], -1.5, 1e-5);
  EXPECT_NEAR(decay[1], -0.3, 1e-5);
  EXPECT_NEAR(decay[2], -0.3, 1e-5);
}

// a growing kernel cannot be realised stably: the mirrored pole gives a fit that misses
// the tolerance, which is reported (never an unstable realisation)
TEST(RadiationStateSpace, NeverReturnsAnUnstableRealisation) {
  std::vector<double> K;
  for (int k = 0; k <= 200; ++k) K.push_back(std::exp(0.1 * 0.05 * k));
  StateSpaceFitOptions options;
  options.tolerance = 1e-6;
  options.max_order = 4;
  EXPECT_THROW(fitScalarStateSpace(K, 0.05, options), std::runtime_error);
  options.tolerance = 0.9;
  expectStable(fitScalarStateSpace(K, 0.05, options));
}

// The sphere's heave kernel (from Capytaine's B33, to 40 s): the fit reproduces K within
// its tolerance (0.5 % of the peak, the default), is stable, and its frequency response
// C (i w - A)^-1 B = int_0^inf K(t) e^(-i w t) dt = B33(w) + i w (A33(w) - A33_inf) gives
// back the file's B33 within 3 % of its peak: the fit only saw K, the file's B is the
// reference (a K error of 0.5 % of the peak over the ~20 s the kernel lasts is up to ~3 %
// of B's peak at the low frequencies, where B is small and K's long tail matters).
TEST(RadiationStateSpace, SphereHeaveKernelWithinToleranceStableAndGivesBackB33) {
  if (!std::filesystem::exists(kSphereFile)) {
    SHIPMOTION_SKIP() << kSphereFile << " is absent";
  }
  CapytaineReadOptions read;
  read.reference_point = Vector3(0.0, 0.0, -2.0);
  const BemData data = readCapytaine(kSphereFile, read);
  const RadiationKernel kernel = computeRadiationKernel(data, 40.0, 0.05);
  std::vector<double> K;
  for (const auto& k : kernel.K) K.push_back(k(2, 2));
  StateSpaceFitOptions options;
  options.tolerance = 0.005;
  const ScalarStateSpace fit = fitScalarStateSpace(K, kernel.dt, options);
  expectStable(fit);
  std::printf("sphere K33 fit: order %d, error %.2e of the peak\n", fit.order(),
              fit.relative_error);
  double worst = 0.0;
  const double peak = K[0];
  for (std::size_t k = 0; k < K.size(); ++k)
    worst = std::max(worst, std::abs(fit.evaluate(kernel.dt * k) - K[k]));
  EXPECT_LE(worst, 0.005 * peak);
  EXPECT_LE(fit.order(), 12);
  double b_peak = 0.0;
  for (const auto& b : data.radiation_damping) b_peak = std::max(b_peak, b(2, 2));
  for (std::size_t k = 0; k < data.omega.size(); k += 10) {
    const double w = data.omega[k];
    const Eigen::MatrixXcd resolvent =
        (std::complex<double>(0.0, w) * Eigen::MatrixXcd::Identity(fit.order(), fit.order()) -
         fit.A.cast<std::complex<double>>())
            .inverse();
    const std::complex<double> response =
        (fit.C.cast<std::complex<double>>() * resolvent * fit.B.cast<std::complex<double>>())(0);
    EXPECT_NEAR(response.real(), data.radiation_damping[k](2, 2), 0.03 * b_peak) << "omega " << w;
  }
}

}  // namespace
}  // namespace shipmotion
