// ctest-labels: analytic
#include "src/hydrostatics/hydrostatic_table.h"

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace shipmotion {
namespace {

// box barge of PHYSICS.md section 4
constexpr double kL = 100.0, kB = 20.0, kD = 10.0, kT = 5.0, kKG = 6.0;
constexpr double kRho = 1025.0, kG = 9.81;

void expectRelNear(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::max(1.0, std::abs(expected))) << what;
}

TEST(HydrostaticTable, BoxMatchesClosedForms) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  const double mass = kRho * kL * kB * kT;
  const double fsm = 2.0e6;  // kg m, sum rho_w i_t
  const HydrostaticTable t = computeHydrostaticTable(box, mass, Vector3(0, 0, kKG), kRho, kG, fsm);
  const double V = kL * kB * kT;
  const double BM_T = kB * kB / (12 * kT), BM_L = kL * kL / (12 * kT);
  const double GM_T = kT / 2 + BM_T - kKG, GM_L = kT / 2 + BM_L - kKG;
  const double rel = 1e-9;
  expectRelNear(t.volume, V, rel, "V");
  expectRelNear(t.displacement, mass, rel, "Delta");
  expectRelNear(t.draft_mid, kT, rel, "T mid");
  expectRelNear(t.draft_fp, kT, rel, "T fp");
  expectRelNear(t.draft_ap, kT, rel, "T ap");
  EXPECT_NEAR(t.heel, 0.0, 1e-9);
  EXPECT_NEAR(t.trim, 0.0, 1e-9);
  expectRelNear(t.KB, kT / 2, rel, "KB");
  expectRelNear(t.BM_T, BM_T, rel, "BM_T");
  expectRelNear(t.BM_L, BM_L, rel, "BM_L");
  expectRelNear(t.KM_T, kT / 2 + BM_T, rel, "KM_T");
  expectRelNear(t.KG, kKG, rel, "KG");
  expectRelNear(t.GM_T, GM_T, rel, "GM_T");
  expectRelNear(t.GM_L, GM_L, rel, "GM_L");
  // the numbers quoted in PHYSICS.md section 4
  EXPECT_NEAR(t.BM_T, 6.6667, 5e-5);
  EXPECT_NEAR(t.GM_T, 3.1667, 5e-5);
  EXPECT_NEAR(t.GM_L, 163.1667, 5e-5);
  EXPECT_NEAR(t.C33, 2.01105e7, 5e2);
  EXPECT_NEAR(t.C44, 3.18416e8, 5e3);
  expectRelNear(t.C33, kRho * kG * kL * kB, rel, "C33");
  expectRelNear(t.C44, kRho * kG * V * GM_T, rel, "C44");
  expectRelNear(t.C55, kRho * kG * V * GM_L, rel, "C55");
  expectRelNear(t.GM_T_fluid, GM_T - fsm / mass, rel, "GM fluid");
  expectRelNear(t.TPC, kRho * kL * kB / 1e5, rel, "TPC");
  expectRelNear(t.MCT1cm, mass / 1000 * GM_L / (100 * kL), rel, "MCT1cm");
  expectRelNear(t.waterplane_area, kL * kB, rel, "A_wp");
  EXPECT_NEAR(t.LCF, 0.0, 1e-9 * kL);
  EXPECT_NEAR(t.LCB, 0.0, 1e-9 * kL);
  expectRelNear(t.wetted_area, kL * kB + 2 * kT * (kL + kB), rel, "S");
}

TEST(HydrostaticTable, TrimmedBoxDrafts) {
  // G forward by e: wall-sided trim tan(theta) = t solves BM_L/2 t^3 + GM_L t = e, and
  // the drafts at the ends differ by L tan(theta) about the unchanged midship draft
  const HullMesh box = makeBoxHull(kL, kB, kD);
  const double mass = kRho * kL * kB * kT, e = 2.0;
  const HydrostaticTable t = computeHydrostaticTable(box, mass, Vector3(e, 0, kKG), kRho, kG);
  const double tan_theta = std::tan(t.trim);
  EXPECT_NEAR(t.draft_mid, kT, 1e-9 * kT);
  EXPECT_NEAR(t.draft_fp, kT + 0.5 * kL * tan_theta, 1e-9 * kT);
  EXPECT_NEAR(t.draft_ap, kT - 0.5 * kL * tan_theta, 1e-9 * kT);
  EXPECT_GT(t.trim_by_bow, 0.0);
  EXPECT_NEAR(t.LCB, e, 0.1 * e);  // B under G, in W; in B it moves by O(theta^2)
}

TEST(HydrostaticTable, RejectsNegativeFreeSurfaceMoment) {
  EXPECT_THROW(
      computeHydrostaticTable(makeBoxHull(kL, kB, kD), 1e7, Vector3(0, 0, 5), kRho, kG, -1.0),
      std::invalid_argument);
}

// independent 2-D reference: the box section [-B/2, B/2] x [0, D] in B coordinates (y, z)
// below the inclined waterline sin(phi) y + cos(phi) z + h = 0 (PHYSICS.md section 4)
struct SectionCentroid {
  double area, y, z;
};

SectionCentroid clippedSection(double phi, double h) {
  const std::array<std::array<double, 2>, 4> rect = {
      {{-kB / 2, 0}, {kB / 2, 0}, {kB / 2, kD}, {-kB / 2, kD}}};
  const auto level = [&](const std::array<double, 2>& p) {
    return std::sin(phi) * p[0] + std::cos(phi) * p[1] + h;
  };
  std::vector<std::array<double, 2>> poly;
  for (size_t i = 0; i < 4; ++i) {
    const auto& a = rect[i];
    const auto& b = rect[(i + 1) % 4];
    const double la = level(a), lb = level(b);
    if (la <= 0) poly.push_back(a);
    if ((la < 0 && lb > 0) || (la > 0 && lb < 0)) {
      const double s = la / (la - lb);
      poly.push_back({a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])});
    }
  }
  double a2 = 0, cy = 0, cz = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    const double cross = p[0] * q[1] - q[0] * p[1];
    a2 += cross;
    cy += (p[0] + q[0]) * cross;
    cz += (p[1] + q[1]) * cross;
  }
  if (a2 <= 0) return {0, 0, 0};
  return {0.5 * a2, cy / (3 * a2), cz / (3 * a2)};
}

