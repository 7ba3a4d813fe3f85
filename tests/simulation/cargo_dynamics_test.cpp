// ctest-labels: analytic
// Cargo coming on board and going off on the Simbody vessel, against the static loading
// formulas and the linear oscillator (PHYSICS.md section 4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

using testing::BoxBarge;

CargoItem deckItem(const std::string& name, double mass, const Vector3& p_BG, double load_time,
                   double duration = 0.0) {
  CargoItem item;
  item.name = name;
  item.properties.mass = mass;
  item.properties.p_BG = p_BG;
  item.properties.I_G_B = blockInertia(mass, Vector3(12.2, 2.44, 2.59));
  item.load = {load_time, duration};
  return item;
}

// heave, roll and pitch damped near critically so that the barge comes to rest quickly
VesselModel dampedBarge(const BoxBarge& box, std::shared_ptr<const CargoPlan> plan) {
  VesselModel model = box.model();
  model.damping.linear[kHeave] = 1.0 * std::sqrt(box.C33() * box.mass());
  model.damping.linear[kRoll] = 1.0 * std::sqrt(box.C44() * box.Ixx());
  model.damping.linear[kPitch] = 1.0 * std::sqrt(box.C55() * box.Iyy());
  model.damping.linear[kSurge] = model.damping.linear[kSway] = 1e5;
  model.damping.linear[kYaw] = 1e8;
  model.cargo = std::move(plan);
  return model;
}

SimulationOptions restOptions(const BoxBarge& box, double duration) {
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  options.duration = duration;
  options.output_interval = 1.0;
  options.accuracy = 1e-9;
  return options;
}

// exact wall-sided heel (PHYSICS.md 4) after adding w kg at (y, kg): solve
// BM'/2 t^3 + GM' t - w y / Delta' = 0 for t = tan(phi), by Newton in the test
struct StaticLoading {
  double heel;     // rad, magnitude
  double sinkage;  // m
};
StaticLoading wallSidedLoading(const BoxBarge& box, double w, double y, double kg) {
  const double delta = box.mass() + w;
  const double T1 = delta / (box.rho * box.L * box.B);
  const double KG1 = (box.mass() * box.KG + w * kg) / delta;
  const double BM1 = box.B * box.B / (12 * T1);
  const double GM1 = T1 / 2 + BM1 - KG1;
  const double lever = w * y / delta;
  double t = lever / GM1;
  for (int i = 0; i < 50; ++i)
    t -= (BM1 / 2 * t * t * t + GM1 * t - lever) / (1.5 * BM1 * t * t + GM1);
  return {std::atan(t), T1 - box.T};
}

class StaticHeelTest : public ::testing::TestWithParam<double> {};

TEST_P(StaticHeelTest, DeckCargoHeelsAndSinksAsTheWallSidedFormula) {
  const BoxBarge box;
  const double w = GetParam() * 1000.0, y = 5.0, kg = box.D + 2.59 / 2;
  auto plan =
      std::make_shared<CargoPlan>(std::vector<CargoItem>{deckItem("c", w, Vector3(0, y, kg), 5.0)},
                                  std::vector<BallastTank>{}, std::vector<BallastTransfer>{});
  ShipSystem ship(dampedBarge(box, plan));
  const SimulationResult result = simulate(ship, restOptions(box, 200));
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const OutputRow& last = result.rows.back();
  const StaticLoading expected = wallSidedLoading(box, w, y, kg);
  // port cargo heels to port: negative roll
  EXPECT_LT(last.eta[kRoll], 0.0);
  EXPECT_NEAR(-last.eta[kRoll], expected.heel, 0.005 * expected.heel);
  // the midship draft is read along z_B: for the wall-sided box it does not change with heel
  EXPECT_NEAR(last.draft_mid - box.T, expected.sinkage, 1e-4);
  EXPECT_NEAR(last.mass.mass, box.mass() + w, 1e-9 * box.mass());
}

INSTANTIATE_TEST_SUITE_P(Tonnes, StaticHeelTest, ::testing::Values(20.0, 50.0, 80.0),
                         [](const ::testing::TestParamInfo<double>& instance) {
                           return std::to_string(static_cast<int>(instance.param)) + "t";  // 20t
                         });

