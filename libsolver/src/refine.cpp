#include "qmcrad/solver/refine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace qmcrad::solver {

namespace {

// How many spreads of its null distribution the children's spread must exceed to count
// as real variation: 6 (a chi-square with 3 degrees of freedom, scaled: a false split
// about once in 2000 nodes of uniform illumination, where 4 gave one in 200; the pruning
// then weighs it).
constexpr double kSignificance = 6.0;
// Nodes with fewer pilot hits are not split: the chi-square picture needs counts.
constexpr std::uint64_t kMinHits = 1024;

void add_cell(PilotCell& into, const PilotCell& c) {
  into.hits += c.hits;
  for (std::size_t k = 0; k < 3; ++k) into.power[k] += c.power[k];
  into.square += c.square;
}

}  // namespace

std::vector<std::uint8_t> pilot_depths(const scene::Scene& scene, unsigned max_level) {
  const double smallest = scene.total_area() * 0x1p-18;
  std::vector<std::uint8_t> d(scene.triangle_count(), 0);
  for (std::size_t t = 0; t < d.size(); ++t) {
    unsigned level = 0;
    double a = scene.area()[t];
    while (level < max_level && a / 4 >= smallest) a /= 4, ++level;
    d[t] = static_cast<std::uint8_t>(level);
  }
  return d;
}

RefineOptions parse_refine(std::string_view text) {
  RefineOptions o;
  if (text == "none") {
    o.mode = RefineMode::None;
    return o;
  }
  if (text == "auto") return o;
  const std::string_view prefix = "uniform:";
  if (text.substr(0, prefix.size()) == prefix) {
    const std::string_view digits = text.substr(prefix.size());
    unsigned level = 0;
    bool ok = !digits.empty() && digits.size() <= 2;
    for (const char c : digits) {
      if (c < '0' || c > '9') ok = false;
      level = level * 10 + static_cast<unsigned>(c - '0');
    }
    if (ok && level <= kMaxElementLevel) {
      o.mode = RefineMode::Uniform;
      o.level = static_cast<std::uint8_t>(level);
      return o;
    }
  }
  throw std::invalid_argument("--refine '" + std::string(text) + "': expected auto, none or uniform:LEVEL (LEVEL 0.." +
                              std::to_string(kMaxElementLevel) + ")");
}

std::string refine_name(const RefineOptions& o) {
  switch (o.mode) {
    case RefineMode::None: return "none";
    case RefineMode::Uniform: return "uniform:" + std::to_string(o.level);
    default: return "auto";
  }
}

std::uint64_t default_max_elements(std::size_t triangles) { return triangles + (std::uint64_t{1} << 20); }

void combine_cells(std::vector<PilotCell>& cells) {
  std::sort(cells.begin(), cells.end(), [](const PilotCell& a, const PilotCell& b) { return a.key < b.key; });
  std::size_t out = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (out > 0 && cells[out - 1].key == cells[i].key)
      add_cell(cells[out - 1], cells[i]);
    else
      cells[out++] = cells[i];
  }
  cells.resize(out);
}

void merge_cells(std::vector<PilotCell>& cells, const std::vector<PilotCell>& other, std::vector<PilotCell>& scratch) {
  scratch.clear();
  scratch.reserve(cells.size() + other.size());
  std::size_t i = 0, j = 0;
  while (i < cells.size() || j < other.size()) {
    if (j == other.size() || (i < cells.size() && cells[i].key < other[j].key)) {
      scratch.push_back(cells[i++]);
    } else if (i == cells.size() || other[j].key < cells[i].key) {
      scratch.push_back(other[j++]);
    } else {
      scratch.push_back(cells[i++]);
      add_cell(scratch.back(), other[j++]);
    }
  }
  cells.swap(scratch);
}

void Pilot::merge(std::vector<PilotCell> other) {
  if (cells.empty()) {
    cells = std::move(other);
    return;
  }
  std::vector<PilotCell> scratch;
  merge_cells(cells, other, scratch);
}

