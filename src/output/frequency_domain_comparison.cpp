// `compare` of a scenario with BEM data and waves: the frequency-domain model
// (src/analytic/frequency_domain_model.h) of the loading condition at t = 0, about G, beside
// the simulation over the steady part of the run (issue 13).
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "src/analytic/frequency_domain_model.h"
#include "src/output/comparison.h"
#include "src/output/report_format.h"

namespace shipmotion {

namespace {

constexpr double kSteadyPeriods = 4.0;  // periods of the longest component after the ramp-in

// the rigid-body mass matrix about G, B axes: diag(m, m, m) and I_G
Matrix6 rigidMassAboutG(const MassProperties& loading) {
  Matrix6 M = Matrix6::Zero();
  M.topLeftCorner<3, 3>() = loading.mass * Matrix3::Identity();
  M.bottomRightCorner<3, 3>() = loading.I_G_B;
  return M;
}

// the scenario's linear damping (diagonal about its point R) about P: H^T D H with
// H = [[I, -S(r)], [0, I]], r = p_R - p_P (bem_data.h, shiftReferencePoint)
Matrix6 linearDampingAbout(const DampingCoefficients& damping, const Vector3& p_BP) {
  const Vector3 r = damping.p_BR - p_BP;
  Matrix3 S;
  S << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  Matrix6 H = Matrix6::Identity();
  H.topRightCorner<3, 3>() = -S;
  const Matrix6 D = damping.linear.asDiagonal();
  return H.transpose() * D * H;
}

FrequencyDomainInput makeFrequencyDomainInput(const Scenario& scenario,
                                              const ScenarioModel& model) {
  const HydrodynamicsSpec& spec = *scenario.vessel.hydrodynamics;
  const MassProperties& loading = model.initial_loading;
  const FloatingEquilibrium& eq = model.initial_table.equilibrium;
  auto data = std::make_shared<BemData>(*spec.data);
  shiftReferencePoint(*data, loading.p_BG - spec.origin);  // about G (the BEM frame's axes are B's)
  FrequencyDomainInput in;
  in.data = data;
  in.mass = rigidMassAboutG(loading);
  in.stiffness =
      calcRestoringMatrix(eq.submerged, loading.mass, eq.p_WG, eq.p_WG,
                          scenario.environment.water_density, scenario.environment.gravity);
  in.damping = linearDampingAbout(model.vessel.damping, loading.p_BG);
  in.components = model.waves->getComponents();
  in.p_WO = eq.pose.p_WBo + eq.pose.R_WB * spec.origin;
  return in;
}

std::string describeValidity(const Scenario& scenario, const ScenarioModel& model, double ramp_time,
                             double longest, double from) {
  std::ostringstream out;
  out << "The frequency-domain model (the BEM data's coupled 6-DOF response per wave "
         "component, summed) holds in the steady state of small motions: from t = "
      << formatTime(from) << " s, after the ramp-in (" << formatTime(ramp_time)
      << " s) and four periods of the longest wave component (" << formatTime(longest)
      << " s); linear hydrostatics about the equilibrium at t = 0, linear damping only, the "
         "incident wave's phase taken at the run's drifted mean position (its x and y averaged "
         "over that period: a free body drifts after the ramp-in, linear theory has no drift)";
  if (!model.vessel.damping.quadratic.isZero(0.0)) out << " (the quadratic damping is left out)";
  if (!scenario.moorings.empty() || !scenario.fenders.empty())
    out << ", without the mooring lines and fenders";
  if (scenario.vessel.surge_form_factor >= 0.0) out << ", without the calm-water resistance";
  if (!scenario.cargo.empty() || !scenario.transfers.empty())
    out << ", the loading condition of t = 0 throughout";
  out << ".";
  return out.str();
}

// the slow drift of the run's horizontal position of Bo from its start (m, W): x and y
// averaged over `window` (s) centred at each row (truncated at the ends), so that a
// regular wave's first-order surge and sway average out
std::vector<Vector3> calcDrift(const std::vector<OutputRow>& rows, double window) {
  const std::size_t n = rows.size();
  std::vector<double> sx(n + 1, 0.0), sy(n + 1, 0.0);  // prefix sums
  for (std::size_t i = 0; i < n; ++i) {
    sx[i + 1] = sx[i] + rows[i].eta[kSurge];
    sy[i + 1] = sy[i] + rows[i].eta[kSway];
  }
  std::vector<Vector3> drift(n, Vector3::Zero());
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (rows[lo].time < rows[i].time - 0.5 * window) ++lo;
    while (hi < n && rows[hi].time <= rows[i].time + 0.5 * window) ++hi;
    const double count = static_cast<double>(hi - lo);
    drift[i] = Vector3((sx[hi] - sx[lo]) / count - rows.front().eta[kSurge],
                       (sy[hi] - sy[lo]) / count - rows.front().eta[kSway], 0.0);
  }
  return drift;
}

// max |model - sim|, RMS and max |sim| per channel over [from, end]
void addSteadyMetrics(ComparisonResult& result, const ModelRun& run, double from) {
  for (int c = 0; c < kComparedChannels; ++c)
    result.metrics.push_back(
        measureError(result, run, c, "steady_state", from, result.time.back()));
}

}  // namespace

bool hasFrequencyDomainModel(const Scenario& scenario) {
  return scenario.vessel.hydrodynamics && scenario.vessel.hydrodynamics->data &&
         scenario.environment.waves.type != WaveSpec::Type::kNone;
}

void addFrequencyDomainComparison(ComparisonResult& result, const Scenario& scenario,
                                  const ScenarioModel& model, const std::vector<OutputRow>& rows) {
  ModelRun run;
  run.name = "frequency_domain";
  run.label = "frequency domain (BEM RAO)";
  run.validity =
      "The frequency-domain model (the BEM data's response per wave component) holds in the "
      "steady state of small motions.";
  if (!model.waves || result.time.empty()) {
    run.error = "no waves in the model";
    result.models.push_back(run);
    return;
  }
  try {
    const FrequencyDomainModel fd(makeFrequencyDomainInput(scenario, model));
    const double ramp_time = model.waves->getRampTime(), longest = fd.getLongestPeriod();
    if (longest <= 0.0) throw std::invalid_argument("no wave component within the BEM data");
    const double from = ramp_time + kSteadyPeriods * longest;
    run.applies_from = from;
    run.validity = describeValidity(scenario, model, ramp_time, longest, from);
    if (from > result.time.back()) {
      throw std::invalid_argument("the run ends at t = " + formatTime(result.time.back()) +
                                  " s, before its steady part (from t = " + formatTime(from) +
                                  " s)");
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<Vector3> drift = calcDrift(rows, longest);
    for (std::size_t i = 0; i < result.time.size(); ++i) {
      if (result.time[i] < from - 1e-9) {
        run.motion.emplace_back(nan, nan, nan);
        continue;
      }
      // G's translations are the heave of the hull point at G of t = 0
      const Vector6 eta = fd.calcMotion(result.time[i], drift[i]);
      run.motion.emplace_back(eta[kRoll], eta[kPitch], eta[kHeave]);
    }
  } catch (const std::invalid_argument& error) {
    run.error = error.what();
    run.motion.clear();
    result.models.push_back(run);
    return;
  }
  addSteadyMetrics(result, run, run.applies_from);
  result.models.push_back(run);
}

}  // namespace shipmotion
