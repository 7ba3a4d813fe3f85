#include "forces/wave_load.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "forces/froude_krylov_closed_sum.h"
#include "forces/froude_krylov_integrals.h"
#include "forces/froude_krylov_point_table.h"
#include "forces/helper_thread.h"
#include "forces/hull_load_force.h"

namespace shipmotion {
namespace {

using froude_krylov::addBandCell;
using froude_krylov::addBandGrid;
using froude_krylov::addDynamicHead;
using froude_krylov::calcPointExp;
using froude_krylov::CellVertex;
using froude_krylov::ClosedOrder;
using froude_krylov::Complex;
using froude_krylov::ElevationSource;
using froude_krylov::ElevationTable;
using froude_krylov::LoadSum;
using froude_krylov::PointSums;
using froude_krylov::PointSumTable;
using froude_krylov::SeaTerms;
using froude_krylov::sumTriangle;
using froude_krylov::sumTriangleFast;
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

  void reset(const Setup& setup) {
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
};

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

// the chunks of an evaluation: runs of the triangles with about equal numbers of triangles
// that reach below the crests (those with work to do); a function of the pose alone
constexpr size_t kChunks = 64;  // the threads meet within 1/64 of the work
using ChunkBounds = std::array<size_t, kChunks + 1>;

ChunkBounds splitTriangles(const HullMesh& mesh, const HullMotion& motion, double bound) {
  // each vertex's height once (a vertex serves about six triangles)
  const Vector3 r_z = motion.R_WB.row(2).transpose();
  thread_local std::vector<double> z;
  z.resize(mesh.vertices.size());
  for (size_t v = 0; v < z.size(); ++v) z[v] = r_z.dot(mesh.vertices[v]);
  thread_local std::vector<char> working;
  working.resize(mesh.triangles.size());
  size_t count = 0;
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    working[i] = std::min({z[t[0]], z[t[1]], z[t[2]]}) + motion.p_WBo.z() < bound ? 1 : 0;
    count += size_t(working[i]);
  }
  ChunkBounds bounds{};
  size_t seen = 0, end = 0;
  for (size_t c = 1; c < kChunks; ++c) {
    while (end < working.size() && kChunks * seen < c * count) seen += size_t(working[end++]);
    bounds[c] = end;
  }
  bounds[kChunks] = working.size();
  return bounds;
}

// one fast evaluation, shared by the threads that sum it: its inputs (built once, then read
// only), its chunks, and each chunk's sum. The caller takes chunks from the front, the helper
// from the back, until they meet: each thread's chunks are contiguous (its vertex and table
// caches shared among them), and the one that started first or runs faster takes more. A
// chunk's sum depends on the chunk alone (Part), and the chunks are added in their order, so
// the load is the same bit for bit whoever sums which chunk, with one thread or two.
class FastEvaluation {
 public:
  // `closed` holds the sea in closed-form order while the evaluation lasts
  FastEvaluation(const HullMesh& mesh, const WaveField& field, const HullMotion& motion,
                 double rho_g, double panel_size, ClosedOrder& closed)
      : motion_(motion),
        snapshot_(field, motion.time),
        snapshot_sea_(snapshot_),
        setup_{snapshot_sea_,
               &closed,
               mesh,
               motion_,
               rho_g,
               panel_size,
               snapshot_.getAmplitudeBound(),
               0.0} {
    if (snapshot_.getTerms().empty()) {  // calm water: no chunk, exactly zero
      open_.store(0);
      return;
    }
    closed.reset(snapshot_sea_);  // the fast path sums the sea in closed-form order
    for (const Term& c : snapshot_.getTerms()) setup_.slope_bound += std::fabs(c.amplitude) * c.k;
    bounds_ = splitTriangles(mesh, motion_, setup_.bound);
  }
  FastEvaluation(const FastEvaluation&) = delete;
  FastEvaluation& operator=(const FastEvaluation&) = delete;

