// ctest-labels: analytic
#include "src/hydrostatics/hydrostatics.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "src/geometry/hull_mesh.h"

namespace shipmotion {
namespace {

// box barge of PHYSICS.md section 4
constexpr double kL = 100.0, kB = 20.0, kD = 10.0, kT = 5.0;

void expectRelNear(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::max(1.0, std::abs(expected))) << what;
}

HullPose poseFrom(double roll, double pitch, double yaw, const Vector3& p_WBo) {
  HullPose pose;
  pose.R_WB =
      (Eigen::AngleAxisd(yaw, Vector3::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3::UnitY()) *
       Eigen::AngleAxisd(roll, Vector3::UnitX()))
          .toRotationMatrix();
  pose.p_WBo = p_WBo;
  return pose;
}

// independent 2-D reference: the rectangle [u0, u1] x [0, depth] of a prismatic section,
// clipped by the half-plane su u + cz z + h <= 0 (the water in section coordinates).
struct Section {
  double area = 0.0;
  double u_c = 0.0, z_c = 0.0;  // centroid
  double perimeter_wet = 0.0;   // boundary below the water, waterline excluded
  double waterline = 0.0;       // length of the waterline chord
};

Section clipRectangle(double u0, double u1, double depth, double su, double cz, double h) {
  const std::vector<std::array<double, 2>> rect = {{u0, 0}, {u1, 0}, {u1, depth}, {u0, depth}};
  const auto level = [&](const std::array<double, 2>& p) { return su * p[0] + cz * p[1] + h; };
  std::vector<std::array<double, 2>> poly;
  std::vector<bool> on_line;  // vertex created on the waterline
  for (size_t i = 0; i < rect.size(); ++i) {
    const auto& a = rect[i];
    const auto& b = rect[(i + 1) % rect.size()];
    const double la = level(a), lb = level(b);
    if (la <= 0) {
      poly.push_back(a);
      on_line.push_back(la == 0);
    }
    if ((la < 0 && lb > 0) || (la > 0 && lb < 0)) {
      const double t = la / (la - lb);
      poly.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
      on_line.push_back(true);
    }
  }
  Section s;
  double a2 = 0, cu = 0, cz2 = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    const double cross = p[0] * q[1] - q[0] * p[1];
    a2 += cross;
    cu += (p[0] + q[0]) * cross;
    cz2 += (p[1] + q[1]) * cross;
    const double len = std::hypot(q[0] - p[0], q[1] - p[1]);
    if (on_line[i] && on_line[(i + 1) % poly.size()]) {
      s.waterline += len;
    } else {
      s.perimeter_wet += len;
    }
  }
  s.area = 0.5 * a2;
  if (s.area > 0) {
    s.u_c = cu / (3 * a2);
    s.z_c = cz2 / (3 * a2);
  }
  return s;
}

TEST(Hydrostatics, UprightBoxMatchesClosedForms) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  const SubmergedProperties sub = computeSubmerged(box, poseFrom(0, 0, 0, {0, 0, -kT}));
  const double rel = 1e-9;
  expectRelNear(sub.volume, kL * kB * kT, rel, "V = L B T");
  expectRelNear(sub.p_WC.x(), 0.0, rel, "x_C");
  expectRelNear(sub.p_WC.y(), 0.0, rel, "y_C");
  // KB = T/2, so z_C = -T/2 in W
  expectRelNear(sub.p_WC.z(), -kT / 2, rel, "z_C");
  expectRelNear(sub.waterplane_area, kL * kB, rel, "A_wp = L B");
  expectRelNear(sub.p_WF.x(), 0.0, rel, "x_F");
  expectRelNear(sub.p_WF.y(), 0.0, rel, "y_F");
  expectRelNear(sub.waterplane_Ixx, kB * kB * kB * kL / 12, rel, "I_T = B^3 L / 12");
  expectRelNear(sub.waterplane_Iyy, kL * kL * kL * kB / 12, rel, "I_L = L^3 B / 12");
  expectRelNear(sub.waterplane_Ixy, 0.0, rel, "I_xy");
  expectRelNear(sub.wetted_area, kL * kB + 2 * kT * (kL + kB), rel, "S = L B + 2 T (L + B)");
  // BM_T = I_T / V = B^2 / (12 T)
  expectRelNear(sub.waterplane_Ixx / sub.volume, kB * kB / (12 * kT), rel, "BM_T");
}

