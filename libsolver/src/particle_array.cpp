// The particle pass in Layout::Element (particle.hpp): array-RQMC per element. The paths of
// an array walk a generation at a time. Births take their path's point, as in the path
// layout; afterwards a generation's diffuse hits on a surface are sorted along a Hilbert
// curve of their triangle's barycentric coordinates and matched to that surface's next
// points of a 4-dimensional sequence, sorted by their first coordinate: the k-th hit in
// curve order takes the k-th point in that order (Lécot's and L'Ecuyer's array-RQMC), and
// its roulette and direction come from the point's other three coordinates. Every surface's
// bounces are then a low-dimensional quadrature of their own, whatever the generation:
// docs/RESULTS.md section 7 measures what that gains.
//
// Determinism: births and casts depend on their walker alone, the order of a generation is
// a sort by (surface, curve position, place among the walkers, whose order does not depend
// on the threads either), a surface's points are the consecutive ones of
// its own block of the sequence, and the tallies are integer sums: the same result for any
// thread count.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/qmc/hilbert.hpp"
#include "qmcrad/solver/particle.hpp"

#include "emitters/emitters.hpp"
#include "parallel.hpp"
#include "power.hpp"
#include "power_table.hpp"
#include "radix_sort.hpp"
#include "sampling.hpp"
#include "walk_step.hpp"

namespace qmcrad::solver {

using scene::Vec3;

namespace {

// Casts per batch handed to RayCaster::intersect (as the path layout's wave).
constexpr std::size_t kBatch = 64;

// The curve a generation's hits on a surface are sorted along: 1024 cells a side of their
// triangle's barycentric (u, v), far finer than the hits an element gets in a generation.
constexpr unsigned kCurveBits = 10;

// A walker is a particle alone (112 bytes): its surface, while it waits for its point,
// is in its key.
using Walker = detail::Particle;

constexpr std::uint64_t kEnded = ~std::uint64_t{0};  // a walker's key once it has ended

// One trace_arrays call: its arrays part by part, each a generation at a time, every step
// on the run's threads, each thread on a contiguous share of the walkers or runs.
class ArrayRun {
 public:
  ArrayRun(const ParticlePass& pass, const scene::RayCaster& caster, const detail::Emitters& emitters,
           const qmc::Sequence& sequence, const WalkOptions& walk, unsigned threads)
      : pass_(pass), s_(pass.scene()), caster_(caster), emitters_(emitters), sequence_(sequence), step_(pass.scene(), walk),
        threads_(std::max(1u, threads)), bounces_(bounce_points(sequence)), partial_(threads_), kept_until_(threads_) {
    for (Tallies& t : partial_) t.resize(pass.surfaces());
  }

  // Paths [begin, end), within one array: births, then generations until every walk ended.
  void trace_part(std::uint64_t begin, std::uint64_t end) {
    begin_ = begin;
    used_.assign(pass_.surfaces(), 0);
    births(end - begin);
    while (!walkers_.empty()) {
      cast_generation();
      order_generation();
      draw_points();
      bounce_generation();
    }
  }

  void add_into(Tallies& tallies) const {
    if (tallies.incoming.empty()) tallies.resize(pass_.surfaces());
    for (const Tallies& t : partial_) tallies += t;
  }

 private:
  // The bounces' points: a 4-dimensional sequence of the run's kind and seed. Surface s's
  // points in the array part that starts at path f are the consecutive ones from index
  // block(s, f) x 2^32 on (a surface takes far fewer than 2^32 points in an array), the
  // block hashed from (seed, s, f) for every kind. For an unrandomised kind that is a
  // digital shift of its first points per surface: with one block shared by every surface
  // (as RenderPark's per-patch sequences) a surface hit once a generation took plain
  // Sobol's point 0 every time, which survives every roulette along the normal (4.5 rays
  // a path for 2 with Halton on 3072 elements; ElementLayout.FewHitsASurfaceStayUnbiased).
  static qmc::Sequence bounce_points(const qmc::Sequence& sequence) {
    qmc::SequenceOptions so = sequence.options();
    so.dims = 4;
    so.points = 0;
    so.native_limit = 0;
    so.padding = qmc::Padding::None;
    if (so.kind == qmc::SequenceKind::Hammersley) so.kind = qmc::SequenceKind::Halton;  // a point set has no blocks
    return qmc::Sequence(so);
  }
  std::uint64_t block(std::uint32_t surface) const {
    const std::uint64_t b = qmc::hash_words(bounces_.options().seed, surface, begin_) >> 33;
    return (b << 32) + used_[surface];
  }

  // A thread's contiguous share of [0, size).
  std::pair<std::size_t, std::size_t> share(unsigned id, std::size_t size) const {
    return {size * id / threads_, size * (id + 1) / threads_};
  }

