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

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Report, IsOneOfflinePageWithThePlotsDataAndLibrary) {
  const std::string path =
      (::shipmotion::testing::testTempRoot() / "shipmotion_report_test" / "report.html").string();
  const ReportStatus status = writeReport(path, "Test report", sampleSections());
  EXPECT_EQ(status.plots_drawn, 1);
  EXPECT_EQ(status.plots_missing, 0);
  const std::string html = readFile(path);
  EXPECT_EQ(count(html, "id=\"shipmotion-data\""), 1u);
  EXPECT_EQ(count(html, "<div class=\"plot\" data-plot=\"0\""), 1u);
  EXPECT_NE(html.find("uPlot"), std::string::npos);  // the library is inlined
  // nothing is fetched: no external script, style sheet or image
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("\"roll_simulation\""), std::string::npos);
  EXPECT_NE(html.find("\"roll_paper_model\""), std::string::npos);
  EXPECT_NE(html.find("a &amp; b"), std::string::npos);
  EXPECT_NE(html.find("<b>bold</b>"), std::string::npos);
  EXPECT_NE(html.find("Roll &lt;angle&gt;"), std::string::npos);
  // in the script's JSON, "<" is escaped so that no title can end the script
  EXPECT_NE(html.find("Roll \\u003cangle>"), std::string::npos);
  // identical inputs give identical bytes
  writeReport(path + ".again", "Test report", sampleSections());
  EXPECT_EQ(readFile(path + ".again"), html);
}

TEST(Report, DataGoesIntoThePageOnce) {
  // two plots of the same series: its x and y columns are in the page once
  std::vector<ReportSection> sections = sampleSections();
  const ReportPlot plot = std::get<ReportPlot>(sections[1].blocks[0]);
  sections[1].blocks.push_back(plot);
  ReportStatus status;
  const std::string html = renderReport("Twice", sections, ReportOptions{}, &status);
  EXPECT_EQ(status.plots_drawn, 2);
  // sin(0.1) = 0.099833417 to 8 digits: one column of the sine, shared by both plots
  EXPECT_EQ(count(html, "0.099833417"), 1u);
  EXPECT_EQ(count(html, "\"x\":0,\"y\":1"), 2u);
}

TEST(Report, BadPlotsAreNoticesWithTheReason) {
  std::vector<ReportSection> sections = sampleSections();
  ReportPlot& plot = std::get<ReportPlot>(sections[1].blocks[0]);
  plot.caption = "The cosine leaves the plot at t = 0 s.";
  plot.y_range = AxisRange(1.0, 1.0);
  ReportStatus status;
  const std::string bad = renderReport("Ranges", sections, ReportOptions{}, &status);
  EXPECT_EQ(status.plots_missing, 1);
  EXPECT_NE(bad.find("not drawn: bad y range"), std::string::npos);
  EXPECT_NE(bad.find("<figcaption>Roll &lt;angle&gt;. The cosine leaves the plot at t = 0 s."),
            std::string::npos);
  plot.y_range = std::nullopt;
  plot.series[0].y.pop_back();
  status = ReportStatus{};
  renderReport("Lengths", sections, ReportOptions{}, &status);
  ASSERT_EQ(status.warnings.size(), 1u);
  EXPECT_NE(status.warnings[0].find("x and y of different lengths"), std::string::npos);
  status = ReportStatus{};
  renderReport("Empty", {{"s", {ReportPlot{"empty", "x", "y", {}}}}}, ReportOptions{}, &status);
  EXPECT_EQ(status.plots_missing, 1);
}

TEST(Report, ColoursFollowTheRoles) {
  std::vector<ReportSection> sections = sampleSections();
  ReportPlot& plot = std::get<ReportPlot>(sections[1].blocks[0]);
  plot.series[0].colour = kColourSimulation;
  plot.series[1].colour = kColourModelB;
  plot.series[1].dashed = true;
  const std::string html = renderReport("Colours", sections, ReportOptions{}, nullptr);
  // Okabe-Ito blue for the simulation, bluish green for model B
  EXPECT_NE(html.find("\"colour\":\"#0072b2\",\"dashed\":false"), std::string::npos);
  EXPECT_NE(html.find("\"colour\":\"#009e73\",\"dashed\":true"), std::string::npos);
  EXPECT_STREQ(paletteColour(kColourModelA), "#d55e00");
  EXPECT_STREQ(paletteColour(kPaletteSize + 1), paletteColour(1));
}

TEST(Decimation, KeepsEveryPointUpToTheLimit) {
  const std::vector<double> x = {0, 1, 2, 3}, y = {4, 3, 2, 1};
  const DisplayData d = decimateForDisplay(x, {&y}, 4);
  EXPECT_EQ(d.x, x);
  EXPECT_EQ(d.y[0], y);
}

TEST(Decimation, KeepsThePeaksOfEveryColumn) {
  // 1000 points into 10 columns of 100: column c holds a spike up at i = 100 c + 37 and one
  // down at 100 c + 71, both of which must survive, in that order, with the column's ends
  const size_t n = 1000;
  std::vector<double> x(n), y(n, 0.0), z(n, 1.0);
  for (size_t i = 0; i < n; ++i) x[i] = 0.5 * static_cast<double>(i);
  for (size_t c = 0; c < 10; ++c) {
    y[100 * c + 37] = 10.0 + static_cast<double>(c);
    y[100 * c + 71] = -5.0 - static_cast<double>(c);
  }
  z[500] = std::nan("");
  const DisplayData d = decimateForDisplay(x, {&y, &z}, 20);
  ASSERT_EQ(d.x.size(), 20u);
  ASSERT_EQ(d.y[0].size(), 20u);
  for (size_t c = 0; c < 10; ++c) {
    EXPECT_EQ(d.x[2 * c], 50.0 * static_cast<double>(c));
    EXPECT_EQ(d.x[2 * c + 1], 50.0 * static_cast<double>(c) + 49.5);
    EXPECT_EQ(d.y[0][2 * c], 10.0 + static_cast<double>(c));  // the max comes first
    EXPECT_EQ(d.y[0][2 * c + 1], -5.0 - static_cast<double>(c));
    EXPECT_EQ(d.y[1][2 * c], 1.0);  // a NaN among finite values is no gap in the display
  }
  // a column of NaN alone stays a gap
  std::vector<double> gap(n, 1.0);
  for (size_t i = 300; i < 400; ++i) gap[i] = std::nan("");
  const DisplayData g = decimateForDisplay(x, {&gap}, 20);
  EXPECT_TRUE(std::isnan(g.y[0][6]) && std::isnan(g.y[0][7]));
  EXPECT_EQ(g.y[0][8], 1.0);
}

}  // namespace
}  // namespace shipmotion
