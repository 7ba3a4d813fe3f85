// ctest-labels: analytic
// The Cummins radiation memory in the Simbody model, against the Laplace-domain solution
// of the same linear oscillator: a box barge (wall-sided, so C33 = rho g L B exactly) in
// free heave with the kernel K33(t) = k0 e^(-a t), whose transform k0 / (s + a) makes
//   m (s^2 X - s x0) + k0 (s X - x0) / (s + a) + C X = 0,   m = M + A_inf,
//   X = x0 (m s (s + a) + k0) / (m s^3 + m a s^2 + (k0 + C) s + C a),
// inverted by residues at the three roots: an independent computation, not the program's.
// Both memories (convolution over the history, state space with Simbody z), and the
// history carried through ShipSystem::carryState (what a cargo event does).
#include "forces/radiation_force.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <ostream>

#include <gtest/gtest.h>

#include "src/geometry/hull_mesh.h"
#include "src/simulation/rosenbrock_stepper.h"
#include "src/simulation/ship_system.h"

namespace shipmotion {

// ctest lists a case by its method's name, not by the enum's bytes (gtest finds PrintTo by
// argument-dependent lookup, so it lives in RadiationModel's namespace)
inline void PrintTo(RadiationModel::Method method, std::ostream* out) {
  *out << (method == RadiationModel::Method::kConvolution ? "Convolution" : "StateSpace");
}

namespace {

constexpr double kRho = 1025.0, kG = 9.81;
constexpr double kL = 100.0, kB = 20.0, kT = 5.0;

struct Oscillator {
  double m, C, k0, a, x0;
  // x(t) by residues of X(s) at the roots of the cubic
  double displacement(double t) const {
    Eigen::Matrix3d companion = Eigen::Matrix3d::Zero();
    companion(0, 0) = -a;
    companion(0, 1) = -(k0 + C) / m;
    companion(0, 2) = -C * a / m;
    companion(1, 0) = companion(2, 1) = 1.0;
    const Eigen::EigenSolver<Eigen::Matrix3d> solver(companion);
    std::complex<double> x = 0.0;
    for (int r = 0; r < 3; ++r) {
      const std::complex<double> p = solver.eigenvalues()(r);
      const std::complex<double> N = m * p * (p + a) + k0;
      const std::complex<double> dD = 3.0 * m * p * p + 2.0 * m * a * p + (k0 + C);
      x += N / dD * std::exp(p * t);
    }
    return x0 * x.real();
  }
};

Oscillator makeOscillator() {
  Oscillator o;
  const double M = kRho * kL * kB * kT;
  const double A_inf = 0.4 * M;
  o.m = M + A_inf;
  o.C = kRho * kG * kL * kB;
  o.a = 1.2;
  // damping ratio ~0.1 at the natural frequency: B(w) = k0 a / (a^2 + w^2)
  const double wn = std::sqrt(o.C / o.m);
  o.k0 = 0.2 * std::sqrt(o.C * o.m) * (o.a * o.a + wn * wn) / o.a;
  o.x0 = 0.3;
  return o;
}

std::shared_ptr<RadiationModel> makeRadiation(const Oscillator& o, RadiationModel::Method method) {
  auto model = std::make_shared<RadiationModel>();
  model->method = method;
  model->kernel.dt = 0.01;
  model->kernel.K.assign(2001, Matrix6::Zero());  // 20 s: e^(-24) of the peak left out
  for (std::size_t k = 0; k < model->kernel.K.size(); ++k)
    model->kernel.K[k](kHeave, kHeave) = o.k0 * std::exp(-o.a * model->kernel.dt * k);
  if (method == RadiationModel::Method::kStateSpace) {
    StateSpaceFitOptions options;
    options.tolerance = 1e-6;
    model->state_space = fitRadiationStateSpace(model->kernel, options);
  }
  return model;
}

VesselModel makeBarge(const Oscillator& o, std::shared_ptr<const RadiationModel> radiation) {
  VesselModel vm;
  vm.mesh = std::make_shared<HullMesh>(makeBoxHull(kL, kB, 10.0));
  vm.lightship.mass = kRho * kL * kB * kT;
  vm.lightship.p_BG = Vector3(0.0, 0.0, 4.0);
  vm.lightship.I_G_B = vm.lightship.mass * Vector3(49.0, 625.0, 625.0).asDiagonal();
  vm.water_density = kRho;
  vm.gravity = kG;
  vm.added_mass_Bo(kHeave, kHeave) = o.m - vm.lightship.mass;
  vm.radiation = std::move(radiation);
  return vm;
}

class RadiationMemoryTest : public ::testing::TestWithParam<RadiationModel::Method> {};

// free heave decay from x0 = 0.3 m against the residue solution; the state is carried into
// a fresh one at t = 3.05 s (as a cargo event does) and the integrator restarted from it.
// Tolerance 2e-3 x0: the convolution's trapezoid (dt = 0.01 s, O(dt^2 a^2) ~ 1e-5) and its
// linear interpolation of the velocity over an integrator step h (O(h^2 w^2 / 8) of the
// newest samples, h ~ 0.05 s at accuracy 1e-7) bound it; the state space fits K to 1e-6.
TEST_P(RadiationMemoryTest, FreeHeaveDecayMatchesTheLaplaceSolution) {
  const Oscillator o = makeOscillator();
  ShipSystem ship(makeBarge(o, makeRadiation(o, GetParam())));
  HullPose pose;
  pose.p_WBo = Vector3(0.0, 0.0, -kT + o.x0);
  SimTK::RungeKuttaMersonIntegrator integrator(ship.getSystem());
  integrator.setAccuracy(1e-7);
  integrator.initialize(ship.makeState(pose));
  double worst = 0.0;
  for (double t = 0.25; t <= 20.0 + 1e-9; t += 0.25) {
    integrator.stepTo(t);
    if (std::abs(t - 3.0) < 1e-9) {
      integrator.stepTo(3.05);
      integrator.initialize(ship.carryState(integrator.getState()));
    }
    const double x = ship.getMotion(integrator.getState()).p_WBo.z() + kT;
    worst = std::max(worst, std::abs(x - o.displacement(integrator.getTime())));
    if (std::getenv("SHIPMOTION_DEBUG"))
      std::printf("%g %g %g\n", integrator.getTime(), x, o.displacement(integrator.getTime()));
  }
  EXPECT_LT(worst, 2e-3 * o.x0);
  // the memory matters: without it the motion would hardly decay over 20 s (~4 periods)
  EXPECT_LT(std::abs(o.displacement(20.0)), 0.1 * o.x0);
}

// the same with integrator "auto"'s implicit method (rosenbrock_stepper.h) from the start:
// the history advances only through the auto-update discrete variable it swaps in after
// each accepted step (frozen, the memory would see a straight line from t = 0). Tolerance
// as above; the steps are shorter (ROS2's error estimate is first order, h ~ 0.01 s at
// accuracy 1e-6), so the interpolation over a step counts less.
TEST_P(RadiationMemoryTest, FreeHeaveDecayWithTheRosenbrockStepper) {
  const Oscillator o = makeOscillator();
  ShipSystem ship(makeBarge(o, makeRadiation(o, GetParam())));
  HullPose pose;
  pose.p_WBo = Vector3(0.0, 0.0, -kT + o.x0);
  RosenbrockStepper stepper(ship.getSystem(), 1e-6);
  stepper.initialize(ship.makeState(pose), 0.01);
  double worst = 0.0;
  for (double t = 0.25; t <= 20.0 + 1e-9; t += 0.25) {
    for (int i = 0; i < 10000 && stepper.getState().getTime() < t; ++i) stepper.step(t);
    ASSERT_DOUBLE_EQ(stepper.getState().getTime(), t);
    const double x = ship.getMotion(stepper.getState()).p_WBo.z() + kT;
    worst = std::max(worst, std::abs(x - o.displacement(t)));
  }
  EXPECT_LT(worst, 2e-3 * o.x0);
}

INSTANTIATE_TEST_SUITE_P(Methods, RadiationMemoryTest,
                         ::testing::Values(RadiationModel::Method::kConvolution,
                                           RadiationModel::Method::kStateSpace),
                         [](const auto& param_info) {
                           return ::testing::PrintToString(param_info.param);
                         });

}  // namespace
}  // namespace shipmotion
