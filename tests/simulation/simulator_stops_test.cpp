// ctest-labels: unit
// The simulator's stops and extremes at every integrator step, not only at the output rows
// (issue 10, item 4): a capsize whatever the output interval, the max heel between rows,
// the step-collapse guard on absurd loads, Ctrl-C within a step, and a force element's
// exception as an internal error rather than a physical stop; a run that starts beyond a
// limit, and a non-finite step.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "forces/external_load.h"
#include "src/core/conventions.h"
#include "src/core/time_function.h"
#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

VesselModel withLoad(const testing::BoxBarge& box, std::shared_ptr<const HullLoad> load) {
  VesselModel model = box.model();
  model.loads.push_back(std::move(load));
  return model;
}

SimulationOptions uprightRun(const testing::BoxBarge& box, double duration, double interval) {
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.duration = duration;
  options.output_interval = interval;
  return options;
}

bool isPhysicalStop(StopReason reason) {
  return reason == StopReason::kNotFinite || reason == StopReason::kSinking ||
         reason == StopReason::kCapsize || reason == StopReason::kIntegratorFailure;
}

// a constant heeling moment of 5e8 N m exceeds the box's largest righting moment
// (Delta GZ_max, about 1.0e8 N x 3 m): the hull rolls over within seconds
SimulationResult runCapsize(double duration, double interval) {
  const testing::BoxBarge box;
  ShipSystem ship(withLoad(box, makeHeelingMoment(makeConstant(5e8))));
  return simulate(ship, uprightRun(box, duration, interval));
}

TEST(SimulatorStops, CapsizeTimeDoesNotDependOnTheOutputInterval) {
  const SimulationResult fine = runCapsize(60, 0.5);
  const SimulationResult dense = runCapsize(60, 0.01);
  const SimulationResult coarse = runCapsize(60, 10);
  const SimulationResult one_row = runCapsize(30, 30);
  for (const SimulationResult* result : {&dense, &fine, &coarse, &one_row}) {
    ASSERT_EQ(result->stop_reason, StopReason::kCapsize) << result->stop_message;
    // the stop row is at the crossing of the limit (bisection of the step's interpolant)
    EXPECT_NEAR(std::abs(result->rows.back().eta[kRoll]), kPi / 2, 1e-6);
    EXPECT_NEAR(std::abs(result->extremes.heel.value), kPi / 2, 1e-6);
    // no row after the crossing: the rows run forward in time, all within the limit
    for (size_t i = 0; i + 1 < result->rows.size(); ++i) {
      EXPECT_LT(result->rows[i].time, result->rows[i + 1].time);
      EXPECT_LE(std::abs(result->rows[i].eta[kRoll]), kPi / 2) << "t = " << result->rows[i].time;
    }
  }
  const double t_capsize = fine.rows.back().time;
  EXPECT_LT(t_capsize, 30.0);
  // the integrator's steps do not depend on the rows, so the crossing is the same to
  // the bisection's precision
  EXPECT_NEAR(coarse.rows.back().time, t_capsize, 1e-9);
  EXPECT_NEAR(one_row.rows.back().time, t_capsize, 1e-9);
  EXPECT_NEAR(one_row.extremes.heel.time, t_capsize, 1e-9);
}

TEST(SimulatorStops, MaxHeelBetweenRowsIsTwiceTheStaticHeel) {
  // an undamped roll under a heeling moment switched on at t = 0 overshoots to twice the
  // static heel theta_s = M / C44 at half the period T = 2 pi sqrt(I_xx / C44), and is
  // back upright at T. With rows only at 0 and T the rows show no heel at all; the
  // extremes over the steps must show 2 theta_s. Tolerance 1%: the wall-sided stiffening
  // at 2 deg (BM tan^2 / (2 GM) = 7e-4) and the sampling of the peak at step ends
  // (1 - cos(omega h / 2) < 5e-3 for steps h below 0.2 s).
  const testing::BoxBarge box;
  const double theta_s = degToRad(1.0);
  const double period = 2 * kPi * std::sqrt(box.Ixx() / box.C44());
  ShipSystem ship(withLoad(box, makeHeelingMoment(makeConstant(box.C44() * theta_s))));
  SimulationOptions options = uprightRun(box, period, period);
  options.accuracy = 1e-8;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  ASSERT_EQ(result.rows.size(), 2u);
  EXPECT_LT(std::abs(result.rows.back().eta[kRoll]), 0.1 * theta_s);
  EXPECT_NEAR(result.extremes.heel.value, 2 * theta_s, 0.01 * 2 * theta_s);
  EXPECT_NEAR(result.extremes.heel.time, period / 2, 0.05 * period);
}

