#include "forces/elastic_curve.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace shipmotion {

namespace {

[[noreturn]] void reject(const std::string& what) { throw std::invalid_argument(what); }

// the segment [a, b] of the table (origin included) that holds x, or the last one past it
struct Segment {
  CurvePoint a, b;
  double slope() const { return (b.second - a.second) / (b.first - a.first); }
};

Segment findSegment(const std::vector<CurvePoint>& points, double x) {
  CurvePoint a(0.0, 0.0);
  for (size_t i = 0; i < points.size(); ++i) {
    if (x < points[i].first || i + 1 == points.size()) return {a, points[i]};
    a = points[i];
  }
  return {a, a};  // not reached: points is never empty
}

}  // namespace

ElasticCurve ElasticCurve::linear(double k) {
  if (!(k > 0.0 && std::isfinite(k))) {
    std::ostringstream out;
    out << "stiffness = " << k << " N/m: must be > 0 and finite";
    reject(out.str());
  }
  ElasticCurve curve;
  curve.stiffness_ = k;
  return curve;
}

ElasticCurve ElasticCurve::table(std::vector<CurvePoint> points) {
  if (points.empty()) reject("the table has no points");
  if (points.front().first == 0.0) {
    if (points.front().second != 0.0) {
      std::ostringstream out;
      out << "table point 0 = [0, " << points.front().second
          << "]: at zero extension the force must be 0";
      reject(out.str());
    }
    points.erase(points.begin());
    if (points.empty()) reject("the table has no point beyond [0, 0]");
  }
  CurvePoint previous(0.0, 0.0);
  for (size_t i = 0; i < points.size(); ++i) {
    const CurvePoint& p = points[i];
    if (!(std::isfinite(p.first) && std::isfinite(p.second) && p.first > previous.first &&
          p.second > previous.second)) {
      std::ostringstream out;
      out << "table point [" << p.first << ", " << p.second
          << "]: extension and force must both increase strictly from the point before ["
          << previous.first << ", " << previous.second << "] (the table starts at [0, 0])";
      reject(out.str());
    }
    previous = p;
  }
  ElasticCurve curve;
  curve.points_ = std::move(points);
  curve.stiffness_ = curve.points_.front().second / curve.points_.front().first;
  return curve;
}

double ElasticCurve::calcForce(double x) const {
  if (!(x > 0.0)) return 0.0;
  if (isLinear()) return stiffness_ * x;
  const Segment s = findSegment(points_, x);
  return s.a.second + s.slope() * (x - s.a.first);
}

double ElasticCurve::calcEnergy(double x) const {
  if (!(x > 0.0)) return 0.0;
  if (isLinear()) return 0.5 * stiffness_ * x * x;
  // whole trapezoids below x, then the part of x's segment
  double energy = 0.0;
  CurvePoint a(0.0, 0.0);
  for (size_t i = 0; i + 1 < points_.size() && points_[i].first <= x; ++i) {
    energy += 0.5 * (a.second + points_[i].second) * (points_[i].first - a.first);
    a = points_[i];
  }
  return energy + 0.5 * (a.second + calcForce(x)) * (x - a.first);
}

double ElasticCurve::calcExtension(double force) const {
  if (!(force > 0.0)) return 0.0;
  if (isLinear()) return force / stiffness_;
  CurvePoint a(0.0, 0.0);
  for (size_t i = 0; i < points_.size(); ++i) {
    const CurvePoint& b = points_[i];
    if (force < b.second || i + 1 == points_.size()) {
      const double slope = (b.second - a.second) / (b.first - a.first);
      return a.first + (force - a.second) / slope;
    }
    a = b;
  }
  return 0.0;  // not reached
}

double ElasticCurve::calcSlope(double x) const {
  if (isLinear()) return stiffness_;
  return findSegment(points_, std::max(x, 0.0)).slope();
}

}  // namespace shipmotion
