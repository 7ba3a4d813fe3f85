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

void ClosedOrder::reset(const SeaTerms& unsorted) {
  const std::vector<Term>& all = *unsorted.terms;
  const size_t N = all.size();
  std::vector<int> order(N);
  std::iota(order.begin(), order.end(), 0);
  beta.assign(N, std::numeric_limits<double>::infinity());
  long_crested = N > 0;
  if (long_crested) dx = all[0].kx / all[0].k, dy = all[0].ky / all[0].k;
  double sum_w = 0.0;
  for (size_t j = 0; j < N; ++j) {
    const Term& c = all[j];
    long_crested = long_crested && std::fabs(c.kx / c.k - dx) <= kSameDirection &&
                   std::fabs(c.ky / c.k - dy) <= kSameDirection;
    sum_w += std::fabs(unsorted.weight[j]);
  }
  if (long_crested) {
    const double eps = std::numeric_limits<double>::epsilon();
    std::vector<double> key(N);
    for (size_t j = 0; j < N; ++j) {
      const double share = std::fabs(unsorted.weight[j]) / sum_w;
      key[j] = std::max(std::cbrt(eps / kClosedTolerance * share), kClosedMin) / all[j].k;
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
    for (size_t n = 0; n < N; ++n) beta[n] = key[order[n]];
  }
  index.resize(N);
  std::iota(index.begin(), index.end(), 0);
  terms.resize(N);
  sea.terms = &terms;
  sea.deep = unsorted.deep;
  sea.weight.resize(N);
  sea.image.resize(N);
  padded = (N + kLanes - 1) / kLanes * kLanes;
  kx_max = ky_max = k_max = phase_max = 0.0;
  for (std::vector<double>* v : {&kx, &ky, &k, &phase, &amplitude, &c2, &c3, &image}) {
    v->assign(padded, 0.0);
  }
  for (size_t n = 0; n < N; ++n) {
    const size_t j = size_t(order[n]);
    const Term& c = all[j];
    terms[n] = c;
    sea.weight[n] = unsorted.weight[j];
    sea.image[n] = unsorted.image[j];
    kx[n] = c.kx, ky[n] = c.ky, k[n] = c.k, phase[n] = c.phase, amplitude[n] = c.amplitude;
    image[n] = unsorted.image[j];
    const double w = unsorted.weight[j];
    c2[n] = w / (c.k * c.k);
    c3[n] = w / (c.k * c.k * c.k);
    kx_max = std::max(kx_max, std::fabs(c.kx));
    ky_max = std::max(ky_max, std::fabs(c.ky));
    k_max = std::max(k_max, c.k);
    phase_max = std::max(phase_max, std::fabs(c.phase));
  }
}

namespace {

// calcPointFast's first loop: per component one sincos and one exp, branch-free, so that
// the compiler vectorises it at -O2 (with -fvect-cost-model=dynamic, CMakeLists.txt; P a
// multiple of kLanes: no epilogue; restrict parameters: no alias checks)
template <bool kDeep>
void calcExpLoop(size_t P, double x, double y, double z, const double* __restrict kx,
                 const double* __restrict ky, const double* __restrict k,
                 const double* __restrict phase, const double* __restrict image,
                 double* __restrict cosine, double* __restrict E, double* __restrict E2) {
  // std::vector's and std::complex's storage: aligned for two doubles (malloc, 16 bytes)
  kx = static_cast<const double*>(__builtin_assume_aligned(kx, 16));
  ky = static_cast<const double*>(__builtin_assume_aligned(ky, 16));
  k = static_cast<const double*>(__builtin_assume_aligned(k, 16));
  phase = static_cast<const double*>(__builtin_assume_aligned(phase, 16));
  image = static_cast<const double*>(__builtin_assume_aligned(image, 16));
  cosine = static_cast<double*>(__builtin_assume_aligned(cosine, 16));
  E = static_cast<double*>(__builtin_assume_aligned(E, 16));
  if (!kDeep) E2 = static_cast<double*>(__builtin_assume_aligned(E2, 16));
  for (size_t n = 0; n < P; ++n) {
    const double theta = kx[n] * x + ky[n] * y + phase[n];
    double sn, cs;
    calcSinCosKernel(theta, sn, cs);
    const double ez = calcExpKernel(k[n] * z);
    cosine[n] = cs;
    E[2 * n] = ez * cs;
    E[2 * n + 1] = ez * sn;
    if (!kDeep) {
      const double e2 = image[n] / ez;
      E2[2 * n] = e2 * cs;
      E2[2 * n + 1] = e2 * sn;
    }
  }
}

// calcPointFast's work: the exponentials, then the sums in component order (the same sums
// whatever the vectoriser does with the loops)
template <bool kDeep>
double calcPointLanes(const ClosedOrder& c, const Vector3& q, double* E, double* E2,
                      PointSums& sums) {
  const size_t P = c.padded;
  // per thread: the helper of FroudeKrylovLoad sums points at the same time
  thread_local std::vector<double> scratch;
  scratch.resize(P);
  double* cosine = scratch.data();
  calcExpLoop<kDeep>(P, q.x(), q.y(), q.z(), c.kx.data(), c.ky.data(), c.k.data(), c.phase.data(),
                     c.image.data(), cosine, E, E2);
  const double* amplitude = c.amplitude.data();
  const double* c2 = c.c2.data();
  const double* c3 = c.c3.data();
  double zeta = 0.0, ar = 0.0, ai = 0.0, br = 0.0, bi = 0.0;
  for (size_t n = 0; n < P; ++n) {
    zeta += amplitude[n] * cosine[n];
    ar += c2[n] * E[2 * n];
    ai += c2[n] * E[2 * n + 1];
    br += c3[n] * E[2 * n];
    bi += c3[n] * E[2 * n + 1];
  }
  sums.A = Complex(ar, ai);
  sums.B = Complex(br, bi);
  if (!kDeep) {
    ar = ai = br = bi = 0.0;
    for (size_t n = 0; n < P; ++n) {
      ar += c2[n] * E2[2 * n];
      ai += c2[n] * E2[2 * n + 1];
      br += c3[n] * E2[2 * n];
      bi += c3[n] * E2[2 * n + 1];
    }
    sums.A2 = Complex(ar, ai);
    sums.B2 = Complex(br, bi);
  }
  return zeta;
}

// the sums of the first `count` components from the exponentials E (sorted sea)
void sumPrefix(const ClosedOrder& c, const Complex* E, size_t count, Complex& A, Complex& B) {
  double ar = 0.0, ai = 0.0, br = 0.0, bi = 0.0;
  for (size_t n = 0; n < count; ++n) {
    const double vr = E[n].real(), vi = E[n].imag();
    ar += c.c2[n] * vr;
    ai += c.c2[n] * vi;
    br += c.c3[n] * vr;
    bi += c.c3[n] * vi;
  }
  A = Complex(ar, ai);
  B = Complex(br, bi);
}

}  // namespace

double calcPointFast(const ClosedOrder& closed, const Vector3& q, Complex* E, Complex* E2,
                     PointSums& sums) {
  // std::complex<double> is an array of two doubles ([complex.numbers])
  double* e = reinterpret_cast<double*>(E);
  // the kernels hold for |theta| < 1e5 and |k z| <= 708 (bounded per point, not per term)
  const double theta_bound =
      closed.kx_max * std::fabs(q.x()) + closed.ky_max * std::fabs(q.y()) + closed.phase_max;
  if (theta_bound < 1e5 && closed.k_max * std::fabs(q.z()) <= 708.0) {
    return closed.sea.deep
               ? calcPointLanes<true>(closed, q, e, nullptr, sums)
               : calcPointLanes<false>(closed, q, e, reinterpret_cast<double*>(E2), sums);
  }
  // phases beyond the kernel's reduction (days of simulated time): the library's sincos
  const double zeta = calcPointExpFast(closed.sea, q, E, E2);
  const size_t N = closed.size();
  sumPrefix(closed, E, N, sums.A, sums.B);
  if (!closed.sea.deep) sumPrefix(closed, E2, N, sums.A2, sums.B2);
  return zeta;
}

void calcSinCos(double x, double& sn, double& cs) {
  if (!(std::fabs(x) < 1e5)) {
    sn = std::sin(x), cs = std::cos(x);
    return;
  }
  calcSinCosKernel(x, sn, cs);
}

void calcSinCosArray(const double* x, size_t n, double* sn, double* cs) {
  bool in_range = true;
  for (size_t i = 0; i < n; ++i) in_range &= std::fabs(x[i]) < 1e5;
  if (!in_range) {
    for (size_t i = 0; i < n; ++i) calcSinCos(x[i], sn[i], cs[i]);
    return;
  }
  for (size_t i = 0; i < n; ++i) calcSinCosKernel(x[i], sn[i], cs[i]);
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
  range_.resize(2 * segments);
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
  const double u_c = u0_ + (s + 0.5) * h_;
  const double* c = segmentCoefficients(size_t(s));
  const double d = u - u_c;
  double zeta = c[kDegree];
  for (int m = kDegree - 1; m >= 0; --m) zeta = zeta * d + c[m];
  return zeta;
}

bool ElevationTable::calcRange(const double x[4], const double y[4], double& lo, double& hi) const {
  double u_lo = dx_ * x[0] + dy_ * y[0], u_hi = u_lo;
  for (int i = 1; i < 4; ++i) {
    const double u = dx_ * x[i] + dy_ * y[i];
    u_lo = std::min(u_lo, u), u_hi = std::max(u_hi, u);
  }
  const double s_lo = std::floor((u_lo - u0_) / h_), s_hi = std::floor((u_hi - u0_) / h_);
  if (!(s_lo >= 0.0 && s_hi < double(ready_.size()))) return false;
  lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t s = size_t(s_lo); s <= size_t(s_hi); ++s) {
    segmentCoefficients(s);
    lo = std::min(lo, range_[2 * s]), hi = std::max(hi, range_[2 * s + 1]);
  }
  return true;
}