struct AbsurdLoadCase {
  const char* name;
  std::shared_ptr<const HullLoad> load;
  double capsize_heel;
};

// how ctest lists the parameter
void PrintTo(const AbsurdLoadCase& c, std::ostream* out) { *out << c.name; }

class AbsurdLoadTest : public ::testing::TestWithParam<AbsurdLoadCase> {};

TEST_P(AbsurdLoadTest, StopsWithAReasonWithinAFewThousandSteps) {
  // the issue's loads once ran for ever: the step collapses and nothing noticed. Now the
  // run ends with a physical stop (exit 3) and a reason, within two windows of the guard.
  const testing::BoxBarge box;
  VesselModel model = withLoad(box, GetParam().load);
  // linear damping of the shipped scenarios' barge, as in the issue's runs (with it the
  // 1e300 N force overflows the state; without, the hull flies off at a finite speed)
  model.damping.linear << 0, 0, 2e6, 2e7, 1e9, 1e8;
  ShipSystem ship(model);
  SimulationOptions options = uprightRun(box, 60, 0.1);
  options.capsize_heel = GetParam().capsize_heel;
  const SimulationResult result = simulate(ship, options);
  EXPECT_TRUE(isPhysicalStop(result.stop_reason)) << result.stop_message;
  EXPECT_FALSE(result.stop_message.empty());
  EXPECT_LE(result.steps, 2 * options.step_window);
  ASSERT_FALSE(result.rows.empty());
  EXPECT_LT(result.rows.back().time, options.duration);
}

INSTANTIATE_TEST_SUITE_P(
    Issue10, AbsurdLoadTest,
    ::testing::Values(
        AbsurdLoadCase{"HeelingMomentRampTo1e20", makeHeelingMoment(makeRamp(0, 60, 0, 1e20)),
                       kPi / 2},
        AbsurdLoadCase{
            "Force1e300",
            std::make_shared<PointLoad>("force", LoadFrame::kBody, Vector3::Zero(),
                                        TimeVector3{nullptr, nullptr, makeConstant(1e300)}),
            kPi / 2},
        AbsurdLoadCase{"LoadScaledBy1e200",
                       makeHeelingMoment(makeScaled(1e200, makeSine(1e6, 10, 0, 0))), kPi / 2},
        // with the capsize limit at 180 deg nothing but the step-collapse guard stops it
        AbsurdLoadCase{"HeelingMomentRampTo1e20NoCapsizeLimit",
                       makeHeelingMoment(makeRamp(0, 60, 0, 1e20)), kPi}),
    [](const ::testing::TestParamInfo<AbsurdLoadCase>& instance) { return instance.param.name; });

TEST(SimulatorStops, CollapsingStepIsReportedAsSuch) {
  const testing::BoxBarge box;
  ShipSystem ship(withLoad(box, makeHeelingMoment(makeRamp(0, 60, 0, 1e20))));
  // the step shrinks as the moment grows: without the guard even 0.1 s of it takes more
  // than 5 minutes (the test then fails on ctest's timeout); the guard stops it at the end
  // of its first window of steps
  SimulationOptions options = uprightRun(box, 0.1, 0.1);
  options.capsize_heel = kPi;
  const SimulationResult result = simulate(ship, options);
  EXPECT_EQ(result.stop_reason, StopReason::kIntegratorFailure);
  EXPECT_NE(result.stop_message.find("step collapsed"), std::string::npos) << result.stop_message;
  EXPECT_EQ(result.steps, options.step_window);
}

// raises `flag` (as the SIGINT handler would) in the first evaluation at t >= t_raise and
// counts the evaluations after that
class InterruptingLoad : public HullLoad {
 public:
  InterruptingLoad(std::atomic<bool>* flag, double t_raise) : flag_(flag), t_raise_(t_raise) {}
  Vector6 calcLoad(const HullMotion& motion) const override {
    if (flag_->load()) {
      ++calls_after_;
    } else if (motion.time >= t_raise_) {
      *flag_ = true;
    }
    return Vector6::Zero();
  }
  std::string name() const override { return "interrupting"; }
  mutable long calls_after_ = 0;

 private:
  std::atomic<bool>* flag_;
  double t_raise_;
};