TEST(CargoDynamics, LoadingAtOnceOrOneByOneEndsInTheSameState) {
  const BoxBarge box;
  const auto items = [](double t1, double t2, double t3) {
    return std::vector<CargoItem>{deckItem("a", 2e4, Vector3(10, 5, 11.3), t1),
                                  deckItem("b", 5e4, Vector3(-20, -3, 11.3), t2),
                                  deckItem("c", 8e4, Vector3(30, 2, 11.3), t3)};
  };
  const auto run = [&](std::vector<CargoItem> list) {
    ShipSystem ship(
        dampedBarge(box, std::make_shared<CargoPlan>(std::move(list), std::vector<BallastTank>{},
                                                     std::vector<BallastTransfer>{})));
    return simulate(ship, restOptions(box, 250)).rows.back();
  };
  const OutputRow together = run(items(5, 5, 5));
  const OutputRow apart = run(items(5, 20, 40));
  for (const int dof : {kHeave, kRoll, kPitch}) {
    EXPECT_NEAR(together.eta[dof], apart.eta[dof], 1e-7) << "dof " << dof;
  }
}

TEST(CargoDynamics, LoadThenUnloadReturnsToTheInitialEquilibrium) {
  const BoxBarge box;
  CargoItem item = deckItem("c", 5e4, Vector3(15, 5, 11.3), 5.0, 10.0);
  item.unload = HandOver{120.0, 10.0};
  ShipSystem ship(dampedBarge(
      box, std::make_shared<CargoPlan>(std::vector<CargoItem>{item}, std::vector<BallastTank>{},
                                       std::vector<BallastTransfer>{})));
  const SimulationResult result = simulate(ship, restOptions(box, 330));
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const OutputRow& first = result.rows.front();
  const OutputRow& last = result.rows.back();
  EXPECT_GT(std::abs(result.rows[100].eta[kRoll]), 1e-3);  // it did heel while on board
  EXPECT_NEAR(last.eta[kRoll], first.eta[kRoll], 1e-6);
  EXPECT_NEAR(last.eta[kPitch], first.eta[kPitch], 1e-6);
  EXPECT_NEAR(last.draft_mid, first.draft_mid, 1e-6);
  EXPECT_EQ(last.items_on_board, 0);
}

// a 30 t item craned on from 2 to 6 s and taken off at 20 s, a 70 t item placed at 6 s, and
// 50 m^3 pumped into a fore peak holding 100 m^3 from 3 s at 5 m^3/s
std::shared_ptr<const CargoPlan> loadUnloadAndFill() {
  CargoItem a = deckItem("a", 3e4, Vector3(10, 5, 11.3), 2.0, 4.0);
  a.unload = HandOver{20.0, 0.0};
  CargoItem b = deckItem("b", 7e4, Vector3(-10, -5, 11.3), 6.0);
  BallastTank tank{"fore_peak", Vector3(45, 0, 2), Vector3(8, 16, 4), 100.0, 1025.0};
  return std::make_shared<CargoPlan>(
      std::vector<CargoItem>{a, b}, std::vector<BallastTank>{tank},
      std::vector<BallastTransfer>{BallastTransfer{-1, 0, 3.0, 50.0, 5.0}});
}

TEST(CargoDynamics, MassAccountingIsExactAtEveryRow) {
  const BoxBarge box;
  const auto plan = loadUnloadAndFill();
  ShipSystem ship(dampedBarge(box, plan));
  SimulationOptions options = restOptions(box, 30);
  options.output_interval = 0.5;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  for (const OutputRow& row : result.rows) {
    const double t = row.time;
    double expected = box.mass() + 1025.0 * (100.0 + std::clamp((t - 3.0) * 5.0, 0.0, 50.0));
    if (t >= 2.0 && t < 20.0) expected += 3e4;
    if (t >= 6.0) expected += 7e4;
    EXPECT_NEAR(row.mass.mass, expected, 1e-12 * expected) << "t = " << t;
    // the slots hold what the plan says, apart from the water not folded yet
    const double on_board = (t >= 2.0 && t < 20.0 ? 1 : 0) + (t >= 6.0 ? 1 : 0);
    EXPECT_EQ(row.items_on_board, on_board);
  }
}

