// Issue 12, "Benchmark": the cost per force evaluation of mooring lines and fenders.
//
// (a) BM_LinesAndFenders/N: N mooring lines (alternately linear and on a three-point
//     load-extension table, all taut, with damping) and N fenders (table, with friction,
//     all compressed) evaluated as HullLoads on one hull motion: the time of one evaluation
//     of all 2 N elements (counter per_element: the time per line or fender).
// (b) BM_ShipSystemEvaluation/M: the whole force evaluation of the box barge of
//     bench/bench_barge.h (hydrostatics of the box mesh, damping, added mass, gravity)
//     realized to Acceleration stage, with M = 0 or the quay-loading demo's 6 lines and
//     2 fenders (M = 1): the share of the moorings in one evaluation.
// A benchmark only: no timing in unit tests.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "bench/bench_barge.h"
#include "forces/fender.h"
#include "forces/mooring_line.h"
#include "src/simulation/ship_system.h"

namespace shipmotion {
namespace {

MooringLineParameters makeLine(int i) {
  MooringLineParameters p;
  p.name = "line" + std::to_string(i);
  const double x = -45.0 + 90.0 * (i % 10) / 9.0;
  p.p_B_fairlead = Vector3(x, 10.0, 10.0);
  p.p_W_anchor = Vector3(x + (i % 2 ? 20.0 : -20.0), 25.0, 5.0);
  p.length = 24.5;
  p.curve =
      i % 2 ? ElasticCurve::linear(3e5) : ElasticCurve::table({{0.5, 1e5}, {1.0, 3e5}, {1.5, 6e5}});
  p.damping = 5e4;
  return p;
}

FenderParameters makeFender(int i) {
  FenderParameters p;
  p.name = "fender" + std::to_string(i);
  const double x = -40.0 + 80.0 * (i % 9) / 8.0;
  p.p_W_face = Vector3(x, 9.9, 5.0);
  p.n_W = -Vector3::UnitY();
  p.p_B_contact = Vector3(x, 10.0, 10.0);
  p.curve = ElasticCurve::table({{0.1, 1e5}, {0.3, 5e5}, {0.5, 1.5e6}});
  p.friction = 0.1;
  return p;
}

void BM_LinesAndFenders(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<std::shared_ptr<const HullLoad>> loads;
  for (int i = 0; i < n; ++i) {
    loads.push_back(std::make_shared<MooringLine>(makeLine(i)));
    loads.push_back(std::make_shared<Fender>(makeFender(i)));
  }
  HullMotion motion;
  motion.p_WBo = Vector3(0.01, 0.0, -5.0);
  motion.R_WB = Eigen::AngleAxisd(0.01, Vector3::UnitX()).toRotationMatrix();
  motion.nu << 0.05, -0.02, 0.0, 0.001, 0.0, 0.0005;
  for (auto _ : state) {
    Vector6 sum = Vector6::Zero();
    for (const auto& load : loads) sum += load->calcLoad(motion);
    benchmark::DoNotOptimize(sum);
  }
  // seconds per line or fender (printed with its SI prefix)
  state.counters["per_element"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 2 * n,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LinesAndFenders)->Arg(1)->Arg(8)->Arg(64);

// the quay-loading demo's lines and fenders, as scenarios/quay_loading.yaml sets them at
// the start pose (unstretched lengths from the 50 kN pretension)
void addDemoMooring(VesselModel* model) {
  const struct {
    double x, y, ax, ay, k;
  } lines[] = {{48, 10, 68, 25, 0},    {-48, 10, -68, 25, 0}, {10, 10, -14, 17, 4e5},
               {-10, 10, 14, 17, 4e5}, {30, 10, 30, 25, 3e5}, {-30, 10, -30, 25, 3e5}};
  for (const auto& l : lines) {
    MooringLineParameters p;
    p.name = "line";
    p.p_B_fairlead = Vector3(l.x, l.y, 10.0);
    p.p_W_anchor = Vector3(l.ax, l.ay, 5.0);
    p.curve = l.k > 0 ? ElasticCurve::linear(l.k)
                      : ElasticCurve::table({{0.5, 1e5}, {1.0, 3e5}, {1.5, 6e5}});
    p.length = calcUnstretchedLength(Vector3(l.x, l.y, 5.0), p.p_W_anchor, p.curve, 5e4);
    p.damping = 5e4;
    model->mooring_lines.push_back(std::make_shared<MooringLine>(p));
  }
  for (const double x : {25.0, -25.0}) {
    FenderParameters f = makeFender(0);
    f.p_W_face = Vector3(x, 9.906, 5.0);
    f.p_B_contact = Vector3(x, 10.0, 10.0);
    model->fenders.push_back(std::make_shared<Fender>(f));
  }
}

void BM_ShipSystemEvaluation(benchmark::State& state) {
  VesselModel model = bench::makeBenchBarge(true);
  if (state.range(0) == 1) addDemoMooring(&model);
  ShipSystem ship(model);
  HullPose pose;
  pose.p_WBo = Vector3(0.0, 0.0, -bench::kT);
  Vector6 nu;
  nu << 0.05, -0.02, 0.01, 0.001, 0.0, 0.0005;
  SimTK::State s = ship.makeState(pose, nu);
  for (auto _ : state) {
    s.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
    ship.getSystem().realize(s, SimTK::Stage::Acceleration);
    benchmark::DoNotOptimize(s.getUDot()[0]);
  }
}
BENCHMARK(BM_ShipSystemEvaluation)->Arg(0)->Arg(1);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
