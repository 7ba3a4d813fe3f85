// ctest-labels: unit
#include "src/output/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "src/core/output_files.h"
#include "tests/support/temp_dir.h"

namespace shipmotion {
namespace {

std::vector<ReportSection> sampleSections() {
  PlotSeries sine{"roll_simulation", {}, {}};
  PlotSeries cosine{"roll_paper_model", {}, {}};
  for (int i = 0; i <= 50; ++i) {
    sine.x.push_back(0.1 * i);
    sine.y.push_back(std::sin(0.1 * i));
    cosine.x.push_back(0.1 * i);
    cosine.y.push_back(std::cos(0.1 * i));
  }
  ReportPlot plot{"Roll <angle>", "time (s)", "roll (deg)", {sine, cosine}};
  ReportKeyValues values{{{"GM_T (m)", "3.1667"}, {"name", "a & b"}}};
  ReportTable table{{"model", "max abs (deg)"}, {{"paper", "0.1"}}};
  return {{"Loading condition", {ReportText{"Box barge.", false}, values, table}},
          {"Motions", {plot, ReportText{"<b>bold</b>", true}}}};
}

TEST(Report, EmbedsSvgWithSeriesNames) {
  const std::string path =
      (::shipmotion::testing::testTempRoot() / "shipmotion_report_test" / "report.html").string();
  const ReportStatus status = writeReport(path, "Test report", sampleSections());
  EXPECT_EQ(status.plots_drawn, 1);
  EXPECT_EQ(status.plots_missing, 0);
  const std::string html = readFile(path);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  EXPECT_NE(html.find("roll_simulation"), std::string::npos);
  EXPECT_NE(html.find("roll_paper_model"), std::string::npos);
  EXPECT_NE(html.find("a &amp; b"), std::string::npos);
  EXPECT_NE(html.find("<b>bold</b>"), std::string::npos);
  EXPECT_NE(html.find("Roll &lt;angle&gt;"), std::string::npos);
  // identical inputs give identical bytes
  writeReport(path + ".again", "Test report", sampleSections());
  EXPECT_EQ(readFile(path + ".again"), html);
}

TEST(Report, WithoutGnuplotStatesWhyThePlotIsMissing) {
  ReportOptions options;
  options.gnuplot = "/nonexistent/gnuplot";
  ReportStatus status;
  const std::string html = renderReport("No plots", sampleSections(), options, &status);
  EXPECT_EQ(status.plots_drawn, 0);
  EXPECT_EQ(status.plots_missing, 1);
  ASSERT_EQ(status.warnings.size(), 1u);
  EXPECT_NE(status.warnings[0].find("gnuplot not found"), std::string::npos) << status.warnings[0];
  EXPECT_NE(html.find("not drawn: gnuplot not found"), std::string::npos);
  EXPECT_EQ(html.find("<svg"), std::string::npos);
  EXPECT_THROW(renderPlotSvg(ReportPlot{"empty", "x", "y", {}}, ReportOptions{}),
               std::runtime_error);
}

TEST(Report, FixedRangesClipAndTheCaptionFollowsTheTitle) {
  std::vector<ReportSection> sections = sampleSections();
  ReportPlot& plot = std::get<ReportPlot>(sections[1].blocks[0]);
  plot.series[1].dashed = true;
  plot.x_range = AxisRange(0.0, 2.0);
  plot.y_range = AxisRange(-0.5, 0.5);
  plot.caption = "The cosine leaves the plot at t = 0 s.";
  ReportStatus status;
  const std::string html = renderReport("Ranges", sections, ReportOptions{}, &status);
  EXPECT_EQ(status.plots_drawn, 1);
  EXPECT_NE(html.find("<figcaption>Roll &lt;angle&gt;. The cosine leaves the plot at t = 0 s."),
            std::string::npos);
  EXPECT_NE(html.find("stroke-dasharray"), std::string::npos);
  // a range that is no range is a missing plot, with the reason
  plot.y_range = AxisRange(1.0, 1.0);
  status = ReportStatus{};
  const std::string bad = renderReport("Ranges", sections, ReportOptions{}, &status);
  EXPECT_EQ(status.plots_missing, 1);
  EXPECT_NE(bad.find("not drawn: bad y range"), std::string::npos);
}

}  // namespace
}  // namespace shipmotion
