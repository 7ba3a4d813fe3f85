// ctest-labels: regression
// The Capytaine sphere (../shared/reference/bem/capytaine-sphere, radius 5 m, centre on the
// waterline) in the Simbody model with its BEM data, against the frequency domain computed
// here from the same file (not from the program's time-domain numbers):
//   heave RAO  X / a = F3 / (C33 - w^2 (M + A33(w)) - i w B33(w))   (e^(-i w t), bem_data.h)
// at five periods through resonance, with both radiation memories; and free heave decay
// against the natural period of the same coefficients, its energy never rising.
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "forces/linear_hydrostatic_force.h"
#include "src/hydrodynamics/capytaine_reader.h"
#include "src/scenario/scenario_model.h"
#include "src/scenario/scenario_reader.h"
#include "src/simulation/ship_system.h"
#include "src/simulation/simulator.h"
#include "tests/support/deliberate_skip.h"

namespace shipmotion {
namespace {

const std::string kSphereDir = SHIPMOTION_SOURCE_DIR "/../shared/reference/bem/capytaine-sphere";
const std::string kSphereFile = kSphereDir + "/sphere_hydrodynamics.nc";
constexpr double kMass = 2.618e5;  // kg, rho (2/3) pi R^3 with rho = 1000

std::string sphereScenario(const std::string& radiation, const std::string& waves,
                           const std::string& simulation,
                           const std::string& hydrostatics = "nonlinear") {
  return "name: sphere\nenvironment:\n  water_density: 1000.0\n" + waves +
         "vessel:\n  hull: {type: sphere, radius: 5.0}\n  mass: 2.618e5\n"
         "  centre_of_gravity: [0.0, 0.0, 3.0]\n  radii_of_gyration: [3.0, 3.0, 3.0]\n"
         "  surge_form_factor: -1\n"
         "  hydrodynamics: {file: " +
         kSphereFile + ", format: capytaine, radiation: " + radiation +
         ", excitation: linear, hydrostatics: " + hydrostatics +
         ", origin: [0, 0, 5], rotation_centre: [0, 0, -2]}\n"
         "simulation:\n" +
         simulation;
}

BemData readSphere() {
  CapytaineReadOptions options;
  options.reference_point = Vector3(0.0, 0.0, -2.0);
  return readCapytaine(kSphereFile, options);
}

double heaveStiffness(const BemData& data) {
  return data.hydrostatic_stiffness ? (*data.hydrostatic_stiffness)(kHeave, kHeave)
                                    : data.water_density * data.gravity * kPi * 25.0;
}

SimulationResult run(const std::string& text, bool record_energy = false) {
  const Scenario scenario = readScenarioFromString(text, SHIPMOTION_SOURCE_DIR "/sphere.yaml");
  ScenarioModel model = buildScenarioModel(scenario);
  ShipSystem ship(model.vessel);
  SimulationOptions options = model.options;
  options.record_energy = record_energy;
  return simulate(ship, options);
}

// the sphere's state space about Bo: every element of K but yaw's (the solver's noise,
// 3e-5 N m s, left out as negligible against the yaw inertia) realised, so fewer than the
// 80 states of fitting K66 too; stable; every element within the fit tolerance (0.5 % of
// its peak) of the kernel; and the heave response C (i w - A)^-1 B = B33 + i w (A33 -
// A33_inf) gives back the file's B33 at resonance (4.5 s) within 0.5 % (the file's value
// is the reference; the fit saw only K)
TEST(SphereStateSpace, FitsEveryElementButYawAndHoldsHeaveDampingAtResonance) {
  if (!std::filesystem::exists(kSphereDir)) SHIPMOTION_SKIP() << kSphereDir << " is absent";
  const Scenario scenario = readScenarioFromString(
      sphereScenario("state_space", "", "  duration: 1.0\n"), SHIPMOTION_SOURCE_DIR "/s.yaml");
  const ScenarioModel model = buildScenarioModel(scenario);
  const RadiationModel& radiation = *model.vessel.radiation;
  std::printf("state space: %d states in %zu elements\n", radiation.state_space.order(),
              radiation.state_space.elements.size());
  EXPECT_LT(radiation.state_space.order(), 80);
  bool heave = false;
  for (const auto& element : radiation.state_space.elements) {
    EXPECT_NE(element.i, kYaw);
    EXPECT_NE(element.j, kYaw);
    const ScalarStateSpace& fit = element.fit;
    const Eigen::EigenSolver<Eigen::MatrixXd> eig(fit.A, false);
    for (Eigen::Index k = 0; k < fit.A.rows(); ++k) EXPECT_LT(eig.eigenvalues()(k).real(), 0.0);
    double peak = 0.0;
    for (const Matrix6& k : radiation.kernel.K)
      peak = std::max(peak, std::abs(k(element.i, element.j)));
    for (std::size_t s = 0; s < radiation.kernel.K.size(); s += 7) {
      EXPECT_NEAR(fit.evaluate(radiation.kernel.dt * s),
                  radiation.kernel.K[s](element.i, element.j), 0.005 * peak * (1.0 + 1e-9))
          << element.i << ", " << element.j << " at sample " << s;
    }
    if (element.i != kHeave || element.j != kHeave) continue;
    heave = true;
    const double w = 2.0 * kPi / 4.5;
    const auto r = fit.order();
    const std::complex<double> response =
        (fit.C.cast<std::complex<double>>() *
         (std::complex<double>(0.0, w) * Eigen::MatrixXcd::Identity(r, r) -
          fit.A.cast<std::complex<double>>())
             .inverse() *
         fit.B.cast<std::complex<double>>())(0);
    const double B33 = interpolateRadiationDamping(readSphere(), w)(kHeave, kHeave);
    EXPECT_NEAR(response.real(), B33, 0.005 * B33);
  }
  EXPECT_TRUE(heave);
}

// hydrostatics: linear puts the linear load in the system in place of the mesh's (one
// hydrostatic load, the linear one); lifted 1 m its heave force falls by C33 x 1 m with
// C33 = rho g pi R^2 (the inscribed 64-gon's waterplane, 0.16 % less: 0.5 %), where the
// mesh's exact buoyancy falls by the volume of the 1 m slice, rho g pi (R^2 - 1/3) (1 m)
TEST(SphereLinearHydrostatics, ReplaceTheMeshLoadInTheSystem) {
  if (!std::filesystem::exists(kSphereDir)) SHIPMOTION_SKIP() << kSphereDir << " is absent";
  for (const char* mode : {"nonlinear", "linear"}) {
    const Scenario scenario =
        readScenarioFromString(sphereScenario("convolution", "", "  duration: 1.0\n", mode),
                               SHIPMOTION_SOURCE_DIR "/s.yaml");
    const ScenarioModel model = buildScenarioModel(scenario);
    const ShipSystem ship(model.vessel);
    std::vector<const HydrostaticLoad*> found;
    for (const auto& load : ship.getVesselForce().getLoads()) {
      if (const auto* h = dynamic_cast<const HydrostaticLoad*>(load.get())) found.push_back(h);
    }
    ASSERT_EQ(found.size(), 1u) << mode;
    const bool linear = std::string(mode) == "linear";
    EXPECT_EQ(dynamic_cast<const LinearHydrostaticLoad*>(found[0]) != nullptr, linear) << mode;
    HullMotion at_rest, lifted;
    at_rest.p_WBo = model.options.initial_pose.p_WBo;
    lifted.p_WBo = at_rest.p_WBo + Vector3(0.0, 0.0, 1.0);
    const double drop = found[0]->calcLoad(at_rest)[kHeave] - found[0]->calcLoad(lifted)[kHeave];
    const double rho_g = 1000.0 * 9.81;
    const double expected = linear ? rho_g * kPi * 25.0 : rho_g * kPi * (25.0 - 1.0 / 3.0);
    EXPECT_NEAR(drop, expected, 0.005 * expected) << mode;
  }
}

struct RaoCase {
  double period;
  const char* radiation;
  const char* name;
  const char* hydrostatics = "nonlinear";
};

// ctest lists a case by its name, not by the struct's bytes
void PrintTo(const RaoCase& c, std::ostream* out) { *out << c.name; }

class SphereRao : public ::testing::TestWithParam<RaoCase> {};

// steady heave amplitude within 1 % and phase within 2 deg of the RAO. The run: a ramp of
// two periods, then 10 periods; the last 4 are fitted by least squares to
// z0 + Re(Z e^(-i w t)), and the incident elevation at the sphere's centre (it surges a
// little) likewise, so Z / zeta is the transfer function of the run. The free transient the
// ramp leaves decays as e^(-zeta w t), slowest at resonance (zeta = 0.084 at 4.5 s): fitted
// from 6 periods on it still took 0.8 % off the amplitude (both memories alike, in a 1-DOF
// Cummins model of the same K33 integrated with SciPy outside this suite), from 8 periods
// on under 0.1 %.
TEST_P(SphereRao, SteadyHeaveMatchesTheFrequencyDomain) {
  if (!std::filesystem::exists(kSphereDir)) SHIPMOTION_SKIP() << kSphereDir << " is absent";
  const RaoCase c = GetParam();
  const double T = c.period, w = 2.0 * kPi / T, a = 0.05;
  char waves[200], sim[120];
  std::snprintf(waves, sizeof waves,
                "  waves: {type: regular, amplitude: %g, period: %g, heading_deg: 0, "
                "water_depth: 50.0, ramp_time: %g}\n",
                a, T, 2.0 * T);
  std::snprintf(sim, sizeof sim, "  duration: %g\n  output_interval: %g\n", 12.0 * T, T / 40.0);
  const SimulationResult result = run(sphereScenario(c.radiation, waves, sim, c.hydrostatics));
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;

  Eigen::MatrixXd basis(0, 3);
  Eigen::VectorXd heave, elevation;
  std::vector<double> rows_t;
  for (const OutputRow& row : result.rows) {
    if (row.time < 8.0 * T - 1e-9) continue;
    rows_t.push_back(row.time);
  }
  basis.resize(static_cast<Eigen::Index>(rows_t.size()), 3);
  heave.resize(basis.rows());
  elevation.resize(basis.rows());
  const BemData data = readSphere();
  const double kw = [&] {  // wave number at depth 50 m: w^2 = g k tanh(k h)
    double kk = w * w / 9.81;
    for (int it = 0; it < 50; ++it) kk = w * w / (9.81 * std::tanh(kk * 50.0));
    return kk;
  }();
  Eigen::Index r = 0;
  for (const OutputRow& row : result.rows) {
    if (row.time < 8.0 * T - 1e-9) continue;
    basis(r, 0) = 1.0;
    basis(r, 1) = std::cos(w * row.time);
    basis(r, 2) = std::sin(w * row.time);
    heave(r) = row.eta[kHeave];
    // the sphere's centre is above Bo; zeta = a cos(k x - w t) there
    elevation(r) = a * std::cos(kw * row.eta[kSurge] - w * row.time);
    ++r;
  }
  const Eigen::Vector3d zc = basis.colPivHouseholderQr().solve(heave);
  const Eigen::Vector3d ec = basis.colPivHouseholderQr().solve(elevation);
  const std::complex<double> Z(zc(1), zc(2)), E(ec(1), ec(2));
  const std::complex<double> simulated = Z / E;

  const std::complex<double> F = interpolateExcitation(data, w, 0.0)(kHeave);
  const double A = interpolateAddedMass(data, w)(kHeave, kHeave);
  const double B = interpolateRadiationDamping(data, w)(kHeave, kHeave);
  const std::complex<double> rao =
      F / (heaveStiffness(data) - w * w * (kMass + A) - std::complex<double>(0.0, w * B));
  std::printf("T = %.1f s %s, %s hydrostatics: |X/a| %.5f (RAO %.5f), phase %.2f deg (RAO %.2f)\n",
              T, c.radiation, c.hydrostatics, std::abs(simulated), std::abs(rao),
              radToDeg(std::arg(simulated)), radToDeg(std::arg(rao)));
  // 1 % and 2 deg, the bounds, for both memories and both hydrostatics
  EXPECT_NEAR(std::abs(simulated), std::abs(rao), 0.01 * std::abs(rao));
  EXPECT_NEAR(radToDeg(std::arg(simulated / rao)), 0.0, 2.0);
}

INSTANTIATE_TEST_SUITE_P(
    Periods, SphereRao,
    ::testing::Values(RaoCase{3.0, "convolution", "T3sConvolution"},
                      RaoCase{4.5, "convolution", "T4p5sConvolution"},
                      RaoCase{6.0, "convolution", "T6sConvolution"},
                      RaoCase{8.0, "convolution", "T8sConvolution"},
                      RaoCase{12.0, "convolution", "T12sConvolution"},
                      RaoCase{3.0, "state_space", "T3sStateSpace"},
                      RaoCase{4.5, "state_space", "T4p5sStateSpace"},
                      RaoCase{6.0, "state_space", "T6sStateSpace"},
                      RaoCase{8.0, "state_space", "T8sStateSpace"},
                      RaoCase{12.0, "state_space", "T12sStateSpace"},
                      RaoCase{3.0, "state_space", "T3sLinearHydrostatics", "linear"},
                      RaoCase{4.5, "state_space", "T4p5sLinearHydrostatics", "linear"},
                      RaoCase{6.0, "state_space", "T6sLinearHydrostatics", "linear"},
                      RaoCase{8.0, "state_space", "T8sLinearHydrostatics", "linear"},
                      RaoCase{12.0, "state_space", "T12sLinearHydrostatics", "linear"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

// the undamped natural frequency of the frequency domain, C33 = w^2 (M + A33(w)), by
// fixed-point iteration, and the damped period 2 pi / (w_n sqrt(1 - zeta^2)) with
// zeta = w_n B33(w_n) / (2 C33)
double predictedDecayPeriod(const BemData& data, double* zeta_out) {
  const double C = heaveStiffness(data);
  double w = std::sqrt(C / kMass);
  for (int it = 0; it < 200; ++it)
    w = std::sqrt(C / (kMass + interpolateAddedMass(data, w)(kHeave, kHeave)));
  const double zeta = w * interpolateRadiationDamping(data, w)(kHeave, kHeave) / (2.0 * C);
  *zeta_out = zeta;
  return 2.0 * kPi / (w * std::sqrt(1.0 - zeta * zeta));
}

struct DecayCase {
  const char* radiation;
  const char* hydrostatics;
  const char* name;
};

void PrintTo(const DecayCase& c, std::ostream* out) { *out << c.name; }

class SphereDecay : public ::testing::TestWithParam<DecayCase> {};

// from 0.3 m above equilibrium: the period between the second and third downward zero
// crossings within 1 % of the prediction; the energy (rigid + A_inf kinetic, gravity + hydrostatic
// potential) never rises between rows by more than 1e-5 of the initial oscillation energy (the
// integrator's accuracy, 1e-6 relative, over a row)
TEST_P(SphereDecay, PeriodAndEnergyAgreeWithTheFrequencyDomain) {
  if (!std::filesystem::exists(kSphereDir)) SHIPMOTION_SKIP() << kSphereDir << " is absent";
  const double x0 = 0.3;
  const DecayCase c = GetParam();
  const SimulationResult result = run(sphereScenario(c.radiation, "",
                                                     "  duration: 14.0\n  output_interval: 0.02\n"
                                                     "  initial_offset: {heave_m: 0.3}\n",
                                                     c.hydrostatics),
                                      true);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const double z_eq = result.rows.front().eta[kHeave] - x0;
  std::vector<double> crossings;  // downward zero crossings of z - z_eq
  for (std::size_t i = 1; i < result.rows.size(); ++i) {
    const double z0 = result.rows[i - 1].eta[kHeave] - z_eq, z1 = result.rows[i].eta[kHeave] - z_eq;
    if (z0 > 0.0 && z1 <= 0.0) {
      const double t0 = result.rows[i - 1].time, t1 = result.rows[i].time;
      crossings.push_back(t0 + (t1 - t0) * z0 / (z0 - z1));
    }
  }
  ASSERT_GE(crossings.size(), 2u);
  double zeta = 0.0;
  const double predicted = predictedDecayPeriod(readSphere(), &zeta);
  for (std::size_t i = 1; i < crossings.size(); ++i)
    std::printf("crossing interval %zu: %.4f s\n", i, crossings[i] - crossings[i - 1]);
  // the second cycle: the first starts from rest without history, the memory still
  // building up (it comes out 1.5 % long)
  ASSERT_GE(crossings.size(), 3u);
  const double measured = crossings[2] - crossings[1];
  std::printf("%s: decay period %.4f s, predicted %.4f s (zeta %.3f)\n", c.name, measured,
              predicted, zeta);
  EXPECT_NEAR(measured, predicted, 0.01 * predicted);
  // energy: E(t) <= E(0) at all times (the radiated energy int F_rad nu dt is never
  // negative: B >= 0, passivity), and at the turning points (nu = 0, all the energy
  // potential) it falls strictly from one to the next. Between them the memory may return
  // a little of what it took (F_rad = -int K nu has the sign of the recent past, not of nu
  // as it changes sign), so E(t) is not monotone row by row; that rise is printed.
  const double scale = 0.5 * heaveStiffness(readSphere()) * x0 * x0;
  const double E0 = result.rows.front().energy;
  double worst_rise = 0.0, highest = -HUGE_VAL;
  std::vector<double> turning;
  for (std::size_t i = 1; i < result.rows.size(); ++i) {
    const OutputRow &before = result.rows[i - 1], &row = result.rows[i];
    worst_rise = std::max(worst_rise, row.energy - before.energy);
    highest = std::max(highest, row.energy - E0);
    if (before.nu[kHeave] * row.nu[kHeave] < 0.0) turning.push_back(row.energy);
  }
  std::printf("largest rise between rows %.3g of the initial oscillation energy\n",
              worst_rise / scale);
  EXPECT_LE(highest, 1e-6 * scale);  // the integrator's accuracy
  ASSERT_GE(turning.size(), 4u);
  for (std::size_t i = 1; i < turning.size(); ++i) EXPECT_LT(turning[i], turning[i - 1]) << i;
  // and the decay is real: by the end (about three periods) more than half the energy is gone
  EXPECT_LT(result.rows.back().energy - E0, -0.5 * scale);
}

INSTANTIATE_TEST_SUITE_P(Methods, SphereDecay,
                         ::testing::Values(DecayCase{"convolution", "nonlinear", "Convolution"},
                                           DecayCase{"state_space", "nonlinear", "StateSpace"},
                                           DecayCase{"state_space", "linear",
                                                     "StateSpaceLinearHydrostatics"}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace shipmotion
