// Private to src/paper/paper_figures*.cpp: the lightship values of a case and the number
// formatting that the report and the error messages share.
#pragma once

#include <cstdio>
#include <limits>
#include <string>

#include "src/core/conventions.h"
#include "src/paper/paper_figures.h"

namespace shipmotion {
namespace paper_figures_detail {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// lightship mass (kg): the vessel floats at V before the cargo arrives
inline double lightshipMass(const PaperCase& c) { return c.rho * c.V; }

// lightship roll inertia about G (kg m^2): m k_xx^2 unless the case sets L_xx
inline double lightshipRollInertia(const PaperStudyAssumptions& a, const PaperCase& c) {
  const double k_xx = a.k_xx_over_B * a.B;
  return c.L_xx.value_or(lightshipMass(c) * k_xx * k_xx);
}

// value with `digits` significant digits (%g)
inline std::string fmt(double value, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

// an angle given in rad, printed in degrees
inline std::string deg(double rad, int digits = 4) { return fmt(radToDeg(rad), digits) + " deg"; }

}  // namespace paper_figures_detail
}  // namespace shipmotion
