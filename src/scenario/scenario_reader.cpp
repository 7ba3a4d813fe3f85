#include "src/scenario/scenario_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <Eigen/Cholesky>

#include "src/scenario/time_function_input.h"

namespace shipmotion {

namespace {

const std::vector<std::string> kDofNames = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
const std::vector<std::string> kIntegrators = {"cpodes", "rk_merson", "rk_feldberg", "rk3",
                                               "verlet"};

double number(const InputNode& node, const std::string& key, const std::string& what) {
  return node.child(key, what).asDouble();
}

double numberOr(const InputNode& node, const std::string& key, double fallback) {
  const auto child = node.optionalChild(key);
  return child ? child->asDouble() : fallback;
}

// a number with a range check: lo < x (or lo <= x) and x <= hi (or x < hi)
struct Range {
  double lo = -HUGE_VAL;
  double hi = HUGE_VAL;
  bool lo_open = false;
  bool hi_open = false;
  std::string unit;
};

Range positive(const std::string& unit) { return {0.0, HUGE_VAL, true, false, unit}; }
Range nonNegative(const std::string& unit) { return {0.0, HUGE_VAL, false, false, unit}; }

std::string rangeText(const Range& r) {
  std::string lo = r.lo_open ? "> " : ">= ";
  std::string hi = r.hi_open ? "< " : "<= ";
  std::string text;
  if (r.lo != -HUGE_VAL) text += lo + formatNumber(r.lo);
  if (r.hi != HUGE_VAL) text += (text.empty() ? "" : " and ") + hi + formatNumber(r.hi);
  if (!r.unit.empty()) text += " (" + r.unit + ")";
  return text;
}

double checked(const InputNode& node, const Range& r) {
  const double x = node.asDouble();
  const bool ok_lo = r.lo_open ? x > r.lo : x >= r.lo;
  const bool ok_hi = r.hi_open ? x < r.hi : x <= r.hi;
  if (!ok_lo || !ok_hi) node.fail("must be " + rangeText(r));
  return x;
}

double rangedNumber(const InputNode& node, const std::string& key, const Range& r) {
  return checked(node.child(key, rangeText(r)), r);
}

double rangedNumberOr(const InputNode& node, const std::string& key, const Range& r,
                      double fallback) {
  const auto child = node.optionalChild(key);
  return child ? checked(*child, r) : fallback;
}

bool boolOr(const InputNode& node, const std::string& key, bool fallback) {
  const auto child = node.optionalChild(key);
  return child ? child->asBool() : fallback;
}

// names used in column and directory names
void checkName(const InputNode& node, const std::string& name, const std::string& what) {
  bool ok = !name.empty() && name.size() <= 64;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      ok = false;
  if (!ok) node.fail(what + " must be 1-64 characters of letters, digits, '_', '-' or '.'");
}

std::string resolvePath(const InputNode& node, const std::string& name) {
  std::filesystem::path path(name);
  if (path.is_relative()) path = std::filesystem::path(node.getBaseDirectory()) / path;
  return path.lexically_normal().string();
}

WaveSpec readWaves(const InputNode& node) {
  node.requireMap("wave description");
  WaveSpec waves;
  const std::string type = node.child("type", "wave type").asChoice(
      {"none", "regular", "jonswap", "pierson_moskowitz"});
  std::vector<std::string> common = {"type", "heading_deg", "water_depth", "ramp_time"};
  if (type == "none") {
    node.checkKeys({"type"});
    return waves;
  }
  if (type == "regular") {
    common.insert(common.end(), {"amplitude", "period", "phase_deg"});
    node.checkKeys(common);
    waves.type = WaveSpec::Type::kRegular;
    waves.amplitude = rangedNumber(node, "amplitude", nonNegative("m"));
    waves.period = rangedNumber(node, "period", positive("s"));
    waves.phase = degToRad(numberOr(node, "phase_deg", 0.0));
  } else {
    common.insert(common.end(), {"significant_height", "peak_period", "components", "seed"});
    if (type == "jonswap") common.push_back("gamma");
    node.checkKeys(common);
    waves.type = type == "jonswap" ? WaveSpec::Type::kJonswap
                                   : WaveSpec::Type::kPiersonMoskowitz;
    waves.significant_height = rangedNumber(node, "significant_height", positive("m"));
    waves.peak_period = rangedNumber(node, "peak_period", positive("s"));
    waves.gamma = type == "jonswap" ? rangedNumberOr(node, "gamma", {1.0, 10.0, false, false, ""}, 3.3) : 1.0;
    if (const auto c = node.optionalChild("components")) {
      const long long n = c->asInteger();
      c->check(n >= 1 && n <= 10000, "must be a whole number from 1 to 10000");
      waves.components = static_cast<int>(n);
    }
    if (const auto s = node.optionalChild("seed")) {
      const long long seed = s->asInteger();
      s->check(seed >= 0 && seed <= 4294967295LL, "must be a whole number from 0 to 4294967295");
      waves.seed = static_cast<unsigned>(seed);
    }
  }
  waves.heading = degToRad(rangedNumberOr(node, "heading_deg", {-360.0, 360.0, false, false,
                                                                "deg"}, 180.0));
  waves.water_depth = rangedNumberOr(node, "water_depth", nonNegative("m; 0 = deep water"), 0.0);
  waves.ramp_time = rangedNumberOr(node, "ramp_time", nonNegative("s"), 0.0);
  return waves;
}

EnvironmentSpec readEnvironment(const std::optional<InputNode>& node) {
  EnvironmentSpec env;
  if (!node) return env;
  node->requireMap("environment");
  node->checkKeys({"water_density", "gravity", "waves"});
  env.water_density =
      rangedNumberOr(*node, "water_density", {500.0, 2000.0, false, false, "kg/m^3"},
                     kDefaultWaterDensity);
  env.gravity = rangedNumberOr(*node, "gravity", {0.0, 30.0, true, false, "m/s^2"},
                               kDefaultGravity);
  if (const auto waves = node->optionalChild("waves")) env.waves = readWaves(*waves);
  return env;
}

HullSpec readHull(const InputNode& node) {
  node.requireMap("hull: {type: box|wigley|stl, ...}");
  HullSpec hull;
  const std::string type = node.child("type", "hull type").asChoice({"box", "wigley", "stl"});
  if (type == "stl") {
    node.checkKeys({"type", "file"});
    hull.type = HullSpec::Type::kStl;
    const InputNode file = node.child("file", "STL file, relative to the scenario file");
    hull.file = resolvePath(node, file.asString());
    if (!std::filesystem::is_regular_file(hull.file)) file.fail("no such file: " + hull.file);
    return hull;
  }
  if (type == "box") {
    node.checkKeys({"type", "length", "beam", "depth", "resolution"});
  } else {
    node.checkKeys({"type", "length", "beam", "depth", "draft", "resolution"});
    hull.type = HullSpec::Type::kWigley;
  }
  hull.length = rangedNumber(node, "length", positive("m"));
  hull.beam = rangedNumber(node, "beam", positive("m"));
  hull.depth = rangedNumber(node, "depth", positive("m, keel to deck"));
  if (hull.type == HullSpec::Type::kWigley) {
    const InputNode draft = node.child("draft", "design draft in m, > 0 and <= depth");
    hull.draft = checked(draft, {0.0, hull.depth, true, false, "m, at most the depth"});
  }
  if (const auto r = node.optionalChild("resolution")) {
    const long long n = r->asInteger();
    r->check(n >= 0 && n <= 10000, "must be a whole number from 0 (default) to 10000");
    hull.resolution = static_cast<int>(n);
  }
  return hull;
}

Vector6 readDofMap(const InputNode& node, const std::string& unit) {
  node.requireMap("per degree of freedom: {surge, sway, heave, roll, pitch, yaw}");
  node.checkKeys(kDofNames);
  Vector6 out = Vector6::Zero();
  for (int i = 0; i < 6; ++i) out[i] = rangedNumberOr(node, kDofNames[i], nonNegative(unit), 0.0);
  return out;
}

Matrix3 readInertia(const InputNode& node) {
  node.requireMap("inertia {xx, yy, zz, xy, xz, yz} in kg m^2");
  node.checkKeys({"xx", "yy", "zz", "xy", "xz", "yz"});
  Matrix3 I;
  I(0, 0) = rangedNumber(node, "xx", positive("kg m^2"));
  I(1, 1) = rangedNumber(node, "yy", positive("kg m^2"));
  I(2, 2) = rangedNumber(node, "zz", positive("kg m^2"));
  I(0, 1) = I(1, 0) = numberOr(node, "xy", 0.0);
  I(0, 2) = I(2, 0) = numberOr(node, "xz", 0.0);
  I(1, 2) = I(2, 1) = numberOr(node, "yz", 0.0);
  // a rigid body's principal moments obey the triangle inequality
  const double a = I(0, 0), b = I(1, 1), c = I(2, 2);
  const double slack = 1e-9 * (a + b + c);
  if (a > b + c + slack || b > a + c + slack || c > a + b + slack)
    node.fail("moments violate the triangle inequality (xx <= yy + zz, ...): not a rigid body");
  if (I.determinant() <= 0.0 || I.llt().info() != Eigen::Success)
    node.fail("inertia matrix must be positive definite");
  return I;
}

VesselSpec readVessel(const InputNode& node) {
  node.requireMap("vessel");
  node.checkKeys({"hull", "mass", "centre_of_gravity", "radii_of_gyration", "inertia",
                  "added_mass", "damping", "surge_form_factor"});
  VesselSpec vessel;
  vessel.hull = readHull(node.child("hull", "hull: {type: box|wigley|stl, ...}"));
  vessel.mass = rangedNumber(node, "mass", positive("kg, lightship"));
  const InputNode g = node.child("centre_of_gravity", "[x, y, z] in m in B");
  vessel.centre_of_gravity = g.asVector3("[x forward of midship, y to port, z above keel] m");
  if (vessel.hull.type != HullSpec::Type::kStl) {
    const Vector3& p = vessel.centre_of_gravity;
    const HullSpec& h = vessel.hull;
    if (std::fabs(p.x()) > h.length / 2 || std::fabs(p.y()) > h.beam / 2 || p.z() < 0.0 ||
        p.z() > 3.0 * h.depth)
      g.fail("must lie within the hull's length and beam, above the keel and below 3 x depth");
  }
  const bool has_radii = node.has("radii_of_gyration"), has_inertia = node.has("inertia");
  if (has_radii && has_inertia)
    node.child("inertia", "").fail("give either radii_of_gyration or inertia, not both");
  if (has_inertia) {
    vessel.inertia = readInertia(node.child("inertia", ""));
  } else {
    Vector3 r;
    if (has_radii) {
      const InputNode radii = node.child("radii_of_gyration", "[r_xx, r_yy, r_zz] in m");
      r = radii.asVector3("[r_xx, r_yy, r_zz] m about G");
      radii.check(r.minCoeff() > 0.0, "radii of gyration must be > 0 (m)");
      radii.check(r[0] <= std::hypot(r[1], r[2]) && r[1] <= std::hypot(r[0], r[2]) &&
                      r[2] <= std::hypot(r[0], r[1]),
                  "radii violate the triangle inequality r_xx^2 <= r_yy^2 + r_zz^2 (...)");
    } else {
      // common estimates: 0.35 B in roll, 0.25 L in pitch and yaw (STL: unknown, required)
      if (vessel.hull.type == HullSpec::Type::kStl)
        node.child("radii_of_gyration", "[r_xx, r_yy, r_zz] in m; required for an STL hull");
      r = {0.35 * vessel.hull.beam, 0.25 * vessel.hull.length, 0.25 * vessel.hull.length};
    }
    vessel.inertia = Matrix3::Zero();
    for (int i = 0; i < 3; ++i) vessel.inertia(i, i) = vessel.mass * r[i] * r[i];
  }
  if (const auto a = node.optionalChild("added_mass"))
    vessel.added_mass = readDofMap(*a, "kg for surge, sway, heave; kg m^2 for roll, pitch, yaw");
  if (const auto d = node.optionalChild("damping")) {
    d->requireMap("damping {linear, quadratic, roll_damping_ratio}");
    d->checkKeys({"linear", "quadratic", "roll_damping_ratio"});
    if (const auto l = d->optionalChild("linear"))
      vessel.damping.linear = readDofMap(*l, "N s/m; N m s/rad for roll, pitch, yaw");
    if (const auto q = d->optionalChild("quadratic"))
      vessel.damping.quadratic = readDofMap(*q, "N s^2/m^2; N m s^2/rad^2 for roll, pitch, yaw");
    if (const auto z = d->optionalChild("roll_damping_ratio"))
      vessel.damping.roll_damping_ratio = checked(*z, {0.0, 1.0, false, true, "fraction of critical"});
  }
  vessel.surge_form_factor = rangedNumberOr(node, "surge_form_factor",
                                            {-1.0, 5.0, false, false, "< 0 turns resistance off"},
                                            0.0);
  return vessel;
}

HandOverSpec readHandOver(const InputNode& node) {
  node.requireMap("{time: s, duration: s}");
  node.checkKeys({"time", "duration"});
  HandOverSpec h;
  h.time = rangedNumber(node, "time", nonNegative("s"));
  h.duration = rangedNumberOr(node, "duration", nonNegative("s; 0 = at once"), 0.0);
  return h;
}

CargoSpec readCargo(const InputNode& node) {
  node.requireMap("cargo item");
  node.checkKeys({"name", "mass", "size", "inertia", "centre_of_gravity", "load", "unload",
                  "ship_crane", "crane", "allow_outside_footprint"});
  CargoSpec c;
  const InputNode name = node.child("name", "cargo name");
  c.name = name.asString();
  checkName(name, c.name, "a cargo name");
  c.mass = rangedNumber(node, "mass", positive("kg"));
  const InputNode size = node.child("size", "[length, width, height] in m");
  c.size = size.asVector3("[length, width, height] m");
  size.check(c.size.minCoeff() > 0.0, "sizes must be > 0 (m)");
  if (const auto inertia = node.optionalChild("inertia")) c.inertia = readInertia(*inertia);
  c.centre_of_gravity =
      node.child("centre_of_gravity", "[x, y, z] in m in B when on board").asVector3("[x, y, z] m");
  c.load = readHandOver(node.child("load", "{time: s, duration: s}"));
  if (const auto unload = node.optionalChild("unload")) {
    c.unload = readHandOver(*unload);
    if (c.unload->time < c.load.time + c.load.duration)
      unload->child("time", "").fail("the unload must start after the load ends (load.time + "
                                     "load.duration = " +
                                     formatNumber(c.load.time + c.load.duration) + " s)");
  }
  c.ship_crane = boolOr(node, "ship_crane", false);
  c.crane = c.ship_crane ? "ship" : "quay";
  if (const auto crane = node.optionalChild("crane")) {
    c.crane = crane->asString();
    checkName(*crane, c.crane, "a crane name");
  }
  c.allow_outside_footprint = boolOr(node, "allow_outside_footprint", false);
  return c;
}

// the item's G over the hull's plan at the deck: box |x| <= L/2, |y| <= B/2; Wigley
// |y| <= (B/2)(1 - (2x/L)^2) at that x. STL hulls: the plan is not known here, no check.
void checkCargoOverHull(const InputNode& item_node, const CargoSpec& c, const HullSpec& h) {
  if (h.type == HullSpec::Type::kStl || c.allow_outside_footprint) return;
  const double x = c.centre_of_gravity.x(), y = c.centre_of_gravity.y();
  const double half_length = h.length / 2;
  double half_breadth = h.beam / 2;
  std::string breadth_text = formatNumber(half_breadth) + " m";
  if (h.type == HullSpec::Type::kWigley) {
    const double xi = std::min(std::fabs(2.0 * x / h.length), 1.0);
    half_breadth = h.beam / 2 * (1.0 - xi * xi);
    breadth_text = "(B/2)(1 - (2x/L)^2) = " + formatNumber(half_breadth) + " m at this x";
  }
  if (std::fabs(x) <= half_length && std::fabs(y) <= half_breadth) return;
  item_node.child("centre_of_gravity", "").fail(
      "the centre of cargo item '" + c.name + "' lies outside the hull's footprint (|x| <= " +
      formatNumber(half_length) + " m, |y| <= " + breadth_text + "); set " +
      item_node.getPath() +
      ".allow_outside_footprint: true for an item that overhangs on purpose");
}

TankSpec readTank(const InputNode& node, double default_density) {
  node.requireMap("tank");
  node.checkKeys({"name", "centre", "size", "initial_volume", "density"});
  TankSpec t;
  const InputNode name = node.child("name", "tank name");
  t.name = name.asString();
  checkName(name, t.name, "a tank name");
  name.check(t.name != "sea", "'sea' is reserved for transfers to and from the sea");
  t.centre = node.child("centre", "[x, y, z] of the box centre in m in B").asVector3("[x, y, z] m");
  const InputNode size = node.child("size", "[length, width, height] in m");
  t.size = size.asVector3("[length, width, height] m");
  size.check(t.size.minCoeff() > 0.0, "sizes must be > 0 (m)");
  const double capacity = t.size.prod();
  t.initial_fill = rangedNumberOr(node, "initial_volume",
                                  {0.0, capacity, false, false, "m^3, at most the tank volume " +
                                                                     formatNumber(capacity)},
                                  0.0);
  t.water_density = rangedNumberOr(node, "density", {500.0, 2000.0, false, false, "kg/m^3"},
                                   default_density);
  return t;
}

TransferSpec readTransfer(const InputNode& node, const std::vector<TankSpec>& tanks) {
  node.requireMap("transfer");
  node.checkKeys({"from", "to", "start", "volume", "flow_rate"});
  std::vector<std::string> names = {"sea"};
  for (const auto& t : tanks) names.push_back(t.name);
  TransferSpec tr;
  const InputNode from = node.child("from", "tank name or sea");
  tr.from = from.asChoice(names);
  const InputNode to = node.child("to", "tank name or sea");
  tr.to = to.asChoice(names);
  to.check(tr.to != tr.from, "'from' and 'to' must differ");
  tr.start = rangedNumberOr(node, "start", nonNegative("s"), 0.0);
  tr.volume = rangedNumber(node, "volume", positive("m^3"));
  tr.flow_rate = rangedNumber(node, "flow_rate", positive("m^3/s"));
  return tr;
}

// volumes are piecewise linear in time, so the extremes are at transfer starts and ends.
void checkTankLevels(const InputNode& transfers_node, const std::vector<TankSpec>& tanks,
                     const std::vector<TransferSpec>& transfers) {
  std::vector<double> times = {0.0};
  for (const auto& tr : transfers) {
    times.push_back(tr.start);
    times.push_back(tr.start + tr.volume / tr.flow_rate);
  }
  std::sort(times.begin(), times.end());
  for (double t : times) {
    for (const auto& tank : tanks) {
      double volume = tank.initial_fill;
      size_t last = 0;
      bool touched = false;
      for (size_t i = 0; i < transfers.size(); ++i) {
        const auto& tr = transfers[i];
        const double moved = std::clamp((t - tr.start) * tr.flow_rate, 0.0, tr.volume);
        if (tr.to == tank.name) volume += moved;
        if (tr.from == tank.name) volume -= moved;
        if ((tr.to == tank.name || tr.from == tank.name) && tr.start <= t) {
          last = i;
          touched = true;
        }
      }
      if (!touched) continue;
      const double capacity = tank.size.prod();
      const double tol = 1e-9 * std::max(1.0, capacity);
      if (volume < -tol)
        transfers_node.element(last).fail("tank '" + tank.name + "' would run dry at t = " +
                                          formatNumber(t) + " s (volume " + formatNumber(volume) +
                                          " m^3)");
      if (volume > capacity + tol)
        transfers_node.element(last).fail("tank '" + tank.name + "' would overflow at t = " +
                                          formatNumber(t) + " s (" + formatNumber(volume) +
                                          " m^3 > capacity " + formatNumber(capacity) + " m^3)");
    }
  }
}

struct LoadType {
  const char* word;
  LoadSpec::Type type;
  const char* unit;
};
const LoadType kLoadTypes[] = {
    {"heeling_moment", LoadSpec::Type::kHeelingMoment, "N m about x_B"},
    {"trimming_moment", LoadSpec::Type::kTrimmingMoment, "N m about y_B"},
    {"yaw_moment", LoadSpec::Type::kYawMoment, "N m about z_B"},
    {"force", LoadSpec::Type::kForce, "N along direction"},
    {"moment", LoadSpec::Type::kMoment, "N m about direction"},
    {"wind", LoadSpec::Type::kWind, "gust factor"},
    {"thrust", LoadSpec::Type::kThrust, "N along direction"},
};

LoadSpec readLoad(const InputNode& node) {
  node.requireMap("load {type: ..., value: ...}");
  std::vector<std::string> words;
  for (const auto& t : kLoadTypes) words.push_back(t.word);
  const std::string word = node.child("type", "load type").asChoice(words);
  LoadSpec load;
  for (const auto& t : kLoadTypes)
    if (word == t.word) load.type = t.type;
  const bool directed = load.type == LoadSpec::Type::kForce ||
                        load.type == LoadSpec::Type::kMoment ||
                        load.type == LoadSpec::Type::kThrust;
  std::vector<std::string> keys = {"type", "name", "value"};
  if (directed) keys.insert(keys.end(), {"direction", "frame"});
  if (load.type == LoadSpec::Type::kForce || load.type == LoadSpec::Type::kThrust)
    keys.push_back("point");
  if (load.type == LoadSpec::Type::kWind) keys.insert(keys.end(), {"wind_speed", "lateral_area", "lever"});
  node.checkKeys(keys);
  load.name = word;
  if (const auto name = node.optionalChild("name")) {
    load.name = name->asString();
    checkName(*name, load.name, "a load name");
  }
  if (load.type == LoadSpec::Type::kWind) {
    load.wind_speed = rangedNumber(node, "wind_speed", nonNegative("m/s"));
    load.lateral_area = rangedNumber(node, "lateral_area", positive("m^2"));
    load.lever = number(node, "lever", "m, centre of the lateral area above half draft");
    if (const auto value = node.optionalChild("value")) {
      load.value = readTimeFunction(*value);
      load.value_input = timeFunctionInputToJson(value->getYaml()).dumpCompact();
    } else {
      load.value = makeConstant(1.0);
      load.value_input = "1";
    }
  } else {
    const InputNode value = node.child("value", "a number or a time function");
    load.value = readTimeFunction(value);
    load.value_input = timeFunctionInputToJson(value.getYaml()).dumpCompact();
  }
  if (directed) {
    if (load.type == LoadSpec::Type::kThrust) load.direction = Vector3::UnitX();
    if (const auto d = node.optionalChild("direction")) {
      const Vector3 direction = d->asVector3("unit vector [x, y, z]");
      d->check(direction.norm() > 1e-12, "must not be the zero vector");
      load.direction = direction.normalized();
    } else if (load.type != LoadSpec::Type::kThrust) {
      node.child("direction", "[x, y, z], normalised by the reader");
    }
    if (const auto f = node.optionalChild("frame"))
      load.world_frame = f->asChoice({"body", "world"}) == "world";
    if (const auto p = node.optionalChild("point"))
      load.point = p->asVector3("[x, y, z] m in B");
  }
  return load;
}

SimulationSpec readSimulation(const std::optional<InputNode>& node) {
  SimulationSpec sim;
  if (!node) return sim;
  node->requireMap("simulation");
  node->checkKeys({"duration", "output_interval", "integrator", "accuracy",
                   "start_at_equilibrium", "initial_offset", "capsize_heel_deg"});
  sim.duration = rangedNumberOr(*node, "duration", {0.0, 1e7, true, false, "s"}, sim.duration);
  if (const auto dt = node->optionalChild("output_interval"))
    sim.output_interval = checked(*dt, {0.0, sim.duration, true, false,
                                        "s, at most the duration"});
  else
    sim.output_interval = std::min(sim.output_interval, sim.duration);
  const double rows = sim.duration / sim.output_interval;
  if (rows > 1e7)
    node->child("output_interval", "").fail("gives " + formatNumber(rows) +
                                            " output rows; at most 1e7");
  if (const auto i = node->optionalChild("integrator")) sim.integrator = i->asChoice(kIntegrators);
  sim.accuracy = rangedNumberOr(*node, "accuracy", {0.0, 0.1, true, false, "relative"},
                                sim.accuracy);
  sim.start_at_equilibrium = boolOr(*node, "start_at_equilibrium", sim.start_at_equilibrium);
  if (const auto off = node->optionalChild("initial_offset")) {
    off->requireMap("{roll_deg, pitch_deg, heave_m}");
    off->checkKeys({"roll_deg", "pitch_deg", "heave_m"});
    const Range angle{-89.0, 89.0, false, false, "deg"};
    sim.initial_offset = {degToRad(rangedNumberOr(*off, "roll_deg", angle, 0.0)),
                          degToRad(rangedNumberOr(*off, "pitch_deg", angle, 0.0)),
                          numberOr(*off, "heave_m", 0.0)};
  }
  sim.capsize_heel = degToRad(
      rangedNumberOr(*node, "capsize_heel_deg", {0.0, 180.0, true, false, "deg"}, 90.0));
  return sim;
}

// one crane lifts one item at a time: its hand-overs with a duration must not overlap
void checkHandOvers(const InputNode& cargo_node, const std::vector<CargoSpec>& cargo) {
  struct Lift {
    double begin, end;
    size_t item;
    std::string what;
  };
  std::map<std::string, std::vector<Lift>> by_crane;
  for (size_t i = 0; i < cargo.size(); ++i) {
    const auto& c = cargo[i];
    if (c.load.duration > 0)
      by_crane[c.crane].push_back({c.load.time, c.load.time + c.load.duration, i, "load"});
    if (c.unload && c.unload->duration > 0)
      by_crane[c.crane].push_back(
          {c.unload->time, c.unload->time + c.unload->duration, i, "unload"});
  }
  for (auto& [crane, lifts] : by_crane) {
    std::sort(lifts.begin(), lifts.end(),
              [](const Lift& a, const Lift& b) { return a.begin < b.begin; });
    for (size_t k = 1; k < lifts.size(); ++k) {
      if (lifts[k].begin < lifts[k - 1].end) {
        const Lift& a = lifts[k - 1];
        const Lift& b = lifts[k];
        cargo_node.element(b.item).child(b.what, "").fail(
            "hand-over on crane '" + crane + "' from " + formatNumber(b.begin) + " to " +
            formatNumber(b.end) + " s overlaps the " + a.what + " of '" + cargo[a.item].name +
            "' (" + formatNumber(a.begin) + " to " + formatNumber(a.end) +
            " s); one crane lifts one item at a time (give 'crane:' names for several)");
      }
    }
  }
}

}  // namespace

Scenario readScenarioFromNode(const InputNode& root) {
  if (!root.isMap()) root.fail("a scenario file must be a map of keys (name, vessel, ...)");
  root.checkKeys({"name", "description", "environment", "vessel", "cargo", "tanks", "transfers",
                  "loads", "simulation", "compare"});
  Scenario s;
  s.file = root.getFile();
  if (const auto name = root.optionalChild("name")) {
    s.name = name->asString();
    checkName(*name, s.name, "a scenario name");
  } else {
    s.name = std::filesystem::path(s.file).stem().string();
    if (s.name.empty() || s.name == "<string>") s.name = "scenario";
  }
  if (const auto d = root.optionalChild("description")) s.description = d->asString();
  s.environment = readEnvironment(root.optionalChild("environment"));
  s.vessel = readVessel(root.child("vessel", "vessel: {hull, mass, centre_of_gravity, ...}"));
  s.simulation = readSimulation(root.optionalChild("simulation"));

  if (const auto cargo = root.optionalChild("cargo")) {
    if (!cargo->getYaml().IsNull()) {
      cargo->requireSequence("list of cargo items");
      std::set<std::string> names;
      for (size_t i = 0; i < cargo->size(); ++i) {
        s.cargo.push_back(readCargo(cargo->element(i)));
        checkCargoOverHull(cargo->element(i), s.cargo.back(), s.vessel.hull);
        if (!names.insert(s.cargo.back().name).second)
          cargo->element(i).child("name", "").fail("duplicate cargo name (names must be unique)");
      }
      checkHandOvers(*cargo, s.cargo);
    }
  }
  if (const auto tanks = root.optionalChild("tanks")) {
    tanks->requireSequence("list of tanks");
    std::set<std::string> names;
    for (size_t i = 0; i < tanks->size(); ++i) {
      s.tanks.push_back(readTank(tanks->element(i), s.environment.water_density));
      if (!names.insert(s.tanks.back().name).second)
        tanks->element(i).child("name", "").fail("duplicate tank name (names must be unique)");
      const TankSpec& t = s.tanks.back();
      const HullSpec& h = s.vessel.hull;
      if (h.type == HullSpec::Type::kBox) {
        const Vector3 lo = t.centre - t.size / 2, hi = t.centre + t.size / 2;
        if (lo.x() < -h.length / 2 || hi.x() > h.length / 2 || lo.y() < -h.beam / 2 ||
            hi.y() > h.beam / 2 || lo.z() < 0.0 || hi.z() > h.depth)
          tanks->element(i).child("centre", "").fail("the tank box must lie inside the hull");
      }
    }
  }
  if (const auto transfers = root.optionalChild("transfers")) {
    transfers->requireSequence("list of transfers");
    for (size_t i = 0; i < transfers->size(); ++i)
      s.transfers.push_back(readTransfer(transfers->element(i), s.tanks));
    checkTankLevels(*transfers, s.tanks, s.transfers);
  }
  if (const auto loads = root.optionalChild("loads")) {
    loads->requireSequence("list of loads");
    std::set<std::string> names;
    for (size_t i = 0; i < loads->size(); ++i) {
      LoadSpec load = readLoad(loads->element(i));
      if (!names.insert(load.name).second) {
        if (loads->element(i).has("name"))
          loads->element(i).child("name", "").fail("duplicate load name (names must be unique)");
        // unnamed loads of the same type are numbered
        int k = 2;
        while (names.count(load.name + "_" + std::to_string(k))) ++k;
        load.name += "_" + std::to_string(k);
        names.insert(load.name);
      }
      s.loads.push_back(std::move(load));
    }
  }
  if (const auto compare = root.optionalChild("compare")) {
    compare->requireSequence("list of analytical models: paper, linear");
    for (size_t i = 0; i < compare->size(); ++i) {
      const std::string model = compare->element(i).asChoice({"paper", "linear"});
      if (std::find(s.compare.begin(), s.compare.end(), model) != s.compare.end())
        compare->element(i).fail("model listed twice");
      s.compare.push_back(model);
    }
  }

  // the hull must be able to float the heaviest loading condition
  if (s.vessel.hull.type == HullSpec::Type::kBox) {
    double mass = s.vessel.mass;
    for (const auto& c : s.cargo) mass += c.mass;
    for (const auto& t : s.tanks) {
      double most = t.initial_fill;
      for (const auto& tr : s.transfers)
        if (tr.to == t.name && tr.from == "sea") most += tr.volume;
      mass += std::min(most, t.size.prod()) * t.water_density;
    }
    const HullSpec& h = s.vessel.hull;
    const double capacity = s.environment.water_density * h.length * h.beam * h.depth;
    if (mass >= capacity)
      root.child("vessel", "").child("mass", "").fail(
          "lightship + all cargo + ballast = " + formatNumber(mass) +
          " kg, but the box hull displaces at most rho L B D = " + formatNumber(capacity) +
          " kg: it would sink");
  }
  return s;
}

Scenario readScenario(const std::string& path) {
  return readScenarioFromNode(InputNode::parseFile(path));
}

Scenario readScenarioFromString(const std::string& text, const std::string& file) {
  return readScenarioFromNode(InputNode::parseString(text, file));
}

namespace {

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

}  // namespace

JsonValue scenarioToJson(const Scenario& s) {
  JsonValue root = JsonValue::object();
  root.set("name", s.name);
  if (!s.description.empty()) root.set("description", s.description);
  root.set("file", s.file);

  JsonValue env = JsonValue::object();
  env.set("water_density", s.environment.water_density).set("gravity", s.environment.gravity);
  const WaveSpec& w = s.environment.waves;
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
  env.set("waves", waves);
  root.set("environment", env);

  const VesselSpec& v = s.vessel;
  JsonValue hull = JsonValue::object();
  switch (v.hull.type) {
    case HullSpec::Type::kBox: hull.set("type", "box"); break;
    case HullSpec::Type::kWigley: hull.set("type", "wigley"); break;
    case HullSpec::Type::kStl: hull.set("type", "stl").set("file", v.hull.file); break;
  }
  if (v.hull.type != HullSpec::Type::kStl) {
    hull.set("length", v.hull.length).set("beam", v.hull.beam).set("depth", v.hull.depth);
    if (v.hull.type == HullSpec::Type::kWigley) hull.set("draft", v.hull.draft);
    hull.set("resolution", v.hull.resolution);
  }
  JsonValue vessel = JsonValue::object();
  vessel.set("hull", hull).set("mass", v.mass).set("centre_of_gravity", vec(v.centre_of_gravity));
  vessel.set("inertia", inertia(v.inertia)).set("added_mass", dofMap(v.added_mass));
  JsonValue damping = JsonValue::object();
  damping.set("linear", dofMap(v.damping.linear)).set("quadratic", dofMap(v.damping.quadratic));
  damping.set("roll_damping_ratio",
              v.damping.roll_damping_ratio ? JsonValue(*v.damping.roll_damping_ratio)
                                           : JsonValue());
  vessel.set("damping", damping).set("surge_form_factor", v.surge_form_factor);
  root.set("vessel", vessel);

  JsonValue cargo = JsonValue::array();
  for (const auto& c : s.cargo) {
    JsonValue item = JsonValue::object();
    item.set("name", c.name).set("mass", c.mass).set("size", vec(c.size));
    if (c.inertia) item.set("inertia", inertia(*c.inertia));
    item.set("centre_of_gravity", vec(c.centre_of_gravity)).set("load", handOver(c.load));
    if (c.unload) item.set("unload", handOver(*c.unload));
    item.set("ship_crane", c.ship_crane).set("crane", c.crane);
    item.set("allow_outside_footprint", c.allow_outside_footprint);
    cargo.push(item);
  }
  root.set("cargo", cargo);

  JsonValue tanks = JsonValue::array();
  for (const auto& t : s.tanks) {
    JsonValue item = JsonValue::object();
    item.set("name", t.name).set("centre", vec(t.centre)).set("size", vec(t.size));
    item.set("initial_volume", t.initial_fill).set("density", t.water_density);
    tanks.push(item);
  }
  root.set("tanks", tanks);

  JsonValue transfers = JsonValue::array();
  for (const auto& t : s.transfers) {
    JsonValue item = JsonValue::object();
    item.set("from", t.from).set("to", t.to).set("start", t.start).set("volume", t.volume);
    item.set("flow_rate", t.flow_rate);
    transfers.push(item);
  }
  root.set("transfers", transfers);

  JsonValue loads = JsonValue::array();
  for (const auto& l : s.loads) {
    JsonValue item = JsonValue::object();
    for (const auto& t : kLoadTypes)
      if (t.type == l.type) item.set("type", t.word);
    item.set("name", l.name).set("value", JsonValue::raw(l.value_input));
    switch (l.type) {
      case LoadSpec::Type::kForce:
      case LoadSpec::Type::kThrust:
        item.set("point", vec(l.point));
        [[fallthrough]];
      case LoadSpec::Type::kMoment:
        item.set("direction", vec(l.direction)).set("frame", l.world_frame ? "world" : "body");
        break;
      case LoadSpec::Type::kWind:
        item.set("wind_speed", l.wind_speed).set("lateral_area", l.lateral_area);
        item.set("lever", l.lever);
        break;
      default: break;
    }
    loads.push(item);
  }
  root.set("loads", loads);

  const SimulationSpec& sim = s.simulation;
  JsonValue simulation = JsonValue::object();
  simulation.set("duration", sim.duration).set("output_interval", sim.output_interval);
  simulation.set("integrator", sim.integrator).set("accuracy", sim.accuracy);
  simulation.set("start_at_equilibrium", sim.start_at_equilibrium);
  JsonValue offset = JsonValue::object();
  offset.set("roll_deg", radToDeg(sim.initial_offset[0]));
  offset.set("pitch_deg", radToDeg(sim.initial_offset[1]));
  offset.set("heave_m", sim.initial_offset[2]);
  simulation.set("initial_offset", offset).set("capsize_heel_deg", radToDeg(sim.capsize_heel));
  root.set("simulation", simulation);

  JsonValue compare = JsonValue::array();
  for (const auto& m : s.compare) compare.push(m);
  root.set("compare", compare);
  return root;
}

}  // namespace shipmotion