TEST(SimulatorStops, InterruptStopsWithinTheStep) {
  // one output row at the end: a check at the rows alone would run the whole 600 s
  const testing::BoxBarge box;
  std::atomic<bool> flag{false};
  const auto load = std::make_shared<InterruptingLoad>(&flag, 2.0);
  ShipSystem ship(withLoad(box, load));
  SimulationOptions options = uprightRun(box, 600, 600);
  options.interrupted = &flag;
  const SimulationResult result = simulate(ship, options);
  EXPECT_EQ(result.stop_reason, StopReason::kStoppedByCaller) << result.stop_message;
  // no force evaluation after the flag: the step in progress is abandoned
  EXPECT_EQ(load->calls_after_, 0);
  EXPECT_LT(result.rows.back().time, 600.0);
}

// a force element with a bug
class ThrowingLoad : public HullLoad {
 public:
  explicit ThrowingLoad(double t_throw) : t_throw_(t_throw) {}
  Vector6 calcLoad(const HullMotion& motion) const override {
    if (motion.time >= t_throw_) throw std::logic_error("bug in the test load");
    return Vector6::Zero();
  }
  std::string name() const override { return "throwing"; }

 private:
  double t_throw_;
};

struct ThrowCase {
  const char* integrator;
  double t_throw;
};

// how ctest lists the parameter
void PrintTo(const ThrowCase& c, std::ostream* out) {
  *out << c.integrator << ", throws at t = " << c.t_throw << " s";
}

class ThrowingLoadTest : public ::testing::TestWithParam<ThrowCase> {};

