#include "qmcrad/solver/particle.hpp"

#include <algorithm>
#include <atomic>

#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/solver/refine.hpp"
#include "qmcrad/solver/walk.hpp"
#include "parallel.hpp"
#include "power.hpp"
#include "sampling.hpp"

namespace qmcrad::solver {

using scene::Vec3;

namespace {

using detail::inset;
using detail::uniform_triangle_point;
// Paths per work block handed to a thread: large enough that the atomic fetch is noise,
// small enough that two threads finish together. Blocks do not change any result.
constexpr std::uint64_t kBlock = 256;
// Paths in flight per thread (a wave, below): enough that their casts and their own work
// overlap, few enough that their state stays in the first-level cache.
constexpr std::uint32_t kWave = 64;
// Coordinates a path holds at a time (below): kWindow for walks that use many, kShortWindow
// (the light, its point, its direction and four bounces) for walks that mostly end early.
constexpr std::uint32_t kShortWindow = 12;
constexpr std::uint32_t kWindow = 24;
// Deposits a thread buffers before adding them to the shared tallies (under a lock):
// 2 MB per thread, whatever the scene's size. Integer sums do not depend on the order.
constexpr std::size_t kFlush = std::size_t{1} << 16;

struct Deposit {
  std::uint32_t surface;
  std::array<std::uint64_t, 3> power;
};

using detail::add;
using detail::add_diff;
using detail::largest;
using detail::scaled;
using detail::zero;

}  // namespace

Tallies& Tallies::operator+=(const Tallies& o) {
  if (!o.incoming.empty()) {  // o without per-surface tallies adds its counts and totals only
    if (incoming.empty() && paths == 0) incoming.assign(o.incoming.size(), {});  // an empty start takes the shape
    if (incoming.size() != o.incoming.size()) throw std::invalid_argument("tallies of different scenes");
    for (std::size_t s = 0; s < incoming.size(); ++s)
      for (std::size_t c = 0; c < 3; ++c) incoming[s][c] += o.incoming[s][c];
  }
  paths += o.paths;
  rays += o.rays;
  back_face_hits += o.back_face_hits;
  for (std::size_t c = 0; c < 3; ++c) {
    emitted[c] += o.emitted[c];
    absorbed[c] += o.absorbed[c];
    escaped[c] += o.escaped[c];
    truncated[c] += o.truncated[c];
  }
  return *this;
}

double Tallies::fraction_of_emitted(const std::array<u128, 3>& part) const {
  double num = 0, den = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    num += static_cast<double>(part[c]);
    den += static_cast<double>(emitted[c]);
  }
  return den > 0 ? num / den : 0;
}

LightTable::LightTable(const scene::Scene& s) {
  const std::size_t n = s.triangle_count();
  back_.resize(n);
  std::size_t next = n;
  for (std::size_t t = 0; t < n; ++t)
    back_[t] = !s.two_sided.empty() && s.two_sided[t] ? static_cast<std::uint32_t>(next++) : static_cast<std::uint32_t>(t);
  surfaces_ = next;
  // Light powers, both sides of two-sided lights.
  std::vector<scene::Color> power;
  for (std::size_t k = 0; k < s.lights.size(); ++k) {
    const std::uint32_t t = s.lights[k];
    const double sides = (!s.two_sided.empty() && s.two_sided[t]) ? 2.0 : 1.0;
    const scene::Color p{sides * s.light_power[k].r, sides * s.light_power[k].g, sides * s.light_power[k].b};
    power.push_back(p);
    lights_.push_back({0, 0, 0, t, sides == 2.0, {}});
    total_ += p;
  }
  if (lights_.empty()) throw std::invalid_argument("the scene has no light: no material emits");
  const double totals[3] = {total_.r, total_.g, total_.b};
  double sum = 0;
  for (std::size_t k = 0; k < power.size(); ++k) {
    const double v[3] = {power[k].r, power[k].g, power[k].b};
    double w = 0;
    for (std::size_t c = 0; c < 3; ++c)
      if (totals[c] > 0) w += v[c] / totals[c];
    lights_[k].weight = w;
    lights_[k].lo = sum;
    lights_[k].cdf = sum += w;
  }
  const std::size_t cells = lights_.size();
  std::size_t k = 0;
  for (std::size_t j = 0; j < cells; ++j) {
    const double bound = sum * static_cast<double>(j) / static_cast<double>(cells);
    while (k < cells && lights_[k].cdf <= bound) ++k;
    guide_.push_back({bound, static_cast<std::uint32_t>(k)});
  }
  cells_per_weight_ = sum > 0 ? static_cast<double>(cells) / sum : 0.0;  // 0: powers that underflowed, cell 0
  // The start power of a path from light k, channel c: (Phi_kc / S_c) (W / w_k), in 2^-60
  // units of S_c / N (W = sum of the weights, w_k = light k's weight).
  for (std::size_t l = 0; l < power.size(); ++l) {
    const double v[3] = {power[l].r, power[l].g, power[l].b};
    for (std::size_t c = 0; c < 3; ++c)
      if (totals[c] > 0 && lights_[l].weight > 0)
        lights_[l].power[c] = static_cast<std::uint64_t>(v[c] / totals[c] * (sum / lights_[l].weight) * kPowerScale + 0.5);
  }
}

