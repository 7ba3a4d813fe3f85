// ctest-labels: analytic
// The steppers of integrator "auto" (src/simulation/embedded_stepper.h), RK-Merson and ROS2,
// on Simbody systems with closed-form motion (a damped oscillator on a slider, a free body
// spinning in no gravity), against Simbody's own RK-Merson, and on the box barge at rest.
#include "src/simulation/merson_stepper.h"
#include "src/simulation/rosenbrock_stepper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <stdexcept>

#include "src/simulation/ship_system.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

// m x'' + c x' + k x = 0 on a slider, with its exact motion (underdamped)
struct Oscillator {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Slider body;
  double m, c, k;

  Oscillator(double mass, double damping, double stiffness)
      : body(matter.Ground(), SimTK::Transform(),
             SimTK::Body::Rigid(SimTK::MassProperties(mass, SimTK::Vec3(0), SimTK::Inertia(1))),
             SimTK::Transform()),
        m(mass),
        c(damping),
        k(stiffness) {
    SimTK::Force::MobilityLinearSpring(forces, body, SimTK::MobilizerQIndex(0), stiffness, 0.0);
    SimTK::Force::MobilityLinearDamper(forces, body, SimTK::MobilizerUIndex(0), damping);
    system.realizeTopology();
  }
  SimTK::State start(double x0, double v0) const {
    SimTK::State state = system.getDefaultState();
    body.setOneQ(state, SimTK::MobilizerQIndex(0), x0);
    body.setOneU(state, SimTK::MobilizerUIndex(0), v0);
    return state;
  }
  // [x, v] at t from [x0, v0] at 0
  std::pair<double, double> exact(double x0, double v0, double t) const {
    const double w0 = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m));
    const double wd = w0 * std::sqrt(1 - zeta * zeta), a = zeta * w0;
    const double b = (v0 + a * x0) / wd;
    const double e = std::exp(-a * t), cs = std::cos(wd * t), sn = std::sin(wd * t);
    const double x = e * (x0 * cs + b * sn);
    const double v = e * (-a * (x0 * cs + b * sn) + wd * (-x0 * sn + b * cs));
    return {x, v};
  }
  // |x - x_exact| + |v - v_exact| of `state`, from [x0, v0] at 0
  double error(const SimTK::State& state, double x0, double v0) const {
    const auto [x, v] = exact(x0, v0, state.getTime());
    return std::abs(state.getQ()[0] - x) + std::abs(state.getU()[0] - v);
  }
};

// steps up to t_end, at most `limit` of them (a broken method fails the test, not hangs it)
void runTo(EmbeddedStepper& stepper, double t_end, int limit = 100000) {
  for (int i = 0; i < limit && stepper.getState().getTime() < t_end; ++i) stepper.step(t_end);
  ASSERT_DOUBLE_EQ(stepper.getState().getTime(), t_end);
}

// one step of each size h from the same state, accepted at once (a loose accuracy), against
// the exact motion: the ratio of the errors of successive sizes (each half the last) lies
// in [low, high]
template <typename Stepper>
void expectTheLocalErrorRatio(std::initializer_list<double> sizes, double low, double high) {
  const Oscillator oscillator(1.0, 0.2, 1.0);
  double previous = 0.0;
  for (const double h : sizes) {
    Stepper stepper(oscillator.system, 1.0);
    stepper.initialize(oscillator.start(0.5, 0.0), h);
    stepper.step(h);
    ASSERT_EQ(stepper.getNumErrorTestFailures(), 0);
    ASSERT_DOUBLE_EQ(stepper.getPreviousStepSizeTaken(), h);
    const double error = oscillator.error(stepper.getState(), 0.5, 0.0);
    if (previous > 0.0) {
      EXPECT_GT(previous / error, low) << h;
      EXPECT_LT(previous / error, high) << h;
    }
    previous = error;
  }
}

