// How the report prints a number, one function per kind of quantity, so that every table
// and sentence reads the same (the CSV and JSON files keep full precision):
// - lengths in m with 3 decimals (5.044), angles in deg with 2 decimals, 3 below 1 deg
//   (0.97, 0.125), masses in t with 1 decimal (90.0), times in s with up to 3 decimals and
//   no trailing zeros (133, 0.05);
// - moments, forces, coefficients and other quantities whose size varies over decades in
//   4 significant figures: plain between 1e-3 and 1e5 (3167, 0.1235), with an exponent
//   beyond (4.592e7, -1.2e-5 as -1.200e-5);
// - a value that rounds to zero is printed without a sign (0.000, never -0.000); a value
//   that is not finite is "n/a".
#pragma once

#include <string>

namespace shipmotion {

// value rounded to `decimals` decimals, no sign on a zero
std::string formatFixed(double value, int decimals);

std::string formatLength(double metres);      // 3 decimals
std::string formatAngle(double degrees);      // 2 decimals, 3 below 1 in magnitude
std::string formatMassTonnes(double tonnes);  // 1 decimal
std::string formatTime(double seconds);       // up to 3 decimals, trailing zeros dropped
std::string formatSignificant(double value);  // 4 significant figures, exponent beyond

}  // namespace shipmotion
