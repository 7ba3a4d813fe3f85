// The Froude-Krylov load's fast component sum (forces/froude_krylov_closed_sum.h).
#include "forces/froude_krylov_closed_sum.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace shipmotion::froude_krylov {
namespace {

// loss of the closed form, relative to the sea's sum |w|, accepted per component
constexpr double kClosedTolerance = 1e-12;
constexpr double kClosedMin = 1e-3;  // smallest k |X|_min in closed form, whatever the weight
constexpr double kSameDirection = 1e-12;

inline Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}
inline Complex inv(Complex a) {
  const double n = a.real() * a.real() + a.imag() * a.imag();
  return {a.real() / n, -a.imag() / n};
}

// adds the closed-form sums of the triangle X1, X2 from the vertex values A[v], B[v]
void addClosedSums(Complex X1, Complex X2, const Complex A[3], const Complex B[3], double& s0,
                   double s[3]) {
  const Complex r01 = -inv(X1), r02 = -inv(X2), r12 = inv(X1 - X2);
  const Complex P0 = mul(r01, r02), P1 = mul(r01, r12), P2 = mul(r02, r12);
  const Complex a0 = mul(P0, A[0]), a1 = mul(P1, A[1]), a2 = mul(P2, A[2]);
  const Complex b0 = mul(P0, B[0]), b1 = mul(P1, B[1]), b2 = mul(P2, B[2]);
  s0 += (a0 - a1 + a2).real();
  s[0] += (a0 - mul(r01 + r02, b0) + mul(r01, b1) - mul(r02, b2)).real();
  s[1] += (mul(r01, b0) - a1 - mul(r01 - r12, b1) - mul(r12, b2)).real();
  s[2] += (mul(r02, b0) - mul(r12, b1) + a2 + mul(r02 + r12, b2)).real();
}

}  // namespace

