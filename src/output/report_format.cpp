#include "src/output/report_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace shipmotion {

namespace {

// a printed number that holds no digit but 0 is a zero: drop its sign
std::string dropSignOfZero(std::string text) {
  if (!text.empty() && text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos)
    text.erase(0, 1);
  return text;
}

}  // namespace

std::string formatFixed(double value, int decimals) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return dropSignOfZero(buffer);
}

std::string formatLength(double metres) { return formatFixed(metres, 3); }

std::string formatAngle(double degrees) {
  return formatFixed(degrees, std::abs(degrees) < 1.0 ? 3 : 2);
}

std::string formatMassTonnes(double tonnes) { return formatFixed(tonnes, 1); }

std::string formatTime(double seconds) {
  std::string text = formatFixed(seconds, 3);
  if (text.find('.') == std::string::npos) return text;
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return dropSignOfZero(text);
}

std::string formatSignificant(double value) {
  if (!std::isfinite(value)) return "n/a";
  if (value == 0.0) return "0";
  // rounded to 4 significant figures first, so that 99999.6 counts as 1.000e5
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3e", value);
  char* e = std::strchr(buffer, 'e');
  const int exponent = std::atoi(e + 1);
  if (exponent >= -3 && exponent < 5) {
    std::snprintf(buffer, sizeof buffer, "%.*f", exponent >= 3 ? 0 : 3 - exponent, value);
    return dropSignOfZero(buffer);
  }
  return std::string(buffer, static_cast<size_t>(e - buffer)) + "e" + std::to_string(exponent);
}

}  // namespace shipmotion
