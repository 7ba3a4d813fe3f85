#include "src/hydrostatics/angle_of_loll.h"

#include <cmath>
#include <vector>

#include "src/hydrostatics/hydrostatic_table.h"

namespace shipmotion {

namespace {

constexpr double kScanStep = 2.0 * kPi / 180.0;  // rad
constexpr int kScanSteps = 45;                   // to 90 deg from heel0
constexpr double kHeelTolerance = 1e-8;          // rad

// the first heel heel0 + side k step where side * GZ turns >= 0, then bisection to
// kHeelTolerance; side = +1 starboard, -1 port. Returns false when there is none.
bool findRoot(const HullMesh& mesh, double mass, const Vector3& p_BG, double heel0, double rho,
              double g, double side, double* root) {
  std::vector<double> heels;
  for (int k = 1; k <= kScanSteps; ++k) heels.push_back(heel0 + side * k * kScanStep);
  const std::vector<GzPoint> curve = computeGzCurve(mesh, mass, p_BG, heels, rho, g);
  // GZ just off heel0 heels the hull further (side * GZ < 0) up to the first sign change
  double lo = heel0;
  for (size_t k = 0; k < curve.size(); ++k) {
    if (side * curve[k].GZ < 0.0) {
      lo = heels[k];
      continue;
    }
    double hi = heels[k];
    while (std::fabs(hi - lo) > kHeelTolerance) {
      const double mid = 0.5 * (lo + hi);
      const double f = side * computeGzCurve(mesh, mass, p_BG, {mid}, rho, g).front().GZ;
      (f < 0.0 ? lo : hi) = mid;
    }
    *root = 0.5 * (lo + hi);
    return true;
  }
  return false;
}

}  // namespace

AngleOfLoll computeAngleOfLoll(const HullMesh& mesh, double mass, const Vector3& p_BG, double heel0,
                               double rho, double g) {
  AngleOfLoll out;
  out.found_starboard = findRoot(mesh, mass, p_BG, heel0, rho, g, 1.0, &out.starboard);
  out.found_port = findRoot(mesh, mass, p_BG, heel0, rho, g, -1.0, &out.port);
  return out;
}

}  // namespace shipmotion