namespace {

// The quadtrees of every triangle, pruned for a given price of a split.
class Pruner {
 public:
  Pruner(const scene::Scene& scene, const scene::Color& total, const Pilot& pilot, const RefineOptions& o)
      : scene_(scene), map_(scene), pilot_(pilot), o_(o), depth_(pilot.depth) {
    const double top = std::max(total.max(), 1e-300);
    ratio_ = {total.r / top, total.g / top, total.b / top};
  }

  // The elements for a price lambda of a split, appended to out; returns the count.
  std::uint64_t run(double lambda, std::vector<Element>* out) {
    lambda_ = lambda;
    out_ = out;
    std::uint64_t count = 0;
    for (std::uint32_t t = 0; t < scene_.triangle_count(); ++t) {
      const Range front = range_of(t), behind = map_.has_back(t) ? range_of(map_.back(t)) : Range{0, 0};
      const std::size_t mark = out_ ? out_->size() : 0;
      const Node n = node(t, 0, 0, front, behind);
      if (out_ && out_->size() == mark) out_->push_back({t, 0, 0});
      count += n.elements;
    }
    return count;
  }

 private:
  struct Range {
    std::size_t lo, hi;
  };
  struct Side {
    double s = 0, q = 0;  // the scalar's sum and sum of squares over the node's hits
    std::uint64_t hits = 0;
  };
  struct Node {
    double error = 0;  // the best subtree's cost
    double leaf = 0;   // B: the squared error (times area) of the node left whole
    std::uint64_t elements = 1;
    Side side[2];
  };

  Range range_of(std::uint64_t surface) const {
    const auto& c = pilot_.cells;
    const std::uint64_t lo = surface << (2 * depth_), hi = (surface + 1) << (2 * depth_);
    auto less = [](const PilotCell& a, std::uint64_t k) { return a.key < k; };
    return {static_cast<std::size_t>(std::lower_bound(c.begin(), c.end(), lo, less) - c.begin()),
            static_cast<std::size_t>(std::lower_bound(c.begin(), c.end(), hi, less) - c.begin())};
  }

  Side cell_side(std::uint32_t t, const PilotCell& c) const {
    const scene::Color& rho = scene_.material_of(t).reflectance;
    Side s;
    s.s = rho.r * ratio_[0] * static_cast<double>(c.power[0]) + rho.g * ratio_[1] * static_cast<double>(c.power[1]) +
          rho.b * ratio_[2] * static_cast<double>(c.power[2]);
    s.q = static_cast<double>(c.square) * (kPilotScalarUnit * kPilotScalarUnit);  // back to the scalar's own units
    s.hits = c.hits;
    return s;
  }

  // The sub-range of cells (sorted by path within a side) inside child ch of (level, path).
  Range child_range(Range r, std::uint64_t surface, unsigned level, std::uint64_t path, unsigned ch) const {
    const auto& c = pilot_.cells;
    const unsigned shift = 2 * (depth_ - level - 1);
    const std::uint64_t base = surface << (2 * depth_);
    const std::uint64_t lo = base + (((path << 2) | ch) << shift), hi = base + (((path << 2) + ch + 1) << shift);
    auto less = [](const PilotCell& a, std::uint64_t k) { return a.key < k; };
    const auto first = c.begin() + static_cast<std::ptrdiff_t>(r.lo), last = c.begin() + static_cast<std::ptrdiff_t>(r.hi);
    return {static_cast<std::size_t>(std::lower_bound(first, last, lo, less) - c.begin()),
            static_cast<std::size_t>(std::lower_bound(first, last, hi, less) - c.begin())};
  }

