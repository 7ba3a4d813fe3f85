// Cost of one Froude-Krylov load evaluation (forces/wave_load.h) on the box barge (12
// triangles), a Wigley hull (2638 triangles) and a finer Wigley mesh of 10,398 triangles
// written to an STL file and read back (standing for a user's STL hull), in a regular sea and
// in a 100-component JONSWAP sea; the fast path (calcLoad) beside the reference path
// (calcLoadReference, the per-triangle, per-component integrals) in the same program, so the
// ratio is measured side by side. CPU time per evaluation, one core; counters: hull triangles
// ("panels"), triangles with a vertex below z = 0 ("wetted"), and the time per wetted triangle
// and component ("ns_per_tri_comp", printed with a unit "s" by the inverted rate: read ns).
// The `Threads1` / `Threads2` pairs run the fast path with one thread and with the load's
// helper thread (WaveLoadOptions::threads) and report wall time ("Time") beside the CPU time
// of the whole process ("CPU"), so the pair shows what the second core gives; they include the
// sea of bench/wigley_jonswap_60s.yaml (head seas, Hs 2 m, Tp 9 s, the hull at its design
// draft: a waterline on a row of vertices, many slivers).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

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

// the sea of bench/wigley_jonswap_60s.yaml (bench/wigley_run.sh), at full amplitude
std::shared_ptr<WaveField> runSea() {
  IrregularSea sea;
  sea.Hs = 2.0;
  sea.Tp = 9.0;
  sea.gamma = 3.3;
  sea.components = 100;
  sea.seed = 42;
  sea.heading = kPi;
  return std::make_shared<WaveField>(makeIrregularWaveField(sea));
}

const HullMesh& boxHull() {
  static const HullMesh mesh = makeBoxHull(100, 20, 10);
  return mesh;
}
const HullMesh& wigleyHull() {
  static const HullMesh mesh = makeWigleyHull(100, 10, 6.25, 10);
  return mesh;
}
// a Wigley hull of 10,398 triangles, through an STL file as a user's hull would come
const HullMesh& stlHull() {
  static const HullMesh mesh = [] {
    const std::string path =
        (std::filesystem::temp_directory_path() / "shipmotion_wave_load_bench.stl").string();
    writeStlBinary(makeWigleyHull(100, 10, 6.25, 10, 80, 20), path);
    HullMesh read = readStl(path);
    std::remove(path.c_str());
    return read;
  }();
  return mesh;
}

enum class Path { kFast, kReference };