TEST(CargoDynamics, InstantItemHeavesAtTheNewNaturalPeriodAndACraneRampOvershootsLess) {
  const BoxBarge box;
  const double w = 2e5, A33 = box.mass();
  const auto run = [&](double duration) {
    VesselModel model = box.model((Vector6() << 0, 0, A33, 0, 0, 0).finished());
    model.cargo = std::make_shared<CargoPlan>(
        std::vector<CargoItem>{deckItem("c", w, Vector3(0, 0, box.KG), 1.0, duration)},
        std::vector<BallastTank>{}, std::vector<BallastTransfer>{});
    ShipSystem ship(model);
    SimulationOptions options;
    options.initial_pose = box.equilibrium();
    options.duration = 60;
    options.output_interval = 0.01;
    options.accuracy = 1e-9;
    return simulate(ship, options);
  };
  const double period = 2 * kPi * std::sqrt((box.mass() + w + A33) / box.C33());
  const double sinkage = w * box.g / box.C33();
  const SimulationResult instant = run(0.0);
  ASSERT_EQ(instant.stop_reason, StopReason::kCompleted) << instant.stop_message;
  // period from the crossings of the new equilibrium
  std::vector<double> crossings;
  const double z_eq = -box.T - sinkage;
  double lowest = 0;
  for (size_t i = 1; i < instant.rows.size(); ++i) {
    const double a = instant.rows[i - 1].eta[kHeave] - z_eq, b = instant.rows[i].eta[kHeave] - z_eq;
    if (a > 0 && b <= 0) crossings.push_back(instant.rows[i - 1].time + 0.01 * a / (a - b));
    lowest = std::min(lowest, instant.rows[i].eta[kHeave] + box.T);
  }
  ASSERT_GE(crossings.size(), 4u);
  const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(measured, period, 0.005 * period);
  // undamped step: the overshoot doubles the static sinkage
  EXPECT_NEAR(-lowest, 2 * sinkage, 0.01 * sinkage);

  // a crane ramp over 3 natural periods: the response is the ramp formula of PHYSICS.md 4
  // (zeta = 0) with the item's mass on board from the start of the hand-over
  const double t_r = 3 * period;
  const SimulationResult crane = run(t_r);
  ASSERT_EQ(crane.stop_reason, StopReason::kCompleted) << crane.stop_message;
  const double omega = 2 * kPi / period;
  const auto Y = [&](double t) { return t - std::sin(omega * t) / omega; };
  double worst = 0, crane_lowest = 0;
  for (const OutputRow& row : crane.rows) {
    const double t = row.time - 1.0;
    if (t < 0) continue;
    const double expected = -(sinkage / t_r) * (Y(t) - (t > t_r ? Y(t - t_r) : 0.0));
    worst = std::max(worst, std::abs(row.eta[kHeave] + box.T - expected));
    crane_lowest = std::min(crane_lowest, row.eta[kHeave] + box.T);
  }
  EXPECT_LT(worst, 0.02 * sinkage);
  EXPECT_LT(-crane_lowest - sinkage, 0.2 * (-lowest - sinkage));
}

TEST(CargoDynamics, OffCentreCraneHandOverHeelsQuasiStaticallyWithTheSupportedWeight) {
  // an item of w kg at y = 6 m (port) handed over by the quay crane over t_r = 30 roll
  // periods: the hull carries s(t) w g at the item's G, s = (t - t0) / t_r, the hoist the
  // rest, upward at the item's G too. Quasi-statically the heel is the wall-sided heel of
  // s w at (y, kg) (PHYSICS.md 4). A slow ramp through the damped roll oscillator (zeta 0.5)
  // lags the static response by 2 zeta / omega_n (the ramp formula's asymptote
  // Y(t) = t - 2 zeta / omega_n), and its transient has decayed after 30 s.
  const BoxBarge box;
  const double w = 1.0e5, y = 6.0, kg = box.D + 1.3, t0 = 5.0;
  const double period = 2 * kPi * std::sqrt(box.Ixx() / box.C44());
  const double t_r = 30 * period;
  auto plan = std::make_shared<CargoPlan>(
      std::vector<CargoItem>{deckItem("c", w, Vector3(0, y, kg), t0, t_r)},
      std::vector<BallastTank>{}, std::vector<BallastTransfer>{});
  ShipSystem ship(dampedBarge(box, plan));
  SimulationOptions options = restOptions(box, t0 + t_r + 60.0);
  options.output_interval = period / 4;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double omega_n = 2 * kPi / period, zeta = 0.5;
  const double lag = 2 * zeta / omega_n;
  const double final_heel = wallSidedLoading(box, w, y, kg).heel;
  int checked = 0;
  for (const OutputRow& row : result.rows) {
    if (row.time < t0 + 30.0) continue;
    const double s = std::clamp((row.time - lag - t0) / t_r, 0.0, 1.0);
    const double expected = s > 0 ? wallSidedLoading(box, s * w, y, kg).heel : 0.0;
    // port cargo heels to port (negative roll). 1 % of the final heel: the lag formula is
    // that of the linear oscillator, and GM and the roll inertia change by < 1 % over the
    // ramp (the hoist holds the item's weight, not its mass)
    EXPECT_NEAR(-row.eta[kRoll], expected, 0.01 * final_heel) << "t = " << row.time;
    ++checked;
  }
  EXPECT_GT(checked, 100);
  // half way the heel is about half the final one, not the final one (which a hoist force
  // applied at Bo, with the item's whole weight at its G, would give at once)
  const double t_half = t0 + t_r / 2 + lag;
  for (const OutputRow& row : result.rows) {
    if (std::abs(row.time - t_half) < period / 8) {
      EXPECT_NEAR(-row.eta[kRoll], 0.5 * final_heel, 0.02 * final_heel);
    }
  }
}