// GZ at constant section area B T: bisection on h, area decreasing in h
double referenceGz(double phi) {
  double lo = -30.0, hi = 30.0;
  for (int k = 0; k < 200; ++k) {
    const double h = 0.5 * (lo + hi);
    (clippedSection(phi, h).area > kB * kT ? lo : hi) = h;
  }
  const SectionCentroid c = clippedSection(phi, 0.5 * (lo + hi));
  // y_W of G minus y_W of B; y_B positive to port, heel positive starboard down
  return -c.y * std::cos(phi) + (c.z - kKG) * std::sin(phi);
}

TEST(GzCurve, BoxWallSidedFormulaWithinItsRange) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  const double BM = kB * kB / (12 * kT), GM = kT / 2 + BM - kKG;
  // wall-sided while tan(phi) <= min(2 (D - T) / B, 2 T / B) = 0.5, phi <= 26.57 deg
  std::vector<double> heels;
  for (double deg = 0; deg <= 26.0; deg += 2.0) heels.push_back(degToRad(deg));
  const std::vector<GzPoint> curve =
      computeGzCurve(box, kRho * kL * kB * kT, Vector3(0, 0, kKG), heels, kRho, kG);
  ASSERT_EQ(curve.size(), heels.size());
  for (const GzPoint& p : curve) {
    const double tan_phi = std::tan(p.heel);
    const double gz = std::sin(p.heel) * (GM + 0.5 * BM * tan_phi * tan_phi);
    EXPECT_NEAR(p.GZ, gz, 1e-6) << radToDeg(p.heel);
    EXPECT_NEAR(p.pitch, 0.0, 1e-9);
  }
}

TEST(GzCurve, BoxBeyondDeckEdgeImmersionMatchesSectionClipping) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  std::vector<double> heels;
  for (double deg = -20; deg <= 80.0; deg += 5.0) heels.push_back(degToRad(deg));
  for (bool trim_free : {true, false}) {
    const std::vector<GzPoint> curve =
        computeGzCurve(box, kRho * kL * kB * kT, Vector3(0, 0, kKG), heels, kRho, kG, trim_free);
    for (const GzPoint& p : curve) {
      EXPECT_NEAR(p.GZ, referenceGz(p.heel), 1e-4) << radToDeg(p.heel);
    }
  }
}

TEST(ImoCriteria, SyntheticCurveAreasAndChecks) {
  // GZ = a sin(2 phi): area to phi is a (1 - cos 2 phi) / 2, maximum at 45 deg
  const double a = 0.5;
  std::vector<GzPoint> curve;
  for (int i = 0; i <= 900; ++i) {
    GzPoint p;
    p.heel = degToRad(0.1 * i);
    p.GZ = a * std::sin(2 * p.heel);
    curve.push_back(p);
  }
  const auto area = [&](double deg) { return a * (1 - std::cos(2 * degToRad(deg))) / 2; };
  const std::vector<StabilityCriterion> c = evaluateImoIntactStability(curve, 1.0);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_NEAR(c[0].value, area(30), 1e-6);
  EXPECT_NEAR(c[1].value, area(40), 1e-6);
  EXPECT_NEAR(c[2].value, area(40) - area(30), 1e-6);
  EXPECT_NEAR(c[3].value, a, 1e-6);
  EXPECT_NEAR(c[4].value, 45.0, 1e-9);
  EXPECT_EQ(c[5].value, 1.0);
  for (const auto& criterion : c) EXPECT_TRUE(criterion.pass) << criterion.name;
  // a tenth of the lever fails the area and GZ criteria, not the angle
  for (GzPoint& p : curve) p.GZ *= 0.1;
  const std::vector<StabilityCriterion> weak = evaluateImoIntactStability(curve, 0.1);
  EXPECT_FALSE(weak[0].pass);
  EXPECT_FALSE(weak[3].pass);
  EXPECT_TRUE(weak[4].pass);
  EXPECT_FALSE(weak[5].pass);
  EXPECT_THROW(evaluateImoIntactStability({curve[0], curve[10]}, 1.0), std::invalid_argument);
}

TEST(ImoCriteria, BoxBargeFromItsGzCurve) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  std::vector<double> heels;
  for (double deg = 0; deg <= 60.0; deg += 1.0) heels.push_back(degToRad(deg));
  const std::vector<GzPoint> curve =
      computeGzCurve(box, kRho * kL * kB * kT, Vector3(0, 0, kKG), heels, kRho, kG);
  const std::vector<StabilityCriterion> c = evaluateImoIntactStability(curve, 3.1667);
  // a property check: the box with GM 3.17 m and 5 m freeboard passes every criterion, and
  // its area to 30 deg is at least that of the initial slope GM phi^2 / 2 (GZ lies above it
  // while wall-sided, BM tan^2 / 2 > 0)
  EXPECT_GT(curve.size(), 40u);
  for (const auto& criterion : c) EXPECT_TRUE(criterion.pass) << criterion.name << criterion.value;
  const double phi30 = degToRad(30.0);
  EXPECT_GT(c[0].value, 0.5 * (3.1667 - 0.1) * phi30 * phi30);
}

}  // namespace
}  // namespace shipmotion
