// The Froude-Krylov load's maths, not a load of its own (forces/froude_krylov_integrals.h).
#include "forces/froude_krylov_integrals.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

namespace shipmotion::froude_krylov {
namespace {

// divided differences of exp: closed forms when every |f_i - f_j| >= kClosedFormMin (their
// cancellation grows like 1 / min |f_i - f_j|^3), a Taylor series when every |f_i - f_j| <=
// kSeriesSpread, a recursion that divides by the farthest pair otherwise
constexpr double kClosedFormMin = 0.1;
constexpr double kSeriesSpread = 1.0;

// complex product and reciprocal without the C99 Annex G inf/NaN recovery (finite here)
inline Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}
inline Complex inv(Complex a) {
  const double n = a.real() * a.real() + a.imag() * a.imag();
  return {a.real() / n, -a.imag() / n};
}

// e[p_0 .. p_n-1] from the series about p_0: E_0 sum_m h_m(p - p_0) / (m + n - 1)!, h_m the
// complete homogeneous symmetric polynomials; |p_i - p_j| <= spread <= kSeriesSpread.
Complex divideSeries(const Complex* p, int n, Complex E0, double spread) {
  Complex y[4], h[4];
  double inv_factorial = 1.0;  // 1 / (m + n - 1)!
  for (int r = 0; r < n; ++r) {
    y[r] = p[r] - p[0];
    h[r] = 1.0;
    if (r > 0) inv_factorial /= r;
  }
  Complex sum = inv_factorial;
  double bound = 1.0;  // spread^m / m!: |term| <= bound / (n - 1)!
  for (int m = 1; m < 40; ++m) {
    bound *= spread / m;
    if (bound < 1e-17) break;
    h[0] *= y[0];
    for (int r = 1; r < n; ++r) h[r] = h[r - 1] + y[r] * h[r];
    inv_factorial /= (m + n - 1);
    sum += h[n - 1] * inv_factorial;
  }
  return E0 * sum;
}

// e[p_0 .. p_n-1] of exp for n <= 4 points (repeats allowed), E_i = exp(p_i) given (the p_i
// may be shifted by a common constant that E includes).
Complex divideExp(const Complex* p, const Complex* E, int n) {
  if (n == 1) return E[0];
  double widest = -1.0;
  int ia = 0, ib = 1;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double d = std::norm(p[j] - p[i]);
      if (d > widest) widest = d, ia = i, ib = j;
    }
  }
  const double spread = std::sqrt(widest);
  if (spread <= kSeriesSpread) return divideSeries(p, n, E[0], spread);
  // e[S] = (e[S without a] - e[S without b]) / (p_b - p_a)
  Complex pa[3], Ea[3], pb[3], Eb[3];
  int na = 0, nb = 0;
  for (int i = 0; i < n; ++i) {
    if (i != ia) pa[na] = p[i], Ea[na++] = E[i];
    if (i != ib) pb[nb] = p[i], Eb[nb++] = E[i];
  }
  return (divideExp(pa, Ea, na) - divideExp(pb, Eb, nb)) / (p[ib] - p[ia]);
}

