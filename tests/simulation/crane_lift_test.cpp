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

namespace shipmotion {
namespace {

using testing::BoxBarge;

constexpr double kLoadMass = 1.5e5;   // kg
constexpr double kStiffness = 5.0e7;  // N/m

struct Weight {
  double mass;  // kg
  Vector3 p_B;  // m
};

// the exact floating equilibrium of the box with extra weights fixed in B, while the
// waterline cuts the four sides (PHYSICS.md section 4, generalised to heel and trim): with
// the water plane z = T + p x + r y in B, the box's immersed volume L B T has its centroid at
//   x_C = p L^2 / (12 T), y_C = r B^2 / (12 T), z_C = (T^2 + p^2 L^2 / 12 + r^2 B^2 / 12) / (2 T)
// and the equilibrium puts G on the plane's normal (-p, -r, 1) through C; roll = -atan(r),
// pitch = atan(p cos(roll)) (z_W in B = (-sin pitch, cos pitch sin roll, cos pitch cos roll)).
// Solved by Newton's method on (p, r) with a finite-difference Jacobian.
struct Attitude {
  double roll, pitch;  // rad
};
Attitude boxEquilibrium(const BoxBarge& box, const std::vector<Weight>& weights) {
  double mass = box.mass();
  Vector3 moment = mass * Vector3(0.0, 0.0, box.KG);
  for (const Weight& w : weights) {
    mass += w.mass;
    moment += w.mass * w.p_B;
  }
  const Vector3 G = moment / mass;
  const double T = mass / (box.rho * box.L * box.B);
  const auto residual = [&](double p, double r) {
    const Vector3 C(p * box.L * box.L / (12 * T), r * box.B * box.B / (12 * T),
                    (T * T + p * p * box.L * box.L / 12 + r * r * box.B * box.B / 12) / (2 * T));
    const Vector3 n(-p, -r, 1.0);
    const Vector3 c = (G - C).cross(n);
    return Eigen::Vector2d(c.x(), c.y());
  };
  Eigen::Vector2d x(0.0, 0.0);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d f = residual(x[0], x[1]);
    Eigen::Matrix2d J;
    const double h = 1e-7;
    J.col(0) = (residual(x[0] + h, x[1]) - f) / h;
    J.col(1) = (residual(x[0], x[1] + h) - f) / h;
    x -= J.lu().solve(f);
  }
  const double roll = -std::atan(x[1]);
  return {roll, std::atan(x[0] * std::cos(roll))};
}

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

VesselModel craneBarge(const BoxBarge& box, const ShipCrane& crane, const SuspendedLoad& lift,
                       bool damped) {
  VesselModel model = box.model();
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
