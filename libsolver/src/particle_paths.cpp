// The particle pass in Layout::Path (particle.hpp): path i takes point i of one (2M + 4)-
// dimensional sequence. The pass's hot loop (docs/BENCHMARKS.md measures it against the
// ray-casting ceiling), in three parts:
//  - PathRun: what a run's threads share (the pass's parts, the walk, the range of paths
//    handed out in blocks, the pilot, the caller's tallies);
//  - Deposits: one thread's deposits, into the way chosen once per run (its own dense
//    tallies, a buffer flushed into the caller's, or a pilot's cells);
//  - PathWalker: one thread's wave of paths in flight, each one segment at a time: the
//    wave's rays are cast together (RayCaster::intersect on a batch) and the paths' own
//    work between casts does not wait on one another's. Paths start in index order, each
//    a sequence point; a path's arithmetic does not depend on the wave, and the tallies
//    are integer sums, so the result is the same for any wave, block or thread count.

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/refine.hpp"
#include "qmcrad/solver/walk.hpp"

#include "emitters/emitters.hpp"
#include "parallel.hpp"
#include "power.hpp"
#include "power_table.hpp"
#include "sampling.hpp"
#include "walk_step.hpp"

namespace qmcrad::solver {

using scene::Vec3;

namespace {

using detail::add;

// Paths per work block handed to a thread: large enough that the atomic fetch is noise,
// small enough that two threads finish together. Blocks do not change any result.
constexpr std::uint64_t kBlock = 256;
// Paths in flight per thread (a wave): enough that their casts and their own work overlap,
// few enough that their state stays in the first-level cache.
constexpr std::uint32_t kWave = 64;
// Coordinates a path holds at a time: kWindow for walks that use many, kShortWindow (the
// light, its point, its direction and four bounces) for walks that mostly end early.
constexpr std::uint32_t kShortWindow = 12;
constexpr std::uint32_t kWindow = 24;
// Deposits a thread buffers before adding them to the shared tallies (under a lock):
// 2 MB per thread, whatever the scene's size. Integer sums do not depend on the order.
constexpr std::size_t kFlush = std::size_t{1} << 16;

struct Deposit {
  std::uint32_t surface;
  std::uint32_t slot;  // with a sky basis: the basis tally's index (k surfaces + surface)
  std::array<std::uint64_t, 3> power;
};

// What a run's threads share.
struct PathRun {
  PathRun(const ParticlePass& pass, const scene::RayCaster& caster, const detail::Emitters& emitters, const ElementMesh* elements,
          const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count, TallyTotals& totals,
          Tallies* tallies, Pilot* pilot);

  const ParticlePass& pass;
  const scene::Scene& s;
  const scene::RayCaster& caster;
  const detail::Emitters& emitters;
  const ElementMesh* elements;
  const qmc::Sequence& sequence;
  const WalkOptions& walk;
  const detail::WalkStep step;
  const bool discrete;
  std::uint32_t dims;
  // Coordinates a walker holds at a time: truncated and hybrid walks use most of theirs,
  // fetched at once; most roulette walks end within the first few bounces.
  std::uint32_t held;
  std::uint32_t native;  // the sequence's own dimensions: past them, padding
  std::uint64_t first, count, blocks;
  std::atomic<std::uint64_t> next_block{0};
  TallyTotals& totals;  // the caller's
  Tallies* tallies;     // the caller's per-surface tallies (the same object as totals), or null: a pilot
  std::mutex merge;     // guards tallies' per-surface sums and the pilot
  Pilot* pilot;
  // Per thread at most 2 MB besides the caller's tallies: a small scene's threads keep
  // their own per-surface tallies (48 bytes a surface, in cache), summed at the end; a
  // large scene's threads buffer deposits and add them to the caller's tallies under a
  // lock when the buffer fills, and keep only counts and totals. Either way the sums are
  // the same integers.
  bool dense = false;
  // A pilot's threads keep every possible cell densely (no sorting) when they fit
  // pilot->dense_bytes (64 MB) each: surface s's 4^depth_of cells from first_cell[s]. Cells
  // are at least 2^-18 of the scene's area (pilot_depths), so that is every scene of up to
  // about 5 10^5 triangles; larger ones buffer raw deposits, sorted and summed into sparse
  // cells.
  bool dense_pilot = false;
  std::vector<std::size_t> first_cell;
  unsigned depth = 0;
  // A pilot's scalar per hit: the reflected radiance it adds, summed over the channels,
  // up to a constant (each channel's unit is its own S_c / N).
  std::array<double, 3> ratio{};