// the box with two wing tanks (y = +7 port, y = -7 starboard) and a transfer of `moved`
// m^3 from port to starboard at 150 s, run to rest at 450 s
TEST(CargoDynamics, TheVesselForceWeighsEveryBodyOnTheHullAsSimbodysGravityWould) {
  // the hull and its cargo and ballast slots are left out of Simbody's gravity element, and
  // the vessel force applies the composite's weight at its centre (vessel_force.h): at every
  // loading condition that weight must be the sum of m g over those bodies at their own
  // centres, as Simbody's element would apply it (force and moment about Bo, in W), on a
  // hull heeled, trimmed and turned so that no term hides
  const BoxBarge box;
  const auto plan = loadUnloadAndFill();
  ShipSystem ship(dampedBarge(box, plan));
  HullPose pose;
  pose.R_WB = toEigen(rotationFromRollPitchYaw(0.2, -0.1, 0.7));
  pose.p_WBo = Vector3(3.0, -2.0, -5.0);
  for (const double t : {0.0, 4.0, 7.5, 25.0}) {
    SimTK::State state = ship.makeState(pose);
    state.setTime(t);
    state = ship.applyCargoPlan(state);
    ship.getSystem().realize(state, SimTK::Stage::Position);
    const SimTK::SimbodyMatterSubsystem& matter = ship.getMatter();
    SimTK::Vec3 force(0), moment(0);
    double mass = 0.0;
    const SimTK::Vec3 p_WBo = ship.getHull().getBodyOriginLocation(state);
    for (SimTK::MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i) {
      const SimTK::MobilizedBody& body = matter.getMobilizedBody(i);
      const SimTK::MassProperties& properties = body.getBodyMassProperties(state);
      const SimTK::Vec3 weight(0, 0, -properties.getMass() * box.g);
      const SimTK::Vec3 p_WG = body.findStationLocationInGround(state, properties.getMassCenter());
      force += weight;
      moment += (p_WG - p_WBo) % weight;
      mass += properties.getMass();
    }
    const HullMotion motion = ship.getMotion(state);
    const Vector6 tau_B = ship.getVesselForce().calcWeight(motion);
    const Vector3 f_W = motion.R_WB * tau_B.head<3>(), m_W = motion.R_WB * tau_B.tail<3>();
    const double scale = mass * box.g;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(f_W[k], force[k], 1e-12 * scale) << "t = " << t << ", force " << k;
      EXPECT_NEAR(m_W[k], moment[k], 1e-11 * scale * box.L) << "t = " << t << ", moment " << k;
    }
    EXPECT_GT(mass, box.mass()) << t;
  }
}

