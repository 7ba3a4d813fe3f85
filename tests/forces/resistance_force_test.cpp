// ctest-labels: analytic
// Surge resistance (ITTC 1957 line with form factor) and thrust: the closed form at a state,
// and the steady speed of the box barge on Simbody under a constant thrust.
#include "forces/resistance_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "src/hydrostatics/equilibrium.h"
#include "src/simulation/simulator.h"
#include "tests/support/box_barge.h"
#include "tests/support/deliberate_skip.h"

namespace shipmotion {
namespace {

constexpr double kNu = 1.188e-6, kFormFactor = 0.2;

// R(u) written out: 1/2 rho S (1 + k) 0.075 / (log10(u L / nu) - 2)^2 u^2
double resistance(const testing::BoxBarge& box, double u, double S) {
  const double re = u * box.L / kNu;
  return 0.5 * box.rho * S * (1 + kFormFactor) * 0.075 / std::pow(std::log10(re) - 2, 2) * u * u;
}

// the box's wetted surface at draft T: bottom, two sides, two ends
double wettedArea(const testing::BoxBarge& box) {
  return box.L * box.B + 2 * (box.L + box.B) * box.T;
}

ResistanceParameters parameters(const testing::BoxBarge& box) {
  ResistanceParameters p;
  p.length = box.L;
  p.form_factor = kFormFactor;
  p.kinematic_viscosity = kNu;
  p.water_density = box.rho;
  p.p_BoR = Vector3(0, 0, box.KG);
  return p;
}

TEST(Resistance, FrictionLineIsTheIttc1957Formula) {
  for (double re : {1e6, 1e8, 2e9}) {
    EXPECT_NEAR(ittc1957FrictionCoefficient(re), 0.075 / std::pow(std::log10(re) - 2, 2), 1e-15);
  }
  // held below Re = 1e5
  EXPECT_EQ(ittc1957FrictionCoefficient(10.0), ittc1957FrictionCoefficient(1e5));
}

TEST(Resistance, MatchesTheClosedFormWithTheCurrentWettedSurface) {
  const testing::BoxBarge box;
  const ResistanceLoad load(std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D)),
                            parameters(box));
  HullMotion motion;
  motion.p_WBo = box.equilibrium().p_WBo;
  for (double u : {0.5, 3.0, 8.0}) {
    motion.nu[kSurge] = u;
    const Vector6 tau = load.calcLoad(motion);
    const double R = resistance(box, u, wettedArea(box));
    EXPECT_NEAR(tau[kSurge], -R, 1e-9 * R);
    // through p_BoR = (0, 0, KG): the pitch moment KG x (-R) about y is -KG R
    EXPECT_NEAR(tau[kPitch], -box.KG * R, 1e-9 * R * box.KG);
    // astern it opposes the motion too
    motion.nu[kSurge] = -u;
    EXPECT_NEAR(load.calcLoad(motion)[kSurge], R, 1e-9 * R);
  }
  // deeper draft: more wetted surface, more resistance
  motion.nu[kSurge] = 3.0;
  motion.p_WBo.z() = -6.0;
  testing::BoxBarge deeper = box;
  deeper.T = 6.0;
  EXPECT_NEAR(load.calcLoad(motion)[kSurge], -resistance(box, 3.0, wettedArea(deeper)),
              1e-9 * resistance(box, 3.0, wettedArea(deeper)));
}

TEST(Resistance, SteadySpeedUnderConstantThrustSolvesThrustEqualsResistance) {
  const testing::BoxBarge box;
  const double thrust = 3.0e5;  // N
  // the root of T = R(u) by bisection, S of the upright box
  double lo = 0.0, hi = 50.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (resistance(box, mid, wettedArea(box)) < thrust ? lo : hi) = mid;
  }
  const double u_expected = 0.5 * (lo + hi);
  VesselModel model = box.model();
  // thrust and resistance through G: no moment, the hull stays upright at its draft
  model.loads.push_back(std::make_shared<ResistanceLoad>(model.mesh, parameters(box)));
  model.loads.push_back(std::make_shared<ThrustLoad>(makeConstant(thrust), Vector3(0, 0, box.KG)));
  ShipSystem ship(model);
  SimulationOptions options;
  options.initial_pose = box.equilibrium();
  // m u' = T - c u^2 gives u = u_inf tanh(t / tau), tau = m / (c u_inf) = m u_inf / T;
  // after 8 tau, 1 - tanh(8) = 2e-7
  const double tau = box.mass() * u_expected / thrust;
  options.duration = 8 * tau;
  options.output_interval = 10.0;
  options.accuracy = 1e-8;
  const SimulationResult result = simulate(ship, options);
  ASSERT_EQ(result.stop_reason, StopReason::kCompleted) << result.stop_message;
  EXPECT_NEAR(result.rows.back().nu[kSurge], u_expected, 1e-4 * u_expected);
}

