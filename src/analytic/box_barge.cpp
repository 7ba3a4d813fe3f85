#include "src/analytic/box_barge.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "src/core/mass_properties.h"

namespace shipmotion {

namespace {

[[noreturn]] void throwInvalid(const std::string& name, double value, const std::string& range) {
  std::ostringstream out;
  out.precision(17);
  out << "buildBoxBarge: " << name << " = " << value << " is invalid; valid range: " << range;
  throw std::invalid_argument(out.str());
}

void requirePositive(const std::string& name, double value) {
  if (!std::isfinite(value) || value <= 0.0) throwInvalid(name, value, "finite and > 0");
}

void requireNonNegative(const std::string& name, double value) {
  if (!std::isfinite(value) || value < 0.0) throwInvalid(name, value, "finite and >= 0");
}

}  // namespace

BoxBargeModel buildBoxBarge(const BoxBargeInput& in) {
  requirePositive("L (m)", in.L);
  requirePositive("B (m)", in.B);
  requirePositive("T (m)", in.T);
  requirePositive("KG (m)", in.KG);
  requirePositive("rho (kg/m^3)", in.rho);
  requirePositive("g (m/s^2)", in.g);
  for (int i = 0; i < 6; ++i) {
    const std::string dof = "[" + std::to_string(i) + "]";
    requireNonNegative("added_mass_fraction" + dof, in.added_mass_fraction[i]);
    requireNonNegative("damping_ratio" + dof, in.damping_ratio[i]);
    requireNonNegative("free_damping" + dof, in.free_damping[i]);
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(in.radius_of_gyration[i])) {
      throwInvalid("radius_of_gyration[" + std::to_string(i) + "] (m)", in.radius_of_gyration[i],
                   "finite");
    }
  }
  const Vector3 k_default(0.35 * in.B, 0.25 * in.L, 0.25 * in.L);
  Vector3 k = in.radius_of_gyration;
  for (int i = 0; i < 3; ++i)
    if (k[i] <= 0.0) k[i] = k_default[i];

  // lightship: floats at T, G on the centreline at midship
  MassProperties lightship;
  lightship.mass = in.rho * in.L * in.B * in.T;
  lightship.p_BG = Vector3(0.0, 0.0, in.KG);
  lightship.I_G_B = (lightship.mass * k.cwiseProduct(k)).asDiagonal();

  // cargo items in the order they are fully on board
  std::vector<size_t> order(in.cargo.size());
  for (size_t n = 0; n < order.size(); ++n) {
    const BoxBargeCargo& c = in.cargo[n];
    const std::string at = "cargo[" + std::to_string(n) + "]";
    requirePositive(at + ".mass (kg)", c.mass);
    requireNonNegative(at + ".time (s)", c.time);
    requireNonNegative(at + ".duration (s)", c.duration);
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(c.p_BC[i]))
        throwInvalid(at + ".p_BC[" + std::to_string(i) + "] (m)", c.p_BC[i], "finite");
      requireNonNegative(at + ".size[" + std::to_string(i) + "] (m)", c.size[i]);
    }
    order[n] = n;
  }
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return in.cargo[a].time + in.cargo[a].duration < in.cargo[b].time + in.cargo[b].duration;
  });

  BoxBargeModel model;
  const auto addCondition = [&](double time, const MassProperties& mp) {
    BoxBargeCondition c;
    c.time = time;
    c.mass = mp.mass;
    c.p_BG = mp.p_BG;
    // box hydrostatics at the new draft (PHYSICS.md 4)
    const double V = mp.mass / in.rho;
    c.T = V / (in.L * in.B);
    c.KG = mp.p_BG.z();
    c.KB = c.T / 2.0;
    c.BM_T = in.B * in.B / (12.0 * c.T);
    c.BM_L = in.L * in.L / (12.0 * c.T);
    c.GM_T = c.KB + c.BM_T - c.KG;
    c.GM_L = c.KB + c.BM_L - c.KG;
    std::ostringstream when;
    when << "> 0 (condition at t = " << time << " s)";
    if (!(c.GM_T > 0.0)) throwInvalid("GM_T (m)", c.GM_T, when.str());
    if (!(c.GM_L > 0.0)) throwInvalid("GM_L (m)", c.GM_L, when.str());
    Vector6 M;
    M << mp.mass, mp.mass, mp.mass, mp.I_G_B(0, 0), mp.I_G_B(1, 1), mp.I_G_B(2, 2);
    Vector6 C = Vector6::Zero();
    C[kHeave] = in.rho * in.g * in.L * in.B;
    C[kRoll] = in.rho * in.g * V * c.GM_T;
    C[kPitch] = in.rho * in.g * V * c.GM_L;
    c.segment.start = time;
    c.segment.inertia = M + in.added_mass_fraction.cwiseProduct(M);
    c.segment.stiffness = C;
    for (int i = 0; i < 6; ++i) {
      c.segment.damping[i] =
          C[i] > 0.0 ? 2.0 * in.damping_ratio[i] * std::sqrt(C[i] * c.segment.inertia[i])
                     : in.free_damping[i];
    }
    if (!model.conditions.empty() && model.conditions.back().time == time) {
      model.conditions.back() = c;  // several items complete at once
    } else {
      model.conditions.push_back(c);
    }
  };
  MassProperties on_board = lightship;
  addCondition(0.0, on_board);
  for (size_t n : order) {
    const BoxBargeCargo& c = in.cargo[n];
    MassProperties item;
    item.mass = c.mass;
    item.p_BG = c.p_BC;
    item.I_G_B = blockInertia(c.mass, c.size);
    on_board = combine(on_board, item);
    addCondition(c.time + c.duration, on_board);
  }
  for (const auto& c : model.conditions) model.input.segments.push_back(c.segment);

  // forcing: the cargo weight and its moments about the lightship G, plus external loads
  std::array<std::vector<TimeFunctionPtr>, 6> forcing;
  for (int i = 0; i < 6; ++i)
    if (in.external[i]) forcing[i].push_back(in.external[i]);
  for (const BoxBargeCargo& c : in.cargo) {
    const TimeFunctionPtr P = makeRamp(c.time, c.duration, 0.0, c.mass * in.g);
    forcing[kHeave].push_back(makeScaled(-1.0, P));
    forcing[kRoll].push_back(makeScaled(-c.p_BC.y(), P));
    forcing[kPitch].push_back(makeScaled(c.p_BC.x(), P));
  }
  for (int i = 0; i < 6; ++i) {
    const TimeFunctionPtr sum = makeSum(forcing[i]);
    const auto terms = decompose(*sum);
    model.input.forcing[i] = terms ? makeFromTerms(*terms) : sum;
  }
  return model;
}

}  // namespace shipmotion
