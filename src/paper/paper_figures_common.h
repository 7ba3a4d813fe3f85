// Private to src/paper/paper_figures*.cpp: the lightship values of a case and the number
// formatting of the report.
#pragma once

#include <limits>
#include <string>

#include "src/core/conventions.h"
#include "src/output/report_format.h"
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

// the report's numbers, as the run report prints them (src/output/report_format.h), by kind:
// lengths (m), times (s), masses (kg, printed in t), angles (rad, printed in deg) and the
// quantities whose size varies over decades (moments, inertias, coefficients, ratios)
inline std::string len(double metres) { return formatLength(metres); }
inline std::string secs(double seconds) { return formatTime(seconds); }
inline std::string tonnes(double kg) { return formatMassTonnes(1e-3 * kg); }
inline std::string sig(double value) { return formatSignificant(value); }
inline std::string deg(double rad) { return formatAngle(radToDeg(rad)) + " deg"; }

}  // namespace paper_figures_detail
}  // namespace shipmotion