// 30 s (5 periods) of the oscillator at `accuracy`, each step against the exact motion from
// the state it started at (|x|, |v| < 1: the accuracy is absolute): the largest local error
// |x - x_exact| + |v - v_exact|, and the steps taken
template <typename Stepper>
double largestLocalError(double accuracy, long* steps) {
  const Oscillator oscillator(1.0, 0.2, 1.0);
  Stepper stepper(oscillator.system, accuracy);
  stepper.initialize(oscillator.start(0.5, 0.0), 0.1);
  double largest = 0.0;
  for (int step = 0; step < 100000 && stepper.getState().getTime() < 30.0; ++step) {
    const double t0 = stepper.getState().getTime();
    const double x0 = stepper.getState().getQ()[0], v0 = stepper.getState().getU()[0];
    stepper.step(30.0);
    const double h = stepper.getState().getTime() - t0;
    const auto [x, v] = oscillator.exact(x0, v0, h);
    largest = std::max(largest, std::abs(stepper.getState().getQ()[0] - x) +
                                    std::abs(stepper.getState().getU()[0] - v));
  }
  EXPECT_DOUBLE_EQ(stepper.getState().getTime(), 30.0);
  *steps = stepper.getNumStepsTaken();
  return largest;
}

TEST(RosenbrockStepper, ASingleStepIsSecondOrderAccurate) {
  // a local error of O(h^3): halving the step divides it by 8 (a first-order method, 4)
  expectTheLocalErrorRatio<RosenbrockStepper>({0.1, 0.05, 0.025}, 7.0, 9.0);
}

TEST(RosenbrockStepper, HoldsEveryStepsLocalErrorToTheAccuracy) {
  // the estimate is that of the embedded first-order solution, h^2 |y''| / 2, so the steps
  // scale as accuracy^(1/2): ten times as many at a hundredth of the accuracy
  long steps[2] = {0, 0};
  const double accuracies[2] = {1e-4, 1e-6};
  for (int i = 0; i < 2; ++i) {
    // each of x and v within the accuracy (their RMS norms are of one component each)
    EXPECT_LT(largestLocalError<RosenbrockStepper>(accuracies[i], &steps[i]), 2 * accuracies[i]);
  }
  const double ratio = static_cast<double>(steps[1]) / static_cast<double>(steps[0]);
  EXPECT_GT(ratio, 7.0);
  EXPECT_LT(ratio, 14.0);
}

TEST(RosenbrockStepper, DampsAModeFarBeyondItsPeriodInOneStep) {
  // L-stability: R(z) -> 0 as |z| -> inf. One step of 1,000 s on an undamped oscillator of
  // period 6.3 s leaves a thousandth of the motion (|R(1000 i)| ~ 1 / 1000); an explicit
  // method would grow it by a power of the step, a method only A-stable would keep it
  const Oscillator oscillator(1.0, 0.0, 1.0);
  RosenbrockStepper stepper(oscillator.system, 1e9);
  stepper.initialize(oscillator.start(0.5, 0.0), 1000.0);
  stepper.step(1000.0);
  EXPECT_LT(std::abs(stepper.getState().getQ()[0]), 0.5 * 1e-2);
  EXPECT_LT(std::abs(stepper.getState().getU()[0]), 0.5 * 1e-2);
}

TEST(RosenbrockStepper, RetriesATooLongStepAndCountsEveryRealization) {
  const Oscillator oscillator(1.0, 0.2, 1.0);
  const double accuracy = 1e-6;
  RosenbrockStepper stepper(oscillator.system, accuracy);
  stepper.initialize(oscillator.start(0.5, 0.0), 5.0);
  // the start and one per state variable for the Jacobian
  EXPECT_EQ(stepper.getNumRealizations(), 3);
  stepper.step(100.0);
  const long failures = stepper.getNumErrorTestFailures();
  EXPECT_GE(failures, 1);
  EXPECT_LT(stepper.getPreviousStepSizeTaken(), 5.0);
  // one realization per attempt, one at the accepted step's end
  EXPECT_EQ(stepper.getNumRealizations(), 3 + failures + 1 + 1);
  EXPECT_EQ(stepper.getNumStepsTaken(), 1);
  // the step taken is within the accuracy (the estimate is that of the first-order solution)
  EXPECT_LT(oscillator.error(stepper.getState(), 0.5, 0.0), accuracy);
}

// a body of spherical inertia in no gravity spins at constant omega about a fixed axis:
// after t its rotation is the angle |omega| t about omega / |omega|
struct Spinner {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Free body{matter.Ground(), SimTK::Body::Rigid(SimTK::MassProperties(
                                                       1.0, SimTK::Vec3(0), SimTK::Inertia(1.0)))};
  const SimTK::Vec3 omega{0.05, 0.1, 0.02};  // rad/s

