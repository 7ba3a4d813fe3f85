#include "src/hydrostatics/hydrostatic_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace shipmotion {
namespace {

struct Extent {
  Vector3 lo = Vector3::Constant(HUGE_VAL);
  Vector3 hi = Vector3::Constant(-HUGE_VAL);
};

Extent extentOf(const HullMesh& mesh) {
  Extent e;
  for (const Vector3& v : mesh.vertices) {
    e.lo = e.lo.cwiseMin(v);
    e.hi = e.hi.cwiseMax(v);
  }
  return e;
}

// draft at station x_B on the centreline keel line: the distance along z_B from (x, 0, 0)
// to the water plane, z_W(x, 0, s) = 0
double draftAt(const HullPose& pose, double x) {
  return -(pose.p_WBo.z() + pose.R_WB(2, 0) * x) / pose.R_WB(2, 2);
}

// linear interpolation of GZ at heel phi (rad) on an increasing curve
double gzAt(const std::vector<GzPoint>& curve, double phi) {
  for (size_t i = 1; i < curve.size(); ++i) {
    if (curve[i].heel >= phi) {
      const double t = (phi - curve[i - 1].heel) / (curve[i].heel - curve[i - 1].heel);
      return curve[i - 1].GZ + t * (curve[i].GZ - curve[i - 1].GZ);
    }
  }
  return curve.back().GZ;
}

// area under GZ from heel a to b (m rad), trapezoidal on the points and interpolated ends
double areaBetween(const std::vector<GzPoint>& curve, double a, double b) {
  std::vector<std::pair<double, double>> pts = {{a, gzAt(curve, a)}};
  for (const GzPoint& p : curve) {
    if (p.heel > a && p.heel < b) pts.emplace_back(p.heel, p.GZ);
  }
  pts.emplace_back(b, gzAt(curve, b));
  double area = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) {
    area += 0.5 * (pts[i].second + pts[i - 1].second) * (pts[i].first - pts[i - 1].first);
  }
  return area;
}

}  // namespace

HydrostaticTable computeHydrostaticTable(const HullMesh& mesh, double mass, const Vector3& p_BG,
                                         double rho, double g, double free_surface_moment) {
  if (!std::isfinite(free_surface_moment) || free_surface_moment < 0.0) {
    std::ostringstream out;
    out << "free-surface moment sum(rho_w i_t) " << free_surface_moment
        << " kg m is invalid; it must be finite and >= 0";
    throw std::invalid_argument(out.str());
  }
  HydrostaticTable table;
  table.equilibrium = findEquilibrium(mesh, mass, p_BG, rho, g);
  const FloatingEquilibrium& eq = table.equilibrium;
  const SubmergedProperties& sub = eq.submerged;
  const Extent extent = extentOf(mesh);
  const Matrix3 R_BW = eq.pose.R_WB.transpose();
  // buoyancy and flotation centres back in B
  const Vector3 p_BC = R_BW * (sub.p_WC - eq.pose.p_WBo);
  const Vector3 p_BF = R_BW * (sub.p_WF - eq.pose.p_WBo);

  table.volume = sub.volume;
  table.displacement = rho * sub.volume;
  table.length = extent.hi.x() - extent.lo.x();
  table.draft_mid = draftAt(eq.pose, 0.0);
  table.draft_fp = draftAt(eq.pose, extent.hi.x());
  table.draft_ap = draftAt(eq.pose, extent.lo.x());
  table.heel = eq.roll;
  table.trim = eq.pitch;
  table.trim_by_bow = table.draft_fp - table.draft_ap;
  // metacentric radii BM = I / V about axes through F (Rawson and Tupper, Basic Ship
  // Theory, ch. 4)
  table.KB = p_BC.z();
  table.BM_T = sub.waterplane_Ixx / sub.volume;
  table.BM_L = sub.waterplane_Iyy / sub.volume;
  table.KM_T = table.KB + table.BM_T;
  table.KM_L = table.KB + table.BM_L;
  table.KG = p_BG.z();
  table.GM_T = table.KM_T - table.KG;
  table.GM_L = table.KM_L - table.KG;
  // free-surface correction: virtual rise of G by sum(rho_w i_t) / Delta
  table.GM_T_fluid = table.GM_T - free_surface_moment / table.displacement;
  table.waterplane_area = sub.waterplane_area;
  table.TPC = rho * sub.waterplane_area * 0.01 / 1000.0;
  table.MCT1cm = (table.displacement / 1000.0) * table.GM_L / (100.0 * table.length);
  table.LCF = p_BF.x();
  table.LCB = p_BC.x();
  table.wetted_area = sub.wetted_area;
  table.C33 = rho * g * sub.waterplane_area;
  table.C44 = rho * g * sub.volume * table.GM_T;
  table.C55 = rho * g * sub.volume * table.GM_L;
  return table;
}

