// The scenario's lifting operations (issue 12): cargo[i].lift and the cranes section.
#include <cmath>
#include <set>
#include <string>

#include "src/core/output_files.h"
#include "src/loading/lift_plan.h"
#include "src/scenario/input_checks.h"
#include "src/scenario/section_readers.h"
#include "src/scenario/time_function_input.h"

namespace shipmotion::scenario_input {

namespace {

// the breakpoints of f up to t_end, t_end itself and 1000 points between: a time function
// is piecewise linear plus harmonics, so its minimum over [0, t_end] is at a breakpoint or
// an end, or (harmonics) is found within 1e-5 of a period at this sampling
double sampledMinimum(const TimeFunction& f, double t_end) {
  double lowest = std::min(f.value(0.0), f.value(t_end));
  for (const double t : f.breakpoints()) {
    if (t >= 0.0 && t <= t_end) lowest = std::min(lowest, f.value(t));
  }
  for (int i = 1; i < 1000; ++i) lowest = std::min(lowest, f.value(t_end * i / 1000.0));
  return lowest;
}

// a time function in degrees, returned in radians
TimeFunctionPtr readAngle(const InputNode& node, std::string* input) {
  *input = dumpJsonLine(timeFunctionInputToJson(node.getYaml()));
  return makeScaled(kPi / 180.0, readTimeFunction(node));
}

CraneSpec readCrane(const InputNode& node, const HullSpec& hull) {
  node.requireMap("crane");
  node.checkKeys({"name", "pedestal", "boom_length", "slew_deg", "luff_deg", "mass", "cog_fraction",
                  "capacity", "blend_time"});
  CraneSpec c;
  const InputNode name = node.child("name", "crane name");
  c.name = name.asString();
  checkName(name, c.name, "a crane name");
  if (c.name == "quay" || c.name == "ship")
    name.fail("'quay' and 'ship' are the hooks ashore and of the plain hand-overs; choose another");
  const InputNode pedestal = node.child("pedestal", "[x, y, z] m in B, the boom's heel");
  c.pedestal = pedestal.asVector3("[x, y, z] m");
  if (hull.type != HullSpec::Type::kStl) {
    const double x = c.pedestal.x(), y = c.pedestal.y(), z = c.pedestal.z();
    double half_breadth = hull.beam / 2;
    if (hull.type == HullSpec::Type::kWigley) {
      const double xi = std::min(std::fabs(2.0 * x / hull.length), 1.0);
      half_breadth *= 1.0 - xi * xi;
    }
    if (!(std::fabs(x) <= hull.length / 2 && std::fabs(y) <= half_breadth && z >= 0.0 &&
          z <= 3 * hull.depth))
      pedestal.fail("the crane pedestal lies outside the hull: allowed |x| <= " +
                    formatNumber(hull.length / 2) + " m, |y| <= " + formatNumber(half_breadth) +
                    " m (the half-breadth at this x), 0 <= z <= 3 D = " +
                    formatNumber(3 * hull.depth) + " m");
  }
  c.boom_length = rangedNumber(node, "boom_length", positive("m"));
  c.slew = readAngle(node.child("slew_deg", "a time function in deg (0 = forward, 90 = port)"),
                     &c.slew_input);
  c.luff = readAngle(node.child("luff_deg", "a time function in deg above the deck plane"),
                     &c.luff_input);
  for (const auto* key : {"slew_deg", "luff_deg"}) {
    if (!decompose(*(std::string(key) == "slew_deg" ? c.slew : c.luff)))
      node.child(key, "").fail("a crane angle must be a constant, ramp, table, sine or their sum");
  }
  c.mass = rangedNumber(node, "mass", nonNegative("kg"));
  Range fraction = nonNegative("");
  fraction.hi = 1.0;
  c.cog_fraction = rangedNumberOr(node, "cog_fraction", fraction, 0.5);
  c.capacity = rangedNumberOr(node, "capacity", nonNegative("kg; 0 = not stated"), 0.0);
  c.blend_time = rangedNumberOr(node, "blend_time", positive("s"), kDefaultBlendTime);
  return c;
}

}  // namespace

LiftSpec readLift(const InputNode& node) {
  node.requireMap("{crane, wire_length, wire_stiffness, start, duration, release, ...}");
  node.checkKeys({"crane", "hook", "wire_length", "wire_stiffness", "wire_damping", "start",
                  "duration", "release", "pick_offset", "allow_overload", "load_drop",
                  "blend_time"});
  LiftSpec l;
  const InputNode crane = node.child("crane", "'quay' or the name of a crane in cranes");
  l.crane = crane.asString();
  checkName(crane, l.crane, "a crane name");
  if (l.crane == "quay") {
    l.hook = node.child("hook", "[x, y, z] m in W, the quay's hook (crane: quay)")
                 .asVector3("[x, y, z] m");
  } else if (node.has("hook")) {
    node.child("hook", "")
        .fail(
            "a ship's crane hangs the wire at its boom tip; 'hook' is for "
            "crane: quay only");
  }
  l.wire_stiffness = rangedNumber(node, "wire_stiffness", positive("N/m"));
  l.wire_damping = rangedNumberOr(node, "wire_damping", nonNegative("N s/m"), 0.0);
  l.start = rangedNumber(node, "start", nonNegative("s"));
  l.duration = rangedNumber(node, "duration", nonNegative("s"));
  const InputNode release = node.child("release", "s, when the load is landed on board");
  l.release = release.asDouble();
  if (!(l.release > l.start + l.duration))
    release.fail("the load is landed after its hand-over ends: must be > start + duration = " +
                 formatNumber(l.start + l.duration) + " s");
  const InputNode length = node.child("wire_length", "m, a time function (hoisting)");
  l.wire_length = readTimeFunction(length);
  l.wire_length_input = dumpJsonLine(timeFunctionInputToJson(length.getYaml()));
  const double shortest = sampledMinimum(*l.wire_length, l.release);
  if (!(shortest > 0.0))
    length.fail("the wire must be longer than 0 m until release, but its length falls to " +
                formatNumber(shortest) + " m");
  if (node.has("blend_time"))
    l.blend_time = rangedNumber(node, "blend_time", nonNegative("s; 0 = as given"));
  if (!(l.blend_time && *l.blend_time == 0.0) && !decompose(*l.wire_length))
    length.fail(
        "a blended wire length must be a constant, ramp, table, sine or their sum; set "
        "lift.blend_time: 0 to use it as given");
  if (const auto offset = node.optionalChild("pick_offset")) {
    const std::vector<double> d = offset->asDoubles(2, "[dx, dy] m in W");
    l.pick_offset = Vector3(d[0], d[1], 0.0);
  }
  l.allow_overload = boolOr(node, "allow_overload", false);
  if (const auto drop = node.optionalChild("load_drop")) {
    l.load_drop = drop->asDouble();
    if (!(*l.load_drop >= l.start + l.duration && *l.load_drop < l.release))
      drop->fail("the wire breaks while the load hangs free: allowed start + duration = " +
                 formatNumber(l.start + l.duration) +
                 " s <= load_drop < release = " + formatNumber(l.release) + " s");
  }
  return l;
}

std::vector<CraneSpec> readCranes(const std::optional<InputNode>& node, const HullSpec& hull) {
  std::vector<CraneSpec> cranes;
  if (!node || node->getYaml().IsNull()) return cranes;
  node->requireSequence("list of cranes");
  std::set<std::string> names;
  for (size_t i = 0; i < node->size(); ++i) {
    const InputNode item = node->element(i);
    cranes.push_back(readCrane(item, hull));
    checkUniqueName(item, cranes.back().name, "crane", &names);
  }
  return cranes;
}

void checkLiftCranes(const std::optional<InputNode>& cargo_node,
                     const std::vector<CargoSpec>& cargo, const std::vector<CraneSpec>& cranes) {
  for (size_t i = 0; i < cargo.size(); ++i) {
    if (!cargo[i].lift) continue;
    const LiftSpec& lift = *cargo[i].lift;
    if (lift.crane == "quay") continue;
    const InputNode lift_node = cargo_node->element(i).child("lift", "");
    const CraneSpec* found = nullptr;
    std::string known;
    for (const CraneSpec& c : cranes) {
      if (c.name == lift.crane) found = &c;
      known += (known.empty() ? "" : ", ") + c.name;
    }
    if (found == nullptr)
      lift_node.child("crane", "")
          .fail("no crane of that name in cranes (" +
                (known.empty() ? std::string("none") : known) +
                "); 'quay' hangs the load from a hook ashore");
    if (found->capacity > 0.0 && cargo[i].mass > found->capacity && !lift.allow_overload)
      cargo_node->element(i)
          .child("mass", "")
          .fail("the load is heavier than the capacity of crane '" + found->name + "' (" +
                formatNumber(found->capacity) +
                " kg); set lift.allow_overload: true to lift it anyway");
  }
}

}  // namespace shipmotion::scenario_input
