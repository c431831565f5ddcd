// clean --split-crossings' cutting: each face cut on its own, in its plane, by a constrained
// Delaunay triangulation (CGAL's, exact) of its edges and the lines where other faces meet
// it. The second CGAL translation unit (cgal_soup.hpp says why they are apart).
//
// Why not CGAL 5.5's autorefine, which this replaced: it refuses three faces through one
// point ("Non-handled triple intersection"), which is every face through two that overlap
// in one plane, and it crashes (a segfault, not an exception) on four faces of assimp's
// regr01.obj, a 440 m x 1 cm strip drawn twice with different diagonals (CGAL issue 3183;
// fixed only by CGAL 6's autorefine_triangle_soup).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/intersections.h>

#include "cgal_soup.hpp"

namespace qmcrad::scene::detail {

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using P2 = K::Point_2;
using P3 = K::Point_3;
// A vertex's info: the input point it is (a corner of the face), or -1 for a new one.
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::int64_t, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact intersections: where two cut lines cross inside a face, the point is constructed
// exactly, so a face through two others (the triple intersection) is cut like any other.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_intersections_tag>;

// A face's plane, and the axis dropped to flatten it: the normal's largest component, so
// the flattening is one-to-one and its 2-d coordinates are the 3-d ones, unrounded.
struct Plane {
  std::array<Vec3, 3> corners;
  Vec3 normal;
  int drop = 2;
};

Plane plane_of(const std::vector<Vec3>& points, const std::array<std::uint32_t, 3>& t) {
  Plane p{{points[t[0]], points[t[1]], points[t[2]]}, {}, 2};
  p.normal = cross(p.corners[1] - p.corners[0], p.corners[2] - p.corners[0]);
  const double ax = std::abs(p.normal.x), ay = std::abs(p.normal.y), az = std::abs(p.normal.z);
  p.drop = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  return p;
}

double coordinate(const Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

P2 flat(const Vec3& v, int drop) { return drop == 0 ? P2(v.y, v.z) : drop == 1 ? P2(v.z, v.x) : P2(v.x, v.y); }
P2 flat(const P3& v, int drop) { return drop == 0 ? P2(v.y(), v.z()) : drop == 1 ? P2(v.z(), v.x()) : P2(v.x(), v.y()); }

// A flattened point back on the face's plane: the dropped coordinate from the plane's
// equation (the normal's dropped component is its largest, so the division is safe).
Vec3 lift(const P2& q, const Plane& p) {
  const double u = CGAL::to_double(q.x()), v = CGAL::to_double(q.y());
  const int a = (p.drop + 1) % 3, b = (p.drop + 2) % 3;
  const Vec3& o = p.corners[0];
  const double w = coordinate(o, p.drop) -
                   (coordinate(p.normal, a) * (u - coordinate(o, a)) + coordinate(p.normal, b) * (v - coordinate(o, b))) /
                       coordinate(p.normal, p.drop);
  return p.drop == 0 ? Vec3{w, u, v} : p.drop == 1 ? Vec3{v, w, u} : Vec3{u, v, w};
}

// Whether q lies strictly inside the flattened triangle t (either winding).
bool strictly_inside(const P2& q, const std::array<P2, 3>& t) {
  const CGAL::Orientation o = CGAL::orientation(t[0], t[1], t[2]);
  for (std::size_t e = 0; e < 3; ++e)
    if (CGAL::orientation(t[e], t[(e + 1) % 3], q) != o) return false;
  return true;
}

P3 exact(const Vec3& v) { return P3(v.x, v.y, v.z); }

}  // namespace

std::optional<std::array<Vec3, 2>> meeting_segment(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b) {
  const K::Triangle_3 ta(exact(a[0]), exact(a[1]), exact(a[2])), tb(exact(b[0]), exact(b[1]), exact(b[2]));
  const auto meet = CGAL::intersection(ta, tb);
  if (!meet) return std::nullopt;
  const auto* seg = boost::get<K::Segment_3>(&*meet);
  if (!seg) return std::nullopt;
  const auto rounded = [](const P3& p) { return Vec3{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}; };
  return std::array<Vec3, 2>{rounded(seg->source()), rounded(seg->target())};
}

Refinement cut_soup(const std::vector<Vec3>& points, const Triangles& triangles, const std::vector<CutPair>& pairs) {
  Refinement out;
  out.points = points;
  std::vector<Plane> planes;
  planes.reserve(triangles.size());
  for (const auto& t : triangles) planes.push_back(plane_of(points, t));
  // Per face, the segments (3-d, exact) that cut it, and the later faces over it in its plane.
  std::vector<std::vector<std::array<P3, 2>>> cuts(triangles.size());
  std::vector<std::vector<std::uint32_t>> under(triangles.size());
  for (const CutPair& pair : pairs) {
    const std::uint32_t a = pair.a, b = pair.b;
    if (pair.coplanar) {
      // Each is cut along the other's edges; the earlier's part under the later goes.
      for (std::size_t e = 0; e < 3; ++e) {
        cuts[a].push_back({exact(points[triangles[b][e]]), exact(points[triangles[b][(e + 1) % 3]])});
        cuts[b].push_back({exact(points[triangles[a][e]]), exact(points[triangles[a][(e + 1) % 3]])});
      }
      under[std::min(a, b)].push_back(std::max(a, b));
      continue;
    }
    const K::Triangle_3 ta(exact(points[triangles[a][0]]), exact(points[triangles[a][1]]), exact(points[triangles[a][2]]));
    const K::Triangle_3 tb(exact(points[triangles[b][0]]), exact(points[triangles[b][1]]), exact(points[triangles[b][2]]));
    const auto meet = CGAL::intersection(ta, tb);
    if (!meet) continue;
    if (const auto* s = boost::get<K::Segment_3>(&*meet)) {
      cuts[a].push_back({s->source(), s->target()});
      cuts[b].push_back({s->source(), s->target()});
    }
  }
  for (std::uint32_t f = 0; f < triangles.size(); ++f) {
    const Plane& p = planes[f];
    const std::array<P2, 3> corners{flat(p.corners[0], p.drop), flat(p.corners[1], p.drop), flat(p.corners[2], p.drop)};
    Cdt cdt;
    std::array<Cdt::Vertex_handle, 3> v{};
    for (std::size_t k = 0; k < 3; ++k) v[k] = cdt.insert(corners[k]);
    for (std::size_t k = 0; k < 3; ++k) cdt.insert_constraint(v[k], v[(k + 1) % 3]);
    for (const auto& s : cuts[f]) {
      const P2 q0 = flat(s[0], p.drop), q1 = flat(s[1], p.drop);
      if (q0 != q1) cdt.insert_constraint(q0, q1);
    }
    // The points the cuts made are new (-1) until a piece names them; the corners are
    // the input's own (a cut through a corner finds its vertex, and keeps it).
    for (auto h = cdt.finite_vertices_begin(); h != cdt.finite_vertices_end(); ++h) h->info() = -1;
    for (std::size_t k = 0; k < 3; ++k) v[k]->info() = triangles[f][k];
    std::vector<std::array<P2, 3>> over;
    for (const std::uint32_t g : under[f])
      over.push_back(
          {flat(planes[g].corners[0], p.drop), flat(planes[g].corners[1], p.drop), flat(planes[g].corners[2], p.drop)});
    for (auto fit = cdt.finite_faces_begin(); fit != cdt.finite_faces_end(); ++fit) {
      const P2 centre = CGAL::centroid(fit->vertex(0)->point(), fit->vertex(1)->point(), fit->vertex(2)->point());
      // The face's own edges are constraints: a triangle of the triangulation lies wholly
      // in the face or wholly out, and so (cut along their edges) in a later face or out.
      if (!strictly_inside(centre, corners)) continue;
      if (std::any_of(over.begin(), over.end(), [&](const auto& t) { return strictly_inside(centre, t); })) {
        ++out.covered;
        continue;
      }
      std::array<std::uint32_t, 3> piece{};
      for (int k = 0; k < 3; ++k) {
        const Cdt::Vertex_handle h = fit->vertex(k);
        if (h->info() < 0) {
          h->info() = static_cast<std::int64_t>(out.points.size());
          out.points.push_back(lift(h->point(), p));
        }
        piece[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(h->info());
      }
      out.pieces.push_back(piece);
      out.origin.push_back(f);
    }
  }
  return out;
}

}  // namespace qmcrad::scene::detail
