#include "src/simulation/rosenbrock_stepper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "src/core/conventions.h"

namespace shipmotion {

namespace {

const double kGamma = 1.0 + 1.0 / std::sqrt(2.0);
constexpr double kSafety = 0.9;     // of the step the error estimate allows
constexpr double kMinFactor = 0.2;  // the step shrinks or grows by at most these
constexpr double kMaxFactor = 5.0;
constexpr double kFirstStep = 0.01;  // s, when the caller has none to suggest

// RMS of v_i s_i, s_i = min(w_i, 1/|x_i|): relative above one unit (Simbody's scaling of u, z)
double relativeRms(const Eigen::VectorXd& v, const SimTK::Vector& x, const SimTK::Vector& w) {
  if (v.size() == 0) return 0.0;
  double sum = 0.0;
  for (int i = 0; i < v.size(); ++i) {
    const double xi = std::abs(x[i]);
    const double scale = xi * w[i] > 1.0 ? 1.0 / xi : w[i];
    sum += (v[i] * scale) * (v[i] * scale);
  }
  return std::sqrt(sum / static_cast<double>(v.size()));
}

}  // namespace

RosenbrockStepper::RosenbrockStepper(const SimTK::System& system, double accuracy)
    : system_(system), accuracy_(accuracy) {}

void RosenbrockStepper::initialize(const SimTK::State& state, double initial_step) {
  state_ = state;
  steps_ = realizations_ = failures_ = 0;
  previous_step_ = 0.0;
  step_ = initial_step > 0.0 ? initial_step : kFirstStep;
  derivatives(state_);
  evaluateJacobian();
}

Eigen::VectorXd RosenbrockStepper::derivatives(const SimTK::State& state) {
  if (state.getSystemStage() < SimTK::Stage::Acceleration) {
    system_.realize(state, SimTK::Stage::Acceleration);
    ++realizations_;
  }
  return toEigenVector(state.getYDot());
}

void RosenbrockStepper::evaluateJacobian() {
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

double RosenbrockStepper::errorNorm(const Eigen::VectorXd& error, const SimTK::Vector& u0,
                                    const SimTK::Vector& z0) const {
  const int nq = state_.getNQ(), nu = state_.getNU(), nz = state_.getNZ();
  // q: |N Wu pinv(N) dq|_RMS, absolute (AbstractIntegratorRep::scaleDQ)
  double q_norm = 0.0;
  if (nq > 0) {
    SimTK::Vector dq = toSimTKVector(error.head(nq));
    SimTK::Vector du(nu), dq_weighted(nq);
    system_.multiplyByNPInv(state_, dq, du);
    du.rowScaleInPlace(state_.getUWeights());
    system_.multiplyByN(state_, du, dq_weighted);
    q_norm = dq_weighted.normRMS();
  }
  const double u_norm = relativeRms(error.segment(nq, nu), u0, state_.getUWeights());
  const double z_norm = relativeRms(error.tail(nz), z0, state_.getZWeights());
  return std::max({q_norm, u_norm, z_norm});
}

void RosenbrockStepper::step(double t_max) {
  const double t0 = state_.getTime();
  if (!(t_max > t0)) {
    SimTK_THROW1(SimTK::Exception::Cant, "a Rosenbrock step needs t_max > t");
  }
  const SimTK::Vector y0_simtk = state_.getY();
  const SimTK::Vector u0 = state_.getU(), z0 = state_.getZ();  // the error's relative scales
  const Eigen::VectorXd y0 = toEigenVector(y0_simtk);
  const Eigen::VectorXd f0 = derivatives(state_);
  const int n = static_cast<int>(y0.size());
  // the stage is evaluated on state_ itself: its discrete variables are those of the step's
  // start (a history that advances only with accepted steps, RadiationConvolutionForce)
  const auto restore = [&] {
    state_.updY() = y0_simtk;
    state_.updTime() = t0;
  };
  for (;;) {
    // no sliver left before t_max
    const bool landing = t_max - t0 - step_ < 0.01 * step_;
    const double h = landing ? t_max - t0 : step_;
    if (h != lu_step_) {
      lu_.compute(Eigen::MatrixXd::Identity(n, n) - kGamma * h * jacobian_);
      lu_step_ = h;
    }
    const Eigen::VectorXd k1 = lu_.solve(f0);
    state_.updY() = toSimTKVector(y0 + h * k1);
    state_.updTime() = t0 + h;
    const Eigen::VectorXd k2 = lu_.solve(derivatives(state_) - 2.0 * k1);
    // weighted with N at the stage's q (any q of the step will do for a weight)
    const double norm = errorNorm(0.5 * h * (k1 + k2), u0, z0) / accuracy_;
    // a non-finite estimate (a trial state the loads cannot take) is a failed attempt
    const double factor = norm <= 1e300 ? std::clamp(kSafety / std::sqrt(std::max(norm, 1e-12)),
                                                     kMinFactor, kMaxFactor)
                                        : kMinFactor;
    if (!(norm <= 1.0)) {
      ++failures_;
      step_ = h * factor;
      if (!(step_ > 1e-12 * std::max(1.0, std::abs(t0)))) {
        restore();
        std::ostringstream out;
        out << "the Rosenbrock step collapsed to " << step_ << " s at t = " << t0 << " s";
        SimTK_THROW1(SimTK::Exception::Cant, out.str());
      }
      continue;
    }
    state_.updY() = toSimTKVector(y0 + h * (1.5 * k1 + 0.5 * k2));
    state_.updTime() = landing ? t_max : t0 + h;
    system_.projectQ(state_, 0.1 * accuracy_);  // the quaternion back to unit length
    // realized at the new state, then its auto-update discrete variables take their update
    // values, as Simbody's integrators do after an accepted step (no stage is invalidated:
    // the loads read the update value, the same before and after the swap)
    derivatives(state_);
    state_.autoUpdateDiscreteVariables();
    previous_step_ = h;
    ++steps_;
    // a step cut short to land on t_max does not shrink the next one
    step_ = landing && h < step_ ? std::max(step_, h * factor) : h * factor;
    return;
  }
}

}  // namespace shipmotion
