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
#include "parallel.hpp"
#include "power.hpp"
#include "radix_sort.hpp"
#include "sampling.hpp"

namespace qmcrad::solver {

using scene::Vec3;

namespace {

using detail::add;
using detail::add_diff;
using detail::scaled;
using detail::zero;

// Casts per batch handed to RayCaster::intersect (as the path layout's wave).
constexpr std::size_t kBatch = 64;

// The curve a generation's hits on a surface are sorted along: 1024 cells a side of their
// triangle's barycentric (u, v), far finer than the hits an element gets in a generation.
constexpr unsigned kCurveBits = 10;

struct Walker {
  Vec3 p, n, d;  // where it is, the side it is on, its next direction
  std::array<std::uint64_t, 3> power;
  std::uint32_t triangle, surface, segment;
};

constexpr std::uint64_t kEnded = ~std::uint64_t{0};  // a walker's key once it has ended

}  // namespace

Layout parse_layout(std::string_view name) {
  if (name == "path") return Layout::Path;
  if (name == "element") return Layout::Element;
  throw std::invalid_argument("unknown layout '" + std::string(name) + "' (known: path, element)");
}

std::string_view layout_name(Layout layout) { return layout == Layout::Element ? "element" : "path"; }

void ParticlePass::trace_arrays(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first,
                                std::uint64_t count, unsigned threads, Tallies& tallies) const {
  if (walk.termination != Termination::Roulette && walk.termination != Termination::Truncated)
    throw std::invalid_argument("the element layout walks roulette and truncated walks only, not " +
                                std::string(termination_name(walk.termination)));
  if (sequence.dims() < 4) throw std::invalid_argument("the element layout needs a sequence of 4 dimensions at least");
  if (qmc::sequence_info(sequence.options().kind).randomisation == qmc::Randomisation::StreamOffset)
    throw std::invalid_argument(std::string(qmc::sequence_info(sequence.options().kind).name) +
                                ": the element layout takes each surface's points from a block of its own, far past a "
                                "2^31-element stream (use random or a low-discrepancy kind)");
  const scene::Scene& s = scene_;
  const scene::RayCaster& caster = caster_;
  const bool roulette = walk.termination == Termination::Roulette;
  threads = std::max(1u, threads);
  // The bounces' points: a 4-dimensional sequence of the run's kind and seed. Surface s's
  // points in the array part that starts at path f are the consecutive ones from index
  // block(s, f) x 2^32 on (a surface takes far fewer than 2^32 points in an array), the
  // block hashed from (seed, s, f) for every kind. For an unrandomised kind that is a
  // digital shift of its first points per surface: with one block shared by every surface
  // (as RenderPark's per-patch sequences) a surface hit once a generation took plain
  // Sobol's point 0 every time, which survives every roulette along the normal (4.5 rays
  // a path for 2 with Halton on 3072 elements; ElementLayout.FewHitsASurfaceStayUnbiased).
  qmc::SequenceOptions so = sequence.options();
  so.dims = 4;
  so.points = 0;
  so.native_limit = 0;
  so.padding = qmc::Padding::None;
  if (so.kind == qmc::SequenceKind::Hammersley) so.kind = qmc::SequenceKind::Halton;  // a point set has no blocks
  const qmc::Sequence bounces(so);
  std::vector<Tallies> partial(threads);
  for (Tallies& t : partial) t.resize(surfaces_);
  std::vector<Walker> walkers;
  std::vector<std::uint64_t> used;  // points a surface has taken in this array part
  std::vector<std::uint64_t> keys;  // per walker: (surface << 32) | curve position, or kEnded
  // A walker waiting for its point, in its surface's run: (curve position << 32) | walker,
  // so that one integer sort orders a run along the curve, equal positions by walker.
  std::vector<std::uint64_t> items;
  std::vector<std::uint32_t> run_surface;  // the surface of each run
  std::vector<std::size_t> starts, fill;  // where each surface's items start (a counting sort)
  std::vector<std::size_t> runs;   // where each surface's run of items starts, for the surfaces hit
  std::vector<std::array<double, 3>> draws;  // per walker: its roulette's and direction's coordinates
  std::vector<std::size_t> kept_until(threads);
  // A thread's contiguous share of [0, size).
  auto share = [&](unsigned id, std::size_t size) {
    return std::pair<std::size_t, std::size_t>{size * id / threads, size * (id + 1) / threads};
  };
  for (std::uint64_t begin = first; begin < first + count;) {
    const std::uint64_t end = std::min(first + count, (begin / kArrayPaths + 1) * kArrayPaths);
    const std::uint64_t n = end - begin;
    walkers.resize(n);
    used.assign(surfaces_, 0);
    auto block = [&](std::uint32_t surface) -> std::uint64_t {
      const std::uint64_t b = qmc::hash_words(so.seed, surface, begin) >> 33;
      return (b << 32) + used[surface];
    };
    // Births, from the path's own point (the path layout's start: light, point, direction).
    detail::run_threads(threads, [&](unsigned id) {
      Tallies& out = partial[id];
      const auto [lo, hi] = share(id, n);
      std::array<double, 4> u{};
      qmc::SequenceCursor cursor(sequence, 4);  // consecutive paths: the stepping cursor
      for (std::size_t k = lo; k < hi; ++k) {
        Walker& w = walkers[k];
        cursor.seek(begin + k);
        cursor.coordinates(0, u);
        const detail::Birth b = detail::birth(s, lights_, u[0], u[1]);
        w.p = b.p;
        w.n = b.n;
        w.triangle = b.triangle;
        w.power = b.power;
        w.d = detail::cosine_direction(w.n, u[2], u[3]);
        w.segment = 0;
        add(out.emitted, w.power);
        ++out.paths;
      }
    });
    while (!walkers.empty()) {
      // Cast every walker's ray; a mirror's reflection is cast again at once. A diffuse
      // hit deposits, and the walker waits for its point (keyed), or ends at the cap.
      keys.assign(walkers.size(), kEnded);
      detail::run_threads(threads, [&](unsigned id) {
        Tallies& out = partial[id];
        const auto [lo, hi] = share(id, walkers.size());
        std::vector<std::size_t> live;
        std::vector<scene::Ray> rays;
        std::vector<scene::Hit> hits(kBatch);
        for (std::size_t at = lo; at < hi; at += kBatch) {
          live.clear();
          for (std::size_t k = at; k < std::min(hi, at + kBatch); ++k) live.push_back(k);
          while (!live.empty()) {
            rays.clear();
            for (const std::size_t k : live) {
              Walker& w = walkers[k];
              w.p = detail::inset(s, w.triangle, w.p, caster.epsilon());
              rays.push_back(caster.spawn(w.p, w.n, w.d));
            }
            caster.intersect(rays, std::span(hits.data(), rays.size()));
            std::size_t kept = 0;
            for (std::size_t j = 0; j < live.size(); ++j) {
              Walker& w = walkers[live[j]];
              const scene::Hit& hit = hits[j];
              ++out.rays;
              if (!hit.hit()) {
                add(out.escaped, w.power);
                continue;
              }
              const std::uint32_t t = hit.triangle;
              const bool two_sided = !s.two_sided.empty() && s.two_sided[t];
              if (hit.back_face && !two_sided) {
                ++out.back_face_hits;
                add(out.absorbed, w.power);
                continue;
              }
              const scene::Material& m = s.material_of(t);
              w.p = hit.point;
              w.triangle = t;
              w.n = hit.back_face ? -1.0 * hit.normal : hit.normal;
              if (m.mirror) {
                const auto after = scaled(w.power, m.reflectance);
                add_diff(out.absorbed, w.power, after);
                w.power = after;
                w.d = detail::reflect(w.d, hit.normal);
                if (zero(w.power)) continue;
                if (++w.segment > walk.bounces) {
                  add(out.truncated, w.power);
                  continue;
                }
                live[kept++] = live[j];  // cast again in this loop
                continue;
              }
              w.surface = surface_of(t, hit.back_face, hit.u, hit.v);
              add(out.incoming[w.surface], w.power);
              if (w.segment == walk.bounces) {
                add(out.truncated, w.power);
                continue;
              }
              keys[live[j]] = (std::uint64_t{w.surface} << 32) | qmc::hilbert_index(hit.u, hit.v, kCurveBits);
            }
            live.resize(kept);
          }
        }
      });
      // The generation's order: by surface (a counting sort), then along the curve (each
      // surface's run sorted on its own, below); equal keys in walker order, which does not
      // depend on the threads either.
      starts.assign(surfaces_ + 1, 0);
      for (const std::uint64_t key : keys)
        if (key != kEnded) ++starts[(key >> 32) + 1];
      for (std::size_t k = 0; k < surfaces_; ++k) starts[k + 1] += starts[k];
      items.resize(starts[surfaces_]);
      fill = starts;
      for (std::size_t k = 0; k < walkers.size(); ++k)
        if (keys[k] != kEnded) items[fill[keys[k] >> 32]++] = (keys[k] << 32) | k;
      runs.clear();
      run_surface.clear();
      for (std::size_t k = 0; k < surfaces_; ++k)
        if (starts[k + 1] > starts[k]) {
          runs.push_back(starts[k]);
          run_surface.push_back(static_cast<std::uint32_t>(k));
        }
      runs.push_back(items.size());
      draws.resize(walkers.size());
      detail::run_threads(threads, [&](unsigned id) {
        const auto [lo, hi] = share(id, runs.size() - 1);
        qmc::SequenceCursor cursor(bounces);
        std::vector<std::array<double, 4>> points;
        std::vector<std::uint64_t> rank;  // (first coordinate's bits, point)
        std::vector<std::uint64_t> scratch;
        for (std::size_t r = lo; r < hi; ++r) {
          const std::size_t a = runs[r], b = runs[r + 1];
          // (curve position << 32) | walker, filled in walker order: sorted by the position.
          detail::sort_by_bits(std::span(items.data() + a, b - a), 32, 2 * kCurveBits, scratch);
          const std::uint64_t from = block(run_surface[r]);
          points.resize(b - a);
          rank.resize(b - a);
          for (std::size_t k = 0; k < points.size(); ++k) {
            cursor.seek(from + k);  // consecutive: one XOR a dimension for the Sobol kinds
            cursor.coordinates(0, points[k]);
            // The first coordinate's bits (a non-negative double's order is its bits'),
            // to 2^-32, above the point's place in the run: one integer sort.
            rank[k] = (std::bit_cast<std::uint64_t>(points[k][0]) >> 20 << 20) | k;
          }
          detail::sort_by_bits(rank, 20, 44, scratch);
          for (std::size_t k = a; k < b; ++k) {
            const std::array<double, 4>& u = points[rank[k - a] & 0xFFFFF];
            draws[items[k] & 0xFFFFFFFF] = {u[1], u[2], u[3]};
          }
        }
      });
      for (std::size_t r = 0; r + 1 < runs.size(); ++r) used[run_surface[r]] += runs[r + 1] - runs[r];
      // The roulette and the next direction, walker by walker (in order: no walker waits
      // on memory), and the walkers that go on, compacted per thread.
      detail::run_threads(threads, [&](unsigned id) {
        Tallies& out = partial[id];
        const auto [lo, hi] = share(id, walkers.size());
        std::size_t kept = lo;
        for (std::size_t k = lo; k < hi; ++k) {
          if (keys[k] == kEnded) continue;
          Walker& w = walkers[k];
          const std::array<double, 3>& u = draws[k];
          const scene::Color& rho = s.material_of(w.triangle).reflectance;
          std::array<std::uint64_t, 3> after{};
          if (roulette) {
            const double q = rho.max();
            if (!(u[0] < q)) {
              add(out.absorbed, w.power);
              continue;
            }
            after = scaled(w.power, rho / q);
          } else {
            after = scaled(w.power, rho);
          }
          add_diff(out.absorbed, w.power, after);
          w.power = after;
          if (zero(w.power)) continue;
          w.d = detail::cosine_direction(w.n, u[1], u[2]);
          ++w.segment;
          walkers[kept++] = w;
        }
        kept_until[id] = kept;
      });
      // Each thread's kept walkers sit at the start of its share: close the gaps.
      std::size_t size = 0;
      for (unsigned id = 0; id < threads; ++id) {
        const std::size_t lo = share(id, walkers.size()).first;
        std::move(walkers.begin() + static_cast<std::ptrdiff_t>(lo), walkers.begin() + static_cast<std::ptrdiff_t>(kept_until[id]),
                  walkers.begin() + static_cast<std::ptrdiff_t>(size));
        size += kept_until[id] - lo;
      }
      walkers.resize(size);
    }
    begin = end;
  }
  if (tallies.incoming.empty()) tallies.resize(surfaces_);
  for (const Tallies& t : partial) tallies += t;
}

}  // namespace qmcrad::solver
