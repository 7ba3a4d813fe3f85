// The scenario's tanks and transfers sections: ballast tanks and the water pumped between
// them and the sea.
#include "src/scenario/section_readers.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "src/core/output_files.h"
#include "src/scenario/input_checks.h"

namespace shipmotion::scenario_input {

namespace {

TankSpec readTank(const InputNode& node, double default_density) {
  node.requireMap("tank");
  node.checkKeys({"name", "centre", "size", "initial_volume", "density"});
  TankSpec t;
  const InputNode name = node.child("name", "tank name");
  t.name = name.asString();
  checkName(name, t.name, "a tank name");
  name.check(t.name != "sea", "'sea' is reserved for transfers to and from the sea");
  t.centre = node.child("centre", "[x, y, z] of the box centre in m in B").asVector3("[x, y, z] m");
  t.size = readBoxSize(node);
  const double capacity = t.size.prod();
  t.initial_fill = rangedNumberOr(
      node, "initial_volume",
      {0.0, capacity, false, false, "m^3, at most the tank volume " + formatNumber(capacity)}, 0.0);
  t.water_density = rangedNumberOr(node, "density", waterDensityRange(), default_density);
  return t;
}

// the Wigley hull's least half-breadth over the tank's x and z ranges: the half-breadth
// (B/2) f(x) g(z), f = 1 - (2x/L)^2, g = 1 - ((T - z)/T)^2 below the design draft T and 1
// above it (wall-sided to the deck), is separable with f and g concave, so its least value
// over the rectangle is at the corners: (B/2) min f(x_lo, x_hi) min g(z_lo, z_hi).
double leastWigleyHalfBreadth(const Vector3& lo, const Vector3& hi, const HullSpec& h) {
  const auto f = [&](double x) { return 1.0 - (2.0 * x / h.length) * (2.0 * x / h.length); };
  const auto g = [&](double z) {
    const double depth_below = std::max(h.draft - z, 0.0) / h.draft;
    return 1.0 - depth_below * depth_below;
  };
  return h.beam / 2 * std::min(f(lo.x()), f(hi.x())) * std::min(g(lo.z()), g(hi.z()));
}

// box and Wigley hulls: the tank's box inside the hull (STL: checked against the mesh when
// the model is built)
void checkTankInHull(const InputNode& tank_node, const TankSpec& t, const HullSpec& h) {
  if (h.type == HullSpec::Type::kStl) return;
  const Vector3 lo = t.centre - t.size / 2, hi = t.centre + t.size / 2;
  if (lo.x() < -h.length / 2 || hi.x() > h.length / 2 || lo.y() < -h.beam / 2 ||
      hi.y() > h.beam / 2 || lo.z() < 0.0 || hi.z() > h.depth)
    tank_node.child("centre", "").fail("the tank box must lie inside the hull");
  if (h.type != HullSpec::Type::kWigley) return;
  const double half_breadth = leastWigleyHalfBreadth(lo, hi, h);
  const double y = std::max(std::fabs(lo.y()), std::fabs(hi.y()));
  if (y > half_breadth)
    tank_node.child("centre", "")
        .fail("the tank box must lie inside the Wigley hull: it reaches |y| = " + formatNumber(y) +
              " m, but the hull's half-breadth (B/2)(1 - (2x/L)^2)(1 - ((T - z)/T)^2) is only " +
              formatNumber(half_breadth) + " m at the tank's corners");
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
        transfers_node.element(last).fail("tank '" + tank.name +
                                          "' would run dry at t = " + formatNumber(t) +
                                          " s (volume " + formatNumber(volume) + " m^3)");
      if (volume > capacity + tol)
        transfers_node.element(last).fail(
            "tank '" + tank.name + "' would overflow at t = " + formatNumber(t) + " s (" +
            formatNumber(volume) + " m^3 > capacity " + formatNumber(capacity) + " m^3)");
    }
  }
}

}  // namespace

std::vector<TankSpec> readTanks(const std::optional<InputNode>& node, double default_density,
                                const HullSpec& hull) {
  std::vector<TankSpec> tanks;
  if (!node) return tanks;
  node->requireSequence("list of tanks");
  std::set<std::string> names;
  for (size_t i = 0; i < node->size(); ++i) {
    const InputNode item = node->element(i);
    tanks.push_back(readTank(item, default_density));
    checkUniqueName(item, tanks.back().name, "tank", &names);
    checkTankInHull(item, tanks.back(), hull);
  }
  return tanks;
}

std::vector<TransferSpec> readTransfers(const std::optional<InputNode>& node,
                                        const std::vector<TankSpec>& tanks) {
  std::vector<TransferSpec> transfers;
  if (!node) return transfers;
  node->requireSequence("list of transfers");
  for (size_t i = 0; i < node->size(); ++i)
    transfers.push_back(readTransfer(node->element(i), tanks));
  checkTankLevels(*node, tanks, transfers);
  return transfers;
}

}  // namespace shipmotion::scenario_input