  Spinner() { system.realizeTopology(); }
  SimTK::State start() const {
    SimTK::State state = system.getDefaultState();
    body.setUToFitAngularVelocity(state, omega);
    return state;
  }
};

// the quaternion stays of unit length and the rotation within the sum of the local errors
template <typename Stepper>
void expectAnExactSpin(double accuracy) {
  const Spinner spinner;
  Stepper stepper(spinner.system, accuracy);
  stepper.initialize(spinner.start(), 1.0);
  const double t_end = 200.0;
  runTo(stepper, t_end);
  if (::testing::Test::HasFatalFailure()) return;
  const SimTK::State& end = stepper.getState();
  spinner.system.realize(end, SimTK::Stage::Position);
  // normalized after every step (never normalized: 2.5e-7 with ROS2 at accuracy 1e-8)
  const SimTK::Vector& q = end.getQ();
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  EXPECT_NEAR(norm, 1.0, 0.1 * accuracy);
  // the RMS norm over the 7 q lets one of them carry sqrt(7) times the accuracy per step,
  // and the angle is twice the error of the quaternion's vector part
  const SimTK::Vec3& omega = spinner.omega;
  const SimTK::Rotation exact(omega.norm() * t_end, SimTK::UnitVec3(omega));
  const SimTK::Rotation difference = ~exact * spinner.body.getBodyRotation(end);
  const double angle = difference.convertRotationToAngleAxis()[0];
  const double steps = static_cast<double>(stepper.getNumStepsTaken());
  EXPECT_LT(std::abs(angle), steps * 2 * std::sqrt(7.0) * accuracy);
}

TEST(RosenbrockStepper, KeepsTheQuaternionOfAFreeBodyUnitAndItsRotationExact) {
  expectAnExactSpin<RosenbrockStepper>(1e-8);
}

// a free body held at 1 m from a ground point by a rod (Constraint::Rod) swings under
// gravity: with a constraint, an accepted step's q is projected back onto it, not only
// normalized (System::projectQ)
TEST(MersonStepper, KeepsAConstrainedBodyOnItsConstraint) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::UniformGravity gravity(forces, matter, SimTK::Vec3(0, 0, -9.81));
  SimTK::MobilizedBody::Free bob(matter.Ground(), SimTK::Body::Rigid(SimTK::MassProperties(
                                                      1.0, SimTK::Vec3(0), SimTK::Inertia(0.01))));
  SimTK::Constraint::Rod rod(matter.Ground(), SimTK::Vec3(0), bob, SimTK::Vec3(0), 1.0);
  system.realizeTopology();
  SimTK::State state = system.getDefaultState();
  bob.setQToFitTranslation(state, SimTK::Vec3(1, 0, 0));
  bob.setUToFitLinearVelocity(state, SimTK::Vec3(0, 1.5, 0));  // swings round and down
  const double accuracy = 1e-6;
  MersonStepper stepper(system, accuracy);
  stepper.initialize(state, 0.0);
  runTo(stepper, 20.0);
  if (::testing::Test::HasFatalFailure()) return;
  const SimTK::State& end = stepper.getState();
  system.realize(end, SimTK::Stage::Position);
  // projected to a tenth of the accuracy after each step (unprojected: the distance
  // drifts by the steps' local errors, 1e-5 m and more over these 20 s)
  EXPECT_NEAR(bob.getBodyOriginLocation(end).norm(), 1.0, 0.1 * accuracy);
  EXPECT_GT(stepper.getNumStepsTaken(), 50);
}

