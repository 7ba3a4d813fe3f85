// The y-range of a report plot: at least a minimum span, so that integrator noise on a flat
// series (1e-5 deg of pitch) is drawn flat instead of filling the axis like an oscillation.
// The span is per unit, the smallest change a naval architect reads on that quantity:
//   deg: 0.01 deg (a precision inclinometer's resolution: the paper's figures, 0.005 to
//        0.08 deg, keep their shape; noise of 1e-5 deg stays flat)
//   m:   0.01 m (a draft mark read to the centimetre)
//   any other unit (kN, t, ...): 1 % of the largest |value| of the plot, and at least 1 of
//   the unit (a load cell's accuracy)
#pragma once

#include <string>
#include <vector>

#include "src/output/report.h"

namespace shipmotion {

constexpr double kMinimumSpanDeg = 0.01;       // deg
constexpr double kMinimumSpanMetres = 0.01;    // m
constexpr double kMinimumSpanRelative = 0.01;  // of the largest |value|, other units

// the minimum y span of a plot whose axis label is y_label ("roll (deg)", "draft (m)",
// "tension (kN)"; the units are the parenthesised words, the smallest span of those it names
// wins) and whose largest finite |y| is magnitude
double calcMinimumSpan(const std::string& y_label, double magnitude);

// [lo, hi] widened about its centre to min_span when narrower, else unchanged
AxisRange widenToSpan(double lo, double hi, double min_span);

// the largest finite |y| of the plot's series (0 when there is none)
double calcMagnitude(const std::vector<PlotSeries>& series);

}  // namespace shipmotion