void runLoad(benchmark::State& state, const HullMesh& mesh, double draft,
             std::shared_ptr<WaveField> field, Path path, int threads = 1) {
  const size_t components = field->getComponents().size();
  WaveLoadOptions options;
  options.threads = threads;
  const FroudeKrylovLoad load(std::make_shared<HullMesh>(mesh), std::move(field), 1025.0, options);
  HullMotion motion;
  motion.p_WBo = Vector3(0.0, 0.0, -draft);
  size_t wetted = 0;
  for (const auto& t : mesh.triangles) {
    bool wet = false;
    for (int i : t) wet = wet || mesh.vertices[i].z() - draft < 0.0;
    wetted += wet ? 1 : 0;
  }
  double t = 0.0;
  for (auto _ : state) {
    motion.time = t;
    benchmark::DoNotOptimize(path == Path::kFast ? load.calcLoad(motion)
                                                 : load.calcLoadReference(motion));
    t += 0.1;
  }
  state.counters["panels"] = static_cast<double>(load.getPanelCount());
  state.counters["wetted"] = static_cast<double>(wetted);
  state.counters["ns_per_tri_comp"] = benchmark::Counter(
      1e-9 * static_cast<double>(state.iterations()) * double(wetted) * double(components),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_BoxRegular(benchmark::State& s) { runLoad(s, boxHull(), 5.0, regularSea(), Path::kFast); }
void BM_BoxRegularReference(benchmark::State& s) {
  runLoad(s, boxHull(), 5.0, regularSea(), Path::kReference);
}
void BM_BoxIrregular100(benchmark::State& s) {
  runLoad(s, boxHull(), 5.0, irregularSea(), Path::kFast);
}
void BM_BoxIrregular100Reference(benchmark::State& s) {
  runLoad(s, boxHull(), 5.0, irregularSea(), Path::kReference);
}
void BM_WigleyRegular(benchmark::State& s) {
  runLoad(s, wigleyHull(), 6.25, regularSea(), Path::kFast);
}
void BM_WigleyRegularReference(benchmark::State& s) {
  runLoad(s, wigleyHull(), 6.25, regularSea(), Path::kReference);
}
void BM_WigleyIrregular100(benchmark::State& s) {
  runLoad(s, wigleyHull(), 6.25, irregularSea(), Path::kFast);
}
void BM_WigleyIrregular100Reference(benchmark::State& s) {
  runLoad(s, wigleyHull(), 6.25, irregularSea(), Path::kReference);
}
void BM_Stl10kRegular(benchmark::State& s) {
  runLoad(s, stlHull(), 6.25, regularSea(), Path::kFast);
}
void BM_Stl10kRegularReference(benchmark::State& s) {
  runLoad(s, stlHull(), 6.25, regularSea(), Path::kReference);
}
void BM_Stl10kIrregular100(benchmark::State& s) {
  runLoad(s, stlHull(), 6.25, irregularSea(), Path::kFast);
}
void BM_Stl10kIrregular100Reference(benchmark::State& s) {
  runLoad(s, stlHull(), 6.25, irregularSea(), Path::kReference);
}

// one thread and two (wall time and the process's CPU time)
void BM_BoxIrregular100Threads1(benchmark::State& s) {
  runLoad(s, boxHull(), 5.0, irregularSea(), Path::kFast, 1);
}
void BM_BoxIrregular100Threads2(benchmark::State& s) {
  runLoad(s, boxHull(), 5.0, irregularSea(), Path::kFast, 2);
}
void BM_WigleyIrregular100Threads1(benchmark::State& s) {
  runLoad(s, wigleyHull(), 6.25, irregularSea(), Path::kFast, 1);
}
void BM_WigleyIrregular100Threads2(benchmark::State& s) {
  runLoad(s, wigleyHull(), 6.25, irregularSea(), Path::kFast, 2);
}
void BM_WigleyRunSeaThreads1(benchmark::State& s) {
  runLoad(s, wigleyHull(), 6.25, runSea(), Path::kFast, 1);
}
void BM_WigleyRunSeaThreads2(benchmark::State& s) {
  runLoad(s, wigleyHull(), 6.25, runSea(), Path::kFast, 2);
}
void BM_WigleyRunSeaReference(benchmark::State& s) {
  runLoad(s, wigleyHull(), 6.25, runSea(), Path::kReference);
}
void BM_Stl10kIrregular100Threads1(benchmark::State& s) {
  runLoad(s, stlHull(), 6.25, irregularSea(), Path::kFast, 1);
}
void BM_Stl10kIrregular100Threads2(benchmark::State& s) {
  runLoad(s, stlHull(), 6.25, irregularSea(), Path::kFast, 2);
}

BENCHMARK(BM_BoxRegular)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoxRegularReference)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoxIrregular100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoxIrregular100Reference)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WigleyRegular)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WigleyRegularReference)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WigleyIrregular100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WigleyIrregular100Reference)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Stl10kRegular)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Stl10kRegularReference)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Stl10kIrregular100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Stl10kIrregular100Reference)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WigleyRunSeaReference)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoxIrregular100Threads1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_BoxIrregular100Threads2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_WigleyIrregular100Threads1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_WigleyIrregular100Threads2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_WigleyRunSeaThreads1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_WigleyRunSeaThreads2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_Stl10kIrregular100Threads1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_Stl10kIrregular100Threads2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
