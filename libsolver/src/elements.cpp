#include "qmcrad/solver/elements.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace qmcrad::solver {

namespace {

constexpr std::uint64_t kWhole = std::uint64_t{1} << (2 * kMaxElementLevel);

// Where an element starts in its triangle's quadtree order, in units of 4^-31 of it.
std::uint64_t start_of(const Element& e) { return e.path << (2u * (kMaxElementLevel - unsigned{e.level})); }
std::uint64_t size_of(const Element& e) { return std::uint64_t{1} << (2u * (kMaxElementLevel - unsigned{e.level})); }

// The path of the sub-triangle at depth that holds w, one descend() a level.
std::uint64_t descent(Barycentric w, unsigned depth) {
  std::uint64_t path = 0;
  for (unsigned l = 0; l < depth; ++l) path = (path << 2) | descend(w);
  return path;
}

Barycentric midpoint(const Barycentric& a, const Barycentric& b) {
  return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
}

}  // namespace

std::string partition_error(const std::vector<Element>& elements, std::uint64_t triangles) {
  std::uint64_t triangle = 0, cursor = 0;  // the triangle being covered, and how much of it is
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const Element& e = elements[k];
    const std::string at = "element " + std::to_string(k) + " ";
    if (e.triangle != triangle) return at + "is on triangle " + std::to_string(e.triangle) + ", not " + std::to_string(triangle);
    if (e.level > kMaxElementLevel) return at + "has level " + std::to_string(e.level);
    if ((e.path >> (2u * e.level)) != 0) return at + "has a path past its level";
    if (start_of(e) != cursor) return at + "does not start where the one before ends (a gap or an overlap)";
    cursor += size_of(e);
    if (cursor == kWhole) ++triangle, cursor = 0;
  }
  if (cursor != 0 || triangle != triangles) return "the elements do not cover the " + std::to_string(triangles) + " triangles";
  return "";
}

unsigned descend(Barycentric& w) {
  if (w[0] >= 0.5) {
    w = {2 * w[0] - 1, 2 * w[1], 2 * w[2]};
    return 0;
  }
  if (w[1] >= 0.5) {
    w = {2 * w[0], 2 * w[1] - 1, 2 * w[2]};
    return 1;
  }
  if (w[2] >= 0.5) {
    w = {2 * w[0], 2 * w[1], 2 * w[2] - 1};
    return 2;
  }
  // The middle child (m01, m12, m20): a point a P0 + b P1 + c P2 is
  // (1 - 2c) m01 + (1 - 2a) m12 + (1 - 2b) m20.
  w = {1 - 2 * w[2], 1 - 2 * w[0], 1 - 2 * w[1]};
  return 3;
}