// the Simbody bodies on the hull (the hull, the items' slots, the ballast slot with every
// tank's water) carry the plan's composite: its mass, centre and whole inertia about Bo,
// products included, which the vessel force's added-mass correction takes as the rigid
// body's; two tanks off the centreline at different heights, one filling from the other
TEST(CargoDynamics, TheBodiesOnTheHullCarryThePlansCompositeMassProperties) {
  const BoxBarge box;
  const BallastTank fore{"fore_port", Vector3(30, 6, 2), Vector3(10, 4, 4), 100.0, 1025.0};
  const BallastTank aft{"aft_starboard", Vector3(-25, -7, 3), Vector3(8, 5, 3), 30.0, 1025.0};
  const auto plan = std::make_shared<CargoPlan>(
      std::vector<CargoItem>{deckItem("a", 5e4, Vector3(-20, 4, 11), 10.0, 5.0),
                             deckItem("b", 8e4, Vector3(15, -3, 12), 1e6, 5.0)},
      std::vector<BallastTank>{fore, aft},
      std::vector<BallastTransfer>{BallastTransfer{0, 1, 20.0, 40.0, 0.5}});
  const VesselModel model = dampedBarge(box, plan);
  ShipSystem ship(model);
  for (const double t : {0.0, 12.0, 50.0, 200.0}) {
    SimTK::State state = ship.makeState(HullPose());  // B on W: Ground's axes are the hull's
    state.setTime(t);
    state = ship.applyCargoPlan(state);
    ship.getSystem().realize(state, SimTK::Stage::Position);
    const SimTK::MassProperties bodies = ship.getMatter().calcSystemMassPropertiesInGround(state);
    const SimTK::MassProperties expected =
        toSimbodyMassProperties(plan->calcMassProperties(model.lightship, t));
    const double mass = expected.getMass();
    EXPECT_NEAR(bodies.getMass(), mass, 1e-12 * mass) << t;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(bodies.getMassCenter()[k], expected.getMassCenter()[k], 1e-12 * box.L) << t;
    }
    const SimTK::Mat33 I = bodies.calcInertia().toMat33();
    const SimTK::Mat33 I_expected = expected.calcInertia().toMat33();
    const double scale = I_expected(2, 2);  // the largest moment
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(I(i, j), I_expected(i, j), 1e-12 * scale) << t;
    }
  }
}

SimulationResult runWingTransfer(const BoxBarge& box, double fill_port, double fill_starboard,
                                 double moved, std::vector<CargoItem> items) {
  const Vector3 size(10, 4, 4);
  BallastTank port{"wing_port", Vector3(0, 7, 2), size, fill_port, 1025.0};
  BallastTank starboard{"wing_starboard", Vector3(0, -7, 2), size, fill_starboard, 1025.0};
  auto plan = std::make_shared<CargoPlan>(
      std::move(items), std::vector<BallastTank>{port, starboard},
      std::vector<BallastTransfer>{BallastTransfer{0, 1, 150, moved, 0.5}});
  VesselModel model = dampedBarge(box, plan);
  ShipSystem ship(model);
  SimulationOptions options = restOptions(box, 450);
  // start upright at the draft of the loaded condition; the damping brings it to rest
  const MassProperties loading = plan->calcMassProperties(model.lightship, 0);
  options.initial_pose.p_WBo = Vector3(0, 0, -loading.mass / (box.rho * box.L * box.B));
  return simulate(ship, options);
}

TEST(CargoDynamics, BallastTransferHeelsAsPredicted) {
  const BoxBarge box;
  const SimulationResult result = runWingTransfer(box, 120.0, 40.0, 40.0, {});
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  // small-angle heel tan(phi) = w y / (Delta GM) of the unequal fill (80 m^3 more to port,
  // lever 7 m), GM of the loaded condition with the water's centroids at half their levels
  const double water = 1025.0 * 160.0, delta = box.mass() + water;
  const double T1 = delta / (box.rho * box.L * box.B);
  const auto centroidHeight = [](double volume) { return volume / 40.0 / 2.0; };
  const double KG =
      (box.mass() * box.KG + 1025.0 * (120 * centroidHeight(120) + 40 * centroidHeight(40))) /
      delta;
  const double GM = T1 / 2 + box.B * box.B / (12 * T1) - KG;
  const double tan_before = 1025.0 * 80.0 * 7.0 / (delta * GM);
  const OutputRow& before = result.rows[140];
  const OutputRow& after = result.rows.back();
  // port-heavy: heel to port (negative roll)
  EXPECT_NEAR(std::tan(-before.eta[kRoll]), tan_before, 0.01 * tan_before);
  // after moving 40 m^3 the fill is equal (80/80): the change is the whole initial heel
  const double change = std::tan(-after.eta[kRoll]) - std::tan(-before.eta[kRoll]);
  EXPECT_NEAR(change, -tan_before, 0.01 * tan_before);
}