void ClosedOrder::reset(const SeaTerms& sea) {
  const std::vector<Term>& terms = *sea.terms;
  const size_t N = terms.size();
  order.resize(N);
  std::iota(order.begin(), order.end(), 0);
  beta.assign(N, std::numeric_limits<double>::infinity());
  c2.resize(N);
  c3.resize(N);
  long_crested = N > 0;
  if (long_crested) dx = terms[0].kx / terms[0].k, dy = terms[0].ky / terms[0].k;
  double sum_w = 0.0;
  for (size_t j = 0; j < N; ++j) {
    const Term& c = terms[j];
    long_crested = long_crested && std::fabs(c.kx / c.k - dx) <= kSameDirection &&
                   std::fabs(c.ky / c.k - dy) <= kSameDirection;
    sum_w += std::fabs(sea.weight[j]);
  }
  if (long_crested) {
    const double eps = std::numeric_limits<double>::epsilon();
    std::vector<double> key(N);
    for (size_t j = 0; j < N; ++j) {
      const double share = std::fabs(sea.weight[j]) / sum_w;
      key[j] = std::max(std::cbrt(eps / kClosedTolerance * share), kClosedMin) / terms[j].k;
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
    for (size_t n = 0; n < N; ++n) beta[n] = key[order[n]];
  }
  for (size_t n = 0; n < N; ++n) {
    const double k = terms[order[n]].k, w = sea.weight[order[n]];
    c2[n] = w / (k * k);
    c3[n] = w / (k * k * k);
  }
}

void ClosedOrder::calcPrefixSums(const SeaTerms& sea, const Complex* E, const Complex* E2,
                                 Complex* out) const {
  const size_t N = size();
  for (int image = 0; image < (sea.deep ? 1 : 2); ++image) {
    const Complex* e = image == 0 ? E : E2;
    Complex* A = out + 2 * image * (N + 1);
    Complex* B = A + (N + 1);
    // plain doubles and local pointers: no aliasing between the sums and their inputs
    const int* ord = order.data();
    const double* w2 = c2.data();
    const double* w3 = c3.data();
    double ar = 0.0, ai = 0.0, br = 0.0, bi = 0.0;
    for (size_t n = 0; n < N; ++n) {
      A[n] = Complex(ar, ai);
      B[n] = Complex(br, bi);
      const double vr = e[ord[n]].real(), vi = e[ord[n]].imag();
      ar += w2[n] * vr;
      ai += w2[n] * vi;
      br += w3[n] * vr;
      bi += w3[n] * vi;
    }
    const Complex a(ar, ai), b(br, bi);
    A[N] = a;
    B[N] = b;
  }
}

void calcSinCos(double x, double& sn, double& cs) {
  if (!(std::fabs(x) < 1e5)) {
    sn = std::sin(x), cs = std::cos(x);
    return;
  }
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
  switch (static_cast<long long>(n) & 3) {
    case 0: sn = s, cs = c; break;
    case 1: sn = c, cs = -s; break;
    case 2: sn = -s, cs = -c; break;
    default: sn = -c, cs = s; break;
  }
}

double calcPointExpFast(const SeaTerms& sea, const Vector3& q, Complex* E, Complex* E2) {
  double zeta = 0.0;
  for (size_t j = 0; j < sea.size(); ++j) {
    const Term& c = (*sea.terms)[j];
    double sn, cs;
    calcSinCos(c.kx * q.x() + c.ky * q.y() + c.phase, sn, cs);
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

void ElevationTable::reset(const SeaTerms& sea, const ClosedOrder& closed, double u_min,
                           double u_max) {
  sea_ = &sea;
  dx_ = closed.dx, dy_ = closed.dy;
  double k_max = 0.0;
  for (const Term& c : *sea.terms) k_max = std::max(k_max, c.k);
  h_ = 1.0 / k_max;
  u0_ = u_min;
  const size_t segments = size_t(std::ceil((u_max - u_min) / h_)) + 1;
  coefficients_.resize(segments * (kDegree + 1));
  ready_.assign(segments, 0);
}

double ElevationTable::calcElevation(double x, double y) const {
  const double u = dx_ * x + dy_ * y;
  const double s = std::floor((u - u0_) / h_);
  if (!(s >= 0.0 && s < double(ready_.size()))) {  // outside the table: the direct sum
    double zeta = 0.0;
    for (const Term& c : *sea_->terms)
      zeta += c.amplitude * std::cos(c.kx * x + c.ky * y + c.phase);
    return zeta;
  }
  const size_t segment = size_t(s);
  const double u_c = u0_ + (s + 0.5) * h_;
  double* c = &coefficients_[segment * (kDegree + 1)];
  if (!ready_[segment]) {
    std::fill(c, c + kDegree + 1, 0.0);
    for (const Term& t : *sea_->terms) {
      const double theta = t.k * u_c + t.phase;
      const double cs = std::cos(theta), sn = std::sin(theta);
      // a k^m cos(theta + m pi / 2): cos, -sin, -cos, sin, ...
      double p = t.amplitude;
      for (int m = 0; m <= kDegree; ++m, p *= t.k) {
        const double r = (m % 4 == 0) ? cs : (m % 4 == 1) ? -sn : (m % 4 == 2) ? -cs : sn;
        c[m] += p * r;
      }
    }
    double inv_factorial = 1.0;
    for (int m = 1; m <= kDegree; ++m) c[m] *= (inv_factorial /= m);
    ready_[segment] = 1;
  }
  const double d = u - u_c;
  double zeta = c[kDegree];
  for (int m = kDegree - 1; m >= 0; --m) zeta = zeta * d + c[m];
  return zeta;
}

DynamicHeadIntegral sumTriangleFast(const SeaTerms& sea, const ClosedOrder& closed,
                                    const Vector3 q[3], const Complex* const E[3],
                                    const Complex* const E2[3], const Complex* const prefix[3]) {
  DynamicHeadIntegral out;
  const Vector3 e1 = q[1] - q[0], e2 = q[2] - q[0];
  const double area = 0.5 * e1.cross(e2).norm();
  if (area == 0.0) return out;
  const size_t N = closed.size();
  double s0 = 0.0, s[3] = {0.0, 0.0, 0.0};
  size_t n_closed = 0;
  const Complex X1(e1.z(), closed.dx * e1.x() + closed.dy * e1.y());
  const Complex X2(e2.z(), closed.dx * e2.x() + closed.dy * e2.y());
  if (closed.long_crested) {
    const double lo = std::min({std::norm(X1), std::norm(X2), std::norm(X2 - X1)});
    if (lo > 0.0) {
      n_closed = size_t(std::upper_bound(closed.beta.begin(), closed.beta.end(), std::sqrt(lo)) -
                        closed.beta.begin());
    }
  }
  if (n_closed > 0) {
    for (int image = 0; image < (sea.deep ? 1 : 2); ++image) {
      Complex A[3], B[3];
      for (int v = 0; v < 3; ++v) {
        A[v] = prefix[v][2 * image * (N + 1) + n_closed];
        B[v] = prefix[v][(2 * image + 1) * (N + 1) + n_closed];
      }
      // the image exponentials e^(-k z + i theta): X -> -conj(X)
      if (image == 0) {
        addClosedSums(X1, X2, A, B, s0, s);
      } else {
        addClosedSums(-std::conj(X1), -std::conj(X2), A, B, s0, s);
      }
    }
  }
  addTriangleTerms(sea, q, E, E2, closed.order.data() + n_closed, N - n_closed, s0, s);
  out.head = 2.0 * area * s0;
  out.head_moment = 2.0 * area * (s[0] * q[0] + s[1] * q[1] + s[2] * q[2]);
  return out;
}

}  // namespace shipmotion::froude_krylov
