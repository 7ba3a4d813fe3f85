// computeSubmerged cost per call and per triangle, at a heeled and trimmed pose that cuts
// the hull through the waterline.
#include <benchmark/benchmark.h>

#include "src/geometry/hull_mesh.h"
#include "src/hydrostatics/equilibrium.h"
#include "src/hydrostatics/hydrostatics.h"

namespace shipmotion {
namespace {

void runSubmerged(benchmark::State& state, const HullMesh& mesh, double draft) {
  HullPose pose;
  pose.R_WB = rotationFromRollPitch(degToRad(15.0), degToRad(1.0));
  pose.p_WBo = Vector3(0.0, 0.0, -draft);
  for (auto _ : state) {
    SubmergedProperties sub = computeSubmerged(mesh, pose);
    benchmark::DoNotOptimize(sub);
  }
  const double triangles = static_cast<double>(mesh.triangles.size());
  state.counters["triangles"] = triangles;
  // seconds per triangle, shown by the library in ns
  state.counters["per_triangle"] =
      benchmark::Counter(triangles * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_SubmergedBox12(benchmark::State& state) {
  static const HullMesh box = makeBoxHull(100, 20, 10);
  runSubmerged(state, box, 5.0);
}
BENCHMARK(BM_SubmergedBox12);

void BM_SubmergedWigley(benchmark::State& state) {
  static const HullMesh wigley = makeWigleyHull(100, 10, 6.25, 10, 40, 10);
  runSubmerged(state, wigley, 6.25);
}
BENCHMARK(BM_SubmergedWigley);

void BM_SubmergedFineWigley(benchmark::State& state) {
  // 100 x 16 panels over the draft plus 10 above: about 10,000 triangles
  static const HullMesh wigley = makeWigleyHull(100, 10, 6.25, 10, 100, 16);
  runSubmerged(state, wigley, 6.25);
}
BENCHMARK(BM_SubmergedFineWigley);

void BM_EquilibriumWigley(benchmark::State& state) {
  static const HullMesh wigley = makeWigleyHull(100, 10, 6.25, 10, 40, 10);
  const double mass = 1025.0 * 4 * 100 * 10 * 6.25 / 9;
  for (auto _ : state) {
    FloatingEquilibrium eq = findEquilibrium(wigley, mass, Vector3(1.0, -0.1, 3.0));
    benchmark::DoNotOptimize(eq);
  }
}
BENCHMARK(BM_EquilibriumWigley);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
