#include "qmcrad/scene/normals.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <unordered_map>

namespace qmcrad::scene {

namespace {

// Positions as exact bit patterns: corners at the same coordinates are one vertex.
struct PositionHash {
  std::size_t operator()(const Vec3& p) const {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (double v : {p.x, p.y, p.z}) {
      if (v == 0) v = 0;  // -0 is +0: the same position, so the same hash
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 0x100000001b3ULL;
    }
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};
struct PositionEqual {
  bool operator()(const Vec3& a, const Vec3& b) const { return a.x == b.x && a.y == b.y && a.z == b.z; }
};
constexpr PositionEqual same{};

// The angle of triangle t at its corner k.
double corner_angle(const Scene& s, std::size_t t, int k) {
  const Vec3 p = s.vertex(t, k), a = s.vertex(t, (k + 1) % 3) - p, b = s.vertex(t, (k + 2) % 3) - p;
  const double la = length(a), lb = length(b);
  if (!(la > 0) || !(lb > 0)) return 0;
  return std::acos(std::clamp(dot(a, b) / (la * lb), -1.0, 1.0));
}

}  // namespace

ShadingNormals crease_normals(const Scene& s, double crease_degrees) {
  const std::size_t n = s.triangle_count();
  ShadingNormals out;
  out.corners.resize(n);
  out.smooth.assign(n, 0);
  for (std::size_t t = 0; t < n; ++t) out.corners[t] = {s.normal()[t], s.normal()[t], s.normal()[t]};
  if (!(crease_degrees > 0)) return out;
  // The file's normals where it gives all three of a triangle's (each turned to the
  // triangle's side: a file may wind its faces against its normals).
  std::vector<std::uint8_t> from_file(n, 0);
  if (s.corner_normals().size() == n)
    for (std::size_t t = 0; t < n; ++t) {
      std::array<Vec3, 3> c = s.corner_normals()[t];
      bool all = true;
      for (Vec3& v : c) {
        const double l = length(v);
        all = all && l > 0 && std::isfinite(l);
        if (all) v = (dot(v, s.normal()[t]) < 0 ? -1.0 / l : 1.0 / l) * v;
      }
      if (!all) continue;
      from_file[t] = 1;
      out.corners[t] = c;
      for (const Vec3& v : c) out.smooth[t] = out.smooth[t] || !same(v, s.normal()[t]);
    }
  // The corners at each position: (triangle, corner), 3 t + k; and each corner's angle.
  std::unordered_map<Vec3, std::vector<std::uint32_t>, PositionHash, PositionEqual> at;
  at.reserve(s.vertices().size());
  std::vector<double> angle(3 * n);
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      const std::size_t c = 3 * t + static_cast<std::size_t>(k);
      at[s.vertex(t, k)].push_back(static_cast<std::uint32_t>(c));
      angle[c] = corner_angle(s, t, k);
    }
  const double cos_crease = std::cos(std::min(crease_degrees, 180.0) * std::numbers::pi / 180.0);
  for (const auto& [position, corners] : at) {
    if (corners.size() < 2) continue;
    for (const std::uint32_t c : corners) {
      const std::size_t t = c / 3;
      if (from_file[t]) continue;
      Vec3 sum{0, 0, 0};
      bool other = false;
      for (const std::uint32_t d : corners) {
        const std::size_t u = d / 3;
        if (dot(s.normal()[u], s.normal()[t]) < cos_crease) continue;
        sum = sum + angle[d] * s.normal()[u];
        other = other || !same(s.normal()[u], s.normal()[t]);
      }
      const double l = length(sum);
      if (!other || !(l > 0)) continue;  // only coplanar neighbours: the face's own normal, exactly
      out.corners[t][c % 3] = (1 / l) * sum;
      out.smooth[t] = 1;
    }
  }
  return out;
}

}  // namespace qmcrad::scene
