// The exact floating equilibrium of the box barge of box_barge.h with extra point weights
// fixed in B (an independent closed-form computation for the crane and lift tests).
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "tests/support/box_barge.h"

namespace shipmotion::testing {

struct Weight {
  double mass;  // kg
  Vector3 p_B;  // m
};

// the exact floating equilibrium of the box with extra weights fixed in B, while the
// waterline cuts the four sides (PHYSICS.md section 4, generalised to heel and trim): with
// the water plane z = T + p x + r y in B, the box's immersed volume L B T has its centroid at
//   x_C = p L^2 / (12 T), y_C = r B^2 / (12 T), z_C = (T^2 + p^2 L^2 / 12 + r^2 B^2 / 12) / (2 T)
// and the equilibrium puts G on the plane's normal (-p, -r, 1) through C; roll = -atan(r),
// pitch = atan(p cos(roll)) (z_W in B = (-sin pitch, cos pitch sin roll, cos pitch cos roll)).
// Solved by Newton's method on (p, r) with a finite-difference Jacobian.
struct Attitude {
  double roll, pitch;  // rad
};
inline Attitude boxEquilibrium(const BoxBarge& box, const std::vector<Weight>& weights) {
  double mass = box.mass();
  Vector3 moment = mass * Vector3(0.0, 0.0, box.KG);
  for (const Weight& w : weights) {
    mass += w.mass;
    moment += w.mass * w.p_B;
  }
  const Vector3 G = moment / mass;
  const double T = mass / (box.rho * box.L * box.B);
  const auto residual = [&](double p, double r) {
    const Vector3 C(p * box.L * box.L / (12 * T), r * box.B * box.B / (12 * T),
                    (T * T + p * p * box.L * box.L / 12 + r * r * box.B * box.B / 12) / (2 * T));
    const Vector3 n(-p, -r, 1.0);
    const Vector3 c = (G - C).cross(n);
    return Eigen::Vector2d(c.x(), c.y());
  };
  Eigen::Vector2d x(0.0, 0.0);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d f = residual(x[0], x[1]);
    Eigen::Matrix2d J;
    const double h = 1e-7;
    J.col(0) = (residual(x[0] + h, x[1]) - f) / h;
    J.col(1) = (residual(x[0], x[1] + h) - f) / h;
    x -= J.lu().solve(f);
  }
  const double roll = -std::atan(x[1]);
  return {roll, std::atan(x[0] * std::cos(roll))};
}

}  // namespace shipmotion::testing