TEST(Hydrostatics, SubdividedBoxGivesTheSameExactValues) {
  const HullMesh box = makeBoxHull(kL, kB, kD, 4);
  const SubmergedProperties sub = computeSubmerged(box, poseFrom(0, 0, 0, {0, 0, -kT}));
  expectRelNear(sub.volume, kL * kB * kT, 1e-9, "V");
  expectRelNear(sub.waterplane_Ixx, kB * kB * kB * kL / 12, 1e-9, "I_T");
  expectRelNear(sub.wetted_area, kL * kB + 2 * kT * (kL + kB), 1e-9, "S");
}

// heel phi about x_B, heave h: the box is a prism along x with the section clipped by
// z_W = sin(phi) y + cos(phi) z + h <= 0
void checkHeeledBox(double phi, double h) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  const HullPose pose = poseFrom(phi, 0, 0, {0, 0, h});
  const SubmergedProperties sub = computeSubmerged(box, pose);
  const Section s = clipRectangle(-kB / 2, kB / 2, kD, std::sin(phi), std::cos(phi), h);
  const double rel = 1e-9;
  expectRelNear(sub.volume, kL * s.area, rel, "V = L A_section");
  const Vector3 p_WC_expected = pose.R_WB * Vector3(0, s.u_c, s.z_c) + pose.p_WBo;
  expectRelNear(sub.p_WC.y(), p_WC_expected.y(), rel, "y_C");
  expectRelNear(sub.p_WC.z(), p_WC_expected.z(), rel, "z_C");
  expectRelNear(sub.p_WC.x(), 0.0, rel, "x_C");
  // waterline chord is horizontal in W, across y_W
  const double w = s.waterline;
  expectRelNear(sub.waterplane_area, kL * w, rel, "A_wp = L w");
  expectRelNear(sub.waterplane_Ixx, kL * w * w * w / 12, rel, "I_T = L w^3 / 12");
  expectRelNear(sub.waterplane_Iyy, kL * kL * kL * w / 12, rel, "I_L = L^3 w / 12");
  expectRelNear(sub.wetted_area, kL * s.perimeter_wet + 2 * s.area, rel, "S");
}

TEST(Hydrostatics, HeeledBoxMatchesSectionClipping) {
  for (double phi_deg : {3.0, 10.0, 25.0, 40.0, 60.0, 89.0, -15.0, 120.0}) {
    SCOPED_TRACE(phi_deg);
    checkHeeledBox(degToRad(phi_deg), -kT * std::cos(degToRad(phi_deg)));
    checkHeeledBox(degToRad(phi_deg), -1.0);
    checkHeeledBox(degToRad(phi_deg), -8.0);
  }
}

