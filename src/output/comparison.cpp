#include "src/output/comparison.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "src/output/report_format.h"

namespace shipmotion {

namespace {

const char* const kChannelNames[kComparedChannels] = {"roll", "pitch", "heave"};
const char* const kChannelUnits[kComparedChannels] = {"deg", "deg", "m"};

// a compared channel in output units (deg or m)
double toOutputUnit(int channel, double value) { return channel < 2 ? radToDeg(value) : value; }

// the weight the hull supports of item n over time (N): the crane ramps, all of it from the
// attach on a ship's crane
TimeFunctionPtr makeSupportedWeight(const CargoItem& item, double g) {
  const double weight = item.properties.mass * g;
  const bool ship = item.crane == CargoItem::Crane::kShip;
  const TimeFunctionPtr load =
      makeRamp(item.load.time, ship ? 0.0 : item.load.duration, 0.0, weight);
  if (!item.unload) return load;
  return makeSum({load, makeRamp(ship ? item.unload->end() : item.unload->time,
                                 ship ? 0.0 : item.unload->duration, 0.0, -weight)});
}

// m_n(t) (kg): attached from the start of the load to the end of the unload
TimeFunctionPtr makeAttachedMass(const CargoItem& item) {
  const TimeFunctionPtr load = makeStep(item.load.time, item.properties.mass);
  if (!item.unload) return load;
  return makeSum({load, makeStep(item.unload->end(), -item.properties.mass)});
}

// the change of a tank's water weight from t = 0 (N, piecewise linear: exact as a table),
// acting at the tank's centre (a vertical weight's moments do not depend on its height)
struct TankWeightChange {
  TimeFunctionPtr weight;
  Vector3 p_B = Vector3::Zero();
};

std::vector<TankWeightChange> listTankWeightChanges(const CargoPlan& plan, double g) {
  std::vector<double> knots = {0.0};
  for (const BallastTransfer& transfer : plan.getTransfers()) {
    knots.push_back(transfer.start);
    knots.push_back(transfer.end());
  }
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  knots.erase(std::remove_if(knots.begin(), knots.end(), [](double t) { return t < 0.0; }),
              knots.end());
  std::vector<TankWeightChange> changes;
  for (int i = 0; i < static_cast<int>(plan.getTanks().size()); ++i) {
    const BallastTank& tank = plan.getTanks()[i];
    const double v0 = plan.getTankVolume(i, 0.0);
    std::vector<std::pair<double, double>> points;
    bool changes_at_all = false;
    for (double t : knots) {
      const double dw = tank.water_density * (plan.getTankVolume(i, t) - v0) * g;
      changes_at_all = changes_at_all || dw != 0.0;
      points.emplace_back(t, dw);
    }
    if (!changes_at_all) continue;
    if (points.size() == 1) points.emplace_back(points.front().first + 1.0, points.front().second);
    changes.push_back({makeTable(points), tank.centre});
  }
  return changes;
}

// the external loads per dof as [force; moment about p_BG0] (N, N m), each a sum
std::array<TimeFunctionPtr, 6> makeExternalForcing(const Scenario& scenario, const Vector3& p_BG0) {
  std::array<std::vector<TimeFunctionPtr>, 6> terms;
  for (const LoadSpec& load : scenario.loads) {
    switch (load.type) {
      case LoadSpec::Type::kHeelingMoment: terms[kRoll].push_back(load.value); break;
      case LoadSpec::Type::kTrimmingMoment: terms[kPitch].push_back(load.value); break;
      case LoadSpec::Type::kYawMoment: terms[kYaw].push_back(load.value); break;
      case LoadSpec::Type::kForce:
      case LoadSpec::Type::kThrust: {
        const Vector3 r_x_d = (load.point - p_BG0).cross(load.direction);
        for (int i = 0; i < 3; ++i) {
          if (load.direction[i] != 0.0)
            terms[i].push_back(makeScaled(load.direction[i], load.value));
          if (r_x_d[i] != 0.0) terms[3 + i].push_back(makeScaled(r_x_d[i], load.value));
        }
        break;
      }
      case LoadSpec::Type::kMoment:
        for (int i = 0; i < 3; ++i) {
          if (load.direction[i] != 0.0)
            terms[3 + i].push_back(makeScaled(load.direction[i], load.value));
        }
        break;
      case LoadSpec::Type::kWind:  // the upright heeling moment (no cos^2 fall-off)
        terms[kRoll].push_back(calcLoadValue(load));
        break;
    }
  }
  std::array<TimeFunctionPtr, 6> out;
  for (int i = 0; i < 6; ++i) out[i] = makeSum(terms[i]);
  return out;
}

// inertia of loading about the point p_BP, B axes (parallel-axis theorem)
Matrix3 inertiaAbout(const MassProperties& loading, const Vector3& p_BP) {
  const Vector3 d = loading.p_BG - p_BP;
  return loading.I_G_B + loading.mass * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose());
}

// lightship and the tank water at t = 0 (the part of the vessel that is not a cargo item)
MassProperties baseLoading(const ScenarioModel& model) {
  const CargoPlan& plan = *model.plan;
  MassProperties base = model.vessel.lightship;
  for (int i = 0; i < static_cast<int>(plan.getTanks().size()); ++i) {
    const MassProperties water = plan.calcTankWater(i, plan.getTankVolume(i, 0.0));
    if (water.mass > 0.0) base = combine(base, water);
  }
  return base;
}

// the start's offset from the equilibrium at t = 0: [roll rad, pitch rad, heave m]
Vector3 initialOffset(const Scenario& scenario) { return scenario.simulation.initial_offset; }

void addMetrics(ComparisonResult& result, const ModelRun& run) {
  for (int c = 0; c < kComparedChannels; ++c)
    addWindowMetrics(result.metrics, result, result.simulation, "simulation", run, c);
}

}  // namespace

