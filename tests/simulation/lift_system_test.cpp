// ctest-labels: analytic
// Suspended loads on the Simbody vessel (src/simulation/lift_system.h): the swing period of
// a load on a fixed hook, the static tension, a slack wire in free fall, the hand-over and
// the landing, against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

using testing::BoxBarge;

constexpr double kLoadMass = 1.5e5;   // kg
constexpr double kStiffness = 5.0e7;  // N/m

// the barge with a 150 t module to be lifted from a quay hook at (0, 30, 30) m in W and
// landed at (0, 0, 12) m in B at `release`
struct QuayLift {
  BoxBarge box;
  SuspendedLoad lift;
  double release = 60.0;

  QuayLift() {
    lift.item = 0;
    lift.name = "module";
    lift.mass = kLoadMass;
    lift.p_W_hook = Vector3(0.0, 30.0, 30.0);
    lift.wire_length = makeConstant(12.0);
    lift.wire_stiffness = kStiffness;
    lift.start = 5.0;
    lift.duration = 10.0;
  }

  VesselModel model() const {
    VesselModel model = box.model();
    CargoItem item;
    item.name = "module";
    item.properties.mass = kLoadMass;
    item.properties.p_BG = Vector3(0.0, 0.0, 12.0);
    item.properties.I_G_B = blockInertia(kLoadMass, Vector3(8.0, 5.0, 4.0));
    item.load = {release, 0.0};
    model.cargo = std::make_shared<CargoPlan>(
        std::vector<CargoItem>{item}, std::vector<BallastTank>{}, std::vector<BallastTransfer>{});
    auto plan = std::make_shared<LiftPlan>();
    SuspendedLoad l = lift;
    l.release = release;
    plan->lifts.push_back(l);
    model.lifts = plan;
    return model;
  }

  SimulationResult run(double duration, double output_interval, bool energy = false) const {
    ShipSystem ship(model());
    SimulationOptions options;
    options.initial_pose = box.equilibrium();
    options.duration = duration;
    options.output_interval = output_interval;
    options.accuracy = 1e-8;
    options.record_energy = energy;
    return simulate(ship, options);
  }
};

// times at which x crosses zero going up, by linear interpolation between rows
std::vector<double> upwardCrossings(const std::vector<OutputRow>& rows, double after) {
  std::vector<double> times;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (rows[i - 1].time < after) continue;
    const double a = rows[i - 1].wires[0].offsetX(), b = rows[i].wires[0].offsetX();
    if (a < 0.0 && b >= 0.0)
      times.push_back(rows[i - 1].time + (rows[i].time - rows[i - 1].time) * (-a) / (b - a));
  }
  return times;
}

TEST(LiftSystem, SwingPeriodOnAFixedHookIsThePendulumPeriod) {
  // picked up 0.1 m off the plumb line (0.48 deg), the load swings in the x-z plane with
  // T = 2 pi sqrt(l / g), l = 12 m + m g / k the stretched wire. The finite amplitude adds
  // theta^2 / 16 = 1e-5 and the axial mode (0.34 s) couples at second order in theta: far
  // below the 0.5 %
  QuayLift quay;
  quay.lift.pick_offset = Vector3(0.1, 0.0, 0.0);
  const SimulationResult result = quay.run(50.0, 0.02);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const std::vector<double> crossings = upwardCrossings(result.rows, quay.lift.end());
  ASSERT_GE(crossings.size(), 4u);
  const double measured =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double g = quay.box.g;
  const double l = 12.0 + kLoadMass * g / kStiffness;
  const double expected = 2 * kPi * std::sqrt(l / g);
  EXPECT_NEAR(measured, expected, 0.005 * expected);
  // the quay's hook puts nothing on the hull: the barge stays at rest
  EXPECT_NEAR(result.extremes.heel.value, 0.0, 1e-9);
}

TEST(LiftSystem, TensionAtRestIsTheWeightAfterHoisting) {
  // hoisted from 12 m to 10 m over [20, 30] s on a wire damped at half its axial critical
  // damping: at rest the tension is m g (within 1e-6 relative) and the load hangs m g / k
  // below the unstretched wire
  QuayLift quay;
  quay.lift.wire_length = makeRamp(20.0, 10.0, 12.0, 10.0);
  quay.lift.wire_damping = std::sqrt(kStiffness * kLoadMass);
  const SimulationResult result = quay.run(55.0, 0.5);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double weight = kLoadMass * quay.box.g;
  const OutputRow& last = result.rows.back();
  ASSERT_EQ(last.wires.size(), 1u);
  EXPECT_NEAR(last.wires[0].tension, weight, 1e-6 * weight);
  EXPECT_NEAR(last.wires[0].p_W_load.z(), 30.0 - 10.0 - weight / kStiffness, 1e-8);
  // during the hand-over the hoist takes in the static stretch m g / k at a constant rate
  // over 10 s with the load held: T = k s + c ds/dt, half the weight halfway through plus
  // the damping of that strain rate
  const double rate = weight / kStiffness / quay.lift.duration;
  for (const OutputRow& row : result.rows) {
    if (row.time == 10.0) {
      EXPECT_NEAR(row.wires[0].tension, 0.5 * weight + quay.lift.wire_damping * rate,
                  1e-6 * weight);
    }
    if (row.time < 5.0) {
      EXPECT_NEAR(row.wires[0].tension, 0.0, 1e-6);  // rounding of d - L, d ~ 12 m
    }
  }
}

