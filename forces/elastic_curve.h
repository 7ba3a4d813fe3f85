// The elastic law of a mooring line or a fender (issue 12): the force F(x) (N) at an extension
// or deflection x (m), either linear, F = k x, or piecewise linear through a table of points
// (x_i, F_i) that starts at the origin (0, 0) (implicit) and rises strictly in both x and F
// (synthetic lines and rubber fenders are nonlinear). Past the last point the last segment's
// slope continues. Zero for x <= 0: a line that is not stretched, a fender that is not
// touched, carries nothing.
//
// The stored energy is U(x) = integral_0^x F(s) ds, exact for the piecewise-linear law
// (trapezoids), so that F = dU/dx holds to round-off.
#pragma once

#include <utility>
#include <vector>

namespace shipmotion {

// one point (x m, F N) of a table
using CurvePoint = std::pair<double, double>;

class ElasticCurve {
 public:
  // linear: k (N/m) > 0 and finite; throws std::invalid_argument naming k otherwise.
  static ElasticCurve linear(double k);
  // table: at least one point; a first point at x = 0 must have F = 0 and is dropped; then
  // x and F strictly increasing and > 0, finite. Throws std::invalid_argument naming the
  // first offending point (0-based index as given) otherwise.
  static ElasticCurve table(std::vector<CurvePoint> points);

  // F(x), N; 0 for x <= 0.
  double calcForce(double x) const;
  // U(x) = integral_0^x F, J; 0 for x <= 0.
  double calcEnergy(double x) const;
  // the x > 0 with F(x) = force for force > 0 (the law is strictly increasing), 0 for
  // force <= 0.
  double calcExtension(double force) const;
  // dF/dx at x (N/m), the right-hand slope at a table point.
  double calcSlope(double x) const;
  bool isLinear() const { return points_.empty(); }
  double getStiffness() const { return stiffness_; }
  const std::vector<CurvePoint>& getPoints() const { return points_; }

 private:
  double stiffness_ = 0.0;          // N/m, linear law
  std::vector<CurvePoint> points_;  // table law, origin not included
};

}  // namespace shipmotion
