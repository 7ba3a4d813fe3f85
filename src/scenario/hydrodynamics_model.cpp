#include "src/scenario/hydrodynamics_model.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "forces/added_mass.h"
#include "forces/linear_hydrostatic_force.h"
#include "forces/radiation_force.h"
#include "forces/wave_excitation.h"
#include "src/hydrodynamics/radiation_kernel.h"
#include "src/hydrodynamics/radiation_state_space.h"
#include "src/hydrostatics/hydrostatic_table.h"
#include "src/scenario/yaml_input.h"

namespace shipmotion {

namespace {

constexpr double kDraftChangeLimit = 0.1;  // of the draft at t = 0 (README)

[[noreturn]] void fail(const Scenario& scenario, const std::string& message) {
  throw ScenarioError((scenario.file.empty() ? "<scenario>" : scenario.file) +
                      ": vessel.hydrodynamics: " + message);
}

void checkWater(const Scenario& scenario, const BemData& data) {
  const EnvironmentSpec& env = scenario.environment;
  const auto mismatch = [](double a, double b) { return std::abs(a - b) > 0.005 * std::abs(b); };
  std::ostringstream out;
  if (mismatch(data.water_density, env.water_density)) {
    out << data.file << " is for water of rho = " << data.water_density
        << " kg/m^3, but environment.water_density = " << env.water_density
        << " kg/m^3; they must agree within 0.5 %";
    fail(scenario, out.str());
  }
  if (mismatch(data.gravity, env.gravity)) {
    out << data.file << " has g = " << data.gravity
        << " m/s^2, but environment.gravity = " << env.gravity
        << " m/s^2; they must agree within 0.5 %";
    fail(scenario, out.str());
  }
}

Matrix6 calcInfiniteFrequencyAddedMass(const Scenario& scenario, const BemData& data,
                                       const RadiationKernel& kernel) {
  const double span = data.omega.back() - data.omega.front();
  const Matrix6 fitted = infiniteFrequencyAddedMass(data, kernel, data.omega.front() + 0.02 * span,
                                                    data.omega.front() + 0.7 * span);
  // the solver's asymmetry is round-off (a new matrix: Eigen's transpose aliases in place)
  const Matrix6 A_inf = 0.5 * (fitted + fitted.transpose());
  try {
    validateAddedMass(A_inf);
  } catch (const std::invalid_argument& error) {
    fail(scenario, "the infinite-frequency added mass of " + data.file + ": " + error.what());
  }
  return A_inf;
}

// coupling elements of K below 1e-3 of sqrt(max|K_ii| max|K_jj|) are set to zero: the
// solver's noise (the sphere's surge-heave coupling), which no realisation of low order fits
// and which moves nothing; the same kernel serves both memories
void dropNegligibleCoupling(RadiationKernel& kernel) {
  Matrix6 peak = Matrix6::Zero();
  for (const Matrix6& k : kernel.K) peak = peak.cwiseMax(k.cwiseAbs());
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      if (i == j || peak(i, j) > 1e-3 * std::sqrt(peak(i, i) * peak(j, j))) continue;
      for (Matrix6& k : kernel.K) k(i, j) = 0.0;
    }
  }
}

// a degree of freedom whose memory is negligible against its inertia is left out of K:
// max |K_ii| T^2 < 1e-6 (M_ii + A_inf,ii), T the kernel's duration (the memory load
// int K nu over T against the inertial load M nu / T at that time scale), e.g. the
// sphere's yaw, whose K66 is the solver's noise (3e-5 N m s against 2.4e6 kg m^2): no
// state is spent fitting it
void dropNegligibleMemory(RadiationKernel& kernel, const MassProperties& rigid,
                          const Matrix6& A_inf) {
  const Vector3& r = rigid.p_BG;
  const Matrix3 I_Bo =
      rigid.I_G_B + rigid.mass * (r.squaredNorm() * Matrix3::Identity() - r * r.transpose());
  Vector6 inertia;
  inertia << Vector3::Constant(rigid.mass), I_Bo.diagonal();
  inertia += A_inf.diagonal();
  const double T = kernel.duration();
  for (int i = 0; i < 6; ++i) {
    double peak = 0.0;
    for (const Matrix6& k : kernel.K) peak = std::max(peak, std::abs(k(i, i)));
    if (peak * T * T >= 1e-6 * inertia(i)) continue;
    for (Matrix6& k : kernel.K) {
      k.row(i).setZero();
      k.col(i).setZero();
    }
  }
}

