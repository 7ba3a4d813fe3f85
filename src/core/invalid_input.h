// The one message shape for a parameter out of its range, used by the libraries that
// check their own inputs (time functions, wave field).
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace shipmotion {

// throws std::invalid_argument "where: name = value is invalid; valid range: range".
[[noreturn]] inline void throwInvalidInput(const std::string& where, const std::string& name,
                                           double value, const std::string& range) {
  std::ostringstream out;
  out.precision(17);
  out << where << ": " << name << " = " << value << " is invalid; valid range: " << range;
  throw std::invalid_argument(out.str());
}

}  // namespace shipmotion
