// Cost of one Froude-Krylov load evaluation (forces/wave_load.h) on the box barge (12
// triangles) and a Wigley hull (2638 triangles), in a regular sea and in a 100-component
// JONSWAP sea. CPU time per evaluation, one core:
//                         refined mesh, 7-point rule   exact per triangle + waterline band
//   box, regular                 73 us                        10 us
//   box, 100 components         136 ms                       0.47 ms
//   Wigley, regular             435 us                       240 us
//   Wigley, 100 components       82 ms                        22 ms
// The exact integrals cost (triangles below z = 0) x (components); the band costs its
// waterline cells. "panels" is the count of hull triangles integrated exactly.
#include <benchmark/benchmark.h>

#include <memory>

#include "forces/wave_load.h"

namespace shipmotion {
namespace {

std::shared_ptr<WaveField> regularSea() {
  RegularWave wave;
  wave.amplitude = 1.0;
  wave.period = 8.0;  // 100 m
  wave.heading = degToRad(150.0);
  return std::make_shared<WaveField>(makeRegularWaveField(wave));
}

std::shared_ptr<WaveField> irregularSea() {
  IrregularSea sea;
  sea.Hs = 3.0;
  sea.Tp = 10.0;
  sea.components = 100;
  sea.heading = degToRad(150.0);
  return std::make_shared<WaveField>(makeIrregularWaveField(sea));
}

void runLoad(benchmark::State& state, const HullMesh& mesh, double draft,
             std::shared_ptr<WaveField> field) {
  const FroudeKrylovLoad load(std::make_shared<HullMesh>(mesh), std::move(field), 1025.0);
  HullMotion motion;
  motion.p_WBo = Vector3(0.0, 0.0, -draft);
  double t = 0.0;
  for (auto _ : state) {
    motion.time = t;
    benchmark::DoNotOptimize(load.calcLoad(motion));
    t += 0.1;
  }
  state.counters["panels"] = static_cast<double>(load.getPanelCount());
  state.counters["panel_size_m"] = load.getPanelSize();
}

void BM_BoxRegular(benchmark::State& state) {
  runLoad(state, makeBoxHull(100, 20, 10), 5.0, regularSea());
}
void BM_BoxIrregular100(benchmark::State& state) {
  runLoad(state, makeBoxHull(100, 20, 10), 5.0, irregularSea());
}
void BM_WigleyRegular(benchmark::State& state) {
  runLoad(state, makeWigleyHull(100, 10, 6.25, 10), 6.25, regularSea());
}
void BM_WigleyIrregular100(benchmark::State& state) {
  runLoad(state, makeWigleyHull(100, 10, 6.25, 10), 6.25, irregularSea());
}

BENCHMARK(BM_BoxRegular)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoxIrregular100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WigleyRegular)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WigleyIrregular100)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