TEST_P(ThrowingLoadTest, IsAnInternalErrorWithTheMessageNotAPhysicalStop) {
  const testing::BoxBarge box;
  ShipSystem ship(withLoad(box, std::make_shared<ThrowingLoad>(GetParam().t_throw)));
  SimulationOptions options = uprightRun(box, 10, 0.5);
  options.integrator = GetParam().integrator;
  try {
    const SimulationResult result = simulate(ship, options);
    FAIL() << "no InternalError; stop: " << result.stop_message;
  } catch (const InternalError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("bug in the test load"), std::string::npos) << what;
    EXPECT_NE(what.find("internal error"), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, ThrowingLoadTest,
                         ::testing::Values(ThrowCase{"rk_merson", 1.0}, ThrowCase{"rk_merson", 0.0},
                                           ThrowCase{"cpodes", 1.0}, ThrowCase{"verlet", 1.0},
                                           ThrowCase{"rk3", 1.0}, ThrowCase{"auto", 1.0}),
                         [](const ::testing::TestParamInfo<ThrowCase>& instance) {
                           return std::string(instance.param.integrator) +
                                  (instance.param.t_throw > 0 ? "InTheRun" : "AtTheStart");
                         });

TEST(SimulatorStops, AnObserverThatReturnsFalseStopsAtItsRow) {
  // the row the observer refuses is the last one kept, and the run says why it stopped
  const testing::BoxBarge box;
  ShipSystem ship(box.model());
  SimulationOptions options = uprightRun(box, 10, 0.5);
  options.observer = [](const OutputRow& row) { return row.time < 2.0; };
  const SimulationResult result = simulate(ship, options);
  EXPECT_EQ(result.stop_reason, StopReason::kStoppedByCaller) << result.stop_message;
  EXPECT_NE(result.stop_message.find("stopped by the caller at t = 2 s"), std::string::npos)
      << result.stop_message;
  ASSERT_FALSE(result.rows.empty());
  EXPECT_DOUBLE_EQ(result.rows.back().time, 2.0);
}

TEST(SimulatorStops, TheInterruptFlagBelongsToOneRun) {
  // simulate() sets the force guard's flag for its run only: a later run is not stopped
  const testing::BoxBarge box;
  std::atomic<bool> flag{false};
  ShipSystem ship(withLoad(box, std::make_shared<InterruptingLoad>(&flag, 1e9)));
  SimulationOptions options = uprightRun(box, 1, 0.5);
  EXPECT_EQ(simulate(ship, options).stop_reason, StopReason::kCompleted);
  flag = true;
  options.interrupted = &flag;
  EXPECT_EQ(simulate(ship, options).stop_reason, StopReason::kStoppedByCaller);
  options.interrupted = nullptr;
  EXPECT_EQ(simulate(ship, options).stop_reason, StopReason::kCompleted);
}

// a run that starts beyond a limit stops at t = 0 on its one row: no step is taken, and the
// row is not recorded twice (once as the first row, once as the stop row)
SimulationResult runFrom(const HullPose& pose) {
  const testing::BoxBarge box;
  ShipSystem ship(box.model());
  SimulationOptions options = uprightRun(box, 5, 1);
  options.initial_pose = pose;
  return simulate(ship, options);
}

TEST(SimulatorStops, ARunThatStartsCapsizedStopsAtItsFirstRow) {
  // 100 deg of heel against the default limit of 90 deg
  const testing::BoxBarge box;
  HullPose pose = box.equilibrium();
  pose.R_WB = toEigen(rotationFromRollPitchYaw(degToRad(100.0), 0, 0));
  const SimulationResult result = runFrom(pose);
  EXPECT_EQ(result.stop_reason, StopReason::kCapsize) << result.stop_message;
  EXPECT_NE(result.stop_message.find("capsized at t = 0 s"), std::string::npos)
      << result.stop_message;
  ASSERT_EQ(result.rows.size(), 1u);
  EXPECT_EQ(result.rows[0].time, 0.0);
  EXPECT_NEAR(result.rows[0].eta[kRoll], degToRad(100.0), 1e-12);
  EXPECT_EQ(result.steps, 0);
}

TEST(SimulatorStops, ARunThatStartsUnderWaterStopsAtItsFirstRow) {
  // the deck (z_B = D = 10 m) 20 m below the surface: the whole hull is under water
  const testing::BoxBarge box;
  HullPose pose = box.equilibrium();
  pose.p_WBo.z() = -(box.D + 20.0);
  const SimulationResult result = runFrom(pose);
  EXPECT_EQ(result.stop_reason, StopReason::kSinking) << result.stop_message;
  EXPECT_NE(result.stop_message.find("sank at t = 0 s"), std::string::npos) << result.stop_message;
  ASSERT_EQ(result.rows.size(), 1u);
  EXPECT_EQ(result.rows[0].time, 0.0);
  EXPECT_NEAR(result.rows[0].submerged_volume, box.L * box.B * box.D, 1e-9 * box.L * box.B * box.D);
  EXPECT_EQ(result.steps, 0);
}

// a heeling moment that becomes NaN from t_nan on (a force element with a bug that does not
// throw)
class NanAfterLoad : public HullLoad {
 public:
  explicit NanAfterLoad(double t_nan) : t_nan_(t_nan) {}
  Vector6 calcLoad(const HullMotion& motion) const override {
    Vector6 load = Vector6::Zero();
    if (motion.time >= t_nan_) load[3] = std::nan("");
    return load;
  }
  std::string name() const override { return "nan after"; }

 private:
  double t_nan_;
};

TEST(SimulatorStops, ANonFiniteStepStopsAtItsEndWithTheRowsBeforeItFinite) {
  // RK-Merson accepts the step whose stages meet the NaN (its error estimate is NaN, which
  // no comparison rejects): the step's end, at or after t_nan, is non-finite. Its rows would
  // be interpolated towards that end (NaN from the first one on): none is kept, the stop row
  // is the step's end, and every row before it is finite and before t_nan.
  const testing::BoxBarge box;
  const double t_nan = 1.0;
  ShipSystem ship(withLoad(box, std::make_shared<NanAfterLoad>(t_nan)));
  const SimulationResult result = simulate(ship, uprightRun(box, 5, 0.01));
  ASSERT_EQ(result.stop_reason, StopReason::kNotFinite) << result.stop_message;
  ASSERT_GE(result.rows.size(), 2u);
  const OutputRow& last = result.rows.back();
  EXPECT_GE(last.time, t_nan);
  EXPECT_FALSE(last.eta.allFinite() && last.nu.allFinite());
  std::ostringstream when;
  when << "at t = " << last.time << " s";
  EXPECT_NE(result.stop_message.find(when.str()), std::string::npos) << result.stop_message;
  for (size_t i = 0; i + 1 < result.rows.size(); ++i) {
    EXPECT_TRUE(result.rows[i].eta.allFinite() && result.rows[i].nu.allFinite())
        << "row at t = " << result.rows[i].time;
    EXPECT_LT(result.rows[i].time, t_nan);
  }
}

TEST(SimulatorStops, ANonFiniteForceAtTheStartStopsAtTheFirstRow) {
  const testing::BoxBarge box;
  ShipSystem ship(withLoad(box, std::make_shared<NanAfterLoad>(0.0)));
  const SimulationResult result = simulate(ship, uprightRun(box, 5, 1));
  EXPECT_EQ(result.stop_reason, StopReason::kNotFinite) << result.stop_message;
  EXPECT_NE(result.stop_message.find("at t = 0 s"), std::string::npos) << result.stop_message;
  ASSERT_EQ(result.rows.size(), 1u);
  EXPECT_EQ(result.steps, 0);
}
}  // namespace
}  // namespace shipmotion
