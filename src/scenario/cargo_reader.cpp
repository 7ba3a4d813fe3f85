// The scenario's cargo section: the items, their hand-overs and the cranes doing them.
#include "src/scenario/section_readers.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "src/core/output_files.h"
#include "src/scenario/input_checks.h"

namespace shipmotion::scenario_input {

namespace {

HandOverSpec readHandOver(const InputNode& node) {
  node.requireMap("{time: s, duration: s}");
  node.checkKeys({"time", "duration"});
  HandOverSpec h;
  h.time = rangedNumber(node, "time", nonNegative("s"));
  h.duration = rangedNumberOr(node, "duration", nonNegative("s; 0 = at once"), 0.0);
  return h;
}

// the load and the optional unload, which must start after the load ends
void readHandOvers(const InputNode& node, CargoSpec* c) {
  c->load = readHandOver(node.child("load", "{time: s, duration: s}"));
  if (const auto unload = node.optionalChild("unload")) {
    c->unload = readHandOver(*unload);
    if (c->unload->time < c->load.time + c->load.duration)
      unload->child("time", "")
          .fail(
              "the unload must start after the load ends (load.time + "
              "load.duration = " +
              formatNumber(c->load.time + c->load.duration) + " s)");
  }
}

CargoSpec readCargo(const InputNode& node) {
  node.requireMap("cargo item");
  node.checkKeys({"name", "mass", "size", "inertia", "centre_of_gravity", "load", "unload",
                  "ship_crane", "crane", "allow_outside_footprint", "lift"});
  CargoSpec c;
  const InputNode name = node.child("name", "cargo name");
  c.name = name.asString();
  checkName(name, c.name, "a cargo name");
  c.mass = rangedNumber(node, "mass", positive("kg"));
  c.size = readBoxSize(node);
  if (const auto inertia = node.optionalChild("inertia")) c.inertia = readInertia(*inertia);
  c.centre_of_gravity =
      node.child("centre_of_gravity", "[x, y, z] in m in B when on board").asVector3("[x, y, z] m");
  if (const auto lift = node.optionalChild("lift")) {
    // on a wire the item comes on board when it is landed (lift_reader.cpp)
    for (const char* key : {"load", "unload", "ship_crane", "crane"}) {
      if (node.has(key))
        node.child(key, "").fail("a lifted item takes no '" + std::string(key) +
                                 "': its lift says when and by which crane");
    }
    c.lift = readLift(*lift);
    c.load = {c.lift->release, 0.0};
    c.crane = c.lift->crane;
  } else {
    readHandOvers(node, &c);
  }
  c.ship_crane = boolOr(node, "ship_crane", false);
  if (!c.lift) c.crane = c.ship_crane ? "ship" : "quay";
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
  item_node.child("centre_of_gravity", "")
      .fail("the centre of cargo item '" + c.name +
            "' lies outside the hull's footprint (|x| <= " + formatNumber(half_length) +
            " m, |y| <= " + breadth_text + "); set " + item_node.getPath() +
            ".allow_outside_footprint: true for an item that overhangs on purpose");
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
        cargo_node.element(b.item)
            .child(b.what, "")
            .fail("hand-over on crane '" + crane + "' from " + formatNumber(b.begin) + " to " +
                  formatNumber(b.end) + " s overlaps the " + a.what + " of '" + cargo[a.item].name +
                  "' (" + formatNumber(a.begin) + " to " + formatNumber(a.end) +
                  " s); one crane lifts one item at a time (give 'crane:' names for several)");
      }
    }
  }
}

}  // namespace

std::vector<CargoSpec> readCargoList(const std::optional<InputNode>& node, const HullSpec& hull) {
  std::vector<CargoSpec> cargo;
  if (!node || node->getYaml().IsNull()) return cargo;
  node->requireSequence("list of cargo items");
  std::set<std::string> names;
  for (size_t i = 0; i < node->size(); ++i) {
    const InputNode item = node->element(i);
    cargo.push_back(readCargo(item));
    checkCargoOverHull(item, cargo.back(), hull);
    checkUniqueName(item, cargo.back().name, "cargo", &names);
  }
  checkHandOvers(*node, cargo);
  return cargo;
}

}  // namespace shipmotion::scenario_input
