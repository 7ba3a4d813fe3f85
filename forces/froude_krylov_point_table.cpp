// The fast path's per-point sums from Taylor series (forces/froude_krylov_point_table.h).
#include "forces/froude_krylov_point_table.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shipmotion::froude_krylov {
namespace {

// instruction counts (callgrind, wave_load_bench Wigley in the 100-component sea, 2026-12-23):
// one cell per component and plane (its exp and sincos included), one table point per plane,
// one direct point per component (calcPointFast, deep water)
constexpr double kCellCost = 315.0;
constexpr double kTablePointCost = 660.0;
constexpr double kDirectPointCost = 82.0;
// 1 / m
constexpr double kInverse[PointSumTable::kDegree + 1] = {
    0.0,      1.0,      1.0 / 2,  1.0 / 3,  1.0 / 4,  1.0 / 5,  1.0 / 6,
    1.0 / 7,  1.0 / 8,  1.0 / 9,  1.0 / 10, 1.0 / 11, 1.0 / 12, 1.0 / 13,
    1.0 / 14, 1.0 / 15, 1.0 / 16, 1.0 / 17, 1.0 / 18, 1.0 / 19};
// a component's direction of travel equals d to this many ulp of k_j
constexpr double kSameDirectionUlp = 4.0;
// calcTriangleSums: the farthest a vertex may be from its cell's centre, in half-diagonals
constexpr double kReach = 1.5;

// complex product without the C99 Annex G inf/NaN recovery (a library call; finite here)
inline Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

}  // namespace

bool PointSumTable::reset(const ClosedOrder& closed, double z_min, double u_min, double u_max,
                          size_t points) {
  closed_ = nullptr;
  const size_t N = closed.size();
  if (!closed.long_crested || N == 0 || !(closed.k_max > 0.0)) return false;
  const double eps = std::numeric_limits<double>::epsilon();
  for (size_t n = 0; n < N; ++n) {
    const double tolerance = kSameDirectionUlp * eps * closed.k[n];
    if (std::fabs(closed.kx[n] - closed.k[n] * closed.dx) > tolerance ||
        std::fabs(closed.ky[n] - closed.k[n] * closed.dy) > tolerance) {
      return false;
    }
  }
  r_ = 1.0 / closed.k_max;
  side_ = std::sqrt(2.0) * r_;
  u0_ = u_min;
  const double span_u = std::max(0.0, u_max - u_min), span_z = std::max(0.0, -z_min);
  // as doubles first: a hull far larger than the waves would overflow a size_t
  const double columns = std::floor(span_u / side_) + 1.0, rows = std::floor(span_z / side_) + 1.0;
  const double cost = rows * columns * double(N) * kCellCost + double(points) * kTablePointCost;
  if (!(cost < double(points) * double(N) * kDirectPointCost)) return false;
  closed_ = &closed;
  planes_ = closed.sea.deep ? 1 : 2;
  rows_ = size_t(rows), columns_ = size_t(columns);
  const size_t slots = rows_ * columns_ * size_t(planes_);
  coefficients_.resize(slots * (kDegree + 1));
  ready_.assign(slots, 0);
  column_cos_.resize(columns_ * N);
  column_sin_.resize(columns_ * N);
  column_ready_.assign(columns_, 0);
  row_exp_.resize(rows_ * size_t(planes_) * N);
  row_ready_.assign(rows_ * size_t(planes_), 0);
  power_.resize(N * (kDegree + 1));
  for (size_t n = 0; n < N; ++n) {
    double* power = &power_[n * (kDegree + 1)];
    const double x = closed.k[n] * r_;
    power[0] = 1.0;
    for (int m = 1; m <= kDegree; ++m) power[m] = power[m - 1] * (x * kInverse[m]);
  }
  return true;
}

const Complex* PointSumTable::cellCoefficients(size_t row, size_t column, int plane) const {
  const size_t slot = (row * columns_ + column) * size_t(planes_) + size_t(plane);
  Complex* beta = &coefficients_[slot * (kDegree + 1)];
  if (ready_[slot]) return beta;
  const ClosedOrder& c = *closed_;
  const double z_c = -(double(row) + 0.5) * side_, u_c = u0_ + (double(column) + 0.5) * side_;
  const size_t N = c.size();
  double* cosine = &column_cos_[column * N];
  double* sine = &column_sin_[column * N];
  if (!column_ready_[column]) {
    phase_.resize(N);
    for (size_t n = 0; n < N; ++n) phase_[n] = c.k[n] * u_c + c.phase[n];
    calcSinCosArray(phase_.data(), N, sine, cosine);
    column_ready_[column] = 1;
  }
  const size_t row_plane = row * size_t(planes_) + size_t(plane);
  double* exponential = &row_exp_[row_plane * N];
  if (!row_ready_[row_plane]) {
    for (size_t n = 0; n < N; ++n) {
      exponential[n] = plane == 0 ? std::exp(c.k[n] * z_c) : std::exp(-c.k[n] * z_c);
    }
    row_ready_[row_plane] = 1;
  }
  double re[kDegree + 1] = {}, im[kDegree + 1] = {};
  for (size_t n = 0; n < N; ++n) {
    const double sn = sine[n], cs = cosine[n];
    // e^(k z_c) (w / k^3), or e^(-2 k h) e^(-k z_c) (w / k^3) for the image plane
    const double scale =
        plane == 0 ? c.c3[n] * exponential[n] : c.c3[n] * c.image[n] * exponential[n];
    const double er = scale * cs, ei = scale * sn;
    const double* power = &power_[n * (kDegree + 1)];
    for (int m = 0; m <= kDegree; ++m) {
      re[m] += er * power[m];
      im[m] += ei * power[m];
    }
  }
  for (int m = 0; m <= kDegree; ++m) beta[m] = Complex(re[m], im[m]);
  ready_[slot] = 1;
  return beta;
}

