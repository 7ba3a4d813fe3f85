// ctest-labels: unit
#include "src/output/axis_range.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "src/output/motion_plots.h"

namespace shipmotion {
namespace {

// the spans of axis_range.h's table, written by hand
TEST(AxisRange, MinimumSpanFollowsTheUnitOfTheLabel) {
  EXPECT_DOUBLE_EQ(calcMinimumSpan("roll (deg)", 2.7), 0.01);
  EXPECT_DOUBLE_EQ(calcMinimumSpan("heave (m)", 0.3), 0.01);
  EXPECT_DOUBLE_EQ(calcMinimumSpan("draft (m)", 5.0), 0.01);
  // other units: 1 % of the largest |value|, at least 1 of the unit
  EXPECT_DOUBLE_EQ(calcMinimumSpan("tension (kN)", 1500.0), 15.0);
  EXPECT_DOUBLE_EQ(calcMinimumSpan("mass (t)", 9000.0), 90.0);
  EXPECT_DOUBLE_EQ(calcMinimumSpan("tension (kN)", 20.0), 1.0);
  EXPECT_DOUBLE_EQ(calcMinimumSpan("tension (kN)", 0.0), 1.0);
  // a label of two units: the smaller span (m before deg)
  EXPECT_DOUBLE_EQ(calcMinimumSpan("offset (m), yaw (deg)", 0.2), 0.01);
  // no unit: relative
  EXPECT_DOUBLE_EQ(calcMinimumSpan("count", 500.0), 5.0);
}

TEST(AxisRange, NarrowRangeIsWidenedAboutItsCentre) {
  // the uncontrolled pitch of anti_heeling.yaml: +-4e-5 deg of noise about 0
  const AxisRange pitch = widenToSpan(-4e-5, 4.2e-5, 0.1);
  EXPECT_NEAR(pitch.first, 1e-6 - 0.05, 1e-15);
  EXPECT_NEAR(pitch.second, 1e-6 + 0.05, 1e-15);
  // a flat series off zero stays centred on its value
  const AxisRange flat = widenToSpan(-1.55, -1.55, 0.1);
  EXPECT_DOUBLE_EQ(flat.first, -1.6);
  EXPECT_DOUBLE_EQ(flat.second, -1.5);
}

TEST(AxisRange, WideRangeIsKept) {
  const AxisRange roll = widenToSpan(-2.68, 0.02, 0.1);
  EXPECT_EQ(roll.first, -2.68);
  EXPECT_EQ(roll.second, 0.02);
  const AxisRange exact = widenToSpan(1.0, 1.01, 0.01);
  EXPECT_EQ(exact.first, 1.0);
  EXPECT_EQ(exact.second, 1.01);
}

TEST(AxisRange, MagnitudeIsTheLargestFiniteValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<PlotSeries> series = {{"a", {0, 1, 2}, {1.0, -3.0, nan}},
                                          {"b", {0, 1}, {2.0, std::log(0.0)}}};
  EXPECT_DOUBLE_EQ(calcMagnitude(series), 3.0);
  EXPECT_DOUBLE_EQ(calcMagnitude({}), 0.0);
}

// the page's data carries each plot's minimum span for the script's y-range
TEST(AxisRange, PlotSpecCarriesTheMinimumSpan) {
  PlotSeries flat{"pitch", {0.0, 1.0, 2.0}, {1e-5, -4e-5, 2e-5}};
  PlotSeries tension{"wire", {0.0, 1.0}, {1500.0, 1500.1}};
  const std::string html =
      renderReport("t",
                   {{"s",
                     {ReportPlot{"Pitch", "time (s)", "pitch (deg)", {flat}},
                      ReportPlot{"Tension", "time (s)", "tension (kN)", {tension}}}}},
                   {}, nullptr);
  EXPECT_NE(html.find("\"min_y_span\":0.01,"), std::string::npos);
  EXPECT_NE(html.find("\"min_y_span\":15.001,"), std::string::npos);
}

// with model A (clipped) the motion plot's fixed y-range: the simulation's range with 10 %
// margin, widened to the unit's span
TEST(AxisRange, MotionPlotWithModelAHasTheMinimumSpan) {
  const std::vector<double> time = {0.0, 1.0, 2.0, 3.0};
  const std::vector<MotionCurve> curves = {{"simulation (model C)", {0.0, 1e-5, -2e-5, 1e-5}},
                                           {"model A (paper)", {0.0, 1.0, 4.0, 9.0}, true}};
  const ReportPlot flat = makeMotionPlot("Pitch", "pitch (deg)", time, curves, 3.0, "");
  ASSERT_TRUE(flat.y_range);
  EXPECT_NEAR(flat.y_range->first, -0.5e-5 - 0.005, 1e-12);
  EXPECT_NEAR(flat.y_range->second, -0.5e-5 + 0.005, 1e-12);
  const std::vector<MotionCurve> rolling = {{"simulation (model C)", {0.0, -1.0, -2.0, -1.5}},
                                            {"model A (paper)", {0.0, -1.0, -4.0, -9.0}, true}};
  const ReportPlot roll = makeMotionPlot("Roll", "roll (deg)", time, rolling, 3.0, "");
  ASSERT_TRUE(roll.y_range);
  EXPECT_NEAR(roll.y_range->first, -2.2, 1e-12);
  EXPECT_NEAR(roll.y_range->second, 0.2, 1e-12);
}

}  // namespace
}  // namespace shipmotion