// for the vertex values f_i = f_0 + (0, x1, x2) and E_i = exp(f_i):
// D = e[f0, f1, f2] and Dm[i] = e[f_i, f0, f1, f2].
void divideTriangle(Complex x1, Complex x2, const Complex E[3], Complex& D, Complex Dm[3]) {
  const double a = std::norm(x1), b = std::norm(x2), c = std::norm(x2 - x1);
  const double lo = std::min({a, b, c}), hi = std::max({a, b, c});
  if (lo >= kClosedFormMin * kClosedFormMin) {
    // e[f0,f1,f2] = sum_i E_i / prod_(j != i) (f_i - f_j); Dm[i] = its derivative by f_i
    const Complex r01 = -inv(x1), r02 = -inv(x2), r12 = inv(x1 - x2);
    const Complex t0 = mul(E[0], mul(r01, r02)), t1 = mul(E[1], mul(r01, r12)),
                  t2 = mul(E[2], mul(r02, r12));
    D = t0 - t1 + t2;
    Dm[0] = mul(t0, 1.0 - r01 - r02) + mul(t1, r01) - mul(t2, r02);
    Dm[1] = mul(t0, r01) - mul(t1, 1.0 + r01 - r12) - mul(t2, r12);
    Dm[2] = mul(t0, r02) - mul(t1, r12) + mul(t2, 1.0 + r02 + r12);
    return;
  }
  if (hi <= kSeriesSpread * kSeriesSpread) {
    // about f0: D = E0 sum H_m / (m+2)!, H_m = h_m(x1, x2); Dm[0] = E0 sum H_m / (m+3)!,
    // Dm[i] = E0 sum G_m / (m+3)!, G_m = h_m(x_i, x1, x2) = H_m + x_i G_(m-1)
    const double spread = std::sqrt(hi);
    Complex P = 1.0, H = 1.0, G1 = 1.0, G2 = 1.0;
    double f2 = 0.5, f3 = 1.0 / 6.0;  // 1 / (m+2)!, 1 / (m+3)!
    Complex sD = f2, s0 = f3, s1 = f3, s2 = f3;
    double bound = 1.0;
    for (int m = 1; m < 40; ++m) {
      bound *= spread / m;
      if (bound < 1e-17) break;
      P = mul(P, x1);
      H = P + mul(x2, H);
      G1 = H + mul(x1, G1);
      G2 = H + mul(x2, G2);
      f2 /= (m + 2);
      f3 /= (m + 3);
      sD += H * f2;
      s0 += H * f3;
      s1 += G1 * f3;
      s2 += G2 * f3;
    }
    D = mul(E[0], sD);
    Dm[0] = mul(E[0], s0);
    Dm[1] = mul(E[0], s1);
    Dm[2] = mul(E[0], s2);
    return;
  }
  const Complex p[3] = {0.0, x1, x2};
  D = divideExp(p, E, 3);
  for (int i = 0; i < 3; ++i) {
    const Complex p4[4] = {p[i], 0.0, x1, x2};
    const Complex E4[4] = {E[i], E[0], E[1], E[2]};
    Dm[i] = divideExp(p4, E4, 4);
  }
}

// adds -int p n dS over the flat triangle (q0, q1, q2) (W, counter-clockwise from outside)
// for the pressure p linear over it with vertex values p0, p1, p2: exact.
void addLinearPressure(const Vector3& q0, const Vector3& q1, const Vector3& q2, double p0,
                       double p1, double p2, const Vector3& p_WBo, LoadSum& sum) {
  const Vector3 N = 0.5 * (q1 - q0).cross(q2 - q0);  // A n
  const double A = N.norm();
  if (A == 0.0) return;
  const Vector3 n = N / A;
  // int p dS = A (p0 + p1 + p2) / 3; int p r dS = A/12 (sum p_i r_i + (sum p_i)(sum r_i))
  const Vector3 r0 = q0 - p_WBo, r1 = q1 - p_WBo, r2 = q2 - p_WBo;
  const double sum_p = p0 + p1 + p2;
  const Vector3 int_pr = A / 12.0 * (p0 * r0 + p1 * r1 + p2 * r2 + sum_p * (r0 + r1 + r2));
  sum.F_W -= (A * sum_p / 3.0) * n;
  sum.M_Bo_W -= int_pr.cross(n);
}

// Sutherland-Hodgman: the part of the convex polygon where the linear function `value` is
// < 0 (a vertex at 0 counts as outside); orientation kept. Returns the vertex count.
template <typename Value>
int clipPolygon(const CellVertex* in, int n, Value value, CellVertex* out) {
  int m = 0;
  if (n == 0) return 0;
  double v_cur = value(in[n - 1]);
  const CellVertex* cur = &in[n - 1];
  for (int i = 0; i < n; ++i) {
    const CellVertex& next = in[i];
    const double v_next = value(next);
    if ((v_cur < 0.0) != (v_next < 0.0)) {
      const double t = v_cur / (v_cur - v_next);
      out[m++] = {cur->q + t * (next.q - cur->q), cur->zeta + t * (next.zeta - cur->zeta)};
    }
    if (v_next < 0.0) out[m++] = next;
    cur = &next;
    v_cur = v_next;
  }
  return m;
}

