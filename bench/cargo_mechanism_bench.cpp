// Issue 4, "The Simbody mechanism": the cargo mechanism chosen by measurement. The same
// case is run with two ways of putting a cargo item on board in Simbody, and the
// real-time factor of each is reported.
//
// The case: the box barge of bench/simulation_bench.cpp (100 x 20 x 10 m, draft 5 m,
// KG 6 m, the same damping coefficients) WITHOUT added mass (A = 0), so that the comparison
// is of the engine mechanism only: the project's added-mass correction (VesselForce) has no
// counterpart in the stand-alone system below. Hydrostatics + linear damping + gravity;
// three 50 t items (12.2 x 2.44 x 2.59 m blocks) placed instantly (duration 0) at t = 60,
// 180 and 300 s at (-30, 5, 11.3), (0, -3, 11.3), (30, 2, 11.3) m in B; 1 h simulated,
// RK-Merson at accuracy 1e-6, one output row every 1 s (the hull's motion and its
// submerged geometry, as the simulator's rows need).
//
// (a) BM_WeldSlots: the project's mechanism, ShipSystem + simulate() with a CargoPlan:
//     zero-mass MobilizedBody::Weld slots on the hull whose masses are set at the events,
//     topology re-realized, state carried over, integrator re-initialized.
// (b) BM_FreeBodies: a stand-alone Simbody system built here: the hull a MobilizedBody::Free
//     with shipmotion::addHydrostaticForce and addDampingForce and Force::Gravity, each item
//     a MobilizedBody::Free body with its real mass from the start. Before its load time an
//     item is held fixed in space by a Constraint::Weld to Ground at the place its on-board
//     position had at t = 0 (Ground carries its weight, so its weight acts on the hull only
//     after attachment, as in (a)); a second Constraint::Weld to the hull at its on-board
//     position is disabled. At the load event, on a copy of the state, the Ground weld is
//     disabled, the hull weld enabled, the item's q set to its on-board pose, then:
//       matched:         the item's u set to the hull's rigid motion at its centre (it
//                        arrives moving with the hull, m dv/dt = F, the physics of (a));
//                        System::project() then only cleans up round-off;
//       catch_project:   the item's u left at rest; System::project() makes the velocities
//                        consistent (a least-squares change, not momentum-conserving);
//       catch_impulse:   the item's u left at rest; the mass-weighted constraint impulse
//                        (solveForConstraintImpulses, multiplyByGTranspose, multiplyByMInv)
//                        makes them consistent, conserving momentum (an inelastic catch).
//     The catch variants are different physics from (a) (the item brings no momentum) but
//     end at the same static equilibrium.
//
// Counters: rtf = simulated / wall time of one run (rtf_cpu: / its thread CPU time, as the
// machine may be shared), steps, evaluations (of the loads: run_info.force_evaluations; the
// free-body case in code, the integrator's realizations), final_heel (rad,
// roll at t = 3600 s), and for (b): max_heel_diff (rad, the largest |heel_b - heel_a| over
// the 3601 rows; (a) is run once, untimed, for this; max_heel_diff_at: its time, s),
// final_heel_diff (heel_b - heel_a at
// t = 3600 s), projections, and momentum_change (the largest relative change of the
// system's linear momentum across an event). A benchmark only: no timing in unit tests.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_barge.h"
#include "forces/damping_force.h"
#include "forces/hull_load_force.h"
#include "forces/hydrostatic_force.h"
#include "src/simulation/simulator.h"

