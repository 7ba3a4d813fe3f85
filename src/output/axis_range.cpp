#include "src/output/axis_range.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shipmotion {

double calcMinimumSpan(const std::string& y_label, double magnitude) {
  const double relative = std::max(kMinimumSpanRelative * magnitude, 1.0);
  double span = std::numeric_limits<double>::infinity();
  bool any_unit = false;
  // each "(unit)" of the label; a unit in the table sets its span, any other the relative one
  for (size_t open = y_label.find('('); open != std::string::npos;
       open = y_label.find('(', open + 1)) {
    const size_t close = y_label.find(')', open);
    if (close == std::string::npos) break;
    const std::string unit = y_label.substr(open + 1, close - open - 1);
    any_unit = true;
    span = std::min(span, unit == "deg" ? kMinimumSpanDeg
                          : unit == "m" ? kMinimumSpanMetres
                                        : relative);
  }
  return any_unit ? span : relative;
}

AxisRange widenToSpan(double lo, double hi, double min_span) {
  if (hi - lo >= min_span) return {lo, hi};
  const double centre = 0.5 * (lo + hi);
  return {centre - 0.5 * min_span, centre + 0.5 * min_span};
}

double calcMagnitude(const std::vector<PlotSeries>& series) {
  double magnitude = 0.0;
  for (const PlotSeries& s : series) {
    for (const double y : s.y)
      if (std::isfinite(y)) magnitude = std::max(magnitude, std::abs(y));
  }
  return magnitude;
}

}  // namespace shipmotion
