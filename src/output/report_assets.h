// The report's scripts and style sheets, compiled into the program from third_party/
// (uPlot, three.js) and src/output/*.js by cmake/report_assets.cmake: "uplot.js",
// "uplot.css", "three.js", "report_plots.js", "replay.js". Internal: an unknown name aborts
// through std::logic_error (a bug, not input).
#pragma once

#include <string>

namespace shipmotion {

const std::string& reportAsset(const std::string& name);

}  // namespace shipmotion
