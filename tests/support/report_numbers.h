// Checks of a report page's tables against the report's number rules (src/output/
// report_format.h), for the run report's and paper_figures' tests: every number in a table
// cell (but the user's input echoed in an "as written" column) is either plain with at most 3
// decimals (or at most 4 significant figures when it needs more decimals, 0.001235), or in the
// report's exponent form d.ddde-N (no "e+", no "e-05"), never a signed zero, never more than 7
// significant figures; and every column whose cells are numbers has a unit in its heading,
// "(unit)", or each of its rows has one in its first cell. Returns one line per violation, empty
// when the page follows the rules.
#pragma once

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

namespace shipmotion {
namespace testing {

// the violations of one number-holding cell, appended to bad
inline void checkCellNumbers(const std::string& cell, std::vector<std::string>& bad) {
  // a number: not a part of a name (x1, C44, t*, 2D) nor the end of a range written "1-3"
  const std::regex number(R"((^|[\s(\[=,;/:])(-?\d+(\.\d+)?([eE][-+]?\d+)?)(?![\w.]))");
  for (auto it = std::sregex_iterator(cell.begin(), cell.end(), number);
       it != std::sregex_iterator(); ++it) {
    const std::string text = (*it)[2].str();
    const std::string mantissa = text.substr(0, text.find_first_of("eE"));
    const size_t dot = mantissa.find('.');
    const size_t decimals = dot == std::string::npos ? 0 : mantissa.size() - dot - 1;
    const std::string digits = std::regex_replace(mantissa, std::regex("[-.]"), "");
    const size_t first = std::min(digits.size(), digits.find_first_not_of('0'));
    const size_t significant = digits.size() - first;
    const bool exponent = text.find_first_of("eE") != std::string::npos;
    const bool zero = first == digits.size();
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

inline std::vector<std::string> checkReportNumbers(const std::string& html) {
  std::vector<std::string> bad;
  const std::regex table("<table>\\n((.|\\n)*?)</table>");
  const std::regex row("<tr>(.*?)</tr>");
  const std::regex cell("<(td|th)( class=\"num\")?>(.*?)</(td|th)>");
  for (auto t = std::sregex_iterator(html.begin(), html.end(), table); t != std::sregex_iterator();
       ++t) {
    const std::string body = (*t)[1].str();
    std::vector<std::string> headings;  // a table with a header row (all th); kv tables have none
    bool first_row = true;
    for (auto r = std::sregex_iterator(body.begin(), body.end(), row); r != std::sregex_iterator();
         ++r, first_row = false) {
      const std::string cells = (*r)[1].str();
      std::vector<std::string> kinds, texts, num;
      for (auto c = std::sregex_iterator(cells.begin(), cells.end(), cell);
           c != std::sregex_iterator(); ++c) {
        kinds.push_back((*c)[1].str());
        num.push_back((*c)[2].matched ? "num" : "");
        texts.push_back(std::regex_replace((*c)[3].str(), std::regex("<[^>]*>"), ""));
      }
      if (first_row && !kinds.empty() &&
          std::all_of(kinds.begin(), kinds.end(), [](const std::string& k) { return k == "th"; })) {
        headings = texts;
        continue;
      }
      for (size_t i = 0; i < texts.size(); ++i) {
        if (kinds[i] != "td") continue;
        const std::string heading = i < headings.size() ? headings[i] : "";
        // the user's input echoed as written is not a number the report prints
        if (heading.find("as written") != std::string::npos) continue;
        checkCellNumbers(texts[i], bad);
        // a column of numbers has "(unit)" in its heading, or the row in its first cell (a
        // table of quantities by row: "draft at midship (m)")
        if (!num[i].empty() && i < headings.size() && heading.find('(') == std::string::npos &&
            (i == 0 || texts[0].find('(') == std::string::npos))
          bad.push_back("column '" + heading + "' holds numbers but names no unit");
      }
    }
  }
  return bad;
}

}  // namespace testing
}  // namespace shipmotion
