#include "src/hydrodynamics/radiation_state_space.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>

#include "src/core/invalid_input.h"

namespace shipmotion {

namespace {

struct Pole {
  double sigma = 0.0;  // < 0
  double omega = 0.0;  // >= 0; > 0 is a conjugate pair (two states)
};

// poles of the order-r ERA realisation, mirrored into the left half plane
std::vector<Pole> eraPoles(const Eigen::MatrixXd& U, const Eigen::VectorXd& S,
                           const Eigen::MatrixXd& V, const Eigen::MatrixXd& H1, int r, double dT) {
  const Eigen::VectorXd s_inv_sqrt = S.head(r).cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd Ad = s_inv_sqrt.asDiagonal() * U.leftCols(r).transpose() * H1 *
                             V.leftCols(r) * s_inv_sqrt.asDiagonal();
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(Ad, false);
  std::vector<Pole> poles;
  for (int k = 0; k < r; ++k) {
    const std::complex<double> lambda = eig.eigenvalues()(k);
    if (std::abs(lambda) < 1e-300) continue;
    if (lambda.imag() < -1e-12 * std::abs(lambda)) continue;  // the conjugate of another
    const bool real = std::abs(lambda.imag()) <= 1e-12 * std::abs(lambda);
    // a negative real lambda is an oscillation at the Nyquist frequency: kept as a real
    // decay (its residue is refitted)
    const std::complex<double> s =
        std::log(real ? std::complex<double>(std::abs(lambda), 0.0) : lambda) / dT;
    Pole p;
    p.sigma = -std::max(std::abs(s.real()), 1e-6 / dT);  // mirrored: stable by construction
    p.omega = real ? 0.0 : std::abs(s.imag());
    poles.push_back(p);
  }
  return poles;
}

// basis of the fit at the samples: one column per state
Eigen::MatrixXd basis(const std::vector<Pole>& poles, std::size_t n, double dt) {
  int states = 0;
  for (const auto& p : poles) states += p.omega > 0.0 ? 2 : 1;
  Eigen::MatrixXd phi(static_cast<Eigen::Index>(n), states);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = dt * static_cast<double>(k);
    int c = 0;
    for (const auto& p : poles) {
      const double decay = std::exp(p.sigma * t);
      const auto row = static_cast<Eigen::Index>(k);
      if (p.omega > 0.0) {
        phi(row, c++) = decay * std::cos(p.omega * t);
        phi(row, c++) = -decay * std::sin(p.omega * t);
      } else {
        phi(row, c++) = decay;
      }
    }
  }
  return phi;
}

ScalarStateSpace realise(const std::vector<Pole>& poles, const Eigen::VectorXd& c) {
  const auto r = c.size();
  ScalarStateSpace out;
  out.A = Eigen::MatrixXd::Zero(r, r);
  out.B = Eigen::VectorXd::Zero(r);
  out.C = c.transpose();
  Eigen::Index k = 0;
  for (const auto& p : poles) {
    if (p.omega > 0.0) {
      out.A(k, k) = p.sigma;
      out.A(k, k + 1) = p.omega;
      out.A(k + 1, k) = -p.omega;
      out.A(k + 1, k + 1) = p.sigma;
      out.B(k) = 1.0;
      k += 2;
    } else {
      out.A(k, k) = p.sigma;
      out.B(k) = 1.0;
      k += 1;
    }
  }
  return out;
}

}  // namespace

double ScalarStateSpace::evaluate(double t) const {
  // the realisation is block diagonal (1x1 and 2x2 blocks): e^(A t) block by block
  double sum = 0.0;
  for (Eigen::Index k = 0; k < A.rows();) {
    const double sigma = A(k, k);
    const double decay = std::exp(sigma * t);
    if (k + 1 < A.rows() && A(k, k + 1) != 0.0) {
      const double w = A(k, k + 1);
      sum += decay * (C(k) * (std::cos(w * t) * B(k) + std::sin(w * t) * B(k + 1)) +
                      C(k + 1) * (-std::sin(w * t) * B(k) + std::cos(w * t) * B(k + 1)));
      k += 2;
    } else {
      sum += decay * C(k) * B(k);
      k += 1;
    }
  }
  return sum;
}

