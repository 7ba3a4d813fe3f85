#include "src/output/report.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "src/core/output_files.h"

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

namespace {

// a gnuplot single-quoted string (no escapes inside; a quote is doubled)
std::string gnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "''";
    else if (c != '\n')
      out += c;
  }
  return out + "'";
}

std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

// a private temporary directory, removed when this goes out of scope
class TempDirectory {
 public:
  TempDirectory() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "shipmotion-plot-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw std::runtime_error("cannot create a temporary directory for gnuplot");
    path_ = pattern;
  }
  ~TempDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::string plotNumber(double v) { return std::isfinite(v) ? formatNumber(v) : "NaN"; }

}  // namespace

std::string renderPlotSvg(const ReportPlot& plot, const ReportOptions& options) {
  TempDirectory dir;
  std::string data, plot_command;
  int index = 0;
  for (const auto& series : plot.series) {
    if (series.x.empty()) continue;
    if (series.x.size() != series.y.size())
      throw std::runtime_error("plot '" + plot.title + "': series '" + series.name +
                               "' has x and y of different lengths");
    for (size_t i = 0; i < series.x.size(); ++i)
      data += plotNumber(series.x[i]) + " " + plotNumber(series.y[i]) + "\n";
    data += "\n\n";
    plot_command += std::string(index ? ", " : "plot ") + gnuplotQuote(dir.file("data.dat")) +
                    " index " + std::to_string(index) + " using 1:2 with lines lw 1.5" +
                    (series.dashed ? " dt 2" : "") + " title " + gnuplotQuote(series.name);
    ++index;
  }
  if (index == 0) throw std::runtime_error("plot '" + plot.title + "' has no data");
  const std::string svg_path = dir.file("plot.svg");
  std::string script;
  script += "set terminal svg size " + std::to_string(options.width) + "," +
            std::to_string(options.height) + " noenhanced font 'sans,11' background rgb 'white'\n";
  script += "set output " + gnuplotQuote(svg_path) + "\n";
  script += "set title " + gnuplotQuote(plot.title) + "\n";
  script += "set xlabel " + gnuplotQuote(plot.x_label) + "\n";
  script += "set ylabel " + gnuplotQuote(plot.y_label) + "\n";
  script += "set grid\nset key outside right top\nset datafile missing 'NaN'\n";
  const auto range = [](const char* axis, const std::optional<AxisRange>& r) {
    if (!r) return std::string();
    if (!(std::isfinite(r->first) && std::isfinite(r->second) && r->first < r->second))
      throw std::runtime_error(std::string("bad ") + axis + " range");
    return std::string("set ") + axis + "range [" + formatNumber(r->first) + ":" +
           formatNumber(r->second) + "]\n";
  };
  script += range("x", plot.x_range) + range("y", plot.y_range);
  script += plot_command + "\nset output\n";
  writeFileAtomic(dir.file("data.dat"), data);
  writeFileAtomic(dir.file("plot.gp"), script);
  const std::string err_path = dir.file("err.txt");
  const std::string command = shellQuote(options.gnuplot) + " " + shellQuote(dir.file("plot.gp")) +
                              " >/dev/null 2>" + shellQuote(err_path);
  const int status = std::system(command.c_str());
  const int code = status == -1 ? -1 : (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  std::string message;
  try {
    message = readFile(err_path);
  } catch (const std::runtime_error&) {
  }
  if (code == 127)
    throw std::runtime_error("gnuplot not found (command '" + options.gnuplot +
                             "'); install gnuplot-nox");
  if (code != 0 || !std::filesystem::exists(svg_path))
    throw std::runtime_error("gnuplot failed (exit " + std::to_string(code) + "): " + message);
  std::string svg = readFile(svg_path);
  // inline SVG: drop the XML prolog and doctype
  const size_t start = svg.find("<svg");
  if (start == std::string::npos) throw std::runtime_error("gnuplot wrote no SVG");
  return svg.substr(start);
}

namespace {

const char* kStyle =
    R"(body{font-family:sans-serif;max-width:960px;margin:2em auto;color:#222;line-height:1.45}
h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
table{border-collapse:collapse;margin:.6em 0}td,th{border:1px solid #ccc;padding:.2em .6em;text-align:left}
th{background:#f3f3f3}td.num{text-align:right;font-variant-numeric:tabular-nums}
figure{margin:1em 0}figcaption{font-size:.9em;color:#555}.missing{color:#a00;border:1px dashed #a00;padding:.5em}
)";

bool looksNumeric(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

void renderBlock(std::string& html, const ReportBlock& block, const ReportOptions& options,
                 ReportStatus& status) {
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
      html += renderPlotSvg(plot, options);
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

std::string renderReport(const std::string& title, const std::vector<ReportSection>& sections,
                         const ReportOptions& options, ReportStatus* status) {
  ReportStatus local;
  ReportStatus& st = status ? *status : local;
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<title>" + escapeHtml(title) + "</title>\n<style>\n" + kStyle + "</style>\n</head>\n";
  html += "<body>\n<h1>" + escapeHtml(title) + "</h1>\n";
  for (const auto& section : sections) {
    html += "<section>\n<h2>" + escapeHtml(section.title) + "</h2>\n";
    for (const auto& block : section.blocks) renderBlock(html, block, options, st);
    html += "</section>\n";
  }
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
