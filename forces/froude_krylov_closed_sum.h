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
// are a prefix (beta_j <= |X|_min), so A_v and B_v are prefix sums per vertex, computed once
// per vertex; the remaining components of the triangle go through the per-component divided
// differences (addTriangleTerms), as in the reference.
#pragma once

#include <cstddef>
#include <vector>

#include "forces/froude_krylov_integrals.h"

namespace shipmotion::froude_krylov {

// the components of the sea in closed-form order, for one evaluation
struct ClosedOrder {
  bool long_crested = false;
  double dx = 0.0, dy = 0.0;   // the common direction of travel d
  std::vector<int> order;      // term indices by increasing beta
  std::vector<double> beta;    // m, sorted; infinite: never in closed form
  std::vector<double> c2, c3;  // w / k^2 (m^3), w / k^3 (m^4), in that order

  void reset(const SeaTerms& sea);
  size_t size() const { return order.size(); }
  // complex values per point: A, B (and A, B of the image exponentials), N + 1 each
  size_t getStride(const SeaTerms& sea) const { return (sea.deep ? 2 : 4) * (size() + 1); }
  // the prefix sums at a point from its exponentials E (and E2, finite depth) into out
  // (getStride values): A[n] = sum_(i < n) c2[i] E[order[i]], B likewise with c3.
  void calcPrefixSums(const SeaTerms& sea, const Complex* E, const Complex* E2, Complex* out) const;
};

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

 private:
  static constexpr int kDegree = 13;
  const SeaTerms* sea_ = nullptr;
  double dx_ = 0.0, dy_ = 0.0, u0_ = 0.0, h_ = 0.0;
  mutable std::vector<double> coefficients_;  // kDegree + 1 per segment
  mutable std::vector<char> ready_;
};

// sin and cos of x (rad) within 2 ulp for |x| < 1e5 (Cody-Waite reduction by pi/2 and
// fdlibm's kernel polynomials, deterministic, no library call), std::sin/std::cos beyond.
void calcSinCos(double x, double& sn, double& cs);

// as calcPointExp (froude_krylov_integrals.h), with calcSinCos.
double calcPointExpFast(const SeaTerms& sea, const Vector3& q, Complex* E, Complex* E2);

// as sumTriangle (froude_krylov_integrals.h), the closed-form components from the prefix
// sums at the three vertices (prefix[i], from calcPrefixSums), the others per component.
DynamicHeadIntegral sumTriangleFast(const SeaTerms& sea, const ClosedOrder& closed,
                                    const Vector3 q[3], const Complex* const E[3],
                                    const Complex* const E2[3], const Complex* const prefix[3]);

}  // namespace shipmotion::froude_krylov
