// ctest-labels: unit
#include "src/output/report_format.h"

#include <gtest/gtest.h>

#include <limits>

namespace shipmotion {
namespace {

// expected strings written by hand from the rules in report_format.h
TEST(ReportFormat, LengthsHaveThreeDecimals) {
  EXPECT_EQ(formatLength(5.043902439), "5.044");
  EXPECT_EQ(formatLength(-0.0454), "-0.045");
  EXPECT_EQ(formatLength(100.0), "100.000");
  EXPECT_EQ(formatLength(0.0005), "0.001");  // the double 0.0005 lies just above the half
  EXPECT_EQ(formatLength(0.00049), "0.000");
}

TEST(ReportFormat, AnglesHaveTwoDecimalsAndThreeBelowOneDegree) {
  EXPECT_EQ(formatAngle(1.2345), "1.23");
  EXPECT_EQ(formatAngle(-12.0), "-12.00");
  EXPECT_EQ(formatAngle(0.9697), "0.970");
  EXPECT_EQ(formatAngle(-0.125), "-0.125");
  EXPECT_EQ(formatAngle(1.0), "1.00");
}

TEST(ReportFormat, ValuesBelowRoundingAreZeroWithoutSign) {
  EXPECT_EQ(formatAngle(-5.288164426e-16), "0.000");
  EXPECT_EQ(formatLength(-0.0004), "0.000");
  EXPECT_EQ(formatMassTonnes(-0.04), "0.0");
  EXPECT_EQ(formatFixed(-0.0, 2), "0.00");
  EXPECT_EQ(formatTime(-1e-9), "0");
  EXPECT_EQ(formatSignificant(-0.0), "0");
}

TEST(ReportFormat, MassesInTonnesHaveOneDecimal) {
  EXPECT_EQ(formatMassTonnes(10250.0), "10250.0");
  EXPECT_EQ(formatMassTonnes(29.96), "30.0");
}

TEST(ReportFormat, TimesDropTrailingZeros) {
  EXPECT_EQ(formatTime(133.0), "133");
  EXPECT_EQ(formatTime(0.05), "0.05");
  EXPECT_EQ(formatTime(12.3456), "12.346");
  EXPECT_EQ(formatTime(3600.1), "3600.1");
}

TEST(ReportFormat, SignificantFiguresUseAnExponentBeyondTheirRange) {
  EXPECT_EQ(formatSignificant(45920710.09), "4.592e7");
  EXPECT_EQ(formatSignificant(-45920710.09), "-4.592e7");
  EXPECT_EQ(formatSignificant(3167.2458), "3167");
  EXPECT_EQ(formatSignificant(167.2458333), "167.2");
  EXPECT_EQ(formatSignificant(20.5), "20.50");
  EXPECT_EQ(formatSignificant(0.12345), "0.1235");  // 0.12345 is stored just above
  EXPECT_EQ(formatSignificant(1e-6), "1.000e-6");
  EXPECT_EQ(formatSignificant(0.001), "0.001000");
  // 99999.6 rounds to 1.000e5: the exponent is decided after rounding
  EXPECT_EQ(formatSignificant(99999.6), "1.000e5");
  EXPECT_EQ(formatSignificant(9999.6), "10000");
}

TEST(ReportFormat, NonFiniteValuesAreNotAvailable) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(formatLength(nan), "n/a");
  EXPECT_EQ(formatSignificant(std::numeric_limits<double>::infinity()), "n/a");
  EXPECT_EQ(formatTime(nan), "n/a");
}

}  // namespace
}  // namespace shipmotion