  // The corners of element e of triangle t (element_of: without an element mesh, the
  // triangle): where a discrete walk starts again.
  std::array<Vec3, 3> element_points(std::uint32_t t, std::uint32_t e) const {
    const Vec3 a = s.vertex(t, 0), b = s.vertex(t, 1), c = s.vertex(t, 2);
    if (!elements) return {a, b, c};
    const auto w = element_corners(elements->elements()[e]);
    std::array<Vec3, 3> out;
    for (std::size_t k = 0; k < 3; ++k) out[k] = w[k][0] * a + w[k][1] * b + w[k][2] * c;
    return out;
  }
};

PathRun::PathRun(const ParticlePass& ps, const scene::RayCaster& rc, const detail::Emitters& em, const ElementMesh* mesh,
                 const qmc::Sequence& seq, const WalkOptions& wo, std::uint64_t from, std::uint64_t n, TallyTotals& sums,
                 Tallies* into, Pilot* cells)
    : pass(ps), s(ps.scene()), caster(rc), emitters(em), elements(mesh), sequence(seq), walk(wo), step(ps.scene(), wo),
      discrete(wo.termination == Termination::Discrete), dims(walk_dimensions(wo.bounces, discrete)),
      held(wo.termination == Termination::Truncated || wo.termination == Termination::Hybrid ? kWindow : kShortWindow),
      native(seq.native_dims()), first(from), count(n), blocks((n + kBlock - 1) / kBlock), totals(sums), tallies(into),
      pilot(cells) {
  if (walk.termination == Termination::Hybrid && !(walk.weight_window > 0 && walk.weight_window <= 1))
    throw std::invalid_argument("a hybrid walk's weight window must be in (0, 1], not " + std::to_string(walk.weight_window));
  if (sequence.dims() < dims)
    throw std::invalid_argument("the sequence has " + std::to_string(sequence.dims()) + " dimensions; " +
                                std::to_string(walk.bounces) + " bounces need " + std::to_string(dims));
  if (tallies && tallies->incoming.empty())
    tallies->resize(pass.surfaces(), pass.basis_functions());  // (trace() checked a given size)
  dense = !pilot && pass.surfaces() * (1 + pass.basis_functions()) * sizeof(std::array<Tally, 3>) <= kFlush * sizeof(Deposit);
  if (!pilot) return;
  const scene::Color total = pass.total_power();
  const double top = std::max(total.max(), 1e-300);
  ratio = {total.r / top, total.g / top, total.b / top};
  depth = pilot->depth;
  const SurfaceMap& map = pass.surface_map();
  first_cell.assign(map.size() + 1, 0);
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
    const std::size_t cells_of = std::size_t{1} << (2 * pilot->depth_of(t));
    first_cell[t + 1] = cells_of;
    if (map.has_back(t)) first_cell[map.back(t) + 1] = cells_of;
  }
  for (std::size_t k = 0; k + 1 < first_cell.size(); ++k) first_cell[k + 1] += first_cell[k];
  dense_pilot = first_cell.back() <= pilot->dense_bytes / sizeof(PilotCell);
}

// One thread's deposits, the way the run chose: dense per-surface tallies of its own (out),
// a buffer added to the caller's tallies when full, or a pilot's cells (dense, or raw
// deposits folded into this thread's sorted cells); flush() hands over what is buffered.
class Deposits {
 public:
  Deposits(PathRun& run, Tallies& out) : run_(run), out_(out), basis_(run.pass.basis() != nullptr) {
    if (run.dense)
      out.resize(run.pass.surfaces(), run.pass.basis_functions());
    else if (run.dense_pilot)
      cells_.resize(run.first_cell.back());
    else if (run.pilot)
      raw_.reserve(kFlush);
    else
      buffer_.reserve(kFlush);
  }

  // A hit on element e (element_of) of triangle t, its back side or not, at barycentric (hu,
  // hv), of a particle of the basis function whose tallies start at offset (a sky basis's).
  void add(std::uint32_t t, std::uint32_t e, bool back, double hu, double hv, const std::array<std::uint64_t, 3>& power,
           std::uint32_t offset) {
    if (run_.pilot) return add_to_pilot(t, back, hu, hv, power);
    const std::uint32_t surface = run_.pass.surface_of_element(e, back);
    if (run_.dense) {
      detail::add(out_.incoming[surface], power);
      if (basis_) detail::add(out_.basis[offset + surface], power);
      return;
    }
    buffer_.push_back({surface, offset + surface, power});
    if (buffer_.size() == kFlush) flush();
  }

