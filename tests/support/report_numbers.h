// Checks of a report page's tables against the report's number rules (src/output/
// report_format.h), for the run report's and paper_figures' tests: every number in a table
// cell is either plain with at most 3 decimals (or at most 4 significant figures when it
// needs more decimals, 0.001235), or in the report's exponent form d.ddde-N (no "e+", no
// "e-05"), never a signed zero, never more than 7 significant figures; and every column whose cells
// are numbers has a unit in its heading, "(unit)". Returns one line per violation, empty when the
// page follows the rules.
#pragma once

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

namespace shipmotion {
namespace testing {

// the text of every <tag> element of the page, tags inside dropped
inline std::vector<std::string> tableCells(const std::string& html, const std::string& tag) {
  std::vector<std::string> cells;
  const std::regex cell("<" + tag + "( [^>]*)?>(.*?)</" + tag + ">");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), cell); it != std::sregex_iterator();
       ++it)
    cells.push_back(std::regex_replace((*it)[2].str(), std::regex("<[^>]*>"), ""));
  return cells;
}

inline std::vector<std::string> checkReportNumbers(const std::string& html) {
  std::vector<std::string> bad;
  // a number: not a part of a name (x1, C44, t*, 2D) nor of a range written "1-3"
  const std::regex number(R"((^|[\s(\[=,;/:])(-?\d+(\.\d+)?([eE][-+]?\d+)?)(?![\w.]))");
  for (const std::string& cell : tableCells(html, "td")) {
    for (auto it = std::sregex_iterator(cell.begin(), cell.end(), number);
         it != std::sregex_iterator(); ++it) {
      const std::string text = (*it)[2].str();
      const std::string mantissa = text.substr(0, text.find_first_of("eE"));
      const size_t dot = mantissa.find('.');
      const size_t decimals = dot == std::string::npos ? 0 : mantissa.size() - dot - 1;
      const std::string digits = std::regex_replace(mantissa, std::regex("[-.]"), "");
      const size_t significant =
          digits.size() - std::min(digits.size(), digits.find_first_not_of('0'));
      const bool exponent = text.find_first_of("eE") != std::string::npos;
      const bool zero = digits.find_first_not_of('0') == std::string::npos;
      if (exponent && !std::regex_match(text, std::regex(R"(-?[1-9]\.\d{3}e-?[1-9]\d*)")))
        bad.push_back("'" + text + "' in '" + cell + "': not the report's exponent form d.ddde7");
      else if (!exponent && decimals > 3 && significant > 4)
        bad.push_back("'" + text + "' in '" + cell + "': more than 3 decimals");
      else if (!exponent && significant > 7)
        bad.push_back("'" + text + "' in '" + cell + "': " + std::to_string(significant) +
                      " significant figures (4 with an exponent beyond 1e5)");
      else if (zero && mantissa[0] == '-')
        bad.push_back("'" + text + "' in '" + cell + "': a zero with a sign");
    }
  }
  // tables with a header row: a column of numbers has "(unit)" in its heading
  const std::regex table("<table>\\n<tr>((<th>[^<]*</th>)+)</tr>\\n((.|\\n)*?)</table>");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), table);
       it != std::sregex_iterator(); ++it) {
    const std::vector<std::string> headings = tableCells((*it)[1].str(), "th");
    const std::string body = (*it)[3].str();
    const std::regex row("<tr>(.*?)</tr>");
    for (auto r = std::sregex_iterator(body.begin(), body.end(), row); r != std::sregex_iterator();
         ++r) {
      const std::string cells = (*r)[1].str();
      const std::regex td("<td( class=\"num\")?>");
      size_t column = 0;
      for (auto c = std::sregex_iterator(cells.begin(), cells.end(), td);
           c != std::sregex_iterator(); ++c, ++column) {
        if ((*c)[1].matched && column < headings.size() &&
            headings[column].find('(') == std::string::npos)
          bad.push_back("column '" + headings[column] + "' holds numbers but names no unit");
      }
    }
  }
  return bad;
}

}  // namespace testing
}  // namespace shipmotion