namespace shipmotion {
namespace {

using bench::kD;
using bench::kG;
using bench::kKG;
using bench::kRho;
using bench::kT;
constexpr double kDuration = 3600, kOutputInterval = 1.0, kAccuracy = 1e-6;
constexpr std::size_t kItems = 3;
constexpr double kLoadTimes[kItems] = {60.0, 180.0, 300.0};

// the barge of simulation_bench, A = 0 (same damping coefficients, which there are sized
// with the added roll inertia).
VesselModel makeBargeWithoutAddedMass() { return bench::makeBenchBarge(false); }

std::vector<CargoItem> makeItems() { return bench::makeBenchItems(kLoadTimes, 0.0); }

// CPU time of this thread (s): the machine may be shared, so rtf_cpu is reported beside rtf
double threadCpuTime() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

SimTK::Transform initialHullPose() { return SimTK::Transform(SimTK::Vec3(0, 0, -kT)); }

void reportCommon(benchmark::State& state, double wall, double cpu, long steps, long evaluations,
                  double final_heel) {
  state.counters["rtf"] = kDuration / wall;
  state.counters["rtf_cpu"] = kDuration / cpu;
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["us_per_evaluation"] = 1e6 * wall / static_cast<double>(evaluations);
  state.counters["final_heel"] = final_heel;
}

// ---- (a) the project's mechanism --------------------------------------------------------

struct SlotRun {
  SimulationResult result;
  double cpu = 0.0;          // s
  std::vector<double> heel;  // rad, one per row
};

SlotRun runWeldSlots(ShipSystem& ship) {
  SimulationOptions options;
  options.integrator = "rk_merson";
  options.accuracy = kAccuracy;
  options.duration = kDuration;
  options.output_interval = kOutputInterval;
  options.initial_pose.p_WBo = toEigen(initialHullPose().p());
  SlotRun run;
  const double cpu_start = threadCpuTime();
  run.result = simulate(ship, options);
  run.cpu = threadCpuTime() - cpu_start;
  for (const auto& row : run.result.rows) run.heel.push_back(row.eta[kRoll]);
  return run;
}

VesselModel makeSlotModel() {
  VesselModel model = makeBargeWithoutAddedMass();
  model.cargo = std::make_shared<CargoPlan>(makeItems(), std::vector<BallastTank>{},
                                            std::vector<BallastTransfer>{});
  return model;
}

// the heel history of (a), computed once, for comparison with (b)
const std::vector<double>& referenceHeel() {
  static const std::vector<double> heel = [] {
    ShipSystem ship(makeSlotModel());
    return runWeldSlots(ship).heel;
  }();
  return heel;
}

// A fresh ShipSystem per run: simulate() does not apply the cargo plan at t = 0, so a
// ShipSystem reused after a run starts the next one with the slots as the last event left
// them (all three items on board here), a different case.
void BM_WeldSlots(benchmark::State& state) {
  const VesselModel model = makeSlotModel();
  SlotRun run;
  for (auto _ : state) {
    state.PauseTiming();
    auto ship = std::make_unique<ShipSystem>(model);
    state.ResumeTiming();
    run = runWeldSlots(*ship);
  }
  if (run.result.stop_reason != StopReason::kCompleted) {
    state.SkipWithError(run.result.stop_message.c_str());
    return;
  }
  reportCommon(state, run.result.wall_time, run.cpu, run.result.steps, run.result.force_evaluations,
               run.heel.back());
}

// ---- (b) free item bodies held by Constraint::Weld --------------------------------------

enum class Attach { kMatched, kCatchProject, kCatchImpulse };

class FreeItemSystem {
 public:
  FreeItemSystem()
      : model_(makeBargeWithoutAddedMass()),
        matter_(system_),
        forces_(system_),
        gravity_(forces_, matter_, -SimTK::ZAxis, kG),
        hull_(matter_.Ground(), SimTK::Transform(),
              SimTK::Body::Rigid(toSimbodyMassProperties(model_.lightship)), SimTK::Transform()),
        hydrostatics_(model_.mesh, kRho, kG) {
    addHydrostaticForce(forces_, hull_, model_.mesh, kRho, kG);
    addDampingForce(forces_, hull_, model_.damping);
    const SimTK::Transform X_GB0 = initialHullPose();
    for (const CargoItem& item : makeItems()) {
      MassProperties about_G = item.properties;
      about_G.p_BG = Vector3::Zero();  // the item's body frame is at its G, axes as B
      items_.emplace_back(matter_.Ground(), SimTK::Transform(),
                          SimTK::Body::Rigid(toSimbodyMassProperties(about_G)), SimTK::Transform());
      p_B_items_.push_back(toSimTK(item.properties.p_BG));
      const SimTK::Transform X_BF(p_B_items_.back());
      on_hull_.emplace_back(hull_, X_BF, items_.back(), SimTK::Transform());
      on_hull_.back().setDisabledByDefault(true);
      on_ground_.emplace_back(matter_.Ground(), X_GB0 * X_BF, items_.back(), SimTK::Transform());
    }
    system_.realizeTopology();
  }

  SimTK::State makeInitialState() const {
    SimTK::State state = system_.getDefaultState();
    const SimTK::Transform X_GB0 = initialHullPose();
    hull_.setQToFitTransform(state, X_GB0);
    for (size_t i = 0; i < items_.size(); ++i) {
      items_[i].setQToFitTransform(state, X_GB0 * SimTK::Transform(p_B_items_[i]));
    }
    system_.realize(state, SimTK::Stage::Velocity);
    return state;
  }

  // the state with item i moved from its Ground weld onto the hull
  SimTK::State attach(const SimTK::State& before, size_t i, Attach how) const {
    SimTK::State state = before;
    system_.realize(state, SimTK::Stage::Velocity);
    const SimTK::Transform X_GB = hull_.getBodyTransform(state);
    const SimTK::Vec3 w_GB = hull_.getBodyAngularVelocity(state);
    const SimTK::Vec3 v_GF = hull_.findStationVelocityInGround(state, p_B_items_[i]);
    on_ground_[i].disable(state);
    on_hull_[i].enable(state);
    items_[i].setQToFitTransform(state, X_GB * SimTK::Transform(p_B_items_[i]));
    if (how == Attach::kMatched) {
      items_[i].setUToFitAngularVelocity(state, w_GB);
      items_[i].setUToFitLinearVelocity(state, v_GF);
    }
    system_.realize(state, SimTK::Stage::Position);
    system_.projectQ(state, kAccuracy);
    system_.realize(state, SimTK::Stage::Velocity);
    if (how == Attach::kCatchImpulse) {
      SimTK::Vector impulse, f, du;
      matter_.solveForConstraintImpulses(state, -state.getUErr(), impulse);
      matter_.multiplyByGTranspose(state, impulse, f);
      matter_.multiplyByMInv(state, f, du);
      state.updU() += du;
      system_.realize(state, SimTK::Stage::Velocity);
    }
    system_.projectU(state, kAccuracy);
    system_.realize(state, SimTK::Stage::Velocity);
    return state;
  }