std::array<Barycentric, 3> element_corners(const Element& e) {
  std::array<Barycentric, 3> p{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (unsigned l = 0; l < e.level; ++l) {
    const unsigned child = static_cast<unsigned>(e.path >> (2u * (e.level - 1u - l))) & 3u;
    const Barycentric m01 = midpoint(p[0], p[1]), m12 = midpoint(p[1], p[2]), m20 = midpoint(p[2], p[0]);
    switch (child) {
      case 0: p = {p[0], m01, m20}; break;
      case 1: p = {m01, p[1], m12}; break;
      case 2: p = {m20, m12, p[2]}; break;
      default: p = {m01, m12, m20}; break;
    }
  }
  return p;
}

double area_fraction(const Element& e) { return std::ldexp(1.0, -2 * static_cast<int>(e.level)); }

ElementMesh ElementMesh::whole(std::size_t triangles) { return uniform(triangles, 0); }

ElementMesh ElementMesh::uniform(std::size_t triangles, std::uint8_t level) {
  if (level > kMaxElementLevel) throw std::invalid_argument("an element level above " + std::to_string(kMaxElementLevel));
  ElementMesh m;
  const std::uint64_t per = std::uint64_t{1} << (2u * level);
  m.elements_.reserve(triangles * per);
  for (std::size_t t = 0; t < triangles; ++t)
    for (std::uint64_t p = 0; p < per; ++p) m.elements_.push_back({static_cast<std::uint32_t>(t), level, p});
  m.first_.resize(triangles + 1);
  m.index();
  return m;
}

ElementMesh::ElementMesh(std::vector<Element> elements, std::size_t triangles) : elements_(std::move(elements)) {
  if (const std::string why = partition_error(elements_, triangles); !why.empty()) throw std::invalid_argument(why);
  first_.resize(triangles + 1);
  index();
}

void ElementMesh::index() {
  const std::size_t n = first_.size() - 1;
  max_level_.assign(n, 0);
  std::fill(first_.begin(), first_.end(), 0u);
  for (const Element& e : elements_) {
    ++first_[e.triangle + 1];
    max_level_[e.triangle] = std::max(max_level_[e.triangle], e.level);
  }
  for (std::size_t t = 0; t < n; ++t) first_[t + 1] += first_[t];
  // Each grid level a triangle descends to: every cell's path, from its centroid.
  for (auto& g : grid_paths_) g.clear();
  for (const std::uint8_t depth : max_level_) {
    if (depth == 0 || depth > kGridLevels || !grid_paths_[depth].empty()) continue;
    const std::uint32_t cells = 1u << depth;
    std::vector<std::uint32_t>& g = grid_paths_[depth];
    g.assign(2 * std::size_t{cells} * cells, 0);
    for (std::uint32_t i = 0; i < cells; ++i)
      for (std::uint32_t j = 0; i + j < cells; ++j)
        for (std::uint32_t down = 0; down < (i + j + 1 < cells ? 2u : 1u); ++down) {
          const double a = (i + (down ? 2.0 : 1.0) / 3) / cells, b = (j + (down ? 2.0 : 1.0) / 3) / cells;
          g[2 * (std::size_t{i} * cells + j) + down] = static_cast<std::uint32_t>(descent({1 - a - b, a, b}, depth));
        }
  }
}

std::uint64_t ElementMesh::path_to(Barycentric w, unsigned depth) const {
  if (depth <= kGridLevels) {
    // The cell of the level's grid that holds w, unless w is within 10^-9 of one of the
    // grid's lines (or outside the triangle): descend()'s doublings and its middle child's
    // subtraction round by a few ulps, so only there could the two disagree. The floors
    // and fractions are exact (a power-of-two scale of a double).
    constexpr double kNear = 1e-9;
    const std::int64_t n = std::int64_t{1} << depth, last = n - 1;  // the row i + j = last has no lower halves
    const auto cells = static_cast<double>(n);
    const double x = cells * w[1], y = cells * w[2];
    const auto i = static_cast<std::int64_t>(x), j = static_cast<std::int64_t>(y);
    const double fx = x - static_cast<double>(i), fy = y - static_cast<double>(j), s = fx + fy;
    const double far_x = std::min(fx, 1 - fx), far_y = std::min(fy, 1 - fy), far_s = std::abs(s - 1);
    const double z = cells * w[0] - static_cast<double>(last - i - j);  // w0's grid position
    if (std::min({far_x, far_y, far_s}) > kNear && std::abs(z - (1 - s)) < kNear && i >= 0 && j >= 0 && i + j <= last &&
        (i + j < last || s < 1))
      return grid_paths_[depth][static_cast<std::size_t>(2 * (i * n + j)) + (s > 1)];
  }
  return descent(w, depth);
}

std::uint32_t ElementMesh::locate(std::uint32_t t, Barycentric w) const {
  const std::uint32_t lo = first_[t], hi = first_[t + 1];
  if (hi - lo == 1) return lo;  // a whole triangle, the common case
  // The point's address down to the triangle's deepest level, then the last element that
  // starts at or before it.
  const unsigned depth = max_level_[t];
  return locate_path(t, depth, path_to(w, depth));
}

std::uint32_t ElementMesh::locate_path(std::uint32_t t, unsigned level, std::uint64_t path) const {
  const std::uint32_t lo = first_[t], hi = first_[t + 1];
  if (hi - lo == 1) return lo;
  // A triangle refined uniformly to its deepest level (4^depth elements, in path order):
  // the element is the path itself.
  if (level < 16 && level == max_level_[t] && hi - lo == std::uint32_t{1} << (2 * level))
    return lo + static_cast<std::uint32_t>(path);
  const std::uint64_t key = path << (2u * (kMaxElementLevel - level));
  const auto it = std::upper_bound(elements_.begin() + lo, elements_.begin() + hi, key,
                                   [](std::uint64_t k, const Element& e) { return k < start_of(e); });
  return static_cast<std::uint32_t>((it - elements_.begin()) - 1);
}

}  // namespace qmcrad::solver
