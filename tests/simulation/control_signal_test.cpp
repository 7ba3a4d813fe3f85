// ctest-labels: unit
// Controller signals (src/simulation/control_signal.h): every column of timeseries.csv that
// a row, the cargo plan and the lift plan give, the lift columns included: the wire's tension
// of a load hanging at rest against m g, a crane's boom tip against the tip formula of
// PHYSICS.md section 5, and an unknown name refused with the names allowed.
#include "src/simulation/control_signal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "src/loading/lift_plan.h"
#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"
#include "src/simulation/simulator.h"

namespace shipmotion {
namespace {

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(ControlSignal, NamesCoverTheRowTheTanksTheItemsTheLiftsAndTheCranes) {
  SignalSources sources;
  sources.tanks = {"wing_port"};
  sources.items = {"box-1"};
  sources.lifts = {"module"};
  sources.cranes = {"deck_crane"};
  const std::vector<std::string> names = controlSignalNames(sources);
  for (const char* name :
       {"roll_deg", "ixx_kg_m2", "zg_m", "free_surface_correction_m", "items_on_board",
        "hook_load_N", "tank_wing_port_m3", "on_board_box_1", "module_wire_tension_N",
        "module_swing_deg", "module_offset_x_m", "module_offset_y_m", "module_wire_slack",
        "deck_crane_tip_x_m", "deck_crane_tip_y_m", "deck_crane_tip_z_m"})
    EXPECT_TRUE(has(names, name)) << name;
}

// a row and a lift plan made by hand: each column reads its own field, in its unit
TEST(ControlSignal, ReadsTheRowsFieldsAndTheLiftPlan) {
  OutputRow row;
  row.time = 2.0;
  row.mass.mass = 5.0e6;
  row.mass.p_BG = Vector3(1.0, -2.0, 6.5);
  row.mass.I_G_B = Vector3(1.0e9, 2.0e9, 3.0e9).asDiagonal();
  row.free_surface_correction = 0.125;
  row.items_on_board = 3;
  WireReading wire;
  wire.tension = 1.5e6;
  wire.swing = 0.1;
  wire.slack = false;
  wire.p_W_hook = Vector3(0.0, 30.0, 30.0);
  wire.p_W_load = Vector3(0.5, 29.0, 18.0);
  row.wires = {wire};
  LiftPlan lifts;
  SuspendedLoad load;
  load.name = "module";
  lifts.lifts = {load};
  ShipCrane crane;
  crane.name = "deck_crane";
  crane.p_B_pedestal = Vector3(0.0, 7.0, 12.0);
  crane.boom_length = 25.0;
  crane.slew = makeConstant(kPi / 2);
  crane.luff = makeConstant(kPi / 4);
  crane.prepareMotion();
  lifts.cranes = {crane};
  const auto read = [&](const char* name) { return readControlSignal(name, row, nullptr, &lifts); };
  EXPECT_EQ(read("zg_m"), 6.5);
  EXPECT_EQ(read("iyy_kg_m2"), 2.0e9);
  EXPECT_EQ(read("free_surface_correction_m"), 0.125);
  EXPECT_EQ(read("items_on_board"), 3.0);
  EXPECT_EQ(read("module_wire_tension_N"), 1.5e6);
  EXPECT_DOUBLE_EQ(read("module_swing_deg"), 0.1 * 180.0 / kPi);
  EXPECT_DOUBLE_EQ(read("module_offset_x_m"), 0.5);
  EXPECT_DOUBLE_EQ(read("module_offset_y_m"), -1.0);
  EXPECT_EQ(read("module_wire_slack"), 0.0);
  // tip = pedestal + L (cos luff cos slew, cos luff sin slew, sin luff)
  EXPECT_NEAR(read("deck_crane_tip_x_m"), 0.0, 1e-12);
  EXPECT_NEAR(read("deck_crane_tip_y_m"), 7.0 + 25.0 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(read("deck_crane_tip_z_m"), 12.0 + 25.0 * std::sqrt(0.5), 1e-12);
  EXPECT_THROW(read("module_wire_tension"), std::invalid_argument);
}

// a 150 t module on a quay crane's wire (hand-over 1-3 s, hanging until 8 s): a controller
// measuring the tension sees m g while the load hangs at rest; one measuring the deck crane's
// tip sees the tip formula
const char* kQuayLift = R"(name: quay-lift
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
cranes:
  - {name: deck_crane, pedestal: [0.0, 7.0, 12.0], boom_length: 25.0, slew_deg: 90.0, luff_deg: 45.0, mass: 0.0}
cargo:
  - name: module
    mass: 150000.0
    size: [8.0, 5.0, 4.0]
    centre_of_gravity: [0.0, 0.0, 12.0]
    lift: {crane: quay, hook: [0.0, 30.0, 30.0], wire_length: 12.0, wire_stiffness: 5.0e7, start: 1.0, duration: 2.0, release: 8.0}
controllers:
  - name: tension
    signal: module_wire_tension_N
    law: {type: pid, kp: 0.0}
    actuator: {type: moment, axis: roll, max_moment: 1.0}
    sample_period: 0.5
  - name: tip
    signal: deck_crane_tip_y_m
    law: {type: pid, kp: 0.0}
    actuator: {type: force, direction: [0.0, 1.0, 0.0], max_force: 1.0}
    sample_period: 0.5
simulation:
  duration: 8.0
  output_interval: 0.5
)";

TEST(ControlSignal, ControllersMeasureTheWireAndTheCraneTip) {
  const Scenario scenario = readScenarioFromString(kQuayLift, "quay_lift.yaml");
  ScenarioModel model = buildScenarioModel(scenario);
  ShipSystem ship(model.vessel);
  const SimulationResult result = simulate(ship, model.options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double weight = 150000.0 * 9.81;
  for (const OutputRow& row : result.rows) {
    ASSERT_EQ(row.control.size(), 8u);  // two controllers, four values each
    ASSERT_EQ(row.wires.size(), 1u);
    // rows fall on the samples, taken before the row: the law saw the row's wire
    EXPECT_DOUBLE_EQ(row.control[0], row.wires[0].tension) << "t = " << row.time;
    EXPECT_NEAR(row.control[4], 7.0 + 25.0 * std::sqrt(0.5), 1e-9) << "t = " << row.time;
    // hanging at rest from the end of the hand-over: m g (the wire's static stretch taken in)
    if (row.time >= 6.0 && row.time < 7.9) {  // landed at 8 s: the wire is slack
      EXPECT_NEAR(row.control[0], weight, 1e-3 * weight) << row.time;
    }
  }
}

TEST(ControlSignal, AnUnknownSignalListsTheLiftColumns) {
  std::string text = kQuayLift;
  text.replace(text.find("signal: module_wire_tension_N"), 29, "signal: module_tension_N");
  try {
    readScenarioFromString(text, "quay_lift.yaml");
    FAIL() << "accepted an unknown signal";
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("controllers[0].signal"), std::string::npos) << message;
    EXPECT_NE(message.find("module_wire_tension_N"), std::string::npos) << message;
    EXPECT_NE(message.find("deck_crane_tip_z_m"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace shipmotion
