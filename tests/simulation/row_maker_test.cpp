// ctest-labels: unit
// The loading condition of the output rows (src/simulation/row_maker.h), which a row takes
// from the last one while the cargo plan holds still, against the plan's own functions at
// every time: across items placed and lifted at once, hand-overs and a ballast transfer, on
// each event and a hair either side of it, and with time going back.
#include "src/simulation/row_maker.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "src/simulation/crane_body.h"
#include "src/simulation/ship_system.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

CargoItem item(const std::string& name, double x, HandOver load, std::optional<HandOver> unload) {
  CargoItem item;
  item.name = name;
  item.properties.mass = 4.0e4;
  item.properties.p_BG = Vector3(x, 3.0, 11.0);
  item.properties.I_G_B = blockInertia(4.0e4, Vector3(12.0, 2.4, 2.6));
  item.load = load;
  item.unload = unload;
  return item;
}

TEST(RowMaker, TheLoadingOfEveryRowIsThePlansAtItsTime) {
  const testing::BoxBarge box;
  VesselModel model = box.model();
  const std::vector<CargoItem> items = {
      item("placed", -30.0, {10.0, 0.0}, HandOver{50.0, 0.0}),  // on and off at once
      item("craned", 0.0, {20.0, 10.0}, HandOver{40.0, 5.0}),   // by hand-overs
  };
  BallastTank port, starboard;
  port.name = "port";
  port.centre = Vector3(0.0, 7.0, 2.0);
  port.size = Vector3(10.0, 4.0, 4.0);
  port.initial_volume = 120.0;
  starboard = port;
  starboard.name = "starboard";
  starboard.centre.y() = -7.0;
  starboard.initial_volume = 40.0;
  BallastTransfer transfer;
  transfer.from = 0;
  transfer.to = 1;
  transfer.start = 25.0;
  transfer.volume = 30.0;
  transfer.flow_rate = 2.0;  // until 40 s
  model.cargo = std::make_shared<CargoPlan>(items, std::vector<BallastTank>{port, starboard},
                                            std::vector<BallastTransfer>{transfer});
  const CargoPlan& plan = *model.cargo;
  const ShipSystem ship(model);
  const RowMaker maker(ship, false);

  std::vector<double> times;
  for (double t = 0.0; t <= 60.0; t += 0.25) times.push_back(t);
  for (const double event : plan.getEventTimes(60.0)) {
    for (const double t : {event - 1e-9, event, event + 1e-9, event}) times.push_back(t);
  }
  times.push_back(12.0);  // back across the hand-over and the placement
  times.push_back(5.0);
  times.push_back(55.0);
  HullMotion motion;
  motion.p_WBo = box.equilibrium().p_WBo;
  for (const double t : times) {
    motion.time = t;
    const OutputRow row = maker.make(motion, nullptr);
    const MassProperties expected = plan.calcMassProperties(model.lightship, t);
    ASSERT_EQ(row.mass.mass, expected.mass) << t;
    ASSERT_EQ(row.mass.p_BG, expected.p_BG) << t;
    ASSERT_EQ(row.mass.I_G_B, expected.I_G_B) << t;
    ASSERT_EQ(row.free_surface_correction, plan.calcFreeSurfaceMoment(t) / expected.mass) << t;
    ASSERT_EQ(row.hook_load, plan.calcHookLoad(t, model.gravity)) << t;
    int on_board = 0;
    for (const CargoItem& it : plan.getItems()) on_board += CargoPlan::isAttached(it, t) ? 1 : 0;
    ASSERT_EQ(row.items_on_board, on_board) << t;
  }
  // the plan does change along these times (the check above is not of a constant)
  EXPECT_NE(plan.calcMassProperties(model.lightship, 15.0).mass,
            plan.calcMassProperties(model.lightship, 5.0).mass);
  EXPECT_NE(plan.calcMassProperties(model.lightship, 30.0).p_BG,
            plan.calcMassProperties(model.lightship, 27.0).p_BG);
}

TEST(RowMaker, ACranesMassFollowsItsBoomInEveryRow) {
  // a ship's crane slewing over the quiet plan: its G moves under the rows
  const testing::BoxBarge box;
  VesselModel model = box.model();
  model.cargo = std::make_shared<CargoPlan>();
  auto lifts = std::make_shared<LiftPlan>();
  ShipCrane crane;
  crane.name = "crane";
  crane.p_B_pedestal = Vector3(20.0, 6.0, 10.0);
  crane.boom_length = 25.0;
  crane.slew = makeRamp(5.0, 20.0, 0.0, 1.5);
  crane.luff = makeConstant(0.6);
  crane.mass = 8.0e4;
  crane.prepareMotion();
  lifts->cranes.push_back(crane);
  model.lifts = lifts;
  const ShipSystem ship(model);
  const RowMaker maker(ship, false);
  HullMotion motion;
  motion.p_WBo = box.equilibrium().p_WBo;
  for (double t = 0.0; t <= 30.0; t += 0.5) {
    motion.time = t;
    const OutputRow row = maker.make(motion, nullptr, nullptr, nullptr, kRowLoading);
    const MassProperties expected = addCraneMasses(*lifts, model.lightship, t);
    ASSERT_EQ(row.mass.p_BG, expected.p_BG) << t;
    ASSERT_EQ(row.mass.I_G_B, expected.I_G_B) << t;
  }
  EXPECT_NE(addCraneMasses(*lifts, model.lightship, 6.0).p_BG,
            addCraneMasses(*lifts, model.lightship, 12.0).p_BG);
}

}  // namespace
}  // namespace shipmotion
