// The Froude-Krylov load's sum over the mesh (forces/froude_krylov_mesh_sum.h).
#include "forces/froude_krylov_mesh_sum.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shipmotion::froude_krylov {
namespace {

// one evaluation of the load: the sea at the time, the hull's vertices, the running sum;
// slope_bound > 0 on the fast path only
struct Evaluation {
  const SeaTerms& sea;
  HullVertices& vertices;
  double rho_g;          // N/m^3
  const Vector3& p_WBo;  // m, in W
  double slope_bound;    // sum a_j k_j: |grad zeta| <= slope_bound; 0 on the reference path
  LoadSum sum;
};

// int h_w dS over the triangle p from its exponentials (and, fast path, their sums; n_closed
// components in closed form)
DynamicHeadIntegral sumPiece(const Evaluation& ev, const Vector3 p[3], const Complex* const E[3],
                             const Complex* const E2[3], const PointSums* const sums[3],
                             size_t n_closed) {
  if (ev.vertices.closed) return sumTriangleFast(*ev.vertices.closed, p, E, E2, sums, n_closed);
  return sumTriangle(ev.sea, p, E, E2);
}

// adds -rho g int h_w n dS over the part below z = 0 of the mesh triangle t (q its vertices in
// W): exact, on the triangle clipped at z = 0 (a vertex at 0 counts as dry)
void addSubmergedPart(Evaluation& ev, const std::array<int, 3>& t, const Vector3 q[3]) {
  const SeaTerms& sea = ev.sea;
  HullVertices& hv = ev.vertices;
  const size_t N = hv.N;
  const bool wet[3] = {q[0].z() < 0.0, q[1].z() < 0.0, q[2].z() < 0.0};
  const int n_wet = int(wet[0]) + int(wet[1]) + int(wet[2]);
  for (int i = 0; i < 3; ++i) {
    if (wet[i]) hv.ensureWet(sea, t[i]);
  }
  // the points of the pieces: the vertices 0 .. 2, the cut points 3, 4 (on edges i0-i1, i0-i2)
  struct Point {
    Vector3 p;
    const Complex* E;
    const Complex* E2;
    const PointSums* sums;
    int vertex;  // mesh vertex, or -1 for a cut point
  };
  Point point[5];
  for (int i = 0; i < 3; ++i) {
    point[i] = {q[i], &hv.E[t[i] * N], sea.deep ? nullptr : &hv.E2[t[i] * N],
                hv.closed ? &hv.sums[t[i]] : nullptr, t[i]};
  }
  bool cut_E_ready[2] = {false, false};
  // the exponentials at the points of a piece that sums some components one by one (on the
  // fast path they may be missing; the reference path has them)
  auto ensurePieceExp = [&](const int* ids) {
    for (int i = 0; i < 3; ++i) {
      if (point[ids[i]].vertex >= 0) {
        hv.ensureExp(sea, point[ids[i]].vertex);
      } else if (!cut_E_ready[ids[i] - 3]) {
        const int c = ids[i] - 3;
        PointSums unused;
        froude_krylov::calcPointFast(*hv.closed, point[ids[i]].p, &hv.cut_E[c * N],
                                     &hv.cut_E2[c * N], unused);
        cut_E_ready[c] = true;
      }
    }
  };
  auto piece = [&](int a, int b, int c) {
    const int ids[3] = {a, b, c};
    const Vector3 p[3] = {point[a].p, point[b].p, point[c].p};
    const size_t n_closed = hv.closed ? froude_krylov::countClosedComponents(*hv.closed, p) : 0;
    if (hv.closed && n_closed < hv.closed->size()) {
      // a piece the closed form would lose digits on (a sliver cut at z = 0): its sums over
      // all components from the table's polynomials when it reaches, else per component
      double s0, s[3];
      if (hv.table && hv.table->calcTriangleSums(p, s0, s)) {
        const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
        DynamicHeadIntegral I;
        I.head = 2.0 * area * s0;
        I.head_moment = 2.0 * area * (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]);
        addDynamicHead(I, p, ev.rho_g, ev.p_WBo, ev.sum);
        return;
      }
      ensurePieceExp(ids);
    }
    const Complex* Ep[3] = {point[a].E, point[b].E, point[c].E};
    const Complex* E2p[3] = {point[a].E2, point[b].E2, point[c].E2};
    const PointSums* Pp[3] = {point[a].sums, point[b].sums, point[c].sums};
    addDynamicHead(sumPiece(ev, p, Ep, E2p, Pp, n_closed), p, ev.rho_g, ev.p_WBo, ev.sum);
  };
  if (n_wet == 3) {
    piece(0, 1, 2);
    return;
  }
  int i0 = 0;  // the odd one out
  if (n_wet == 1) {
    while (!wet[i0]) ++i0;
  } else {
    while (wet[i0]) ++i0;
  }
  const int i1 = (i0 + 1) % 3, i2 = (i0 + 2) % 3;
  const Vector3 ab = q[i0] + q[i0].z() / (q[i0].z() - q[i1].z()) * (q[i1] - q[i0]);
  const Vector3 ac = q[i0] + q[i0].z() / (q[i0].z() - q[i2].z()) * (q[i2] - q[i0]);
  point[3] = {ab, &hv.cut_E[0], &hv.cut_E2[0], nullptr, -1};
  point[4] = {ac, &hv.cut_E[N], &hv.cut_E2[N], nullptr, -1};
  if (hv.closed) {
    for (int c = 0; c < 2; ++c) {
      if (!(hv.table && hv.table->calcSums(point[3 + c].p, hv.cut_sums[c]))) {
        froude_krylov::calcPointFast(*hv.closed, point[3 + c].p, &hv.cut_E[c * N],
                                     &hv.cut_E2[c * N], hv.cut_sums[c]);
        cut_E_ready[c] = true;
      }
      point[3 + c].sums = &hv.cut_sums[c];
    }
  } else {
    calcPointExp(sea, ab, &hv.cut_E[0], &hv.cut_E2[0]);
    calcPointExp(sea, ac, &hv.cut_E[N], &hv.cut_E2[N]);
  }
  if (n_wet == 1) {  // i0 wet
    piece(i0, 3, 4);
  } else {  // i0 dry
    piece(3, i1, i2);
    piece(3, i2, 4);
  }
}