const double* ElevationTable::segmentCoefficients(size_t segment) const {
  const double u_c = u0_ + (double(segment) + 0.5) * h_;
  double* c = &coefficients_[segment * (kDegree + 1)];
  if (!ready_[segment]) {
    std::fill(c, c + kDegree + 1, 0.0);
    const std::vector<Term>& terms = *sea_->terms;
    const size_t N = terms.size();
    phase_.resize(N), sine_.resize(N), cosine_.resize(N);
    for (size_t j = 0; j < N; ++j) phase_[j] = terms[j].k * u_c + terms[j].phase;
    calcSinCosArray(phase_.data(), N, sine_.data(), cosine_.data());
    for (size_t j = 0; j < N; ++j) {
      const Term& t = terms[j];
      const double sn = sine_[j], cs = cosine_[j];
      // a k^m cos(theta + m pi / 2): cos, -sin, -cos, sin, ...
      const double quadrant[4] = {cs, -sn, -cs, sn};
      double p = t.amplitude;
      for (int m = 0; m <= kDegree; ++m, p *= t.k) c[m] += p * quadrant[m & 3];
    }
    double inv_factorial = 1.0;
    for (int m = 1; m <= kDegree; ++m) c[m] *= (inv_factorial /= m);
    double spread = 0.0, power = 1.0;
    for (int m = 1; m <= kDegree; ++m) spread += std::fabs(c[m]) * (power *= 0.5 * h_);
    // the polynomial's rounding: a few ulp of its terms' sum
    const double margin = 1e-12 * (std::fabs(c[0]) + spread);
    range_[2 * segment] = c[0] - spread - margin;
    range_[2 * segment + 1] = c[0] + spread + margin;
    ready_[segment] = 1;
  }
  return c;
}