  double linearMomentum(const SimTK::State& state) const {
    system_.realize(state, SimTK::Stage::Velocity);
    return matter_.calcSystemMomentumAboutGroundOrigin(state)[1].norm();
  }

  // the row work of the simulator: the hull's motion and its submerged geometry; the heel
  double recordRow(const SimTK::State& state) const {
    const HullMotion motion = calcHullMotion(state, hull_);
    const SubmergedProperties submerged = hydrostatics_.calcSubmerged(motion);
    benchmark::DoNotOptimize(submerged.volume);
    return rollPitchYawFromRotation(toSimTKRotation(motion.R_WB))[0];
  }

  const SimTK::MultibodySystem& getSystem() const { return system_; }

 private:
  VesselModel model_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::Gravity gravity_;
  SimTK::MobilizedBody::Free hull_;
  HydrostaticLoad hydrostatics_;  // for the rows only; the force is its own element
  std::vector<SimTK::MobilizedBody::Free> items_;
  std::vector<SimTK::Vec3> p_B_items_;
  std::vector<SimTK::Constraint::Weld> on_hull_, on_ground_;
};

struct FreeRun {
  double wall = 0.0, cpu = 0.0;
  long steps = 0, evaluations = 0, projections = 0;
  double momentum_change = 0.0;  // largest relative change across an event
  std::vector<double> heel;
};

FreeRun runFreeBodies(const FreeItemSystem& ship, Attach how) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = threadCpuTime();
  FreeRun run;
  SimTK::RungeKuttaMersonIntegrator integrator(ship.getSystem());
  integrator.setAccuracy(kAccuracy);
  integrator.setFinalTime(kDuration);
  integrator.initialize(ship.makeInitialState());
  const auto addCounts = [&]() {
    run.steps += integrator.getNumStepsTaken();
    run.evaluations += integrator.getNumRealizations();
    run.projections += integrator.getNumProjections();
  };
  run.heel.push_back(ship.recordRow(integrator.getState()));
  const long output_count = static_cast<long>(std::lround(kDuration / kOutputInterval));
  constexpr double kTimeTolerance = 1e-9;
  size_t next_event = 0;
  for (long k = 1; k <= output_count; ++k) {
    const double t_out = k * kOutputInterval;
    for (;;) {
      const double t_event = next_event < kItems ? kLoadTimes[next_event] : SimTK::Infinity;
      const double target = std::min(t_out, t_event);
      while (integrator.getTime() < target - kTimeTolerance) integrator.stepTo(target, t_event);
      if (t_event > t_out + kTimeTolerance) break;
      // the event is applied before the row at its time is taken, as in simulate()
      addCounts();
      const SimTK::State& before = integrator.getState();
      const SimTK::State after = ship.attach(before, next_event, how);
      const double p_before = ship.linearMomentum(before), p_after = ship.linearMomentum(after);
      if (p_before > 1.0) {  // N s; at t = 60 s the hull is at rest
        run.momentum_change =
            std::max(run.momentum_change, std::abs(p_after - p_before) / p_before);
      }
      integrator.initialize(after);
      ++next_event;
    }
    run.heel.push_back(ship.recordRow(integrator.getState()));
  }
  addCounts();
  run.cpu = threadCpuTime() - cpu_start;
  run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return run;
}

void BM_FreeBodies(benchmark::State& state, Attach how) {
  const std::vector<double>& reference = referenceHeel();
  const FreeItemSystem ship;
  FreeRun run;
  for (auto _ : state) run = runFreeBodies(ship, how);
  reportCommon(state, run.wall, run.cpu, run.steps, run.evaluations, run.heel.back());
  state.counters["final_heel_diff"] = run.heel.back() - reference.back();
  double max_diff = 0.0, max_diff_time = 0.0;
  for (size_t k = 0; k < std::min(reference.size(), run.heel.size()); ++k) {
    if (std::abs(run.heel[k] - reference[k]) > max_diff) {
      max_diff = std::abs(run.heel[k] - reference[k]);
      max_diff_time = static_cast<double>(k) * kOutputInterval;
    }
  }
  state.counters["max_heel_diff"] = max_diff;
  state.counters["max_heel_diff_at"] = max_diff_time;
  state.counters["projections"] = static_cast<double>(run.projections);
  state.counters["momentum_change"] = run.momentum_change;
}

BENCHMARK(BM_WeldSlots)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeBodies, matched, Attach::kMatched)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeBodies, catch_project, Attach::kCatchProject)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeBodies, catch_impulse, Attach::kCatchImpulse)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shipmotion

BENCHMARK_MAIN();
