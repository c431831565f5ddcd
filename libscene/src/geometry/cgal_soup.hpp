#pragma once
// The CGAL parts of validation and clean-up, behind a plain interface: CGAL's headers
// take a minute to compile, so they stay in cgal_soup.cpp alone.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "qmcrad/scene/geometry.hpp"

namespace qmcrad::scene::detail {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

/// Orients the triangles consistently within each connected part (orient_polygon_soup).
/// Returns, per triangle, 1 when it was reversed. Points are not changed.
std::vector<std::uint8_t> orient_soup(const std::vector<Vec3>& points, const Triangles& triangles);

/// Pairs of triangles (indices) that intersect other than along a shared edge or at a
/// shared vertex. The triangles must not be degenerate.
std::vector<std::pair<std::uint32_t, std::uint32_t>> self_intersecting_pairs(const std::vector<Vec3>& points,
                                                                             const Triangles& triangles);

/// A soup cut along the lines where its faces meet: the points (CGAL's, the cuts' among
/// them), the pieces, and per piece the index of the input face it lies in.
struct Refinement {
  std::vector<Vec3> points;
  Triangles pieces;
  std::vector<std::uint32_t> origin;
};
/// CGAL 5.5's experimental autorefine of the soup (its faces not degenerate); throws
/// std::runtime_error saying why when CGAL cannot (its assertions on degenerate input).
Refinement autorefine_soup(const std::vector<Vec3>& points, const Triangles& triangles);

}  // namespace qmcrad::scene::detail
