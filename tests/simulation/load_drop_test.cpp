// ctest-labels: analytic
// A load drop (SuspendedLoad::load_drop: the wire breaks) against the closed form: the barge
// of box_barge.h holds a load on its crane to port, balanced by counter-ballast water to
// starboard, upright and at rest. When the wire breaks, the counter-ballast's moment is
// unopposed: a step moment on the roll oscillator (model B, PHYSICS.md section 3/4), whose
// undamped step response phi = phi_st (1 - cos w t) peaks at 2 phi_st, phi_st = M / C44 with
// C44 = rho g V GM of the condition without the load.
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

constexpr double kLoad = 20000.0;   // kg: a small moment keeps the roll linear (< 2 deg)
constexpr double kStiffness = 5e7;  // N/m
constexpr double kDrop = 5.0;       // s
constexpr double kBallastY = -8.0;  // m, the counter-ballast tank's centre to starboard

ShipCrane portCrane() {
  ShipCrane crane;
  crane.name = "deck_crane";
  crane.p_B_pedestal = Vector3(0.0, 7.0, 12.0);
  crane.boom_length = 25.0;
  crane.slew = makeConstant(degToRad(90.0));
  crane.luff = makeConstant(degToRad(45.0));
  crane.mass = 0.0;  // the moment is the load's alone
  crane.prepareMotion();
  return crane;
}

// the barge, the crane, the load hanging from t = 0 (instant hand-over) and dropped at kDrop;
// the counter-ballast water balances the load's moment at the tip: rho_w V |y_b| = m y_tip
VesselModel dropModel(const BoxBarge& box, double* ballast_mass) {
  VesselModel model = box.model();
  const ShipCrane crane = portCrane();
  SuspendedLoad lift;
  lift.item = 0;
  lift.name = "module";
  lift.mass = kLoad;
  lift.crane = 0;
  lift.wire_length = makeConstant(12.0);
  lift.wire_stiffness = kStiffness;
  lift.wire_damping = std::sqrt(kStiffness * kLoad);
  lift.start = 0.0;
  lift.duration = 0.0;
  lift.release = 1e6;
  lift.load_drop = kDrop;
  CargoItem item;  // never on board: landed and gone at once (as scenario_model builds it)
  item.name = "module";
  item.properties.mass = kLoad;
  item.properties.p_BG = Vector3(0.0, 0.0, 12.0);
  item.properties.I_G_B = blockInertia(kLoad, Vector3(2.0, 2.0, 2.0));
  item.load = {lift.release, 0.0};
  item.unload = HandOver{lift.release, 0.0};
  BallastTank tank;
  tank.name = "counter";
  tank.centre = Vector3(0.0, kBallastY, 2.0);
  tank.size = Vector3(10.0, 4.0, 4.0);
  *ballast_mass = kLoad * crane.calcTip(0.0).y() / -kBallastY;
  tank.initial_volume = *ballast_mass / tank.water_density;
  model.cargo = std::make_shared<CargoPlan>(
      std::vector<CargoItem>{item}, std::vector<BallastTank>{tank}, std::vector<BallastTransfer>{});
  auto plan = std::make_shared<LiftPlan>();
  plan->cranes.push_back(crane);
  plan->lifts.push_back(lift);
  model.lifts = plan;
  return model;
}

TEST(LoadDrop, PeakRollBackIsTwiceTheStaticHeelOfTheUnopposedCounterBallast) {
  const BoxBarge box;
  double ballast = 0.0;
  ShipSystem ship(dropModel(box, &ballast));
  // condition after the drop: lightship + ballast water (its G: the tank's upright level)
  const double M2 = box.mass() + ballast;
  const double fill = ballast / (1025.0 * 10.0 * 4.0);  // m of water in the tank
  const double KG2 = (box.mass() * box.KG + ballast * (0.0 + fill / 2)) / M2;
  const double T2 = M2 / (box.rho * box.L * box.B);
  const double GM2 = T2 / 2 + box.B * box.B / (12 * T2) - KG2;
  const double C44 = box.rho * box.g * (M2 / box.rho) * GM2;
  const double phi_st = ballast * box.g * -kBallastY / C44;  // starboard down: positive
  // start upright at rest, at the draft of the loaded condition (the load hangs at rest)
  SimulationOptions options;
  options.initial_pose.p_WBo = Vector3(0.0, 0.0, -(M2 + kLoad) / (box.rho * box.L * box.B));
  const double period = 2 * kPi * std::sqrt(box.Ixx() / C44);  // about 9 s
  options.duration = kDrop + 1.5 * period;
  options.output_interval = 0.01;
  options.accuracy = 1e-8;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  double before = 0.0, peak = 0.0;
  for (const OutputRow& row : result.rows) {
    if (row.time < kDrop) before = std::max(before, std::fabs(row.eta[kRoll]));
    if (row.time >= kDrop) peak = std::max(peak, row.eta[kRoll]);
  }
  EXPECT_LT(before, 1e-3 * phi_st);  // balanced: upright while the load hangs
  // 2 %, the tolerance: what separates the run from the linear oscillator is the
  // wall-sided term BM tan^2(phi) / (2 GM) ~ 1e-3 at 1.7 deg, the heave that the lost weight
  // starts (1 cm, coupled to roll at second order) and the inertia the tank water and the
  // crane add about G (which change the period, not the peak)
  EXPECT_NEAR(peak, 2 * phi_st, 0.02 * 2 * phi_st);
  EXPECT_GT(radToDeg(phi_st), 0.5);  // not trivial
}

}  // namespace
}  // namespace shipmotion