// the horizontal grid laid over a triangle: axis u1 horizontal in the triangle's plane, u2
// horizontal across it; cell (a, b) is [a_lo + a d1, + d1] x [b_lo + b d2, + d2] in
// (alpha, beta) = (u1 . p, u2 . p), nodes (n1 + 1) x (n2 + 1).
struct CellGrid {
  double u1x, u1y, u2x, u2y;
  double a_lo, b_lo, d1, d2;
  int n1, n2;
  double alpha(const Vector3& p) const { return u1x * p.x() + u1y * p.y(); }
  double beta(const Vector3& p) const { return u2x * p.x() + u2y * p.y(); }
};

// the grid of cells of size <= cell_size over the triangle q (W).
CellGrid makeCellGrid(const Vector3 q[3], double cell_size) {
  CellGrid g;
  const Vector3 n = (q[1] - q[0]).cross(q[2] - q[0]);
  g.u1x = -n.y(), g.u1y = n.x();
  const double un = std::sqrt(g.u1x * g.u1x + g.u1y * g.u1y);  // not std::hypot: a library call
  if (un <= 1e-9 * n.norm()) {
    g.u1x = 1.0, g.u1y = 0.0;  // horizontal triangle: any horizontal axis
  } else {
    g.u1x /= un, g.u1y /= un;
  }
  g.u2x = -g.u1y, g.u2y = g.u1x;
  g.a_lo = std::min({g.alpha(q[0]), g.alpha(q[1]), g.alpha(q[2])});
  const double a_hi = std::max({g.alpha(q[0]), g.alpha(q[1]), g.alpha(q[2])});
  g.b_lo = std::min({g.beta(q[0]), g.beta(q[1]), g.beta(q[2])});
  const double b_hi = std::max({g.beta(q[0]), g.beta(q[1]), g.beta(q[2])});
  g.n1 = std::max(1, int(std::ceil((a_hi - g.a_lo) / cell_size)));
  g.n2 = std::max(1, int(std::ceil((b_hi - g.b_lo) / cell_size)));
  g.d1 = (a_hi - g.a_lo) / g.n1;
  g.d2 = (b_hi - g.b_lo) / g.n2;
  if (g.d2 < 1e-6 * cell_size) {  // a vertical triangle: one row, centred on it
    g.d2 = cell_size;
    g.b_lo -= 0.5 * cell_size;
  }
  return g;
}

// zeta at the grid nodes (a, b) -> o + a d1 u1 + b d2 u2 by complex recurrence, node (a, b)
// at node_zeta[b (n1 + 1) + a]
void calcNodeZeta(const SeaTerms& sea, const CellGrid& g, std::vector<double>& node_zeta) {
  const int n1 = g.n1, n2 = g.n2;
  const int row = n1 + 1;
  node_zeta.assign(size_t(row) * size_t(n2 + 1), 0.0);
  const double ox = g.a_lo * g.u1x + g.b_lo * g.u2x, oy = g.a_lo * g.u1y + g.b_lo * g.u2y;
  thread_local std::vector<double> power_re, power_im;  // step1^a
  power_re.resize(row);
  power_im.resize(row);
  for (const Term& c : *sea.terms) {
    const Complex step1 = std::polar(1.0, g.d1 * (c.kx * g.u1x + c.ky * g.u1y));
    const Complex step2 = std::polar(1.0, g.d2 * (c.kx * g.u2x + c.ky * g.u2y));
    Complex w = 1.0;
    for (int a = 0; a <= n1; ++a, w = mul(w, step1)) power_re[a] = w.real(), power_im[a] = w.imag();
    Complex start = std::polar(c.amplitude, c.kx * ox + c.ky * oy + c.phase);
    for (int b = 0; b <= n2; ++b, start = mul(start, step2)) {
      const double sr = start.real(), si = start.imag();
      double* z = &node_zeta[size_t(b) * row];
      for (int a = 0; a <= n1; ++a) z[a] += sr * power_re[a] - si * power_im[a];
    }
  }
}