ScalarStateSpace fitScalarStateSpace(const std::vector<double>& K, double dt,
                                     const StateSpaceFitOptions& options) {
  if (K.size() < 4)
    throwInvalidInput("state-space fit", "samples", static_cast<double>(K.size()), ">= 4");
  if (!(options.tolerance > 0.0))
    throwInvalidInput("state-space fit", "tolerance", options.tolerance, "> 0");
  if (options.max_order < 1)
    throwInvalidInput("state-space fit", "max_order", options.max_order, ">= 1");
  double peak = 0.0;
  for (double v : K) peak = std::max(peak, std::abs(v));
  if (peak == 0.0) return {};
  // Hankel matrices of 2m + 1 samples spanning the kernel
  const std::size_t n = K.size();
  const auto m = static_cast<std::size_t>(
      std::max(2, std::min<int>(options.hankel_size, static_cast<int>((n - 1) / 2))));
  const std::size_t stride = std::max<std::size_t>(1, (n - 1) / (2 * m));
  const double dT = dt * static_cast<double>(stride);
  Eigen::MatrixXd H0(m, m), H1(m, m);
  for (std::size_t r = 0; r < m; ++r) {
    for (std::size_t c = 0; c < m; ++c) {
      H0(r, c) = K[(r + c) * stride];
      H1(r, c) = K[(r + c + 1) * stride];
    }
  }
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(H0, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd target =
      Eigen::Map<const Eigen::VectorXd>(K.data(), static_cast<Eigen::Index>(n));
  double best = INFINITY;
  const int top = std::min<int>(options.max_order, static_cast<int>(m));
  for (int r = 1; r <= top; ++r) {
    if (svd.singularValues()(r - 1) <= 1e-14 * svd.singularValues()(0)) break;
    const std::vector<Pole> poles =
        eraPoles(svd.matrixU(), svd.singularValues(), svd.matrixV(), H1, r, dT);
    if (poles.empty()) continue;
    const Eigen::MatrixXd phi = basis(poles, n, dt);
    const Eigen::VectorXd c = phi.colPivHouseholderQr().solve(target);
    const double error = (phi * c - target).cwiseAbs().maxCoeff() / peak;
    best = std::min(best, error);
    if (error <= options.tolerance && phi.cols() <= options.max_order) {
      ScalarStateSpace fit = realise(poles, c);
      fit.relative_error = error;
      return fit;
    }
  }
  std::ostringstream out;
  out << "state-space fit: no realisation of order <= " << options.max_order
      << " reproduces K within " << options.tolerance << " of its peak (best " << best
      << "); raise max_order or the tolerance";
  throw std::runtime_error(out.str());
}

int RadiationStateSpace::order() const {
  int states = 0;
  for (const auto& e : elements) states += e.fit.order();
  return states;
}

RadiationStateSpace fitRadiationStateSpace(const RadiationKernel& kernel,
                                           const StateSpaceFitOptions& options) {
  RadiationStateSpace out;
  std::vector<double> samples(kernel.K.size());
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      bool any = false;
      for (std::size_t k = 0; k < samples.size(); ++k) {
        samples[k] = kernel.K[k](i, j);
        any = any || samples[k] != 0.0;
      }
      if (!any) continue;
      try {
        out.elements.push_back({i, j, fitScalarStateSpace(samples, kernel.dt, options)});
      } catch (const std::runtime_error& e) {
        throw std::runtime_error("K(" + std::to_string(i + 1) + ", " + std::to_string(j + 1) +
                                 "): " + e.what());
      }
    }
  }
  return out;
}

}  // namespace shipmotion
