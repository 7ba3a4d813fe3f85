// Hydrostatic particulars of a loading condition at its equilibrium, the righting-lever
// (GZ) curve at constant displacement, and the IMO 2008 IS Code Part A 2.2 criteria.
#pragma once

#include <string>
#include <vector>

#include "src/core/conventions.h"
#include "src/core/mass_properties.h"
#include "src/geometry/hull_mesh.h"
#include "src/hydrostatics/equilibrium.h"

namespace shipmotion {

// heights are above the keel K (z_B = 0), longitudinal positions are x_B from midship,
// both in the body frame; waterplane moments are about F, in W axes.
struct HydrostaticTable {
  double volume = 0.0;           // m^3
  double displacement = 0.0;     // kg, rho V
  double draft_mid = 0.0;        // m, at x_B = 0 along z_B
  double draft_fp = 0.0;         // m, at the forward end of the hull (largest x_B)
  double draft_ap = 0.0;         // m, at the aft end (smallest x_B)
  double heel = 0.0;             // rad, equilibrium roll (positive starboard down)
  double trim = 0.0;             // rad, equilibrium pitch (positive bow down)
  double trim_by_bow = 0.0;      // m, draft_fp - draft_ap
  double KB = 0.0;               // m
  double BM_T = 0.0;             // m, I_T / V
  double BM_L = 0.0;             // m, I_L / V
  double KM_T = 0.0;             // m
  double KM_L = 0.0;             // m
  double KG = 0.0;               // m
  double GM_T = 0.0;             // m, solid
  double GM_L = 0.0;             // m
  double GM_T_fluid = 0.0;       // m, GM_T - sum(rho_w i_t) / displacement
  double TPC = 0.0;              // t/cm, tonnes to sink 1 cm: rho A_wp 0.01 m / 1000
  double MCT1cm = 0.0;           // t m/cm, moment to trim 1 cm: Delta GM_L / (100 L), Delta in t
  double waterplane_area = 0.0;  // m^2
  double LCF = 0.0;              // m, x_B of the centre of flotation
  double LCB = 0.0;              // m, x_B of the centre of buoyancy
  double wetted_area = 0.0;      // m^2
  double C33 = 0.0;              // N/m, rho g A_wp
  double C44 = 0.0;              // N m/rad, rho g V GM_T (solid)
  double C55 = 0.0;              // N m/rad, rho g V GM_L
  double length = 0.0;           // m, x extent of the hull used for MCT1cm
  FloatingEquilibrium equilibrium;
};

// mass in kg, p_BG in m, rho in kg/m^3, g in m/s^2; free_surface_moment = sum over slack
// tanks of rho_w i_t (kg m), >= 0. throws std::invalid_argument as findEquilibrium, and
// for a negative or non-finite free_surface_moment.
HydrostaticTable computeHydrostaticTable(const HullMesh& mesh, double mass, const Vector3& p_BG,
                                         double rho = kDefaultWaterDensity,
                                         double g = kDefaultGravity,
                                         double free_surface_moment = 0.0);
HydrostaticTable computeHydrostaticTable(const HullMesh& mesh, const MassProperties& loading,
                                         double rho = kDefaultWaterDensity,
                                         double g = kDefaultGravity,
                                         double free_surface_moment = 0.0);

struct GzPoint {
  double heel = 0.0;  // rad
  // m, righting lever; the hydrostatic moment about x_W is -rho g V GZ, so GZ > 0 at a
  // positive heel rights the hull (for a symmetric hull GZ is odd in the heel)
  double GZ = 0.0;
  double heave = 0.0;  // m, z of Bo in W at that heel
  double pitch = 0.0;  // rad, trim at that heel (0 unless trim_free)
};

// GZ at constant displacement for each heel (rad): the heave (and, trim_free, the pitch
// balancing the longitudinal moment) is solved at each heel, then
// GZ = y_G - y_C in W (yaw 0: y_W is horizontal and perpendicular to the heel axis).
std::vector<GzPoint> computeGzCurve(const HullMesh& mesh, double mass, const Vector3& p_BG,
                                    const std::vector<double>& heels,
                                    double rho = kDefaultWaterDensity, double g = kDefaultGravity,
                                    bool trim_free = true);

struct StabilityCriterion {
  std::string name;
  double value = 0.0;     // m rad, m or deg as named
  double required = 0.0;  // same unit
  bool pass = false;
};

// IMO 2008 IS Code Part A 2.2.1 to 2.2.4: areas under GZ to 30 and
// 40 deg and between them (trapezoidal rule on the given points, linear interpolation at
// 30 and 40 deg), max GZ at heel >= 30 deg, the heel of max GZ, GM. curve: heels
// increasing from 0 to at least 40 deg. throws std::invalid_argument otherwise.
std::vector<StabilityCriterion> evaluateImoIntactStability(const std::vector<GzPoint>& curve,
                                                           double GM);

}  // namespace shipmotion