// the band term of the part `square` (k vertices) of the grid cell with lower corner (lo, blo)
// and node zeta zr[0], zr[1], zr[n1 + 1], zr[n1 + 2]: zeta~ linear on the cell's two triangles.
void addGridSquare(const CellGrid& g, const double* zr, double lo, double blo,
                   const CellVertex* square, int k, double rho_g, const Vector3& p_WBo,
                   LoadSum& sum) {
  const int row = g.n1 + 1;
  const double z00 = zr[0], z10 = zr[1], z01 = zr[row], z11 = zr[row + 1];
  // local coordinates s, t in [0, 1]; lower triangle t <= s, upper t > s
  auto local = [&](const CellVertex& v, double& s, double& t) {
    s = (g.alpha(v.q) - lo) / g.d1;
    t = (g.beta(v.q) - blo) / g.d2;
  };
  CellVertex cell[kMaxPolygon];
  for (int half = 0; half < 2; ++half) {
    const int c = clipPolygon(
        square, k,
        [&](const CellVertex& v) {
          double s, t;
          local(v, s, t);
          return half == 0 ? t - s : s - t;
        },
        cell);
    for (int i = 0; i < c; ++i) {
      double s, t;
      local(cell[i], s, t);
      cell[i].zeta = half == 0 ? z00 + s * (z10 - z00) + t * (z11 - z10)
                               : z00 + s * (z11 - z01) + t * (z01 - z00);
    }
    addBandCell(cell, c, rho_g, p_WBo, sum);
  }
}

}  // namespace

double calcPointExp(const SeaTerms& sea, const Vector3& q, Complex* E, Complex* E2) {
  double zeta = 0.0;
  for (size_t j = 0; j < sea.size(); ++j) {
    const Term& c = (*sea.terms)[j];
    const double theta = c.kx * q.x() + c.ky * q.y() + c.phase;
    const double cs = std::cos(theta), sn = std::sin(theta);
    zeta += c.amplitude * cs;
    const double ez = std::exp(c.k * q.z());
    E[j] = Complex(ez * cs, ez * sn);
    if (!sea.deep) {
      const double e2 = sea.image[j] / ez;
      E2[j] = Complex(e2 * cs, e2 * sn);
    }
  }
  return zeta;
}

DynamicHeadIntegral sumTriangle(const SeaTerms& sea, const Vector3 q[3], const Complex* const E[3],
                                const Complex* const E2[3]) {
  DynamicHeadIntegral out;
  const Vector3 e1 = q[1] - q[0], e2 = q[2] - q[0];
  const double A = 0.5 * e1.cross(e2).norm();
  if (A == 0.0) return out;
  double s0 = 0.0, s[3] = {0.0, 0.0, 0.0};
  Complex D, Dm[3];
  for (size_t j = 0; j < sea.size(); ++j) {
    const Term& c = (*sea.terms)[j];
    const double t1 = c.kx * e1.x() + c.ky * e1.y(), t2 = c.kx * e2.x() + c.ky * e2.y();
    const double w = sea.weight[j];
    const Complex Ev[3] = {E[0][j], E[1][j], E[2][j]};
    divideTriangle(Complex(c.k * e1.z(), t1), Complex(c.k * e2.z(), t2), Ev, D, Dm);
    s0 += w * D.real();
    for (int i = 0; i < 3; ++i) s[i] += w * Dm[i].real();
    if (!sea.deep) {
      const Complex Iv[3] = {E2[0][j], E2[1][j], E2[2][j]};
      divideTriangle(Complex(-c.k * e1.z(), t1), Complex(-c.k * e2.z(), t2), Iv, D, Dm);
      s0 += w * D.real();
      for (int i = 0; i < 3; ++i) s[i] += w * Dm[i].real();
    }
  }
  out.head = 2.0 * A * s0;
  out.head_moment = 2.0 * A * (s[0] * q[0] + s[1] * q[1] + s[2] * q[2]);
  return out;
}

