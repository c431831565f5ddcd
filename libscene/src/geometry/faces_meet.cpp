#include "faces_meet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "cgal_soup.hpp"

namespace qmcrad::scene::detail {

bool in_one_plane(const Vec3& pa, const Vec3& na, const Vec3& pb, const Vec3& nb, double tol) {
  return std::abs(std::abs(dot(na, nb)) - 1) < 1e-12 && std::abs(dot(pb - pa, na)) <= tol;
}

// The part two triangles in (nearly) one plane of normal n have in common: a clipped by b's
// edges in the plane that n is most nearly normal to (Sutherland-Hodgman), its area back
// in 3-d and its diameter in that plane. Cut pieces of one face meet at its cut's points,
// whose rounding tilts them by 1e-17: CGAL then finds them intersecting, this finds their
// common area 0.
Overlap overlap_of(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b, const Vec3& n) {
  const double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  const int drop = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
  using P = std::array<double, 2>;
  auto flat = [&](const Vec3& v) { return drop == 0 ? P{v.y, v.z} : drop == 1 ? P{v.z, v.x} : P{v.x, v.y}; };
  auto side = [](const P& p, const P& q, const P& r) { return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]); };
  std::vector<P> poly{flat(a[0]), flat(a[1]), flat(a[2])};
  std::array<P, 3> clip{flat(b[0]), flat(b[1]), flat(b[2])};
  if (side(clip[0], clip[1], clip[2]) < 0) std::swap(clip[1], clip[2]);
  for (std::size_t e = 0; e < 3 && !poly.empty(); ++e) {
    const P p = clip[e], q = clip[(e + 1) % 3];
    std::vector<P> next;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const P u = poly[i], v = poly[(i + 1) % poly.size()];
      const double su = side(p, q, u), sv = side(p, q, v);
      if (su >= 0) next.push_back(u);
      if ((su >= 0) != (sv >= 0)) {
        const double t = su / (su - sv);
        next.push_back({u[0] + t * (v[0] - u[0]), u[1] + t * (v[1] - u[1])});
      }
    }
    poly = std::move(next);
  }
  double twice = 0;
  for (std::size_t i = 0; i < poly.size(); ++i)
    twice += poly[i][0] * poly[(i + 1) % poly.size()][1] - poly[(i + 1) % poly.size()][0] * poly[i][1];
  const double scale = drop == 0 ? ax : drop == 1 ? ay : az;  // the projection's area factor
  double diameter = 0;
  for (std::size_t i = 0; i < poly.size(); ++i)
    for (std::size_t j = i + 1; j < poly.size(); ++j)
      diameter = std::max(diameter, std::hypot(poly[i][0] - poly[j][0], poly[i][1] - poly[j][1]));
  return {0.5 * std::abs(twice) / scale, diameter};
}

// Whether coplanar faces with corners pa and pb overlap by more than a sliver: more than
// 10^-9 of the smaller's area, and wider than tol (the area over the diameter: a strip
// narrower than the weld tolerance is two faces touching along an edge, as welding sees
// them; cut faces' corners, rounded, leave such strips 10^-9 m wide along their cuts).
bool overlaps(const std::array<Vec3, 3>& pa, const std::array<Vec3, 3>& pb, double tol) {
  const Vec3 na = cross(pa[1] - pa[0], pa[2] - pa[0]), nb = cross(pb[1] - pb[0], pb[2] - pb[0]);
  const double smaller = 0.5 * std::min(length(na), length(nb));
  const Overlap o = overlap_of(pa, pb, (1 / length(na)) * na);
  return o.area > 1e-9 * smaller && o.area > tol * o.diameter;
}

// Whether faces a and b, which meet other than at shared edges and vertices and not in one
// plane, cross: the surfaces pass through each other, along a segment longer than tol whose
// middle lies more than tol inside both. Otherwise they touch: one lies on one side of the
// other's plane (a column on a floor), or they meet at a point or along one's edge (a
// corner of one on an edge of the other, both straddling the other's plane).
bool crossing(const Scene& s, std::uint32_t a, std::uint32_t b, double tol) {
  const auto straddles = [&](std::uint32_t f, std::uint32_t g) {
    const Vec3 n = s.normal()[g], p = s.vertex(g, 0);
    bool above = false, below = false;
    for (int k = 0; k < 3; ++k) {
      const double d = dot(s.vertex(f, k) - p, n);
      above = above || d > tol;
      below = below || d < -tol;
    }
    return above && below;
  };
  if (!straddles(a, b) || !straddles(b, a)) return false;
  const std::array<Vec3, 3> ta{s.vertex(a, 0), s.vertex(a, 1), s.vertex(a, 2)},
      tb{s.vertex(b, 0), s.vertex(b, 1), s.vertex(b, 2)};
  const auto meet = detail::meeting_segment(ta, tb);
  if (!meet || length((*meet)[1] - (*meet)[0]) <= tol) return false;
  const Vec3 middle = 0.5 * ((*meet)[0] + (*meet)[1]);
  // The distance from p to the nearest edge of t.
  const auto inset = [](const std::array<Vec3, 3>& t, const Vec3& p) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < 3; ++e) {
      const Vec3 u = t[e], v = t[(e + 1) % 3] - u;
      const double w = std::clamp(dot(p - u, v) / dot(v, v), 0.0, 1.0);
      d = std::min(d, length(p - (u + w * v)));
    }
    return d;
  };
  return inset(ta, middle) > tol && inset(tb, middle) > tol;
}

}  // namespace qmcrad::scene::detail
