#pragma once
// Polygon triangulation by ear clipping in the polygon's best-fit plane (Newell's normal),
// for the planar, simple polygons of mesh files, convex or concave. Triangles keep the
// polygon's winding.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "qmcrad/scene/geometry.hpp"

namespace qmcrad::scene {

/// Triangulates polygon (indices into points, in order). Returns n - 2 triangles. When no
/// ear can be found (a self-intersecting or degenerate polygon), the rest is fanned and
/// *fell_back is set.
std::vector<std::array<std::uint32_t, 3>> triangulate_polygon(std::span<const Vec3> points,
                                                              std::span<const std::uint32_t> polygon, bool* fell_back = nullptr);

}  // namespace qmcrad::scene