ErrorMetric measureError(const ComparisonResult& result, const ModelRun& run, int channel,
                         const std::string& window, double from, double to) {
  return measureError(result, result.simulation, "simulation", run, channel, window, from, to);
}

ErrorMetric measureError(const ComparisonResult& result, const std::vector<Vector3>& reference,
                         const std::string& against, const ModelRun& run, int channel,
                         const std::string& window, double from, double to) {
  ErrorMetric metric;
  metric.model = run.name;
  metric.against = against;
  metric.channel = std::string(kChannelNames[channel]) + "_" + kChannelUnits[channel];
  metric.window = window;
  metric.t_start = from;
  metric.t_end = to;
  double sum = 0.0;
  int count = 0;
  for (size_t i = 0; i < result.time.size(); ++i) {
    if (result.time[i] < from - 1e-9 || result.time[i] > to + 1e-9) continue;
    if (!std::isfinite(reference[i][channel])) continue;  // past the end of a stopped run
    const double sim = toOutputUnit(channel, reference[i][channel]);
    const double diff = toOutputUnit(channel, run.motion[i][channel]) - sim;
    metric.max_abs = std::max(metric.max_abs, std::abs(diff));
    metric.sim_max_abs = std::max(metric.sim_max_abs, std::abs(sim));
    sum += diff * diff;
    ++count;
  }
  metric.rms = count > 0 ? std::sqrt(sum / count) : 0.0;
  return metric;
}

void addWindowMetrics(std::vector<ErrorMetric>& metrics, const ComparisonResult& result,
                      const std::vector<Vector3>& reference, const std::string& against,
                      const ModelRun& run, int channel) {
  const double t_end = result.time.empty() ? 0.0 : result.time.back();
  const struct {
    const char* name;
    double from, to;
  } windows[] = {{"first_10_percent", 0.0, 0.1 * t_end},
                 {"last_50_percent", 0.5 * t_end, t_end},
                 {"whole_run", 0.0, t_end}};
  for (const auto& window : windows)
    metrics.push_back(measureError(result, reference, against, run, channel, window.name,
                                   window.from, window.to));
}

