// The report's motion plots of a run: roll, heave and pitch of the simulation and of the
// analytical models over the whole run and, where model A is drawn, over the early times
// where model A can hold.
#pragma once

#include <string>
#include <vector>

#include "src/output/report.h"
#include "src/output/run_summary.h"

namespace shipmotion {

// a number for a sentence: three significant digits
std::string formatShort(double value);

// one curve of a motion plot, at the plot's times
struct MotionCurve {
  std::string name;
  std::vector<double> y;
  bool grows = false;  // model A: no restoring, grows without bound; does not set the y-range
  int colour = -1;     // palette index (report.h); -1: by role (simulation, model A, model B)
};

// a time history of one motion over t <= t_to (the whole run when t_to is the last time).
// With model A among the curves, the y-range is that of the others (the simulation, model
// B) with a 10 % margin and at least the unit's minimum span (axis_range.h), model A is
// clipped to it, and the caption says when it leaves.
ReportPlot makeMotionPlot(const std::string& title, const std::string& y_label,
                          const std::vector<double>& time, const std::vector<MotionCurve>& curves,
                          double t_to, std::string caption);

// roll, heave and pitch plots of the run (each followed by its early-time plot when model A
// is among the curves)
std::vector<ReportBlock> makeMotionPlots(const RunRecord& run);

}  // namespace shipmotion