bool PointSumTable::locateCell(double z, double u, size_t& row, size_t& column) const {
  // a point on the table's edge may be a rounding outside it (a cut point on z = 0, a vertex at
  // the end of the hull): the edge cell
  constexpr double kEdge = 1e-9;  // of a side
  const double depth = -z / side_, along = (u - u0_) / side_;
  if (!(depth >= -kEdge && depth <= double(rows_) + kEdge && along >= -kEdge &&
        along <= double(columns_) + kEdge)) {
    return false;
  }
  row = size_t(std::min(std::floor(std::max(depth, 0.0)), double(rows_ - 1)));
  column = size_t(std::min(std::floor(std::max(along, 0.0)), double(columns_ - 1)));
  return true;
}

bool PointSumTable::calcSums(const Vector3& q, PointSums& sums) const {
  if (!closed_) return false;
  const double u = closed_->dx * q.x() + closed_->dy * q.y();
  size_t row, column;
  if (!locateCell(q.z(), u, row, column)) return false;
  const double z_c = -(double(row) + 0.5) * side_, u_c = u0_ + (double(column) + 0.5) * side_;
  const double tr = (q.z() - z_c) / r_, ti = (u - u_c) / r_;  // t = (Z - Z_c) / r, |t| <= 1
  for (int plane = 0; plane < planes_; ++plane) {
    const Complex* beta = cellCoefficients(row, column, plane);
    // the image plane's variable is W - W_c = -conj(Z - Z_c)
    const double sr = plane == 0 ? tr : -tr;
    // Horner for p(t) and p'(t)
    double pr = beta[kDegree].real(), pi = beta[kDegree].imag(), dr = 0.0, di = 0.0;
    for (int m = kDegree - 1; m >= 0; --m) {
      const double dr_next = dr * sr - di * ti + pr, di_next = dr * ti + di * sr + pi;
      const double pr_next = pr * sr - pi * ti + beta[m].real();
      const double pi_next = pr * ti + pi * sr + beta[m].imag();
      dr = dr_next, di = di_next, pr = pr_next, pi = pi_next;
    }
    if (plane == 0) {
      sums.B = Complex(pr, pi);
      sums.A = Complex(dr / r_, di / r_);
    } else {
      sums.B2 = Complex(pr, pi);
      sums.A2 = Complex(dr / r_, di / r_);
    }
  }
  return true;
}

bool PointSumTable::calcTriangleSums(const Vector3 q[3], double& s0, double s[3]) const {
  if (!closed_) return false;
  double u[3];
  for (int i = 0; i < 3; ++i) u[i] = closed_->dx * q[i].x() + closed_->dy * q[i].y();
  size_t row, column;
  const double z_mean = (q[0].z() + q[1].z() + q[2].z()) / 3.0;
  if (!locateCell(z_mean, (u[0] + u[1] + u[2]) / 3.0, row, column)) return false;
  const double z_c = -(double(row) + 0.5) * side_, u_c = u0_ + (double(column) + 0.5) * side_;
  Complex t[3];
  for (int i = 0; i < 3; ++i) {
    t[i] = Complex((q[i].z() - z_c) / r_, (u[i] - u_c) / r_);
    if (!(std::norm(t[i]) <= kReach * kReach)) return false;
  }
  const double scale = 1.0 / (r_ * r_ * r_);
  double sum0 = 0.0, sum[3] = {0.0, 0.0, 0.0};
  for (int plane = 0; plane < planes_; ++plane) {
    const Complex* beta = cellCoefficients(row, column, plane);
    // the image plane's variable is W - W_c = -conj(Z - Z_c)
    Complex v[3];
    for (int i = 0; i < 3; ++i) v[i] = plane == 0 ? t[i] : -std::conj(t[i]);
    // h_n(v0), h_n(v0, v1), H_n = h_n(v0, v1, v2), G_n^i = h_n(v_i, v0, v1, v2), n = m - 3
    Complex h0 = 1.0, h01 = 1.0, H = 1.0, G[3] = {1.0, 1.0, 1.0};
    Complex a = 3.0 * beta[3], b[3] = {beta[3], beta[3], beta[3]};
    for (int m = 4; m <= kDegree; ++m) {
      h0 = mul(h0, v[0]);
      h01 = h0 + mul(v[1], h01);
      H = h01 + mul(v[2], H);
      a += double(m) * mul(beta[m], H);
      for (int i = 0; i < 3; ++i) {
        G[i] = H + mul(v[i], G[i]);
        b[i] += mul(beta[m], G[i]);
      }
    }
    sum0 += a.real();
    for (int i = 0; i < 3; ++i) sum[i] += b[i].real();
  }
  s0 = scale * sum0;
  for (int i = 0; i < 3; ++i) s[i] = scale * sum[i];
  return true;
}

}  // namespace shipmotion::froude_krylov