PaperModelInput makePaperModelInput(const Scenario& scenario, const ScenarioModel& model) {
  const VesselSpec& vessel = scenario.vessel;
  const HydrostaticTable& table = model.initial_table;
  const Vector3 p_BG0 = model.initial_loading.p_BG;
  const MassProperties base = baseLoading(model);
  const Matrix3 I0 = inertiaAbout(base, p_BG0);
  const double rho = scenario.environment.water_density;
  const double g = scenario.environment.gravity;
  const Vector3 offset = initialOffset(scenario);

  PaperModelInput in;
  in.m = base.mass;
  in.m_x = vessel.added_mass[kSurge];
  in.m_y = vessel.added_mass[kSway];
  in.m_z = vessel.added_mass[kHeave];
  in.L_xx = I0(0, 0);
  in.L_yy = I0(1, 1);
  in.L_zz = I0(2, 2);
  in.L_x = vessel.added_mass[kRoll];
  in.L_y = vessel.added_mass[kPitch];
  in.L_z = vessel.added_mass[kYaw];
  in.rho = rho;
  in.g = g;
  // a start raised by the heave offset displaces A_wp dz less
  in.V = std::max(0.0, table.volume - table.waterplane_area * offset[2]);
  double roll_moment = 0.0, pitch_moment = 0.0;
  for (const CargoItem& item : model.plan->getItems()) {
    PaperCargoItem cargo;
    cargo.weight = makeSupportedWeight(item, g);
    cargo.mass = makeAttachedMass(item);
    cargo.p_GC = item.properties.p_BG - p_BG0;
    cargo.lever = leverArmsFromPosition(cargo.p_GC);
    const auto spec = std::find_if(scenario.cargo.begin(), scenario.cargo.end(),
                                   [&](const CargoSpec& c) { return c.name == item.name; });
    if (spec != scenario.cargo.end() && !spec->inertia) cargo.size = spec->size;
    roll_moment += cargo.weight->value(0.0) * cargo.lever.x2n;
    pitch_moment += cargo.weight->value(0.0) * cargo.lever.y2n;
    in.cargo.push_back(cargo);
  }
  for (const TankWeightChange& change : listTankWeightChanges(*model.plan, g)) {
    PaperCargoItem water;
    water.weight = change.weight;
    water.mass = makeScaled(1.0 / g, change.weight);
    water.p_GC = change.p_B - p_BG0;
    water.lever = leverArmsFromPosition(water.p_GC);
    in.cargo.push_back(water);
  }
  // the restoring levers held at their initial values: they balance the cargo on board at
  // t = 0 (the loading condition is at equilibrium) and right the initial offset
  const double rho_g_V = rho * g * table.volume;
  if (rho_g_V > 0.0) {
    in.x1 = roll_moment / rho_g_V + table.GM_T * std::sin(offset[0]);
    in.y1 = pitch_moment / rho_g_V + table.GM_L * std::sin(offset[1]);
  }
  const std::array<TimeFunctionPtr, 6> external = makeExternalForcing(scenario, p_BG0);
  in.F_x2 = external[kSurge];
  in.F_y2 = external[kSway];
  in.F_z2 = external[kHeave];
  in.M_kr = external[kRoll];
  in.M_diff = external[kPitch];
  in.M_z = external[kYaw];
  return in;
}

LinearModelInput makeLinearModelInput(const Scenario& scenario, const ScenarioModel& model) {
  const VesselSpec& vessel = scenario.vessel;
  const CargoPlan& plan = *model.plan;
  const double rho = scenario.environment.water_density;
  const double g = scenario.environment.gravity;
  const double duration = scenario.simulation.duration;
  const Vector3 p_BG0 = model.initial_loading.p_BG;
  const Vector3 offset = initialOffset(scenario);

  // coefficients change when an item is fully on board or fully off, and when a ballast
  // transfer starts and ends (the tank water as it is then)
  std::vector<double> starts = {0.0};
  for (const CargoItem& item : plan.getItems()) {
    starts.push_back(item.load.end());
    if (item.unload) starts.push_back(item.unload->end());
  }
  for (const BallastTransfer& transfer : plan.getTransfers()) {
    starts.push_back(transfer.start);
    starts.push_back(transfer.end());
  }
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  starts.erase(std::remove_if(starts.begin() + 1, starts.end(),
                              [&](double t) { return t <= 0.0 || t >= duration; }),
               starts.end());

  LinearModelInput in;
  std::array<std::vector<TimeFunctionPtr>, 6> forcing;
  Vector6 previous_stiffness = Vector6::Zero();
  for (double start : starts) {
    const MassProperties loading = calcSupportedLoading(plan, model.vessel.lightship, start, start);
    const HydrostaticTable table =
        computeHydrostaticTable(*model.vessel.mesh, loading, rho, g, 0.0);
    LinearSegment segment;
    segment.start = start;
    segment.inertia << loading.mass, loading.mass, loading.mass, loading.I_G_B(0, 0),
        loading.I_G_B(1, 1), loading.I_G_B(2, 2);
    segment.inertia += vessel.added_mass;
    segment.damping = model.vessel.damping.linear;
    segment.stiffness << 0.0, 0.0, table.C33, table.C44, table.C55, 0.0;
    if (!(table.C44 > 0.0) || !(table.C55 > 0.0)) {
      throw std::invalid_argument(
          "model B needs GM_T > 0 and GM_L > 0; at t = " + formatTime(start) +
          " s GM_T = " + formatLength(table.GM_T) + " m");
    }
    // the start's offset x0 enters as the forcing -C x0 on y = x - x0 (zero initial state)
    const int offset_dof[3] = {kRoll, kPitch, kHeave};
    const double offset_value[3] = {offset[0], offset[1], offset[2]};
    for (int k = 0; k < 3; ++k) {
      const int dof = offset_dof[k];
      const double change = segment.stiffness[dof] - previous_stiffness[dof];
      if (offset_value[k] != 0.0 && change != 0.0)
        forcing[dof].push_back(makeStep(start, -change * offset_value[k]));
    }
    previous_stiffness = segment.stiffness;
    in.segments.push_back(segment);
  }
  // cargo weight supported beyond that at t = 0, with its moments about G at t = 0
  for (const CargoItem& item : plan.getItems()) {
    const TimeFunctionPtr weight = makeSupportedWeight(item, g);
    const TimeFunctionPtr extra = makeSum({weight, makeConstant(-weight->value(0.0))});
    const PaperLeverArms lever = leverArmsFromPosition(item.properties.p_BG - p_BG0);
    forcing[kHeave].push_back(makeScaled(-1.0, extra));
    if (lever.x2n != 0.0) forcing[kRoll].push_back(makeScaled(lever.x2n, extra));
    if (lever.y2n != 0.0) forcing[kPitch].push_back(makeScaled(lever.y2n, extra));
  }
  for (const TankWeightChange& change : listTankWeightChanges(plan, g)) {
    const PaperLeverArms lever = leverArmsFromPosition(change.p_B - p_BG0);
    forcing[kHeave].push_back(makeScaled(-1.0, change.weight));
    if (lever.x2n != 0.0) forcing[kRoll].push_back(makeScaled(lever.x2n, change.weight));
    if (lever.y2n != 0.0) forcing[kPitch].push_back(makeScaled(lever.y2n, change.weight));
  }
  const std::array<TimeFunctionPtr, 6> external = makeExternalForcing(scenario, p_BG0);
  for (int i = 0; i < 6; ++i) {
    forcing[i].push_back(external[i]);
    in.forcing[i] = makeSum(forcing[i]);
  }
  return in;
}

