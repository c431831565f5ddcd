#include "mesh_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "qmcrad/scene/triangulate.hpp"

#include "../text.hpp"

namespace qmcrad::scene::detail {

Diagnostic fallback_warning(std::size_t polygons, const Location& where) {
  return {where, std::to_string(polygons) +
                     " polygon(s) are not simple (self-intersecting or degenerate); fanned instead of ear-clipped (first here)"};
}

Diagnostic short_faces_warning(std::size_t faces, const Location& where) {
  return {where, std::to_string(faces) + " face(s) with fewer than 3 vertices skipped (first here)"};
}

int color_channel(double value, bool is_float) {
  const double v = is_float ? value * 255 : value;
  return static_cast<int>(std::clamp(std::lround(v), 0L, 255L));
}

MeshBuilder::MeshBuilder(std::string path, bool colors) : path_(std::move(path)), colors_(colors) {
  // Material 0: no colour, "no material named" (the scene resolves it to the mesh default).
  mesh_.materials.push_back(Material{});
  mesh_.materials[0].name.clear();
  mesh_.material_defined.push_back(0);
  mesh_.material_used_at.push_back({path_, 0});
}

void MeshBuilder::reserve_vertices(std::uint64_t n) { mesh_.vertices.reserve(static_cast<std::size_t>(n)); }

void MeshBuilder::add_vertex(const Vec3& p, const Location& where) {
  if (!is_finite(p)) throw invalid(where, "vertex " + std::to_string(mesh_.vertices.size()) + " has a non-finite coordinate");
  mesh_.vertices.push_back(p);
}

void MeshBuilder::set_vertex_color(const Rgb8& c) {
  if (!colors_) return;
  vertex_color_.resize(mesh_.vertices.size(), Rgb8{-1, -1, -1});
  vertex_color_.back() = c;
}

void MeshBuilder::set_vertex_normal(const Vec3& n, const Location& where) {
  if (!is_finite(n)) throw invalid(where, "vertex " + std::to_string(mesh_.vertices.size() - 1) + " has a non-finite normal");
  vertex_normal_.resize(mesh_.vertices.size(), Vec3{0, 0, 0});
  vertex_normal_.back() = n;
}

void MeshBuilder::warn(const Location& where, const std::string& message) { mesh_.warnings.push_back({where, message}); }

void MeshBuilder::check_indices(std::span<const std::int64_t> polygon, const Location& where) const {
  const auto nv = static_cast<std::int64_t>(mesh_.vertices.size());
  for (const std::int64_t i : polygon)
    if (i < 0 || i >= nv)
      throw invalid(where, "vertex index " + std::to_string(i) + " out of range (" + std::to_string(nv) + " vertices)");
}

std::uint32_t MeshBuilder::material_for(const std::optional<Rgb8>& face, std::span<const std::int64_t> polygon) {
  if (!colors_) return 0;
  Rgb8 rgb{};
  if (face) {
    rgb = *face;
  } else if (!vertex_color_.empty()) {
    std::array<double, 3> sum{0, 0, 0};
    for (const std::int64_t i : polygon) {
      const auto k = static_cast<std::size_t>(i);
      if (k >= vertex_color_.size() || vertex_color_[k][0] < 0) return 0;  // a vertex without colour
      for (std::size_t c = 0; c < 3; ++c) sum[c] += vertex_color_[k][c];
    }
    for (std::size_t c = 0; c < 3; ++c) rgb[c] = static_cast<int>(sum[c] / static_cast<double>(polygon.size()) + 0.5);
  } else {
    return 0;
  }
  auto [it, inserted] = by_color_.try_emplace(rgb, static_cast<std::uint32_t>(mesh_.materials.size()));
  if (inserted) {
    // 0..255 -> [0, 1), 255 becoming 0.999 (the radiance series needs rho < 1).
    Material m;
    char name[32];
    std::snprintf(name, sizeof name, "color-%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
    m.name = name;
    m.reflectance = {std::min(rgb[0] / 255.0, 0.999), std::min(rgb[1] / 255.0, 0.999), std::min(rgb[2] / 255.0, 0.999)};
    if (!warned_white_ && std::max({rgb[0], rgb[1], rgb[2]}) >= 255) {
      // As the MTL reader's Kd 1: said once a file, with what to do.
      warned_white_ = true;
      warn({path_, 0}, std::string("colour channel 255 is taken as reflectance 0.999 (") + name + "); " + kWhiteHint +
                           " (180-230 in 8 bits)");
    }
    mesh_.materials.push_back(m);
    mesh_.material_defined.push_back(1);
    mesh_.material_used_at.push_back({path_, 0});
  }
  return it->second;
}

void MeshBuilder::add_polygon(std::span<const std::int64_t> polygon, const Location& where, const std::optional<Rgb8>& color) {
  ++mesh_.polygons;
  check_indices(polygon, where);
  if (polygon.size() < 3) {
    if (short_faces_++ == 0) first_short_ = where;
    return;
  }
  const std::uint32_t material = material_for(color, polygon);
  scratch_.assign(polygon.begin(), polygon.end());
  for (const auto& t : cutter_.cut(mesh_.vertices, scratch_, where, mesh_)) {
    mesh_.triangles.push_back(t);
    mesh_.triangle_material.push_back(material);
  }
}

std::vector<std::array<std::uint32_t, 3>> PolygonCutter::cut(const std::vector<Vec3>& vertices,
                                                             const std::vector<std::uint32_t>& polygon, const Location& where,
                                                             MeshData& mesh) {
  if (polygon.size() > 3) ++mesh.polygons_triangulated;
  bool fallback = false;
  std::vector<std::array<std::uint32_t, 3>> out = triangulate_polygon(vertices, polygon, &fallback);
  if (fallback && fell_back_++ == 0) first_ = where;
  return out;
}

void PolygonCutter::warn(MeshData& mesh) const {
  if (fell_back_) mesh.warnings.push_back(fallback_warning(fell_back_, first_));
}

void MeshBuilder::add_strip(std::span<const std::int64_t> strip, const Location& where) {
  std::size_t run = 0;  // vertices since the last restart
  for (std::size_t k = 0; k < strip.size(); ++k) {
    if (strip[k] == -1) {
      run = 0;
      continue;
    }
    check_indices(strip.subspan(k, 1), where);
    if (++run < 3) continue;
    const std::int64_t a = strip[k - 2], b = strip[k - 1], c = strip[k];
    // Triangles alternate their orientation along a strip: odd ones are flipped back.
    const std::array<std::int64_t, 3> tri =
        (run % 2 == 1) ? std::array<std::int64_t, 3>{a, b, c} : std::array<std::int64_t, 3>{b, a, c};
    if (a == b || b == c || a == c) {
      ++strip_degenerate_;  // strips join their pieces with repeated vertices
      continue;
    }
    ++mesh_.polygons;
    const std::uint32_t material = material_for(std::nullopt, tri);
    mesh_.triangles.push_back(
        {static_cast<std::uint32_t>(tri[0]), static_cast<std::uint32_t>(tri[1]), static_cast<std::uint32_t>(tri[2])});
    mesh_.triangle_material.push_back(material);
  }
}

MeshData MeshBuilder::finish() {
  if (short_faces_) mesh_.warnings.push_back(short_faces_warning(short_faces_, first_short_));
  cutter_.warn(mesh_);
  if (colors_ && by_color_.empty())
    mesh_.warnings.push_back({{path_, 0}, "colours were asked for but the file has none; the default material is used"});
  if (mesh_.triangles.empty())
    throw invalid({path_, 0}, mesh_.vertices.empty() ? "no vertices and no faces"
                                                     : "no faces (" + std::to_string(mesh_.vertices.size()) + " vertices)");
  if (!vertex_normal_.empty()) {
    vertex_normal_.resize(mesh_.vertices.size(), Vec3{0, 0, 0});
    mesh_.corner_normals.reserve(mesh_.triangles.size());
    for (const auto& t : mesh_.triangles)
      mesh_.corner_normals.push_back({vertex_normal_[t[0]], vertex_normal_[t[1]], vertex_normal_[t[2]]});
  }
  return std::move(mesh_);
}

}  // namespace qmcrad::scene::detail