  Node node(std::uint32_t t, unsigned level, std::uint64_t path, Range front, Range back) {
    Node n;
    const double area = scene_.area()[t] * std::ldexp(1.0, -2 * static_cast<int>(level));
    const std::uint64_t back_surface = map_.back(t);
    if (level == pilot_.depth_of(t)) {  // a cell: at most one per side
      if (front.hi > front.lo) n.side[0] = cell_side(t, pilot_.cells[front.lo]);
      if (back.hi > back.lo) n.side[1] = cell_side(t, pilot_.cells[back.lo]);
      return n;
    }
    if (front.hi == front.lo && back.hi == back.lo) return n;  // no hits: nothing to resolve
    const std::size_t mark = out_ ? out_->size() : 0;
    Node child[4];
    double children_error = 0, children_leaf = 0;
    std::uint64_t children_elements = 0;
    for (unsigned ch = 0; ch < 4; ++ch) {
      const Range f = child_range(front, t, level, path, ch);
      const Range b = back.hi > back.lo ? child_range(back, back_surface, level, path, ch) : Range{0, 0};
      const std::size_t before = out_ ? out_->size() : 0;
      child[ch] = node(t, level + 1, (path << 2) | ch, f, b);
      if (out_ && out_->size() == before) out_->push_back({t, static_cast<std::uint8_t>(level + 1), (path << 2) | ch});
      children_error += child[ch].error;
      children_leaf += child[ch].leaf;
      children_elements += child[ch].elements;
      for (unsigned k = 0; k < 2; ++k) {
        n.side[k].s += child[ch].side[k].s;
        n.side[k].q += child[ch].side[k].q;
        n.side[k].hits += child[ch].side[k].hits;
      }
    }
    // The children's spread against its expectation when v is uniform, per side.
    double real = 0, own = 0;
    bool counts = false;
    for (unsigned k = 0; k < 2; ++k) {
      const Side& v = n.side[k];
      if (v.hits == 0) continue;
      counts = counts || v.hits >= kMinHits;
      const double child_area = area / 4;
      double spread = -v.s * v.s / area, expected = -v.q / area;
      for (const Node& c : child) {
        spread += c.side[k].s * c.side[k].s / child_area;
        expected += c.side[k].q / child_area;
      }
      const double excess = spread - expected;
      if (excess > kSignificance * std::sqrt(6.0) * v.q / area) real += excess;
      own += v.s * v.s / area;
    }
    n.leaf = children_leaf + (counts ? real : 0);
    const double split_cost = children_error + o_.tolerance * o_.tolerance * own + lambda_;
    if (counts && level < o_.max_level && level < pilot_.depth_of(t) && split_cost < n.leaf) {
      n.error = split_cost;
      n.elements = children_elements;
    } else {
      n.error = n.leaf;
      n.elements = 1;
      if (out_) out_->resize(mark);  // merged back: the node is one element
    }
    return n;
  }

  const scene::Scene& scene_;
  const SurfaceMap map_;
  const Pilot& pilot_;
  const RefineOptions& o_;
  const unsigned depth_;
  std::array<double, 3> ratio_{};
  double lambda_ = 0;
  std::vector<Element>* out_ = nullptr;
};

}  // namespace

ElementMesh refine_elements(const scene::Scene& scene, const scene::Color& total_power, const Pilot& pilot,
                            const RefineOptions& options, RefineReport* report) {
  if (options.max_level > pilot.depth)
    throw std::invalid_argument("a refinement deeper (" + std::to_string(options.max_level) + ") than its pilot's cells (" +
                                std::to_string(pilot.depth) + ")");
  const std::uint64_t budget = options.max_elements ? options.max_elements : default_max_elements(scene.triangle_count());
  if (budget < scene.triangle_count())
    throw std::invalid_argument("--max-elements " + std::to_string(budget) + " is fewer than the scene's " +
                                std::to_string(scene.triangle_count()) + " triangles");
  Pruner pruner(scene, total_power, pilot, options);
  double lambda = 0;
  std::vector<Element> elements;
  if (pruner.run(0, &elements) > budget) {
    // The least price of a split that keeps to the budget: the count falls as lambda
    // grows; bracket it by doubling from the scale of one cell's squared value, then
    // bisect (48 halvings: to 4 10^-15 of the bracket, past any change of the count).
    double lo = 0, hi = 1;
    for (const PilotCell& c : pilot.cells)
      hi = std::max(hi, std::pow(static_cast<double>(c.power[0] + c.power[1] + c.power[2]), 2));
    while (pruner.run(hi, nullptr) > budget) hi *= 2;
    for (int i = 0; i < 48; ++i) {
      const double mid = (lo + hi) / 2;
      (pruner.run(mid, nullptr) > budget ? lo : hi) = mid;
    }
    lambda = hi;
    elements.clear();
    pruner.run(lambda, &elements);
  }
  ElementMesh mesh(std::move(elements), scene.triangle_count());
  if (report) {
    report->cells = pilot.cells.size();
    report->elements = mesh.size();
    report->splits = (mesh.size() - scene.triangle_count()) / 3;  // each split adds 3 elements
    report->lambda = lambda;
    report->per_level.assign(options.max_level + 1u, 0);
    for (const Element& e : mesh.elements()) ++report->per_level[e.level];
  }
  return mesh;
}

