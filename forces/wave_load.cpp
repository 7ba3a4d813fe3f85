#include "forces/wave_load.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "forces/hull_load_force.h"

namespace shipmotion {
namespace {

using Complex = std::complex<double>;
using Term = WaveSnapshot::Term;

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

// the per-evaluation constants of the sea: its terms and, per term, the weight of each
// exponential in Z(z) = w (e^(k z) + e^(-2 k h) e^(-k z)) (w = 1, no second one, deep)
struct SeaTerms {
  const std::vector<Term>* terms;
  bool deep;
  std::vector<double> weight;  // a_j w_j (m)
  std::vector<double> image;   // e^(-2 k_j h)
  explicit SeaTerms(const WaveSnapshot& sea) : terms(&sea.getTerms()) {
    const double h = sea.getDepth();
    deep = std::isinf(h);
    for (const Term& c : *terms) {
      const double e = deep ? 0.0 : std::exp(-2.0 * c.k * h);
      weight.push_back(c.amplitude / (1.0 + e));
      image.push_back(e);
    }
  }
  size_t size() const { return weight.size(); }
};

// exponentials at the point q of W: E[j] = e^(k z + i theta_j), E2[j] = e^(-2kh) e^(-k z +
// i theta_j) (finite depth only); returns zeta there.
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

// int h_w dS and int h_w q dS over the flat triangle q (W) from the vertex exponentials.
DynamicHeadIntegral sumTriangle(const SeaTerms& sea, const Vector3 q[3],
                                const Complex* const E[3], const Complex* const E2[3]) {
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

// running force and moment about Bo, both in W
struct LoadSum {
  Vector3 F_W = Vector3::Zero();
  Vector3 M_Bo_W = Vector3::Zero();
};

// adds -rho g int h_w n dS over the flat triangle q (outward normal from the orientation).
void addDynamicHead(const DynamicHeadIntegral& I, const Vector3 q[3], double rho_g,
                    const Vector3& p_WBo, LoadSum& sum) {
  const Vector3 N = (q[1] - q[0]).cross(q[2] - q[0]);
  const double norm = N.norm();
  if (norm == 0.0) return;
  const Vector3 n = N / norm;
  sum.F_W -= rho_g * I.head * n;
  sum.M_Bo_W -= rho_g * (I.head_moment - I.head * p_WBo).cross(n);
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

// a vertex of a waterline cell: position in W and the interpolated elevation zeta~ there
struct CellVertex {
  Vector3 q;
  double zeta;
};
constexpr int kMaxPolygon = 16;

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

// the band term of one cell: -[int_{z < zeta~} - int_{z < 0}] rho g (zeta~ - z) n dS.
void addBandCell(const CellVertex* cell, int n, double rho_g, const Vector3& p_WBo,
                 LoadSum& sum) {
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
  int m = clipPolygon(cell, n, [](const CellVertex& v) { return v.q.z() - v.zeta; }, part);
  addFan(part, m, wave);
  m = clipPolygon(cell, n, [](const CellVertex& v) { return v.q.z(); }, part);
  addFan(part, m, calm);
  sum.F_W += wave.F_W - calm.F_W;
  sum.M_Bo_W += wave.M_Bo_W - calm.M_Bo_W;
}

// the band term of a triangle wider than one cell: zeta~ linear on a horizontal grid of
// triangles of size <= cell_size laid over it (axis u1 horizontal in the triangle's plane).
void addBandGrid(const SeaTerms& sea, const Vector3 q[3], double cell_size, double bound,
                 double rho_g, const Vector3& p_WBo, LoadSum& sum) {
  const Vector3 n = (q[1] - q[0]).cross(q[2] - q[0]);
  double u1x = -n.y(), u1y = n.x();
  const double un = std::hypot(u1x, u1y);
  if (un <= 1e-9 * n.norm()) {
    u1x = 1.0, u1y = 0.0;  // horizontal triangle: any horizontal axis
  } else {
    u1x /= un, u1y /= un;
  }
  const double u2x = -u1y, u2y = u1x;
  auto alpha = [&](const Vector3& p) { return u1x * p.x() + u1y * p.y(); };
  auto beta = [&](const Vector3& p) { return u2x * p.x() + u2y * p.y(); };
  const double a_lo = std::min({alpha(q[0]), alpha(q[1]), alpha(q[2])});
  const double a_hi = std::max({alpha(q[0]), alpha(q[1]), alpha(q[2])});
  double b_lo = std::min({beta(q[0]), beta(q[1]), beta(q[2])});
  const double b_hi = std::max({beta(q[0]), beta(q[1]), beta(q[2])});
  const int n1 = std::max(1, int(std::ceil((a_hi - a_lo) / cell_size)));
  const int n2 = std::max(1, int(std::ceil((b_hi - b_lo) / cell_size)));
  const double d1 = (a_hi - a_lo) / n1;
  double d2 = (b_hi - b_lo) / n2;
  if (d2 < 1e-6 * cell_size) {  // a vertical triangle: one row, centred on it
    d2 = cell_size;
    b_lo -= 0.5 * cell_size;
  }
  // zeta at the grid nodes (a, b) -> o + a d1 u1 + b d2 u2 by complex recurrence
  thread_local std::vector<double> node_zeta;
  const int row = n1 + 1;
  node_zeta.assign(size_t(row) * size_t(n2 + 1), 0.0);
  const double ox = a_lo * u1x + b_lo * u2x, oy = a_lo * u1y + b_lo * u2y;
  thread_local std::vector<double> power_re, power_im;  // step1^a
  power_re.resize(row);
  power_im.resize(row);
  for (const Term& c : *sea.terms) {
    const Complex step1 = std::polar(1.0, d1 * (c.kx * u1x + c.ky * u1y));
    const Complex step2 = std::polar(1.0, d2 * (c.kx * u2x + c.ky * u2y));
    Complex w = 1.0;
    for (int a = 0; a <= n1; ++a, w = mul(w, step1)) power_re[a] = w.real(), power_im[a] = w.imag();
    Complex start = std::polar(c.amplitude, c.kx * ox + c.ky * oy + c.phase);
    for (int b = 0; b <= n2; ++b, start = mul(start, step2)) {
      const double sr = start.real(), si = start.imag();
      double* z = &node_zeta[size_t(b) * row];
      for (int a = 0; a <= n1; ++a) z[a] += sr * power_re[a] - si * power_im[a];
    }
  }
  CellVertex tri[3];
  for (int i = 0; i < 3; ++i) tri[i] = {q[i], 0.0};
  CellVertex strip[kMaxPolygon], square[kMaxPolygon], tmp[kMaxPolygon], cell[kMaxPolygon];
  for (int a = 0; a < n1; ++a) {
    const double lo = a_lo + a * d1, hi = a_lo + (a + 1) * d1;
    int m = clipPolygon(tri, 3, [&](const CellVertex& v) { return lo - alpha(v.q); }, tmp);
    m = clipPolygon(tmp, m, [&](const CellVertex& v) { return alpha(v.q) - hi; }, strip);
    if (m < 3) continue;
    for (int b = 0; b < n2; ++b) {
      const double blo = b_lo + b * d2, bhi = b_lo + (b + 1) * d2;
      int k = clipPolygon(strip, m, [&](const CellVertex& v) { return blo - beta(v.q); }, tmp);
      k = clipPolygon(tmp, k, [&](const CellVertex& v) { return beta(v.q) - bhi; }, square);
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
      // local coordinates s, t in [0, 1]; lower triangle t <= s, upper t > s
      auto local = [&](const CellVertex& v, double& s, double& t) {
        s = (alpha(v.q) - lo) / d1;
        t = (beta(v.q) - blo) / d2;
      };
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
  }
}

}  // namespace

DynamicHeadIntegral integrateDynamicHead(const WaveSnapshot& sea, const Vector3 q[3]) {
  const SeaTerms terms(sea);
  std::vector<Complex> E(3 * terms.size()), E2(3 * terms.size());
  const Complex* Ev[3];
  const Complex* E2v[3];
  for (int i = 0; i < 3; ++i) {
    calcPointExp(terms, q[i], &E[i * terms.size()], &E2[i * terms.size()]);
    Ev[i] = &E[i * terms.size()];
    E2v[i] = &E2[i * terms.size()];
  }
  return sumTriangle(terms, q, Ev, E2v);
}

FroudeKrylovLoad::FroudeKrylovLoad(std::shared_ptr<const HullMesh> mesh,
                                   std::shared_ptr<const WaveField> field, double water_density,
                                   const WaveLoadOptions& options,
                                   std::shared_ptr<const WaveExcitationModel> excitation)
    : mesh_(std::move(mesh)), field_(std::move(field)), excitation_(std::move(excitation)) {
  if (!mesh_) throw std::invalid_argument("froude_krylov: no hull mesh given");
  if (!field_) throw std::invalid_argument("froude_krylov: no wave field given");
  if (!(water_density > 0.0) || !std::isfinite(water_density)) {
    std::ostringstream out;
    out << "froude_krylov: water density " << water_density
        << " kg/m^3 is invalid; valid range: finite, > 0";
    throw std::invalid_argument(out.str());
  }
  if (!(options.panel_size >= 0.0) || !std::isfinite(options.panel_size) ||
      !(options.panels_per_wavelength > 0.0) || !std::isfinite(options.panels_per_wavelength)) {
    std::ostringstream out;
    out << "froude_krylov: panel_size " << options.panel_size << " m (valid: >= 0, 0 = auto) and "
        << "panels_per_wavelength " << options.panels_per_wavelength << " (valid: > 0)";
    throw std::invalid_argument(out.str());
  }
  rho_g_ = water_density * field_->getGravity();
  panel_size_ = options.panel_size > 0.0
                    ? options.panel_size
                    : field_->calcShortestWavelength() / options.panels_per_wavelength;
}

Vector6 FroudeKrylovLoad::calcLoad(const HullMotion& motion) const {
  const WaveSnapshot snapshot(*field_, motion.time);
  Vector6 tau = Vector6::Zero();
  if (snapshot.getTerms().empty()) {  // calm water: exactly zero
    if (excitation_) tau += excitation_->calcExcitation(*field_, motion);
    return tau;
  }
  const SeaTerms sea(snapshot);
  const size_t N = sea.size();
  const double bound = snapshot.getAmplitudeBound();  // |zeta| <= bound everywhere
  const size_t n_vertices = mesh_->vertices.size();
  // per vertex: position in W, exponentials (if below z = 0) and zeta (when needed)
  thread_local std::vector<Vector3> q_W;
  thread_local std::vector<Complex> E, E2;
  thread_local std::vector<double> zeta;
  thread_local std::vector<char> state;  // 0 nothing, 1 zeta, 2 zeta and exponentials
  q_W.resize(n_vertices);
  E.resize(n_vertices * N);
  if (!sea.deep) E2.resize(n_vertices * N);
  zeta.assign(n_vertices, 0.0);
  state.assign(n_vertices, 0);
  for (size_t v = 0; v < n_vertices; ++v) q_W[v] = motion.R_WB * mesh_->vertices[v] + motion.p_WBo;
  auto ensureExp = [&](int v) {
    if (state[v] == 2) return;
    zeta[v] = calcPointExp(sea, q_W[v], &E[v * N], sea.deep ? nullptr : &E2[v * N]);
    state[v] = 2;
  };
  auto ensureZeta = [&](int v) {
    if (state[v] != 0) return;
    double z = 0.0;
    for (const Term& c : snapshot.getTerms()) {
      z += c.amplitude * std::cos(c.kx * q_W[v].x() + c.ky * q_W[v].y() + c.phase);
    }
    zeta[v] = z;
    state[v] = 1;
  };
  thread_local std::vector<Complex> cut_E, cut_E2;  // exponentials at two cut points
  cut_E.resize(2 * N);
  cut_E2.resize(2 * N);
  LoadSum sum;
  for (const auto& t : mesh_->triangles) {
    const Vector3 q[3] = {q_W[t[0]], q_W[t[1]], q_W[t[2]]};
    const double z_min = std::min({q[0].z(), q[1].z(), q[2].z()});
    const double z_max = std::max({q[0].z(), q[1].z(), q[2].z()});
    if (z_min < 0.0) {
      // below z = 0: exact, on the triangle clipped at z = 0 (a vertex at 0 counts as dry)
      const bool wet[3] = {q[0].z() < 0.0, q[1].z() < 0.0, q[2].z() < 0.0};
      const int n_wet = int(wet[0]) + int(wet[1]) + int(wet[2]);
      for (int i = 0; i < 3; ++i) {
        if (wet[i]) ensureExp(t[i]);
      }
      const Complex* Ev[3];
      const Complex* E2v[3];
      auto vertex = [&](int i) {
        Ev[i] = &E[t[i] * N];
        E2v[i] = sea.deep ? nullptr : &E2[t[i] * N];
      };
      if (n_wet == 3) {
        for (int i = 0; i < 3; ++i) vertex(i);
        addDynamicHead(sumTriangle(sea, q, Ev, E2v), q, rho_g_, motion.p_WBo, sum);
      } else {
        int i0 = 0;  // the odd one out
        if (n_wet == 1) {
          while (!wet[i0]) ++i0;
        } else {
          while (wet[i0]) ++i0;
        }
        const int i1 = (i0 + 1) % 3, i2 = (i0 + 2) % 3;
        const Vector3 ab = q[i0] + q[i0].z() / (q[i0].z() - q[i1].z()) * (q[i1] - q[i0]);
        const Vector3 ac = q[i0] + q[i0].z() / (q[i0].z() - q[i2].z()) * (q[i2] - q[i0]);
        Complex* Eab = &cut_E[0];
        Complex* Eac = &cut_E[N];
        calcPointExp(sea, ab, Eab, &cut_E2[0]);
        calcPointExp(sea, ac, Eac, &cut_E2[N]);
        const Complex* E2ab = &cut_E2[0];
        const Complex* E2ac = &cut_E2[N];
        auto piece = [&](const Vector3& a, const Complex* Ea, const Complex* E2a, const Vector3& b,
                         const Complex* Eb, const Complex* E2b, const Vector3& c,
                         const Complex* Ec, const Complex* E2c) {
          const Vector3 p[3] = {a, b, c};
          const Complex* Ep[3] = {Ea, Eb, Ec};
          const Complex* E2p[3] = {E2a, E2b, E2c};
          addDynamicHead(sumTriangle(sea, p, Ep, E2p), p, rho_g_, motion.p_WBo, sum);
        };
        for (int i = 0; i < 3; ++i) vertex(i);
        if (n_wet == 1) {  // i0 wet
          piece(q[i0], Ev[i0], E2v[i0], ab, Eab, E2ab, ac, Eac, E2ac);
        } else {  // i0 dry
          piece(ab, Eab, E2ab, q[i1], Ev[i1], E2v[i1], q[i2], Ev[i2], E2v[i2]);
          piece(ab, Eab, E2ab, q[i2], Ev[i2], E2v[i2], ac, Eac, E2ac);
        }
      }
    }
    if (z_min >= bound || z_max < -bound) continue;  // no waterline band here
    // the band between z = 0 and z = zeta~
    const auto horizontal = [](const Vector3& a, const Vector3& b) {
      return std::hypot(a.x() - b.x(), a.y() - b.y());
    };
    const double extent = std::max({horizontal(q[0], q[1]), horizontal(q[1], q[2]),
                                    horizontal(q[2], q[0])});
    if (extent <= panel_size_) {
      CellVertex cell[3];
      for (int i = 0; i < 3; ++i) {
        ensureZeta(t[i]);
        cell[i] = {q[i], zeta[t[i]]};
      }
      addBandCell(cell, 3, rho_g_, motion.p_WBo, sum);
    } else {
      addBandGrid(sea, q, panel_size_, bound, rho_g_, motion.p_WBo, sum);
    }
  }
  tau << motion.R_WB.transpose() * sum.F_W, motion.R_WB.transpose() * sum.M_Bo_W;
  if (excitation_) tau += excitation_->calcExcitation(*field_, motion);
  return tau;
}

double calcElevationAtHullPoint(const WaveField& field, const HullMotion& motion,
                                const Vector3& p_BoP) {
  const Vector3 p_WP = motion.R_WB * p_BoP + motion.p_WBo;
  return field.calcElevation(p_WP.x(), p_WP.y(), motion.time);
}

SimTK::Force::Custom addFroudeKrylovForce(SimTK::GeneralForceSubsystem& forces,
                                          const SimTK::MobilizedBody& hull,
                                          std::shared_ptr<const HullMesh> mesh,
                                          std::shared_ptr<const WaveField> field,
                                          double water_density, const WaveLoadOptions& options) {
  return addHullLoadForce(forces, hull,
                          std::make_shared<FroudeKrylovLoad>(std::move(mesh), std::move(field),
                                                             water_density, options));
}

}  // namespace shipmotion
