#include "src/simulation/embedded_stepper.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "src/core/conventions.h"

namespace shipmotion {

namespace {

// RMS of v_i s_i, s_i = min(w_i, 1/|x_i|): relative above one unit (Simbody's scaling of u, z)
template <typename V, typename X>
double relativeRms(const V& v, const X& x, const SimTK::Vector& w) {
  if (v.size() == 0) return 0.0;
  double sum = 0.0;
  for (int i = 0; i < v.size(); ++i) {
    const double xi = std::abs(x[i]);
    const double scale = xi * w[i] > 1.0 ? 1.0 / xi : w[i];
    sum += (v[i] * scale) * (v[i] * scale);
  }
  return std::sqrt(sum / static_cast<double>(v.size()));
}

const SimTK::SimbodyMatterSubsystem* findUnconstrainedMatter(const SimTK::System& system) {
  if (!SimTK::MultibodySystem::isInstanceOf(system)) return nullptr;
  const SimTK::SimbodyMatterSubsystem& matter =
      SimTK::MultibodySystem::downcast(system).getMatterSubsystem();
  return matter.getNumConstraints() == 0 ? &matter : nullptr;
}

}  // namespace

EmbeddedStepper::EmbeddedStepper(const SimTK::System& system, double accuracy)
    : system_(system),
      unconstrained_matter_(findUnconstrainedMatter(system)),
      accuracy_(accuracy) {}

void EmbeddedStepper::initialize(SimTK::State state, double initial_step) {
  state_ = std::move(state);
  steps_ = realizations_ = failures_ = 0;
  previous_step_ = 0.0;
  // Simbody's first guess without one: a tenth of the system's time scale
  step_ = initial_step > 0.0 ? initial_step : 0.1 * system_.getDefaultTimeScale();
  derivatives(state_);
  prepare();
}

Eigen::VectorXd EmbeddedStepper::derivatives(const SimTK::State& state) {
  if (state.getSystemStage() < SimTK::Stage::Acceleration) {
    system_.realize(state, SimTK::Stage::Acceleration);
    ++realizations_;
  }
  return toEigenVector(state.getYDot());
}

Eigen::VectorXd EmbeddedStepper::stage(double t, const Eigen::VectorXd& y) {
  copyToSimTKVector(y, state_.updY());
  // a stage at the time of the one before (RK-Merson's k3 and k2; a step's end and its last
  // stage) keeps the Time stage realized: Simbody's Time stage (prescribed motion
  // included) depends on t and the State's discrete variables, which do not change within a
  // step, and no element of ours realizes anything at Time (none overrides realizeTime; one
  // that reads data kept outside the State there would need updTime() here)
  if (state_.getTime() != t) state_.updTime() = t;
  return derivatives(state_);
}

double EmbeddedStepper::errorNorm(const Eigen::VectorXd& error, const Eigen::VectorXd& y0) {
  const int nq = state_.getNQ(), nu = state_.getNU(), nz = state_.getNZ();
  // q: |N Wu pinv(N) dq|_RMS, absolute (AbstractIntegratorRep::scaleDQ)
  double q_norm = 0.0;
  if (nq > 0) {
    dq_.resize(nq);
    du_.resize(nu);
    dq_weighted_.resize(nq);
    copyToSimTKVector(error.head(nq), dq_);
    system_.multiplyByNPInv(state_, dq_, du_);
    du_.rowScaleInPlace(state_.getUWeights());
    system_.multiplyByN(state_, du_, dq_weighted_);
    q_norm = dq_weighted_.normRMS();
  }
  const double u_norm =
      relativeRms(error.segment(nq, nu), y0.segment(nq, nu), state_.getUWeights());
  const double z_norm = relativeRms(error.tail(nz), y0.tail(nz), state_.getZWeights());
  return std::max({q_norm, u_norm, z_norm});
}

void EmbeddedStepper::step(double t_max) {
  const double t0 = state_.getTime();
  if (!(t_max > t0)) {
    SimTK_THROW1(SimTK::Exception::Cant, "a step needs t_max > t");
  }
  const Eigen::VectorXd y0 = toEigenVector(state_.getY());  // also the error's scales
  const Eigen::VectorXd f0 = derivatives(state_);
  // the stages are evaluated on state_ itself: its discrete variables are those of the
  // step's start (a history that advances only with accepted steps, RadiationConvolutionForce)
  const auto restore = [&] {
    copyToSimTKVector(y0, state_.updY());
    state_.updTime() = t0;
  };
  Eigen::VectorXd y1, error;
  try {
    for (;;) {
      // no sliver left before t_max (Simbody's band: a step stretched by at most 0.1 %)
      const bool landing = t_max - t0 <= 1.001 * step_;
      const double h = landing ? t_max - t0 : step_;
      attempt(t0, h, y0, f0, &y1, &error);
      // a non-finite estimate (a trial state the loads cannot take) is a failed attempt
      const double norm = errorNorm(error, y0) / accuracy_;
      const double next = nextStep(h, norm);
      if (!(norm <= 1.0)) {
        ++failures_;
        step_ = next;
        if (!(step_ > 1e-12 * std::max(1.0, std::abs(t0)))) {
          std::ostringstream out;
          out << "the step collapsed to " << step_ << " s at t = " << t0 << " s";
          SimTK_THROW1(SimTK::Exception::Cant, out.str());
        }
        continue;
      }
      copyToSimTKVector(y1, state_.updY());
      if (const double t1 = landing ? t_max : t0 + h; state_.getTime() != t1) state_.updTime() = t1;
      // the prescribed q (a crane's slewing boom, a locked load) set, and the quaternion
      // back to unit length; with constraints, q back onto them as well
      if (unconstrained_matter_) {
        system_.realize(state_, SimTK::Stage::Time);
        system_.prescribeQ(state_);
        unconstrained_matter_->normalizeQuaternions(state_);
      } else {
        system_.projectQ(state_, 0.1 * accuracy_);
      }
      // realized at the new state, then its auto-update discrete variables take their
      // update values, as Simbody's integrators do after an accepted step (no stage is
      // invalidated: the loads read the update value, the same before and after the swap)
      derivatives(state_);
      state_.autoUpdateDiscreteVariables();
      previous_step_ = h;
      ++steps_;
      // a step cut well short to land on t_max leaves the step size as it was (Simbody's
      // hWasArtificiallyLimited)
      if (!(landing && h < 0.95 * step_)) step_ = next;
      return;
    }
  } catch (...) {
    // whatever threw (a collapse, a force element, an interruption): the state of the
    // step's start, the last one completed
    restore();
    throw;
  }
}

}  // namespace shipmotion
