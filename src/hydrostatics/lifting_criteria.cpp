#include "src/hydrostatics/lifting_criteria.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "src/core/gauss_kronrod.h"
#include "src/hydrostatics/equilibrium.h"

namespace shipmotion {

namespace {

constexpr double kScanStep = 0.5 * kPi / 180.0;  // rad, the scan for an intercept
constexpr int kBisections = 40;                  // halves 0.5 deg to 1e-14 rad

// the righting lever along one side: r(psi) = dir GZ(dir psi), psi the heel towards that
// side, so r > 0 rights the vessel back from psi
struct Side {
  const HullMesh& mesh;
  MassProperties loading;
  double rho, g, dir;
  double calcLever(double psi) const {
    const double phi = dir * psi;
    return dir * computeGzCurve(mesh, loading.mass, loading.p_BG, {phi}, rho, g, true).front().GZ;
  }
};

// the root of f in [a, b] by bisection, f(a) and f(b) of opposite signs (or zero)
double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < kBisections; ++i) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm > 0.0) == (fa > 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// the first psi in (from, to] where f changes sign from its sign just after `from`, or `to`
double firstCrossing(const std::function<double(double)>& f, double from, double to) {
  double a = from, fa = f(from + 1e-9);
  while (a < to) {
    const double b = std::min(a + kScanStep, to), fb = f(b);
    if ((fb > 0.0) != (fa > 0.0)) return bisect(f, a, b);
    a = b;
  }
  return to;
}

double calcArea(const std::function<double(double)>& f, double a, double b) {
  if (!(b > a)) return 0.0;
  return integrateAdaptive(f, a, b, 1e-10, 1e-10, 20000).value[0];
}

}  // namespace

bool LiftingCriteria::pass() const {
  return std::all_of(criteria.begin(), criteria.end(),
                     [](const StabilityCriterion& c) { return c.pass; });
}

LiftingCriteria evaluateLiftingCriteria(const HullMesh& mesh, const LiftingCase& lift, double rho,
                                        double g, const LiftingLimits& limits) {
  LiftingCriteria out;
  out.name = lift.name;
  out.time = lift.time;
  MassProperties load;
  load.mass = lift.load_mass;
  load.p_BG = lift.p_B_tip;
  const MassProperties with_load = combine(lift.vessel, load);

  // the heel from the lift and the freeboard of the lowest deck-edge point there
  const FloatingEquilibrium eq1 = findEquilibrium(mesh, with_load, rho, g);
  out.heel = eq1.roll;
  out.trim = eq1.pitch;
  double deck = -HUGE_VAL;
  for (const Vector3& v : mesh.vertices) deck = std::max(deck, v.z());
  out.residual_freeboard = HUGE_VAL;
  for (const Vector3& v : mesh.vertices) {
    if (v.z() < deck - 1e-9) continue;
    out.residual_freeboard =
        std::min(out.residual_freeboard, (eq1.pose.p_WBo + eq1.pose.R_WB * v).z());
  }

  // residual righting area from phi_1 towards the heel's side
  const double heel_dir = out.heel < 0.0 ? -1.0 : 1.0;
  const Side lifted{mesh, with_load, rho, g, heel_dir};
  const auto r1 = [&](double psi) { return lifted.calcLever(psi); };
  const double psi1 = heel_dir * out.heel;
  const double end1 = firstCrossing(r1, psi1, limits.end_angle);
  out.residual_area = calcArea(r1, psi1, end1);

  // load drop: from phi_1 the unloaded vessel rolls towards its counter-ballast
  const double gz_start =
      computeGzCurve(mesh, lift.vessel.mass, lift.vessel.p_BG, {out.heel}, rho, g, true).front().GZ;
  const double drop_dir = gz_start > 0.0 ? -1.0 : 1.0;  // the moment -rho g V GZ turns it
  const Side dropped{mesh, lift.vessel, rho, g, drop_dir};
  const auto r2 = [&](double psi) { return dropped.calcLever(psi); };
  const double start2 = drop_dir * out.heel;
  const double psi2 = gz_start == 0.0 ? start2 : firstCrossing(r2, start2, limits.end_angle);
  out.heel_after_drop = drop_dir * psi2;
  out.area_A1 = -calcArea(r2, start2, psi2);  // r2 < 0 there: it drives the roll
  const double end2 = firstCrossing(r2, psi2, limits.end_angle);
  out.area_A2 = calcArea(r2, psi2, end2);
  // the roll-back: int_{psi2}^{psi_r} r2 = A1, within the second intercept
  const double limit2 = firstCrossing(r2, psi2, kPi / 2);
  if (out.area_A1 <= 0.0) {
    out.roll_back = out.heel_after_drop;
  } else if (calcArea(r2, psi2, limit2) < out.area_A1) {
    out.roll_back = std::numeric_limits<double>::quiet_NaN();
  } else {
    const auto excess = [&](double psi) { return calcArea(r2, psi2, psi) - out.area_A1; };
    out.roll_back = drop_dir * bisect(excess, psi2, limit2);
  }

  const double ratio = out.area_A1 > 0.0 ? out.area_A2 / out.area_A1 : HUGE_VAL;
  out.criteria = {
      {"heel from the lift (deg)", radToDeg(std::fabs(out.heel)), radToDeg(limits.max_heel),
       std::fabs(out.heel) <= limits.max_heel},
      {"residual freeboard (m)", out.residual_freeboard, limits.min_freeboard,
       out.residual_freeboard >= limits.min_freeboard},
      {"residual righting area (m rad)", out.residual_area, limits.min_residual_area,
       out.residual_area >= limits.min_residual_area},
      {"load drop: heel after the loss (deg)", radToDeg(std::fabs(out.heel_after_drop)),
       radToDeg(limits.max_heel_after_drop),
       std::fabs(out.heel_after_drop) <= limits.max_heel_after_drop},
      {"load drop: A2 / A1", ratio, limits.min_area_ratio, ratio >= limits.min_area_ratio},
  };
  return out;
}

}  // namespace shipmotion