HydrostaticTable computeHydrostaticTable(const HullMesh& mesh, const MassProperties& loading,
                                         double rho, double g, double free_surface_moment) {
  return computeHydrostaticTable(mesh, loading.mass, loading.p_BG, rho, g, free_surface_moment);
}

std::vector<GzPoint> computeGzCurve(const HullMesh& mesh, double mass, const Vector3& p_BG,
                                    const std::vector<double>& heels, double rho, double g,
                                    bool trim_free) {
  std::vector<GzPoint> curve;
  curve.reserve(heels.size());
  double pitch = 0.0;
  for (double heel : heels) {
    if (!std::isfinite(heel)) {
      std::ostringstream out;
      out << "GZ heel angle " << heel << " rad is invalid; it must be finite";
      throw std::invalid_argument(out.str());
    }
    EquilibriumOptions options;
    options.free_roll = false;
    options.roll = heel;
    options.free_pitch = trim_free;
    options.pitch = trim_free ? pitch : 0.0;  // continue from the previous heel's trim
    const FloatingEquilibrium eq = findEquilibrium(mesh, mass, p_BG, rho, g, options);
    pitch = eq.pitch;
    GzPoint point;
    point.heel = heel;
    // righting moment about x_W of buoyancy rho g V at C and weight at G:
    // M_x = rho g V (y_C - y_G) = -rho g V GZ
    point.GZ = eq.p_WG.y() - eq.submerged.p_WC.y();
    point.heave = eq.heave;
    point.pitch = eq.pitch;
    curve.push_back(point);
  }
  return curve;
}

std::vector<StabilityCriterion> evaluateImoIntactStability(const std::vector<GzPoint>& curve,
                                                           double GM) {
  const double deg30 = degToRad(30.0), deg40 = degToRad(40.0), deg25 = degToRad(25.0);
  if (curve.size() < 2 || curve.front().heel != 0.0 || curve.back().heel < deg40) {
    std::ostringstream out;
    out << "GZ curve of " << curve.size()
        << " points is invalid for the IMO criteria; it must start at 0 rad and reach at least "
        << deg40 << " rad (40 deg)";
    throw std::invalid_argument(out.str());
  }
  for (size_t i = 1; i < curve.size(); ++i) {
    if (!(curve[i].heel > curve[i - 1].heel)) {
      std::ostringstream out;
      out << "GZ curve heel " << curve[i].heel << " rad at point " << i
          << " is invalid; heels must increase strictly";
      throw std::invalid_argument(out.str());
    }
  }
  // maximum GZ and its heel, on the points
  size_t i_max = 0;
  for (size_t i = 1; i < curve.size(); ++i) {
    if (curve[i].GZ > curve[i_max].GZ) i_max = i;
  }
  double gz_beyond_30 = gzAt(curve, deg30);
  for (const GzPoint& p : curve) {
    if (p.heel >= deg30) gz_beyond_30 = std::max(gz_beyond_30, p.GZ);
  }
  std::vector<StabilityCriterion> criteria;
  const auto add = [&](const std::string& name, double value, double required) {
    criteria.push_back({name, value, required, value >= required});
  };
  // IMO 2008 IS Code Part A 2.2.1 to 2.2.4
  add("area under GZ 0-30 deg (m rad)", areaBetween(curve, 0.0, deg30), 0.055);
  add("area under GZ 0-40 deg (m rad)", areaBetween(curve, 0.0, deg40), 0.09);
  add("area under GZ 30-40 deg (m rad)", areaBetween(curve, deg30, deg40), 0.03);
  add("GZ at heel >= 30 deg (m)", gz_beyond_30, 0.20);
  add("heel of maximum GZ (deg)", radToDeg(curve[i_max].heel), radToDeg(deg25));
  add("initial GM (m)", GM, 0.15);
  return criteria;
}

}  // namespace shipmotion
