#include "src/hydrodynamics/radiation_kernel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "src/core/invalid_input.h"

namespace shipmotion {

namespace {

constexpr double kNegligibleCoupling = 1e-9;

// the moments int_0^1 v^m cos(theta v) dv and int_0^1 v^m sin(theta v) dv, m = 0, 1:
// closed forms, or their Taylor series for theta < 1 (where the closed forms cancel; 9
// terms leave theta^18 / 18!, below 1e-15)
struct Moments {
  double c0, c1, s0, s1;
};
Moments moments(double theta) {
  if (theta >= 1.0) {
    const double c = std::cos(theta), s = std::sin(theta);
    return {s / theta, s / theta + (c - 1.0) / (theta * theta), (1.0 - c) / theta,
            s / (theta * theta) - c / theta};
  }
  Moments m{0.0, 0.0, 0.0, 0.0};
  double even = 1.0;  // (-1)^k theta^(2k) / (2k)!
  for (int k = 0; k < 9; ++k) {
    const double odd = even * theta / (2 * k + 1);  // (-1)^k theta^(2k+1) / (2k+1)!
    m.c0 += even / (2 * k + 1);
    m.c1 += even / (2 * k + 2);
    m.s0 += odd / (2 * k + 2);
    m.s1 += odd / (2 * k + 3);
    even *= -theta * theta / ((2 * k + 1) * (2 * k + 2));
  }
  return m;
}

// the integral is linear in the samples: int f trig(t x) dx = sum_k w_k f_k. On segment
// [a, b] (h = b - a), with x = a + u and f = fa (1 - u/h) + fb u/h, trig(t a + t u) splits
// into cos(t a), sin(t a) times the moments of u; the weights are computed once per t and
// used for every element (the trigonometry is the cost)
void filonWeights(const std::vector<double>& x, double t, bool sine, std::vector<double>& w) {
  w.assign(x.size(), 0.0);
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double h = x[k + 1] - x[k];
    const Moments m = moments(t * h);
    const double ca = std::cos(t * x[k]), sa = std::sin(t * x[k]);
    // int (1 - u/h) trig and int (u/h) trig, trig = cos(t u) or sin(t u)
    const double lower_cos = h * (m.c0 - m.c1), upper_cos = h * m.c1;
    const double lower_sin = h * (m.s0 - m.s1), upper_sin = h * m.s1;
    if (sine) {
      w[k] += sa * lower_cos + ca * lower_sin;
      w[k + 1] += sa * upper_cos + ca * upper_sin;
    } else {
      w[k] += ca * lower_cos - sa * lower_sin;
      w[k + 1] += ca * upper_cos - sa * upper_sin;
    }
  }
}

double integrate(const std::vector<double>& x, const std::vector<double>& f, double t, bool sine) {
  std::vector<double> w;
  filonWeights(x, t, sine, w);
  double sum = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) sum += w[k] * f[k];
  return sum;
}

// omega with 0 prepended, and B_ij with B(0) = 0
void dampingColumn(const BemData& data, int i, int j, std::vector<double>& omega,
                   std::vector<double>& b) {
  omega.assign(1, 0.0);
  b.assign(1, 0.0);
  for (std::size_t k = 0; k < data.omega.size(); ++k) {
    omega.push_back(data.omega[k]);
    b.push_back(data.radiation_damping[k](i, j));
  }
}

}  // namespace

double integrateLinearTimesCos(const std::vector<double>& x, const std::vector<double>& f,
                               double t) {
  return integrate(x, f, t, false);
}

double integrateLinearTimesSin(const std::vector<double>& x, const std::vector<double>& f,
                               double t) {
  return integrate(x, f, t, true);
}

double impulseResponse(const BemData& data, int i, int j, double t) {
  std::vector<double> omega;
  std::vector<double> b;
  dampingColumn(data, i, j, omega, b);
  return 2.0 / kPi * integrateLinearTimesCos(omega, b, t);
}

RadiationKernel computeRadiationKernel(const BemData& data, double duration, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throwInvalidInput("radiation kernel", "dt (s)", dt, "> 0");
  if (!(duration > 0.0) || !(duration / dt <= 1e6))
    throwInvalidInput("radiation kernel", "duration (s)", duration, "> 0 and <= 1e6 dt");
  RadiationKernel kernel;
  kernel.dt = dt;
  const auto n = static_cast<std::size_t>(std::floor(duration / dt + 1e-9)) + 1;
  kernel.K.assign(n, Matrix6::Zero());
  // the scale of each element, sqrt(max|B_ii| max|B_jj|): coupling below 1e-9 of it is the
  // solver's round-off (the sphere's 1e-11) and is left zero, which saves its transform
  Vector6 diagonal = Vector6::Zero();
  for (const auto& m : data.radiation_damping)
    diagonal = diagonal.cwiseMax(m.diagonal().cwiseAbs());
  const auto scale = [&](int i, int j) { return std::sqrt(diagonal(i) * diagonal(j)); };
  std::vector<double> omega;
  std::vector<double> b;
  std::vector<std::pair<int, int>> elements;
  std::vector<std::vector<double>> columns;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      dampingColumn(data, i, j, omega, b);
      double largest = 0.0;
      for (double v : b) largest = std::max(largest, std::abs(v));
      if (largest <= kNegligibleCoupling * scale(i, j)) continue;
      elements.emplace_back(i, j);
      columns.push_back(b);
    }
  }
  std::vector<double> w;
  for (std::size_t k = 0; k < n && !elements.empty(); ++k) {
    filonWeights(omega, dt * static_cast<double>(k), false, w);
    for (std::size_t e = 0; e < elements.size(); ++e) {
      double sum = 0.0;
      for (std::size_t q = 0; q < w.size(); ++q) sum += w[q] * columns[e][q];
      kernel.K[k](elements[e].first, elements[e].second) = 2.0 / kPi * sum;
    }
  }
  return kernel;
}

Matrix6 kernelTailBound(const BemData& data) {
  return (2.0 / kPi) * data.radiation_damping.back().cwiseAbs() * data.omega.back() / 2.0;
}

Matrix6 ogilvieAddedMassDeficit(const RadiationKernel& kernel, double omega) {
  if (!(omega > 0.0)) throwInvalidInput("Ogilvie's relation", "omega (rad/s)", omega, "> 0");
  std::vector<double> t(kernel.K.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = kernel.dt * static_cast<double>(k);
  std::vector<double> w;
  filonWeights(t, omega, true, w);
  Matrix6 out = Matrix6::Zero();
  for (std::size_t k = 0; k < t.size(); ++k) out += w[k] * kernel.K[k];
  out /= -omega;
  return out;
}

Matrix6 infiniteFrequencyAddedMass(const BemData& data, const RadiationKernel& kernel,
                                   double omega_min, double omega_max) {
  if (data.added_mass_infinite) return *data.added_mass_infinite;
  Matrix6 sum = Matrix6::Zero();
  int count = 0;
  for (std::size_t k = 0; k < data.omega.size(); ++k) {
    if (data.omega[k] < omega_min || data.omega[k] > omega_max) continue;
    sum += data.added_mass[k] - ogilvieAddedMassDeficit(kernel, data.omega[k]);
    ++count;
  }
  if (count == 0) {
    throw std::invalid_argument(data.file + ": no tabulated frequency in [" +
                                std::to_string(omega_min) + ", " + std::to_string(omega_max) +
                                "] rad/s to estimate the infinite-frequency added mass from");
  }
  return sum / count;
}

}  // namespace shipmotion
