// ctest-labels: regression
// `compare`'s frequency-domain model on scenarios/sphere_regular_waves.yaml (the Capytaine
// sphere of ../shared/reference/bem/capytaine-sphere in regular 8 s head waves): over the
// steady part its heave follows the Simbody run within the 1 % and 2 deg the sphere's RAO
// tests show (tests/hydrodynamics/sphere_time_domain_test.cpp), and it is the heave RAO
// F3 / (C33 - w^2 (M + A33) - i w B33) of the same file, computed here as a 1-DOF formula.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "src/output/comparison.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"
#include "src/waves/wave_field.h"
#include "tests/support/deliberate_skip.h"

namespace shipmotion {
namespace {

const std::string kBemDir = SHIPMOTION_SOURCE_DIR "/../shared/reference/bem/capytaine-sphere";
const std::string kScenario = SHIPMOTION_SOURCE_DIR "/scenarios/sphere_regular_waves.yaml";

struct SphereCompare {
  Scenario scenario;
  ScenarioModel model;
  SimulationResult result;
  ComparisonResult comparison;
};

SphereCompare runSphere(const std::string& duration_override = "") {
  Scenario scenario = readScenario(kScenario);
  if (!duration_override.empty()) scenario.simulation.duration = std::stod(duration_override);
  SphereCompare run{scenario, buildScenarioModel(scenario), {}, {}};
  ShipSystem ship(run.model.vessel);
  run.result = simulate(ship, run.model.options);
  run.comparison = compareWithModels(run.scenario, run.model, run.result.rows);
  return run;
}

const ModelRun* findModel(const ComparisonResult& comparison, const std::string& name) {
  for (const ModelRun& run : comparison.models) {
    if (run.name == name) return &run;
  }
  return nullptr;
}

// least-squares fit of y = c0 + Re(Y e^(-i w t)) over the rows from t0: Y
std::complex<double> fitHarmonic(const std::vector<double>& time, const std::vector<double>& y,
                                 double w, double t0) {
  std::vector<int> rows;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] >= t0 - 1e-9) rows.push_back(static_cast<int>(i));
  }
  Eigen::MatrixXd basis(rows.size(), 3);
  Eigen::VectorXd values(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double t = time[rows[r]];
    basis.row(r) << 1.0, std::cos(w * t), std::sin(w * t);
    values(r) = y[rows[r]];
  }
  const Eigen::Vector3d c = basis.colPivHouseholderQr().solve(values);
  return {c(1), c(2)};
}