TEST(RosenbrockStepper, TheBargeAtRestTakesStepsOfMinutes) {
  // the quiet vessel "auto" hands over: a residual motion of the order of the accuracy, at
  // accuracy 1e-6. An hour costs the Jacobian (13 realizations) and a dozen steps (measured:
  // 38 realizations, the last step 2,000 s), and the barge stays at its equilibrium. (On the
  // quiet hour of bench/loading_1h.yaml Simbody's CPodes spent 100-2,000 realizations at
  // random, its Newton iteration failing on a difference-quotient Jacobian of noise.)
  const testing::BoxBarge box;
  ShipSystem ship(box.model());
  const Vector6 residual = (Vector6() << 0, 0, 1e-6, 1e-6, 1e-6, 0).finished();
  RosenbrockStepper stepper(ship.getSystem(), 1e-6);
  stepper.initialize(ship.makeState(box.equilibrium(), residual), 3.0);
  runTo(stepper, 3600.0);
  if (HasFatalFailure()) return;
  EXPECT_LT(stepper.getNumRealizations(), 60);
  EXPECT_GT(stepper.getPreviousStepSizeTaken(), 600.0);
  // at its equilibrium, the residual damped out (a stepper that only advanced the clock
  // would keep it: 1e-6 m/s and rad/s)
  const HullMotion end = ship.getMotion(stepper.getState());
  EXPECT_NEAR(end.p_WBo.z(), box.equilibrium().p_WBo.z(), 1e-5);
  EXPECT_LT(std::abs(end.R_WB(2, 1)), 1e-5);  // roll
  EXPECT_LT(std::abs(end.R_WB(2, 0)), 1e-5);  // pitch
  for (const int dof : {kHeave, kRoll, kPitch}) EXPECT_LT(std::abs(end.nu[dof]), 1e-7) << dof;
}

// Simbody's RK-Merson, the reference for MersonStepper, started at `state`: every step lands
// on its target (no interpolation); initial_step > 0: its first try, else its own guess
void startSimbodysMerson(SimTK::RungeKuttaMersonIntegrator& simbody, const SimTK::State& state,
                         double accuracy, double t_end, double initial_step) {
  simbody.setAccuracy(accuracy);
  if (initial_step > 0.0) simbody.setInitialStepSize(initial_step);
  simbody.setFinalTime(t_end);
  simbody.setAllowInterpolation(false);
  simbody.initialize(state);
}

TEST(MersonStepper, TakesTheStepsOfSimbodysRungeKuttaMerson) {
  // the method and the step control of Simbody's integrator (the default "rk_merson"): from
  // the same first step, the same steps to rounding, on a motion that makes the step shrink
  // (a first try of 5 s, rejected) and grow (the oscillator from rest at an offset, 5 periods)
  const Oscillator oscillator(1.0, 0.2, 1.0);
  const double accuracy = 1e-6, t_end = 30.0;
  MersonStepper stepper(oscillator.system, accuracy);
  stepper.initialize(oscillator.start(0.5, 0.0), 5.0);
  SimTK::RungeKuttaMersonIntegrator simbody(oscillator.system);
  startSimbodysMerson(simbody, oscillator.start(0.5, 0.0), accuracy, t_end, 5.0);
  simbody.setReturnEveryInternalStep(true);
  int steps = 0;
  for (; steps < 10000 && simbody.getTime() < t_end; ++steps) {
    // its first return is the start itself
    const double before = simbody.getTime();
    for (int i = 0; i < 3 && simbody.getTime() == before; ++i) simbody.stepTo(t_end);
    stepper.step(t_end);
    // rounding, over a hundred steps, of sums taken in another order and of the step sizes
    // that follow from them (|x|, |v| < 1; a coefficient or a control rule changed moves
    // the steps by a percent or more)
    ASSERT_NEAR(stepper.getState().getTime(), simbody.getTime(), 1e-10) << steps;
    ASSERT_NEAR(stepper.getState().getQ()[0], simbody.getState().getQ()[0], 1e-10) << steps;
    ASSERT_NEAR(stepper.getState().getU()[0], simbody.getState().getU()[0], 1e-10) << steps;
  }
  EXPECT_EQ(stepper.getNumStepsTaken(), steps);
  EXPECT_EQ(stepper.getNumErrorTestFailures(), simbody.getNumErrorTestFailures());
  EXPECT_GT(stepper.getNumErrorTestFailures(), 0);  // the rejected attempts' control too
  EXPECT_GT(steps, 30);
}

TEST(MersonStepper, ASingleStepIsFourthOrderAccurate) {
  // a local error of O(h^5): halving the step divides it by 32 (a third-order method, 16)
  expectTheLocalErrorRatio<MersonStepper>({0.4, 0.2, 0.1}, 28.0, 36.0);
}