TEST(CargoDynamics, BallastTransferCountersTheHeelOfAnOffCentreItem) {
  // an item of w kg at y = +5 (port) heels the barge; pumping v = 5 w / (14 rho) m^3 from
  // the port to the starboard wing tank gives the opposite moment: upright again
  const BoxBarge box;
  const double w = 8e4;
  const double v = 5.0 * w / (14.0 * 1025.0);
  const SimulationResult result =
      runWingTransfer(box, 80.0, 80.0, v, {deckItem("c", w, Vector3(0, 5, box.D + 1.3), 5.0)});
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double heel_before = result.rows[140].eta[kRoll];
  EXPECT_LT(heel_before, -degToRad(0.1));
  EXPECT_LT(std::abs(result.rows.back().eta[kRoll]), 1e-6 * std::abs(heel_before) + 1e-12);
}

TEST(CargoDynamics, AttachingAndDetachingCreatesNoHorizontalDrift) {
  // no horizontal external force (buoyancy is vertical, no damping): the horizontal momentum
  // of the vessel is constant between events, and at an event it changes by exactly the
  // momentum the item brings or takes, m_n times the hull's velocity at the item's place
  // (the item moves with the hull). Checked on Simbody's own system momentum.
  const BoxBarge box;
  CargoItem a = deckItem("a", 6e4, Vector3(20, 6, 11.3), 3.0);
  a.unload = HandOver{9.0, 0.0};
  CargoItem b = deckItem("b", 4e4, Vector3(-30, -4, 11.3), 3.0);
  CargoItem c = deckItem("c", 5e4, Vector3(0, 8, 11.3), 5.0);
  VesselModel model = box.model();
  auto plan = std::make_shared<CargoPlan>(
      std::vector<CargoItem>{a, b, c}, std::vector<BallastTank>{}, std::vector<BallastTransfer>{});
  model.cargo = plan;
  ShipSystem ship(model);
  // start rolling and pitching so that the hull's points move horizontally at the events
  const SimTK::State start =
      ship.makeState(box.equilibrium(), (Vector6() << 0, 0, 0, 0.02, 0.005, 0).finished());
  SimTK::RungeKuttaMersonIntegrator integrator(ship.getSystem());
  integrator.setAccuracy(1e-10);
  integrator.initialize(start);
  const auto momentum = [&](const SimTK::State& state) {
    ship.getSystem().realize(state, SimTK::Stage::Velocity);
    const SimTK::Vec3 p = ship.getMatter().calcSystemMomentumAboutGroundOrigin(state)[1];
    return Vector3(p[0], p[1], p[2]);
  };
  const double scale = box.mass() * 0.02 * box.D;  // mass times the roll-induced speed
  Vector3 expected = momentum(integrator.getState());
  for (const double t_event : {3.0, 5.0, 9.0, 12.0}) {
    while (integrator.getTime() < t_event) integrator.stepTo(t_event, t_event);
    const SimTK::State& before = integrator.getState();
    EXPECT_LT((momentum(before) - expected).head<2>().norm(), 1e-9 * scale)
        << "before t = " << t_event;
    // the momentum the items attaching or detaching now carry
    for (const CargoItem& item : plan->getItems()) {
      const int change = (CargoPlan::isAttached(item, t_event) ? 1 : 0) -
                         (CargoPlan::isAttached(item, t_event - 1e-9) ? 1 : 0);
      if (change == 0) continue;
      const SimTK::Vec3 v_item =
          ship.getHull().findStationVelocityInGround(before, toSimTK(item.properties.p_BG));
      expected += change * item.properties.mass * toEigen(v_item);
    }
    integrator.initialize(ship.applyCargoPlan(before));
    EXPECT_LT((momentum(integrator.getState()) - expected).head<2>().norm(), 1e-9 * scale)
        << "after t = " << t_event;
    expected = momentum(integrator.getState());
  }
}