  // Births, from the path's own point (the path layout's start: emitter, point, direction).
  void births(std::uint64_t n) {
    walkers_.resize(n);
    detail::run_threads(threads_, [&](unsigned id) {
      Tallies& out = partial_[id];
      const auto [lo, hi] = share(id, n);
      std::array<double, 4> u{};
      qmc::SequenceCursor cursor(sequence_, 4);  // consecutive paths: the stepping cursor
      for (std::size_t k = lo; k < hi; ++k) {
        Walker& w = walkers_[k];
        cursor.seek(begin_ + k);
        cursor.coordinates(0, u);
        const detail::PowerTable::Start st = pass_.power_table().pick(u[0]);
        const detail::Emission e = emitters_.emit(st.ref, st.r, u[1], u[2], u[3]);
        step_.start(w, e, st.power, out);
        if (e.cosine) w.d = detail::cosine_direction(w.n, u[2], u[3]);
      }
    });
  }

  // Casts every walker's ray; a mirror's reflection is cast again at once. A diffuse
  // landing deposits, and the walker waits for its point (keyed), or ends at the cap.
  void cast_generation() {
    keys_.assign(walkers_.size(), kEnded);
    detail::run_threads(threads_, [&](unsigned id) {
      Tallies& out = partial_[id];
      const auto [lo, hi] = share(id, walkers_.size());
      std::vector<std::size_t> live;
      std::vector<scene::Ray> rays;
      std::vector<scene::Hit> hits(kBatch);
      for (std::size_t at = lo; at < hi; at += kBatch) {
        live.clear();
        for (std::size_t k = at; k < std::min(hi, at + kBatch); ++k) live.push_back(k);
        while (!live.empty()) {
          rays.clear();
          for (const std::size_t k : live) {
            Walker& w = walkers_[k];
            if (w.triangle != kNoTriangle) w.p = detail::inset(s_, w.triangle, w.p, caster_.epsilon());
            rays.push_back(caster_.spawn(w.p, w.n, w.d));
          }
          caster_.intersect(rays, std::span(hits.data(), rays.size()));
          std::size_t kept = 0;
          for (std::size_t j = 0; j < live.size(); ++j) {
            Walker& w = walkers_[live[j]];
            const scene::Hit& hit = hits[j];
            // A pane's choice: this layout's points are the surfaces', so the number is the
            // path's own, hashed from its index and segment (the same for any thread count).
            auto choice = [&] {
              return qmc::fixed_to_double(
                  qmc::hash_words(qmc::mix64(bounces_.options().seed ^ detail::salt::kPane), begin_ + live[j], w.segment));
            };
            const detail::WalkStep::Arrival a = step_.arrive(w, hit, out, choice);
            if (a == detail::WalkStep::Arrival::Onward) live[kept++] = live[j];  // cast again in this loop
            if (a != detail::WalkStep::Arrival::Diffuse) continue;
            const std::uint32_t surface = pass_.surface_of(hit.triangle, hit.back_face, hit.u, hit.v);
            detail::add(out.incoming[surface], w.power);
            if (step_.capped(w, out)) continue;
            keys_[live[j]] = (std::uint64_t{surface} << 32) | qmc::hilbert_index(hit.u, hit.v, kCurveBits);
          }
          live.resize(kept);
        }
      }
    });
  }

  // The generation's order: by surface (a counting sort), then along the curve (each
  // surface's run sorted on its own, in draw_points); equal keys in walker order, which
  // does not depend on the threads either.
  void order_generation() {
    const std::size_t surfaces = pass_.surfaces();
    starts_.assign(surfaces + 1, 0);
    for (const std::uint64_t key : keys_)
      if (key != kEnded) ++starts_[(key >> 32) + 1];
    for (std::size_t k = 0; k < surfaces; ++k) starts_[k + 1] += starts_[k];
    items_.resize(starts_[surfaces]);
    fill_ = starts_;
    for (std::size_t k = 0; k < walkers_.size(); ++k)
      if (keys_[k] != kEnded) items_[fill_[keys_[k] >> 32]++] = (keys_[k] << 32) | k;
    runs_.clear();
    run_surface_.clear();
    for (std::size_t k = 0; k < surfaces; ++k)
      if (starts_[k + 1] > starts_[k]) {
        runs_.push_back(starts_[k]);
        run_surface_.push_back(static_cast<std::uint32_t>(k));
      }
    runs_.push_back(items_.size());
  }