  void flush() {
    if (run_.dense_pilot) {  // the cells hit, in key order (surface, then path: the index order)
      std::size_t n = 0;
      for (std::size_t k = 0; k < cells_.size(); ++k)
        if (cells_[k].hits) cells_[n++] = cells_[k];
      cells_.resize(n);
      const std::lock_guard<std::mutex> lock(run_.merge);
      run_.pilot->merge(std::move(cells_));
      cells_.clear();
      return;
    }
    if (run_.pilot) {
      fold();
      const std::lock_guard<std::mutex> lock(run_.merge);
      run_.pilot->merge(std::move(cells_));
      cells_.clear();
      return;
    }
    const std::lock_guard<std::mutex> lock(run_.merge);
    for (const Deposit& d : buffer_) detail::add(run_.tallies->incoming[d.surface], d.power);
    if (basis_)
      for (const Deposit& d : buffer_) detail::add(run_.tallies->basis[d.slot], d.power);
    buffer_.clear();
  }

 private:
  void add_to_pilot(std::uint32_t t, bool back, double hu, double hv, const std::array<std::uint64_t, 3>& power) {
    const unsigned depth = run_.depth;
    Barycentric w{1 - hu - hv, hu, hv};
    std::uint64_t path = 0;
    const unsigned own = run_.pilot->depth_of(t);
    for (unsigned l = 0; l < own; ++l) path = (path << 2) | descend(w);
    path <<= 2 * (depth - own);  // keys laid out at the pilot's depth
    const std::uint64_t side = run_.pass.surface_map().surface(t, back);
    const scene::Color& rho = run_.s.material_of(t).reflectance;
    const double q = rho.r * run_.ratio[0] * static_cast<double>(power[0]) +
                     rho.g * run_.ratio[1] * static_cast<double>(power[1]) +
                     rho.b * run_.ratio[2] * static_cast<double>(power[2]);
    const auto scalar = static_cast<std::uint64_t>(q) >> kPilotScalarShift;  // (refine.hpp)
    const std::uint64_t key = (side << (2 * depth)) | path;
    if (run_.dense_pilot) {
      PilotCell& c = cells_[run_.first_cell[side] + (path >> (2 * (depth - own)))];
      c.key = key;
      ++c.hits;
      for (std::size_t k = 0; k < 3; ++k) c.power[k] += power[k];
      c.square += detail::squared(scalar);
      return;
    }
    raw_.push_back({key, 1, {power[0], power[1], power[2]}, detail::squared(scalar)});
    // Folded when as many as the cells: each merge's cost is paid by as many new deposits
    // (n log n in all), and the buffer is at most the cells' size.
    if (raw_.size() >= std::max(kFlush, cells_.size())) fold();
  }

  // The raw deposits into this thread's sorted cells.
  void fold() {
    combine_cells(raw_);
    merge_cells(cells_, raw_, scratch_);
    raw_.clear();
  }

  PathRun& run_;
  Tallies& out_;
  bool basis_;  // the pass keeps a sky basis's tallies too
  std::vector<Deposit> buffer_;
  std::vector<PilotCell> raw_, cells_, scratch_;  // a pilot's: deposits, this thread's sorted cells
};

// One thread's paths, a wave of them in flight (see the file's comment).
class PathWalker {
 public:
  PathWalker(PathRun& run, Tallies& out)
      : run_(run), out_(out), deposits_(run, out), wave_(kWave), hits_(kWave), first_window_(std::min(run.dims, run.held)),
        cursor_(run.sequence, first_window_) {
    live_.reserve(kWave), next_.reserve(kWave), rays_.reserve(kWave);
    for (std::uint32_t k = kWave; k-- > 0;) idle_.push_back(k);
  }

  void run() {
    while (true) {
      const std::size_t started = live_.size();
      fill();
      births(started);
      if (live_.empty()) break;
      cast();
      advance();
    }
    deposits_.flush();
  }

