// The data block of replay.html (src/output/report_replay.h): a JSON object that replay.js
// draws from. Keys: name; hull {vertices, triangles} from the mesh (m in B); frames {t, x, y,
// z, roll, pitch, yaw, draft} at the picked rows (s, m, rad); cargo[] {name, p, size, load,
// unload, ship_crane, lift}; tanks[] {name, centre, size, volume per frame}; cranes[]
// {name, pedestal, tip per frame (m in B, x y z interleaved)}; lifts[] {item, crane, start,
// end, release, hook and load per frame (m in W, interleaved; the wire's ends)}; waves {type,
// components [[a, omega, kx, ky, phase]...], components_total, dropped_amplitude, ramp_time}
// with elevation zeta = r(t) sum a cos(kx x + ky y - omega t + phase) (src/waves/wave_field.h).
#pragma once

#include <string>
#include <vector>

#include "src/output/run_summary.h"
#include "src/waves/wave_field.h"

namespace shipmotion {

// the replay draws at most this many wave components (the largest amplitudes), so that a
// 121 x 121 vertex water surface still moves at the screen's frame rate
constexpr size_t kReplayMaxWaveComponents = 32;

// the wave components drawn: the `max_components` of largest amplitude, largest first
std::vector<WaveComponent> pickReplayWaveComponents(const WaveField& waves, size_t max_components);

// the rows drawn: every stride-th row (stride = ceil(rows / max_frames)) and the last
std::vector<size_t> pickReplayFrames(size_t rows, size_t max_frames);

// the JSON object described above, numbers with 7 significant digits
std::string makeReplayJson(const RunRecord& run, size_t max_frames);

}  // namespace shipmotion
