#include "qmcrad/scene/export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "qmcrad/scene/files.hpp"
#include "qmcrad/scene/surface.hpp"
#include "qmcrad/scene/validate.hpp"

#include "../text.hpp"

namespace qmcrad::scene {

namespace {

std::string g17(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string triple(const Color& c) { return g17(c.r) + " " + g17(c.g) + " " + g17(c.b); }

// Writes with the mesh's error kind: a file that cannot be written is named as such.
void write(const std::string& path, const std::string& text) {
  try {
    write_file_atomic(path, text);
  } catch (const WriteError& e) {
    throw detail::unreadable({path, 0}, "cannot write the file (" + std::string(e.what()) + ")");
  }
}

void write_obj(const Scene& s, const std::string& path) {
  const std::string mtl_path = path.substr(0, path.size() - 4) + ".mtl";
  const std::string mtl_name = mtl_path.substr(mtl_path.find_last_of('/') + 1);
  std::string mtl = "# qmcrad materials\n";
  for (const Material& m : s.materials()) {
    mtl += "newmtl " + m.name + "\n";
    if (m.is_mirror()) {
      mtl += "Kd 0 0 0\nKs " + triple(m.reflectance) + "\nillum 3\n";
    } else if (m.is_glass()) {  // the reader's rule backwards: Tf is the tint of a lossless pane
      mtl += "Kd 0 0 0\nTf " + triple((1 / pane_limit(m.ior)) * m.transmittance) + "\nNi " + g17(m.ior) + "\nillum 4\n";
    } else {
      mtl += "Kd " + triple(m.reflectance) + "\n";
      if (m.emits()) mtl += "Ke " + triple(m.emission) + "\n";
    }
  }
  std::string obj = "# qmcrad mesh: " + std::to_string(s.vertices().size()) + " vertices, " + std::to_string(s.triangle_count()) +
                    " triangles\nmtllib " + mtl_name + "\n";
  for (const Vec3& v : s.vertices()) obj += "v " + g17(v.x) + " " + g17(v.y) + " " + g17(v.z) + "\n";
  std::uint32_t current = kNoVertex;
  for (std::size_t t = 0; t < s.triangle_count(); ++t) {
    if (s.triangle_material()[t] != current) {
      current = s.triangle_material()[t];
      obj += "usemtl " + s.materials()[current].name + "\n";
    }
    const auto& tri = s.triangles()[t];
    obj += "f " + std::to_string(tri[0] + 1) + " " + std::to_string(tri[1] + 1) + " " + std::to_string(tri[2] + 1) + "\n";
  }
  write(mtl_path, mtl);
  write(path, obj);
}

}  // namespace

std::string ply_text(const Scene& s, const FaceValues& f) { return ply_text(s.vertices(), s.triangles(), f); }

std::string ply_text(const std::vector<Vec3>& vertices, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                     const FaceValues& f, const std::string& vertex_name, const std::vector<Color>& vertex_values,
                     const std::vector<std::array<int, 3>>& vertex_colors) {
  const std::size_t n = triangles.size();
  if ((!f.name.empty() && f.values.size() != n) || (!f.colors.empty() && f.colors.size() != n) ||
      (!vertex_name.empty() && vertex_values.size() != vertices.size()) ||
      (!vertex_colors.empty() && vertex_colors.size() != vertices.size()))
    throw std::invalid_argument("ply_text: " + std::to_string(n) + " triangles but " + std::to_string(f.values.size()) +
                                " values and " + std::to_string(f.colors.size()) + " colours");
  std::string out = "ply\nformat ascii 1.0\ncomment " + f.comment + "\nelement vertex " + std::to_string(vertices.size()) +
                    "\nproperty double x\nproperty double y\nproperty double z\n";
  if (!vertex_name.empty())
    for (const char* c : {"_r", "_g", "_b"}) out += "property float " + vertex_name + c + "\n";
  if (!vertex_colors.empty()) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(n) + "\nproperty list uchar int vertex_indices\n";
  if (!f.name.empty())
    for (const char* c : {"_r", "_g", "_b"}) out += "property float " + f.name + c + "\n";
  if (!f.colors.empty()) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "end_header\n";
  char buf[160];
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec3& v = vertices[i];
    out += g17(v.x) + " " + g17(v.y) + " " + g17(v.z);
    if (!vertex_name.empty()) {
      std::snprintf(buf, sizeof buf, " %.9g %.9g %.9g", vertex_values[i].r, vertex_values[i].g, vertex_values[i].b);
      out += buf;
    }
    if (!vertex_colors.empty()) {
      std::snprintf(buf, sizeof buf, " %d %d %d", vertex_colors[i][0], vertex_colors[i][1], vertex_colors[i][2]);
      out += buf;
    }
    out += "\n";
  }
  for (std::size_t t = 0; t < n; ++t) {
    const auto& tri = triangles[t];
    out += "3 " + std::to_string(tri[0]) + " " + std::to_string(tri[1]) + " " + std::to_string(tri[2]);
    if (!f.name.empty()) {
      std::snprintf(buf, sizeof buf, " %.9g %.9g %.9g", f.values[t].r, f.values[t].g, f.values[t].b);
      out += buf;
    }
    if (!f.colors.empty()) {
      std::snprintf(buf, sizeof buf, " %d %d %d", f.colors[t][0], f.colors[t][1], f.colors[t][2]);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

void write_mesh(const Scene& s, const std::string& path) {
  const std::string ext = detail::extension(path);
  if (ext == ".obj") return write_obj(s, path);
  if (ext == ".glb") return write_glb(gltf_of(s), path);
  if (ext != ".ply") throw detail::unreadable({path, 0}, "cannot write '" + ext + "' files (known: .obj, .glb, .ply)");
  for (const Material& m : s.materials())
    if (!m.diffuse() || m.emits())
      throw detail::invalid({path, 0}, "material '" + m.name + "' is a " +
                                           (m.emits() ? "light" : std::string(material_kind_name(m.kind))) +
                                           ", which PLY cannot carry: write .obj or .glb instead");
  FaceValues f;
  f.comment = "qmcrad mesh";
  f.colors.reserve(s.triangle_count());
  auto byte = [](double c) { return static_cast<int>(std::lround(std::clamp(c, 0.0, 1.0) * 255)); };
  for (std::size_t t = 0; t < s.triangle_count(); ++t) {
    const Color& c = s.material_of(t).reflectance;
    f.colors.push_back({byte(c.r), byte(c.g), byte(c.b)});
  }
  write(path, ply_text(s, f));
}

}  // namespace qmcrad::scene