size_t countClosedComponents(const ClosedOrder& closed, const Vector3 q[3]) {
  if (!closed.long_crested) return 0;
  const Vector3 e1 = q[1] - q[0], e2 = q[2] - q[0];
  const Complex X1(e1.z(), closed.dx * e1.x() + closed.dy * e1.y());
  const Complex X2(e2.z(), closed.dx * e2.x() + closed.dy * e2.y());
  const double lo = std::min({std::norm(X1), std::norm(X2), std::norm(X2 - X1)});
  if (!(lo > 0.0)) return 0;
  return size_t(std::upper_bound(closed.beta.begin(), closed.beta.end(), std::sqrt(lo)) -
                closed.beta.begin());
}

DynamicHeadIntegral sumTriangleFast(const ClosedOrder& closed, const Vector3 q[3],
                                    const Complex* const E[3], const Complex* const E2[3],
                                    const PointSums* const sums[3], size_t n_closed) {
  DynamicHeadIntegral out;
  const Vector3 e1 = q[1] - q[0], e2 = q[2] - q[0];
  const double area = 0.5 * e1.cross(e2).norm();
  if (area == 0.0) return out;
  const SeaTerms& sea = closed.sea;
  const size_t N = closed.size();
  double s0 = 0.0, s[3] = {0.0, 0.0, 0.0};
  const Complex X1(e1.z(), closed.dx * e1.x() + closed.dy * e1.y());
  const Complex X2(e2.z(), closed.dx * e2.x() + closed.dy * e2.y());
  if (n_closed > 0) {
    for (int image = 0; image < (sea.deep ? 1 : 2); ++image) {
      Complex A[3], B[3];
      for (int v = 0; v < 3; ++v) {
        if (n_closed == N) {
          A[v] = image == 0 ? sums[v]->A : sums[v]->A2;
          B[v] = image == 0 ? sums[v]->B : sums[v]->B2;
        } else {
          sumPrefix(closed, image == 0 ? E[v] : E2[v], n_closed, A[v], B[v]);
        }
      }
      // the image exponentials e^(-k z + i theta): X -> -conj(X)
      if (image == 0) {
        addClosedSums(X1, X2, A, B, s0, s);
      } else {
        addClosedSums(-std::conj(X1), -std::conj(X2), A, B, s0, s);
      }
    }
  }
  addTriangleTerms(sea, q, E, E2, closed.index.data() + n_closed, N - n_closed, s0, s);
  out.head = 2.0 * area * s0;
  out.head_moment = 2.0 * area * (s[0] * q[0] + s[1] * q[1] + s[2] * q[2]);
  return out;
}

}  // namespace shipmotion::froude_krylov
