#pragma once
// How two faces of a scene meet: overlapping in one plane, crossing or touching
// (qmcrad-mesh check and clean, validate.cpp).

#include <array>
#include <cstdint>

#include "qmcrad/scene/geometry.hpp"
#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene::detail {

/// Whether a face through pa with unit normal na and one through pb with unit normal nb lie
/// in one plane: parallel (either facing, to 1e-12: rounding of unit normals) and pb within
/// tol of a's plane.
bool in_one_plane(const Vec3& pa, const Vec3& na, const Vec3& pb, const Vec3& nb, double tol);

/// What two triangles in (nearly) one plane of unit normal n have in common: its area and
/// its diameter.
struct Overlap {
  double area = 0, diameter = 0;
};
Overlap overlap_of(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b, const Vec3& n);

/// Whether coplanar faces with corners pa and pb overlap by more than a sliver (10^-9 of
/// the smaller's area, and wider than tol): touching at an edge or a corner is not an
/// overlap.
bool overlaps(const std::array<Vec3, 3>& pa, const std::array<Vec3, 3>& pb, double tol);

/// Whether faces a and b of s, which meet other than at shared edges and vertices and not
/// in one plane, pass through each other (beyond tol), rather than touch.
bool crossing(const Scene& s, std::uint32_t a, std::uint32_t b, double tol);

}  // namespace qmcrad::scene::detail