  // Each surface's run sorted along the curve and matched to the surface's next points,
  // sorted by their first coordinate: the k-th walker in curve order takes the k-th point.
  void draw_points() {
    draws_.resize(walkers_.size());
    detail::run_threads(threads_, [&](unsigned id) {
      const auto [lo, hi] = share(id, runs_.size() - 1);
      qmc::SequenceCursor cursor(bounces_);
      std::vector<std::array<double, 4>> points;
      std::vector<std::uint64_t> rank;  // (first coordinate's bits, point)
      std::vector<std::uint64_t> scratch;
      for (std::size_t r = lo; r < hi; ++r) {
        const std::size_t a = runs_[r], b = runs_[r + 1];
        // (curve position << 32) | walker, filled in walker order: sorted by the position.
        detail::sort_by_bits(std::span(items_.data() + a, b - a), 32, 2 * kCurveBits, scratch);
        const std::uint64_t from = block(run_surface_[r]);
        points.resize(b - a);
        rank.resize(b - a);
        for (std::size_t k = 0; k < points.size(); ++k) {
          cursor.seek(from + k);  // consecutive: one XOR a dimension for the Sobol kinds
          cursor.coordinates(0, points[k]);
          // The first coordinate's bits (a non-negative double's order is its bits'), to
          // 2^-32, above the point's place in the run: one integer sort.
          rank[k] = (std::bit_cast<std::uint64_t>(points[k][0]) >> 20 << 20) | k;
        }
        detail::sort_by_bits(rank, 20, 44, scratch);
        for (std::size_t k = a; k < b; ++k) {
          const std::array<double, 4>& u = points[rank[k - a] & 0xFFFFF];
          draws_[items_[k] & 0xFFFFFFFF] = {u[1], u[2], u[3]};
        }
      }
    });
    for (std::size_t r = 0; r + 1 < runs_.size(); ++r) used_[run_surface_[r]] += runs_[r + 1] - runs_[r];
  }

  // The termination and the next direction, walker by walker (in order: no walker waits
  // on memory), and the walkers that go on, compacted.
  void bounce_generation() {
    detail::run_threads(threads_, [&](unsigned id) {
      Tallies& out = partial_[id];
      const auto [lo, hi] = share(id, walkers_.size());
      std::size_t kept = lo;
      for (std::size_t k = lo; k < hi; ++k) {
        if (keys_[k] == kEnded) continue;
        Walker& w = walkers_[k];
        std::array<double, 3> u = draws_[k];
        if (!step_.bounce(w, step_.reflectance(w), u[0], out)) continue;
        w.d = detail::cosine_direction(w.n, u[1], u[2]);
        walkers_[kept++] = w;
      }
      kept_until_[id] = kept;
    });
    // Each thread's kept walkers sit at the start of its share: close the gaps.
    std::size_t size = 0;
    for (unsigned id = 0; id < threads_; ++id) {
      const std::size_t lo = share(id, walkers_.size()).first;
      std::move(walkers_.begin() + static_cast<std::ptrdiff_t>(lo),
                walkers_.begin() + static_cast<std::ptrdiff_t>(kept_until_[id]),
                walkers_.begin() + static_cast<std::ptrdiff_t>(size));
      size += kept_until_[id] - lo;
    }
    walkers_.resize(size);
  }

  const ParticlePass& pass_;
  const scene::Scene& s_;
  const scene::RayCaster& caster_;
  const detail::Emitters& emitters_;
  const qmc::Sequence& sequence_;
  const detail::WalkStep step_;
  const unsigned threads_;
  const qmc::Sequence bounces_;
  std::vector<Tallies> partial_;
  std::uint64_t begin_ = 0;  // the array part's first path
  std::vector<Walker> walkers_;
  std::vector<std::uint64_t> used_;  // points a surface has taken in this array part
  std::vector<std::uint64_t> keys_;  // per walker: (surface << 32) | curve position, or kEnded
  // A walker waiting for its point, in its surface's run: (curve position << 32) | walker,
  // so that one integer sort orders a run along the curve, equal positions by walker.
  std::vector<std::uint64_t> items_;
  std::vector<std::uint32_t> run_surface_;    // the surface of each run
  std::vector<std::size_t> starts_, fill_;    // where each surface's items start (a counting sort)
  std::vector<std::size_t> runs_;             // where each surface's run of items starts, for the surfaces hit
  std::vector<std::array<double, 3>> draws_;  // per walker: its roulette's and direction's coordinates
  std::vector<std::size_t> kept_until_;
};

}  // namespace

void ParticlePass::trace_arrays(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count,
                                unsigned threads, Tallies& tallies) const {
  if (!termination_info(walk.termination).element_layout)
    throw std::invalid_argument("the element layout walks roulette and truncated walks only, not " +
                                std::string(termination_name(walk.termination)));
  if (sequence.dims() < 4) throw std::invalid_argument("the element layout needs a sequence of 4 dimensions at least");
  if (qmc::sequence_info(sequence.options().kind).randomisation == qmc::Randomisation::StreamOffset)
    throw std::invalid_argument(std::string(qmc::sequence_info(sequence.options().kind).name) +
                                ": the element layout takes each surface's points from a block of its own, far past a "
                                "2^31-element stream (use random or a low-discrepancy kind)");
  ArrayRun run(*this, caster_, *emitters_, sequence, walk, threads);
  for (std::uint64_t begin = first; begin < first + count;) {
    const std::uint64_t end = std::min(first + count, (begin / kArrayPaths + 1) * kArrayPaths);
    run.trace_part(begin, end);
    begin = end;
  }
  run.add_into(tallies);
}

}  // namespace qmcrad::solver
