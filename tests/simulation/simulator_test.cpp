// ctest-labels: analytic
// Dynamics of the box barge on Simbody against closed forms (PHYSICS.md section 4).
#include "src/simulation/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "tests/support/box_barge.h"
#include "tests/support/constant_load.h"

namespace shipmotion {
namespace {

using testing::ConstantLoad;

// mean period from upward zero crossings of x(t) - mean, linearly interpolated (accurate
// near the inflection at a crossing)
double measurePeriod(const std::vector<OutputRow>& rows, int dof, double mean) {
  std::vector<double> crossings;
  for (size_t i = 1; i < rows.size(); ++i) {
    const double a = rows[i - 1].eta[dof] - mean, b = rows[i].eta[dof] - mean;
    if (a < 0 && b >= 0) {
      crossings.push_back(rows[i - 1].time + (rows[i].time - rows[i - 1].time) * (-a) / (b - a));
    }
  }
  EXPECT_GE(crossings.size(), 3u);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

struct PeriodCase {
  int dof;
  bool with_added_mass;
};

// how ctest lists the parameter
void PrintTo(const PeriodCase& c, std::ostream* out) {
  *out << "dof " << c.dof << (c.with_added_mass ? " with" : " without") << " added mass";
}

class NaturalPeriodTest : public ::testing::TestWithParam<PeriodCase> {};

TEST_P(NaturalPeriodTest, MatchesTwoPiSqrtInertiaOverStiffness) {
  const testing::BoxBarge box;
  Vector6 added = Vector6::Zero();
  if (GetParam().with_added_mass) {
    added << 0.05 * box.mass(), box.mass(), box.mass(), 0.2 * box.Ixx(), box.Iyy(), box.Izz();
  }
  ShipSystem ship(box.model(added));
  const int dof = GetParam().dof;
  double inertia = 0, stiffness = 0;
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.accuracy = 1e-8;
  if (dof == kHeave) {
    inertia = box.mass() + added[kHeave];
    stiffness = box.C33();
    options.initial_pose.p_WBo.z() += 0.05;
  } else {
    const bool roll = dof == kRoll;
    inertia = roll ? box.Ixx() + added[kRoll] : box.Iyy() + added[kPitch];
    stiffness = roll ? box.C44() : box.C55();
    // rotate about G so that G stays where it is
    const double angle = degToRad(roll ? 0.5 : 0.05);
    const Matrix3 R = toEigen(rotationFromRollPitchYaw(roll ? angle : 0, roll ? 0 : angle, 0));
    const Vector3 p_WG = options.initial_pose.p_WBo + Vector3(0, 0, box.KG);
    options.initial_pose.R_WB = R;
    options.initial_pose.p_WBo = p_WG - R * Vector3(0, 0, box.KG);
  }
  const double expected = 2 * kPi * std::sqrt(inertia / stiffness);
  options.duration = 6.2 * expected;
  options.output_interval = expected / 200;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double mean = dof == kHeave ? -box.T : 0.0;
  EXPECT_NEAR(measurePeriod(result.rows, dof, mean), expected, 0.005 * expected);
}

INSTANTIATE_TEST_SUITE_P(BoxBarge, NaturalPeriodTest,
                         ::testing::Values(PeriodCase{kHeave, false}, PeriodCase{kHeave, true},
                                           PeriodCase{kRoll, false}, PeriodCase{kRoll, true},
                                           PeriodCase{kPitch, false}, PeriodCase{kPitch, true}),
                         [](const ::testing::TestParamInfo<PeriodCase>& instance) {
                           // e.g. HeaveWithAddedMass, RollWithoutAddedMass
                           const char* dof = instance.param.dof == kHeave  ? "Heave"
                                             : instance.param.dof == kRoll ? "Roll"
                                                                           : "Pitch";
                           return std::string(dof) + (instance.param.with_added_mass
                                                          ? "WithAddedMass"
                                                          : "WithoutAddedMass");
                         });

TEST(Simulator, HeavePeriodWithoutAddedMassIsThePhysicsReferenceValue) {
  // PHYSICS.md section 4 states 4.4857 s for the example box
  const testing::BoxBarge box;
  EXPECT_NEAR(2 * kPi * std::sqrt(box.mass() / box.C33()), 4.4857, 1e-4);
}

TEST(Simulator, RollDecayLogDecrementMatchesTheDampingRatio) {
  const testing::BoxBarge box;
  const double zeta = 0.05;
  const double A44 = 0.2 * box.Ixx();
  VesselModel model = box.model((Vector6() << 0, 0, 0, A44, 0, 0).finished());
  model.damping.linear[kRoll] = 2 * zeta * std::sqrt(box.C44() * (box.Ixx() + A44));
  ShipSystem ship(model);
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  const double angle = degToRad(2.0);
  const Matrix3 R = toEigen(rotationFromRollPitchYaw(angle, 0, 0));
  options.initial_pose.R_WB = R;
  options.initial_pose.p_WBo = Vector3(0, 0, box.KG - box.T) - R * Vector3(0, 0, box.KG);
  const double period = 2 * kPi * std::sqrt((box.Ixx() + A44) / box.C44());
  options.duration = 5 * period;
  options.output_interval = period / 400;
  options.accuracy = 1e-8;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  // peaks by a parabola through the three samples around each maximum
  std::vector<double> peaks;
  for (size_t i = 1; i + 1 < result.rows.size(); ++i) {
    const double a = result.rows[i - 1].eta[kRoll], b = result.rows[i].eta[kRoll],
                 c = result.rows[i + 1].eta[kRoll];
    if (b > a && b >= c && b > 0) peaks.push_back(b - 0.125 * (c - a) * (c - a) / (a - 2 * b + c));
  }
  ASSERT_GE(peaks.size(), 4u);
  const double delta = std::log(peaks[1] / peaks[3]) / 2;
  const double delta_exact = 2 * kPi * zeta / std::sqrt(1 - zeta * zeta);
  EXPECT_NEAR(delta, delta_exact, 0.02 * delta_exact);
  EXPECT_NEAR(delta / std::sqrt(4 * kPi * kPi + delta * delta), zeta, 0.02 * zeta);
}

TEST(Simulator, StepSwayForceAcceleratesTheVirtualMass) {
  // F through G with A about G: a_G = F / (m + A22) at t = 0+, no rotation
  const testing::BoxBarge box;
  const double A22 = 1.3 * box.mass();  // A22 > m on purpose
  const double force = 1.0e6;
  VesselModel model = box.model(
      (Vector6() << 0.05 * box.mass(), A22, box.mass(), 0.2 * box.Ixx(), box.Iyy(), box.Izz())
          .finished());
  Vector6 tau = Vector6::Zero();
  tau[kSway] = force;
  tau.tail<3>() = Vector3(0, 0, box.KG).cross(Vector3(0, force, 0));
  model.loads.push_back(std::make_shared<ConstantLoad>(tau));
  ShipSystem ship(model);
  SimTK::State state = ship.makeState(box.equilibrium());
  ship.getSystem().realize(state, SimTK::Stage::Acceleration);
  const SimTK::Vec3 a_WBo = ship.getHull().getBodyOriginAcceleration(state);
  const SimTK::Vec3 alpha = ship.getHull().getBodyAngularAcceleration(state);
  const double expected = force / (box.mass() + A22);
  EXPECT_NEAR(a_WBo[1], expected, 1e-6 * expected);
  EXPECT_NEAR(a_WBo[0], 0.0, 1e-9 * expected);
  EXPECT_NEAR(a_WBo[2], 0.0, 1e-9 * expected);
  EXPECT_NEAR(alpha.norm(), 0.0, 1e-9 * expected);
}

TEST(Simulator, MunkMomentTurnsTheHullBroadside) {
  // moving with u, v > 0 and no rotation: r' = -(A22 - A11) u v / (Izz + A66) (Fossen 2011,
  // eq. 6.47: the Munk moment), bow turning away from the velocity when A22 > A11
  const testing::BoxBarge box;
  const double A11 = 0.05 * box.mass(), A22 = box.mass(), A66 = 0.8 * box.Izz();
  ShipSystem ship(
      box.model((Vector6() << A11, A22, box.mass(), 0.2 * box.Ixx(), box.Iyy(), A66).finished()));
  const double u = 3.0, v = 0.5;
  const SimTK::State state =
      ship.makeState(box.equilibrium(), (Vector6() << u, v, 0, 0, 0, 0).finished());
  ship.getSystem().realize(state, SimTK::Stage::Acceleration);
  const double r_dot = ship.getHull().getBodyAngularAcceleration(state)[2];
  const double expected = -(A22 - A11) * u * v / (box.Izz() + A66);
  EXPECT_LT(r_dot, 0.0);
  EXPECT_NEAR(r_dot, expected, 1e-6 * std::abs(expected));
}

// worst |E(t) - E(0)| (J) of an undamped 5 deg roll over 10 periods, with added mass
double rollEnergyDrift(double accuracy, double* total_energy, double* exchanged_energy) {
  const testing::BoxBarge box;
  ShipSystem ship(box.model((Vector6() << 0.05 * box.mass(), box.mass(), box.mass(),
                             0.2 * box.Ixx(), box.Iyy(), box.Izz())
                                .finished()));
  SimulationOptions options;
  const Matrix3 R = toEigen(rotationFromRollPitchYaw(degToRad(5.0), 0, 0));
  options.initial_pose.R_WB = R;
  options.initial_pose.p_WBo = Vector3(0, 0, box.KG - box.T) - R * Vector3(0, 0, box.KG);
  const double period = 2 * kPi * std::sqrt(1.2 * box.Ixx() / box.C44());
  options.duration = 10 * period;
  options.output_interval = period / 20;
  options.accuracy = accuracy;
  options.record_energy = true;
  const SimulationResult result = simulate(ship, options);
  EXPECT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double e0 = result.rows.front().energy;
  double worst = 0;
  for (const auto& row : result.rows) worst = std::max(worst, std::abs(row.energy - e0));
  *total_energy = std::abs(e0);
  // the potential energy stored in the initial heel: what the motion exchanges
  *exchanged_energy = 0.5 * box.C44() * std::pow(degToRad(5.0), 2);
  return worst;
}

TEST(Simulator, UndampedRollConservesEnergyWithAddedMass) {
  // energy = rigid and added-mass kinetic energy + gravity and hydrostatic potential
  // (zero at the calm surface). At accuracy 1e-8 the drift is within 1e-6 of the total;
  // the drift is the integrator's (it falls with the accuracy), and at 1e-10 it is within
  // 1e-6 of the far smaller energy the roll exchanges.
  double total = 0, exchanged = 0;
  const double drift_8 = rollEnergyDrift(1e-8, &total, &exchanged);
  EXPECT_LT(drift_8, 1e-6 * total);
  const double drift_10 = rollEnergyDrift(1e-10, &total, &exchanged);
  EXPECT_LT(drift_10, 1e-6 * exchanged);
  EXPECT_LT(drift_10, 0.1 * drift_8);
}

// G far above the metacentre (GM = -4.8 m): no angle of loll, from 1 deg the hull rolls
// over and the run stops at 60 deg
testing::BoxBarge capsizingBarge() {
  testing::BoxBarge box;
  box.KG = 14.0;
  return box;
}
SimulationOptions capsizeOptions(const testing::BoxBarge& box) {
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.initial_pose.R_WB = toEigen(rotationFromRollPitchYaw(degToRad(1.0), 0, 0));
  options.duration = 200;
  options.output_interval = 0.5;
  options.capsize_heel = degToRad(60);
  return options;
}

TEST(Simulator, StopsCleanlyOnCapsize) {
  const testing::BoxBarge box = capsizingBarge();
  ShipSystem ship(box.model());
  const SimulationOptions options = capsizeOptions(box);
  const SimulationResult result = simulate(ship, options);
  EXPECT_EQ(result.stop_reason, StopReason::kCapsize);
  EXPECT_NE(result.stop_message.find("capsized"), std::string::npos);
  EXPECT_GT(result.rows.size(), 2u);
  EXPECT_LT(result.rows.back().time, options.duration);
}

// keep_rows false (timeseries.csv's runs, which take the rows from the observer): the
// first row, the last one observed and the stop row after it, from the same run as one
// that keeps them all, with the same count and extremes
TEST(Simulator, RowsNotKeptLeaveTheFirstTheLastObservedAndTheStopRow) {
  const testing::BoxBarge box = capsizingBarge();  // a stop row the observer is not shown
  ShipSystem ship(box.model());
  SimulationOptions options = capsizeOptions(box);
  std::vector<double> observed;
  options.observer = [&observed](const OutputRow& row) {
    observed.push_back(row.time);
    return true;
  };
  const SimulationResult all = simulate(ship, options);
  ASSERT_EQ(all.stop_reason, StopReason::kCapsize);
  ASSERT_GT(all.rows.size(), 10u);
  const std::vector<double> observed_all = observed;
  observed.clear();
  options.keep_rows = false;
  const SimulationResult lean = simulate(ship, options);
  ASSERT_EQ(lean.stop_reason, StopReason::kCapsize);
  EXPECT_EQ(observed, observed_all);
  EXPECT_EQ(lean.row_count, static_cast<long>(all.rows.size()));
  EXPECT_EQ(all.row_count, static_cast<long>(all.rows.size()));
  ASSERT_EQ(observed_all.size() + 1, all.rows.size());  // the stop row is not observed
  ASSERT_EQ(lean.rows.size(), 3u);
  const std::vector<const OutputRow*> expected = {&all.rows.front(), &all.rows[all.rows.size() - 2],
                                                  &all.rows.back()};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(lean.rows[i].time, expected[i]->time) << i;
    EXPECT_EQ(lean.rows[i].eta, expected[i]->eta) << i;
    EXPECT_EQ(lean.rows[i].GM_T, expected[i]->GM_T) << i;
  }
  EXPECT_EQ(lean.extremes.heel.value, all.extremes.heel.value);
  EXPECT_EQ(lean.extremes.draft.time, all.extremes.draft.time);
  // the smallest GM over the rows, as the rows themselves give it (the run's GM falls as
  // the hull heels: not the first row's)
  Extreme smallest{all.rows.front().GM_T, all.rows.front().time};
  for (const OutputRow& row : all.rows) {
    if (row.GM_T < smallest.value) smallest = {row.GM_T, row.time};
  }
  EXPECT_NE(smallest.time, all.rows.front().time);
  for (const SimulationResult* result : {&all, &lean}) {
    EXPECT_EQ(result->extremes.min_gm_t_fluid.value, smallest.value);
    EXPECT_EQ(result->extremes.min_gm_t_fluid.time, smallest.time);
  }
  // a run that completes keeps the first and the last rows
  options.capsize_heel = degToRad(89);
  options.duration = 5;
  const SimulationResult completed = simulate(ship, options);
  ASSERT_EQ(completed.stop_reason, StopReason::kCompleted);
  ASSERT_EQ(completed.rows.size(), 2u);
  EXPECT_EQ(completed.row_count, 11);
  EXPECT_EQ(completed.rows.back().time, 5.0);
}

TEST(Simulator, StopsCleanlyOnSinking) {
  // a hull heavier than its full displacement goes under
  testing::BoxBarge box;
  VesselModel model = box.model();
  model.lightship.mass = 1.2 * box.rho * box.L * box.B * box.D;
  ShipSystem ship(model);
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.duration = 100;
  options.output_interval = 0.5;
  const SimulationResult result = simulate(ship, options);
  EXPECT_EQ(result.stop_reason, StopReason::kSinking);
  EXPECT_NE(result.stop_message.find("sank"), std::string::npos);
}

// counts its own evaluations: the vessel force sums every load once per realization of the
// state derivatives (forces/vessel_force.cpp), so this is the number of force evaluations
class CountingLoad : public HullLoad {
 public:
  Vector6 calcLoad(const HullMotion&) const override {
    ++count_;
    return Vector6::Zero();
  }
  std::string name() const override { return "counting"; }
  long getCount() const { return count_; }

