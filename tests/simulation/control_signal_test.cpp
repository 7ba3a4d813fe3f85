// ctest-labels: unit
// Controller signals (src/simulation/control_signal.h): every column of timeseries.csv
// (src/simulation/timeseries_columns.h), the lift columns included: the wire's tension of a
// load hanging at rest against m g, a crane's boom tip against the tip formula of PHYSICS.md
// section 5, a load's value against its time function, a mooring line's tension against
// k (|anchor - fairlead| - L0) at the row's pose; an unknown name refused with the names
// allowed, a controller's column refused as an algebraic loop.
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

// the loads' values, the wave, the moorings and fenders, time_s and hanging_load_kg are
// signals too; the controllers' own columns are not
TEST(ControlSignal, NamesCoverEveryColumnButTheControllers) {
  SignalSources sources;
  sources.loads = {"heeling_moment_N_m", "tow_N"};
  sources.waves = true;
  sources.controllers = {"anti_heel"};
  sources.lifts = {"module"};
  sources.moorings = {"bow-line"};
  sources.fenders = {"f1"};
  const std::vector<std::string> names = controlSignalNames(sources);
  for (const char* name : {"time_s", "heeling_moment_N_m", "tow_N", "wave_elevation_m",
                           "hanging_load_kg", "bow_line_tension_N", "bow_line_slack", "f1_force_N"})
    EXPECT_TRUE(has(names, name)) << name;
  std::string why;
  for (const char* name :
       {"anti_heel_measured", "anti_heel_setpoint", "anti_heel_command", "anti_heel_saturated"}) {
    EXPECT_FALSE(has(names, name)) << name;
    EXPECT_TRUE(isControllerColumn(sources, name, &why)) << name;
    EXPECT_NE(why.find("algebraic loop"), std::string::npos) << why;
  }
  EXPECT_FALSE(isControllerColumn(sources, "roll_deg", &why));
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
  SignalSources names;
  names.lifts = {"module"};
  names.cranes = {"deck_crane"};
  ColumnReaders readers;
  readers.lifts = std::make_shared<LiftPlan>(lifts);
  const std::vector<TimeSeriesColumn> columns = makeTimeSeriesColumns(names, &readers);
  const auto read = [&](const char* name) { return findControlSignal(columns, name).value(row); };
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

// a step heeling moment of 3e5 N m at 2.25 s and a line (stiffness 1e5 N/m, L0 25 m) from the
// starboard deck edge to an anchor 30 m off: one controller measures the load's value, one
// the line's tension
const char* kMoored = R"(name: moored
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
loads:
  - {type: heeling_moment, value: {type: step, time: 2.25, value: 3.0e5}}
moorings:
  - {name: breast, fairlead: [0.0, -10.0, 8.0], anchor: [0.0, -40.0, 2.0], length: 25.0, stiffness: 1.0e5}
controllers:
  - name: moment
    signal: heeling_moment_N_m
    law: {type: pid, kp: 0.0}
    actuator: {type: moment, axis: roll, max_moment: 1.0}
    sample_period: 0.5
  - name: line
    signal: breast_tension_N
    law: {type: pid, kp: 0.0}
    actuator: {type: force, direction: [0.0, 1.0, 0.0], max_force: 1.0}
    sample_period: 0.5
simulation:
  duration: 8.0
  output_interval: 0.5
)";

