#pragma once
// The CGAL parts of validation and clean-up, behind a plain interface: CGAL's headers
// take a minute to compile, so they stay in cgal_soup.cpp and cgal_cut.cpp alone.

#include <array>
#include <cstdint>
#include <optional>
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

/// Where two triangles (not degenerate) meet when that is a segment, computed exactly and
/// rounded; none when they meet at a point, overlap in one plane or do not meet.
std::optional<std::array<Vec3, 2>> meeting_segment(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b);

/// A soup cut along the lines where its faces meet: the points (the input's, then the
/// cuts'), the pieces, per piece the index of the input face it lies in, and how many
/// pieces were dropped as lying under a later face in one plane.
struct Refinement {
  std::vector<Vec3> points;
  Triangles pieces;
  std::vector<std::uint32_t> origin;
  std::size_t covered = 0;
};
/// Two faces to cut along each other: crossing (along the segment where they meet), or in
/// one plane facing the same way (along each other's edges; the part of the earlier, by
/// index, under the later is dropped: a decal is written after the surface it lies on).
struct CutPair {
  std::uint32_t a = 0, b = 0;
  bool coplanar = false;
};
/// Each face (not degenerate) cut on its own by an exact constrained triangulation of its
/// edges and its cuts (cgal_cut.cpp). Pieces are not shared between faces: where a cut
/// ends on a face's edge, the neighbour keeps that edge (a T-junction, no gap), and the
/// two faces' copies of a point on their common cut agree to rounding (clean welds them).
Refinement cut_soup(const std::vector<Vec3>& points, const Triangles& triangles, const std::vector<CutPair>& pairs);

}  // namespace qmcrad::scene::detail