 private:
  mutable long count_ = 0;
};

TEST(Simulator, ForceEvaluationsCountEachEvaluationOnceOverTheRestarts) {
  // 20 items placed one by one: 20 events, each a restart of the integrator, whose
  // realization count runs on over restarts (Simbody resets only its step count). The run's
  // counter against an independent count of the force element's evaluations.
  const testing::BoxBarge box;
  VesselModel model = box.model();
  std::vector<CargoItem> items;
  for (int i = 0; i < 20; ++i) {
    CargoItem item;
    item.name = "c" + std::to_string(i);
    item.properties.mass = 1.0e4;
    item.properties.p_BG = Vector3(-40.0 + 4.0 * i, 2.0, 11.0);
    item.properties.I_G_B = blockInertia(1.0e4, Vector3(4.0, 2.0, 2.0));
    item.load = {1.0 + i, 0.0};
    items.push_back(item);
  }
  model.cargo = std::make_shared<CargoPlan>(items, std::vector<BallastTank>{},
                                            std::vector<BallastTransfer>{});
  const auto counter = std::make_shared<CountingLoad>();
  model.loads.push_back(counter);
  ShipSystem ship(model);
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.duration = 30.0;
  options.output_interval = 0.5;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  ASSERT_EQ(result.event_times.size(), 20u);
  // every evaluation counted once, whoever asked for it: the integrator's stages and the
  // driver's realization of each step's end (its knot for the rows and the stop checks),
  // which the integrator's next step then finds cached. Before, every restart added the
  // running total again, and then the count was the integrator's realizations alone.
  EXPECT_EQ(result.force_evaluations, counter->getCount());
  EXPECT_GT(result.force_evaluations, 4 * result.steps);  // RK-Merson: 5 per step
  // a second run of the same ship, with "auto"'s steppers, counts its own evaluations only
  const long before = counter->getCount();
  options.integrator = "auto";
  const SimulationResult second = simulate(ship, options);
  ASSERT_EQ(second.stop_reason, StopReason::kCompleted) << second.stop_message;
  EXPECT_EQ(second.force_evaluations, counter->getCount() - before);
  EXPECT_GT(second.force_evaluations, 4 * second.steps);
}

TEST(Simulator, RejectsBadOptions) {
  SimulationOptions options;
  options.integrator = "euler";
  EXPECT_THROW(validateSimulationOptions(options), std::invalid_argument);
  options = SimulationOptions();
  options.output_interval = -1;
  EXPECT_THROW(validateSimulationOptions(options), std::invalid_argument);
}

TEST(ShipSystem, RejectsBadMassProperties) {
  const testing::BoxBarge box;
  VesselModel model = box.model();
  model.lightship.mass = -1;
  EXPECT_THROW(ShipSystem ship(model), std::invalid_argument);
  model = box.model();
  model.lightship.I_G_B(0, 0) = -5;
  EXPECT_THROW(ShipSystem ship(model), std::invalid_argument);
  model = box.model();
  model.added_mass_Bo(0, 1) = 1e5;
  EXPECT_THROW(ShipSystem ship(model), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
