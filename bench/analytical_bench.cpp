// evaluation rates of the analytical models A (paper eqs. 2-3) and B (linearised restoring),
// one core, batched over a time array.
#include <benchmark/benchmark.h>

#include <vector>

#include "src/analytic/box_barge.h"
#include "src/analytic/linear_model.h"
#include "src/analytic/paper_model.h"
#include "src/core/time_function.h"

namespace shipmotion {
namespace {

std::vector<double> timeGrid(size_t n, double t_end) {
  std::vector<double> t(n);
  for (size_t k = 0; k < n; ++k) t[k] = t_end * static_cast<double>(k) / static_cast<double>(n);
  return t;
}

PaperModelInput shipWithLoads(TimeFunctionPtr M_kr) {
  PaperModelInput in;
  in.V = 1.0e5;
  in.m = in.rho * in.V;
  in.m_z = 0.8 * in.m;
  in.L_xx = in.m * 11.2 * 11.2;
  in.L_x = 0.2 * in.L_xx;
  in.L_yy = in.L_zz = in.m * 62.5 * 62.5;
  in.M_kr = std::move(M_kr);
  PaperCargoItem item;
  item.weight = makeConstant(50.0e3 * in.g);
  item.p_GC = Vector3(-20.0, -10.0, 4.0);
  item.lever = leverArmsFromPosition(item.p_GC);
  in.cargo.push_back(item);
  return in;
}

// model A, closed form, constant heeling moment: x = S(t)/D
void BM_ModelAClosedFormConstant(benchmark::State& state) {
  const PaperModel model(shipWithLoads(makeConstant(5.0e5)));
  const std::vector<double> t = timeGrid(static_cast<size_t>(state.range(0)), 60.0);
  std::vector<double> out(t.size());
  for (auto _ : state) {
    model.calcDisplacementBatch(kRoll, t.data(), out.data(), t.size());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(t.size()));
}
BENCHMARK(BM_ModelAClosedFormConstant)->Arg(4096);

// model A, closed form, ramp plus sine heeling moment
void BM_ModelAClosedFormRampSine(benchmark::State& state) {
  const PaperModel model(
      shipWithLoads(makeSum({makeRamp(2.0, 10.0, 0.0, 5.0e5), makeSine(1.0e5, 8.0, 0.3, 0.0)})));
  const std::vector<double> t = timeGrid(static_cast<size_t>(state.range(0)), 60.0);
  std::vector<double> out(t.size());
  for (auto _ : state) {
    model.calcDisplacementBatch(kRoll, t.data(), out.data(), t.size());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(t.size()));
}
BENCHMARK(BM_ModelAClosedFormRampSine)->Arg(4096);

// model A, all six dofs with rates (MotionHistory), counting dof-evaluations
void BM_ModelAMotionHistory(benchmark::State& state) {
  const PaperModel model(shipWithLoads(makeRamp(2.0, 10.0, 0.0, 5.0e5)));
  const std::vector<double> t = timeGrid(static_cast<size_t>(state.range(0)), 60.0);
  for (auto _ : state) benchmark::DoNotOptimize(model.calcMotion(t));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(t.size()) * 6);
}
BENCHMARK(BM_ModelAMotionHistory)->Arg(4096);

BoxBargeInput barge() {
  BoxBargeInput in;
  in.damping_ratio << 0, 0, 0.2, 0.05, 0.2, 0;
  in.added_mass_fraction << 0.05, 0.8, 0.8, 0.2, 0.8, 0.3;
  BoxBargeCargo item;
  item.mass = 3.0e5;
  item.p_BC = Vector3(-20.0, -6.0, 9.0);
  item.time = 5.0;
  item.duration = 10.0;
  in.cargo = {item};
  in.external[kRoll] = makeSine(1.0e5, 8.0, 0.0, 5.0e5);
  return in;
}

// model B, closed-form Duhamel, roll under a cargo ramp, a constant and a sinusoidal moment
void BM_ModelBClosedFormRoll(benchmark::State& state) {
  const LinearModel model(buildBoxBarge(barge()).input);
  const std::vector<double> t = timeGrid(static_cast<size_t>(state.range(0)), 60.0);
  std::vector<double> out(t.size());
  for (auto _ : state) {
    model.calcDisplacementBatch(kRoll, t.data(), out.data(), t.size());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(t.size()));
}
BENCHMARK(BM_ModelBClosedFormRoll)->Arg(4096);

// model B, all six dofs with rates, counting dof-evaluations
void BM_ModelBMotionHistory(benchmark::State& state) {
  const LinearModel model(buildBoxBarge(barge()).input);
  const std::vector<double> t = timeGrid(static_cast<size_t>(state.range(0)), 60.0);
  for (auto _ : state) benchmark::DoNotOptimize(model.calcMotion(t));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(t.size()) * 6);
}
BENCHMARK(BM_ModelBMotionHistory)->Arg(4096);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