LightTable::Start LightTable::pick(double u) const {
  const std::size_t n = lights_.size();
  const double x = u * lights_.back().cdf;
  // The first light whose cdf exceeds x (std::upper_bound's answer), from the guide.
  std::size_t j = cell(x);
  while (j > 0 && guide_[j].bound > x) --j;          // rounding may put x below cell j
  while (j + 1 < n && guide_[j + 1].bound <= x) ++j;  // or above it
  std::size_t k = guide_[j].first;
  while (k < n && lights_[k].cdf <= x) ++k;
  k = std::min(k, n - 1);
  while (lights_[k].weight == 0 && k + 1 < n) ++k;
  const Light& l = lights_[k];
  double r = std::clamp((x - l.lo) / l.weight, 0.0, std::nextafter(1.0, 0.0));
  bool back = false;
  if (l.both_sides) {  // one bit of the remainder picks the side
    back = r >= 0.5;
    r = back ? 2 * r - 1 : 2 * r;
  }
  return {l.triangle, back, r, l.power};
}

std::uint32_t default_walk_bounces(double rho_max, Termination termination, std::optional<double> tolerance) {
  return default_bounces(rho_max, tolerance ? *tolerance : termination == Termination::Truncated ? 1e-3 : kUnbiasedTolerance);
}

std::uint32_t walk_native_dimensions(double rho_max, Termination termination) {
  if (termination == Termination::Truncated) return 0;
  return walk_dimensions(default_bounces(rho_max), termination == Termination::Discrete);
}

Termination parse_termination(std::string_view name) {
  if (name == "truncated") return Termination::Truncated;
  if (name == "roulette") return Termination::Roulette;
  if (name == "hybrid") return Termination::Hybrid;
  if (name == "discrete") return Termination::Discrete;
  throw std::invalid_argument("unknown walk termination '" + std::string(name) +
                              "' (known: truncated, roulette, hybrid, discrete)");
}

std::string_view termination_name(Termination t) {
  switch (t) {
    case Termination::Roulette: return "roulette";
    case Termination::Hybrid: return "hybrid";
    case Termination::Discrete: return "discrete";
    default: return "truncated";
  }
}

qmc::SequenceOptions walk_sequence_options(std::string_view name, std::uint32_t dims, std::uint64_t seed, std::uint64_t points,
                                           std::uint32_t native) {
  qmc::SequenceOptions so;
  so.kind = qmc::parse_sequence(name);
  so.dims = dims;
  so.seed = seed;
  so.points = points;
  // An unrandomised kind's early points share values across all their dimensions (Sobol's
  // point 0 is all zeros, which survives every roulette; its point 1 all halves; Halton's
  // point i < p is i/p in each base p > i): past the first bounces, those would walk
  // on to the cap. Its dimensions past native come from the padding.
  if (qmc::sequence_info(so.kind).randomisation == qmc::Randomisation::None && native > 0) so.native_limit = native;
  if (dims > qmc::native_dimensions(so)) so.padding = qmc::Padding::ScrambledSobol;
  return so;
}

qmc::Sequence walk_sequence(std::string_view name, std::uint32_t dims, std::uint64_t seed, std::uint64_t points,
                            std::uint32_t native) {
  return qmc::Sequence(walk_sequence_options(name, dims, seed, points, native));
}