void addTriangleTerms(const SeaTerms& sea, const Vector3 q[3], const Complex* const E[3],
                      const Complex* const E2[3], const int* terms, size_t count, double& s0,
                      double s[3]) {
  const Vector3 e1 = q[1] - q[0], e2 = q[2] - q[0];
  Complex D, Dm[3];
  for (size_t n = 0; n < count; ++n) {
    const size_t j = size_t(terms[n]);
    const Term& c = (*sea.terms)[j];
    const double t1 = c.kx * e1.x() + c.ky * e1.y(), t2 = c.kx * e2.x() + c.ky * e2.y();
    const double w = sea.weight[j];
    const Complex Ev[3] = {E[0][j], E[1][j], E[2][j]};
    divideTriangle(Complex(c.k * e1.z(), t1), Complex(c.k * e2.z(), t2), Ev, D, Dm);
    s0 += w * D.real();
    for (int i = 0; i < 3; ++i) s[i] += w * Dm[i].real();
    if (!sea.deep) {
      const Complex Iv[3] = {E2[0][j], E2[1][j], E2[2][j]};
      divideTriangle(Complex(-c.k * e1.z(), t1), Complex(-c.k * e2.z(), t2), Iv, D, Dm);
      s0 += w * D.real();
      for (int i = 0; i < 3; ++i) s[i] += w * Dm[i].real();
    }
  }
}

void addDynamicHead(const DynamicHeadIntegral& I, const Vector3 q[3], double rho_g,
                    const Vector3& p_WBo, LoadSum& sum) {
  const Vector3 N = (q[1] - q[0]).cross(q[2] - q[0]);
  const double norm = N.norm();
  if (norm == 0.0) return;
  const Vector3 n = N / norm;
  sum.F_W -= rho_g * I.head * n;
  sum.M_Bo_W -= rho_g * (I.head_moment - I.head * p_WBo).cross(n);
}

void addBandCell(const CellVertex* cell, int n, double rho_g, const Vector3& p_WBo, LoadSum& sum) {
  bool all_wet = true, all_dry = true;
  for (int i = 0; i < n; ++i) {
    const double z = cell[i].q.z(), d = z - cell[i].zeta;
    all_wet = all_wet && z < 0.0 && d < 0.0;
    all_dry = all_dry && z >= 0.0 && d >= 0.0;
  }
  if (all_wet || all_dry || n < 3) return;  // the two parts coincide
  CellVertex part[kMaxPolygon];
  LoadSum wave, calm;
  auto addFan = [&](const CellVertex* poly, int m, LoadSum& to) {
    for (int i = 1; i + 1 < m; ++i) {
      const CellVertex &a = poly[0], &b = poly[i], &c = poly[i + 1];
      addLinearPressure(a.q, b.q, c.q, rho_g * (a.zeta - a.q.z()), rho_g * (b.zeta - b.q.z()),
                        rho_g * (c.zeta - c.q.z()), p_WBo, to);
    }
  };
  int m = clipPolygon(
      cell, n, [](const CellVertex& v) { return v.q.z() - v.zeta; }, part);
  addFan(part, m, wave);
  m = clipPolygon(
      cell, n, [](const CellVertex& v) { return v.q.z(); }, part);
  addFan(part, m, calm);
  sum.F_W += wave.F_W - calm.F_W;
  sum.M_Bo_W += wave.M_Bo_W - calm.M_Bo_W;
}