 private:
  struct Walker : detail::Particle {
    std::uint64_t index;         // the path's sequence point
    std::uint32_t base, filled;  // u holds coordinates base .. base + filled - 1
    std::uint32_t offset;        // a sky basis's: its function's first tally (k surfaces)
    bool diffuse;                // the next direction is cosine-distributed from (u1, u2)
    double u1, u2;
    std::array<double, kWindow> u;
  };

  // Fills the wave's idle walkers with the next paths of the blocks, each with its first
  // window of coordinates (from a cursor stepping those dimensions only).
  void fill() {
    while (!idle_.empty() && more_) {
      if (at_ == end_) {
        const std::uint64_t b = run_.next_block.fetch_add(1);
        if (b >= run_.blocks) {
          more_ = false;
          break;
        }
        at_ = run_.first + b * kBlock;
        end_ = std::min(run_.first + run_.count, at_ + kBlock);
      }
      const std::uint32_t k = idle_.back();
      idle_.pop_back();
      Walker& w = wave_[k];
      w.index = at_++;
      cursor_.seek(w.index);
      w.base = 0;
      w.filled = first_window_;
      cursor_.coordinates(0, std::span(w.u.data(), first_window_));
      live_.push_back(k);
    }
  }

  // The new paths' emitters, starts and powers, in stages each over all of them: in a
  // large scene each stage's reads miss the cache (the power table's cell, its entry, the
  // emitter's record, what that points to); fetched a stage ahead, the paths' misses
  // overlap instead of following one another.
  void births(std::size_t started) {
    const detail::PowerTable& table = run_.pass.power_table();
    const detail::Emitters& emitters = run_.emitters;
    for (std::size_t j = started; j < live_.size(); ++j) table.prefetch_cell(wave_[live_[j]].u[0]);
    for (std::size_t j = started; j < live_.size(); ++j) table.prefetch_emitter(wave_[live_[j]].u[0]);
    for (std::size_t j = started; j < live_.size(); ++j) {
      const detail::PowerTable::Start& st = picked_[j - started] = table.pick(wave_[live_[j]].u[0]);
      emitters.prefetch(st.ref, 0);
    }
    for (std::size_t j = started; j < live_.size(); ++j) emitters.prefetch(picked_[j - started].ref, 1);
    for (std::size_t j = started; j < live_.size(); ++j) {
      Walker& w = wave_[live_[j]];
      const detail::PowerTable::Start& st = picked_[j - started];
      const detail::Emission e = emitters.emit(st.ref, st.r, w.u[1], w.u[2], w.u[3]);  // inset in cast()
      run_.step.start(w, e, st.power, out_);
      w.offset = 0;
      if (run_.pass.basis())  // the direction the particle comes from: -d
        w.offset =
            run_.pass.basis_function(st.ref.index, st.ref.kind, -1.0 * e.d) * static_cast<std::uint32_t>(run_.pass.surfaces());
      w.diffuse = e.cosine;
      w.u1 = w.u[2];
      w.u2 = w.u[3];
    }
  }

  // The wave's next rays, in loops whose iterations are independent (the processor
  // overlaps them): the starts moved off the triangles' edges, the directions, the rays.
  void cast() {
    const scene::Scene& s = run_.s;
    const scene::RayCaster& caster = run_.caster;
    for (const std::uint32_t k : live_)
      if (wave_[k].triangle != kNoTriangle) wave_[k].p = detail::inset(s, wave_[k].triangle, wave_[k].p, caster.epsilon());
    detail::DirectionPairs pairs;
    for (const std::uint32_t k : live_)
      if (wave_[k].diffuse) pairs.add(&wave_[k].d, wave_[k].n, wave_[k].u1, wave_[k].u2);
    pairs.flush();
    rays_.clear();
    for (const std::uint32_t k : live_) rays_.push_back(caster.spawn(wave_[k].p, wave_[k].n, wave_[k].d));
    caster.intersect(rays_, std::span(hits_.data(), rays_.size()));
  }

  // Every live walker's step on its hit; those that go on stay in ray order.
  void advance() {
    const scene::Scene& s = run_.s;
    // A large scene's per-triangle data is out of cache: fetched for the whole wave
    // before the first step needs it.
    for (std::size_t j = 0; j < live_.size(); ++j)
      if (hits_[j].hit()) {
        __builtin_prefetch(&s.triangle_material()[hits_[j].triangle]);
        __builtin_prefetch(s.two_sided().data() + hits_[j].triangle);
      }
    next_.clear();
    for (std::size_t j = 0; j < live_.size(); ++j) {
      if (step(wave_[live_[j]], hits_[j]))
        next_.push_back(live_[j]);
      else
        idle_.push_back(live_[j]);
    }
    live_.swap(next_);
  }