std::uint64_t replicate_seed(std::string_view name, std::uint64_t seed, std::uint32_t r, std::uint32_t replicates,
                             std::uint64_t points, std::uint32_t dims) {
  const auto kind = qmc::parse_sequence(name);
  if (kind != qmc::SequenceKind::Lcg && kind != qmc::SequenceKind::Icg) {
    if (!qmc::sequence_info(kind).randomised && r > 0)
      throw qmc::QmcError(std::string(name) + " is not randomised: it has no replicates (e.g. sobol-owen has)");
    return seed + r;
  }
  // Both streams have period 2^31 - 2 (a multiplicative group mod the Mersenne prime
  // 2^31 - 1); one replicate uses points * dims consecutive elements.
  constexpr std::uint64_t kPeriod = 2147483646;
  const std::uint64_t stride = points * dims;
  if (points != 0 && (stride / points != dims || stride > kPeriod / replicates))
    throw qmc::QmcError(std::string(name) + ": " + std::to_string(replicates) + " replicates of " + std::to_string(points) +
                        " paths in " + std::to_string(dims) + " dimensions overlap in the generator's period 2^31 - 2");
  return seed + r * stride;
}

std::vector<std::uint32_t> element_back_surfaces(const scene::Scene& scene, const ElementMesh& mesh) {
  std::vector<std::uint32_t> back(mesh.size(), 0xFFFFFFFFu);
  auto next = static_cast<std::uint32_t>(mesh.size());
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const std::uint32_t t = mesh.elements()[i].triangle;
    if (!scene.two_sided.empty() && scene.two_sided[t]) back[i] = next++;
  }
  return back;
}

ParticlePass::ParticlePass(const scene::Scene& scene, const scene::RayCaster& caster, const ElementMesh* elements)
    : scene_(scene), caster_(caster), lights_(scene), elements_(elements), surfaces_(lights_.surfaces()) {
  if (!elements_) return;
  if (elements_->triangles() != scene.triangle_count())
    throw std::invalid_argument("an element mesh of " + std::to_string(elements_->triangles()) + " triangles for a scene of " +
                                std::to_string(scene.triangle_count()));
  element_back_ = element_back_surfaces(scene, *elements_);
  surfaces_ = elements_->size();
  for (const std::uint32_t b : element_back_)
    if (b != 0xFFFFFFFFu) ++surfaces_;
}

Tallies ParticlePass::new_tallies() const {
  Tallies t;
  t.resize(surfaces_);
  return t;
}

void ParticlePass::trace(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count,
                         unsigned threads, Tallies& tallies) const {
  if (!tallies.incoming.empty() && tallies.incoming.size() != surfaces_)
    throw std::invalid_argument("tallies of " + std::to_string(tallies.incoming.size()) + " surfaces, the pass has " +
                                std::to_string(surfaces_));
  if (walk.layout == Layout::Element)
    trace_arrays(sequence, walk, first, count, threads, tallies);
  else
    trace_into(sequence, walk, first, count, threads, tallies, nullptr);
}

void ParticlePass::trace_pilot(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count,
                               unsigned threads, Tallies& counts, Pilot& pilot) const {
  if (elements_) throw std::invalid_argument("a pilot is traced on the scene's triangles, not on an element mesh");
  if (pilot.depth > 15) throw std::invalid_argument("a pilot deeper than 15 levels");
  if (!pilot.triangle_depth.empty() &&
      (pilot.triangle_depth.size() != scene_.triangle_count() ||
       *std::max_element(pilot.triangle_depth.begin(), pilot.triangle_depth.end()) > pilot.depth))
    throw std::invalid_argument("a pilot's triangle depths of another scene, or past its depth");
  if (!counts.incoming.empty()) throw std::invalid_argument("a pilot's counts hold no per-surface tallies");
  trace_into(sequence, walk, first, count, threads, counts, &pilot);
}

