// CSV lines of numbers built in one reused buffer, for tables written a row at a time
// (timeseries.csv): no allocation once the buffer has grown, each number formatted straight
// into it, and a number that repeats the one above it in its column (a mass, a tank volume,
// a flag between events) copied from that row's text rather than formatted again. The text
// is that of csvLine(values) (output_files.h), byte for byte.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace shipmotion {

// the most characters writeCsvNumber writes ("-2.2250738585072014e-308")
constexpr size_t kCsvNumberMaxSize = 24;

// writes formatCsvNumber(value) (output_files.h) at out, which has room for
// kCsvNumberMaxSize characters, and returns the end of the text (no terminating zero)
char* writeCsvNumber(char* out, double value);

class CsvNumberLine {
 public:
  // a line of `columns` numbers
  explicit CsvNumberLine(size_t columns);
  // starts the next line
  void clear();
  // appends the next column's number; aborts past the last column
  void add(double value);
  // the line so far with its "\n" (csvLine(values) once every column is added), valid
  // until the next finish()
  const std::string& finish();

 private:
  // a column's text in the line before, and the bits of its value
  struct Cell {
    std::uint64_t bits = 0;
    unsigned char size = 0;  // 0: none yet
    char text[kCsvNumberMaxSize] = {};
  };
  std::vector<Cell> previous_;
  std::vector<char> buffer_;  // room for every column's widest text, the commas and "\n"
  size_t size_ = 0;           // characters in buffer_
  size_t column_ = 0;         // the next column
  std::string line_;
};

}  // namespace shipmotion
