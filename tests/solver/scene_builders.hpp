#pragma once
// Scenes the solver tests build (floors, closed rooms) and the sky they light them with.

#include <cstdint>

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

}  // namespace qmcrad::test
