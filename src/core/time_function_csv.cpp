// makeTableFromCsv (src/core/time_function.h): the CSV file is read and checked here, its
// points go to makeTable.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "src/core/time_function.h"

namespace shipmotion {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// a CSV file read row by row, counting lines for the messages
class CsvReader {
 public:
  explicit CsvReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) fail("cannot open the file; valid: a readable CSV file with a header row");
  }

  // the next line that is not blank, as read and split into trimmed cells; false at the end.
  bool nextRow(std::string& line, std::vector<std::string>& cells) {
    while (std::getline(in_, line)) {
      ++line_number_;
      if (trim(line).empty()) continue;
      cells = splitCsv(line);
      return true;
    }
    return false;
  }

  // throws std::invalid_argument "makeTableFromCsv: <path>:<line>: message" (no line before
  // the first one is read).
  [[noreturn]] void fail(const std::string& message) const {
    std::ostringstream out;
    out << "makeTableFromCsv: " << path_;
    if (line_number_ > 0) out << ":" << line_number_;
    out << ": " << message;
    throw std::invalid_argument(out.str());
  }

 private:
  std::string path_;
  std::ifstream in_;
  int line_number_ = 0;
};

// the header row (line: as read): at least two column names, none empty or numeric.
std::vector<std::string> readHeader(CsvReader& csv, std::string& line) {
  std::vector<std::string> header;
  if (!csv.nextRow(line, header)) csv.fail("no header row; valid: 'time, <name>, ...' then rows");
  if (header.size() < 2) {
    csv.fail("header '" + trim(line) + "' has " + std::to_string(header.size()) +
             " column; valid: at least 2 (time, value)");
  }
  for (const std::string& name : header) {
    double number = 0.0;
    std::istringstream probe(name);
    if (name.empty() || (probe >> number && probe.eof())) {
      csv.fail("header '" + trim(line) +
               "' has an empty or numeric column name; valid: a header row of names");
    }
  }
  return header;
}

// the index of the value column: the one named `column`, the second one if that is empty.
size_t findValueColumn(const CsvReader& csv, const std::vector<std::string>& header,
                       const std::string& header_line, const std::string& column) {
  if (column.empty()) return 1;
  const auto it = std::find(header.begin(), header.end(), column);
  if (it == header.end()) {
    csv.fail("column '" + column + "' not in header '" + trim(header_line) +
             "'; valid: one of the header names after the first");
  }
  const size_t value_column = static_cast<size_t>(it - header.begin());
  if (value_column == 0) {
    csv.fail("column '" + column + "' is the time column; valid: a later column");
  }
  return value_column;
}

// the data rows as (time, value) points: finite numbers, times strictly increasing, at least
// one row.
std::vector<std::pair<double, double>> readPoints(CsvReader& csv,
                                                  const std::vector<std::string>& header,
                                                  size_t value_column) {
  std::vector<std::pair<double, double>> points;
  std::string line;
  std::vector<std::string> cells;
  while (csv.nextRow(line, cells)) {
    if (cells.size() != header.size()) {
      csv.fail("row has " + std::to_string(cells.size()) + " values, header has " +
               std::to_string(header.size()) + "; valid: one value per column");
    }
    double row[2] = {0.0, 0.0};
    const size_t columns[2] = {0, value_column};
    for (int j = 0; j < 2; ++j) {
      const std::string& cell = cells[columns[j]];
      std::istringstream parse(cell);
      double number = 0.0;
      if (cell.empty() || !(parse >> number) || !parse.eof() || !std::isfinite(number)) {
        csv.fail("column '" + header[columns[j]] + "' value '" + cell + "' is not a finite number");
      }
      row[j] = number;
    }
    if (!points.empty() && !(row[0] > points.back().first)) {
      std::ostringstream message;
      message.precision(17);
      message << "time " << row[0] << " s is not after the previous time " << points.back().first
              << " s; valid: strictly increasing times";
      csv.fail(message.str());
    }
    points.emplace_back(row[0], row[1]);
  }
  if (points.empty()) csv.fail("no data rows after the header; valid: at least one");
  return points;
}

}  // namespace

TimeFunctionPtr makeTableFromCsv(const std::string& path, const std::string& column) {
  CsvReader csv(path);
  std::string header_line;
  const std::vector<std::string> header = readHeader(csv, header_line);
  const size_t value_column = findValueColumn(csv, header, header_line, column);
  return makeTable(readPoints(csv, header, value_column));
}

}  // namespace shipmotion
