#include "src/output/report.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "src/core/output_files.h"
#include "src/output/axis_range.h"
#include "src/output/report_assets.h"

namespace shipmotion {

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

const char* paletteColour(int index) {
  // Okabe, Ito (2008), Color Universal Design; yellow left out (unreadable on white)
  static const char* const kPalette[kPaletteSize] = {"#0072b2", "#d55e00", "#009e73", "#e69f00",
                                                     "#cc79a7", "#56b4e9", "#000000"};
  const int i = ((index % kPaletteSize) + kPaletteSize) % kPaletteSize;
  return kPalette[i];
}

DisplayData decimateForDisplay(const std::vector<double>& x,
                               const std::vector<const std::vector<double>*>& y,
                               size_t max_points) {
  DisplayData out;
  const size_t n = x.size();
  if (n <= max_points || max_points < 2) {
    out.x = x;
    for (const auto* series : y) out.y.push_back(*series);
    return out;
  }
  const size_t columns = max_points / 2;
  out.x.reserve(2 * columns);
  out.y.assign(y.size(), {});
  for (auto& series : out.y) series.reserve(2 * columns);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t c = 0; c < columns; ++c) {
    // consecutive points [first, last], every point in exactly one column
    const size_t first = c * n / columns, last = (c + 1) * n / columns - 1;
    out.x.push_back(x[first]);
    out.x.push_back(x[last]);
    for (size_t s = 0; s < y.size(); ++s) {
      const std::vector<double>& v = *y[s];
      size_t i_min = n, i_max = n;
      for (size_t i = first; i <= last; ++i) {
        if (!std::isfinite(v[i])) continue;
        if (i_min == n || v[i] < v[i_min]) i_min = i;
        if (i_max == n || v[i] > v[i_max]) i_max = i;
      }
      if (i_min == n) {
        out.y[s].push_back(nan);
        out.y[s].push_back(nan);
      } else {
        out.y[s].push_back(v[std::min(i_min, i_max)]);
        out.y[s].push_back(v[std::max(i_min, i_max)]);
      }
    }
  }
  return out;
}

