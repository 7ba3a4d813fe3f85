// ctest-labels: unit
// Scenario -> model mapping against hand-computed values (PHYSICS.md section 4 box barge).
#include "src/scenario/scenario_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "forces/resistance_force.h"

#include "src/scenario/scenario_reader.h"
#include "src/scenario/yaml_input.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

// the box of PHYSICS.md section 4: L = 100, B = 20, D = 10, T = 5, KG = 6
const std::string kBox = R"(
name: box
vessel:
  hull: {type: box, length: 100.0, beam: 20.0, depth: 10.0}
  mass: 1.025e7
  centre_of_gravity: [0.0, 0.0, 6.0]
  radii_of_gyration: [7.0, 25.0, 25.0]
  added_mass: {sway: 1.0e7, roll: 1.6e8}
  damping:
    linear: {heave: 2.0e6}
    roll_damping_ratio: 0.05
simulation:
  duration: 10.0
)";

Scenario read(const std::string& text) { return readScenarioFromString(text, "box.yaml"); }

TEST(ScenarioModel, BoxBargeDraftAndHydrostatics) {
  const ScenarioModel model = buildScenarioModel(read(kBox));
  // V = m / rho = 10000 m^3, T = 5 m, GM_T = 3.1667 m (PHYSICS.md section 4)
  EXPECT_NEAR(model.options.initial_pose.p_WBo.z(), -5.0, 1e-9);
  EXPECT_NEAR(model.initial_table.volume, 10000.0, 1e-6);
  EXPECT_NEAR(model.initial_table.GM_T, 2.5 + 400.0 / 60.0 - 6.0, 1e-9);
  EXPECT_NEAR(model.initial_table.C44, 3.18416e8, 1e3);
  EXPECT_TRUE(model.options.initial_pose.R_WB.isApprox(Matrix3::Identity(), 1e-12));
  EXPECT_EQ(model.vessel.cargo, nullptr);
  EXPECT_NE(model.plan, nullptr);
}

TEST(ScenarioModel, AddedMassGivenAboutGIsShiftedToBo) {
  const ScenarioModel model = buildScenarioModel(read(kBox));
  const Matrix6& A = model.vessel.added_mass_Bo;
  // v_G = v_Bo + w x (0, 0, KG): the sway of G is v - KG p, so
  // 1/2 A22 (v - KG p)^2 + 1/2 A44 p^2 gives A_Bo(sway, roll) = -KG A22,
  // A_Bo(roll, roll) = A44 + KG^2 A22
  EXPECT_DOUBLE_EQ(A(kSway, kSway), 1.0e7);
  EXPECT_NEAR(A(kSway, kRoll), -6.0 * 1.0e7, 1e-3);
  EXPECT_NEAR(A(kRoll, kSway), -6.0 * 1.0e7, 1e-3);
  EXPECT_NEAR(A(kRoll, kRoll), 1.6e8 + 36.0 * 1.0e7, 1e-2);
  EXPECT_DOUBLE_EQ(A(kHeave, kHeave), 0.0);
}

TEST(ScenarioModel, RollDampingFromRatio) {
  const ScenarioModel model = buildScenarioModel(read(kBox));
  // b44 = 2 zeta sqrt(C44 (I_xx + A44)), I_xx = m k_xx^2, C44 = rho g V GM_T
  const double C44 = 1025.0 * 9.81 * 10000.0 * (2.5 + 400.0 / 60.0 - 6.0);
  const double I = 1.025e7 * 49.0 + 1.6e8;
  const double b44 = 2.0 * 0.05 * std::sqrt(C44 * I);
  EXPECT_NEAR(model.roll_damping_from_ratio, b44, 1e-6 * b44);
  EXPECT_NEAR(model.vessel.damping.linear[kRoll], b44, 1e-6 * b44);
  EXPECT_DOUBLE_EQ(model.vessel.damping.linear[kHeave], 2.0e6);
  EXPECT_TRUE(model.vessel.damping.p_BR.isApprox(Vector3(0.0, 0.0, 6.0)));
}

