#include "forces/wave_load.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "forces/froude_krylov_closed_sum.h"
#include "forces/froude_krylov_integrals.h"
#include "forces/froude_krylov_mesh_sum.h"
#include "forces/helper_thread.h"
#include "forces/hull_load_force.h"

namespace shipmotion {
namespace {

using froude_krylov::calcPointExp;
using froude_krylov::ClosedOrder;
using froude_krylov::Complex;
using froude_krylov::LoadSum;
using froude_krylov::Part;
using froude_krylov::SeaTerms;
using froude_krylov::Setup;
using froude_krylov::sumTriangle;
using froude_krylov::sumTriangles;
using Term = WaveSnapshot::Term;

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
