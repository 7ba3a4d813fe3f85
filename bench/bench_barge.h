// The box barge the simulation benchmarks share: 100 x 20 x 10 m, draft 5 m, KG 6 m,
// radii of gyration 8, 25, 26 m, damping, and three 50 t containers on deck.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "forces/added_mass.h"
#include "src/loading/cargo_plan.h"
#include "src/simulation/vessel_model.h"

namespace shipmotion::bench {

constexpr double kL = 100, kB = 20, kD = 10, kT = 5, kKG = 6, kRho = 1025, kG = 9.81;

// with_added_mass: A = diag(0.05 m, m, m, 0.2 I_xx, I_yy, I_zz) about G; the damping is
// the same either way (roll: 5 % of critical with the added roll inertia).
inline VesselModel makeBenchBarge(bool with_added_mass) {
  VesselModel model;
  model.mesh = std::make_shared<HullMesh>(makeBoxHull(kL, kB, kD));
  const double mass = kRho * kL * kB * kT;
  model.lightship.mass = mass;
  model.lightship.p_BG = Vector3(0, 0, kKG);
  model.lightship.I_G_B = Vector3(mass * 64, mass * 625, mass * 676).asDiagonal();
  if (with_added_mass) {
    Vector6 added;
    added << 0.05 * mass, mass, mass, 0.2 * mass * 64, mass * 625, mass * 676;
    model.added_mass_Bo = shiftInertiaMatrix(Matrix6(added.asDiagonal()), model.lightship.p_BG);
  }
  const double C44 = kRho * kG * kL * kB * kT * (kT / 2 + kB * kB / (12 * kT) - kKG);
  model.damping.linear << 1e5, 1e6, 2e6, 2 * 0.05 * std::sqrt(C44 * 1.2 * mass * 64), 1e9, 1e8;
  model.damping.p_BR = model.lightship.p_BG;
  model.water_density = kRho;
  model.gravity = kG;
  return model;
}

// three 50 t containers at (-30, 5), (0, -3), (30, 2) m on deck, loaded at load_times (s)
// with a hand-over of `duration` s each.
inline std::vector<CargoItem> makeBenchItems(const double (&load_times)[3], double duration) {
  std::vector<CargoItem> items;
  const double y[3] = {5.0, -3.0, 2.0};
  for (int i = 0; i < 3; ++i) {
    CargoItem item;
    item.name = "c" + std::to_string(i + 1);
    item.properties.mass = 5e4;
    item.properties.p_BG = Vector3(-30.0 + 30.0 * i, y[i], kD + 1.3);
    item.properties.I_G_B = blockInertia(5e4, Vector3(12.2, 2.44, 2.59));
    item.load = {load_times[i], duration};
    items.push_back(item);
  }
  return items;
}

}  // namespace shipmotion::bench