TEST(Hydrostatics, TrimmedBoxMatchesSectionClipping) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  for (double theta_deg : {0.5, 2.0, 8.0, -5.0}) {
    SCOPED_TRACE(theta_deg);
    const double theta = degToRad(theta_deg);
    const double h = -kT;
    const HullPose pose = poseFrom(0, theta, 0, {0, 0, h});
    const SubmergedProperties sub = computeSubmerged(box, pose);
    // Ry(theta): z_W = -sin(theta) x + cos(theta) z + h
    const Section s = clipRectangle(-kL / 2, kL / 2, kD, -std::sin(theta), std::cos(theta), h);
    const Vector3 p_WC_expected = pose.R_WB * Vector3(s.u_c, 0, s.z_c) + pose.p_WBo;
    expectRelNear(sub.volume, kB * s.area, 1e-9, "V = B A_profile");
    expectRelNear(sub.p_WC.x(), p_WC_expected.x(), 1e-9, "x_C");
    expectRelNear(sub.p_WC.z(), p_WC_expected.z(), 1e-9, "z_C");
    const double w = s.waterline;
    expectRelNear(sub.waterplane_area, kB * w, 1e-9, "A_wp");
    expectRelNear(sub.waterplane_Iyy, kB * w * w * w / 12, 1e-9, "I_L = B w^3 / 12");
    expectRelNear(sub.waterplane_Ixx, kB * kB * kB * w / 12, 1e-9, "I_T = B^3 w / 12");
  }
}

TEST(Hydrostatics, OutOfWaterIsZero) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  for (const HullPose& pose : {poseFrom(0, 0, 0, {0, 0, 0}), poseFrom(0.3, 0.1, 1.0, {5, -3, 60}),
                               poseFrom(0, 0, 0, {0, 0, 1e-3})}) {
    const SubmergedProperties sub = computeSubmerged(box, pose);
    EXPECT_EQ(sub.volume, 0.0);
    EXPECT_EQ(sub.waterplane_area, 0.0);
    EXPECT_EQ(sub.wetted_area, 0.0);
    EXPECT_EQ(sub.p_WC, Vector3::Zero());
  }
}

TEST(Hydrostatics, FullySubmergedGivesTotalVolumeAndCentroid) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  const HullPose pose = poseFrom(0.4, -0.2, 0.7, {3, 4, -200});
  const SubmergedProperties sub = computeSubmerged(box, pose);
  const Vector3 p_WCentroid = pose.R_WB * Vector3(0, 0, kD / 2) + pose.p_WBo;
  expectRelNear(sub.volume, kL * kB * kD, 1e-9, "V_total");
  EXPECT_NEAR((sub.p_WC - p_WCentroid).norm(), 0.0, 1e-9 * 200);
  EXPECT_NEAR(sub.waterplane_area, 0.0, 1e-9 * kL * kB);
  expectRelNear(sub.wetted_area, 2 * (kL * kB + kL * kD + kB * kD), 1e-9, "S_total");
}

TEST(Hydrostatics, RandomPosesSplitTheHullExactly) {
  // the part above the water is the part below for the world turned over (z_W -> -z_W,
  // a half turn about x_W): the two volumes add up to the hull's, the moments to its centroid
  const HullMesh box = makeBoxHull(kL, kB, kD, 2);
  const double V_total = kL * kB * kD;
  const Matrix3 R_flip = Eigen::AngleAxisd(kPi, Vector3::UnitX()).toRotationMatrix();
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> offset(-60.0, 60.0);
  for (int trial = 0; trial < 200; ++trial) {
    const HullPose pose =
        poseFrom(angle(rng), 0.5 * angle(rng), angle(rng), {offset(rng), offset(rng), offset(rng)});
    HullPose flipped;
    flipped.R_WB = R_flip * pose.R_WB;
    flipped.p_WBo = R_flip * pose.p_WBo;
    const SubmergedProperties below = computeSubmerged(box, pose);
    const SubmergedProperties above = computeSubmerged(box, flipped);
    EXPECT_GE(below.volume, 0.0);
    EXPECT_LE(below.volume, V_total * (1 + 1e-12));
    EXPECT_NEAR(below.volume + above.volume, V_total, 1e-9 * V_total);
    const Vector3 first_moment = below.volume * below.p_WC + above.volume * (R_flip * above.p_WC);
    const Vector3 p_WCentroid = pose.R_WB * Vector3(0, 0, kD / 2) + pose.p_WBo;
    EXPECT_NEAR((first_moment - V_total * p_WCentroid).norm(), 0.0, 1e-9 * V_total * 100);
    // both sides see the same waterplane section
    EXPECT_NEAR(below.waterplane_area, above.waterplane_area, 1e-9 * kL * kB);
    EXPECT_NEAR(below.wetted_area + above.wetted_area, 2 * (kL * kB + kL * kD + kB * kD),
                1e-9 * kL * kB);
  }
}

