// The Froude-Krylov load's sum over the hull mesh's triangles (wave_load.h): per evaluation,
// the wetted part of each triangle below z = 0 and the waterline band above it, with the
// vertices' exponentials, sums and the tables computed once per evaluation and thread.
// Internal to the load (wave_load.cpp) and its tests.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "forces/froude_krylov_closed_sum.h"
#include "forces/froude_krylov_integrals.h"
#include "forces/froude_krylov_point_table.h"
#include "forces/hull_load.h"
#include "src/geometry/hull_mesh.h"

namespace shipmotion::froude_krylov {

using Term = WaveSnapshot::Term;

// per mesh vertex, for one evaluation: position in W, exponentials (if below z = 0) and zeta
// (when needed), each computed once; and the exponentials at two cut points. With `closed`
// (the fast path) also the sums over the components at each wet vertex and cut point, from
// `table` when it is used (the exponentials then only where a triangle needs them).
struct HullVertices {
  size_t N = 0;  // exponentials per point: the sea's terms (padded on the fast path)
  std::vector<Vector3> q_W;
  std::vector<Complex> E, E2;
  std::vector<double> zeta;
  std::vector<char> state;             // 0 nothing, 1 zeta, 2 zeta and sums (or exponentials)
  std::vector<char> has_E;             // fast path: the exponentials are there
  std::vector<Complex> cut_E, cut_E2;  // exponentials at two cut points
  const ClosedOrder* closed = nullptr;
  const PointSumTable* table = nullptr;        // fast path, long-crested, when it pays
  const ElevationSource* elevation = nullptr;  // for zeta alone, if given
  std::vector<PointSums> sums;                 // per vertex (fast path)
  PointSums cut_sums[2];

  void reset(const SeaTerms& sea, const HullMesh& mesh, const HullMotion& motion,
             const ClosedOrder* closed_order) {
    closed = closed_order;
    table = nullptr;
    N = closed ? closed->padded : sea.size();
    const size_t n_vertices = mesh.vertices.size();
    if (closed) sums.resize(n_vertices);
    q_W.resize(n_vertices);
    E.resize(n_vertices * N);
    if (!sea.deep) E2.resize(n_vertices * N);
    zeta.assign(n_vertices, 0.0);
    state.assign(n_vertices, 0);
    has_E.assign(n_vertices, 0);
    for (size_t v = 0; v < n_vertices; ++v) q_W[v] = motion.R_WB * mesh.vertices[v] + motion.p_WBo;
    cut_E.resize(2 * N);
    cut_E2.resize(2 * N);
  }
  // the sums (fast path) or the exponentials (reference path) at the wet vertex v, and zeta
  void ensureWet(const SeaTerms& sea, int v) {
    if (state[v] == 2) return;
    Complex* E2v = sea.deep ? nullptr : &E2[v * N];
    if (!closed) {
      zeta[v] = calcPointExp(sea, q_W[v], &E[v * N], E2v);
    } else if (table && table->calcSums(q_W[v], sums[v])) {
      if (state[v] == 0) zeta[v] = elevation->calcElevation(q_W[v].x(), q_W[v].y());
    } else {
      zeta[v] = froude_krylov::calcPointFast(*closed, q_W[v], &E[v * N], E2v, sums[v]);
      has_E[v] = 1;
    }
    state[v] = 2;
  }
  // fast path: the exponentials at the wet vertex v too (for a triangle that sums some
  // components one by one), without touching its sums
  void ensureExp(const SeaTerms& sea, int v) {
    ensureWet(sea, v);
    if (has_E[v]) return;
    PointSums unused;
    froude_krylov::calcPointFast(*closed, q_W[v], &E[v * N], sea.deep ? nullptr : &E2[v * N],
                                 unused);
    has_E[v] = 1;
  }
  void ensureZeta(const SeaTerms& sea, int v) {
    if (state[v] != 0) return;
    double z = 0.0;
    if (elevation) {
      z = elevation->calcElevation(q_W[v].x(), q_W[v].y());
    } else {
      for (const Term& c : *sea.terms) {
        z += c.amplitude * std::cos(c.kx * q_W[v].x() + c.ky * q_W[v].y() + c.phase);
      }
    }
    zeta[v] = z;
    state[v] = 1;
  }
};

// the inputs of one evaluation that every part of it shares (read only)
struct Setup {
  const SeaTerms& snapshot_sea;
  const ClosedOrder* closed;  // the fast path's sorted sea; null on the reference path
  const HullMesh& mesh;
  const HullMotion& motion;
  double rho_g;        // N/m^3
  double panel_size;   // m
  double bound;        // m: |zeta| <= bound everywhere
  double slope_bound;  // |grad zeta| <= slope_bound; 0 on the reference path
  const SeaTerms& sea() const { return closed ? closed->sea : snapshot_sea; }
};

// the working memory of one thread's part of an evaluation: the hull's vertices and the
// tables filled on first use. Every value in it is a function of the point or cell alone, so a
// part's sums do not depend on which other triangles filled it first.
struct Part {
  HullVertices vertices;
  ElevationTable elevation;
  PointSumTable table;

  void reset(const Setup& setup);
};

// adds the load of the triangles [begin, end) of the mesh to sum (zeroed first)
void sumTriangles(Part& part, const Setup& setup, size_t begin, size_t end, LoadSum& sum);

}  // namespace shipmotion::froude_krylov
