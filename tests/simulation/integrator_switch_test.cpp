// ctest-labels: analytic
// Integrator "auto" (src/simulation/integrator_switch.h): its rules on step sequences, and
// on the box barge the same motion as RK-Merson's, the exact equilibrium, at fewer
// evaluations.
#include "src/simulation/integrator_switch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "forces/external_load.h"
#include "forces/wave_load.h"
#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"
#include "tests/support/box_equilibrium.h"
#include "tests/support/control_barge.h"

namespace shipmotion {
namespace {

using Method = IntegratorSwitch::Method;

// accepted steps of one integrator as RunLoop reports them: the counters since its start
struct StepFeed {
  double t = 0.0;
  long failures = 0;
  long realizations = 0;
  double end = 1e4;  // s, the next event
  bool steady = true;
  double radius = 1.13;  // 1/s, the diagnosis: 3 s steps at 0.98 of RK-Merson's limit
  int diagnoses = 0;

  // n steps of size h, each of `cost` realizations, a failed attempt before every
  // fail_every-th (0: none); the method after the last
  Method take(IntegratorSwitch& choice, int n, double h, long cost, int fail_every = 0) {
    const auto spectral_radius = [this] {
      ++diagnoses;
      return radius;
    };
    Method method = choice.getMethod();
    for (int i = 1; i <= n; ++i) {
      if (fail_every > 0 && i % fail_every == 0) {
        ++failures;
        realizations += cost;
      }
      t += h;
      realizations += cost;
      method = choice.afterStep({t, h, failures, realizations, end - t, steady}, spectral_radius);
    }
    return method;
  }
  // the caller starts the other integrator: its counters from zero
  void restartCounters() { failures = realizations = 0; }
};

TEST(IntegratorSwitch, GoesImplicitWhereTheExplicitStepIsHeldAtItsStabilityLimit) {
  IntegratorSwitch choice;
  StepFeed feed;
  EXPECT_EQ(feed.take(choice, IntegratorSwitch::kWindow - 1, 3.0, 4, 4), Method::kExplicit);
  EXPECT_EQ(feed.take(choice, 1, 3.0, 4), Method::kImplicit);
}

TEST(IntegratorSwitch, StaysExplicitWhileTheStepGrowsOrNoAttemptFails) {
  IntegratorSwitch growing;
  StepFeed feed;
  double h = 0.01;
  for (int i = 0; i < 40; ++i, h *= 1.1) {
    EXPECT_EQ(feed.take(growing, 1, h, 4, i % 3 == 0 ? 1 : 0), Method::kExplicit) << i;
  }
  IntegratorSwitch smooth;
  EXPECT_EQ(StepFeed().take(smooth, 100, 0.3, 4), Method::kExplicit);
}

TEST(IntegratorSwitch, StaysExplicitAtTheAccuracyLimitAndDiagnosesEverLessOften) {
  // the symptom without the cause: steps of 0.3 s on modes of 1.13 rad/s, |h omega| = 0.34
  IntegratorSwitch choice;
  StepFeed feed;
  EXPECT_EQ(feed.take(choice, 16, 0.3, 4, 4), Method::kExplicit);
  EXPECT_EQ(feed.diagnoses, 1);
  EXPECT_EQ(feed.take(choice, 16, 0.3, 4, 4), Method::kExplicit);  // waits 16 steps
  EXPECT_EQ(feed.diagnoses, 2);
  EXPECT_EQ(feed.take(choice, 31, 0.3, 4, 4), Method::kExplicit);  // then 32
  EXPECT_EQ(feed.diagnoses, 2);
  EXPECT_EQ(feed.take(choice, 1, 0.3, 4, 4), Method::kExplicit);
  EXPECT_EQ(feed.diagnoses, 3);
  // the vessel settles, the steps reach the limit: the next diagnosis (64 steps on) says so
  EXPECT_EQ(feed.take(choice, 63, 3.0, 4, 4), Method::kExplicit);
  EXPECT_EQ(feed.take(choice, 1, 3.0, 4, 4), Method::kImplicit);
  EXPECT_EQ(feed.diagnoses, 4);
}

TEST(IntegratorSwitch, StaysExplicitWhenALoadVariesWithTimeOrTheNextEventIsNear) {
  IntegratorSwitch waves;
  StepFeed varying;
  varying.steady = false;
  EXPECT_EQ(varying.take(waves, 100, 3.0, 4, 4), Method::kExplicit);
  IntegratorSwitch near;
  StepFeed short_segment;
  // fewer than kMinSpanSteps steps of 3 s left once the window is full
  short_segment.end = 3.0 * (IntegratorSwitch::kWindow + IntegratorSwitch::kMinSpanSteps - 1);
  // step by step: an implicit stretch would soon return over its budget
  for (int i = 1; 3.0 * i < short_segment.end; ++i) {
    EXPECT_EQ(short_segment.take(near, 1, 3.0, 4, i % 4 == 0 ? 1 : 0), Method::kExplicit) << i;
  }
}

TEST(IntegratorSwitch, CountsOnlyTheFailuresWithinTheWindowsSpan) {
  // a failed attempt before the window's first step, and kMinFailures - 1 within: no
  // symptom; one more within: the switch
  IntegratorSwitch choice;
  StepFeed feed;
  EXPECT_EQ(feed.take(choice, 1, 3.0, 4, 1), Method::kExplicit);
  EXPECT_EQ(feed.take(choice, 4, 3.0, 4), Method::kExplicit);
  for (int i = 0; i < IntegratorSwitch::kMinFailures - 1; ++i) {
    EXPECT_EQ(feed.take(choice, 1, 3.0, 4, 1), Method::kExplicit);
  }
  EXPECT_EQ(
      feed.take(choice, IntegratorSwitch::kWindow - 1 - 4 - (IntegratorSwitch::kMinFailures - 1),
                3.0, 4),
      Method::kExplicit);
  EXPECT_EQ(feed.diagnoses, 0);
  EXPECT_EQ(feed.take(choice, 1, 3.0, 4, 1), Method::kImplicit);
}

TEST(IntegratorSwitch, ReturnsToExplicitPastItsBudgetAndTriesAgainOnlyAfterARestart) {
  IntegratorSwitch choice;
  StepFeed feed;
  ASSERT_EQ(feed.take(choice, IntegratorSwitch::kWindow, 3.0, 4, 4), Method::kImplicit);
  feed.restartCounters();
  // the explicit rate over the window: 16 steps of 4 and 4 failed attempts of 4 over 15
  // intervals of 3 s (the first step's realizations precede the window's span)
  const double rate = (15 * 4 + 4 * 4) / 45.0;
  const double budget = IntegratorSwitch::kBudgetShare * rate * (feed.end - feed.t);
  // implicit steps of 0.1 s at 2 realizations: the excess grows by 2 - 0.1 rate a step
  const int within = static_cast<int>(budget / (2 - 0.1 * rate)) - 1;
  EXPECT_EQ(feed.take(choice, within, 0.1, 2), Method::kImplicit);
  EXPECT_EQ(feed.take(choice, 3, 0.1, 2), Method::kExplicit);
  feed.restartCounters();
  // no second trial in this segment, however clear the signature
  EXPECT_EQ(feed.take(choice, 100, 3.0, 4, 4), Method::kExplicit);
  // an event: explicit already, so no change of method, and a trial is allowed again
  EXPECT_FALSE(choice.restart());
  feed.restartCounters();
  EXPECT_EQ(feed.take(choice, IntegratorSwitch::kWindow, 3.0, 4, 4), Method::kImplicit);
  EXPECT_TRUE(choice.restart());
  EXPECT_EQ(choice.getMethod(), Method::kExplicit);
}

TEST(IntegratorSwitch, StaysImplicitWhileItsStepsAreCheaper) {
  IntegratorSwitch choice;
  StepFeed feed;
  ASSERT_EQ(feed.take(choice, IntegratorSwitch::kWindow, 3.0, 4, 4), Method::kImplicit);
  feed.restartCounters();
  EXPECT_EQ(feed.take(choice, 200, 30.0, 3), Method::kImplicit);
}

TEST(IntegratorSwitch, SpectralRadiusIsTheBargesHighestNaturalFrequency) {
  // without added mass, |lambda| = sqrt(C / M) for each underdamped mode, the damping
  // whatever it is: heave 1.40, roll 0.70, pitch 1.60 rad/s; surge, sway and yaw have
  // eigenvalues 0 and -b / M, far below
  const testing::BoxBarge box;
  VesselModel model = box.model();
  model.damping.linear[kHeave] = 2 * 0.05 * std::sqrt(box.C33() * box.mass());
  model.damping.linear[kPitch] = 2 * 0.05 * std::sqrt(box.C55() * box.Iyy());
  ShipSystem ship(model);
  const double pitch = std::sqrt(box.C55() / box.Iyy());
  const double radius = estimateSpectralRadius(ship.getSystem(), ship.makeState(box.equilibrium()),
                                               IntegratorSwitch::kRadiusIterations);
  EXPECT_NEAR(radius, pitch, 0.1 * pitch);
}

// the box barge lightly damped (5 % of critical in heave, roll and pitch), with two 50 t
// containers placed off the centre line at t = 5 s and t = 900 s (between, the barge settles)
VesselModel settlingBarge(const testing::BoxBarge& box, const std::vector<testing::Weight>& items) {
  VesselModel model = box.model();
  model.damping.linear[kHeave] = 2 * 0.05 * std::sqrt(box.C33() * box.mass());
  model.damping.linear[kRoll] = 2 * 0.05 * std::sqrt(box.C44() * box.Ixx());
  model.damping.linear[kPitch] = 2 * 0.05 * std::sqrt(box.C55() * box.Iyy());
  model.damping.linear[kSurge] = model.damping.linear[kSway] = 1e5;
  model.damping.linear[kYaw] = 1e8;
  std::vector<CargoItem> cargo;
  const double times[] = {5.0, 900.0};
  for (size_t i = 0; i < items.size(); ++i) {
    CargoItem item;
    item.name = "c" + std::to_string(i + 1);
    item.properties.mass = items[i].mass;
    item.properties.p_BG = items[i].p_B;
    item.properties.I_G_B = blockInertia(items[i].mass, Vector3(12.2, 2.44, 2.59));
    item.load = {times[i], 0.0};
    cargo.push_back(item);
  }
  model.cargo = std::make_shared<CargoPlan>(cargo, std::vector<BallastTank>{},
                                            std::vector<BallastTransfer>{});
  return model;
}

// two 50 t containers on deck (their centres of gravity in B)
std::vector<testing::Weight> twoContainers(const testing::BoxBarge& box) {
  const double kg = box.D + 2.59 / 2;
  return {{5e4, Vector3(30, 5, kg)}, {5e4, Vector3(-10, -2, kg)}};
}

// 1,800 s from the upright equilibrium without cargo
SimulationOptions settleOptions(const testing::BoxBarge& box, const std::string& integrator,
                                double output_interval) {
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.duration = 1800.0;
  options.output_interval = output_interval;
  options.integrator = integrator;
  return options;
}

SimulationResult settle(const testing::BoxBarge& box, const std::string& integrator,
                        double accuracy) {
  ShipSystem ship(settlingBarge(box, twoContainers(box)));
  SimulationOptions options = settleOptions(box, integrator, 1.0);
  options.accuracy = accuracy;
  return simulate(ship, options);
}

// the same model run with options' integrator and with "auto", each on a ship of its own
std::pair<SimulationResult, SimulationResult> runBoth(const VesselModel& model,
                                                      SimulationOptions options) {
  ShipSystem explicit_ship(model);
  SimulationResult explicit_only = simulate(explicit_ship, options);
  options.integrator = "auto";
  ShipSystem auto_ship(model);
  return {std::move(explicit_only), simulate(auto_ship, options)};
}

double largestDifference(const SimulationResult& a, const SimulationResult& b, int dof) {
  double largest = 0.0;
  for (size_t i = 0; i < std::min(a.rows.size(), b.rows.size()); ++i) {
    largest = std::max(largest, std::abs(a.rows[i].eta[dof] - b.rows[i].eta[dof]));
  }
  return largest;
}

TEST(IntegratorSwitch, SettlingBargeMovesAsWithRkMersonAndEndsAtTheExactEquilibrium) {
  const testing::BoxBarge box;
  const SimulationResult reference = settle(box, "rk_merson", 1e-10);
  const SimulationResult explicit_only = settle(box, "rk_merson", 1e-6);
  const SimulationResult automatic = settle(box, "auto", 1e-6);
  for (const SimulationResult* run : {&reference, &explicit_only, &automatic}) {
    ASSERT_EQ(run->stop_reason, StopReason::kCompleted) << run->stop_message;
    ASSERT_EQ(run->rows.size(), 1801u);
  }
  // implicit while settling after each placing, explicit again at the second one
  EXPECT_EQ(automatic.integrator_switches, 3);
  EXPECT_EQ(explicit_only.integrator_switches, 0);
  // the two settling spells at rest cost ROS2 a few dozen evaluations where RK-Merson
  // spends thousands (measured: 2,454 against 6,213 in all)
  EXPECT_LT(automatic.force_evaluations, 0.5 * explicit_only.force_evaluations);
  // both integrators keep the local error within the accuracy: the automatic run is as
  // close to the tight reference as RK-Merson's (within twice its error, and 1e-7 for the
  // components RK-Merson happens to get almost exact)
  for (int dof : {kHeave, kRoll, kPitch}) {
    const double rk_error = largestDifference(explicit_only, reference, dof);
    EXPECT_LE(largestDifference(automatic, reference, dof), 2 * rk_error + 1e-7) << dof;
  }
  // at rest with both items: the exact floating equilibrium, to 10 x the accuracy
  const testing::Attitude exact = testing::boxEquilibrium(box, twoContainers(box));
  EXPECT_NEAR(automatic.rows.back().eta[kRoll], exact.roll, 1e-5);
  EXPECT_NEAR(automatic.rows.back().eta[kPitch], exact.pitch, 1e-5);
}

TEST(IntegratorSwitch, HandsTheStateOverAtTheSwitch) {
  // the settling barge drifting ahead at u0 with no surge damping: no load has a component
  // along x_W but the damping's z_B force tilted by the trim (< 1e-3 of it), so G keeps
  // x_G = u0 t, which either method integrates exactly, and Bo follows within
  // |pitch| * KG < 2e-3 rad * 8 m (the trim after a 50 t item at 30 m: 9e-4 rad, at most
  // twice that while it swings). A method started from a stale or zeroed state at a switch
  // would lose metres.
  const testing::BoxBarge box;
  VesselModel model = settlingBarge(box, twoContainers(box));
  model.damping.linear[kSurge] = 0.0;
  const double u0 = 0.01;  // m/s
  SimulationOptions options = settleOptions(box, "auto", 10.0);
  options.initial_nu[kSurge] = u0;
  ShipSystem ship(model);
  const SimulationResult automatic = simulate(ship, options);
  ASSERT_EQ(automatic.stop_reason, StopReason::kCompleted) << automatic.stop_message;
  ASSERT_EQ(automatic.rows.size(), 181u);
  EXPECT_EQ(automatic.integrator_switches, 3);
  for (const OutputRow& row : automatic.rows) {
    ASSERT_NEAR(row.eta[kSurge], u0 * row.time, 2e-3 * 8.0) << row.time;
  }
}

TEST(IntegratorSwitch, AConstantHeelingMomentLetsItSettleImplicitlyAtTheWallSidedHeel) {
  // a heeling moment stepped on at 10 s and held: a clock-reading load that is constant from
  // then on (TimeFunction::isConstantOn), so the barge may settle with ROS2 at the heel of
  // Delta g sin(phi) (GM + BM tan^2(phi) / 2) = M (PHYSICS.md 4)
  const testing::BoxBarge box;
  const double moment = 2e6;  // N m
  VesselModel model = settlingBarge(box, {});
  model.loads.push_back(makeHeelingMoment(makeStep(10.0, moment)));
  const auto [explicit_only, automatic] = runBoth(model, settleOptions(box, "rk_merson", 10.0));
  ASSERT_EQ(automatic.stop_reason, StopReason::kCompleted) << automatic.stop_message;
  EXPECT_EQ(automatic.integrator_switches, 1);
  // measured: 1,064 against 5,612
  EXPECT_LT(automatic.force_evaluations, 0.3 * explicit_only.force_evaluations);
  const double weight = box.mass() * box.g;
  double phi = moment / (weight * box.GM_T());
  for (int i = 0; i < 50; ++i) {
    const double t = std::tan(phi);
    const double gz = std::sin(phi) * (box.GM_T() + 0.5 * box.BM_T() * t * t);
    const double dgz = std::cos(phi) * (box.GM_T() + 0.5 * box.BM_T() * t * t) +
                       std::sin(phi) * box.BM_T() * t / (std::cos(phi) * std::cos(phi));
    phi -= (weight * gz - moment) / (weight * dgz);
  }
  EXPECT_NEAR(automatic.rows.back().eta[kRoll], phi, 1e-5);
}

TEST(IntegratorSwitch, RecordEnergyRunsReachTheEndWithEitherMethod) {
  // record_energy: no interpolation, every step ends on an output time. Either method,
  // implicit to the last row, must not end the run one row early (CPodes once did); the
  // barge ends at the exact equilibrium as in the dense run
  const testing::BoxBarge box;
  const testing::Attitude exact = testing::boxEquilibrium(box, twoContainers(box));
  for (const std::string& integrator : std::vector<std::string>{"auto", "cpodes"}) {
    ShipSystem ship(settlingBarge(box, twoContainers(box)));
    SimulationOptions options = settleOptions(box, integrator, 60.0);
    options.record_energy = true;
    const SimulationResult run = simulate(ship, options);
    EXPECT_EQ(run.stop_reason, StopReason::kCompleted) << integrator << ": " << run.stop_message;
    ASSERT_EQ(run.rows.size(), 31u) << integrator;
    EXPECT_DOUBLE_EQ(run.rows.back().time, 1800.0) << integrator;
    EXPECT_NEAR(run.rows.back().eta[kRoll], exact.roll, 1e-5) << integrator;
    EXPECT_NEAR(run.rows.back().eta[kPitch], exact.pitch, 1e-5) << integrator;
    if (integrator == "auto") {
      EXPECT_EQ(run.integrator_switches, 3);
    }
  }
}

TEST(IntegratorSwitch, WavesKeepRkMersonStepForStep) {
  // regular head waves on the lightly damped barge: the load reads the clock, so "auto" is
  // RK-Merson throughout (merson_stepper.h, the method and step control of Simbody's
  // integrator, which takes the reference run)
  const testing::BoxBarge box;
  VesselModel model = settlingBarge(box, {});
  RegularWave wave;
  wave.amplitude = 0.1;
  wave.length = 150.0;
  wave.heading = kPi;
  auto field = std::make_shared<WaveField>(makeRegularWaveField(wave, kDeepWater, box.g, 20.0));
  model.loads.push_back(std::make_shared<FroudeKrylovLoad>(model.mesh, field, box.rho));
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.duration = 600.0;
  options.output_interval = 1.0;
  const auto [explicit_only, automatic] = runBoth(model, options);
  ASSERT_EQ(automatic.stop_reason, StopReason::kCompleted) << automatic.stop_message;
  EXPECT_EQ(automatic.integrator_switches, 0);
  // the method, the first step and the step control are Simbody's: the same steps, the
  // same evaluations but the one Simbody's initialization adds, and motions that differ by
  // rounding (measured: 1,414 steps each, 7,099 and 7,100 evaluations, 2.5e-12 m and rad)
  EXPECT_EQ(automatic.steps, explicit_only.steps);
  EXPECT_NEAR(automatic.force_evaluations, explicit_only.force_evaluations, 1);
  ASSERT_EQ(automatic.rows.size(), explicit_only.rows.size());
  double worst = 0.0;
  for (size_t i = 0; i < automatic.rows.size(); ++i) {
    worst = std::max(worst, (automatic.rows[i].eta - explicit_only.rows[i].eta).norm());
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(IntegratorSwitch, ControllersKeepRkMerson) {
  // a PI controller pumping ballast against the heel of a 100 t item placed at once 8 m to
  // port, sampled every 100 s (the barge settles in between): its samples change the pump
  // flows and the pumps move water, so "auto" stays with RK-Merson (restarted at each sample
  // from its last step, where Simbody's integrator goes on in place, hence not to the bit)
  const std::string controller = control_barge::piController("heel", 2.0, 0.05, 0.5, "", 100.0);
  const std::string cargo =
      "cargo:\n"
      "  - {name: heavy, mass: 100000.0, size: [6.0, 4.0, 3.0], centre_of_gravity: [0.0, 8.0, "
      "11.5], load: {time: 10.0, duration: 0.0}}\n";
  const std::string text = control_barge::bargeScenario("", controller, 600.0, 1.0, cargo);
  const std::string automatic_text = std::string(text).replace(text.find("accuracy: 1e-8}"), 15,
                                                               "accuracy: 1e-8, integrator: auto}");
  std::string reference_text = text;
  reference_text.replace(text.find("accuracy: 1e-8}"), 15, "accuracy: 1e-10}");
  const SimulationResult reference = control_barge::run(reference_text);
  const SimulationResult explicit_only = control_barge::run(text);
  const SimulationResult automatic = control_barge::run(automatic_text);
  ASSERT_EQ(automatic.stop_reason, StopReason::kCompleted) << automatic.stop_message;
  EXPECT_EQ(automatic.integrator_switches, 0);
  ASSERT_EQ(automatic.rows.size(), explicit_only.rows.size());
  ASSERT_EQ(reference.rows.size(), explicit_only.rows.size());
  // as close to the tight reference as RK-Merson's own run (within twice its error)
  for (int dof : {kHeave, kRoll, kPitch}) {
    const double rk_error = largestDifference(explicit_only, reference, dof);
    EXPECT_LE(largestDifference(automatic, reference, dof), 2 * rk_error + 1e-9) << dof;
  }
}

}  // namespace
}  // namespace shipmotion
