#pragma once
// The elements a solution lives on: per scene triangle, a quadtree of 4-way midpoint
// subdivisions in barycentric coordinates, whose leaves are the elements. Geometry, BVH
// and fingerprint stay the scene's; an element is addressed by its triangle, its level
// and its path (the child taken at each level, 2 bits a level, the first most
// significant), so a particle's hit, given in barycentric coordinates, finds its element
// by arithmetic alone, without another ray.
//
// Children of a sub-triangle with corners (P0, P1, P2) and edge midpoints m01, m12, m20:
//   0: (P0, m01, m20)   1: (m01, P1, m12)   2: (m20, m12, P2)   3: (m01, m12, m20)
// each with a quarter of the area; all four keep the parent's winding.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace qmcrad::solver {

/// A piece of one scene triangle: the triangle split level times, path the base-4 digits
/// of the children taken (the first level most significant). Level 0 is the whole triangle.
struct Element {
  std::uint32_t triangle = 0;
  std::uint8_t level = 0;
  std::uint64_t path = 0;
  friend bool operator==(const Element&, const Element&) = default;
};
inline constexpr std::uint8_t kMaxElementLevel = 31;  ///< 2 bits a level in a 64-bit path

/// Barycentric coordinates (weights of the triangle's vertices 0, 1, 2).
using Barycentric = std::array<double, 3>;

/// Why elements do not partition triangles 0 .. triangles - 1 exactly ("" when they do):
/// they must be sorted by triangle and, within one, in quadtree order, each starting where
/// the one before ends (in exact integers of 4^-31 of the triangle), the last at the whole.
std::string partition_error(const std::vector<Element>& elements, std::uint64_t triangles);

/// The child (0..3) of a sub-triangle that holds the point with local barycentric
/// coordinates w, and w rewritten in the child's own coordinates (exact doublings, then
/// one subtraction for the middle child). Ties go to the lower child.
unsigned descend(Barycentric& w);

/// The corners of an element in its triangle's barycentric coordinates.
std::array<Barycentric, 3> element_corners(const Element& e);

/// The fraction of its triangle's area an element covers, 4^-level.
double area_fraction(const Element& e);

/// The leaves of every scene triangle, in the order of the solution file's element table.
class ElementMesh {
 public:
  /// One element per triangle (the scene's own mesh).
  static ElementMesh whole(std::size_t triangles);
  /// Every triangle split level times (4^level elements each).
  static ElementMesh uniform(std::size_t triangles, std::uint8_t level);
  /// A partition as a file holds it; throws std::invalid_argument saying why it is not one.
  ElementMesh(std::vector<Element> elements, std::size_t triangles);

  std::size_t size() const { return elements_.size(); }
  std::size_t triangles() const { return first_.size() - 1; }
  const std::vector<Element>& elements() const { return elements_; }
  /// The elements of triangle t: [first(t), first(t + 1)).
  std::uint32_t first(std::uint32_t t) const { return first_[t]; }

  /// The index of the element of triangle t that holds the point with barycentric
  /// coordinates w (w[0] + w[1] + w[2] = 1). The same point always finds the same element.
  std::uint32_t locate(std::uint32_t t, Barycentric w) const;
  /// The index of the element of triangle t that holds the sub-triangle at (level, path),
  /// level at least the triangle's deepest element's (a refinement's pilot cells are).
  std::uint32_t locate_path(std::uint32_t t, unsigned level, std::uint64_t path) const;
  /// The deepest level of triangle t's elements.
  unsigned max_level(std::uint32_t t) const { return max_level_[t]; }

 private:
  ElementMesh() = default;
  void index();
  std::uint64_t path_to(Barycentric w, unsigned depth) const;

  // Levels up to kGridLevels find a point's path from the level's regular grid of
  // sub-triangles (two floors and a table) instead of depth branchy descents:
  // grid_paths_[depth][2 (i 2^depth + j) + down] for the cell at (floor(2^depth w1),
  // floor(2^depth w2)), upper or lower half. Empty for the levels no triangle reaches.
  static constexpr unsigned kGridLevels = 8;
  std::array<std::vector<std::uint32_t>, kGridLevels + 1> grid_paths_;

  std::vector<Element> elements_;
  std::vector<std::uint32_t> first_;     // per triangle, and one past the last
  std::vector<std::uint8_t> max_level_;  // per triangle: the deepest of its elements
};

}  // namespace qmcrad::solver
