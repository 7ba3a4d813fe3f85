// report.html: one self-contained page, readable offline without a server: inline CSS, the
// plotting library (uPlot, third_party/uplot) and the page's script inlined, and the data of
// every plot once in a JSON block that the script draws from (interactive plots: zoom and
// pan, values under the cursor, legend toggling, one time axis across the time plots).
//
// Adding a figure: put a ReportPlot (title, axis labels with units, PlotSeries with x and y)
// into a ReportSection's blocks; a table: a ReportTable (headings with units, cells formatted
// by src/output/report_format.h). A plot that cannot be drawn (no data, x and y of different
// lengths, a bad range) does not stop the report: it is replaced by a visible notice saying
// why, and the reason is returned in ReportStatus so the caller can warn.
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
  int colour = -1;      // index into the palette (kColour...); -1: by position in the plot
};

// the report's palette (Okabe and Ito 2008, colour-blind safe), by index; the roles that
// recur keep their colour in every plot
constexpr int kColourSimulation = 0;   // blue
constexpr int kColourModelA = 1;       // vermillion
constexpr int kColourModelB = 2;       // bluish green
constexpr int kPaletteSize = 7;        // then orange, reddish purple, sky blue, black
const char* paletteColour(int index);  // "#0072b2" ...; index taken modulo kPaletteSize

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
  int height = 340;  // plot height in CSS px (the width follows the page)
  // a group of series sharing an x holding more points than this is decimated for display
  // (min and max per column of points, so that peaks are kept); the CSV keeps every row
  size_t max_display_points = 10000;
};

struct ReportStatus {
  int plots_drawn = 0;
  int plots_missing = 0;
  std::vector<std::string> warnings;  // one per plot not drawn
};

// the display copy of series sharing one x: all points when x.size() <= max_points, else
// max_points / 2 columns of consecutive points, each given as two points: x of the column's
// first and last point, and for each series its min and max in the column (in the order in
// which they occur; NaN only when the whole column is NaN). x and every y of equal length.
struct DisplayData {
  std::vector<double> x;
  std::vector<std::vector<double>> y;
};
DisplayData decimateForDisplay(const std::vector<double>& x,
                               const std::vector<const std::vector<double>*>& y, size_t max_points);

// the <head> of a report page: charset, title, the report's style and `extra_head` (more
// style or scripts), and the error collector that the browser test reads
std::string renderPageHead(const std::string& title, const std::string& extra_head);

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