TEST(LiftSystem, BlendedHoistTensionPeaksAtTheClosedFormOfItsAcceleration) {
  // hoisted 12 -> 10 m over [20, 30] s (dv = 0.2 m/s at each kink), the kinks blended over
  // w = 5 s: the load follows the wire with the acceleration dv K(t - t_k), whose peak is
  // a_max = 2 dv / w = 0.08 m/s^2 at the kink (lift_plan_blend.h), up at 20 s and down at
  // 30 s, so the tension peaks at m (g + a_max) and dips to m (g - a_max). The wire's own
  // dynamics add, at most, its damping of the strain rate, c (m / k) |a'|_max =
  // m a'_max sqrt(m / k) (413 N, c = sqrt(k m), a'_max = 2 pi dv / w^2), and the axial
  // inertia m a''_max / omega^2 (28 N): 0.05 m a_max = 600 N covers both. Unblended, the
  // kink is a velocity step that rings the axial mode at k dv / omega = 548 kN.
  QuayLift quay;
  quay.lift.wire_length = makeRamp(20.0, 10.0, 12.0, 10.0);
  quay.lift.wire_damping = std::sqrt(kStiffness * kLoadMass);
  quay.lift.blend_time = 5.0;
  quay.lift.prepareMotion();
  const SimulationResult result = quay.run(55.0, 0.01);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double g = quay.box.g, weight = kLoadMass * g;
  const double a_max = 2.0 * 0.2 / 5.0;
  double peak = 0.0, dip = HUGE_VAL;
  for (const OutputRow& row : result.rows) {
    if (row.time < 17.0) continue;  // after the hand-over's own small bounce (ends at 15 s)
    peak = std::max(peak, row.wires[0].tension);
    dip = std::min(dip, row.wires[0].tension);
  }
  const double tolerance = 0.05 * kLoadMass * a_max;
  EXPECT_NEAR(peak, kLoadMass * (g + a_max), tolerance);
  EXPECT_NEAR(dip, kLoadMass * (g - a_max), tolerance);
  // at rest after the hoist: the static tension, the load m g / k below the 10 m wire
  const OutputRow& last = result.rows.back();
  EXPECT_NEAR(last.wires[0].tension, weight, 1e-6 * weight);
  EXPECT_NEAR(last.wires[0].p_W_load.z(), 30.0 - 10.0 - weight / kStiffness, 1e-8);
}

TEST(LiftSystem, SlackWireCarriesNoForceAndTheLoadFallsFreely) {
  // at t = 30 s the hoist pays out 1 m at once: the wire goes slack and the load, at rest
  // before, falls as z = z0 - g t^2 / 2 until the wire is taut again after
  // sqrt(2 (1 m) / g) = 0.45 s
  QuayLift quay;
  quay.lift.wire_length = makeStep(30.0, 13.0, 12.0);
  const SimulationResult result = quay.run(31.0, 0.01);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double g = quay.box.g;
  const double z0 = 30.0 - 12.0 - kLoadMass * g / kStiffness;
  int slack_rows = 0;
  for (const OutputRow& row : result.rows) {
    if (row.time <= 30.0 + 1e-9 || row.time >= 30.4) continue;
    const double dt = row.time - 30.0;
    EXPECT_TRUE(row.wires[0].slack) << row.time;
    EXPECT_EQ(row.wires[0].tension, 0.0) << row.time;
    // integrator error at accuracy 1e-8 on a parabola: well below 1e-6 m
    EXPECT_NEAR(row.wires[0].p_W_load.z(), z0 - 0.5 * g * dt * dt, 1e-6) << row.time;
    ++slack_rows;
  }
  EXPECT_GE(slack_rows, 35);
}

TEST(LiftSystem, LandedLoadIsOnBoardAndTheWireSlack) {
  // landed at 20 s, the item is in its weld slot: the vessel's mass and G are those of the
  // lightship plus the item at (0, 0, 12), and the wire carries nothing
  QuayLift quay;
  quay.release = 20.0;
  const SimulationResult result = quay.run(22.0, 0.5);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double m0 = quay.box.mass();
  for (const OutputRow& row : result.rows) {
    if (row.time < 20.0) {
      EXPECT_EQ(row.items_on_board, 0);
      EXPECT_DOUBLE_EQ(row.mass.mass, m0);
    } else {
      EXPECT_EQ(row.items_on_board, 1);
      EXPECT_DOUBLE_EQ(row.mass.mass, m0 + kLoadMass);
      EXPECT_NEAR(row.mass.p_BG.z(), (m0 * quay.box.KG + kLoadMass * 12.0) / (m0 + kLoadMass),
                  1e-12);
      EXPECT_TRUE(row.wires[0].slack);
      EXPECT_EQ(row.wires[0].tension, 0.0);
    }
  }
}

TEST(LiftSystem, FreeSwingConservesEnergy) {
  // undamped wire, quay hook, barge at rest: the load's kinetic, gravity and wire energy
  // are conserved while it swings (free phase 15 .. 40 s). The swing energy is
  // m g l theta0^2 / 2 ~ 2 kJ for 0.2 m of side lead; the drift at accuracy 1e-8 must stay
  // below 1 % of it
  QuayLift quay;
  quay.lift.pick_offset = Vector3(0.2, 0.0, 0.0);
  const SimulationResult result = quay.run(40.0, 0.5, true);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double theta0 = 0.2 / 12.03;
  const double swing_energy = 0.5 * kLoadMass * quay.box.g * 12.03 * theta0 * theta0;
  double first = 0.0;
  bool have_first = false;
  for (const OutputRow& row : result.rows) {
    if (row.time < quay.lift.end()) continue;
    if (!have_first) {
      first = row.energy;
      have_first = true;
    }
    EXPECT_NEAR(row.energy, first, 0.01 * swing_energy) << row.time;
  }
}

}  // namespace
}  // namespace shipmotion