TEST(Hydrostatics, YawDoesNotChangeVolumeOrWaterplaneInertiaSum) {
  const HullMesh box = makeBoxHull(kL, kB, kD);
  const SubmergedProperties upright = computeSubmerged(box, poseFrom(0, 0, 0, {0, 0, -kT}));
  const SubmergedProperties yawed = computeSubmerged(box, poseFrom(0, 0, 0.6, {7, -2, -kT}));
  expectRelNear(yawed.volume, upright.volume, 1e-9, "V");
  // the polar moment about F is invariant under rotation about z
  expectRelNear(yawed.waterplane_Ixx + yawed.waterplane_Iyy,
                upright.waterplane_Ixx + upright.waterplane_Iyy, 1e-9, "I_p");
  expectRelNear(yawed.p_WF.x(), 7.0, 1e-9, "x_F");
}

TEST(Hydrostatics, SubmergedVolumeIsComputeSubmergedBitForBit) {
  // the loads' lighter pass must give the very numbers of the full one, on a box and a
  // Wigley hull at random heel, trim, yaw and draft (waterlines across every triangle type)
  const HullMesh box = makeBoxHull(kL, kB, kD, 3);
  const HullMesh wigley = makeWigleyHull(100, 10, 6.25, 10, 32, 8);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-0.3, 0.3), draft(1.0, 9.0);
  for (const HullMesh* mesh : {&box, &wigley}) {
    for (int i = 0; i < 50; ++i) {
      const HullPose pose =
          poseFrom(angle(rng), angle(rng), 5.0 * angle(rng), {3, -2, -draft(rng)});
      const SubmergedProperties full = computeSubmerged(*mesh, pose);
      const SubmergedVolume light = computeSubmergedVolume(*mesh, pose);
      ASSERT_GT(full.volume, 0.0);
      EXPECT_EQ(light.volume, full.volume);
      EXPECT_EQ(light.p_WC, full.p_WC);
      EXPECT_EQ(light.wetted_area, full.wetted_area);
    }
  }
}

TEST(Hydrostatics, WigleyDisplacementConvergesAtSecondOrder) {
  // V = 4 L B T / 9 (PHYSICS.md section 4) at the design draft
  const double L = 100, B = 10, T = 6.25, D = 10;
  const double V_exact = 4 * L * B * T / 9;
  std::vector<double> errors;
  for (int n : {16, 32, 64, 128}) {
    const HullMesh wigley = makeWigleyHull(L, B, T, D, n, n / 4);
    const SubmergedProperties sub = computeSubmerged(wigley, poseFrom(0, 0, 0, {0, 0, -T}));
    errors.push_back(std::abs(sub.volume - V_exact) / V_exact);
    // the waterline is a mesh line, so the waterplane is the polygon of the waterline
    // points; its area converges to (2/3) L B
    EXPECT_NEAR(sub.waterplane_area, 2.0 / 3.0 * L * B, 0.02 * L * B);
    EXPECT_NEAR(sub.p_WC.x(), 0.0, 1e-9 * L);
    EXPECT_NEAR(sub.p_WC.y(), 0.0, 1e-9 * L);
  }
  for (size_t k = 0; k + 1 < errors.size(); ++k) {
    const double order = std::log2(errors[k] / errors[k + 1]);
    EXPECT_NEAR(order, 2.0, 0.15) << "refinement " << k << " errors " << errors[k] << " -> "
                                  << errors[k + 1];
  }
  EXPECT_LT(errors.back(), 1e-3);
}

}  // namespace
}  // namespace shipmotion
