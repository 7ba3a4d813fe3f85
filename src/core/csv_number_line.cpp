#include "src/core/csv_number_line.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace shipmotion {

namespace {

char* writeText(char* out, const char* text) {
  const size_t size = std::strlen(text);
  std::memcpy(out, text, size);
  return out + size;
}

}  // namespace

char* writeCsvNumber(char* out, double value) {
  if (std::isnan(value)) return writeText(out, "nan");
  if (std::isinf(value)) return writeText(out, value > 0 ? "inf" : "-inf");
  if (value == 0.0) return writeText(out, "0");  // -0 as 0
  const std::to_chars_result end = std::to_chars(out, out + kCsvNumberMaxSize, value);
  assert(end.ec == std::errc());
  return end.ptr;
}

CsvNumberLine::CsvNumberLine(size_t columns)
    : previous_(columns), buffer_(columns * (kCsvNumberMaxSize + 1) + 1) {}

void CsvNumberLine::clear() {
  size_ = 0;
  column_ = 0;
}

void CsvNumberLine::add(double value) {
  if (column_ >= previous_.size()) std::abort();  // a bug: more numbers than columns
  char* out = buffer_.data() + size_;
  if (column_ > 0) *out++ = ',';
  Cell& cell = previous_[column_++];
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  // the same bits give the same text: copied, not formatted again
  if (cell.size == 0 || cell.bits != bits) {
    const char* end = writeCsvNumber(cell.text, value);
    cell.size = static_cast<unsigned char>(end - cell.text);
    cell.bits = bits;
  }
  std::memcpy(out, cell.text, sizeof cell.text);  // whole: the buffer has room, one move
  size_ = static_cast<size_t>(out + cell.size - buffer_.data());
}

const std::string& CsvNumberLine::finish() {
  buffer_[size_] = '\n';
  line_.assign(buffer_.data(), size_ + 1);
  return line_;
}

}  // namespace shipmotion