  const HullMotion& getMotion() const { return motion_; }
  // sums chunks with `part` until none is left: from the front or from the back
  void run(Part& part, bool from_front) const {
    bool ready = false;
    size_t c;
    while (take(from_front, c)) {
      if (!ready) part.reset(setup_), ready = true;
      sumTriangles(part, setup_, bounds_[c], bounds_[c + 1], sums_[c]);
    }
  }
  // the load once every chunk is summed: F, M about Bo in W
  LoadSum getTotal() const {
    LoadSum total;
    for (const LoadSum& sum : sums_) {
      total.F_W += sum.F_W;
      total.M_Bo_W += sum.M_Bo_W;
    }
    return total;
  }

 private:
  // the next chunk from the front or the back, if any is left
  bool take(bool from_front, size_t& chunk) const {
    std::uint64_t state = open_.load();
    for (;;) {
      const std::uint64_t front = state >> 32, back = state & 0xffffffffu;
      if (front >= back) return false;
      const std::uint64_t next =
          from_front ? ((front + 1) << 32) | back : (front << 32) | (back - 1);
      if (open_.compare_exchange_weak(state, next)) {
        chunk = size_t(from_front ? front : back - 1);
        return true;
      }
    }
  }

  const HullMotion motion_;
  const WaveSnapshot snapshot_;
  const SeaTerms snapshot_sea_;
  Setup setup_;
  ChunkBounds bounds_{};
  // the chunks [front, back) not taken yet, as front << 32 | back
  mutable std::atomic<std::uint64_t> open_{kChunks};
  mutable std::array<LoadSum, kChunks> sums_;  // each written by the thread that took it
};

// the load's moment and force in B from the sums in W
Vector6 loadInBody(const LoadSum& sum, const HullMotion& motion) {
  Vector6 tau;
  tau << motion.R_WB.transpose() * sum.F_W, motion.R_WB.transpose() * sum.M_Bo_W;
  return tau;
}

bool samePose(const HullMotion& a, const HullMotion& b) {
  return a.time == b.time && a.R_WB == b.R_WB && a.p_WBo == b.p_WBo;
}

}  // namespace

// the load's helper thread (helper_thread.h), the working memory of its chunks, and the one
// evaluation it shares at a time, between prepareLoad and calcLoad (of its owner thread)
class FroudeKrylovLoad::Helper : public HelperThread {
 public:
  explicit Helper(const FroudeKrylovLoad& load) : load_(load) {}
  ~Helper() {
    if (owner_.load() != std::thread::id()) finish();  // the job done before its memory goes
  }
  // the evaluation of `motion` started here: the helper builds it (while the caller computes
  // its other loads) and sums chunks from the back; false if another thread's evaluation
  // holds the helper
  bool start(const HullMotion& motion) {
    if (isOwnedHere()) complete();  // a prepareLoad this thread did not collect
    std::thread::id free;
    if (!owner_.compare_exchange_strong(free, std::this_thread::get_id())) return false;
    motion_ = motion;
    state_.store(kUnbuilt);
    post([this] {
      build();
      evaluation_->run(part_, false);
    });
    return true;
  }
  // the started evaluation of this thread, if it is of `motion`, built
  const FastEvaluation* find(const HullMotion& motion) {
    if (!isOwnedHere() || !samePose(motion_, motion)) return nullptr;
    build();
    return &*evaluation_;
  }
  // the started evaluation's load, once the helper's chunks are done (or done here, if the
  // helper has not begun them); the helper is then free for the next evaluation
  LoadSum complete() {
    finish();  // the job has run: the evaluation is built
    const LoadSum total = evaluation_->getTotal();
    evaluation_.reset();
    owner_.store(std::thread::id());
    return total;
  }