void addBandGrid(const SeaTerms& sea, const Vector3 q[3], double cell_size, double bound,
                 double rho_g, const Vector3& p_WBo, LoadSum& sum,
                 const ElevationSource* elevation) {
  const CellGrid g = makeCellGrid(q, cell_size);
  thread_local std::vector<double> node_zeta;
  const int row = g.n1 + 1;
  if (elevation) {
    // every node's zeta~ within [lo, hi]: where the triangle is below both 0 and lo, or above
    // both 0 and hi, every cell would be skipped below
    const double a_hi = g.a_lo + g.n1 * g.d1, b_hi = g.b_lo + g.n2 * g.d2;
    const double alpha[4] = {g.a_lo, a_hi, a_hi, g.a_lo}, beta[4] = {g.b_lo, g.b_lo, b_hi, b_hi};
    double x[4], y[4], lo, hi;
    for (int i = 0; i < 4; ++i) {
      x[i] = alpha[i] * g.u1x + beta[i] * g.u2x, y[i] = alpha[i] * g.u1y + beta[i] * g.u2y;
    }
    if (elevation->calcRange(x, y, lo, hi)) {
      const double z_min = std::min({q[0].z(), q[1].z(), q[2].z()});
      const double z_max = std::max({q[0].z(), q[1].z(), q[2].z()});
      if (z_max < std::min(0.0, lo) || z_min >= std::max(0.0, hi)) return;
    }

    node_zeta.resize(size_t(row) * size_t(g.n2 + 1));
    const double ox = g.a_lo * g.u1x + g.b_lo * g.u2x, oy = g.a_lo * g.u1y + g.b_lo * g.u2y;
    for (int b = 0; b <= g.n2; ++b) {
      for (int a = 0; a <= g.n1; ++a) {
        node_zeta[size_t(b) * row + a] = elevation->calcElevation(
            ox + a * g.d1 * g.u1x + b * g.d2 * g.u2x, oy + a * g.d1 * g.u1y + b * g.d2 * g.u2y);
      }
    }
  } else {
    calcNodeZeta(sea, g, node_zeta);
  }
  CellVertex tri[3];
  for (int i = 0; i < 3; ++i) tri[i] = {q[i], 0.0};
  CellVertex strip[kMaxPolygon], square[kMaxPolygon], tmp[kMaxPolygon];
  for (int a = 0; a < g.n1; ++a) {
    const double lo = g.a_lo + a * g.d1, hi = g.a_lo + (a + 1) * g.d1;
    int m = clipPolygon(
        tri, 3, [&](const CellVertex& v) { return lo - g.alpha(v.q); }, tmp);
    m = clipPolygon(
        tmp, m, [&](const CellVertex& v) { return g.alpha(v.q) - hi; }, strip);
    if (m < 3) continue;
    for (int b = 0; b < g.n2; ++b) {
      const double blo = g.b_lo + b * g.d2, bhi = g.b_lo + (b + 1) * g.d2;
      int k = clipPolygon(
          strip, m, [&](const CellVertex& v) { return blo - g.beta(v.q); }, tmp);
      k = clipPolygon(
          tmp, k, [&](const CellVertex& v) { return g.beta(v.q) - bhi; }, square);
      if (k < 3) continue;
      double z_lo = square[0].q.z(), z_hi = z_lo;
      for (int i = 1; i < k; ++i) {
        z_lo = std::min(z_lo, square[i].q.z());
        z_hi = std::max(z_hi, square[i].q.z());
      }
      if (z_lo >= bound || z_hi < -bound) continue;  // outside the band
      const double* zr = &node_zeta[size_t(b) * row + a];
      const double z00 = zr[0], z10 = zr[1], z01 = zr[row], z11 = zr[row + 1];
      // zeta~ over the cell lies between its node values: wet or dry throughout
      if (z_hi < std::min({0.0, z00, z10, z01, z11})) continue;
      if (z_lo >= std::max({0.0, z00, z10, z01, z11})) continue;
      addGridSquare(g, zr, lo, blo, square, k, rho_g, p_WBo, sum);
    }
  }
}

}  // namespace shipmotion::froude_krylov
