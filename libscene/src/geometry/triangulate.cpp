#include "qmcrad/scene/triangulate.hpp"

#include <cmath>

namespace qmcrad::scene {

namespace {

struct P2 {
  double x, y;
};

double orient(P2 a, P2 b, P2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

bool inside_or_on(P2 p, P2 a, P2 b, P2 c) { return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0; }

}  // namespace

std::vector<std::array<std::uint32_t, 3>> triangulate_polygon(std::span<const Vec3> points,
                                                              std::span<const std::uint32_t> polygon, bool* fell_back) {
  std::vector<std::array<std::uint32_t, 3>> out;
  const std::size_t n = polygon.size();
  if (fell_back) *fell_back = false;
  if (n < 3) return out;
  if (n == 3) return {{polygon[0], polygon[1], polygon[2]}};

  // Newell's normal; project along its dominant axis, flipping so the polygon is
  // counter-clockwise in 2-D.
  Vec3 nrm{};
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 a = points[polygon[k]], b = points[polygon[(k + 1) % n]];
    nrm = nrm + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  const double ax = std::abs(nrm.x), ay = std::abs(nrm.y), az = std::abs(nrm.z);
  std::vector<P2> p(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 v = points[polygon[k]];
    if (az >= ax && az >= ay)
      p[k] = {v.x, nrm.z >= 0 ? v.y : -v.y};
    else if (ax >= ay)
      p[k] = {v.y, nrm.x >= 0 ? v.z : -v.z};
    else
      p[k] = {v.z, nrm.y >= 0 ? v.x : -v.x};
  }

  const auto same = [&](std::size_t a, std::size_t b) {
    return polygon[a] == polygon[b] || (p[a].x == p[b].x && p[a].y == p[b].y);
  };
  std::vector<std::size_t> ring(n);
  for (std::size_t k = 0; k < n; ++k) ring[k] = k;
  std::size_t guard = 0;
  while (ring.size() > 3 && guard < ring.size()) {
    const std::size_t m = ring.size();
    bool clipped = false;
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t ia = ring[(k + m - 1) % m], ib = ring[k], ic = ring[(k + 1) % m];
      if (orient(p[ia], p[ib], p[ic]) <= 0) continue;  // reflex or degenerate corner
      bool ear = true;
      for (std::size_t q : ring) {
        if (q == ia || q == ib || q == ic) continue;
        // A vertex used twice (the two ends of a keyhole's bridge, by index or by
        // position) is a corner of the ear, not a point inside it.
        if (same(q, ia) || same(q, ib) || same(q, ic)) continue;
        if (inside_or_on(p[q], p[ia], p[ib], p[ic])) {
          ear = false;
          break;
        }
      }
      if (!ear) continue;
      out.push_back({polygon[ia], polygon[ib], polygon[ic]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
      break;
    }
    guard = clipped ? 0 : guard + 1;
    if (!clipped) break;
  }
  if (ring.size() > 3 && fell_back) *fell_back = true;
  // What is left (a triangle, or a polygon with no ear) is fanned.
  for (std::size_t k = 1; k + 1 < ring.size(); ++k) out.push_back({polygon[ring[0]], polygon[ring[k]], polygon[ring[k + 1]]});
  return out;
}

}  // namespace qmcrad::scene