TEST(CargoDynamics, AtAnEventTheLoadsAreThoseOfTheBodiesBeforeIt) {
  // a step that ends at an event is taken on the bodies of before it, the event applied
  // after it: the accelerations there are the limit from before. Before, the hoist of an
  // item due then held up an item not yet in its slot (its weight m g acting upward alone,
  // a heave acceleration of m g / (M + A33) = 0.024 m/s^2 here), and the error test
  // failed on every step ending there until the steps were a millisecond long.
  const BoxBarge box;
  CargoItem shore = deckItem("shore", 5e4, Vector3(-30, 5, 11.3), 3.0, 2.0);
  shore.unload = HandOver{8.0, 2.0};  // leaves at 10 s
  CargoItem ship_crane = deckItem("ship", 4e4, Vector3(20, -4, 11.3), 4.0, 2.0);
  ship_crane.crane = CargoItem::Crane::kShip;
  ship_crane.p_B_hook = Vector3(10, -9, 12.0);
  ShipSystem ship(dampedBarge(
      box,
      std::make_shared<CargoPlan>(std::vector<CargoItem>{shore, ship_crane},
                                  std::vector<BallastTank>{}, std::vector<BallastTransfer>{})));
  const auto accelerations = [&](SimTK::State state, double t) {
    state.setTime(t);
    ship.getSystem().realize(state, SimTK::Stage::Acceleration);
    return state.getUDot();
  };
  const double scale = 5e4 * box.g / box.mass();  // m/s^2, the item's weight on the hull
  for (const double t_event : {3.0, 4.0, 10.0}) {
    SimTK::State state =
        ship.makeState(box.equilibrium(), (Vector6() << 0.1, 0, 0.02, 0.01, 0.004, 0).finished());
    state.setTime(t_event - 0.5);
    const SimTK::State before = ship.applyCargoPlan(state);  // the bodies up to the event
    const SimTK::Vector left = accelerations(before, t_event - 1e-9);
    const SimTK::Vector at = accelerations(before, t_event);
    for (int i = 0; i < left.size(); ++i) {
      EXPECT_NEAR(at[i], left[i], 1e-9 * scale) << "t = " << t_event << ", u " << i;
    }
  }
}

TEST(CargoDynamics, ASecondRunOnTheSameShipStartsFromTheCargoPlanAtTimeZero) {
  // the slots are reset to the plan at t = 0: a repeated run is the same run
  const BoxBarge box;
  auto plan = std::make_shared<CargoPlan>(
      std::vector<CargoItem>{deckItem("a", 5e4, Vector3(10, 5, 11.3), 2.0)},
      std::vector<BallastTank>{}, std::vector<BallastTransfer>{});
  ShipSystem ship(dampedBarge(box, plan));
  const SimulationOptions options = restOptions(box, 10);
  const SimulationResult first = simulate(ship, options);
  const SimulationResult second = simulate(ship, options);
  ASSERT_EQ(first.rows.size(), second.rows.size());
  EXPECT_EQ(second.rows.front().items_on_board, 0);
  EXPECT_DOUBLE_EQ(second.rows.front().mass.mass, box.mass());
  for (size_t i = 0; i < first.rows.size(); ++i) {
    EXPECT_EQ(first.rows[i].eta, second.rows[i].eta) << "row " << i;
  }
}

TEST(CargoDynamics, EventsAtAnOutputTimeAndAtTheSameTimeAreHandled) {
  const BoxBarge box;
  // two items at t = 2.0 (an output time), one more at 2.05 (between outputs)
  auto plan = std::make_shared<CargoPlan>(
      std::vector<CargoItem>{deckItem("a", 3e4, Vector3(0, 5, 11.3), 2.0),
                             deckItem("b", 3e4, Vector3(0, -5, 11.3), 2.0),
                             deckItem("c", 3e4, Vector3(5, 0, 11.3), 2.05)},
      std::vector<BallastTank>{}, std::vector<BallastTransfer>{});
  ShipSystem ship(dampedBarge(box, plan));
  SimulationOptions options = restOptions(box, 3);
  options.output_interval = 0.1;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  ASSERT_EQ(result.event_times.size(), 2u);
  ASSERT_EQ(result.rows.size(), 31u);
  EXPECT_NEAR(result.rows[20].time, 2.0, 1e-12);
  EXPECT_EQ(result.rows[19].items_on_board, 0);
  EXPECT_EQ(result.rows[20].items_on_board, 2);  // the row at the event shows it applied
  EXPECT_EQ(result.rows[21].items_on_board, 3);
  EXPECT_NEAR(result.rows[21].mass.mass, box.mass() + 9e4, 1e-9 * box.mass());
}

}  // namespace
}  // namespace shipmotion