namespace {

const char* kStyle =
    R"(body{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}
h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
span.summary{display:block;font-size:1.1em;background:#f4f8fb;border-left:4px solid #0072b2;padding:.5em .8em}
table{border-collapse:collapse;margin:.6em 0}td,th{border:1px solid #ccc;padding:.2em .6em;text-align:left}
th{background:#f3f3f3}td.num{text-align:right;font-variant-numeric:tabular-nums}
figure{margin:1.2em 0;break-inside:avoid}figcaption{font-size:.9em;color:#555}
.missing{color:#a00;border:1px dashed #a00;padding:.5em}.plot{min-height:200px}
.tools{font-size:.85em;color:#555}.tools a{margin-left:.6em}
.u-legend{font-size:.85em}.u-legend .u-series th{font-weight:normal;background:none}
.u-legend td,.u-legend th{border:none}
@media print{body{max-width:none;margin:0}.tools,nav{display:none}h2{break-after:avoid}}
)";

// the page's JavaScript errors and failed resources, for the browser test
// (tests/browser/check_pages.py reads window.shipmotionErrors through the self-check)
const char* kErrorCollector =
    R"(<script>window.shipmotionErrors=[];addEventListener('error',function(e){var t=e.target;shipmotionErrors.push(t&&t!==window&&(t.src||t.href)?'failed to load '+(t.src||t.href):String(e.message))},true);addEventListener('unhandledrejection',function(e){shipmotionErrors.push('unhandled rejection: '+e.reason)});</script>
)";

bool looksNumeric(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

// a JSON string literal that is safe inside <script>: "<" escaped so that no "</script>"
// can occur
std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '<': out += "\\u003c"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          const char* hex = "0123456789abcdef";
          out += "\\u00";
          out += hex[(c >> 4) & 0xf];
          out += hex[c & 0xf];
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// a display number: 8 significant digits (the CSV is the record), null for a gap
void appendDisplayNumber(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 8);
  out.append(buffer, result.ptr);
}

// the page's data: every distinct column once, and one spec per plot
class PlotData {
 public:
  int addColumn(const std::vector<double>& values) {
    std::string text = "[";
    for (size_t i = 0; i < values.size(); ++i) {
      if (i) text += ',';
      appendDisplayNumber(text, values[i]);
    }
    text += ']';
    const auto found = index_.find(text);
    if (found != index_.end()) return found->second;
    const int index = static_cast<int>(columns_.size());
    index_.emplace(text, index);
    columns_.push_back(std::move(text));
    return index;
  }
  void addPlot(std::string spec) { plots_.push_back(std::move(spec)); }
  size_t plotCount() const { return plots_.size(); }
  std::string json() const {
    std::string out = "{\"columns\":[";
    for (size_t i = 0; i < columns_.size(); ++i) out += (i ? ",\n" : "") + columns_[i];
    out += "],\n\"plots\":[";
    for (size_t i = 0; i < plots_.size(); ++i) out += (i ? ",\n" : "") + plots_[i];
    return out + "]}";
  }

 private:
  std::unordered_map<std::string, int> index_;
  std::vector<std::string> columns_;
  std::vector<std::string> plots_;
};

std::string displayNumber(double v) {
  std::string out;
  appendDisplayNumber(out, v);
  return out;
}

std::string jsonRange(const std::optional<AxisRange>& range, const char* axis) {
  if (!range) return "null";
  if (!(std::isfinite(range->first) && std::isfinite(range->second) &&
        range->first < range->second))
    throw std::runtime_error(std::string("bad ") + axis + " range");
  std::string out = "[";
  appendDisplayNumber(out, range->first);
  out += ',';
  appendDisplayNumber(out, range->second);
  return out + "]";
}

// the plot's spec for the page's script: its series grouped by equal x, each group
// decimated for display on its own; throws std::runtime_error when it cannot be drawn
std::string plotSpec(const ReportPlot& plot, const ReportOptions& options, PlotData& data) {
  std::vector<const PlotSeries*> drawn;
  for (const auto& series : plot.series) {
    if (series.x.size() != series.y.size())
      throw std::runtime_error("series '" + series.name + "' has x and y of different lengths");
    if (!series.x.empty()) drawn.push_back(&series);
  }
  if (drawn.empty()) throw std::runtime_error("no data");
  std::vector<int> x_column(drawn.size()), y_column(drawn.size());
  std::vector<bool> done(drawn.size(), false);
  for (size_t i = 0; i < drawn.size(); ++i) {
    if (done[i]) continue;
    std::vector<size_t> group;
    std::vector<const std::vector<double>*> ys;
    for (size_t j = i; j < drawn.size(); ++j) {
      if (!done[j] && drawn[j]->x == drawn[i]->x) {
        group.push_back(j);
        ys.push_back(&drawn[j]->y);
        done[j] = true;
      }
    }
    const DisplayData display = decimateForDisplay(drawn[i]->x, ys, options.max_display_points);
    const int x = data.addColumn(display.x);
    for (size_t k = 0; k < group.size(); ++k) {
      x_column[group[k]] = x;
      y_column[group[k]] = data.addColumn(display.y[k]);
    }
  }
  // plots of time over the whole time (no fixed x-range) share one time axis
  const bool time_axis = plot.x_label.rfind("time", 0) == 0 && !plot.x_range;
  std::string spec = "{\"title\":" + jsonString(plot.title) +
                     ",\"x_label\":" + jsonString(plot.x_label) +
                     ",\"y_label\":" + jsonString(plot.y_label) +
                     ",\"group\":" + (time_axis ? jsonString(plot.x_label) : "null") +
                     ",\"x_range\":" + jsonRange(plot.x_range, "x") +
                     ",\"y_range\":" + jsonRange(plot.y_range, "y") + ",\"min_y_span\":" +
                     displayNumber(calcMinimumSpan(plot.y_label, calcMagnitude(plot.series))) +
                     ",\"height\":" + std::to_string(options.height) + ",\"series\":[";
  int position = 0;
  for (size_t i = 0; i < drawn.size(); ++i) {
    const PlotSeries& s = *drawn[i];
    const int colour = s.colour >= 0 ? s.colour : position;
    ++position;
    spec += std::string(i ? "," : "") + "{\"name\":" + jsonString(s.name) +
            ",\"x\":" + std::to_string(x_column[i]) + ",\"y\":" + std::to_string(y_column[i]) +
            ",\"colour\":\"" + paletteColour(colour) +
            "\",\"dashed\":" + (s.dashed ? "true" : "false") + "}";
  }
  return spec + "]}";
}

void renderBlock(std::string& html, const ReportBlock& block, const ReportOptions& options,
                 PlotData& data, ReportStatus& status) {
  if (const auto* text = std::get_if<ReportText>(&block)) {
    html += "<p>" + (text->is_html ? text->text : escapeHtml(text->text)) + "</p>\n";
  } else if (const auto* kv = std::get_if<ReportKeyValues>(&block)) {
    html += "<table>\n";
    for (const auto& [key, value] : kv->rows)
      html += "<tr><th>" + escapeHtml(key) + "</th><td" +
              (looksNumeric(value) ? " class=\"num\"" : "") + ">" + escapeHtml(value) +
              "</td></tr>\n";
    html += "</table>\n";
  } else if (const auto* table = std::get_if<ReportTable>(&block)) {
    html += "<table>\n<tr>";
    for (const auto& c : table->columns) html += "<th>" + escapeHtml(c) + "</th>";
    html += "</tr>\n";
    for (const auto& row : table->rows) {
      html += "<tr>";
      for (const auto& cell : row)
        html += std::string("<td") + (looksNumeric(cell) ? " class=\"num\"" : "") + ">" +
                escapeHtml(cell) + "</td>";
      html += "</tr>\n";
    }
    html += "</table>\n";
  } else {
    const auto& plot = std::get<ReportPlot>(block);
    html += "<figure>\n";
    try {
      std::string spec = plotSpec(plot, options, data);
      html += "<div class=\"plot\" data-plot=\"" + std::to_string(data.plotCount()) +
              "\" style=\"min-height:" + std::to_string(options.height + 60) + "px\"></div>\n";
      data.addPlot(std::move(spec));
      ++status.plots_drawn;
    } catch (const std::runtime_error& e) {
      const std::string why = std::string("plot '") + plot.title + "' not drawn: " + e.what();
      html += "<p class=\"missing\">" + escapeHtml(why) + "</p>\n";
      ++status.plots_missing;
      status.warnings.push_back(why);
    }
    html += "<figcaption>" + escapeHtml(plot.title) +
            (plot.caption.empty() ? "" : ". " + escapeHtml(plot.caption)) +
            "</figcaption>\n</figure>\n";
  }
}

}  // namespace

std::string renderPageHead(const std::string& title, const std::string& extra_head) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>" + escapeHtml(title) + "</title>\n" + kErrorCollector + "<style>\n" + kStyle +
          "</style>\n" + extra_head + "</head>\n";
  return html;
}

std::string renderReport(const std::string& title, const std::vector<ReportSection>& sections,
                         const ReportOptions& options, ReportStatus* status) {
  ReportStatus local;
  ReportStatus& st = status ? *status : local;
  PlotData data;
  std::string body;
  for (const auto& section : sections) {
    body += "<section>\n<h2>" + escapeHtml(section.title) + "</h2>\n";
    for (const auto& block : section.blocks) renderBlock(body, block, options, data, st);
    body += "</section>\n";
  }
  std::string html = renderPageHead(title, "<style>\n" + reportAsset("uplot.css") + "\n</style>\n");
  html += "<body>\n<h1>" + escapeHtml(title) + "</h1>\n";
  if (data.plotCount() > 0)
    html +=
        "<nav class=\"tools\">Plots: drag to zoom, wheel to zoom, shift-drag to pan, "
        "double-click or <a href=\"#\" id=\"reset-all\">reset all</a>; click a legend entry to "
        "hide or show its curve.</nav>\n";
  html += body;
  html += "<script id=\"shipmotion-data\" type=\"application/json\">" + data.json() +
          "</script>\n<script>\n" + reportAsset("uplot.js") + "\n</script>\n<script>\n" +
          reportAsset("report_plots.js") + "\n</script>\n";
  html += "</body>\n</html>\n";
  return html;
}

ReportStatus writeReport(const std::string& path, const std::string& title,
                         const std::vector<ReportSection>& sections, const ReportOptions& options) {
  ReportStatus status;
  writeFileAtomic(path, renderReport(title, sections, options, &status));
  return status;
}

}  // namespace shipmotion
