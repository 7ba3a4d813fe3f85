// report.html: one self-contained page (inline CSS, figures as inline SVG made by gnuplot),
// readable without a server.
//
// gnuplot missing or failing does not stop the report: each plot it could not draw is
// replaced by a visible notice saying why, and the reason is returned in ReportStatus so the
// caller can warn (the CLI prints it on stderr).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace shipmotion {

// a paragraph: plain text (escaped) or trusted HTML (inserted as is).
struct ReportText {
  std::string text;
  bool is_html = false;
};

// two-column table of names and values.
struct ReportKeyValues {
  std::vector<std::pair<std::string, std::string>> rows;
};

// table with a header row.
struct ReportTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

struct PlotSeries {
  std::string name;       // legend entry
  std::vector<double> x;  // same length as y; non-finite values leave a gap
  std::vector<double> y;
  bool dashed = false;  // drawn dashed, so that a solid curve under it stays visible
};

// an axis range [first, second] in the data's unit, first < second
using AxisRange = std::pair<double, double>;

struct ReportPlot {
  std::string title;
  std::string x_label;  // with unit, e.g. "time (s)"
  std::string y_label;
  std::vector<PlotSeries> series;
  // fixed axis ranges; a curve that leaves them is clipped at the border. Unset: autoscale
  std::optional<AxisRange> x_range = std::nullopt;
  std::optional<AxisRange> y_range = std::nullopt;
  std::string caption = {};  // plain text under the figure, after the title
};

using ReportBlock = std::variant<ReportText, ReportKeyValues, ReportTable, ReportPlot>;

struct ReportSection {
  std::string title;
  std::vector<ReportBlock> blocks;
};

struct ReportOptions {
  std::string gnuplot = "gnuplot";  // command or path of gnuplot
  int width = 860;                  // plot size in px
  int height = 420;
};

struct ReportStatus {
  int plots_drawn = 0;
  int plots_missing = 0;
  std::vector<std::string> warnings;  // one per plot not drawn
};

// the SVG of one plot; throws std::runtime_error with gnuplot's message when it cannot.
std::string renderPlotSvg(const ReportPlot& plot, const ReportOptions& options);

// the whole page.
std::string renderReport(const std::string& title, const std::vector<ReportSection>& sections,
                         const ReportOptions& options, ReportStatus* status);

// renders and writes the page atomically.
ReportStatus writeReport(const std::string& path, const std::string& title,
                         const std::vector<ReportSection>& sections,
                         const ReportOptions& options = {});

// text escaped for HTML.
std::string escapeHtml(const std::string& text);

}  // namespace shipmotion
