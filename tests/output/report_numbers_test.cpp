// ctest-labels: unit
// The checker of the report's numbers (tests/support/report_numbers.h) finds what the issue
// calls wrong (5.043902439, -5.288164426e-16, 45920710.09, %g's 4.59207e+07) and passes
// what report_format.h prints.
#include "tests/support/report_numbers.h"

#include <gtest/gtest.h>

#include "src/output/report_format.h"

namespace shipmotion {
namespace {

size_t violations(const std::string& cell) {
  return testing::checkReportNumbers("<table>\n<tr><th>key</th><td>" + cell +
                                     "</td></tr>\n</table>\n")
      .size();
}

TEST(ReportNumbers, FlagsUnformattedNumbers) {
  EXPECT_EQ(violations("5.043902439 m"), 1u);
  EXPECT_EQ(violations("-5.288164426e-16 deg"), 1u);
  EXPECT_EQ(violations("45920710.09 N m s/rad"), 1u);
  EXPECT_EQ(violations("4.59207e+07"), 1u);
  EXPECT_EQ(violations("1.2e-05"), 1u);
  EXPECT_EQ(violations("-0.000"), 1u);
  EXPECT_EQ(violations("A -0.00 deg, B 1.25 deg"), 1u);
}

TEST(ReportNumbers, PassesTheReportsFormats) {
  for (const std::string& cell :
       {formatLength(5.043902439) + " m", formatAngle(-5.288164426e-16) + " deg",
        formatSignificant(45920710.09), formatSignificant(0.0012345), formatMassTonnes(10250.0),
        formatTime(133.1), std::string("box 100 x 20 x 10 m, Figs. 1-3, x1, C44")})
    EXPECT_EQ(violations(cell), 0u) << cell;
}

TEST(ReportNumbers, AColumnOfNumbersNamesItsUnit) {
  const std::string table =
      "<table>\n<tr><th>case</th><th>heel</th><th>GM (m)</th></tr>\n<tr><td>a</td><td "
      "class=\"num\">1.25</td><td class=\"num\">3.167</td></tr>\n</table>\n";
  const std::vector<std::string> bad = testing::checkReportNumbers(table);
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_NE(bad[0].find("'heel'"), std::string::npos) << bad[0];
}

}  // namespace
}  // namespace shipmotion
