// ctest-labels: unit
#include "src/loading/cargo_plan.h"

#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "src/loading/pump_schedule.h"

namespace shipmotion {
namespace {

CargoItem container(const std::string& name, double mass, double load_time, double duration) {
  CargoItem item;
  item.name = name;
  item.properties.mass = mass;
  item.properties.p_BG = Vector3(10, 5, 11.3);
  item.properties.I_G_B = blockInertia(mass, Vector3(12.2, 2.44, 2.59));
  item.load = {load_time, duration};
  return item;
}

void expectInvalid(const std::function<void()>& make, const std::string& fragment) {
  try {
    make();
    FAIL() << "no error; expected one containing '" << fragment << "'";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

TEST(CargoPlan, SupportedFractionRampsOverTheHandOvers) {
  CargoItem item = container("c1", 5e4, 10, 20);
  item.unload = HandOver{100, 10};
  EXPECT_FALSE(CargoPlan::isAttached(item, 9.999));
  EXPECT_TRUE(CargoPlan::isAttached(item, 10));
  EXPECT_DOUBLE_EQ(CargoPlan::supportedFraction(item, 10), 0.0);
  EXPECT_DOUBLE_EQ(CargoPlan::supportedFraction(item, 15), 0.25);
  EXPECT_DOUBLE_EQ(CargoPlan::supportedFraction(item, 30), 1.0);
  EXPECT_DOUBLE_EQ(CargoPlan::supportedFraction(item, 104), 0.6);
  EXPECT_TRUE(CargoPlan::isAttached(item, 109.999));
  EXPECT_FALSE(CargoPlan::isAttached(item, 110));
}

TEST(CargoPlan, MassPropertiesAddItemsAndWater) {
  MassProperties lightship;
  lightship.mass = 1e7;
  lightship.p_BG = Vector3(0, 0, 6);
  lightship.I_G_B = Vector3(6.4e8, 6.25e9, 6.25e9).asDiagonal();
  BallastTank tank{"wing_p", Vector3(0, 8, 2), Vector3(10, 4, 4), 40.0, 1025.0};
  const CargoPlan plan({container("c1", 5e4, 10, 0)}, {tank}, {});
  const MassProperties before = plan.calcMassProperties(lightship, 5);
  const double water = 1025.0 * 40.0;
  EXPECT_DOUBLE_EQ(before.mass, 1e7 + water);
  // water level 1 m in a tank whose bottom is at z = 0: centroid at z = 0.5, y = 8
  EXPECT_NEAR(before.p_BG.y(), water * 8 / (1e7 + water), 1e-12);
  EXPECT_NEAR(before.p_BG.z(), (1e7 * 6 + water * 0.5) / (1e7 + water), 1e-12);
  const MassProperties after = plan.calcMassProperties(lightship, 10);
  EXPECT_DOUBLE_EQ(after.mass, 1e7 + water + 5e4);
}

TEST(CargoPlan, TransfersMoveWaterAtTheirRate) {
  BallastTank port{"port", Vector3(0, 8, 2), Vector3(10, 4, 4), 100.0, 1025.0};
  BallastTank starboard{"starboard", Vector3(0, -8, 2), Vector3(10, 4, 4), 0.0, 1025.0};
  const CargoPlan plan({}, {port, starboard}, {BallastTransfer{0, 1, 20, 60, 0.5}});
  EXPECT_DOUBLE_EQ(plan.getTankVolume(0, 20), 100);
  EXPECT_DOUBLE_EQ(plan.getTankVolume(0, 80), 70);
  EXPECT_DOUBLE_EQ(plan.getTankVolume(1, 80), 30);
  EXPECT_DOUBLE_EQ(plan.getTankVolume(1, 1000), 60);
  // free surface of both slack tanks: rho l b^3 / 12 each
  EXPECT_NEAR(plan.calcFreeSurfaceMoment(80), 2 * 1025.0 * 10 * 64 / 12.0, 1e-9);
  const std::vector<double> events = plan.getEventTimes(1000);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_DOUBLE_EQ(events[1], 140);
}

TEST(CargoPlan, ChangesWhileAHandOverATransferOrAPumpRuns) {
  CargoItem item = container("c1", 5e4, 10, 20);
  item.unload = HandOver{100, 10};
  const CargoItem placed = container("c2", 5e4, 50, 0);  // at once: a jump, an event
  BallastTank port{"p", Vector3(0, 8, 2), Vector3(10, 4, 4), 100.0, 1025.0};
  BallastTank starboard{"s", Vector3(0, -8, 2), Vector3(10, 4, 4), 0.0, 1025.0};
  CargoPlan plan({item, placed}, {port, starboard}, {BallastTransfer{0, 1, 200, 60, 0.5}});
  EXPECT_FALSE(plan.changesBetween(0, 10));  // the load hand-over starts at 10
  EXPECT_TRUE(plan.changesBetween(0, 10.5));
  EXPECT_TRUE(plan.changesBetween(29, 31));
  EXPECT_FALSE(plan.changesBetween(30, 100));   // between the hand-overs, over c2's placing
  EXPECT_TRUE(plan.changesBetween(109, 200));   // the unload hand-over ends at 110
  EXPECT_FALSE(plan.changesBetween(110, 200));  // the transfer starts at 200
  EXPECT_TRUE(plan.changesBetween(319, 400));   // and ends at 320
  EXPECT_FALSE(plan.changesBetween(320, 1e4));
  plan.setPumpSchedule(std::make_shared<PumpSchedule>());  // flows set by controllers
  EXPECT_TRUE(plan.changesBetween(320, 1e4));
}

TEST(CargoPlan, RejectsBadPlans) {
  expectInvalid([] { CargoPlan({container("c1", 0, 10, 0)}, {}, {}); }, "mass 0");
  expectInvalid(
      [] {
        CargoPlan({container("c1", 1e4, 10, 0), container("c1", 1e4, 20, 0)}, {}, {});
      },
      "used twice");
  expectInvalid([] { CargoPlan({container("c1", 1e4, 10, -1)}, {}, {}); }, "duration -1");
  expectInvalid(
      [] {
        CargoItem item = container("c1", 1e4, 10, 5);
        item.unload = HandOver{12, 0};
        CargoPlan({item}, {}, {});
      },
      "before the end of its load");
  BallastTank tank{"port", Vector3(0, 8, 2), Vector3(10, 4, 4), 100.0, 1025.0};
  expectInvalid(
      [&] {
        CargoPlan({}, {tank}, {BallastTransfer{0, -1, 0, 150, 1}});
      },
      "outside [0, 160]");
  expectInvalid(
      [&] {
        CargoPlan({}, {tank}, {BallastTransfer{-1, 0, 0, 100, 1}});
      },
      "outside [0, 160]");
  expectInvalid([&] { CargoPlan({}, {tank}, {BallastTransfer{-1, 0, 0, 10, 0}}); }, "flow rate 0");
}

}  // namespace
}  // namespace shipmotion
