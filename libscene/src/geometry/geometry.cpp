#include "qmcrad/scene/geometry.hpp"

namespace qmcrad::scene {

TriangleFrame triangle_frame(Vec3 a, Vec3 b, Vec3 c) {
  // Edges from the vertex opposite the longest edge: the two shortest edges, whose cross
  // product loses the least to cancellation.
  const double ab = dot(b - a, b - a), bc = dot(c - b, c - b), ca = dot(a - c, a - c);
  Vec3 n;
  if (bc >= ab && bc >= ca) {
    n = cross(b - a, c - a);  // longest is bc: apex a
  } else if (ca >= ab) {
    n = cross(c - b, a - b);  // apex b
  } else {
    n = cross(a - c, b - c);  // apex c
  }
  const double len = length(n);
  TriangleFrame f;
  f.area = 0.5 * len;
  if (len > 0 && std::isfinite(len)) f.normal = (1.0 / len) * n;
  return f;
}

}  // namespace qmcrad::scene