Refined pilot_and_refine(const ParticlePass& plain, const qmc::Sequence& sequence, const WalkOptions& walk, std::uint64_t paths,
                         unsigned threads, const RefineOptions& options) {
  const scene::Scene& scene = plain.scene();
  Refined r;
  Pilot pilot;
  pilot.depth = options.max_level;
  pilot.triangle_depth = pilot_depths(scene, options.max_level);
  // No triangle large enough to split (every cell would be a whole triangle): no pilot.
  if (std::all_of(pilot.triangle_depth.begin(), pilot.triangle_depth.end(), [](std::uint8_t d) { return d == 0; })) {
    r.report.elements = scene.triangle_count();
    r.report.per_level = {scene.triangle_count()};
    return r;
  }
  const std::uint64_t pilot_paths =
      std::min(options.pilot_paths ? options.pilot_paths : pilot_paths_for(walk.termination), paths);
  WalkOptions pilot_walk = walk;
  if (walk.termination == Termination::Discrete) pilot_walk.termination = Termination::Roulette;
  TallyTotals& counts = r.tallies;  // the pilot's counts and totals; add_pilot sizes its per-surface tallies
  plain.trace_pilot(sequence, pilot_walk, 0, pilot_paths, threads, counts, pilot);
  ElementMesh mesh = refine_elements(scene, plain.total_power(), pilot, options, &r.report);
  r.report.pilot_paths = pilot_paths;
  add_pilot(scene, mesh, pilot, r.tallies);
  if (mesh.size() != scene.triangle_count()) r.mesh.emplace(std::move(mesh));
  return r;
}

void add_pilot(const scene::Scene& scene, const ElementMesh& mesh, const Pilot& pilot, Tallies& tallies) {
  const std::size_t triangles = scene.triangle_count();
  const SurfaceMap sides(scene), surfaces(scene, mesh);  // the pilot's (triangles') and the mesh's
  if (tallies.incoming.empty()) tallies.resize(surfaces.size());
  if (tallies.incoming.size() != surfaces.size()) throw std::invalid_argument("tallies of another element mesh");
  for (std::uint32_t t = 0; t < triangles; ++t)
    if (mesh.max_level(t) > pilot.depth_of(t))
      throw std::invalid_argument("an element mesh finer than the pilot's cells (triangle " + std::to_string(t) + ")");
  const std::uint64_t mask = (std::uint64_t{1} << (2 * pilot.depth)) - 1;
  for (const PilotCell& c : pilot.cells) {
    const std::uint64_t surface = c.key >> (2 * pilot.depth);
    if (surface >= sides.size()) throw std::invalid_argument("a pilot of another scene");
    const SurfaceMap::Side side = sides.side_of(static_cast<std::uint32_t>(surface));
    const std::uint32_t into = surfaces.surface(mesh.locate_path(side.piece, pilot.depth, c.key & mask), side.back);
    for (std::size_t k = 0; k < 3; ++k) tallies.incoming[into][k] += c.power[k];
  }
}

}  // namespace qmcrad::solver