std::vector<Vector3> calcRelativeMotions(const ScenarioModel& model,
                                         const std::vector<OutputRow>& rows) {
  const FloatingEquilibrium& equilibrium = model.initial_table.equilibrium;
  const Vector3& p_BG0 = model.initial_loading.p_BG;
  const double z_G0 = equilibrium.p_WG.z();
  std::vector<Vector3> motions;
  motions.reserve(rows.size());
  for (const OutputRow& row : rows) {
    const SimTK::Rotation R_WB =
        rotationFromRollPitchYaw(row.eta[kRoll], row.eta[kPitch], row.eta[kYaw]);
    const double z_G = row.eta[kHeave] + toEigen(R_WB).row(2).dot(p_BG0);
    motions.emplace_back(row.eta[kRoll] - equilibrium.roll, row.eta[kPitch] - equilibrium.pitch,
                         z_G - z_G0);
  }
  return motions;
}

ComparisonResult compareWithModels(const Scenario& scenario, const ScenarioModel& model,
                                   const std::vector<OutputRow>& rows) {
  ComparisonResult result;
  result.validity =
      "Model C (the simulation) is the reference: nonlinear 6-DOF rigid-body dynamics with "
      "the exact hydrostatics of the hull below the calm water plane, cargo as bodies.";
  for (const OutputRow& row : rows) result.time.push_back(row.time);
  result.simulation = calcRelativeMotions(model, rows);
  try {
    // a copy: the input is a temporary
    const LinearSegment start = makeLinearModelInput(scenario, model).segments.front();
    const Dof dofs[kComparedChannels] = {kRoll, kPitch, kHeave};
    for (int c = 0; c < kComparedChannels; ++c) {
      const double stiffness = start.stiffness[dofs[c]];
      if (stiffness > 0.0)
        result.natural_periods[c] = 2.0 * kPi * std::sqrt(start.inertia[dofs[c]] / stiffness);
    }
  } catch (const std::invalid_argument&) {
    // no restoring to speak of (e.g. GM_T <= 0): the periods stay NaN
  }
  const Vector3 offset = initialOffset(scenario);
  for (const std::string& name : scenario.compare) {
    ModelRun run;
    run.name = name;
    MotionHistory history;
    try {
      if (name == "paper") {
        run.label = "model A (paper)";
        run.validity =
            "Model A (the paper's eqs. 2-3) holds at early times, t much shorter than the "
            "natural periods, while restoring and damping stay near their initial values; "
            "later it drifts without bound.";
        history = PaperModel(makePaperModelInput(scenario, model)).calcMotion(result.time).history;
      } else if (name == "linear") {
        run.label = "model B (linear)";
        run.validity =
            "Model B (linearised restoring) holds for small motions at all times: small heel "
            "and trim, no deck edge immersion, linear damping.";
        history = LinearModel(makeLinearModelInput(scenario, model)).calcMotion(result.time);
      } else {
        throw std::invalid_argument("unknown model '" + name + "'");
      }
    } catch (const std::exception& error) {
      run.error = error.what();
      result.models.push_back(run);
      continue;
    }
    for (const Vector6& eta : history.eta)
      run.motion.emplace_back(offset[0] + eta[kRoll], offset[1] + eta[kPitch],
                              offset[2] + eta[kHeave]);
    addMetrics(result, run);
    result.models.push_back(run);
  }
  if (hasFrequencyDomainModel(scenario))
    addFrequencyDomainComparison(result, scenario, model, rows);
  return result;
}

