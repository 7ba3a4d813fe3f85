// The Froude-Krylov load's fast sum over the components of a long-crested sea (every term
// travelling the same way d, a unit horizontal vector): on a flat triangle the exponent of
// component j is f_j = k_j zeta + i phi_j with zeta = z + i (d . p) one complex linear function
// for all components, so the closed form of the divided differences e[f0, f1, f2] and
// e[f_i, f0, f1, f2] (froude_krylov_integrals.cpp) factors into the triangle's geometry times
// sums over the components at its vertices. With X1 = zeta_1 - zeta_0, X2 = zeta_2 - zeta_0,
//   r01 = -1/X1, r02 = -1/X2, r12 = 1/(X1 - X2), P0 = r01 r02, P1 = r01 r12, P2 = r02 r12,
//   A_v = sum_j (w_j / k_j^2) E_vj,  B_v = sum_j (w_j / k_j^3) E_vj   (E_vj = e^(f_j) at v):
//   sum_j w_j e[f0, f1, f2]     = P0 A0 - P1 A1 + P2 A2
//   sum_j w_j e[f0, f0, f1, f2] = P0 A0 - P0 (r01 + r02) B0 + P1 r01 B1 - P2 r02 B2
//   sum_j w_j e[f1, f0, f1, f2] = P0 r01 B0 - P1 A1 - P1 (r01 - r12) B1 - P2 r12 B2
//   sum_j w_j e[f2, f0, f1, f2] = P0 r02 B0 - P1 r12 B1 + P2 A2 + P2 (r02 + r12) B2
// (finite depth: the same for the image exponentials with X = -conj(X)). The closed form
// loses digits like eps / (k_j |X|_min)^3; component j is summed this way on a triangle when
// that loss, times its share |w_j| / sum |w|, stays below kClosedTolerance:
//   k_j |X|_min >= max(cbrt(eps / kClosedTolerance |w_j| / sum |w|), kClosedMin).
// Sorted by beta_j = that bound / k_j, the components summed in closed form on a triangle
// are a prefix (beta_j <= |X|_min). The fast path works on the sea in that order
// (ClosedOrder::sea): per point the exponentials and the totals A_v, B_v over all components
// come from one branch-free loop over the components that the compiler vectorises
// (calcPointFast: structure of arrays, in-line sincos and exp); a triangle whose prefix is all
// components (every triangle of the Wigley hull in its design sea) uses the totals, any other
// sums its vertices' prefix from the stored exponentials, and its remaining components go
// through the per-component divided differences (addTriangleTerms), as in the reference.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "forces/froude_krylov_integrals.h"

namespace shipmotion::froude_krylov {

// the components of the sea in closed-form order, for one evaluation
struct ClosedOrder {
  static constexpr size_t kLanes = 2;  // SSE2 doubles; `padded` a multiple: no loop epilogue
  bool long_crested = false;
  double dx = 0.0, dy = 0.0;  // the common direction of travel d
  std::vector<double> beta;   // m, sorted; infinite: never in closed form
  std::vector<int> index;     // 0 .. N-1: the components of `sea`, for addTriangleTerms
  std::vector<Term> terms;    // the sea's terms by increasing beta
  SeaTerms sea;               // over `terms`: the sea every sum of the fast path uses
  // the sorted terms as structure of arrays, padded with zero terms (k = a = 0) to `padded`, a
  // multiple of kLanes: wave numbers (rad/m), phases (rad), amplitudes (m), w / k^2 (m^3),
  // w / k^3 (m^4), e^(-2 k h) (finite depth; 0 deep)
  size_t padded = 0;
  std::vector<double> kx, ky, k, phase, amplitude, c2, c3, image;
  double kx_max = 0.0, ky_max = 0.0, k_max = 0.0, phase_max = 0.0;  // of |kx|, |ky|, k, |phase|

  ClosedOrder() = default;
  ClosedOrder(const ClosedOrder&) = delete;  // `sea` points into `terms`
  ClosedOrder& operator=(const ClosedOrder&) = delete;

  // sorts the terms of `unsorted` (a snapshot's) into this order
  void reset(const SeaTerms& unsorted);
  size_t size() const { return terms.size(); }
};

// the sums over all components at a point: A, B (and A2, B2 of the image exponentials)
struct PointSums {
  Complex A, B, A2, B2;
};

// the exponentials E[n] = e^(k z + i theta_n) (and E2[n], finite depth) of the sorted sea at
// q (W) into E, E2 (closed.padded values each; E2 unused when deep), their sums A, B into
// sums; returns zeta at q. Within a few ulp of calcPointExp; bit-identical run to run.
double calcPointFast(const ClosedOrder& closed, const Vector3& q, Complex* E, Complex* E2,
                     PointSums& sums);

// zeta of a long-crested sea as a function of u = d . p alone, from Taylor series about the
// centres of segments of length h = 1 / k_max (k_max |u - u_c| <= 1/2): degree 13, truncation
// below 1e-15 sum |a_j|. A segment's coefficients are computed on first use (one sincos per
// component), c_m = sum_j a_j k_j^m cos(theta_j(u_c) + m pi / 2) / m!, then each point costs
// one polynomial evaluation instead of one cosine per component.
class ElevationTable : public ElevationSource {
 public:
  // u_min, u_max (m): the range of d . p where points are expected (others: direct sum)
  void reset(const SeaTerms& sea, const ClosedOrder& closed, double u_min, double u_max);
  double calcElevation(double x, double y) const override;
  // from the segments' series: |zeta - c_0| <= sum_(m >= 1) |c_m| (h / 2)^m on a segment
  bool calcRange(const double x[4], const double y[4], double& lo, double& hi) const override;

