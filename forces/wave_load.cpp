#include "forces/wave_load.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <limits>
#include <mutex>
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

// int h_w dS over the triangle p from its exponentials (and, fast path, their sums)
DynamicHeadIntegral sumPiece(const Evaluation& ev, const Vector3 p[3], const Complex* const E[3],
                             const Complex* const E2[3], const PointSums* const sums[3]) {
  if (ev.vertices.closed) return sumTriangleFast(*ev.vertices.closed, p, E, E2, sums);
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
    if (hv.closed && froude_krylov::countClosedComponents(*hv.closed, p) < hv.closed->size()) {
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
    addDynamicHead(sumPiece(ev, p, Ep, E2p, Pp), p, ev.rho_g, ev.p_WBo, ev.sum);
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
  const auto horizontal = [](const Vector3& a, const Vector3& b) {
    return std::hypot(a.x() - b.x(), a.y() - b.y());
  };
  const double extent =
      std::max({horizontal(q[0], q[1]), horizontal(q[1], q[2]), horizontal(q[2], q[0])});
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

// the first triangle of the second half: half of the triangles that reach below the crests
// (those with work to do) before it; a function of the pose alone
size_t splitTriangles(const HullMesh& mesh, const HullMotion& motion, double bound) {
  const Vector3 r_z = motion.R_WB.row(2).transpose();
  thread_local std::vector<char> working;
  working.resize(mesh.triangles.size());
  size_t count = 0;
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    double z_min = std::numeric_limits<double>::infinity();
    for (int v : mesh.triangles[i]) z_min = std::min(z_min, r_z.dot(mesh.vertices[v]));
    working[i] = z_min + motion.p_WBo.z() < bound ? 1 : 0;
    count += size_t(working[i]);
  }
  size_t seen = 0, split = 0;
  while (split < working.size() && 2 * seen < count) seen += size_t(working[split++]);
  return split;
}

}  // namespace

// the load's helper thread (helper_thread.h) and the working memory of the half it sums
class FroudeKrylovLoad::Helper : public HelperThread {
 public:
  std::mutex busy;  // held by the one evaluation that uses the helper
  Part part;        // the posted half's working memory, whichever thread sums it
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
    helper_ = std::make_unique<Helper>();
  }
}

FroudeKrylovLoad::~FroudeKrylovLoad() = default;

Vector6 FroudeKrylovLoad::calcLoad(const HullMotion& motion) const {
  return calcLoadOnPath(motion, true);
}

Vector6 FroudeKrylovLoad::calcLoadReference(const HullMotion& motion) const {
  return calcLoadOnPath(motion, false);
}

Vector6 FroudeKrylovLoad::calcLoadOnPath(const HullMotion& motion, bool fast) const {
  const WaveSnapshot snapshot(*field_, motion.time);
  Vector6 tau = Vector6::Zero();
  if (snapshot.getTerms().empty()) {  // calm water: exactly zero
    if (excitation_) tau += excitation_->calcExcitation(*field_, motion);
    return tau;
  }
  const SeaTerms snapshot_sea(snapshot);
  Setup setup{
      snapshot_sea, nullptr, *mesh_, motion, rho_g_, panel_size_, snapshot.getAmplitudeBound(),
      0.0};
  thread_local ClosedOrder closed;
  LoadSum sum;
  if (!fast) {
    thread_local Part part;
    part.reset(setup);
    sumTriangles(part, setup, 0, mesh_->triangles.size(), sum);
  } else {
    closed.reset(snapshot_sea);  // the fast path sums the sea in closed-form order
    setup.closed = &closed;
    for (const Term& c : snapshot.getTerms()) setup.slope_bound += std::fabs(c.amplitude) * c.k;
    // two halves of the triangles, the same whoever sums them, added in this order
    const size_t split = splitTriangles(*mesh_, motion, setup.bound);
    LoadSum second;
    std::unique_lock<std::mutex> helper_lock;
    if (helper_) helper_lock = std::unique_lock<std::mutex>(helper_->busy, std::try_to_lock);
    if (helper_lock.owns_lock()) {
      helper_->post([&] {
        helper_->part.reset(setup);
        sumTriangles(helper_->part, setup, split, mesh_->triangles.size(), second);
      });
      thread_local Part part;
      part.reset(setup);
      sumTriangles(part, setup, 0, split, sum);
      helper_->finish();
    } else {  // one thread (or the helper busy with another caller): one cache for both
      thread_local Part part;
      part.reset(setup);
      sumTriangles(part, setup, 0, split, sum);
      sumTriangles(part, setup, split, mesh_->triangles.size(), second);
    }
    sum.F_W += second.F_W;
    sum.M_Bo_W += second.M_Bo_W;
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