void addExcitation(const Scenario& scenario, const HydrodynamicsSpec& spec,
                   std::shared_ptr<const BemData> data, ScenarioModel& model) {
  const bool linear = spec.excitation == HydrodynamicsSpec::Excitation::kLinear;
  if (data->excitation.empty())
    fail(scenario, data->file + " has no excitation forces; waves need them");
  if (!linear && data->diffraction.empty()) {
    fail(scenario,
         "excitation = nonlinear_froude_krylov needs the diffraction force alone, "
         "which " +
             data->file + " does not give separately; use excitation: linear");
  }
  std::shared_ptr<LinearWaveExcitationLoad> load;
  try {
    load = std::make_shared<LinearWaveExcitationLoad>(
        data, model.waves, linear ? ExcitationPart::kTotal : ExcitationPart::kDiffraction,
        spec.origin);
  } catch (const std::invalid_argument& error) {
    fail(scenario, "environment.waves against " + data->file + ": " + error.what());
  }
  if (!load->getSkippedFrequencies().empty()) {
    std::ostringstream out;
    out << "vessel.hydrodynamics: " << load->getSkippedFrequencies().size()
        << " wave components lie outside the frequencies of " << data->file << " ["
        << data->omega.front() << ", " << data->omega.back()
        << "] rad/s and get no excitation from it";
    model.warnings.push_back(out.str());
  }
  model.vessel.loads.push_back(load);
}

// the cargo and ballast events after which the loading condition stays until the next one:
// an item fully on board or fully off, a transfer's end; each with what happened
std::vector<std::pair<double, std::string>> listLoadingEvents(const CargoPlan& plan) {
  std::vector<std::pair<double, std::string>> events;
  for (const CargoItem& item : plan.getItems()) {
    events.emplace_back(item.load.end(), "cargo '" + item.name + "' on board");
    if (item.unload) events.emplace_back(item.unload->end(), "cargo '" + item.name + "' off");
  }
  for (const BallastTransfer& transfer : plan.getTransfers()) {
    events.emplace_back(transfer.end(), "the transfer from tank '" +
                                            plan.getTanks()[transfer.from].name + "' to '" +
                                            plan.getTanks()[transfer.to].name + "' done");
  }
  std::sort(events.begin(), events.end());
  return events;
}

// a warning for each cargo or ballast event after which the mean draft (at midship) differs
// from that of t = 0, the draft the BEM data are taken to describe, by more than
// kDraftChangeLimit of it: the data are not changed by cargo (README)
void warnDraftChanges(const Scenario& scenario, ScenarioModel& model) {
  const CargoPlan& plan = *model.plan;
  const double T0 = model.initial_table.draft_mid;
  if (!(T0 > 0.0)) return;
  const double rho = scenario.environment.water_density, g = scenario.environment.gravity;
  for (const auto& [time, what] : listLoadingEvents(plan)) {
    if (time < 0.0 || time > scenario.simulation.duration) continue;
    double T = 0.0;
    try {
      const MassProperties loading = calcSupportedLoading(plan, model.vessel.lightship, time, time);
      T = computeHydrostaticTable(*model.vessel.mesh, loading, rho, g).draft_mid;
    } catch (const std::exception&) {
      continue;  // no equilibrium: the static conditions report it
    }
    const double change = (T - T0) / T0;
    if (std::abs(change) <= kDraftChangeLimit) continue;
    std::ostringstream out;
    out << "vessel.hydrodynamics: at t = " << time << " s (" << what << ") the mean draft is "
        << std::fixed << std::setprecision(3) << T << " m, a draft change of " << std::showpos
        << T - T0 << " m (" << std::setprecision(1) << 100.0 * change << std::noshowpos
        << " %) from the " << std::setprecision(3) << T0 << " m of t = 0: more than the "
        << std::setprecision(0) << 100.0 * kDraftChangeLimit << " % within which "
        << scenario.vessel.hydrodynamics->data->file
        << " (A, B and excitation at the draft of t = 0) is taken to hold";
    model.warnings.push_back(out.str());
  }
}

}  // namespace