// a pose: Bo at depth z below the surface, heeled and trimmed (R_WB = Ry(pitch) Rx(roll))
HullPose pose(double z, double roll = 0.0, double pitch = 0.0) {
  HullPose out;
  out.R_WB = rotationFromRollPitch(roll, pitch);
  out.p_WBo = Vector3(0.0, 0.0, z);
  return out;
}

TEST(Resistance, WaterlineLengthAndWettedSurfaceOfABoxMeshAreTheClosedForm) {
  const testing::BoxBarge box;
  for (int divisions : {1, 4}) {
    const HullMesh mesh = makeBoxHull(box.L, box.B, box.D, divisions);
    for (double T : {2.0, 5.0, 7.5}) {
      // L on the waterline at any draft; S = 2 T (L + B) + L B
      EXPECT_NEAR(calcWaterlineLength(mesh, pose(-T)), box.L, 1e-9 * box.L);
      EXPECT_NEAR(computeSubmerged(mesh, pose(-T)).wetted_area,
                  2 * T * (box.L + box.B) + box.L * box.B, 1e-9 * box.L * box.B);
    }
    // heeled 10 deg about midship the waterline still runs from end to end: L
    EXPECT_NEAR(calcWaterlineLength(mesh, pose(-5.0, degToRad(10.0))), box.L, 1e-9 * box.L);
  }
  // trimmed by phi about Bo at depth T (bow down): the keel leaves the water aft where
  // z_W = -T + |x| sin(phi) = 0, x = -T / sin(phi) = -47.8 m, inside the hull; forward the
  // waterline meets the bow's end face (the deck of a 20 m deep box stays dry), so
  // L_wl = L/2 + T / sin(phi)
  const HullMesh deep = makeBoxHull(box.L, box.B, 20.0);
  const double phi = degToRad(6.0);
  EXPECT_NEAR(calcWaterlineLength(deep, pose(-5.0, 0.0, phi)), box.L / 2 + 5.0 / std::sin(phi),
              1e-9 * box.L);
  // out of the water and fully submerged: no waterline
  const HullMesh mesh = makeBoxHull(box.L, box.B, box.D);
  EXPECT_EQ(calcWaterlineLength(mesh, pose(1.0)), 0.0);
  EXPECT_EQ(calcWaterlineLength(mesh, pose(-11.0)), 0.0);
}

// the Wigley hull's wetted surface at its design draft T by an independent quadrature:
// both sides of y = (B/2)(1 - xi^2)(1 - zeta^2), xi = 2x/L, zeta = zd/T over x in
// [-L/2, L/2], zd in [0, T]: S = 2 int int sqrt(1 + y_x^2 + y_z^2) dx dzd (midpoint rule
// on n x n cells, error O(1/n^2)).
double wigleyWettedSurface(double L, double B, double T, int n) {
  double S = 0.0;
  const double dx = L / n, dz = T / n;
  for (int i = 0; i < n; ++i) {
    const double xi = 2.0 * (-L / 2 + (i + 0.5) * dx) / L;
    for (int j = 0; j < n; ++j) {
      const double zeta = (j + 0.5) * dz / T;
      const double y_x = (B / 2) * (-4.0 * xi / L) * (1 - zeta * zeta);
      const double y_z = (B / 2) * (1 - xi * xi) * (-2.0 * zeta / T);
      S += std::sqrt(1 + y_x * y_x + y_z * y_z) * dx * dz;
    }
  }
  return 2.0 * S;
}

TEST(Resistance, WaterlineLengthAndWettedSurfaceOfAWigleyMeshConvergeToTheHullForm) {
  const double L = 100.0, B = 10.0, T = 6.25, D = 10.0;
  const double S_exact = wigleyWettedSurface(L, B, T, 2000);
  // the quadrature itself has converged: halving the cells changes it by far less than the
  // mesh errors below
  EXPECT_NEAR(wigleyWettedSurface(L, B, T, 1000), S_exact, 1e-6 * S_exact);
  double previous_error = HUGE_VAL;
  for (int n : {20, 40, 80}) {
    const HullMesh mesh = makeWigleyHull(L, B, T, D, n, n / 4);
    // the stem and stern are mesh vertices on the design waterline: L exactly
    EXPECT_NEAR(calcWaterlineLength(mesh, pose(-T)), L, 1e-9 * L) << n;
    // flat panels under-estimate a curved surface by O(h^2): within 1 % on the coarsest
    // mesh, and the error falls by about 4 per halving of the panels
    const double error = std::fabs(computeSubmerged(mesh, pose(-T)).wetted_area - S_exact);
    EXPECT_LT(error, 0.01 * S_exact) << n;
    EXPECT_LT(error, 0.5 * previous_error) << n;
    previous_error = error;
  }
}

