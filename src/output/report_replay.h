// replay.html of a run, beside report.html: a 3D replay (three.js, third_party/three) of the
// hull drawn from its mesh, moving as the run's rows say, the cargo items that appear, hang
// from the hook and land on their hand-over times, the ballast tanks' water levels and the
// water surface (calm, or the incident waves), the ship's cranes and the loads on their wires.
// One offline file; replay.js draws it from the data of src/output/replay_data.h.
#pragma once

#include <string>

#include "src/output/run_summary.h"

namespace shipmotion {

// the page; at most max_frames + 1 poses (rows taken at an even stride, and the last row)
std::string renderReplay(const RunRecord& run, size_t max_frames = 5000);

// renders and writes the page atomically
void writeReplay(const std::string& path, const RunRecord& run);

}  // namespace shipmotion
