// ctest-labels: analytic
// A load on the boom of the ship's crane (src/simulation/crane_body.h, lift_system.h) against
// closed forms: the static heel and trim with the load's weight at the boom tip (the exact
// equilibrium of a wall-sided box, solved here) and the two coupled roll-pendulum frequencies of
// the linearised 2x2 eigenproblem.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"
#include "tests/support/box_equilibrium.h"

namespace shipmotion {
namespace {

using testing::Attitude;
using testing::BoxBarge;
using testing::boxEquilibrium;

constexpr double kLoadMass = 1.5e5;   // kg
constexpr double kStiffness = 5.0e7;  // N/m

ShipCrane deckCrane(double slew_deg_from, double slew_deg_to, double slew_start,
                    double slew_duration) {
  ShipCrane crane;
  crane.name = "deck_crane";
  crane.p_B_pedestal = Vector3(0.0, 7.0, 12.0);
  crane.boom_length = 25.0;
  crane.slew = makeRamp(slew_start, slew_duration, degToRad(slew_deg_from), degToRad(slew_deg_to));
  crane.luff = makeConstant(degToRad(45.0));
  crane.mass = 40000.0;
  crane.cog_fraction = 0.5;
  crane.blend_time = 5.0;
  crane.prepareMotion();
  return crane;
}

SuspendedLoad craneLoad(double start, double duration) {
  SuspendedLoad lift;
  lift.item = 0;
  lift.name = "module";
  lift.mass = kLoadMass;
  lift.crane = 0;
  lift.wire_length = makeConstant(12.0);
  lift.wire_stiffness = kStiffness;
  lift.wire_damping = std::sqrt(kStiffness * kLoadMass);  // half critical, axially
  lift.start = start;
  lift.duration = duration;
  lift.release = 1e6;  // not landed in these tests
  return lift;
}

// the added mass of scenarios/heavy_lift.yaml, about G (surge, sway, heave, roll, pitch, yaw)
const Vector6 kHeavyLiftAddedMass =
    (Vector6() << 5.0e5, 1.0e7, 1.0e7, 1.6e8, 6.4e9, 6.4e9).finished();

VesselModel craneBarge(const BoxBarge& box, const ShipCrane& crane, const SuspendedLoad& lift,
                       bool damped, const Vector6& added_mass_G = Vector6::Zero()) {
  VesselModel model = box.model(added_mass_G);
  if (damped) {  // near critical in heave, roll and pitch: the barge comes to rest
    model.damping.linear[kHeave] = std::sqrt(box.C33() * box.mass());
    model.damping.linear[kRoll] = 2.0 * std::sqrt(box.C44() * box.Ixx());
    model.damping.linear[kPitch] = std::sqrt(box.C55() * box.Iyy());
    model.damping.linear[kSurge] = model.damping.linear[kSway] = 1e6;
    model.damping.linear[kYaw] = 1e9;
  }
  CargoItem item;
  item.name = "module";
  item.properties.mass = kLoadMass;
  item.properties.p_BG = Vector3(0.0, 0.0, 12.0);
  item.properties.I_G_B = blockInertia(kLoadMass, Vector3(8.0, 5.0, 4.0));
  item.load = {lift.release, 0.0};
  model.cargo = std::make_shared<CargoPlan>(
      std::vector<CargoItem>{item}, std::vector<BallastTank>{}, std::vector<BallastTransfer>{});
  auto plan = std::make_shared<LiftPlan>();
  plan->cranes.push_back(crane);
  plan->lifts.push_back(lift);
  model.lifts = plan;
  return model;
}

// mean of roll and pitch over the rows in [from, to]
Attitude meanAttitude(const std::vector<OutputRow>& rows, double from, double to) {
  double roll = 0.0, pitch = 0.0;
  int n = 0;
  for (const OutputRow& row : rows) {
    if (row.time < from || row.time > to) continue;
    roll += row.eta[kRoll];
    pitch += row.eta[kPitch];
    ++n;
  }
  return {roll / n, pitch / n};
}

TEST(CraneLift, QuasiStaticHeelIsThatOfTheWeightAtTheBoomTip) {
  // boom to port (slew 90, luff 45): tip at (0, 24.68, 29.68) m in B; the hanging load acts
  // on the hull as its weight at the tip, wherever it swings, so the barge settles at the
  // equilibrium with a 150 t mass at the tip (and the crane's 40 t at its G), not at the
  // load's position. Heel about -8.8 deg (port down), within the wall-sided range.
  const BoxBarge box;
  const ShipCrane crane = deckCrane(90.0, 90.0, 0.0, 0.0);
  ShipSystem ship(craneBarge(box, crane, craneLoad(40.0, 60.0), true));
  const Attitude crane_only = boxEquilibrium(box, {{crane.mass, crane.calcCentreOfGravity(0.0)}});
  SimulationOptions options;
  options.initial_pose.R_WB =
      toEigen(rotationFromRollPitchYaw(crane_only.roll, crane_only.pitch, 0));
  options.initial_pose.p_WBo = Vector3(0.0, 0.0, -box.T);
  options.duration = 400.0;
  options.output_interval = 0.5;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const Attitude expected = boxEquilibrium(
      box, {{crane.mass, crane.calcCentreOfGravity(0.0)}, {kLoadMass, crane.calcTip(0.0)}});
  const Attitude measured = meanAttitude(result.rows, 300.0, 400.0);
  EXPECT_NEAR(radToDeg(measured.roll), radToDeg(expected.roll), 0.05);
  EXPECT_NEAR(radToDeg(measured.pitch), radToDeg(expected.pitch), 0.05);
  EXPECT_LT(expected.roll, degToRad(-5.0));  // the case is not trivial: port down
}

// 150 t hanging from t = 0; the boom slews 0 -> 90 deg over [60, 120] s (its kinks blended
// over 5 s, lift_plan_blend.h). Before: tip (17.68, 7, 29.68), the barge trims bow down and
// heels to port; after: tip (0, 24.68, 29.68), no trim from the load and a larger heel. Each
// settled mean against the exact equilibrium with the load's weight at the tip and the
// crane's 40 t at its G; the windows span several swing periods (7 s), so the small swing
// left by the start and the slew averages out: 0.05 deg as the quasi-static test.
void checkSlewThrough90Deg(const Vector6& added_mass_G,
                           const std::string& integrator = "rk_merson") {
  const BoxBarge box;
  const ShipCrane crane = deckCrane(0.0, 90.0, 60.0, 60.0);
  ShipSystem ship(craneBarge(box, crane, craneLoad(0.0, 0.0), true, added_mass_G));
  const auto expected = [&](double t) {
    return boxEquilibrium(
        box, {{crane.mass, crane.calcCentreOfGravity(t)}, {kLoadMass, crane.calcTip(t)}});
  };
  const Attitude before = expected(0.0), after = expected(300.0);
  SimulationOptions options;
  options.initial_pose.R_WB = toEigen(rotationFromRollPitchYaw(before.roll, before.pitch, 0));
  options.initial_pose.p_WBo =
      Vector3(0.0, 0.0, -(box.mass() + crane.mass + kLoadMass) / (box.rho * box.L * box.B));
  options.duration = 300.0;
  options.output_interval = 0.5;
  options.integrator = integrator;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const Attitude measured_before = meanAttitude(result.rows, 30.0, 58.0);
  const Attitude measured_after = meanAttitude(result.rows, 200.0, 300.0);
  EXPECT_NEAR(radToDeg(measured_before.roll), radToDeg(before.roll), 0.05);
  EXPECT_NEAR(radToDeg(measured_before.pitch), radToDeg(before.pitch), 0.05);
  EXPECT_NEAR(radToDeg(measured_after.roll), radToDeg(after.roll), 0.05);
  EXPECT_NEAR(radToDeg(measured_after.pitch), radToDeg(after.pitch), 0.05);
  // the case is not trivial: the slew changes heel by degrees and trim by a clear margin
  EXPECT_LT(after.roll - before.roll, degToRad(-3.0));
  EXPECT_GT(before.pitch - after.pitch, degToRad(0.08));
}

TEST(CraneLift, SlewingTheLoadedBoomThrough90DegMovesTheHeelAndTrimWithTheTip) {
  checkSlewThrough90Deg(Vector6::Zero());
}

TEST(CraneLift, SlewingUnderIntegratorAutoMovesTheHeelAndTrimWithTheTip) {
  // auto's own steppers hold the boom on its prescribed slew too (System::prescribeQ after
  // each step, as Simbody's integrators do)
  checkSlewThrough90Deg(Vector6::Zero(), "auto");
}

TEST(CraneLift, SlewingWithAddedMassSettlesAtTheSameEquilibria) {
  // the added mass changes no static equilibrium: the correction's composite holds the
  // crane's 40 t at its G now (forces/vessel_force.h), so its weight makes no spurious load
  // (it tilted the barge by about 0.1 deg and turned it slowly before)
  checkSlewThrough90Deg(kHeavyLiftAddedMass);
}

// Slewing moves the crane's 40 t across the deck; nothing outside pushes the barge sideways
// (gravity and buoyancy are vertical, no damping, no lines), so the horizontal momentum of the
// hull, its added mass and the crane is conserved from rest:
//   (M + A_ii) x_G,hull + m_c x_G,crane = const   (i = surge, sway; positions in W)
// The added-mass force needs the hull's acceleration, which the correction estimates from the
// loads and the crane's force m_c (g - a_r - 2 w x v_r) (forces/vessel_force.h): a wrong
// relative-motion term moves the hull by the wrong amount. Neglected: the heel's tilt of the
// body-frame added mass (cos of a roll below 2 deg: 6e-4) and the yaw the slew gives
// (0.05 deg), so 1 % of the crane's own shift is a wide bound.
TEST(CraneLift, SlewingConservesTheHorizontalMomentumWithTheAddedMass) {
  const BoxBarge box;
  const ShipCrane crane = deckCrane(0.0, 90.0, 10.0, 20.0);
  auto plan = std::make_shared<LiftPlan>();
  plan->cranes.push_back(crane);
  const Vector6 added_mass_G = (Vector6() << 5.0e6, 1.0e7, 0.0, 0.0, 0.0, 0.0).finished();
  VesselModel model = box.model(added_mass_G);
  model.lifts = plan;
  ShipSystem ship(model);
  SimulationOptions options;
  options.initial_pose.p_WBo =
      Vector3(0.0, 0.0, -(box.mass() + crane.mass) / (box.rho * box.L * box.B));
  options.duration = 60.0;
  options.output_interval = 0.5;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const auto momentumPosition = [&](const OutputRow& row) {
    const Matrix3 R_WB =
        toEigen(rotationFromRollPitchYaw(row.eta[kRoll], row.eta[kPitch], row.eta[kYaw]));
    const Vector3 hull_G = row.eta.head<3>() + R_WB * Vector3(0.0, 0.0, box.KG);
    const Vector3 crane_G = row.eta.head<3>() + R_WB * crane.calcCentreOfGravity(row.time);
    return Vector3((box.mass() + added_mass_G[kSurge]) * hull_G.x() + crane.mass * crane_G.x(),
                   (box.mass() + added_mass_G[kSway]) * hull_G.y() + crane.mass * crane_G.y(), 0.0);
  };
  // the crane's G moves 25 * 0.5 * cos 45 deg = 8.84 m aft and as far to port, in B
  const Vector3 shift = crane.calcCentreOfGravity(60.0) - crane.calcCentreOfGravity(0.0);
  ASSERT_GT(shift.y(), 8.0);
  ASSERT_LT(shift.x(), -8.0);
  // a hull that did not move would drift by the crane's whole m_c * shift: the bound is 1 % of it
  const Vector3 start = momentumPosition(result.rows.front());
  for (const OutputRow& row : result.rows) {
    const Vector3 drift = momentumPosition(row) - start;
    EXPECT_LT(std::abs(drift.x()), 0.01 * crane.mass * std::abs(shift.x())) << "t = " << row.time;
    EXPECT_LT(std::abs(drift.y()), 0.01 * crane.mass * shift.y()) << "t = " << row.time;
  }
}

// the linearised roll-pendulum system: the hull of mass M rolls about its G (inertia I,
// hydrostatic stiffness C = rho g V GM with V = (M + m) / rho and GM of the hull's own G),
// sways freely, and carries at the tip, h above G on the centreline, a load m on a wire of
// length l swinging at angle theta (transverse). With y_tip = y_G - h phi, T = m g:
//   M y_G'' = m g theta
//   m (y_G'' - h phi'' + l theta'') = -m g theta
//   I phi'' = -(C - m g h) phi - m g h theta
// Eliminating y_G: l theta'' - h phi'' + g (1 + m / M) theta = 0, and the frequencies solve
//   I l w^4 - [(C - m g h) l + I g (1 + mu) + m g h^2] w^2 + (C - m g h) g (1 + mu) = 0
// with the mode shape theta / phi = -w^2 h / (g (1 + mu) - w^2 l).
struct TwoModes {
  double omega[2];  // rad/s
  double theta_per_phi[2];
};
TwoModes rollPendulumModes(double M, double I, double C, double m, double h, double l, double g) {
  const double mu = m / M, Cr = C - m * g * h;
  const double a = I * l, b = -(Cr * l + I * g * (1 + mu) + m * g * h * h), c = Cr * g * (1 + mu);
  const double root = std::sqrt(b * b - 4 * a * c);
  TwoModes modes;
  const double w2[2] = {(-b - root) / (2 * a), (-b + root) / (2 * a)};
  for (int i = 0; i < 2; ++i) {
    modes.omega[i] = std::sqrt(w2[i]);
    modes.theta_per_phi[i] = -w2[i] * h / (g * (1 + mu) - w2[i] * l);
  }
  return modes;
}

class RollPendulumMode : public ::testing::TestWithParam<int> {};

TEST_P(RollPendulumMode, FrequencyIsTheEigenvalueOfTheCoupledSystem) {
  // a massless crane on the centreline with its tip over G: pedestal (-17.68, 0, 12),
  // slew 0, luff 45 -> tip at (0, 0, 29.68); the load hangs from t = 0 (instant hand-over).
  // No damping, no added mass. Started in one mode shape at 0.3 deg of roll, the roll
  // zero crossings give that mode's period; the linearisation error is of order phi^2 and
  // the wire's axial mode (18 rad/s) is decoupled at first order: 1 % is ample
  const int mode = GetParam();
  const BoxBarge box;
  ShipCrane crane = deckCrane(0.0, 0.0, 0.0, 0.0);
  crane.p_B_pedestal = Vector3(-25.0 * std::cos(kPi / 4), 0.0, 12.0);
  crane.mass = 0.0;
  SuspendedLoad lift = craneLoad(0.0, 0.0);
  lift.wire_damping = 0.0;
  const double g = box.g, M = box.mass(), m = kLoadMass;
  const double T1 = (M + m) / (box.rho * box.L * box.B);
  const double GM = T1 / 2 + box.B * box.B / (12 * T1) - box.KG;
  const double C = (M + m) * g * GM;
  const double h = crane.calcTip(0.0).z() - box.KG;
  const double l = 12.0 + m * g / kStiffness;
  const TwoModes modes = rollPendulumModes(M, box.Ixx(), C, m, h, l, g);
  const double phi0 = degToRad(0.3);
  lift.pick_offset = Vector3(0.0, l * std::sin(modes.theta_per_phi[mode] * phi0), 0.0);
  ShipSystem ship(craneBarge(box, crane, lift, false));
  SimulationOptions options;
  options.initial_pose.R_WB = toEigen(rotationFromRollPitchYaw(phi0, 0.0, 0.0));
  const Vector3 p_WG(0.0, 0.0, -T1 + box.KG);
  options.initial_pose.p_WBo = p_WG - options.initial_pose.R_WB * Vector3(0.0, 0.0, box.KG);
  const double period = 2 * kPi / modes.omega[mode];
  options.duration = 5.2 * period;
  options.output_interval = 0.02;
  options.accuracy = 1e-8;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  std::vector<double> crossings;
  for (size_t i = 1; i < result.rows.size(); ++i) {
    const double a = result.rows[i - 1].eta[kRoll], b = result.rows[i].eta[kRoll];
    if (a < 0.0 && b >= 0.0)
      crossings.push_back(result.rows[i - 1].time +
                          (result.rows[i].time - result.rows[i - 1].time) * (-a) / (b - a));
  }
  ASSERT_GE(crossings.size(), 4u);
  const double measured =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(measured, period, 0.01 * period)
      << "mode " << mode << ": omega = " << modes.omega[0] << ", " << modes.omega[1];
}

INSTANTIATE_TEST_SUITE_P(Modes, RollPendulumMode, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& instance) {
                           return instance.param == 0 ? std::string("LowerMode")
                                                      : std::string("UpperMode");
                         });

}  // namespace
}  // namespace shipmotion
