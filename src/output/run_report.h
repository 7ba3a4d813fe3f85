// report.html of a run: what happened, the scenario, the loading condition, the time
// histories, the comparison with the analytical models and the events.
#pragma once

#include <vector>

#include "src/output/report.h"
#include "src/output/run_summary.h"

namespace shipmotion {

std::vector<ReportSection> makeRunReport(const RunRecord& run);

}  // namespace shipmotion
