// ctest-labels: unit
// The replay's data: which rows become frames, and which wave components are drawn. The sea
// replay.js draws, zeta = sum a cos(kx x + ky y - omega t + phase) over the picked
// components, is summed here by hand and compared with the wave model's own elevation
// (src/waves/wave_field.h); the browser test checks replay.js against timeseries.csv.
#include "src/output/replay_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace shipmotion {
namespace {

// the replay's formula for the drawn components (ramp left out: the fields have none)
double drawnElevation(const std::vector<WaveComponent>& drawn, double x, double y, double t) {
  double zeta = 0.0;
  for (const WaveComponent& c : drawn)
    zeta += c.amplitude * std::cos(c.wave_number * std::cos(c.heading) * x +
                                   c.wave_number * std::sin(c.heading) * y - c.omega * t + c.phase);
  return zeta;
}

WaveField jonswap(int components) {
  IrregularSea sea;
  sea.Hs = 2.0;
  sea.Tp = 9.0;
  sea.heading = 2.0;  // rad: oblique, so that x and y both enter
  sea.components = components;
  sea.seed = 3;
  return makeIrregularWaveField(sea);
}

TEST(ReplayData, FramesTakeEveryStrideThRowAndTheLast) {
  EXPECT_EQ(pickReplayFrames(0, 10), std::vector<size_t>{});
  EXPECT_EQ(pickReplayFrames(4, 10), (std::vector<size_t>{0, 1, 2, 3}));
  // 11 rows in at most 5 frames: stride ceil(11 / 5) = 3, and the last row
  EXPECT_EQ(pickReplayFrames(11, 5), (std::vector<size_t>{0, 3, 6, 9, 10}));
  EXPECT_EQ(pickReplayFrames(10, 5), (std::vector<size_t>{0, 2, 4, 6, 8, 9}));
}

TEST(ReplayData, AllComponentsDrawnGiveTheModelsSea) {
  const WaveField sea = jonswap(20);
  const std::vector<WaveComponent> drawn = pickReplayWaveComponents(sea, kReplayMaxWaveComponents);
  ASSERT_EQ(drawn.size(), 20u);
  // the same sum in another order: equal to round-off of a sum of 20 terms of < 1 m
  for (const double t : {0.0, 13.7, 250.0})
    for (const double x : {-40.0, 0.0, 65.0})
      EXPECT_NEAR(drawnElevation(drawn, x, 0.5 * x - 3.0, t),
                  sea.calcElevation(x, 0.5 * x - 3.0, t), 1e-12)
          << "t = " << t << ", x = " << x;
}

TEST(ReplayData, ACappedSeaKeepsTheLargestComponents) {
  const WaveField sea = jonswap(100);
  const std::vector<WaveComponent> drawn = pickReplayWaveComponents(sea, kReplayMaxWaveComponents);
  ASSERT_EQ(drawn.size(), kReplayMaxWaveComponents);
  double smallest_drawn = drawn.back().amplitude, dropped = 0.0, largest_dropped = 0.0;
  for (const WaveComponent& c : sea.getComponents()) {
    bool kept = false;
    for (const WaveComponent& d : drawn) kept = kept || (d.omega == c.omega && d.phase == c.phase);
    if (!kept) {
      dropped += c.amplitude;
      largest_dropped = std::max(largest_dropped, c.amplitude);
    }
  }
  EXPECT_GE(smallest_drawn, largest_dropped);
  // what is not drawn changes the elevation by at most the sum of the dropped amplitudes
  for (const double t : {5.0, 77.0})
    EXPECT_LE(std::abs(drawnElevation(drawn, 10.0, -20.0, t) - sea.calcElevation(10.0, -20.0, t)),
              dropped + 1e-12);
}

}  // namespace
}  // namespace shipmotion