 private:
  enum : int { kUnbuilt, kBuilding, kBuilt };
  // builds the evaluation once, on whichever thread comes first; the other waits for the
  // build (the sea's snapshot and order and the chunks: some 10 us)
  void build() {
    int state = kUnbuilt;
    if (state_.compare_exchange_strong(state, kBuilding)) {
      evaluation_.emplace(*load_.mesh_, *load_.field_, motion_, load_.rho_g_, load_.panel_size_,
                          closed_);
      state_.store(kBuilt, std::memory_order_release);
      return;
    }
    while (state_.load(std::memory_order_acquire) != kBuilt) std::this_thread::yield();
  }
  bool isOwnedHere() const { return owner_.load() == std::this_thread::get_id(); }

  const FroudeKrylovLoad& load_;
  std::atomic<std::thread::id> owner_{};  // the thread whose evaluation is in flight
  HullMotion motion_;                     // its motion
  std::atomic<int> state_{kUnbuilt};
  std::optional<FastEvaluation> evaluation_;  // built by build()
  ClosedOrder closed_;                        // its sea in closed-form order
  Part part_;  // the helper's working memory (or the caller's, if it runs the job)
};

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

namespace {

// WaveLoadOptions::threads resolved to 1 or 2 (wave_load.h)
int resolveThreads(int threads, size_t triangles) {
  if (threads == 1 || threads == 2) return threads;
  if (threads != 0) {
    std::ostringstream out;
    out << "froude_krylov: threads " << threads << " is invalid; allowed: 0 (automatic), 1, 2";
    throw std::invalid_argument(out.str());
  }
  if (const char* value = std::getenv("SHIPMOTION_FK_THREADS")) {
    const std::string text(value);
    if (text == "1") return 1;
    if (text == "2") return 2;
    throw std::invalid_argument("environment variable SHIPMOTION_FK_THREADS: '" + text +
                                "' is invalid; allowed: 1 (one thread), 2 (a helper thread), "
                                "or unset (automatic)");
  }
  return triangles >= kFroudeKrylovThreadTriangles && std::thread::hardware_concurrency() >= 2 ? 2
                                                                                               : 1;
}

}  // namespace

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
  if (resolveThreads(options.threads, mesh_->triangles.size()) == 2) {
    helper_ = std::make_unique<Helper>(*this);
  }
}

FroudeKrylovLoad::~FroudeKrylovLoad() = default;

void FroudeKrylovLoad::prepareLoad(const HullMotion& motion) const {
  if (helper_) helper_->start(motion);
}

Vector6 FroudeKrylovLoad::calcLoad(const HullMotion& motion) const {
  LoadSum sum;
  const FastEvaluation* shared = helper_ ? helper_->find(motion) : nullptr;
  if (!shared && helper_ && helper_->start(motion)) shared = helper_->find(motion);
  thread_local Part part;
  if (shared) {
    shared->run(part, true);
    sum = helper_->complete();
  } else {  // one thread (or the helper in another caller's evaluation): all chunks here
    thread_local ClosedOrder closed;
    const FastEvaluation own(*mesh_, *field_, motion, rho_g_, panel_size_, closed);
    own.run(part, true);
    sum = own.getTotal();
  }
  Vector6 tau = loadInBody(sum, motion);
  if (excitation_) tau += excitation_->calcExcitation(*field_, motion);
  return tau;
}

Vector6 FroudeKrylovLoad::calcLoadReference(const HullMotion& motion) const {
  const WaveSnapshot snapshot(*field_, motion.time);
  LoadSum sum;
  if (!snapshot.getTerms().empty()) {  // calm water: exactly zero
    const SeaTerms snapshot_sea(snapshot);
    const Setup setup{
        snapshot_sea, nullptr, *mesh_, motion, rho_g_, panel_size_, snapshot.getAmplitudeBound(),
        0.0};
    thread_local Part part;
    part.reset(setup);
    sumTriangles(part, setup, 0, mesh_->triangles.size(), sum);
  }
  Vector6 tau = loadInBody(sum, motion);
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