TEST(MersonStepper, HoldsEveryStepsLocalErrorToTheAccuracy) {
  // each of x and v within the accuracy. On this linear oscillator with constant
  // coefficients Merson's embedded solution is of fifth order, so the estimate is the
  // propagated fourth-order solution's own error; on a nonlinear system it is the
  // third-order one's, larger (TakesTheStepsOfSimbodysRungeKuttaMerson ties the control to
  // Simbody's)
  for (const double accuracy : {1e-4, 1e-6, 1e-8}) {
    long steps = 0;
    EXPECT_LT(largestLocalError<MersonStepper>(accuracy, &steps), 2 * accuracy) << accuracy;
  }
}

TEST(MersonStepper, HoldsEveryStepsLocalErrorToTheAccuracyOnANonlinearPendulum) {
  // a pendulum swinging to 2 rad (the linear oscillator's estimate is the propagated
  // solution's own error; here it is the third-order solution's, as in general), each step
  // against Simbody's RK-Merson from the same start at accuracy 1e-12 (its error far below
  // the 1e-6 checked)
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity gravity(forces, matter, -SimTK::YAxis, 9.81);
  const SimTK::MobilizedBody::Pin pendulum(
      matter.Ground(), SimTK::Transform(),
      SimTK::Body::Rigid(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::Inertia(0.01))),
      SimTK::Transform(SimTK::Vec3(0, 1, 0)));
  system.realizeTopology();
  SimTK::State start = system.getDefaultState();
  pendulum.setOneQ(start, SimTK::MobilizerQIndex(0), 2.0);
  const double accuracy = 1e-6;
  MersonStepper stepper(system, accuracy);
  stepper.initialize(start, 0.1);
  double largest = 0.0;
  for (int step = 0; step < 10000 && stepper.getState().getTime() < 10.0; ++step) {
    const SimTK::State before = stepper.getState();
    stepper.step(10.0);
    SimTK::RungeKuttaMersonIntegrator reference(system);
    reference.setAccuracy(1e-12);
    reference.setFinalTime(stepper.getState().getTime());
    reference.initialize(before);
    for (int i = 0; i < 100000 && reference.getTime() < stepper.getState().getTime(); ++i) {
      reference.stepTo(stepper.getState().getTime());
    }
    ASSERT_DOUBLE_EQ(reference.getTime(), stepper.getState().getTime());
    largest = std::max(largest,
                       std::abs(stepper.getState().getQ()[0] - reference.getState().getQ()[0]) +
                           std::abs(stepper.getState().getU()[0] - reference.getState().getU()[0]));
  }
  EXPECT_DOUBLE_EQ(stepper.getState().getTime(), 10.0);
  EXPECT_GT(stepper.getNumStepsTaken(), 20);
  // the norm would let u (up to 5.3 rad/s) carry 5.3 times the accuracy, relative above one
  // unit; the third-order estimate overstates the fourth-order step's error, so both stay
  // within the accuracy (measured: 3.1e-7 at most over 289 steps)
  EXPECT_LT(largest, 2 * accuracy);
}

TEST(MersonStepper, RetriesATooLongStepAndCountsEveryRealization) {
  const Oscillator oscillator(1.0, 0.2, 1.0);
  MersonStepper stepper(oscillator.system, 1e-6);
  stepper.initialize(oscillator.start(0.5, 0.0), 5.0);
  EXPECT_EQ(stepper.getNumRealizations(), 1);  // the start
  stepper.step(100.0);
  const long failures = stepper.getNumErrorTestFailures();
  EXPECT_GE(failures, 1);
  EXPECT_LT(stepper.getPreviousStepSizeTaken(), 5.0);
  // four realizations per attempt, one at the accepted step's end (the next step's first)
  EXPECT_EQ(stepper.getNumRealizations(), 1 + 4 * (failures + 1) + 1);
  EXPECT_EQ(stepper.getNumStepsTaken(), 1);
  EXPECT_LT(oscillator.error(stepper.getState(), 0.5, 0.0), 2e-6);
  // the next step needs no realization at its start
  stepper.step(100.0);
  EXPECT_EQ(stepper.getNumRealizations(), 1 + 4 * (stepper.getNumErrorTestFailures() + 2) + 2);
}

// a force element that throws while the time is within (from, to)
class ThrowingForce : public SimTK::Force::Custom::Implementation {
 public:
  ThrowingForce(double from, double to) : from_(from), to_(to) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& /*bodies*/,
                 SimTK::Vector_<SimTK::Vec3>& /*particles*/,
                 SimTK::Vector& /*mobilities*/) const override {
    if (state.getTime() > from_ && state.getTime() < to_) throw std::runtime_error("a bug");
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& /*state*/) const override { return 0.0; }

 private:
  double from_, to_;
};