void addHydrodynamics(const Scenario& scenario, ScenarioModel& model) {
  const HydrodynamicsSpec& spec = *scenario.vessel.hydrodynamics;
  auto data = std::make_shared<BemData>(*spec.data);
  checkWater(scenario, *data);
  shiftReferencePoint(*data, -spec.origin);  // about Bo, B axes
  for (const auto& warning : data->warnings)
    model.warnings.push_back("vessel.hydrodynamics: " + warning);
  const double depth = scenario.environment.waves.water_depth > 0.0
                           ? scenario.environment.waves.water_depth
                           : kDeepWater;
  if (scenario.environment.waves.type != WaveSpec::Type::kNone &&
      std::abs(depth - data->water_depth) > 0.01 * std::min(depth, data->water_depth)) {
    std::ostringstream out;
    out << "vessel.hydrodynamics: " << data->file << " is for water " << data->water_depth
        << " m deep, the waves for " << depth << " m (environment.waves.water_depth)";
    model.warnings.push_back(out.str());
  }

  auto radiation = std::make_shared<RadiationModel>();
  try {
    radiation->kernel = computeRadiationKernel(*data, spec.memory_duration, spec.memory_time_step);
  } catch (const std::invalid_argument& error) {
    fail(scenario, error.what());
  }
  model.vessel.added_mass_Bo = calcInfiniteFrequencyAddedMass(scenario, *data, radiation->kernel);
  dropNegligibleCoupling(radiation->kernel);
  dropNegligibleMemory(radiation->kernel, model.initial_loading, model.vessel.added_mass_Bo);
  if (spec.radiation == HydrodynamicsSpec::Radiation::kStateSpace) {
    radiation->method = RadiationModel::Method::kStateSpace;
    StateSpaceFitOptions options;
    options.tolerance = spec.fit_tolerance;
    try {
      radiation->state_space = fitRadiationStateSpace(radiation->kernel, options);
    } catch (const std::runtime_error& error) {
      fail(scenario, "radiation = state_space, fit_tolerance = " +
                         std::to_string(spec.fit_tolerance) + ": " + error.what());
    }
  }
  model.vessel.radiation = radiation;
  if (spec.hydrostatics == HydrodynamicsSpec::Hydrostatics::kLinear) {
    // about the floating equilibrium of t = 0, which cargo events do not move (README)
    const auto linear = std::make_shared<LinearHydrostaticLoad>(
        model.vessel.mesh, scenario.environment.water_density, scenario.environment.gravity,
        model.initial_table.equilibrium);
    model.vessel.loads.push_back(linear);  // in place of the mesh's (ShipSystem)
    const double C33 = linear->getStiffness()(0, 0);
    if (data->hydrostatic_stiffness &&
        std::abs(C33 - (*data->hydrostatic_stiffness)(kHeave, kHeave)) > 0.01 * C33) {
      std::ostringstream out;
      out << "vessel.hydrodynamics: hydrostatics = linear: the hull mesh's C33 = " << C33
          << " N/m differs from the " << (*data->hydrostatic_stiffness)(kHeave, kHeave)
          << " N/m of " << data->file << " by more than 1 %; the mesh's is used";
      model.warnings.push_back(out.str());
    }
  }
  if (model.waves) addExcitation(scenario, spec, data, model);
  warnDraftChanges(scenario, model);
}

}  // namespace shipmotion