TEST(ControlSignal, ControllersMeasureALoadsValueAndAMooringLinesTension) {
  const Scenario scenario = readScenarioFromString(kMoored, "moored.yaml");
  ScenarioModel model = buildScenarioModel(scenario);
  ShipSystem ship(model.vessel);
  const SimulationResult result = simulate(ship, model.options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const Vector3 p_B_fairlead(0.0, -10.0, 8.0), p_W_anchor(0.0, -40.0, 2.0);
  double lowest = HUGE_VAL, highest = 0.0;
  for (const OutputRow& row : result.rows) {
    ASSERT_EQ(row.control.size(), 8u);
    EXPECT_EQ(row.control[0], row.time < 2.25 ? 0.0 : 3.0e5) << "t = " << row.time;
    // the line's tension from the row's pose: T = k (|anchor - fairlead| - L0), taut
    const Matrix3 R_WB = toEigen(rotationFromRollPitchYaw(row.eta[3], row.eta[4], row.eta[5]));
    const Vector3 p_W_fairlead = row.eta.head<3>() + R_WB * p_B_fairlead;
    const double tension = 1.0e5 * ((p_W_anchor - p_W_fairlead).norm() - 25.0);
    ASSERT_GT(tension, 0.0);
    EXPECT_NEAR(row.control[4], tension, 1e-9 * tension) << "t = " << row.time;
    lowest = std::min(lowest, tension);
    highest = std::max(highest, tension);
  }
  EXPECT_GT(highest - lowest, 1e3);  // the barge moves: the tension is not a constant
}

// a sample fills only the parts of the row its signals read (RowPart): a signal of the
// hydrostatics or the loading, beside one of the motions only (roll_deg), sees the value of
// the full output row at that time
TEST(ControlSignal, SignalsOfTheHydrostaticsSeeTheFullRowsValues) {
  const struct {
    const char* signal;
    double OutputRow::*field;
  } cases[] = {{"draft_mid_m", &OutputRow::draft_mid},
               {"gm_t_m", &OutputRow::GM_T},
               {"displacement_m3", &OutputRow::submerged_volume}};
  for (const auto& c : cases) {
    std::string text = kMoored;
    text.replace(text.find("signal: heeling_moment_N_m"), 26, std::string("signal: ") + c.signal);
    text.replace(text.find("signal: breast_tension_N"), 24, "signal: roll_deg");
    const Scenario scenario = readScenarioFromString(text, "moored.yaml");
    ScenarioModel model = buildScenarioModel(scenario);
    ShipSystem ship(model.vessel);
    const SimulationResult result = simulate(ship, model.options);
    ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
    for (const OutputRow& row : result.rows) {
      ASSERT_GT(row.*c.field, 1.0) << c.signal;  // a draft of 5 m, GM 3 m, 1e4 m^3
      EXPECT_EQ(row.control[0], row.*c.field) << c.signal << " at t = " << row.time;
      EXPECT_EQ(row.control[4], radToDeg(row.eta[kRoll])) << "t = " << row.time;
    }
  }
  // and the mass of the loading, beside roll_deg
  std::string text = kMoored;
  text.replace(text.find("signal: heeling_moment_N_m"), 26, "signal: mass_kg");
  text.replace(text.find("signal: breast_tension_N"), 24, "signal: roll_deg");
  const Scenario scenario = readScenarioFromString(text, "moored.yaml");
  ScenarioModel model = buildScenarioModel(scenario);
  ShipSystem ship(model.vessel);
  const SimulationResult result = simulate(ship, model.options);
  for (const OutputRow& row : result.rows) EXPECT_EQ(row.control[0], 1.025e7) << row.time;
}

TEST(ControlSignal, AnUnknownSignalListsTheLoadAndMooringColumns) {
  std::string text = kMoored;
  text.replace(text.find("signal: breast_tension_N"), 24, "signal: breast_tension");
  try {
    readScenarioFromString(text, "moored.yaml");
    FAIL() << "accepted an unknown signal";
  } catch (const ScenarioError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("moored.yaml:", 0), 0u) << message;
    EXPECT_NE(message.find("controllers[1].signal"), std::string::npos) << message;
    EXPECT_NE(message.find("breast_tension_N"), std::string::npos) << message;
    EXPECT_NE(message.find("heeling_moment_N_m"), std::string::npos) << message;
  }
}

// reading another controller's command (or its own) at the sample where it is set
TEST(ControlSignal, AControllersColumnIsRefusedAsAnAlgebraicLoop) {
  for (const char* column : {"moment_command", "line_measured"}) {
    std::string text = kMoored;
    text.replace(text.find("signal: breast_tension_N"), 24, std::string("signal: ") + column);
    try {
      readScenarioFromString(text, "moored.yaml");
      FAIL() << "accepted " << column;
    } catch (const ScenarioError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind("moored.yaml:", 0), 0u) << message;
      EXPECT_NE(message.find("controllers[1].signal"), std::string::npos) << message;
      EXPECT_NE(message.find("algebraic loop"), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace shipmotion
