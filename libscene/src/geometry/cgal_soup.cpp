#include "cgal_soup.hpp"

#include <algorithm>
#include <map>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

namespace qmcrad::scene::detail {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
namespace PMP = CGAL::Polygon_mesh_processing;

std::vector<Point> to_points(const std::vector<Vec3>& points) {
  std::vector<Point> out;
  out.reserve(points.size());
  for (const Vec3& p : points) out.emplace_back(p.x, p.y, p.z);
  return out;
}

std::vector<std::vector<std::size_t>> to_polygons(const Triangles& triangles) {
  std::vector<std::vector<std::size_t>> out;
  out.reserve(triangles.size());
  for (const auto& t : triangles) out.push_back({t[0], t[1], t[2]});
  return out;
}

}  // namespace

std::vector<std::uint8_t> orient_soup(const std::vector<Vec3>& points, const Triangles& triangles) {
  std::vector<Point> pts = to_points(points);
  auto polygons = to_polygons(triangles);
  // Orienting may duplicate points (at non-manifold vertices): map copies back by position.
  PMP::orient_polygon_soup(pts, polygons);
  std::map<std::array<double, 3>, std::size_t> first;
  for (std::size_t k = 0; k < points.size(); ++k) first.emplace(std::array<double, 3>{points[k].x, points[k].y, points[k].z}, k);
  std::vector<std::uint8_t> flipped(triangles.size(), 0);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    std::array<std::size_t, 3> p{};
    for (std::size_t c = 0; c < 3; ++c) {
      std::size_t v = polygons[f][c];
      if (v >= points.size()) v = first.at({pts[v].x(), pts[v].y(), pts[v].z()});
      p[c] = v;
    }
    // The same cycle reversed? (Same vertex set; orient only ever reverses.)
    const auto& t = triangles[f];
    const bool same = (p[0] == t[0] && p[1] == t[1]) || (p[0] == t[1] && p[1] == t[2]) || (p[0] == t[2] && p[1] == t[0]);
    flipped[f] = same ? 0 : 1;
  }
  return flipped;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> self_intersecting_pairs(const std::vector<Vec3>& points,
                                                                             const Triangles& triangles) {
  std::vector<Point> pts = to_points(points);
  auto polygons = to_polygons(triangles);
  PMP::orient_polygon_soup(pts, polygons);  // makes the soup a valid polygon mesh
  CGAL::Surface_mesh<Point> mesh;
  PMP::polygon_soup_to_polygon_mesh(pts, polygons, mesh);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  if (mesh.number_of_faces() != triangles.size()) return out;  // cannot map faces back
  using Face = CGAL::Surface_mesh<Point>::Face_index;
  std::vector<std::pair<Face, Face>> pairs;
  // The pairs found do not depend on the thread count; their order may, so they are sorted.
  PMP::self_intersections<CGAL::Parallel_if_available_tag>(mesh, std::back_inserter(pairs));
  for (const auto& [a, b] : pairs) {
    const auto i = static_cast<std::uint32_t>(a.idx()), j = static_cast<std::uint32_t>(b.idx());
    out.emplace_back(std::min(i, j), std::max(i, j));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace qmcrad::scene::detail