TEST(Resistance, WithoutALengthTheWaterlineLengthOfTheCurrentPoseIsUsed) {
  const testing::BoxBarge box;
  // 20 m deep, so that trimmed 6 deg the deck stays dry (see above)
  const auto mesh = std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, 20.0));
  ResistanceParameters from_mesh = parameters(box);
  from_mesh.length = 0.0;  // an STL hull without a length key
  const ResistanceLoad load(mesh, from_mesh);
  HullMotion motion;
  motion.p_WBo = box.equilibrium().p_WBo;
  for (double u : {0.5, 3.0, 8.0}) {
    motion.nu[kSurge] = u;
    // the box's waterline length is L: the closed form with L
    const double R = resistance(box, u, wettedArea(box));
    EXPECT_NEAR(load.calcLoad(motion)[kSurge], -R, 1e-9 * R);
  }
  // trimmed 6 deg the waterline is L/2 + T / sin(6 deg) = 97.8 m: a smaller Re, a larger C_F
  motion.R_WB = rotationFromRollPitch(0.0, degToRad(6.0));
  motion.nu[kSurge] = 3.0;
  const double L_wl = box.L / 2 + box.T / std::sin(degToRad(6.0));
  const double S = computeSubmerged(*mesh, pose(-box.T, 0.0, degToRad(6.0))).wetted_area;
  const double R = load.calcResistance(3.0, S, L_wl);
  EXPECT_NEAR(R,
              0.5 * box.rho * S * (1 + kFormFactor) * 0.075 /
                  std::pow(std::log10(3.0 * L_wl / kNu) - 2, 2) * 9.0,
              1e-9 * R);
  EXPECT_NEAR(load.calcLoad(motion)[kSurge], -R, 1e-9 * R);
}

// a real hull: the DTMB 5415 destroyer at full scale (NavalToolbox's mesh, x from the aft
// perpendicular, z from the baseline; /work/shared/reference/hulls/SOURCES.md), upright at
// its design draft T = 6.15 m. Published particulars (Larsson, Stern, Visonneau (eds.),
// Numerical Ship Hydrodynamics, Gothenburg 2010 workshop, DTMB 5415 full scale):
// L_wl = 142.18 m, wetted surface without rudder 2972.6 m^2. The mesh's own accuracy
// (flat panels over a curved hull, its stem and transom as meshed) allows about 0.2 % on the
// length and 1 % on the surface (the mesh gives 142.26 m and 2985 m^2).
TEST(Resistance, WaterlineLengthAndWettedSurfaceOfTheDtmb5415MatchItsParticulars) {
  const std::string dir = SHIPMOTION_SOURCE_DIR "/../shared/reference/hulls/navaltoolbox-dtmb5415";
  if (!std::filesystem::is_directory(dir))
    SHIPMOTION_SKIP() << "the reference hull folder " << dir << " is missing";
  const HullMesh mesh = readStl(dir + "/dtmb5415.stl");
  const HullPose upright = pose(-6.15);
  EXPECT_NEAR(calcWaterlineLength(mesh, upright), 142.18, 0.002 * 142.18);
  EXPECT_NEAR(computeSubmerged(mesh, upright).wetted_area, 2972.6, 0.01 * 2972.6);
}

TEST(Resistance, RejectsBadInput) {
  const testing::BoxBarge box;
  const auto mesh = std::make_shared<HullMesh>(makeBoxHull(box.L, box.B, box.D));
  ResistanceParameters p = parameters(box);
  p.length = -1.0;
  try {
    ResistanceLoad load(mesh, p);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("resistance"), std::string::npos);
    EXPECT_NE(what.find("length"), std::string::npos);
    EXPECT_NE(what.find(">= 0"), std::string::npos);
  }
  p = parameters(box);
  p.form_factor = -0.1;
  EXPECT_THROW(ResistanceLoad(mesh, p), std::invalid_argument);
  p = parameters(box);
  p.kinematic_viscosity = 0.0;
  EXPECT_THROW(ResistanceLoad(mesh, p), std::invalid_argument);
  EXPECT_THROW(ResistanceLoad(nullptr, parameters(box)), std::invalid_argument);
  EXPECT_THROW(ThrustLoad(nullptr, Vector3::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace shipmotion
