// scenarioToJson: the scenario written back section by section, in the file's key names and
// units (degrees), for summary.json.
#include "src/scenario/scenario_reader.h"

#include <vector>

#include "src/scenario/section_readers.h"

namespace shipmotion {

namespace {

using scenario_input::kDofNames;
using scenario_input::kLoadTypes;

Json vec(const Vector3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json dofMap(const Vector6& v) {
  Json out = Json::object();
  for (int i = 0; i < 6; ++i) out[kDofNames[i]] = v[i];
  return out;
}

Json inertia(const Matrix3& I) {
  Json out = Json::object();
  out["xx"] = I(0, 0);
  out["yy"] = I(1, 1);
  out["zz"] = I(2, 2);
  out["xy"] = I(0, 1);
  out["xz"] = I(0, 2);
  out["yz"] = I(1, 2);
  return out;
}

Json handOver(const HandOverSpec& h) {
  Json out = Json::object();
  out["time"] = h.time;
  out["duration"] = h.duration;
  return out;
}

Json wavesToJson(const WaveSpec& w) {
  Json waves = Json::object();
  switch (w.type) {
    case WaveSpec::Type::kNone: waves["type"] = "none"; break;
    case WaveSpec::Type::kRegular:
      waves["type"] = "regular";
      waves["amplitude"] = w.amplitude;
      waves["period"] = w.period;
      waves["phase_deg"] = radToDeg(w.phase);
      break;
    case WaveSpec::Type::kJonswap:
    case WaveSpec::Type::kPiersonMoskowitz:
      waves["type"] = w.type == WaveSpec::Type::kJonswap ? "jonswap" : "pierson_moskowitz";
      waves["significant_height"] = w.significant_height;
      waves["peak_period"] = w.peak_period;
      if (w.type == WaveSpec::Type::kJonswap) waves["gamma"] = w.gamma;
      waves["components"] = w.components;
      waves["seed"] = w.seed;
      break;
  }
  if (w.type != WaveSpec::Type::kNone) {
    waves["heading_deg"] = radToDeg(w.heading);
    waves["water_depth"] = w.water_depth;
    waves["ramp_time"] = w.ramp_time;
  }
  return waves;
}

Json environmentToJson(const EnvironmentSpec& e) {
  Json env = Json::object();
  env["water_density"] = e.water_density;
  env["gravity"] = e.gravity;
  env["waves"] = wavesToJson(e.waves);
  return env;
}

Json hullToJson(const HullSpec& h) {
  Json hull = Json::object();
  switch (h.type) {
    case HullSpec::Type::kBox: hull["type"] = "box"; break;
    case HullSpec::Type::kWigley: hull["type"] = "wigley"; break;
    case HullSpec::Type::kStl:
      hull["type"] = "stl";
      hull["file"] = h.file;
      break;
    case HullSpec::Type::kSphere:
      hull["type"] = "sphere";
      hull["radius"] = h.radius;
      break;
  }
  if (h.type != HullSpec::Type::kStl) {
    hull["length"] = h.length;
    hull["beam"] = h.beam;
    hull["depth"] = h.depth;
    if (h.type == HullSpec::Type::kWigley) hull["draft"] = h.draft;
    hull["resolution"] = h.resolution;
  } else if (h.length > 0.0) {
    hull["length"] = h.length;  // else the waterline length from the mesh
  }
  return hull;
}

Json vesselToJson(const VesselSpec& v) {
  Json vessel = Json::object();
  vessel["hull"] = hullToJson(v.hull);
  vessel["mass"] = v.mass;
  vessel["centre_of_gravity"] = vec(v.centre_of_gravity);
  vessel["inertia"] = inertia(v.inertia);
  vessel["added_mass"] = dofMap(v.added_mass);
  Json damping = Json::object();
  damping["linear"] = dofMap(v.damping.linear);
  damping["quadratic"] = dofMap(v.damping.quadratic);
  damping["roll_damping_ratio"] =
      v.damping.roll_damping_ratio ? Json(*v.damping.roll_damping_ratio) : Json();
  vessel["damping"] = damping;
  vessel["surge_form_factor"] = v.surge_form_factor;
  if (v.hydrodynamics) {
    const HydrodynamicsSpec& h = *v.hydrodynamics;
    Json hydro = Json::object();
    hydro["file"] = h.file;
    hydro["format"] = h.format;
    if (h.body_name.empty()) {
      hydro["body"] = h.body_index;
    } else {
      hydro["body"] = h.body_name;
    }
    hydro["radiation"] =
        h.radiation == HydrodynamicsSpec::Radiation::kStateSpace ? "state_space" : "convolution";
    hydro["excitation"] = h.excitation == HydrodynamicsSpec::Excitation::kLinear
                              ? "linear"
                              : "nonlinear_froude_krylov";
    hydro["hydrostatics"] =
        h.hydrostatics == HydrodynamicsSpec::Hydrostatics::kLinear ? "linear" : "nonlinear";
    hydro["origin"] = vec(h.origin);
    hydro["memory_duration"] = h.memory_duration;
    hydro["memory_time_step"] = h.memory_time_step;
    hydro["fit_tolerance"] = h.fit_tolerance;
    vessel["hydrodynamics"] = hydro;
  }
  return vessel;
}

Json cargoToJson(const std::vector<CargoSpec>& items) {
  Json cargo = Json::array();
  for (const auto& c : items) {
    Json item = Json::object();
    item["name"] = c.name;
    item["mass"] = c.mass;
    item["size"] = vec(c.size);
    if (c.inertia) item["inertia"] = inertia(*c.inertia);
    item["centre_of_gravity"] = vec(c.centre_of_gravity);
    item["load"] = handOver(c.load);
    if (c.unload) item["unload"] = handOver(*c.unload);
    item["ship_crane"] = c.ship_crane;
    item["crane"] = c.crane;
    item["allow_outside_footprint"] = c.allow_outside_footprint;
    cargo.push_back(item);
  }
  return cargo;
}

Json tanksToJson(const std::vector<TankSpec>& items) {
  Json tanks = Json::array();
  for (const auto& t : items) {
    Json item = Json::object();
    item["name"] = t.name;
    item["centre"] = vec(t.centre);
    item["size"] = vec(t.size);
    item["initial_volume"] = t.initial_fill;
    item["density"] = t.water_density;
    tanks.push_back(item);
  }
  return tanks;
}

Json transfersToJson(const std::vector<TransferSpec>& items) {
  Json transfers = Json::array();
  for (const auto& t : items) {
    Json item = Json::object();
    item["from"] = t.from;
    item["to"] = t.to;
    item["start"] = t.start;
    item["volume"] = t.volume;
    item["flow_rate"] = t.flow_rate;
    transfers.push_back(item);
  }
  return transfers;
}

Json loadToJson(const LoadSpec& l) {
  Json item = Json::object();
  for (const auto& t : kLoadTypes)
    if (t.type == l.type) item["type"] = t.word;
  item["name"] = l.name;
  item["value"] = Json::parse(l.value_input);
  switch (l.type) {
    case LoadSpec::Type::kForce:
    case LoadSpec::Type::kThrust: item["point"] = vec(l.point); [[fallthrough]];
    case LoadSpec::Type::kMoment:
      item["direction"] = vec(l.direction);
      item["frame"] = l.world_frame ? "world" : "body";
      break;
    case LoadSpec::Type::kWind:
      item["wind_speed"] = l.wind_speed;
      item["lateral_area"] = l.lateral_area;
      item["lever"] = l.lever;
      break;
    default: break;
  }
  return item;
}

Json simulationToJson(const SimulationSpec& sim) {
  Json simulation = Json::object();
  simulation["duration"] = sim.duration;
  simulation["output_interval"] = sim.output_interval;
  simulation["integrator"] = sim.integrator;
  simulation["accuracy"] = sim.accuracy;
  simulation["start_at_equilibrium"] = sim.start_at_equilibrium;
  Json offset = Json::object();
  offset["roll_deg"] = radToDeg(sim.initial_offset[0]);
  offset["pitch_deg"] = radToDeg(sim.initial_offset[1]);
  offset["heave_m"] = sim.initial_offset[2];
  simulation["initial_offset"] = offset;
  simulation["capsize_heel_deg"] = radToDeg(sim.capsize_heel);
  return simulation;
}

// a line's or fender's law: {stiffness} or {table: [[x, F], ...]}
void setCurve(const ElasticCurve& curve, Json* out) {
  if (curve.isLinear()) {
    (*out)["stiffness"] = curve.getStiffness();
    return;
  }
  Json table = Json::array();
  for (const CurvePoint& p : curve.getPoints()) table.push_back(Json::array({p.first, p.second}));
  (*out)["table"] = table;
}

Json mooringsToJson(const std::vector<MooringSpec>& moorings) {
  Json out = Json::array();
  for (const MooringSpec& m : moorings) {
    Json line = Json::object();
    line["name"] = m.line.name;
    line["fairlead"] = vec(m.line.p_B_fairlead);
    line["anchor"] = vec(m.line.p_W_anchor);
    if (m.pretension > 0.0) {
      line["pretension"] = m.pretension;
    } else {
      line["length"] = m.line.length;
    }
    setCurve(m.line.curve, &line);
    line["damping"] = m.line.damping;
    out.push_back(line);
  }
  return out;
}

Json fendersToJson(const std::vector<FenderSpec>& fenders) {
  Json out = Json::array();
  for (const FenderSpec& f : fenders) {
    Json fender = Json::object();
    fender["name"] = f.name;
    fender["position"] = vec(f.p_W_face);
    fender["normal"] = vec(f.n_W);
    fender["hull_point"] = vec(f.p_B_contact);
    setCurve(f.curve, &fender);
    fender["friction"] = f.friction;
    fender["friction_speed"] = f.friction_speed;
    out.push_back(fender);
  }
  return out;
}

}  // namespace

Json scenarioToJson(const Scenario& s) {
  Json root = Json::object();
  root["name"] = s.name;
  if (!s.description.empty()) root["description"] = s.description;
  root["file"] = s.file;
  root["environment"] = environmentToJson(s.environment);
  root["vessel"] = vesselToJson(s.vessel);
  root["cargo"] = cargoToJson(s.cargo);
  root["tanks"] = tanksToJson(s.tanks);
  root["transfers"] = transfersToJson(s.transfers);
  Json loads = Json::array();
  for (const auto& l : s.loads) loads.push_back(loadToJson(l));
  root["loads"] = loads;
  root["simulation"] = simulationToJson(s.simulation);
  Json compare = Json::array();
  for (const auto& m : s.compare) compare.push_back(m);
  root["compare"] = compare;
  if (!s.moorings.empty()) root["moorings"] = mooringsToJson(s.moorings);
  if (!s.fenders.empty()) root["fenders"] = fendersToJson(s.fenders);
  return root;
}

}  // namespace shipmotion
