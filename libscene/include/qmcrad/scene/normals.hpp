#pragma once
// Shading normals: what makes a tessellated smooth surface (the teapot) look smooth in an
// image. The geometry stays flat; only the gather pass's eye hits read these (their direct
// light's cosines and their gather directions), the particle pass keeps the flat normals.

#include <array>
#include <cstdint>
#include <vector>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene {

struct ShadingNormals {
  /// Per triangle, a unit normal at each corner (on the triangle's counter-clockwise side).
  std::vector<std::array<Vec3, 3>> corners;
  /// Per triangle: 1 where a corner's normal is not the face's own, 0 where the triangle is
  /// shaded flat (so that a scene of flat faces shades exactly as with its face normals).
  std::vector<std::uint8_t> smooth;
};

/// The mesh file's normals (Scene::corner_normals) where it gives a triangle all three,
/// turned to the triangle's side; elsewhere normals from a crease angle: at each corner,
/// the mean of the face normals of the
/// triangles meeting at the corner's position (the same coordinates: unwelded meshes
/// too), weighted by their angles there, taken over those whose normal is within
/// crease_degrees of this triangle's own (itself included; a facing-away neighbour never
/// is). crease_degrees <= 0 gives flat shading everywhere, file normals or not.
ShadingNormals crease_normals(const Scene& scene, double crease_degrees);

/// The shading normal of triangle t at barycentric (w0, w1, w2): the corners' normals
/// interpolated and normalised; the face normal where t is flat.
inline Vec3 shading_normal(const Scene& scene, const ShadingNormals& sn, std::uint32_t t, double w0, double w1, double w2) {
  if (!sn.smooth[t]) return scene.normal()[t];
  const auto& c = sn.corners[t];
  const Vec3 n = w0 * c[0] + w1 * c[1] + w2 * c[2];
  const double l = length(n);
  return l > 0 ? (1 / l) * n : scene.normal()[t];
}

}  // namespace qmcrad::scene