CsvTable makeComparisonTable(const ComparisonResult& comparison) {
  std::vector<const ModelRun*> runs;
  for (const ModelRun& run : comparison.models) {
    if (run.error.empty()) runs.push_back(&run);
  }
  std::vector<std::string> columns = {"time_s"};
  for (int c = 0; c < kComparedChannels; ++c) {
    const std::string channel = kChannelNames[c], unit = kChannelUnits[c];
    columns.push_back(channel + "_sim_" + unit);
    for (const ModelRun* run : runs) {
      columns.push_back(channel + "_" + run->name + "_" + unit);
      columns.push_back(channel + "_" + run->name + "_diff_" + unit);
    }
  }
  // with controllers: the uncontrolled run's channels, then model B of the closed loop's
  const ControlComparison* control = comparison.control ? &*comparison.control : nullptr;
  const bool closed_loop = control && control->closed_loop.error.empty();
  if (control) {
    for (int c = 0; c < kComparedChannels; ++c)
      columns.push_back(std::string(kChannelNames[c]) + "_uncontrolled_" + kChannelUnits[c]);
    if (closed_loop)
      columns.push_back(std::string(kChannelNames[control->closed_loop_channel]) + "_closed_loop_" +
                        kChannelUnits[control->closed_loop_channel]);
  }
  CsvTable table(columns);
  std::vector<double> values;
  for (size_t i = 0; i < comparison.time.size(); ++i) {
    values.clear();
    values.push_back(comparison.time[i]);
    for (int c = 0; c < kComparedChannels; ++c) {
      const double sim = toOutputUnit(c, comparison.simulation[i][c]);
      values.push_back(sim);
      for (const ModelRun* run : runs) {
        const double value = toOutputUnit(c, run->motion[i][c]);
        values.push_back(value);
        values.push_back(value - sim);
      }
    }
    if (control) {
      for (int c = 0; c < kComparedChannels; ++c)
        values.push_back(toOutputUnit(c, control->uncontrolled[i][c]));
      if (closed_loop) {
        const int c = control->closed_loop_channel;
        values.push_back(toOutputUnit(c, control->closed_loop.motion[i][c]));
      }
    }
    table.addRow(values);
  }
  return table;
}

Json errorMetricsToJson(const std::vector<ErrorMetric>& metrics) {
  Json out = Json::array();
  for (const ErrorMetric& m : metrics) {
    Json item = Json::object();
    item["model"] = m.model;
    item["against"] = m.against;
    item["channel"] = m.channel;
    item["window"] = m.window;
    item["t_start_s"] = m.t_start;
    item["t_end_s"] = m.t_end;
    item["max_abs"] = m.max_abs;
    item["rms"] = m.rms;
    item["sim_max_abs"] = m.sim_max_abs;
    out.push_back(item);
  }
  return out;
}

Json comparisonToJson(const ComparisonResult& comparison) {
  Json out = Json::object();
  Json models = Json::array();
  for (const ModelRun& run : comparison.models) {
    Json item = Json::object();
    item["name"] = run.name;
    item["label"] = run.label;
    item["holds"] = run.validity;
    if (!run.error.empty()) item["error"] = run.error;
    if (run.applies_from > 0.0) item["applies_from_s"] = run.applies_from;
    models.push_back(item);
  }
  out["models"] = models;
  out["reference"] = comparison.validity;
  out["motions"] =
      "roll, pitch, and heave of the hull point at G of t = 0, relative to the equilibrium "
      "at t = 0";
  out["error_metrics"] = errorMetricsToJson(comparison.metrics);
  if (comparison.control) out["control"] = controlComparisonToJson(*comparison.control);
  return out;
}

}  // namespace shipmotion