void ParticlePass::trace_into(const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t first, std::uint64_t count,
                              unsigned threads, Tallies& tallies, Pilot* pilot) const {
  const scene::Scene& s = scene_;
  const scene::RayCaster& caster = caster_;
  const LightTable& lights = lights_;
  const bool discrete = walk.termination == Termination::Discrete;
  const std::uint32_t dims = walk_dimensions(walk.bounces, discrete);
  if (walk.termination == Termination::Hybrid && !(walk.weight_window > 0 && walk.weight_window <= 1))
    throw std::invalid_argument("a hybrid walk's weight window must be in (0, 1], not " + std::to_string(walk.weight_window));
  if (sequence.dims() < dims)
    throw std::invalid_argument("the sequence has " + std::to_string(sequence.dims()) + " dimensions; " +
                                std::to_string(walk.bounces) + " bounces need " + std::to_string(dims));
  if (tallies.incoming.empty() && !pilot) tallies.resize(surfaces_);  // (trace() checked a given size)
  threads = std::max(1u, threads);
  std::atomic<std::uint64_t> next_block{0};
  const std::uint64_t blocks = (count + kBlock - 1) / kBlock;
  // Per thread at most 2 MB besides the caller's tallies: a small scene's threads keep
  // their own per-surface tallies (48 bytes a surface, in cache), summed at the end; a
  // large scene's threads buffer deposits and add them to the caller's tallies under a
  // lock when the buffer fills, and keep only counts and totals. Either way the sums are
  // the same integers.
  const bool dense = !pilot && surfaces_ * sizeof(std::array<u128, 3>) <= kFlush * sizeof(Deposit);
  // A pilot's scalar per hit: the reflected radiance it adds, summed over the channels,
  // up to a constant (each channel's unit is its own S_c / N).
  const scene::Color total = lights.total_power();
  const double top = std::max(total.max(), 1e-300);
  const double ratio[3] = {total.r / top, total.g / top, total.b / top};
  const unsigned depth = pilot ? pilot->depth : 0;
  // A pilot's threads keep every possible cell densely (no sorting) when they fit
  // pilot->dense_bytes (64 MB) each: surface s's 4^depth_of cells from first_cell[s]. Cells are at least 2^-18 of
  // the scene's area (pilot_depths), so that is every scene of up to about 5 10^5
  // triangles; larger ones buffer raw deposits, sorted and summed into sparse cells.
  std::vector<std::size_t> first_cell;
  if (pilot) {
    first_cell.assign(lights.surfaces() + 1, 0);
    for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
      const std::size_t n = std::size_t{1} << (2 * pilot->depth_of(t));
      first_cell[t + 1] = n;
      if (lights.back_surface(t) != t) first_cell[lights.back_surface(t) + 1] = n;
    }
    for (std::size_t k = 0; k + 1 < first_cell.size(); ++k) first_cell[k + 1] += first_cell[k];
  }
  const bool dense_pilot = pilot && first_cell.back() <= pilot->dense_bytes / sizeof(PilotCell);
  // The corners of element e of triangle t (element_of: without an element mesh, the
  // triangle): where a discrete walk starts again.
  auto element_points = [&](std::uint32_t t, std::uint32_t e) -> std::array<Vec3, 3> {
    const Vec3 a = s.vertex(t, 0), b = s.vertex(t, 1), c = s.vertex(t, 2);
    if (!elements_) return {a, b, c};
    const auto w = element_corners(elements_->elements()[e]);
    std::array<Vec3, 3> out;
    for (std::size_t k = 0; k < 3; ++k) out[k] = w[k][0] * a + w[k][1] * b + w[k][2] * c;
    return out;
  };
  // Coordinates a walker holds at a time: truncated and hybrid walks use most of theirs,
  // fetched at once; most roulette walks end within the first few bounces.
  const std::uint32_t held =
      walk.termination == Termination::Truncated || walk.termination == Termination::Hybrid ? kWindow : kShortWindow;
  const std::uint32_t native = sequence.native_dims();
  std::vector<Tallies> partial(threads);
  std::mutex merge;
  // The pass's hot loop (docs/BENCHMARKS.md measures it against the ray-casting ceiling):
  // each thread walks a wave of paths (below), and the deposit path is chosen once per
  // thread.
  detail::run_threads(threads, [&](unsigned id) {
    {
      Tallies& out = partial[id];
      std::vector<Deposit> buffer;
      std::vector<PilotCell> raw, cells;  // a pilot's: deposits, and this thread's sorted cells
      if (dense)
        out.resize(surfaces_);
      else if (dense_pilot)
        cells.resize(first_cell.back());
      else if (pilot)
        raw.reserve(kFlush);
      else
        buffer.reserve(kFlush);
      std::vector<PilotCell> scratch;
      auto fold = [&] {  // the raw deposits into this thread's sorted cells
        combine_cells(raw);
        merge_cells(cells, raw, scratch);
        raw.clear();
      };
      auto flush = [&] {
        if (dense_pilot) {  // the cells hit, in key order (surface, then path: the index order)
          std::size_t n = 0;
          for (std::size_t k = 0; k < cells.size(); ++k)
            if (cells[k].hits) cells[n++] = cells[k];
          cells.resize(n);
          const std::lock_guard<std::mutex> lock(merge);
          pilot->merge(std::move(cells));
          cells.clear();
          return;
        }
        if (pilot) {
          fold();
          const std::lock_guard<std::mutex> lock(merge);
          pilot->merge(std::move(cells));
          cells.clear();
          return;
        }
        const std::lock_guard<std::mutex> lock(merge);
        for (const Deposit& d : buffer) add(tallies.incoming[d.surface], d.power);
        buffer.clear();
      };
      // A hit on element e (element_of) of triangle t at barycentric (hu, hv).
      auto deposit = [&](std::uint32_t t, std::uint32_t e, bool back, double hu, double hv,
                         const std::array<std::uint64_t, 3>& power) {
        if (pilot) {
          Barycentric w{1 - hu - hv, hu, hv};
          std::uint64_t path = 0;
          const unsigned own = pilot->depth_of(t);
          for (unsigned l = 0; l < own; ++l) path = (path << 2) | descend(w);
          path <<= 2 * (depth - own);  // keys laid out at the pilot's depth
          const std::uint64_t side = back ? lights.back_surface(t) : t;
          const scene::Color& rho = s.material_of(t).reflectance;
          const double q = rho.r * ratio[0] * static_cast<double>(power[0]) + rho.g * ratio[1] * static_cast<double>(power[1]) +
                           rho.b * ratio[2] * static_cast<double>(power[2]);
          const auto scalar = static_cast<std::uint64_t>(q) >> 30;  // q < 3 * 2^60: the square fits 64 bits
          const std::uint64_t key = (side << (2 * depth)) | path;
          if (dense_pilot) {
            PilotCell& c = cells[first_cell[side] + (path >> (2 * (depth - own)))];
            c.key = key;
            ++c.hits;
            for (std::size_t k = 0; k < 3; ++k) c.power[k] += power[k];
            c.square += u128{scalar} * scalar;
            return;
          }
          raw.push_back({key, 1, {power[0], power[1], power[2]}, u128{scalar} * scalar});
          // Folded when as many as the cells: each merge's cost is paid by as many new
          // deposits (n log n in all), and the buffer is at most the cells' size.
          if (raw.size() >= std::max(kFlush, cells.size())) fold();
          return;
        }
        const std::uint32_t surface = surface_of_element(e, t, back);
        if (dense) {
          add(out.incoming[surface], power);
          return;
        }
        buffer.push_back({surface, power});
        if (buffer.size() == kFlush) flush();
      };
      // A wave of paths in flight, each one segment at a time: the rays of a wave are cast
      // together (RayCaster::intersect on a batch) and the paths' own work between casts
      // does not wait on one another's. Paths start in index order, each a sequence point;
      // a path's arithmetic does not depend on the wave, and the tallies are integer sums,
      // so the result is the same for any wave, block or thread count.
      struct Walker {
        Vec3 p, n, d;
        std::array<std::uint64_t, 3> power;
        std::uint64_t window;  // hybrid: the weight window in power units (of the largest start channel)
        std::uint64_t index;   // the path's sequence point
        std::uint32_t segment;
        std::uint32_t triangle;      // the one p lies on
        std::uint32_t base, filled;  // u holds coordinates base .. base + filled - 1
        bool diffuse;                // the next direction is cosine-distributed from (u1, u2)
        double u1, u2;
        std::array<double, kWindow> u;
      };
      std::vector<Walker> wave(kWave);
      std::vector<std::uint32_t> live, next;  // the walkers in flight, in ray order
      std::vector<std::uint32_t> idle;        // free walkers
      std::vector<scene::Ray> rays;
      std::vector<scene::Hit> hits(kWave);
      std::array<LightTable::Start, kWave> picked{};  // the lights of the paths a wave starts
      live.reserve(kWave), next.reserve(kWave), rays.reserve(kWave);
      for (std::uint32_t k = kWave; k-- > 0;) idle.push_back(k);
      // Coordinates from <= j < to of walker w's point (to - from <= held): the
      // window holds them afterwards. Walks that outlive the first window (long roulette
      // walks, high M) fetch the next from the point at random.
      // A window stops at the sequence's native dimensions: the padding past them costs two
      // hashes a coordinate, and only the walks that outlive the native bounces read it.
      auto need = [&](Walker& w, std::uint32_t from, std::uint32_t to) {
        if (from >= w.base && to <= w.base + w.filled) return;
        w.base = from;
        w.filled = std::min(dims - from, held);
        if (to <= native) w.filled = std::min(w.filled, native - from);
        sequence.coordinates(w.index, from, std::span(w.u.data(), w.filled));
      };
      auto coordinate = [](const Walker& w, std::size_t j) { return w.u[j - w.base]; };
      // The first window of a block's consecutive points comes from a cursor stepping
      // those dimensions only.
      const std::uint32_t first_window = std::min(dims, held);
      qmc::SequenceCursor cursor(sequence, first_window);
      std::uint64_t at = 0, end = 0;  // the current block's next path, and its end
      bool more = true;
      // A path starts in two loops (the second's iterations overlap): its coordinates,
      // then its light, point and power.
      auto place = [&](Walker& w) {
        w.index = at++;
        cursor.seek(w.index);
        w.base = 0;
        w.filled = first_window;
        cursor.coordinates(0, std::span(w.u.data(), first_window));
      };
      auto start = [&](Walker& w, const LightTable::Start& light) {
        const detail::Birth b = detail::birth(s, light, w.u[1]);  // inset in cast()
        w.p = b.p;
        w.n = b.n;
        w.triangle = b.triangle;
        w.diffuse = true;
        w.u1 = w.u[2];
        w.u2 = w.u[3];
        w.power = b.power;
        w.window = static_cast<std::uint64_t>(walk.weight_window * static_cast<double>(largest(w.power)));
        w.segment = 0;
        add(out.emitted, w.power);
        ++out.paths;
      };
      // Walker w's ray found hit: deposits, and true when the walk goes on (w holds its
      // next segment's start, and its direction or the coordinates of a cosine-distributed one).
      auto step = [&](Walker& w, const scene::Hit& hit) -> bool {
        ++out.rays;
        if (!hit.hit()) {
          add(out.escaped, w.power);
          return false;
        }
        const std::uint32_t t = hit.triangle;
        const bool two_sided = !s.two_sided.empty() && s.two_sided[t];
        if (hit.back_face && !two_sided) {  // flipped normals, usually: absorbed, counted
          ++out.back_face_hits;
          add(out.absorbed, w.power);
          return false;
        }
        const scene::Material& m = s.material_of(t);
        w.p = hit.point;  // moved off the triangle's edges in cast() (inset)
        w.triangle = t;
        w.n = hit.back_face ? -1.0 * hit.normal : hit.normal;  // the side the particle arrived on
        const std::uint32_t segment = w.segment;
        // Segment s used u(2s+2), u(2s+3) for its direction; segment s+1 uses the next two
        // (a discrete walk: u(4s+4), u(4s+5) for its start on the element, then two).
        const std::uint32_t du = discrete ? 4 * segment + 6 : 2 * segment + 4;
        if (m.mirror) {
          const auto after = scaled(w.power, m.reflectance);
          add_diff(out.absorbed, w.power, after);
          w.power = after;
          w.diffuse = false;
          w.d = detail::reflect(w.d, hit.normal);
        } else {
          const std::uint32_t e = element_of(t, hit.u, hit.v);
          deposit(t, e, hit.back_face, hit.u, hit.v, w.power);
          if (segment == walk.bounces) {
            add(out.truncated, w.power);
            return false;
          }
          need(w, discrete ? du - 2 : du, du + 2);
          double u1 = coordinate(w, du), u2 = coordinate(w, du + 1);
          std::array<std::uint64_t, 3> after{};
          if (walk.termination == Termination::Roulette || discrete) {
            // Survive with q = max rho; the first coordinate's remainder stays uniform.
            const double q = m.reflectance.max();
            if (!(u1 < q)) {
              add(out.absorbed, w.power);
              return false;
            }
            u1 = std::min(u1 / q, std::nextafter(1.0, 0.0));
            after = scaled(w.power, m.reflectance / q);
          } else {
            after = scaled(w.power, m.reflectance);
            const std::uint64_t most = largest(after);
            if (walk.termination == Termination::Hybrid && most < w.window) {
              // Below the window: survive with q = most / window, the survivor's power
              // after x window / most (its largest channel back at the window): the
              // expected power is after's, and no channel exceeds the window.
              const double q = static_cast<double>(most) / static_cast<double>(w.window);
              if (!(u1 < q)) {
                add(out.absorbed, w.power);
                return false;
              }
              u1 = std::min(u1 / q, std::nextafter(1.0, 0.0));
              for (std::size_t c = 0; c < 3; ++c)
                after[c] = static_cast<std::uint64_t>(static_cast<double>(after[c]) / q + 0.5);
            }
          }
          add_diff(out.absorbed, w.power, after);
          w.power = after;
          if (discrete) {
            // A new start, uniform on the element (or triangle) hit, from the two
            // coordinates before the direction's.
            const std::array<Vec3, 3> c = element_points(t, e);
            w.p = uniform_triangle_point(c[0], c[2], c[1], coordinate(w, du - 2), coordinate(w, du - 1));
          }
          w.diffuse = true;
          w.u1 = u1;
          w.u2 = u2;
        }
        if (zero(w.power)) return false;
        if (++w.segment > walk.bounces) {  // a mirror's reflection was the last segment
          add(out.truncated, w.power);
          return false;
        }
        return true;
      };
      // The wave's next rays, in loops whose iterations are independent (the processor
      // overlaps them): the starts moved off the triangles' edges, the directions, the rays.
      auto cast = [&]() {
        for (const std::uint32_t k : live) wave[k].p = inset(s, wave[k].triangle, wave[k].p, caster.epsilon());
        detail::DirectionPairs pairs;
        for (const std::uint32_t k : live)
          if (wave[k].diffuse) pairs.add(&wave[k].d, wave[k].n, wave[k].u1, wave[k].u2);
        pairs.flush();
        rays.clear();
        for (const std::uint32_t k : live) rays.push_back(caster.spawn(wave[k].p, wave[k].n, wave[k].d));
        caster.intersect(rays, std::span(hits.data(), rays.size()));
      };
      while (true) {
        // Fill the wave from the blocks.
        const std::size_t started = live.size();
        while (!idle.empty() && more) {
          if (at == end) {
            const std::uint64_t b = next_block.fetch_add(1);
            if (b >= blocks) {
              more = false;
              break;
            }
            at = first + b * kBlock;
            end = std::min(first + count, at + kBlock);
          }
          const std::uint32_t k = idle.back();
          idle.pop_back();
          place(wave[k]);
          live.push_back(k);
        }
        // The new paths' lights, points and powers in stages, each over all of them: in a
        // large scene each stage's reads miss the cache (the guide's cell, the light's
        // record, the triangle's indices and normal, its vertices); fetched a stage ahead,
        // the paths' misses overlap instead of following one another.
        for (std::size_t j = started; j < live.size(); ++j) lights.prefetch_cell(wave[live[j]].u[0]);
        for (std::size_t j = started; j < live.size(); ++j) lights.prefetch_light(wave[live[j]].u[0]);
        for (std::size_t j = started; j < live.size(); ++j) {
          const LightTable::Start& l = picked[j - started] = lights.pick(wave[live[j]].u[0]);
          __builtin_prefetch(&s.triangles[l.triangle]);
          __builtin_prefetch(&s.normal[l.triangle]);
        }
        for (std::size_t j = started; j < live.size(); ++j)
          for (const std::uint32_t v : s.triangles[picked[j - started].triangle]) __builtin_prefetch(&s.vertices[v]);
        for (std::size_t j = started; j < live.size(); ++j) start(wave[live[j]], picked[j - started]);
        if (live.empty()) break;
        cast();
        // A large scene's per-triangle data is out of cache: fetched for the whole wave
        // before the first step needs it.
        for (std::size_t j = 0; j < live.size(); ++j)
          if (hits[j].hit()) {
            __builtin_prefetch(&s.triangle_material[hits[j].triangle]);
            if (!s.two_sided.empty()) __builtin_prefetch(&s.two_sided[hits[j].triangle]);
          }
        next.clear();
        for (std::size_t j = 0; j < live.size(); ++j) {
          if (step(wave[live[j]], hits[j]))
            next.push_back(live[j]);
          else
            idle.push_back(live[j]);
        }
        live.swap(next);
      }
      flush();
    }
  });
  for (const Tallies& t : partial) tallies += t;
}

}  // namespace qmcrad::solver
