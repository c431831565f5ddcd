#pragma once
// Vectors and triangle geometry in double precision (metres). libscene knows no solver.

#include <cmath>

namespace qmcrad::scene {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
inline bool is_finite(Vec3 a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

/// Area and unit normal of triangle (a, b, c), counter-clockwise seen from the normal's side.
struct TriangleFrame {
  double area = 0;
  Vec3 normal;  ///< zero for a degenerate triangle
};

/// Computes the frame from the two edges at the vertex opposite the longest edge, which
/// keeps the cross product accurate for slivers; translation by far-away offsets is the
/// caller's to avoid (pass coordinates relative to the scene centre).
TriangleFrame triangle_frame(Vec3 a, Vec3 b, Vec3 c);

}  // namespace qmcrad::scene
