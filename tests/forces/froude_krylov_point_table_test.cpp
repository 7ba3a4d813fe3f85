// ctest-labels: unit
// The Taylor-series table of the fast path's per-point sums (forces/froude_krylov_point_table.h)
// against the direct sums over the components with the library's exp, cos and sin:
//   A = sum_j (w_j / k_j^2) e^(k_j z) e^(i theta_j),  B = sum_j (w_j / k_j^3) e^(k_j z) e^(i
//   theta_j)
// (and A2, B2 with e^(-2 k_j h) e^(-k_j z) at finite depth), at points spread over the table's
// cells, their corners included. The table's truncation is below 2.5e-17 of each component
// and its rounding a few ulp, so both sums agree within 1e-14 of sum_j |c_j| e^(+-k_j z)
// (the scale of their rounding: the direct sum's own is about 1e-16 of it); a sea of short
// waves alone (k_j r near 1 for all) puts the truncation at its largest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "forces/froude_krylov_point_table.h"

namespace shipmotion::froude_krylov {
namespace {

struct DirectSums {
  PointSums sums;
  double scale_A = 0.0, scale_B = 0.0, scale_A2 = 0.0, scale_B2 = 0.0;  // sums of |terms|
};

DirectSums sumDirectly(const ClosedOrder& closed, const Vector3& q) {
  DirectSums out;
  for (size_t n = 0; n < closed.size(); ++n) {
    const Term& c = closed.terms[n];
    const double theta = c.kx * q.x() + c.ky * q.y() + c.phase;
    const std::complex<double> rotation(std::cos(theta), std::sin(theta));
    const double w = closed.sea.weight[n];
    const double e = std::exp(c.k * q.z()), e2 = closed.sea.image[n] * std::exp(-c.k * q.z());
    out.sums.A += w / (c.k * c.k) * e * rotation;
    out.sums.B += w / (c.k * c.k * c.k) * e * rotation;
    out.sums.A2 += w / (c.k * c.k) * e2 * rotation;
    out.sums.B2 += w / (c.k * c.k * c.k) * e2 * rotation;
    out.scale_A += std::fabs(w) / (c.k * c.k) * e;
    out.scale_B += std::fabs(w) / (c.k * c.k * c.k) * e;
    out.scale_A2 += std::fabs(w) / (c.k * c.k) * e2;
    out.scale_B2 += std::fabs(w) / (c.k * c.k * c.k) * e2;
  }
  return out;
}

std::shared_ptr<WaveField> jonswap(double heading, double depth, double omega_min_factor = 0.5) {
  IrregularSea sea;
  sea.Hs = 3.0;
  sea.Tp = 10.0;
  sea.components = 100;
  sea.heading = heading;
  sea.omega_min_factor = omega_min_factor;
  return std::make_shared<WaveField>(makeIrregularWaveField(sea, depth));
}

struct Case {
  std::string name;
  std::shared_ptr<WaveField> field;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

class PointSumTableTest : public ::testing::TestWithParam<Case> {};

TEST_P(PointSumTableTest, MatchesTheDirectSums) {
  const WaveSnapshot snapshot(*GetParam().field, 41.7);
  const SeaTerms unsorted(snapshot);
  ClosedOrder closed;
  closed.reset(unsorted);
  ASSERT_TRUE(closed.long_crested);
  // a hull of 100 m by 8 m draft, moved off the origin
  const double z_min = -8.0, u_lo = -60.0, u_hi = 45.0;
  PointSumTable table;
  ASSERT_TRUE(table.reset(closed, z_min, u_lo, u_hi, 2000));
  const bool deep = closed.sea.deep;
  double worst = 0.0;
  int checked = 0;
  // u along d and an offset across it (the sums depend on u alone), z down to z_min
  const double dx = closed.dx, dy = closed.dy;
  for (int i = 0; i <= 70; ++i) {
    for (int j = 0; j <= 16; ++j) {
      const double u = u_lo + (u_hi - u_lo) * i / 70.0, z = z_min * j / 16.0;
      const double across = 3.0 * std::sin(0.7 * i + j);
      const Vector3 q(u * dx - across * dy, u * dy + across * dx, z);
      PointSums sums;
      ASSERT_TRUE(table.calcSums(q, sums)) << "u " << u << " z " << z;
      const DirectSums direct = sumDirectly(closed, q);
      worst = std::max(worst, std::abs(sums.A - direct.sums.A) / direct.scale_A);
      worst = std::max(worst, std::abs(sums.B - direct.sums.B) / direct.scale_B);
      if (!deep) {
        worst = std::max(worst, std::abs(sums.A2 - direct.sums.A2) / direct.scale_A2);
        worst = std::max(worst, std::abs(sums.B2 - direct.sums.B2) / direct.scale_B2);
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 71 * 17);
  EXPECT_LE(worst, 1e-14);
}

// the triangle sums from the polynomials against the reference's per-component divided
// differences (addTriangleTerms, from the library's exp, cos and sin): slivers cut at z = 0,
// where the closed form would cancel, a tiny triangle and an ordinary one, along the whole
// hull. Both are accurate to about 1e-13 of sum_j |w_j| e^(k_j z_max) (the reference's
// recursion divides by sides >= 0.1 / k; the polynomial's truncation is below 5e-13 of each
// component's third divided difference): 1e-12 of that scale.
TEST_P(PointSumTableTest, TriangleSumsMatchThePerComponentIntegrals) {
  const WaveSnapshot snapshot(*GetParam().field, 41.7);
  ClosedOrder closed;
  closed.reset(SeaTerms(snapshot));
  PointSumTable table;
  ASSERT_TRUE(table.reset(closed, -8.0, -60.0, 45.0, 2000));
  const double dx = closed.dx, dy = closed.dy;
  const size_t N = closed.size();
  // (u, z) of the vertices, relative to u0
  const double shapes[][3][2] = {
      {{0.0, 0.0}, {2.0, 0.0}, {1.0, -0.002}},         // a sliver below the cut
      {{0.0, 0.0}, {0.003, 0.0}, {1.5, -0.4}},         // a 3 mm side on z = 0
      {{0.0, -1e-4}, {1.2, 0.0}, {0.0, 0.0}},          // a vertex just below z = 0
      {{0.0, -3.0}, {0.004, -3.002}, {0.001, -3.01}},  // a tiny one, deep
      {{0.0, -1.0}, {2.0, -1.2}, {0.5, -2.0}},         // an ordinary panel
  };
  int checked = 0;
  for (double u0 = -58.0; u0 < 42.0; u0 += 7.3) {
    for (const auto& shape : shapes) {
      Vector3 q[3];
      const double across = 2.0 * std::sin(u0);
      for (int i = 0; i < 3; ++i) {
        const double u = u0 + shape[i][0];
        q[i] = Vector3(u * dx - across * dy, u * dy + across * dx, shape[i][1]);
      }
      double s0 = 0.0, s[3] = {0.0, 0.0, 0.0};
      ASSERT_TRUE(table.calcTriangleSums(q, s0, s)) << "u0 " << u0;
      std::vector<Complex> E(3 * N), E2(3 * N);
      double scale = 0.0;
      for (int i = 0; i < 3; ++i) calcPointExp(closed.sea, q[i], &E[i * N], &E2[i * N]);
      for (size_t n = 0; n < N; ++n) {
        const double z_max = std::max({q[0].z(), q[1].z(), q[2].z()});
        const double e = std::exp(closed.k[n] * z_max);
        scale += std::fabs(closed.sea.weight[n]) * (e + closed.sea.image[n] / e);
      }
      const Complex* Ev[3] = {&E[0], &E[N], &E[2 * N]};
      const Complex* E2v[3] = {&E2[0], &E2[N], &E2[2 * N]};
      double r0 = 0.0, r[3] = {0.0, 0.0, 0.0};
      addTriangleTerms(closed.sea, q, Ev, E2v, closed.index.data(), N, r0, r);
      EXPECT_NEAR(s0, r0, 1e-12 * scale) << "u0 " << u0 << " shape " << shape[1][0];
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s[i], r[i], 1e-12 * scale) << "u0 " << u0 << " vertex " << i;
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 14 * 5);
  // a panel wider than the table's reach: summed per component by the caller
  const Vector3 wide[3] = {Vector3(0, 0, -1), Vector3(8 * dx, 8 * dy, -1), Vector3(0, 0, -7)};
  double s0 = 0.0, s[3];
  EXPECT_FALSE(table.calcTriangleSums(wide, s0, s));
}

INSTANTIATE_TEST_SUITE_P(
    Seas, PointSumTableTest,
    ::testing::Values(Case{"HeadSeasDeep", jonswap(degToRad(150.0), kDeepWater)},
                      Case{"BeamSeasDepth30", jonswap(kPi / 2, 30.0)},
                      Case{"FollowingSeasDepth12", jonswap(degToRad(-20.0), 12.0)},
                      // every component near k_max (k r near 1): the truncation at its largest,
                      // not hidden behind the long waves' large w / k^2
                      Case{"NarrowBandShortWaves", jonswap(degToRad(150.0), kDeepWater, 2.8)}),
    [](const ::testing::TestParamInfo<Case>& instance) { return instance.param.name; });

TEST(PointSumTable, RefusesPointsOutsideIt) {
  const WaveSnapshot snapshot(*jonswap(kPi, kDeepWater), 3.0);
  ClosedOrder closed;
  closed.reset(SeaTerms(snapshot));
  PointSumTable table;
  ASSERT_TRUE(table.reset(closed, -6.0, -50.0, 50.0, 2000));
  PointSums sums;
  const double dx = closed.dx, dy = closed.dy;
  EXPECT_FALSE(table.calcSums(Vector3(0.0, 0.0, 1.0), sums));    // above z = 0
  EXPECT_FALSE(table.calcSums(Vector3(0.0, 0.0, -20.0), sums));  // below the last row
  EXPECT_FALSE(table.calcSums(Vector3(-80.0 * dx, -80.0 * dy, -1.0), sums));
  EXPECT_FALSE(table.calcSums(Vector3(80.0 * dx, 80.0 * dy, -1.0), sums));
  EXPECT_TRUE(table.calcSums(Vector3(0.0, 0.0, 0.0), sums));
}

TEST(PointSumTable, IsUsedOnlyWhenItPaysAndTheSeaIsLongCrested) {
  PointSumTable table;
  {  // one component: the direct sum is cheaper than a polynomial per point
    RegularWave wave;
    wave.amplitude = 1.0;
    wave.period = 8.0;
    const WaveField field = makeRegularWaveField(wave);
    const WaveSnapshot snapshot(field, 3.0);
    ClosedOrder closed;
    closed.reset(SeaTerms(snapshot));
    EXPECT_FALSE(table.reset(closed, -6.0, -50.0, 50.0, 2000));
  }
  const WaveSnapshot snapshot(*jonswap(kPi, kDeepWater), 3.0);
  ClosedOrder closed;
  closed.reset(SeaTerms(snapshot));
  EXPECT_TRUE(table.reset(closed, -6.0, -50.0, 50.0, 2000));
  EXPECT_FALSE(table.reset(closed, -6.0, -50.0, 50.0, 20));  // more cells than points
  {                                                          // two directions: no common Z
    const std::vector<WaveComponent> crossed = {{0.8, 0.9, 0.0, degToRad(170.0), 0.3},
                                                {0.5, 1.4, 0.0, degToRad(60.0), 1.9}};
    const WaveField field(crossed);
    const WaveSnapshot two(field, 3.0);
    ClosedOrder mixed;
    mixed.reset(SeaTerms(two));
    EXPECT_FALSE(table.reset(mixed, -6.0, -50.0, 50.0, 100000));
  }
  PointSums sums;
  EXPECT_FALSE(table.calcSums(Vector3(0.0, 0.0, -1.0), sums));  // not in use after a refusal
}

}  // namespace
}  // namespace shipmotion::froude_krylov
