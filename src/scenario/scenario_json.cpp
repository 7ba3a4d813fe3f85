// scenarioToJson: the scenario written back section by section, in the file's key names and
// units (degrees), for summary.json.
#include "src/scenario/scenario_reader.h"

#include <vector>

#include "src/scenario/section_readers.h"

namespace shipmotion {

namespace {

using scenario_input::kDofNames;
using scenario_input::kLoadTypes;

JsonValue vec(const Vector3& v) { return JsonValue::numbers({v.x(), v.y(), v.z()}); }

JsonValue dofMap(const Vector6& v) {
  JsonValue out = JsonValue::object();
  for (int i = 0; i < 6; ++i) out.set(kDofNames[i], v[i]);
  return out;
}

JsonValue inertia(const Matrix3& I) {
  JsonValue out = JsonValue::object();
  out.set("xx", I(0, 0)).set("yy", I(1, 1)).set("zz", I(2, 2));
  out.set("xy", I(0, 1)).set("xz", I(0, 2)).set("yz", I(1, 2));
  return out;
}

JsonValue handOver(const HandOverSpec& h) {
  JsonValue out = JsonValue::object();
  out.set("time", h.time).set("duration", h.duration);
  return out;
}

JsonValue wavesToJson(const WaveSpec& w) {
  JsonValue waves = JsonValue::object();
  switch (w.type) {
    case WaveSpec::Type::kNone: waves.set("type", "none"); break;
    case WaveSpec::Type::kRegular:
      waves.set("type", "regular").set("amplitude", w.amplitude).set("period", w.period);
      waves.set("phase_deg", radToDeg(w.phase));
      break;
    case WaveSpec::Type::kJonswap:
    case WaveSpec::Type::kPiersonMoskowitz:
      waves.set("type", w.type == WaveSpec::Type::kJonswap ? "jonswap" : "pierson_moskowitz");
      waves.set("significant_height", w.significant_height).set("peak_period", w.peak_period);
      if (w.type == WaveSpec::Type::kJonswap) waves.set("gamma", w.gamma);
      waves.set("components", w.components).set("seed", w.seed);
      break;
  }
  if (w.type != WaveSpec::Type::kNone) {
    waves.set("heading_deg", radToDeg(w.heading)).set("water_depth", w.water_depth);
    waves.set("ramp_time", w.ramp_time);
  }
  return waves;
}

JsonValue environmentToJson(const EnvironmentSpec& e) {
  JsonValue env = JsonValue::object();
  env.set("water_density", e.water_density).set("gravity", e.gravity);
  env.set("waves", wavesToJson(e.waves));
  return env;
}

JsonValue hullToJson(const HullSpec& h) {
  JsonValue hull = JsonValue::object();
  switch (h.type) {
    case HullSpec::Type::kBox: hull.set("type", "box"); break;
    case HullSpec::Type::kWigley: hull.set("type", "wigley"); break;
    case HullSpec::Type::kStl: hull.set("type", "stl").set("file", h.file); break;
    case HullSpec::Type::kSphere: hull.set("type", "sphere").set("radius", h.radius); break;
  }
  if (h.type != HullSpec::Type::kStl) {
    hull.set("length", h.length).set("beam", h.beam).set("depth", h.depth);
    if (h.type == HullSpec::Type::kWigley) hull.set("draft", h.draft);
    hull.set("resolution", h.resolution);
  } else if (h.length > 0.0) {
    hull.set("length", h.length);  // else the waterline length from the mesh
  }
  return hull;
}

JsonValue vesselToJson(const VesselSpec& v) {
  JsonValue vessel = JsonValue::object();
  vessel.set("hull", hullToJson(v.hull)).set("mass", v.mass);
  vessel.set("centre_of_gravity", vec(v.centre_of_gravity));
  vessel.set("inertia", inertia(v.inertia)).set("added_mass", dofMap(v.added_mass));
  JsonValue damping = JsonValue::object();
  damping.set("linear", dofMap(v.damping.linear)).set("quadratic", dofMap(v.damping.quadratic));
  damping.set("roll_damping_ratio", v.damping.roll_damping_ratio
                                        ? JsonValue(*v.damping.roll_damping_ratio)
                                        : JsonValue());
  vessel.set("damping", damping).set("surge_form_factor", v.surge_form_factor);
  if (v.hydrodynamics) {
    const HydrodynamicsSpec& h = *v.hydrodynamics;
    JsonValue hydro = JsonValue::object();
    hydro.set("file", h.file).set("format", h.format);
    if (h.body_name.empty()) {
      hydro.set("body", h.body_index);
    } else {
      hydro.set("body", h.body_name);
    }
    hydro.set("radiation", h.radiation == HydrodynamicsSpec::Radiation::kStateSpace
                               ? "state_space"
                               : "convolution");
    hydro.set("excitation", h.excitation == HydrodynamicsSpec::Excitation::kLinear
                                ? "linear"
                                : "nonlinear_froude_krylov");
    hydro.set("origin", vec(h.origin)).set("memory_duration", h.memory_duration);
    hydro.set("memory_time_step", h.memory_time_step).set("fit_tolerance", h.fit_tolerance);
    vessel.set("hydrodynamics", hydro);
  }
  return vessel;
}

JsonValue cargoToJson(const std::vector<CargoSpec>& items) {
  JsonValue cargo = JsonValue::array();
  for (const auto& c : items) {
    JsonValue item = JsonValue::object();
    item.set("name", c.name).set("mass", c.mass).set("size", vec(c.size));
    if (c.inertia) item.set("inertia", inertia(*c.inertia));
    item.set("centre_of_gravity", vec(c.centre_of_gravity)).set("load", handOver(c.load));
    if (c.unload) item.set("unload", handOver(*c.unload));
    item.set("ship_crane", c.ship_crane).set("crane", c.crane);
    item.set("allow_outside_footprint", c.allow_outside_footprint);
    cargo.push(item);
  }
  return cargo;
}

JsonValue tanksToJson(const std::vector<TankSpec>& items) {
  JsonValue tanks = JsonValue::array();
  for (const auto& t : items) {
    JsonValue item = JsonValue::object();
    item.set("name", t.name).set("centre", vec(t.centre)).set("size", vec(t.size));
    item.set("initial_volume", t.initial_fill).set("density", t.water_density);
    tanks.push(item);
  }
  return tanks;
}

JsonValue transfersToJson(const std::vector<TransferSpec>& items) {
  JsonValue transfers = JsonValue::array();
  for (const auto& t : items) {
    JsonValue item = JsonValue::object();
    item.set("from", t.from).set("to", t.to).set("start", t.start).set("volume", t.volume);
    item.set("flow_rate", t.flow_rate);
    transfers.push(item);
  }
  return transfers;
}

JsonValue loadToJson(const LoadSpec& l) {
  JsonValue item = JsonValue::object();
  for (const auto& t : kLoadTypes)
    if (t.type == l.type) item.set("type", t.word);
  item.set("name", l.name).set("value", JsonValue::raw(l.value_input));
  switch (l.type) {
    case LoadSpec::Type::kForce:
    case LoadSpec::Type::kThrust: item.set("point", vec(l.point)); [[fallthrough]];
    case LoadSpec::Type::kMoment:
      item.set("direction", vec(l.direction)).set("frame", l.world_frame ? "world" : "body");
      break;
    case LoadSpec::Type::kWind:
      item.set("wind_speed", l.wind_speed).set("lateral_area", l.lateral_area);
      item.set("lever", l.lever);
      break;
    default: break;
  }
  return item;
}

JsonValue simulationToJson(const SimulationSpec& sim) {
  JsonValue simulation = JsonValue::object();
  simulation.set("duration", sim.duration).set("output_interval", sim.output_interval);
  simulation.set("integrator", sim.integrator).set("accuracy", sim.accuracy);
  simulation.set("start_at_equilibrium", sim.start_at_equilibrium);
  JsonValue offset = JsonValue::object();
  offset.set("roll_deg", radToDeg(sim.initial_offset[0]));
  offset.set("pitch_deg", radToDeg(sim.initial_offset[1]));
  offset.set("heave_m", sim.initial_offset[2]);
  simulation.set("initial_offset", offset).set("capsize_heel_deg", radToDeg(sim.capsize_heel));
  return simulation;
}

// a line's or fender's law: {stiffness} or {table: [[x, F], ...]}
void setCurve(const ElasticCurve& curve, JsonValue* out) {
  if (curve.isLinear()) {
    out->set("stiffness", curve.getStiffness());
    return;
  }
  JsonValue table = JsonValue::array();
  for (const CurvePoint& p : curve.getPoints()) table.push(JsonValue::numbers({p.first, p.second}));
  out->set("table", table);
}

JsonValue mooringsToJson(const std::vector<MooringSpec>& moorings) {
  JsonValue out = JsonValue::array();
  for (const MooringSpec& m : moorings) {
    JsonValue line = JsonValue::object();
    line.set("name", m.line.name).set("fairlead", vec(m.line.p_B_fairlead));
    line.set("anchor", vec(m.line.p_W_anchor));
    if (m.pretension > 0.0) {
      line.set("pretension", m.pretension);
    } else {
      line.set("length", m.line.length);
    }
    setCurve(m.line.curve, &line);
    line.set("damping", m.line.damping);
    out.push(line);
  }
  return out;
}

JsonValue fendersToJson(const std::vector<FenderSpec>& fenders) {
  JsonValue out = JsonValue::array();
  for (const FenderSpec& f : fenders) {
    JsonValue fender = JsonValue::object();
    fender.set("name", f.name).set("position", vec(f.p_W_face)).set("normal", vec(f.n_W));
    fender.set("hull_point", vec(f.p_B_contact));
    setCurve(f.curve, &fender);
    fender.set("friction", f.friction).set("friction_speed", f.friction_speed);
    out.push(fender);
  }
  return out;
}

}  // namespace

JsonValue scenarioToJson(const Scenario& s) {
  JsonValue root = JsonValue::object();
  root.set("name", s.name);
  if (!s.description.empty()) root.set("description", s.description);
  root.set("file", s.file);
  root.set("environment", environmentToJson(s.environment));
  root.set("vessel", vesselToJson(s.vessel));
  root.set("cargo", cargoToJson(s.cargo));
  root.set("tanks", tanksToJson(s.tanks));
  root.set("transfers", transfersToJson(s.transfers));
  JsonValue loads = JsonValue::array();
  for (const auto& l : s.loads) loads.push(loadToJson(l));
  root.set("loads", loads);
  root.set("simulation", simulationToJson(s.simulation));
  JsonValue compare = JsonValue::array();
  for (const auto& m : s.compare) compare.push(m);
  root.set("compare", compare);
  if (!s.moorings.empty()) root.set("moorings", mooringsToJson(s.moorings));
  if (!s.fenders.empty()) root.set("fenders", fendersToJson(s.fenders));
  return root;
}

}  // namespace shipmotion