// adds the band between z = 0 and z = zeta~ on the mesh triangle t (q its vertices in W):
// zeta~ on its own vertices when its horizontal extent is at most panel_size, else on a grid
void addWaterlineBand(Evaluation& ev, const std::array<int, 3>& t, const Vector3 q[3],
                      double panel_size, double bound) {
  // squared horizontal distances (std::hypot, a library call, was 3 % of a Wigley run)
  const auto horizontal2 = [](const Vector3& a, const Vector3& b) {
    const double dx = a.x() - b.x(), dy = a.y() - b.y();
    return dx * dx + dy * dy;
  };
  const double extent = std::sqrt(
      std::max({horizontal2(q[0], q[1]), horizontal2(q[1], q[2]), horizontal2(q[2], q[0])}));
  if (extent <= panel_size) {
    CellVertex cell[3];
    for (int i = 0; i < 3; ++i) {
      ev.vertices.ensureZeta(ev.sea, t[i]);
      cell[i] = {q[i], ev.vertices.zeta[t[i]]};
    }
    addBandCell(cell, 3, ev.rho_g, ev.p_WBo, ev.sum);
    return;
  }
  if (ev.slope_bound > 0.0) {
    // fast path: zeta~ at the grid nodes lies within slope_bound R of zeta at vertex 0, R the
    // farthest a node can be from it (nodes fill the triangle's horizontal bounding box, a
    // vertical triangle's half a cell either side); where the triangle is below both 0 and
    // that range, or above both, every cell is skipped by addBandGrid too: skip it whole
    ev.vertices.ensureZeta(ev.sea, t[0]);
    const double R = 1.5 * std::max(extent, panel_size);
    const double zeta0 = ev.vertices.zeta[t[0]], spread = ev.slope_bound * R + 1e-9 * bound;
    const double z_min = std::min({q[0].z(), q[1].z(), q[2].z()});
    const double z_max = std::max({q[0].z(), q[1].z(), q[2].z()});
    if (z_max < std::min(0.0, zeta0 - spread) || z_min >= std::max(0.0, zeta0 + spread)) return;
  }
  addBandGrid(ev.sea, q, panel_size, bound, ev.rho_g, ev.p_WBo, ev.sum, ev.vertices.elevation);
}

}  // namespace

void Part::reset(const Setup& setup) {
  vertices.reset(setup.sea(), setup.mesh, setup.motion, setup.closed);
  vertices.elevation = nullptr;
  if (!setup.closed || !setup.closed->long_crested) return;
  // u = d . p over the hull, widened by the grid cells' reach beyond a triangle
  const ClosedOrder& closed = *setup.closed;
  double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min, z_min = 0.0;
  size_t wet = 0;
  for (const Vector3& p : vertices.q_W) {
    const double u = closed.dx * p.x() + closed.dy * p.y();
    u_min = std::min(u_min, u), u_max = std::max(u_max, u);
    z_min = std::min(z_min, p.z());
    wet += p.z() < 0.0 ? 1 : 0;
  }
  elevation.reset(setup.sea(), closed, u_min - 2.0 * setup.panel_size,
                  u_max + 2.0 * setup.panel_size);
  vertices.elevation = &elevation;
  // the sums at the wet vertices and cut points from Taylor series, when that pays
  if (table.reset(closed, z_min, u_min, u_max, wet)) vertices.table = &table;
}

// adds the load of the triangles [begin, end) of the mesh to sum
void sumTriangles(Part& part, const Setup& setup, size_t begin, size_t end, LoadSum& sum) {
  Evaluation ev{setup.sea(),        part.vertices,     setup.rho_g,
                setup.motion.p_WBo, setup.slope_bound, LoadSum()};
  const auto& triangles = setup.mesh.triangles;
  for (size_t i = begin; i < end; ++i) {
    const auto& t = triangles[i];
    const Vector3 q[3] = {part.vertices.q_W[t[0]], part.vertices.q_W[t[1]],
                          part.vertices.q_W[t[2]]};
    const double z_min = std::min({q[0].z(), q[1].z(), q[2].z()});
    const double z_max = std::max({q[0].z(), q[1].z(), q[2].z()});
    if (z_min < 0.0) addSubmergedPart(ev, t, q);
    if (z_min >= setup.bound || z_max < -setup.bound) continue;  // no waterline band here
    addWaterlineBand(ev, t, q, setup.panel_size, setup.bound);
  }
  sum = ev.sum;
}

}  // namespace shipmotion::froude_krylov
