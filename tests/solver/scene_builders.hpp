#pragma once
// Scenes the solver tests build (floors, closed rooms) and the sky they light them with.

#include <cmath>
#include <cstdint>
#include <utility>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::test {

// A square floor [-h, h]^2 at z = 0 facing +z, of n x n cells (two triangles each), of
// reflectance rho.
inline scene::SceneDescription floor_scene(double h, int n, double rho) {
  scene::SceneDescription s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.vertices.push_back({-h + 2 * h * i / n, -h + 2 * h * j / n, 0});
  auto v = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.triangles.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      s.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  scene::Material m;
  m.reflectance = {rho, rho, rho};
  s.materials = {m};
  s.triangle_material.assign(s.triangles.size(), 0);
  return s;
}

// A closed cube [-1, 1]^3 facing inward, each face n x n cells, of reflectance rho.
inline scene::SceneDescription closed_room(int n, double rho) {
  scene::SceneDescription s;
  scene::Material m;
  m.reflectance = {rho, rho, rho};
  s.materials = {m};
  // Face (axis a, side sign): corners from two in-plane axes, wound to face inward.
  for (int a = 0; a < 3; ++a)
    for (const double sign : {-1.0, 1.0}) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      const auto base = static_cast<std::uint32_t>(s.vertices.size());
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          double p[3];
          p[a] = sign;
          p[b] = -1 + 2.0 * i / n;
          p[c] = -1 + 2.0 * j / n;
          s.vertices.push_back({p[0], p[1], p[2]});
        }
      auto v = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (n + 1) + i); };
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          // (b, c) is counter-clockwise seen from +a: the +a face is wound the other way.
          if (sign > 0) {
            s.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i + 1, j)});
            s.triangles.push_back({v(i, j), v(i, j + 1), v(i + 1, j + 1)});
          } else {
            s.triangles.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
            s.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
          }
        }
    }
  s.triangle_material.assign(s.triangles.size(), 0);
  return s;
}

// A camera at eye looking up (+z), of field fov (degrees), size x size pixels.
inline scene::Camera looking_up(scene::Vec3 eye, double fov, std::uint32_t size) {
  scene::Camera cam;
  cam.eye = eye;
  cam.look_at = eye + scene::Vec3{0, 0, 1};
  cam.up = {0, 1, 0};
  cam.fov_y = fov;
  cam.width = cam.height = size;
  return cam;
}

// A sky over +z of horizontal illuminance e_h in every channel, of the model's luminance.
inline scene::Light sky(scene::Light::SkyModel model, double e_h) {
  scene::Light l;
  l.kind = scene::Light::Kind::Sky;
  l.name = "sky";
  l.sky_model = model;
  l.direction = {0, 0, 1};
  l.irradiance = {e_h, e_h, e_h};
  return l;
}

// A black room [-2, 2]^2 x [0, 3] (z up, faces inward, 0.25 m cells) with, as asked, a
// 1 x 1 m opening in the middle of its roof and a 1.5 x 1.25 m window in its wall x = 2
// (y in [-0.75, 0.75], z in [1, 2.25]); glazed: a pane of kTn in each opening. Each
// opening is a portal when asked; tn the panes' normal transmittance. No light.
struct Opening {
  scene::Vec3 corner, u, v;
};
inline const Opening kRoof{{-0.5, -0.5, 3}, {1, 0, 0}, {0, 1, 0}};
inline const Opening kWindow{{2, -0.75, 1}, {0, 1.5, 0}, {0, 0, 1.25}};

inline bool in_opening(const Opening& o, scene::Vec3 c) {
  const scene::Vec3 d = c - o.corner;
  const double n = std::abs(scene::dot(d, scene::cross(o.u, o.v)));
  const double a = scene::dot(d, o.u) / scene::dot(o.u, o.u), b = scene::dot(d, o.v) / scene::dot(o.v, o.v);
  return n < 1e-9 && a > 0 && a < 1 && b > 0 && b < 1;
}

inline scene::SceneDescription black_room(bool roof, bool window, bool glazed, bool portals, double tn = 0.8) {
  scene::SceneDescription d;
  scene::Material black;
  black.reflectance = {0, 0, 0};
  d.materials = {black};
  const double lo[3] = {-2, -2, 0}, hi[3] = {2, 2, 3};
  for (int a = 0; a < 3; ++a)
    for (const bool top : {false, true}) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      const int nb = static_cast<int>(std::lround((hi[b] - lo[b]) / 0.25)),
                nc = static_cast<int>(std::lround((hi[c] - lo[c]) / 0.25));
      for (int j = 0; j < nc; ++j)
        for (int i = 0; i < nb; ++i) {
          double p[4][3];
          for (int k = 0; k < 4; ++k) {
            p[k][a] = top ? hi[a] : lo[a];
            p[k][b] = lo[b] + 0.25 * (i + (k == 1 || k == 2));
            p[k][c] = lo[c] + 0.25 * (j + (k >= 2));
          }
          const scene::Vec3 q[4] = {
              {p[0][0], p[0][1], p[0][2]}, {p[1][0], p[1][1], p[1][2]}, {p[2][0], p[2][1], p[2][2]}, {p[3][0], p[3][1], p[3][2]}};
          const scene::Vec3 centre = 0.25 * (q[0] + q[1] + q[2] + q[3]);
          if ((roof && in_opening(kRoof, centre)) || (window && in_opening(kWindow, centre))) continue;
          const auto base = static_cast<std::uint32_t>(d.vertices.size());
          d.vertices.insert(d.vertices.end(), {q[0], q[1], q[2], q[3]});
          // (b, c) counter-clockwise seen from +a: the top face is wound the other way (inward).
          if (top) {
            d.triangles.push_back({base, base + 2, base + 1});
            d.triangles.push_back({base, base + 3, base + 2});
          } else {
            d.triangles.push_back({base, base + 1, base + 2});
            d.triangles.push_back({base, base + 2, base + 3});
          }
          d.triangle_material.push_back(0);
          d.triangle_material.push_back(0);
        }
    }
  for (const auto& [open, o] : {std::pair{roof, kRoof}, std::pair{window, kWindow}}) {
    if (!open) continue;
    if (glazed) {
      const auto base = static_cast<std::uint32_t>(d.vertices.size());
      d.vertices.insert(d.vertices.end(), {o.corner, o.corner + o.u, o.corner + o.u + o.v, o.corner + o.v});
      d.triangles.push_back({base, base + 1, base + 2});
      d.triangles.push_back({base, base + 2, base + 3});
      scene::Material glass{"glass", scene::MaterialKind::Glass, {}, {}};
      glass.transmittance = {tn, tn, tn};
      if (d.materials.size() == 1) d.materials.push_back(glass);
      d.triangle_material.push_back(1);
      d.triangle_material.push_back(1);
    }
    if (portals) d.portals.push_back({"opening", o.corner, o.u, o.v, ""});
  }
  return d;
}

}  // namespace qmcrad::test
