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
}

std::uint32_t ElementMesh::locate(std::uint32_t t, Barycentric w) const {
  const std::uint32_t lo = first_[t], hi = first_[t + 1];
  if (hi - lo == 1) return lo;  // a whole triangle, the common case
  // The point's address down to the triangle's deepest level, then the last element that
  // starts at or before it.
  std::uint64_t path = 0;
  const unsigned depth = max_level_[t];
  for (unsigned l = 0; l < depth; ++l) path = (path << 2) | descend(w);
  return locate_path(t, depth, path);
}

std::uint32_t ElementMesh::locate_path(std::uint32_t t, unsigned level, std::uint64_t path) const {
  const std::uint32_t lo = first_[t], hi = first_[t + 1];
  if (hi - lo == 1) return lo;
  // A triangle refined uniformly to its deepest level (4^depth elements, in path order):
  // the element is the path itself.
  if (level < 16 && level == max_level_[t] && hi - lo == std::uint32_t{1} << (2 * level)) return lo + static_cast<std::uint32_t>(path);
  const std::uint64_t key = path << (2u * (kMaxElementLevel - level));
  const auto it = std::upper_bound(elements_.begin() + lo, elements_.begin() + hi, key,
                                   [](std::uint64_t k, const Element& e) { return k < start_of(e); });
  return static_cast<std::uint32_t>((it - elements_.begin()) - 1);
}

}  // namespace qmcrad::solver
