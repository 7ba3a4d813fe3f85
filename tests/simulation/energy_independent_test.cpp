// ctest-labels: analytic
// Energy of the undamped box barge with added mass in a three-dimensional motion (surge,
// sway, heel, trim and a yaw rate, so that the Munk and centripetal terms of the added mass
// all act), computed here independently of the program's force and energy code: kinetic
// energy by hand from the state (Koenig: 1/2 m |v_G|^2 + 1/2 w^T I_G w, and the added mass
// 1/2 nu_G^T A_G nu_G with the velocity of G), potential from the closed-form hydrostatics
// of the wall-sided box. The program's energy (ShipSystem::calcTotalEnergy) shares its code
// with the forces, so its conservation alone cannot show that the forces are right.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"

namespace shipmotion {
namespace {

using testing::BoxBarge;

// added mass about G (diagonal), as BoxBarge::model takes it
const Vector6 kAddedMassG = (Vector6() << 5.0e5, 1.0e7, 1.0e7, 1.3e8, 6.4e9, 6.9e9).finished();

// R_WB = Rz(yaw) Ry(pitch) Rx(roll) (PHYSICS.md section 1), from Eigen's angle-axis
Matrix3 rotationOf(const Vector6& eta) {
  return (Eigen::AngleAxisd(eta[kYaw], Vector3::UnitZ()) *
          Eigen::AngleAxisd(eta[kPitch], Vector3::UnitY()) *
          Eigen::AngleAxisd(eta[kRoll], Vector3::UnitX()))
      .toRotationMatrix();
}

struct EnergyParts {
  double kinetic = 0, potential = 0;
  double total() const { return kinetic + potential; }
};

EnergyParts independentEnergy(const BoxBarge& box, const OutputRow& row) {
  const Matrix3 R = rotationOf(row.eta);
  const Vector3 r_G(0, 0, box.KG);
  const Vector3 v = row.nu.head<3>(), w = row.nu.tail<3>();
  const Vector3 v_G = v + w.cross(r_G);
  EnergyParts e;
  e.kinetic =
      0.5 * box.mass() * v_G.squaredNorm() +
      0.5 * (box.Ixx() * w.x() * w.x() + box.Iyy() * w.y() * w.y() + box.Izz() * w.z() * w.z());
  Vector6 nu_G;
  nu_G << v_G, w;
  e.kinetic += 0.5 * nu_G.dot(kAddedMassG.asDiagonal() * nu_G);
  // the water surface in B: z_B < h(x, y) = a + b x + c y is wet, with
  // z_W = z0 + R(2,:) p_B; the waterline stays on the sides and the ends (0 < h < D at the
  // corners, checked), so over the footprint L x B (x, y odd moments vanish):
  //   V = L B a, x_C = b L^3 B / (12 V), y_C = c L B^3 / (12 V),
  //   z_C = (L B a^2 + b^2 L^3 B / 12 + c^2 L B^3 / 12) / (2 V)
  const double z0 = row.eta[kHeave];
  const double a = -z0 / R(2, 2), b = -R(2, 0) / R(2, 2), c = -R(2, 1) / R(2, 2);
  for (double sx : {-0.5, 0.5}) {
    for (double sy : {-0.5, 0.5}) {
      const double h = a + b * sx * box.L + c * sy * box.B;
      EXPECT_GT(h, 0.0);
      EXPECT_LT(h, box.D);
    }
  }
  const double L = box.L, B = box.B;
  const double V = L * B * a;
  const Vector3 p_BC(
      b * L * L * L * B / (12 * V), c * L * B * B * B / (12 * V),
      (L * B * a * a + b * b * L * L * L * B / 12 + c * c * L * B * B * B / 12) / (2 * V));
  const double z_C = z0 + R.row(2).dot(p_BC), z_G = z0 + R.row(2).dot(r_G);
  // weight m g z_G, buoyancy -rho g V z_C (both zero-referenced at the calm surface)
  e.potential = box.mass() * box.g * z_G - box.rho * box.g * V * z_C;
  return e;
}

TEST(EnergyIndependent, UndampedThreeDimensionalMotionConservesTheEnergyComputedByHand) {
  const BoxBarge box;
  ShipSystem ship(box.model(kAddedMassG));
  SimulationOptions options;
  // heeled 3 deg and trimmed 0.2 deg about the waterline centre (displacement kept),
  // moving ahead and sideways, rolling and turning
  const Matrix3 R = toEigen(rotationFromRollPitchYaw(degToRad(3.0), degToRad(0.2), 0.0));
  options.initial_pose.R_WB = R;
  options.initial_pose.p_WBo = -(R * Vector3(0, 0, box.T));
  options.initial_nu << 2.0, 0.3, 0.0, 0.01, 0.0, 0.01;
  options.duration = 60.0;
  options.output_interval = 0.5;
  options.accuracy = 1e-10;
  options.record_energy = true;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  const EnergyParts e0 = independentEnergy(box, result.rows.front());
  // the energy the motion moves between its parts: the initial kinetic energy and the
  // potential energy of the initial heel and trim
  const double exchanged = e0.kinetic + 0.5 * box.C44() * std::pow(degToRad(3.0), 2) +
                           0.5 * box.C55() * std::pow(degToRad(0.2), 2);
  double worst_drift = 0, worst_difference = 0, kinetic_change = 0;
  for (const OutputRow& row : result.rows) {
    const EnergyParts e = independentEnergy(box, row);
    worst_drift = std::max(worst_drift, std::abs(e.total() - e0.total()));
    worst_difference = std::max(worst_difference, std::abs(row.energy - e.total()));
    kinetic_change = std::max(kinetic_change, std::abs(e.kinetic - e0.kinetic));
  }
  RecordProperty("worst_drift_J", std::to_string(worst_drift));
  RecordProperty("worst_difference_J", std::to_string(worst_difference));
  // the motion does exchange energy (the Munk moment turns the hull, the heel oscillates)
  EXPECT_GT(kinetic_change, 0.01 * exchanged);
  // integrator accuracy 1e-10: the drift is far below 1e-6 of what is exchanged
  EXPECT_LT(worst_drift, 1e-6 * exchanged) << "exchanged " << exchanged << " J";
  // the program's energy is the same function of the state
  EXPECT_LT(worst_difference, 1e-6 * exchanged) << "exchanged " << exchanged << " J";
}

}  // namespace
}  // namespace shipmotion
