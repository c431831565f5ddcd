#pragma once
// The glTF reader's transforms (internal): nodes' matrices, as glTF writes them.

#include <array>
#include <cmath>

#include "gltf_read.hpp"

namespace qmcrad::scene::detail {

// A column-major 4 x 4 matrix, as glTF writes them.
using Mat4 = std::array<double, 16>;

constexpr Mat4 kIdentity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

inline Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 c{};
  for (std::size_t col = 0; col < 4; ++col)
    for (std::size_t row = 0; row < 4; ++row) {
      double s = 0;
      for (std::size_t k = 0; k < 4; ++k) s += a[k * 4 + row] * b[col * 4 + k];
      c[col * 4 + row] = s;
    }
  return c;
}

inline Vec3 transform_point(const Mat4& m, const Vec3& p) {
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}

inline Vec3 transform_direction(const Mat4& m, const Vec3& d) {
  return {m[0] * d.x + m[4] * d.y + m[8] * d.z, m[1] * d.x + m[5] * d.y + m[9] * d.z, m[2] * d.x + m[6] * d.y + m[10] * d.z};
}

inline double determinant3(const Mat4& m) {
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) + m[8] * (m[1] * m[6] - m[5] * m[2]);
}

// The inverse transpose of the upper 3 x 3 (normals), as a Mat4 without translation; the
// scale does not matter, normals are normalised after.
inline Mat4 normal_matrix(const Mat4& m) {
  // Cofactors: the inverse transpose up to the determinant's factor.
  Mat4 n = kIdentity;
  n[0] = m[5] * m[10] - m[6] * m[9];
  n[1] = m[6] * m[8] - m[4] * m[10];
  n[2] = m[4] * m[9] - m[5] * m[8];
  n[4] = m[2] * m[9] - m[1] * m[10];
  n[5] = m[0] * m[10] - m[2] * m[8];
  n[6] = m[1] * m[8] - m[0] * m[9];
  n[8] = m[1] * m[6] - m[2] * m[5];
  n[9] = m[2] * m[4] - m[0] * m[6];
  n[10] = m[0] * m[5] - m[1] * m[4];
  if (determinant3(m) < 0)
    for (double& v : n) v = -v;
  return n;
}

// A node's own transform: its matrix, or translation x rotation x scale (glTF 3.5.3).
inline Mat4 local_matrix(const GltfRead& file, const tinygltf::Node& n, const std::string& where) {
  if (n.matrix.size() == 16) {
    Mat4 m{};
    std::copy(n.matrix.begin(), n.matrix.end(), m.begin());
    return m;
  }
  if (!n.matrix.empty()) file.fail(where + "/matrix", "a matrix needs 16 values, not " + std::to_string(n.matrix.size()));
  Mat4 t = kIdentity;
  if (n.translation.size() == 3) t[12] = n.translation[0], t[13] = n.translation[1], t[14] = n.translation[2];
  Mat4 r = kIdentity;
  if (n.rotation.size() == 4) {
    double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
    const double len = std::sqrt(x * x + y * y + z * z + w * w);
    if (!(len > 0) || !std::isfinite(len)) file.fail(where + "/rotation", "the rotation quaternion is zero or not finite");
    x /= len, y /= len, z /= len, w /= len;  // exporters write 7 digits: a unit quaternion to ~1e-7
    r[0] = 1 - 2 * (y * y + z * z), r[1] = 2 * (x * y + z * w), r[2] = 2 * (x * z - y * w);
    r[4] = 2 * (x * y - z * w), r[5] = 1 - 2 * (x * x + z * z), r[6] = 2 * (y * z + x * w);
    r[8] = 2 * (x * z + y * w), r[9] = 2 * (y * z - x * w), r[10] = 1 - 2 * (x * x + y * y);
  }
  Mat4 s = kIdentity;
  if (n.scale.size() == 3) s[0] = n.scale[0], s[5] = n.scale[1], s[10] = n.scale[2];
  return multiply(t, multiply(r, s));
}

}  // namespace qmcrad::scene::detail
