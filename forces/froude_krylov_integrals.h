// The Froude-Krylov load's maths (forces/wave_load.h), not a load of its own: the exact
// integral of the dynamic pressure head over a flat triangle below z = 0 (divided
// differences of exp) and the waterline band integrated on clipped horizontal cells.
// A private header of forces/wave_load.cpp (and its tests); the formulas are stated in
// forces/wave_load.h.
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

#include "forces/wave_load.h"
#include "src/core/conventions.h"
#include "src/waves/wave_field.h"

namespace shipmotion::froude_krylov {

using Complex = std::complex<double>;
using Term = WaveSnapshot::Term;

// the per-evaluation constants of the sea: its terms and, per term, the weight of each
// exponential in Z(z) = w (e^(k z) + e^(-2 k h) e^(-k z)) (w = 1, no second one, deep)
struct SeaTerms {
  const std::vector<Term>* terms = nullptr;
  bool deep = true;
  std::vector<double> weight;  // a_j w_j (m)
  std::vector<double> image;   // e^(-2 k_j h)
  SeaTerms() = default;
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
double calcPointExp(const SeaTerms& sea, const Vector3& q, Complex* E, Complex* E2);

// int h_w dS and int h_w q dS over the flat triangle q (W) from the vertex exponentials.
DynamicHeadIntegral sumTriangle(const SeaTerms& sea, const Vector3 q[3], const Complex* const E[3],
                                const Complex* const E2[3]);

// adds to s0 and s[3] the terms j = terms[0 .. count-1] of sumTriangle's sums (before the
// factor 2 A): sum_j w_j Re e[f0, f1, f2] and sum_j w_j Re e[f_i, f0, f1, f2], as sumTriangle.
void addTriangleTerms(const SeaTerms& sea, const Vector3 q[3], const Complex* const E[3],
                      const Complex* const E2[3], const int* terms, size_t count, double& s0,
                      double s[3]);

// running force and moment about Bo, both in W
struct LoadSum {
  Vector3 F_W = Vector3::Zero();
  Vector3 M_Bo_W = Vector3::Zero();
};

// adds -rho g int h_w n dS over the flat triangle q (outward normal from the orientation).
void addDynamicHead(const DynamicHeadIntegral& I, const Vector3 q[3], double rho_g,
                    const Vector3& p_WBo, LoadSum& sum);

// a vertex of a waterline cell: position in W and the interpolated elevation zeta~ there
struct CellVertex {
  Vector3 q;
  double zeta;
};
constexpr int kMaxPolygon = 16;

// the band term of one cell: -[int_{z < zeta~} - int_{z < 0}] rho g (zeta~ - z) n dS.
void addBandCell(const CellVertex* cell, int n, double rho_g, const Vector3& p_WBo, LoadSum& sum);

// the elevation zeta (m) at (x, y) in W at the sea's time, by some faster means than the
// sum over the components (froude_krylov_closed_sum.h), to round-off.
class ElevationSource {
 public:
  virtual ~ElevationSource() = default;
  virtual double calcElevation(double x, double y) const = 0;
  // bounds lo <= zeta <= hi (m) that hold for every value calcElevation returns inside the
  // convex quadrilateral (x[i], y[i]); false when it has none to give
  virtual bool calcRange(const double x[4], const double y[4], double& lo, double& hi) const {
    (void)x, (void)y, (void)lo, (void)hi;
    return false;
  }
};

// the band term of a triangle wider than one cell: zeta~ linear on a horizontal grid of
// triangles of size <= cell_size laid over it (axis u1 horizontal in the triangle's plane).
// zeta at the grid nodes by recurrence over the components, or from `elevation` if given.
void addBandGrid(const SeaTerms& sea, const Vector3 q[3], double cell_size, double bound,
                 double rho_g, const Vector3& p_WBo, LoadSum& sum,
                 const ElevationSource* elevation = nullptr);

}  // namespace shipmotion::froude_krylov
