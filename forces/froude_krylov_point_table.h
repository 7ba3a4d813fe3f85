// The fast path's per-point sums (froude_krylov_closed_sum.h) of a long-crested sea from
// Taylor series instead of one exponential per component and point. With Z = z + i u
// (u = d . p, d the direction of travel) every component's exponential is e^(i phase_j)
// e^(k_j Z), so the sums at a point are entire functions of Z alone:
//   B(Z) = sum_j (w_j / k_j^3) e^(i phase_j) e^(k_j Z),   A(Z) = sum_j (w_j / k_j^2) ... = B'(Z)
// (finite depth: B2, A2 = B2' of the image exponentials, the same in W = -z + i u, weighted by
// e^(-2 k_j h)). The (z, u) plane is cut into square cells of half-diagonal r = 1 / k_max; on
// a cell, B is its Taylor polynomial of degree kDegree about the cell's centre Z_c,
//   B(Z_c + r t) = sum_m beta_m t^m,  beta_m = sum_j (w_j / k_j^3) e^(i phase_j) e^(k_j Z_c)
//                                                (k_j r)^m / m!,   |t| <= 1,
// and A = B' is the derivative of the same polynomial (its Taylor polynomial of degree
// kDegree - 1). Truncation, per component and relative to its value at the point (at most
// e^(k_j r) <= e times smaller than at the centre): A's below e (k_j r)^19 / 19! / (1 - 1/20)
// < 2.5e-17 for kDegree = 19, B's smaller; rounding in the polynomial is relative to
// sum_m |beta_m| <= e times the centre's magnitudes, i.e. a few ulp of the value at the point,
// as the direct sum. A cell's coefficients are computed on its first use in an evaluation (one
// exponential and one sincos per component), so each costs about 20 multiply-adds per
// component, and every point in it one polynomial: the table pays when the hull's points
// outnumber its cells (FroudeKrylovLoad chooses per evaluation, PointSumTable::pays).
#pragma once

#include <complex>
#include <cstddef>
#include <vector>

#include "forces/froude_krylov_closed_sum.h"

namespace shipmotion::froude_krylov {

class PointSumTable {
 public:
  static constexpr int kDegree = 19;  // of B's polynomial; A's is kDegree - 1

  // prepares the table for the sorted sea `closed` over `points` points with z_min <= z <= 0
  // and u_min <= d . p <= u_max (m); returns whether it is used: the sea long-crested to a
  // few ulp per component (the table's phase k_j u + phase_j then equals the direct one to
  // its rounding) and the table cheaper than the direct sums (its cells against the points,
  // weighed by their costs counted in instructions, bench/wave_load_bench under callgrind)
  bool reset(const ClosedOrder& closed, double z_min, double u_min, double u_max, size_t points);
  // the sums A, B (and A2, B2) of the sorted sea at q (W); false when the table is not used or
  // q is outside it (sums untouched: the caller sums directly)
  bool calcSums(const Vector3& q, PointSums& sums) const;
  // the sums of sumTriangleFast over every component for the flat triangle q (W),
  //   s0 = Re sum_j w_j e[f0, f1, f2],  s[i] = Re sum_j w_j e[f_i, f0, f1, f2]  (+ image terms),
  // as divided differences of the polynomials of the cell holding the triangle's centroid:
  // with Z = Z_c + r t, sum_j w_j e[f0, f1, f2] = A[Z0, Z1, Z2] = r^-3 sum_m m beta_m
  // h_(m-3)(t0, t1, t2) and sum_j w_j e[f_i, f0, f1, f2] = B[Z_i, Z0, Z1, Z2] = r^-3 sum_m
  // beta_m h_(m-3)(t_i, t0, t1, t2) (h_n the complete homogeneous symmetric polynomials). No
  // division by the triangle's sides: exact where the closed form cancels (a sliver cut at
  // z = 0). Truncation at |t| <= kReach, relative to a component's third divided difference:
  // about kReach^17 / 17! / 3! < 5e-13. false when the table is not used or a vertex lies
  // beyond kReach (sums untouched: the caller sums per component).
  bool calcTriangleSums(const Vector3 q[3], double& s0, double s[3]) const;

 private:
  // the coefficients beta_m (m = 0 .. kDegree) of a cell in the plane (0: e^(k Z), 1: the
  // image exponentials e^(k W)), computed on first use
  const Complex* cellCoefficients(size_t row, size_t column, int plane) const;
  // the cell (row, column) holding the point (z, u), a rounding beyond the table's edge
  // included; false outside
  bool locateCell(double z, double u, size_t& row, size_t& column) const;

  const ClosedOrder* closed_ = nullptr;        // null: not used
  int planes_ = 1;                             // 2 at finite depth
  double r_ = 0.0;                             // half-diagonal of a cell (m)
  double side_ = 0.0;                          // its side (m)
  double u0_ = 0.0;                            // u of the first column's lower edge (m)
  size_t rows_ = 0, columns_ = 0;              // rows downward from z = 0
  mutable std::vector<Complex> coefficients_;  // (kDegree + 1) per cell and plane
  mutable std::vector<char> ready_;            // per cell and plane
  std::vector<double> power_;                  // (k_j r)^m / m!, kDegree + 1 per component
  // shared by the cells of a column: cos and sin of k_j u_c + phase_j; of a row and plane:
  // e^(k_j z_c) (image plane e^(-k_j z_c)); filled on first use
  mutable std::vector<double> column_cos_, column_sin_, row_exp_;
  mutable std::vector<char> column_ready_, row_ready_;
  mutable std::vector<double> phase_;  // cellCoefficients' scratch, per component
};

}  // namespace shipmotion::froude_krylov