TEST(ScenarioModel, InitialOffsetIsARotationAboutG) {
  const ScenarioModel model = buildScenarioModel(
      read(kBox + "  initial_offset: {roll_deg: 5.0, pitch_deg: 1.0, heave_m: 0.1}\n"));
  const HullPose& pose = model.options.initial_pose;
  const Vector3 p_BG(0.0, 0.0, 6.0);
  const Vector3 p_WG = pose.p_WBo + pose.R_WB * p_BG;
  // G stays where the equilibrium put it (at height 1 m above the water), raised by 0.1 m
  EXPECT_NEAR(p_WG.x(), 0.0, 1e-12);
  EXPECT_NEAR(p_WG.y(), 0.0, 1e-12);
  EXPECT_NEAR(p_WG.z(), 1.0 + 0.1, 1e-9);
  EXPECT_TRUE(pose.R_WB.isApprox(rotationFromRollPitch(degToRad(5.0), degToRad(1.0)), 1e-12));
}

TEST(ScenarioModel, CargoOnBoardAtStartEntersTheEquilibrium) {
  // 100 t placed at t = 0 at y = 5 m on deck (kg 11 m); a second item handed over by a crane
  // from t = 0 carries no weight at t = 0
  const ScenarioModel model = buildScenarioModel(read(kBox + R"(cargo:
  - {name: a, mass: 1.0e5, size: [10.0, 2.0, 2.0], centre_of_gravity: [0.0, 5.0, 11.0],
     load: {time: 0.0}}
  - {name: b, mass: 1.0e5, size: [10.0, 2.0, 2.0], centre_of_gravity: [0.0, -5.0, 11.0],
     load: {time: 0.0, duration: 5.0}}
)"));
  const double m = 1.025e7 + 1.0e5;
  EXPECT_NEAR(model.initial_loading.mass, m, 1e-6);
  EXPECT_NEAR(model.initial_loading.p_BG.y(), 1.0e5 * 5.0 / m, 1e-12);
  // sinkage w / (rho A_wp); heel from the wall-sided formula, small: tan(phi) ~ w y / (D GM)
  const double T = m / (1025.0 * 2000.0);
  EXPECT_NEAR(model.initial_table.draft_mid, T, 1e-6);
  const double KG = (1.025e7 * 6.0 + 1.0e5 * 11.0) / m;
  const double GM = T / 2.0 + 400.0 / (12.0 * T) - KG;
  const double t = 1.0e5 * 5.0 / (m * GM);  // small-angle tan(phi); wall-sided adds O(t^3)
  EXPECT_NEAR(std::tan(-model.initial_table.heel), t, 1e-3 * t);
  // the start pose is that equilibrium
  EXPECT_NEAR(rollPitchYawFromRotation(toSimTKRotation(model.options.initial_pose.R_WB))[0],
              model.initial_table.heel, 1e-12);
  // all on board: both items
  EXPECT_NEAR(model.final_loading.mass, m + 1.0e5, 1e-6);
  EXPECT_DOUBLE_EQ(model.all_on_board_time, 5.0);
  // inertia of a block unless given: m (b^2 + c^2) / 12 about x
  EXPECT_NEAR(model.plan->getItems()[0].properties.I_G_B(0, 0), 1.0e5 * 8.0 / 12.0, 1e-6);
}

TEST(ScenarioModel, ShipCraneHookAboveTheItem) {
  const ScenarioModel model = buildScenarioModel(read(kBox + R"(cargo:
  - {name: a, mass: 1.0e5, size: [10.0, 2.0, 2.0], centre_of_gravity: [3.0, 5.0, 11.0],
     load: {time: 0.0, duration: 5.0}, ship_crane: true}
)"));
  const CargoItem& item = model.plan->getItems()[0];
  EXPECT_EQ(item.crane, CargoItem::Crane::kShip);
  EXPECT_TRUE(item.p_B_hook.isApprox(Vector3(3.0, 5.0, 11.0)));
  // the ship's crane keeps the weight on board: it is in the loading at t = 0
  EXPECT_NEAR(model.initial_loading.mass, 1.025e7 + 1.0e5, 1e-6);
}

TEST(ScenarioModel, LoadsBecomeElementsAndColumns) {
  const ScenarioModel model = buildScenarioModel(read(kBox + R"(loads:
  - {type: heeling_moment, value: {type: ramp, start: 0.0, duration: 2.0, to: 1.0e6}}
  - {type: force, value: 1000.0, direction: [0.0, 1.0, 0.0], point: [0.0, 0.0, 8.0]}
)"));
  // the two loads, then the calm-water resistance (surge_form_factor defaults to 0)
  ASSERT_EQ(model.vessel.loads.size(), 3u);
  EXPECT_EQ(model.vessel.loads[2]->name(), "resistance");
  ASSERT_EQ(model.load_channels.size(), 2u);
  EXPECT_EQ(model.load_channels[0].column, "heeling_moment_N_m");
  EXPECT_EQ(model.load_channels[1].column, "force_N");
  EXPECT_DOUBLE_EQ(model.load_channels[0].value->value(1.0), 5.0e5);
  HullMotion motion;
  motion.time = 1.0;
  EXPECT_NEAR(model.vessel.loads[0]->calcLoad(motion)[kRoll], 5.0e5, 1e-6);
  // 1000 N along y_B at 8 m above Bo: moment about x_B = -8 * 1000
  EXPECT_NEAR(model.vessel.loads[1]->calcLoad(motion)[kRoll], -8000.0, 1e-9);
}

TEST(ScenarioModel, BadCombinationsNameTheFileAndTheValue) {
  // a Wigley hull far too light for its lightship (the reader checks boxes only)
  std::string heavy = kBox;
  heavy.replace(heavy.find("{type: box, length: 100.0, beam: 20.0, depth: 10.0}"), 51,
                "{type: wigley, length: 50.0, beam: 5.0, draft: 2.0, depth: 3.0}");
  try {
    buildScenarioModel(read(heavy));
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("box.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("no floating equilibrium"), std::string::npos) << message;
    EXPECT_NE(message.find("1.025e+07"), std::string::npos) << message;
  }
  // negative GM with a damping ratio: KG 9.5 m gives GM_T = 2.5 + 6.667 - 9.5 < 0
  std::string tender = kBox;
  tender.replace(tender.find("[0.0, 0.0, 6.0]"), 15, "[0.0, 0.0, 9.5]");
  try {
    buildScenarioModel(read(tender));
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("box.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("roll_damping_ratio = 0.05"), std::string::npos) << message;
    EXPECT_NE(message.find("GM_T = -0.33"), std::string::npos) << message;
  }
}

// the resistance of an STL hull: the `length` key, else 0 (the waterline length of the
// current pose, from the mesh: forces/resistance_force.h)
TEST(ScenarioModel, AnStlHullsResistanceTakesItsLengthKeyOrTheMesh) {
  const auto stl = ::shipmotion::testing::testTempRoot() / "shipmotion_model_test_box.stl";
  writeStlAscii(makeBoxHull(100.0, 20.0, 10.0), stl.string());
  const auto lengthOf = [&](const std::string& hull) {
    std::string text = kBox;
    const std::string box = "{type: box, length: 100.0, beam: 20.0, depth: 10.0}";
    text.replace(text.find(box), box.size(), hull);
    const ScenarioModel model = buildScenarioModel(read(text));
    for (const auto& load : model.vessel.loads)
      if (const auto* r = dynamic_cast<const ResistanceLoad*>(load.get()))
        return r->getParameters().length;
    ADD_FAILURE() << "no resistance in " << hull;
    return -1.0;
  };
  EXPECT_EQ(lengthOf("{type: stl, file: " + stl.string() + "}"), 0.0);
  EXPECT_EQ(lengthOf("{type: stl, file: " + stl.string() + ", length: 97.5}"), 97.5);
  EXPECT_EQ(lengthOf("{type: box, length: 100.0, beam: 20.0, depth: 10.0}"), 100.0);
  std::filesystem::remove(stl);
}

}  // namespace
}  // namespace shipmotion