TEST(FrequencyDomainComparison, SphereHeaveFollowsTheSimulationOverTheSteadyPart) {
  if (!std::filesystem::exists(kBemDir)) SHIPMOTION_SKIP() << kBemDir << " is absent";
  const SphereCompare run = runSphere();
  ASSERT_EQ(run.result.stop_reason, StopReason::kCompleted) << run.result.stop_message;
  ASSERT_TRUE(hasFrequencyDomainModel(run.scenario));
  const ModelRun* fd = findModel(run.comparison, "frequency_domain");
  ASSERT_NE(fd, nullptr);
  ASSERT_TRUE(fd->error.empty()) << fd->error;
  // the steady part: the 16 s ramp-in and four periods of the 8 s wave
  EXPECT_DOUBLE_EQ(fd->applies_from, 16.0 + 4.0 * 8.0);
  const double T = 8.0, w = 2.0 * kPi / T, a = 0.2;  // the scenario's wave
  std::vector<double> sim, model;
  for (std::size_t i = 0; i < run.comparison.time.size(); ++i) {
    sim.push_back(run.comparison.simulation[i][2]);
    model.push_back(fd->motion[i][2]);
    if (run.comparison.time[i] < fd->applies_from - 1e-9) {
      EXPECT_TRUE(std::isnan(model.back()));
    }
  }
  const std::complex<double> Zs = fitHarmonic(run.comparison.time, sim, w, fd->applies_from);
  const std::complex<double> Zf = fitHarmonic(run.comparison.time, model, w, fd->applies_from);
  std::printf(
      "heave amplitude: simulation %.5f m, frequency domain %.5f m; phase %.2f / %.2f deg\n",
      std::abs(Zs), std::abs(Zf), radToDeg(std::arg(Zs)), radToDeg(std::arg(Zf)));
  EXPECT_NEAR(std::abs(Zs), std::abs(Zf), 0.01 * std::abs(Zf));
  EXPECT_NEAR(radToDeg(std::arg(Zs / Zf)), 0.0, 2.0);
  // pitch (excited through the surge force, which acts 2 m above G) to the same bounds; its
  // lightly damped natural mode keeps a little of the ramp-in's transient
  std::vector<double> pitch_sim, pitch_model;
  double roll_model = 0.0;
  for (std::size_t i = 0; i < run.comparison.time.size(); ++i) {
    pitch_sim.push_back(run.comparison.simulation[i][1]);
    pitch_model.push_back(fd->motion[i][1]);
    if (run.comparison.time[i] >= fd->applies_from)
      roll_model = std::max(roll_model, std::abs(fd->motion[i][0]));
  }
  const std::complex<double> Ps = fitHarmonic(run.comparison.time, pitch_sim, w, fd->applies_from);
  const std::complex<double> Pf =
      fitHarmonic(run.comparison.time, pitch_model, w, fd->applies_from);
  std::printf(
      "pitch amplitude: simulation %.4f deg, frequency domain %.4f deg; phase %.2f / %.2f\n",
      radToDeg(std::abs(Ps)), radToDeg(std::abs(Pf)), radToDeg(std::arg(Ps)),
      radToDeg(std::arg(Pf)));
  EXPECT_GT(radToDeg(std::abs(Pf)), 0.5);  // pitched by the wave, not a trivial zero
  EXPECT_NEAR(std::abs(Ps), std::abs(Pf), 0.01 * std::abs(Pf));
  EXPECT_NEAR(radToDeg(std::arg(Ps / Pf)), 0.0, 2.0);
  // head seas on a sphere: no roll (round-off of the data's tiny asymmetry only)
  EXPECT_LT(radToDeg(roll_model), 1e-6);

  // the 1-DOF heave RAO of the file at the wave's frequency (the sphere's heave is not
  // coupled): Zf against the elevation at the sphere's centre as it drifts,
  // zeta = a cos(k x(t) - w t), fitted as Zs in SphereRao (the model takes the wave's phase
  // at the drifted mean position: a free sphere drifts after the ramp-in, at 0.012 m/s here);
  // C33 is the mesh's (the hydrostatic table), as the run's
  const BemData& data = *run.scenario.vessel.hydrodynamics->data;
  const double M = run.model.initial_loading.mass, C33 = run.model.initial_table.C33;
  const std::complex<double> F = interpolateExcitation(data, w, 0.0)(kHeave);
  const double A = interpolateAddedMass(data, w)(kHeave, kHeave);
  const double B = interpolateRadiationDamping(data, w)(kHeave, kHeave);
  const std::complex<double> rao = F / (C33 - w * w * (M + A) - std::complex<double>(0.0, w * B));
  const double k = solveWaveNumber(w, 50.0);
  std::vector<double> elevation;
  for (const OutputRow& row : run.result.rows)
    elevation.push_back(a * std::cos(k * row.eta[kSurge] - w * row.time));
  const std::complex<double> E = fitHarmonic(run.comparison.time, elevation, w, fd->applies_from);
  std::printf("RAO %.5f, %.2f deg; model %.5f, %.2f deg\n", std::abs(rao), radToDeg(std::arg(rao)),
              std::abs(Zf / E), radToDeg(std::arg(Zf / E)));
  // the surge-heave noise of the data couples a little (below 1e-3 of the diagonal)
  EXPECT_NEAR(std::abs(Zf / E - rao), 0.0, 2e-3 * std::abs(rao));
  // and the run against the same RAO, as SphereRao
  EXPECT_NEAR(std::abs(Zs / E), std::abs(rao), 0.01 * std::abs(rao));

  // comparison.csv: the model's columns, empty (nan) before the steady part
  const CsvTable table = makeComparisonTable(run.comparison);
  const std::vector<std::string>& columns = table.getColumns();
  for (const char* name : {"roll_frequency_domain_deg", "pitch_frequency_domain_deg",
                           "heave_frequency_domain_m", "heave_frequency_domain_diff_m"}) {
    EXPECT_NE(std::find(columns.begin(), columns.end(), name), columns.end()) << name;
  }
  const auto heave_column =
      std::find(columns.begin(), columns.end(), "heave_frequency_domain_m") - columns.begin();
  EXPECT_EQ(table.getRow(0)[heave_column], "nan");
  EXPECT_NE(table.getRow(table.getRowCount() - 1)[heave_column], "nan");
  // its error metrics over the steady part only
  int steady = 0;
  for (const ErrorMetric& m : run.comparison.metrics) {
    if (m.model != "frequency_domain") continue;
    EXPECT_EQ(m.window, "steady_state");
    EXPECT_DOUBLE_EQ(m.t_start, fd->applies_from);
    if (m.channel == "heave_m") {
      EXPECT_LT(m.max_abs, 0.045 * std::abs(Zf));  // 1 % + 2 deg (0.035)
    }
    ++steady;
  }
  EXPECT_EQ(steady, 3);
}

// a run that ends before its steady part: the model is not drawn and says why
TEST(FrequencyDomainComparison, RunEndingBeforeTheSteadyPartSaysSo) {
  if (!std::filesystem::exists(kBemDir)) SHIPMOTION_SKIP() << kBemDir << " is absent";
  const SphereCompare run = runSphere("30");
  const ModelRun* fd = findModel(run.comparison, "frequency_domain");
  ASSERT_NE(fd, nullptr);
  EXPECT_NE(fd->error.find("before its steady part (from t = 48 s)"), std::string::npos)
      << fd->error;
  const CsvTable table = makeComparisonTable(run.comparison);
  const std::vector<std::string>& columns = table.getColumns();
  EXPECT_EQ(std::find(columns.begin(), columns.end(), "heave_frequency_domain_m"), columns.end());
}

}  // namespace
}  // namespace shipmotion
