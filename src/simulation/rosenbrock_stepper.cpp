#include "src/simulation/rosenbrock_stepper.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "src/core/conventions.h"

namespace shipmotion {

namespace {

const double kGamma = 1.0 + 1.0 / std::sqrt(2.0);
constexpr double kSafety = 0.9;     // of the step the error estimate allows
constexpr double kMinFactor = 0.2;  // the step shrinks or grows by at most these
constexpr double kMaxFactor = 5.0;

}  // namespace

void RosenbrockStepper::prepare() {
  const SimTK::Vector y0 = state_.getY();
  const Eigen::VectorXd f0 = toEigenVector(state_.getYDot());
  const int nq = state_.getNQ(), nu = state_.getNU();
  const SimTK::Vector& wu = state_.getUWeights();
  const SimTK::Vector& wz = state_.getZWeights();
  // the unit scale of each variable: 1 for q (m, rad, quaternion), 1 / weight for u and z
  const auto unit = [&](int j) {
    const double w = j < nq ? 1.0 : (j < nq + nu ? wu[j - nq] : wz[j - nq - nu]);
    return w > 0.0 ? 1.0 / w : 1.0;
  };
  const double root_eps = std::sqrt(std::numeric_limits<double>::epsilon());
  const int n = y0.size();
  jacobian_.resize(n, n);
  SimTK::State probe = state_;
  for (int j = 0; j < n; ++j) {
    SimTK::Vector y = y0;
    const double increment = root_eps * std::max(std::abs(y0[j]), unit(j));
    y[j] += increment;
    probe.updY() = y;
    jacobian_.col(j) = (derivatives(probe) - f0) / increment;
  }
  lu_step_ = 0.0;
}

void RosenbrockStepper::attempt(double t0, double h, const Eigen::VectorXd& y0,
                                const Eigen::VectorXd& f0, Eigen::VectorXd* y1,
                                Eigen::VectorXd* error) {
  const auto n = y0.size();
  if (h != lu_step_) {
    lu_.compute(Eigen::MatrixXd::Identity(n, n) - kGamma * h * jacobian_);
    lu_step_ = h;
  }
  const Eigen::VectorXd k1 = lu_.solve(f0);
  const Eigen::VectorXd k2 = lu_.solve(stage(t0 + h, y0 + h * k1) - 2.0 * k1);
  *y1 = y0 + h * (1.5 * k1 + 0.5 * k2);
  *error = 0.5 * h * (k1 + k2);
}

double RosenbrockStepper::nextStep(double h, double norm) const {
  if (!(norm <= 1e300)) return kMinFactor * h;
  return h * std::clamp(kSafety / std::sqrt(std::max(norm, 1e-12)), kMinFactor, kMaxFactor);
}

}  // namespace shipmotion