  // Walker w's ray found hit: deposits, and true when the walk goes on (w holds its next
  // segment's start, and its direction or the coordinates of a cosine-distributed one).
  bool step(Walker& w, const scene::Hit& hit) {
    // Segment s used u(2s+2), u(2s+3) for its direction; segment s+1 uses the next two (a
    // discrete walk: u(4s+4), u(4s+5) for its start on the element, then two).
    const std::uint32_t du = run_.discrete ? 4 * w.segment + 6 : 2 * w.segment + 4;
    scene::Color rho;
    // A pane's choice (arrive) takes the next segment's first direction coordinate, which a
    // specular segment's fixed direction leaves unused.
    auto choice = [&] {
      need(w, du, du + 1);
      return coordinate(w, du);
    };
    switch (run_.step.arrive(w, hit, out_, choice, &rho)) {
      case detail::WalkStep::Arrival::Ended: return false;
      case detail::WalkStep::Arrival::Onward: w.diffuse = false; return true;
      case detail::WalkStep::Arrival::Diffuse: break;
    }
    const std::uint32_t t = hit.triangle;
    const std::uint32_t e = run_.pass.element_of(t, hit.u, hit.v);
    deposits_.add(t, e, hit.back_face, hit.u, hit.v, w.power, w.offset);
    if (run_.step.capped(w, out_)) return false;
    need(w, run_.discrete ? du - 2 : du, du + 2);
    double u1 = coordinate(w, du);
    const double u2 = coordinate(w, du + 1);
    if (!run_.step.bounce(w, rho, u1, out_)) return false;
    if (run_.discrete)  // a new start from the two coordinates before the direction's
      detail::WalkStep::restart(w, run_.element_points(t, e), coordinate(w, du - 2), coordinate(w, du - 1));
    w.diffuse = true;
    w.u1 = u1;
    w.u2 = u2;
    return true;
  }

  // Coordinates from <= j < to of walker w's point (to - from <= held): the window holds
  // them afterwards. Walks that outlive the first window (long roulette walks, high M)
  // fetch the next from the point at random. A window stops at the sequence's native
  // dimensions: the padding past them costs two hashes a coordinate, and only the walks
  // that outlive the native bounces read it.
  void need(Walker& w, std::uint32_t from, std::uint32_t to) const {
    if (from >= w.base && to <= w.base + w.filled) return;
    w.base = from;
    w.filled = std::min(run_.dims - from, run_.held);
    if (to <= run_.native) w.filled = std::min(w.filled, run_.native - from);
    run_.sequence.coordinates(w.index, from, std::span(w.u.data(), w.filled));
  }
  static double coordinate(const Walker& w, std::size_t j) { return w.u[j - w.base]; }

  PathRun& run_;
  Tallies& out_;
  Deposits deposits_;
  std::vector<Walker> wave_;
  std::vector<std::uint32_t> live_, next_;  // the walkers in flight, in ray order
  std::vector<std::uint32_t> idle_;         // free walkers
  std::vector<scene::Ray> rays_;
  std::vector<scene::Hit> hits_;
  std::array<detail::PowerTable::Start, kWave> picked_{};  // the emitters of the paths a wave starts
  std::uint32_t first_window_;
  qmc::SequenceCursor cursor_;
  std::uint64_t at_ = 0, end_ = 0;  // the current block's next path, and its end
  bool more_ = true;
};

}  // namespace

void ParticlePass::trace_paths(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count,
                               unsigned threads, TallyTotals& totals, Tallies* tallies, Pilot* pilot) const {
  PathRun run(*this, caster_, *emitters_, elements_, sequence, walk, first, count, totals, tallies, pilot);
  threads = std::max(1u, threads);
  std::vector<Tallies> partial(threads);
  detail::run_threads(threads, [&](unsigned id) { PathWalker(run, partial[id]).run(); });
  // A dense run's threads hold per-surface tallies of their own; the others only totals
  // (their deposits went to the caller's tallies, or to the pilot, as they were made).
  for (const Tallies& t : partial)
    if (run.dense)
      *tallies += t;
    else
      totals += t;
}

}  // namespace qmcrad::solver