TEST(MersonStepper, AStepThatThrowsLeavesTheStateOfItsStart) {
  // the run reports a stop at the last completed step (its time, the hull there), not at a
  // trial stage the throw left behind
  Oscillator oscillator(1.0, 0.2, 1.0);
  SimTK::Force::Custom(oscillator.forces, new ThrowingForce(1.05, 1.2));
  oscillator.system.realizeTopology();
  MersonStepper stepper(oscillator.system, 1e-6);
  stepper.initialize(oscillator.start(0.5, 0.0), 0.1);
  double t_done = 0.0, x_done = 0.5;
  bool thrown = false;
  for (int i = 0; i < 100 && !thrown; ++i) {
    try {
      stepper.step(10.0);
      t_done = stepper.getState().getTime();
      x_done = stepper.getState().getQ()[0];
    } catch (const std::runtime_error&) {
      thrown = true;
    }
  }
  ASSERT_TRUE(thrown);
  EXPECT_LE(t_done, 1.05);
  EXPECT_EQ(stepper.getState().getTime(), t_done);
  EXPECT_EQ(stepper.getState().getQ()[0], x_done);
}

TEST(MersonStepper, KeepsTheQuaternionOfAFreeBodyUnitAndItsRotationExact) {
  expectAnExactSpin<MersonStepper>(1e-8);
}

TEST(MersonStepper, LandsExactlyOnTheTargetWithoutShrinkingTheNextStep) {
  // a target 0.1 % beyond a step is reached in that one step, not left as a sliver
  const Oscillator oscillator(1.0, 0.2, 1.0);
  MersonStepper stepper(oscillator.system, 1.0);
  stepper.initialize(oscillator.start(0.5, 0.0), 0.5);
  stepper.step(0.5004);
  EXPECT_EQ(stepper.getState().getTime(), 0.5004);
  EXPECT_EQ(stepper.getNumStepsTaken(), 1);
  // a step cut well short for a target: the next tries the step size of before
  stepper.step(0.6);
  EXPECT_DOUBLE_EQ(stepper.getPreviousStepSizeTaken(), 0.6 - 0.5004);
  stepper.step(100.0);
  EXPECT_GE(stepper.getPreviousStepSizeTaken(), 0.5);
}

TEST(MersonStepper, TakesTheStepsOfSimbodysRungeKuttaMersonBetweenFrequentTargets) {
  // targets every 0.7 s (integrator "auto" with record_energy lands on each output time):
  // the steps cut short for them leave the step size as it was and a step stretched by up
  // to 0.1 % lands, as in Simbody, so the steps are Simbody's to rounding, from Simbody's
  // first guess (measured: 120 steps and 5 failed attempts each; growing the step from the
  // short one instead, 116 and 26)
  const Oscillator oscillator(1.0, 0.2, 1.0);
  const double accuracy = 1e-6, t_end = 30.1;
  MersonStepper stepper(oscillator.system, accuracy);
  stepper.initialize(oscillator.start(0.5, 0.0), 0.0);
  SimTK::RungeKuttaMersonIntegrator simbody(oscillator.system);
  startSimbodysMerson(simbody, oscillator.start(0.5, 0.0), accuracy, t_end, 0.0);
  for (double target = 0.7; target < t_end + 1e-9; target += 0.7) {
    for (int i = 0; i < 1000 && simbody.getTime() < target - 1e-12; ++i) simbody.stepTo(target);
    for (int i = 0; i < 1000 && stepper.getState().getTime() < target - 1e-12; ++i) {
      stepper.step(target);
    }
    ASSERT_NEAR(stepper.getState().getQ()[0], simbody.getState().getQ()[0], 1e-10) << target;
    ASSERT_NEAR(stepper.getState().getU()[0], simbody.getState().getU()[0], 1e-10) << target;
  }
  EXPECT_EQ(stepper.getNumStepsTaken(), simbody.getNumStepsTaken());
  EXPECT_EQ(stepper.getNumErrorTestFailures(), simbody.getNumErrorTestFailures());
}

}  // namespace
}  // namespace shipmotion