 private:
  static constexpr int kDegree = 13;
  // the coefficients of the segment, computed on first use
  const double* segmentCoefficients(size_t segment) const;
  const SeaTerms* sea_ = nullptr;
  double dx_ = 0.0, dy_ = 0.0, u0_ = 0.0, h_ = 0.0;
  mutable std::vector<double> coefficients_;  // kDegree + 1 per segment
  mutable std::vector<double> range_;         // per segment: c_0 -+ (sum |c_m| (h/2)^m + margin)
  mutable std::vector<char> ready_;
  mutable std::vector<double> phase_, sine_, cosine_;  // segmentCoefficients' scratch, per term
};

// sin and cos of x (rad) within 2 ulp for |x| < 1e5 (Cody-Waite reduction by pi/2 and
// fdlibm's kernel polynomials, deterministic, no library call), std::sin/std::cos beyond.
void calcSinCos(double x, double& sn, double& cs);
// calcSinCos of x[0 .. n-1], the same values: in one vectorised loop when every |x| < 1e5
void calcSinCosArray(const double* x, size_t n, double* sn, double* cs);

// the branch-free kernels of calcPointFast, in line so that its loop vectorises:
// sin and cos of x for |x| < 1e5 as calcSinCos (garbage beyond: the caller checks), the
// quadrant applied by multiplying with cos and sin of m pi / 2, m = n mod 4 in {-2 .. 2},
// which small-integer expressions give exactly: cos = 1 - |m|, sin = m (2 - |m|).
inline void calcSinCosKernel(double x, double& sn, double& cs) {
  // x = n pi/2 + r, |r| <= pi/4: pi/2 = pio2_1 + pio2_1t, pio2_1 of 33 bits (n pio2_1 exact)
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2_1 = 1.57079632673412561417e+00, kPio2_1t = 6.07710050650619224932e-11;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  const double n = (x * kTwoOverPi + kRound) - kRound;
  const double r = (x - n * kPio2_1) - n * kPio2_1t;
  const double z = r * r;
  // fdlibm k_sin.c, k_cos.c
  const double s =
      r + r * z *
              (-1.66666666666666324348e-01 +
               z * (8.33333333332248946124e-03 +
                    z * (-1.98412698298579493134e-04 +
                         z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 +
                                                                z * 1.58969099521155010221e-10)))));
  const double c =
      1.0 - 0.5 * z +
      z * z *
          (4.16666666666666019037e-02 +
           z * (-1.38888888888741095749e-03 +
                z * (2.48015872894767294178e-05 +
                     z * (-2.75573143513906633035e-07 +
                          z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const double m = n - 4.0 * ((0.25 * n + kRound) - kRound);  // exact: |n| < 2^52
  const double a = std::fabs(m);
  const double cq = 1.0 - a, sq = m * (2.0 - a);  // 0, +-1 exactly
  sn = s * cq + c * sq;
  cs = c * cq - s * sq;
}

// e^x within 2 ulp for |x| <= 708 (garbage beyond: the caller checks): x = n ln 2 + r, |r| <= ln 2
// / 2, e^r by its Taylor polynomial of degree 13 (remainder below 1e-17), 2^n from the exponent
// bits.
inline double calcExpKernel(double x) {
  constexpr double kLog2e = 1.44269504088896338700e+00;
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kRound = 6755399441055744.0;
  constexpr std::uint64_t kRoundBits = 0x4338000000000000ULL;  // the bits of kRound
  const double t = x * kLog2e + kRound;                        // kRound + n, n in the low bits
  const double n = t - kRound;
  const double r = (x - n * kLn2Hi) - n * kLn2Lo;  // n kLn2Hi exact (kLn2Hi of 32 bits)
  double p = 1.0 / 6227020800.0;                   // 1 / 13!
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  std::uint64_t bits;
  std::memcpy(&bits, &t, sizeof bits);
  bits = (bits - kRoundBits + 1023) << 52;  // 2^n, n in [-1022, 1022]
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

// as calcPointExp (froude_krylov_integrals.h), with calcSinCos.
double calcPointExpFast(const SeaTerms& sea, const Vector3& q, Complex* E, Complex* E2);

// how many of closed.sea's components (a prefix) the triangle q (W) sums in closed form
size_t countClosedComponents(const ClosedOrder& closed, const Vector3 q[3]);

// as sumTriangle (froude_krylov_integrals.h) for closed.sea, the closed-form components from
// the vertices' sums (sums[i], from calcPointFast) or, for a shorter prefix, from their
// exponentials; the others per component. n_closed = countClosedComponents(closed, q).
DynamicHeadIntegral sumTriangleFast(const ClosedOrder& closed, const Vector3 q[3],
                                    const Complex* const E[3], const Complex* const E2[3],
                                    const PointSums* const sums[3], size_t n_closed);

}  // namespace shipmotion::froude_krylov
